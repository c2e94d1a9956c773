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

struct FamilyOptions {
    int count = 360;         ///< members, uniformly spaced headings
    int samples = 200;       ///< samples per member, uniform in time over [0, duration]
    double duration = 1.0;   ///< h, > 0
    std::optional<Box> bounds; ///< members stop where they leave this box
    double relTol = 1e-8;
    double absTol = 1e-10;
    std::size_t maxSteps = 100000;
    const std::atomic<bool>* cancel = nullptr; ///< when set and true, returns what is done so far
};

/// The backward family of extremals into the target (the optimal synthesis), one per β_B.
Family backwardFamily(const Scenario& scenario, const FamilyOptions& options);

/// The forward fan of extremals from the start, one per β_A.
Family forwardFan(const Scenario& scenario, const FamilyOptions& options);

/// The points of a family at one time, in heading order. The front is broken into several
/// polylines where members stop early or neighbours separate by more than maxGap (km).
struct Wavefront {
    double time = 0.0;
    std::vector<std::vector<Vec2>> segments;
};

/// Wavefronts of a family at the given times (each 0 ≤ τ ≤ family.duration).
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

struct MapOptions {
    double horizon = 0.0;    ///< h; 0 picks the time to cross the box at airspeed, times 3
    int headings = 720;      ///< backward extremals used
    int samples = 400;       ///< samples per extremal
    const std::atomic<bool>* cancel = nullptr;
};

/// The time-to-go map on a grid (throws std::invalid_argument for a bad grid: non-positive or
/// more than 4096 cells a side, or an invalid box).
TimeToGoMap timeToGoMap(const Scenario& scenario, const GridSpec& grid, const MapOptions& options = {});

} // namespace zermelo
