/// The time-to-go map T(x, y) to the target on a grid, from the backward extremals into B, and its
/// isochrones.
#pragma once

#include "zermelo/value/contour.hpp"
#include "zermelo/base/scenario.hpp"

#include <atomic>
#include <vector>

namespace zermelo {

/// The most cells a side a time-to-go grid may have (timeToGoMap, gridTimeToGoMap).
inline constexpr int kMaxMapGridSide = 4096;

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

/// One level of a function sampled at the cell centres of `grid` (values[j·nx + i]), by
/// marching squares (isoline) through those centres.
Isoline isolineOnCells(const std::vector<double>& values, const GridSpec& grid, double level);

/// T(x, y): the least time-to-go over the backward extremals into B (or, MapDirection::FromStart,
/// the least time from A over the extremals from A); NaN where no extremal reaches the cell within
/// the horizon. values[j * nx + i] belongs to cellCentre(i, j).
struct TimeToGoMap {
    GridSpec grid;
    double horizon = 0.0;
    std::vector<double> values;
    /// The estimated error of each value (h), same indexing: the difference from the same fan
    /// sampled half as finely in time and in heading (and refined where its neighbours part by
    /// twice the distance), which bounds the error of a second-order
    /// interpolation about three times over where T is smooth; NaN where the value is NaN, or
    /// where the coarser fan has none (a cell at the edge of what the fan covers). Among no-fly
    /// zones the grid's stated resolution at the cell instead (timeToGoMap). Empty unless
    /// MapOptions::estimateError.
    std::vector<double> error;
    double at(int i, int j) const { return values[static_cast<std::size_t>(j) * grid.nx + i]; }
    double errorAt(int i, int j) const { return error[static_cast<std::size_t>(j) * grid.nx + i]; }
    bool complete = true; ///< false when cancelled before the end
};

/// Which value function a map holds.
enum class MapDirection {
    ToTarget, ///< the time to go to B: the fan of backward extremals into B
    FromStart ///< the time from A: the fan of extremals from A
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
    MapDirection direction = MapDirection::ToTarget;
    /// Also estimate each cell's error (TimeToGoMap::error): the fan once more at half the samples
    /// and headings, about half as much work again.
    bool estimateError = false;
    const std::atomic<bool>* cancel = nullptr;
};

/// The time-to-go map on a grid (throws DiagnosticError, an std::invalid_argument, for a bad grid:
/// non-positive or more than kMaxMapGridSide cells a side, or an invalid box; also for an invalid scenario or
/// options). MapDirection::FromStart takes a wind that changes with time: the rays leave A at
/// scenario.depart, each value is the time after it (T(A → x), the earliest arrival at x); the
/// time to go to B depends on when the airship is at x there and is refused (WindNotStationary).
/// Between neighbouring extremals and samples T is interpolated linearly over triangles and the
/// least value kept over every sheet of the fan (so the map is right past its caustics); accurate
/// to O(spacing²) where T is smooth. The samples are uniform in time, so near the fan's origin,
/// where T is small, the relative error would grow: the fan is traced again over an eighth of the
/// horizon, and again over an eighth of that, each finer pass giving the cells it covers well
/// (T below 90 % of its horizon). Extremals are followed until they leave the box grown by three
/// times its size on every side. When cancelled, complete is false and the values are NaN.
///
/// With no-fly zones (scenario.obstacles) the free extremals of the fan would cross them, so the
/// map is the grid solver's instead (gridMap in grid_solver.hpp: Dijkstra over straight segments
/// that avoid the zones, on the view grown by a quarter on every side:
/// core/MATH.md § No-fly zones on the grid): NaN inside a zone and wherever no way round the
/// zones is found (a region they wall in), larger values in the shadows behind them; values past
/// the horizon NaN as above; the headings and samples are not used. Its error
/// (MapOptions::estimateError) is the grid's stated resolution at each cell: the directional error
/// of the cell's chain of segments, two cells at its slowest ground speed, and the change on the
/// grid of half as many cells; first order in the cell size where the fan's map is second order,
/// so it is wider.
TimeToGoMap timeToGoMap(const Scenario& scenario, const GridSpec& grid, const MapOptions& options = {});

/// The isochrones of a map: about `count` round levels (niceLevels) below its largest finite
/// time, each traced by marching squares through the cell centres. Stops early, with the levels
/// traced so far, when cancel is set and true.
std::vector<Isoline> isochrones(const TimeToGoMap& map, int count, const std::atomic<bool>* cancel = nullptr);

} // namespace zermelo
