// The complete search for extremals through two points: the front of the fan of extremals from one
// of them, resolved until every arrival at the other is found (not part of the public API).
#pragma once

#include "search/front_cells.hpp"
#include "numerics/task_pool.hpp"

#include "zermelo/base/scenario.hpp"
#include "zermelo/base/solution.hpp"
#include "zermelo/numerics/tolerances.hpp"

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace zermelo::detail {

/// What the search needs besides the scenario.
struct FrontRequest {
    bool backward = false;        ///< fan from B (time-to-go, over β_B) instead of from A (over β_A)
    double horizon = 1.0;         ///< T: the longest flight looked at (h)
    int initialRays = 120;        ///< uniformly spaced headings to start with (the headings at rest are added)
    /// Tolerances of Newton's final shots and of the returned paths (absTol relative to |B − A|),
    /// and the step limit of every integration.
    Tolerances fine{1e-12, 1e-13, 20000};
    int pathSamples = 400;        ///< of each returned extremal; 0 for none
    /// Headings to trace besides the uniform ones and those at rest (e.g. the grid's initial heading).
    std::vector<double> extraHeadings;
    /// Only headings within this window are traced (the whole circle when width ≥ 2π): [centre ± width/2].
    double windowCentre = 0.0, windowWidth = kTwoPi;
    const std::atomic<bool>* cancel = nullptr;
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
    FrontTuning tuning;
};

/// The search's findings. Its certificate: every cell of the front with t < certifiedUpTo was
/// either excluded by the cell test (the target keeps farther from its image than the image's
/// error bound, FrontTuning and boundCell) or holds one of the roots found, in a cell where the
/// front does not fold. So no extremal through both points with a time below certifiedUpTo is
/// missing from `found` (nor among the rejected ones), under the cell test's assumption on the
/// second derivatives and the wind bound of the pruning radius.
struct FrontResult {
    std::vector<Extremal> found;  ///< extremals A → B (paths from A even for a backward search), in root order
    int rejectedMargin = 0;       ///< roots that violate the minimum principle (V + w·e_β ≤ 0 somewhere)
    int rays = 0;                 ///< rays traced
    int failedRays = 0;           ///< rays whose integration failed
    int newtonSolves = 0;
    std::int64_t steps = 0;       ///< integration steps of every ray and Newton solve together (SearchBudget::steps)
    double certifiedUpTo = 0.0;   ///< h (see above); the horizon when nothing was left unresolved
    double resolution = 0.0;      ///< the largest error bound of a cell holding a root: how well the front is known where it meets the target (km)
    bool cut = false;             ///< a budget or the deadline ended the search with work left
    bool timedOut = false;        ///< the deadline (the last guard) did
    bool cancelled = false;
};

/// Runs the search on the pool (the result does not depend on its number of threads). The rays
/// leave the origin at the scenario's departure time; a backward search (whose clock would be the
/// unknown arrival time) is for stationary winds only and throws std::logic_error otherwise.
FrontResult searchFront(const Scenario& scenario, const FrontRequest& request, TaskPool& pool);

/// The headings at which Zermelo's equation is at rest at p, dβ/dt = 0: the roots on [0, 2π) of
/// v_x sin²β + (u_x − v_y) sin β cos β − u_y cos²β, in closed form (up to four; none when the
/// wind has no gradient at p, where every heading is at rest). Along a wind u(y), v = 0 the
/// headings ±π/2 stay at rest the whole way: those extremals are straight in heading.
std::vector<double> headingsAtRest(const Mat2& jacobian);

} // namespace zermelo::detail
