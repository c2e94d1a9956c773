// The search for the fastest path round no-fly zones (core/MATH.md § No-fly zones): a label-setting (A*)
// search over the sources a path can leave from (A, the zones' corners, the points of their
// boundaries), each scanned by a fan of free extremals. Not part of the public API.
#pragma once

#include "zermelo/base/scenario.hpp"
#include "zermelo/base/solution.hpp"
#include "zermelo/search/solver.hpp"

#include <cstdint>
#include <vector>

namespace zermelo::detail {

/// The work the search round the zones may do: it stops, with what it found, past either bound.
struct ZoneBudget {
    int rays = 60000;            ///< free extremals traced (each bisection step is one)
    std::int64_t steps = 6'000'000; ///< their integration steps
    int sources = 3000;          ///< sources scanned (A, corners, boundary arcs)
};

/// What the search found: the paths through A and B round the zones, fastest first (each with
/// its legs and samples), and the work it did.
struct ZoneSearchResult {
    std::vector<Extremal> paths;
    int rays = 0;
    std::int64_t steps = 0;
    int sources = 0;
    bool budgetCut = false; ///< a bound of ZoneBudget ended it before every source was scanned
    bool cancelled = false;
};

/// The search itself, for a valid scenario with at least one zone. `horizon` bounds the flight
/// time (h); `pathSamples` samples each returned path (0: none).
ZoneSearchResult searchAroundZones(const Scenario& scenario, double horizon, int pathSamples,
                                   const ZoneBudget& budget = {}, const std::atomic<bool>* cancel = nullptr);

/// The least clearance (km) of a sampled path from the zones, over its samples and the chords
/// between them: negative when it enters one.
double pathClearance(const Obstacles& zones, const std::vector<PathSample>& path);

} // namespace zermelo::detail
