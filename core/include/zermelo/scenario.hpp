/// A navigation problem: field, airspeed, start and target. A cheap-to-copy value.
#pragma once

#include "zermelo/types.hpp"
#include "zermelo/wind_field.hpp"

#include <optional>
#include <string>

namespace zermelo {

/// Start A, target B (km), airspeed V (km/h) and the wind. Copies share the immutable field, so a
/// Scenario can be handed to a worker thread by value.
struct Scenario {
    Vec2 start{1.0, 1.0};
    Vec2 target{0.0, 0.0};
    double airspeed = 10.0;
    WindFieldPtr field;
};

/// Why the scenario cannot be solved (non-finite or absurd coordinates, V ≤ 0, no field, A = B),
/// or std::nullopt when it is well formed. Coordinates beyond ±1e6 km count as absurd.
std::optional<std::string> validateScenario(const Scenario& scenario);

} // namespace zermelo
