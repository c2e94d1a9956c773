/// Families of extremals, wavefronts (isochrones) and the time-to-go map, sampled for drawing.
#pragma once

#include "zermelo/scenario.hpp"
#include "zermelo/solution.hpp"

#include <atomic>
#include <optional>
#include <vector>

namespace zermelo {

/// One member of a family: its defining heading and its sampled path.
/// For the backward family into B: heading = β_B, path[k].t = time-to-go (0 at B) and path[0] is B.
/// For the forward fan from A: heading = β_A, path[k].t = time since A and path[0] is A.
struct FamilyMember {
    double heading = 0.0;
    std::vector<PathSample> path;
};

/// A family of extremals ordered by heading over [0, 2π), so neighbours are adjacent members.
struct Family {
    double duration = 0.0; ///< time span of the members (h)
    std::vector<FamilyMember> members;
};

/// Options of backwardFamily / forwardFan. count in [1, 100000], samples in [2, 100000] and
/// count × samples ≤ 5e7; otherwise std::invalid_argument.
struct FamilyOptions {
    int count = 360;         ///< members, uniformly spaced headings
    int samples = 200;       ///< samples per member, uniform in time over [0, duration]
    double duration = 1.0;   ///< h, > 0
    std::optional<Box> bounds; ///< members stop where they leave this box (the first sample outside is kept)
    double relTol = 1e-8;
    double absTol = 1e-10;
    std::size_t maxSteps = 100000;
    const std::atomic<bool>* cancel = nullptr; ///< when set and true, returns what is done so far
};

/// The backward family of extremals into the target (the optimal synthesis), one per β_B.
/// Calm and uniform wind use straight lines and the linear shear its closed form (MATH.md); other
/// fields are integrated. Throws std::invalid_argument for an invalid scenario (validateScenario)
/// or options. When cancelled, returns the members finished so far in heading order (a prefix).
Family backwardFamily(const Scenario& scenario, const FamilyOptions& options);

/// The forward fan of extremals from the start, one per β_A.
Family forwardFan(const Scenario& scenario, const FamilyOptions& options);

/// The points of a family at one time, in heading order. The front is broken into several
/// polylines where members stop early or neighbours separate by more than maxGap (km).
struct Wavefront {
    double time = 0.0;
    std::vector<std::vector<Vec2>> segments;
};

/// Wavefronts of a family at the given times (each 0 ≤ τ ≤ family.duration), one per time, in order.
/// Positions are interpolated linearly in time between samples. maxGap ≤ 0 (or not finite) disables
/// the gap test. When the family goes all the way round and nothing breaks the front, it is one
/// closed polyline (the first point repeated at the end). A segment may be a single point. A time
/// that no member reaches gives a front with no segments.
std::vector<Wavefront> wavefronts(const Family& family, const std::vector<double>& times, double maxGap);

/// A regular grid over a box: nx × ny cell centres.
struct GridSpec {
    Box box;
    int nx = 64;
    int ny = 64;
    Vec2 cellCentre(int i, int j) const
    {
        return {box.xMin + (i + 0.5) * box.width() / nx, box.yMin + (j + 0.5) * box.height() / ny};
    }
};

/// T(x, y): the least time-to-go over the backward extremals into B; NaN where no extremal
/// reaches the cell within the horizon. values[j * nx + i] belongs to cellCentre(i, j).
struct TimeToGoMap {
    GridSpec grid;
    double horizon = 0.0;
    std::vector<double> values;
    double at(int i, int j) const { return values[static_cast<std::size_t>(j) * grid.nx + i]; }
    bool complete = true; ///< false when cancelled before the end
};

/// Options of timeToGoMap. headings in [3, 100000], samples in [2, 100000], horizon ≥ 0.
struct MapOptions {
    /// h; 0 picks the time to cross the box at airspeed, times 3 (the box diagonal, or the distance
    /// from B to the farthest corner when that is longer, divided by V)
    double horizon = 0.0;
    /// backward extremals used, uniformly spaced in β_B; more are inserted between neighbours that
    /// separate by more than 5 % of the box diagonal inside the box (up to 64-fold in heading, at
    /// most four times as many in all)
    int headings = 720;
    int samples = 400;       ///< samples per extremal
    const std::atomic<bool>* cancel = nullptr;
};

/// The time-to-go map on a grid (throws std::invalid_argument for a bad grid: non-positive or
/// more than 4096 cells a side, or an invalid box; also for an invalid scenario or options).
/// Between neighbouring extremals and samples T is interpolated linearly over triangles and the
/// least value kept; accurate to O(spacing²) where T is smooth, e.g. to ~1e-4 relative for the
/// linear shear on [−2, 2]² with the defaults. Extremals are followed until they leave the box
/// grown by three times its size on every side. When cancelled, complete is false and the values
/// are NaN.
TimeToGoMap timeToGoMap(const Scenario& scenario, const GridSpec& grid, const MapOptions& options = {});

} // namespace zermelo
