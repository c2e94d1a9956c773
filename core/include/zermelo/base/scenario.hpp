/// A navigation problem: field, airspeed, start, target and departure time. A cheap-to-copy value.
#pragma once

#include "zermelo/base/diagnostic.hpp"
#include "zermelo/base/obstacles.hpp"
#include "zermelo/base/types.hpp"
#include "zermelo/fields/wind_field.hpp"

#include <optional>

namespace zermelo {

/// Start A, target B (km), airspeed V (km/h), the wind and the departure time. Copies share the
/// immutable field, so a Scenario can be handed to a worker thread by value.
struct Scenario {
    Vec2 start{1.0, 1.0};
    Vec2 target{0.0, 0.0};
    double airspeed = 10.0;
    WindFieldPtr field;
    /// The clock time t0 (h) of the departure from A, at which a wind that changes with time is
    /// first felt; the arrival is at t0 + T. Irrelevant to a stationary wind.
    double depart = 0.0;
    /// The no-fly zones: the path may run along their boundaries but never through them.
    Obstacles obstacles;
};

/// The largest |depart| (h) a scenario may have.
inline constexpr double kMaxDepart = 1e6;

/// The largest coordinate of A and B, in km, that a scenario may have (beyond it: absurd).
inline constexpr double kMaxCoordinate = 1e6;
/// The largest airspeed V, in km/h, that a scenario may have.
inline constexpr double kMaxAirspeed = 1e6;

/// Why an airspeed cannot be a scenario's (not finite, V ≤ 0 or above kMaxAirspeed), or
/// std::nullopt when it can: validateScenario's rule, for whoever checks V on its own.
std::optional<Diagnostic> checkAirspeed(double airspeed);

/// Whether a point can be a scenario's start or target: finite, with |x|, |y| ≤ kMaxCoordinate.
bool admissiblePoint(const Vec2& p);

/// Why the scenario cannot be solved (non-finite or absurd coordinates, V ≤ 0 or above
/// kMaxAirspeed, no field, A = B, a departure time not finite or beyond ±kMaxDepart, no finite
/// wind at A or B at the departure time, a no-fly zone that validateObstacles refuses, A or B
/// inside a zone), or std::nullopt when it is well formed. Coordinates beyond ±kMaxCoordinate
/// count as absurd.
std::optional<Diagnostic> validateScenario(const Scenario& scenario);

/// validateScenario, and WindNotStationary for a wind that changes with time: the check of the
/// computations meant for stationary winds only (families, maps, grids, Jacobi fans, baselines).
std::optional<Diagnostic> validateStationaryScenario(const Scenario& scenario);

} // namespace zermelo
