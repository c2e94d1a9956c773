/// Integration of single extremals with Boost.Odeint (adaptive Dormand–Prince, dense output).
#pragma once

#include "zermelo/numerics/dynamics.hpp"
#include "zermelo/numerics/tolerances.hpp"
#include "zermelo/base/solution.hpp"

#include <atomic>
#include <cstddef>
#include <optional>
#include <vector>

namespace zermelo {

/// Bounds and tolerances of one integration.
struct IntegrationOptions {
    double duration = 1.0;          ///< how long to integrate (h), > 0
    Tolerances tolerances{1e-10, 1e-12, 200000}; ///< per step (absTol in km); failed after maxSteps steps
    int samples = 200;              ///< number of uniformly spaced output samples, ≥ 2
    std::optional<Box> bounds;      ///< stop early when the path leaves this box (the last sample is the exit)
    /// The clock time (h) of the initial state: the departure forward, the arrival backward; the
    /// wind is felt at clock + direction·t (core/MATH.md § Winds that change with time).
    double clock = 0.0;
};

/// A sampled extremal from an initial state, forward (direction +1) or backward (−1) in time.
/// path[k].t is the elapsed integration time (≥ 0) in both directions.
struct IntegratedPath {
    std::vector<PathSample> path;
    bool completed = false;     ///< integrated over the whole duration
    bool leftBounds = false;    ///< stopped at the bounds
    bool failed = false;        ///< step limit hit or the state became non-finite
};

/// Integrates (x, y, β) of the extremal system from (p0, β0) and samples it uniformly in time.
IntegratedPath integrateExtremal(const WindField& field, double airspeed, const Vec2& p0, double beta0,
                                 double direction, const IntegrationOptions& options);

/// The same into `out` (overwritten), reusing the storage out.path already has.
void integrateExtremal(const WindField& field, double airspeed, const Vec2& p0, double beta0, double direction,
                       const IntegrationOptions& options, IntegratedPath& out);

} // namespace zermelo
