// One sampled extremal from a point and a heading: the member of the families and the ray of the
// time-to-go map (not part of the public API).
#pragma once

#include "zermelo/base/scenario.hpp"
#include "zermelo/base/solution.hpp"
#include "zermelo/numerics/tolerances.hpp"

#include <atomic>
#include <cstddef>
#include <optional>
#include <vector>

namespace zermelo::detail {

/// How one member is sampled: `samples` uniform in time over [0, duration], stopped where it
/// leaves `bounds` (the first sample outside is kept) or stops being finite.
struct MemberRequest {
    int samples = 200;
    double duration = 1.0;
    std::optional<Box> bounds;
    Tolerances tolerances{1e-8, 1e-10, 100000}; ///< where the member is integrated (absTol in km)
    /// The clock time (h) at p0: the departure from A forward, the arrival at B backward; the wind
    /// is felt at clock + direction·t (core/MATH.md § Winds that change with time).
    double clock = 0.0;
};

/// The extremal from (p0, β0), forward (direction +1, t = time since p0) or backward (direction
/// −1, t = time-to-go to p0), sampled uniformly in t. Calm and uniform wind have straight
/// extremals with constant heading, p = p0 ± (V e_β + w) t; the linear shear has its closed form
/// (shear_extremal.hpp) (the three are stationary, so req.clock does not matter to them); any
/// other field is integrated with Boost.Odeint with the clock. Fills path, keeping its capacity.
void sampleMember(const Scenario& scenario, const Vec2& p0, double beta0, double direction, const MemberRequest& req,
                  std::vector<PathSample>& path);

/// The zone (from 0) that the segment a → b enters first deeper than `tolerance`, −1 when it
/// enters none; *at the fraction of the segment where it does (Obstacles::firstEntry per zone).
int enteredZone(const Obstacles& zones, const Vec2& a, const Vec2& b, double tolerance, double* at);

/// Cuts a sampled path where the polyline of its samples first enters a zone deeper than
/// `tolerance`: the samples after the entry are dropped and the entry appended (where that chord
/// crosses the zone's boundary, on the outside to rounding; its time interpolated along the
/// chord, the heading the sample's before it). Returns the
/// zone's number from 1, or 0 when the path enters none (it is then left as it is).
int cutAtZones(const Obstacles& zones, double tolerance, std::vector<PathSample>& path);

inline bool cancelledFlag(const std::atomic<bool>* cancel) { return cancel && cancel->load(std::memory_order_relaxed); }

/// Throws DiagnosticError with validateStationaryScenario's diagnostic when the scenario is not
/// well formed or its wind changes with time (the time-to-go map's check; the families take a
/// wind that changes with time, families.cpp).
void requireScenario(const Scenario& scenario);

/// The checks of a fan or a family (validateScenario: a wind that changes with time is taken) and
/// the clock time of its origin: the departure scenario.depart from A forward; backward, the
/// arrival at B, which a wind that changes with time must be given (finite, within ±kMaxDepart)
/// and a stationary one may be (then it must be finite; otherwise it is irrelevant and taken as
/// the departure). Throws DiagnosticError: the scenario's diagnostic, FamilyArrival, or
/// WindNotFiniteAtEnds for a wind with no value at B at the arrival.
double familyClock(const Scenario& scenario, bool backward, const std::optional<double>& arrival);

} // namespace zermelo::detail
