/// The two naive strategies (core/MATH.md § Baseline strategies), flown in the same field, to show
/// what optimality buys.
#pragma once

#include "zermelo/base/scenario.hpp"
#include "zermelo/base/solution.hpp"

#include <string>
#include <vector>

namespace zermelo {

enum class BaselineKind {
    Pursuit,      ///< always point at B: β = direction of B − x
    StraightTrack ///< choose β so that the ground velocity points at B, when the wind allows
};

/// Outcome of flying a baseline strategy from A.
struct BaselineResult {
    BaselineKind kind = BaselineKind::Pursuit;
    bool arrived = false;
    double time = kNaN;            ///< flight time when arrived (h)
    Diagnostic diagnostic;         ///< why it never arrives, when it does not (None when it does)
    std::string message;           ///< describe(diagnostic), empty when it arrives
    std::vector<PathSample> path;  ///< the flown path (up to the failure, when it fails)
};

struct BaselineOptions {
    /// h; 0 → automaticMaxTime(scenario). Bounds the pursuit flight only (a baseline may well take
    /// longer than that bound, which is meant for optimal flights); the straight track's time is a
    /// quadrature and is reported whatever its length.
    double maxTime = 0.0;
    int samples = 400;             ///< samples of the path, uniform in time, in [2, 1e6]
};

/// Pursuit: β always points at B. Integrated (Dormand–Prince, rel. tol. 1e-10) until within
/// 1e-9·|AB| + 1e-12 km of B, the rest flown at the closing speed there. Does not arrive when it
/// drifts more than 100·|AB| from B ("blown away"), exceeds maxTime or fails to integrate, or
/// when its path enters a no-fly zone: each step's chord is checked (Obstacles::firstEntry at
/// obstacleTolerance), the entry located by bisection on the step and the flight stopped there
/// with TrackEntersObstacle (the zone's number from 1, the entry point), the path kept up to it.
/// Departs at scenario.depart: in a wind that changes with time the wind is felt at depart + t
/// (path[k].t stays the time since A). Never throws: an invalid scenario or options gives
/// arrived = false with the reason.
BaselineResult flyPursuit(const Scenario& scenario, const BaselineOptions& options = {});

/// Straight ground track A → B: V e_β = √(V² − w⊥²) e − w⊥ n with w = w∥ e + w⊥ n along and across
/// the track; needs |w⊥| ≤ V and ground speed w∥ + √(V² − w⊥²) > 0 all along, checked at the
/// quadrature nodes (10-point Gauss–Legendre on max(2·samples, 512) pieces). T = ∫ dℓ / s.
/// Where the segment A → B enters a no-fly zone the track is flown up to the entry (when the wind
/// allows that far) and does not arrive: TrackEntersObstacle with the zone's number and the point.
/// In a wind that changes with time, departing at scenario.depart, the point at ℓ is reached at
/// T(ℓ) with dT/dℓ = 1 / s(ℓ, depart + T), integrated on the same pieces by Dormand–Prince, the
/// checks at its evaluation points. Never throws: an invalid scenario or options gives
/// arrived = false with the reason.
BaselineResult flyStraightTrack(const Scenario& scenario, const BaselineOptions& options = {});

} // namespace zermelo
