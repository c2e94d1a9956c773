/// The value function of Zermelo's problem on a grid, by Dijkstra over straight segments: an
/// independent global check of the extremal search that knows nothing of Zermelo's equation.
#pragma once

#include "zermelo/value/time_to_go_map.hpp"
#include "zermelo/base/scenario.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

namespace zermelo {

/// Options of the grid solver.
/// The most nodes a side of a grid of the value function.
inline constexpr int kMaxGridNodesPerSide = 1024;

struct GridSolverOptions {
    /// The stencil: every primitive offset (i, j) with max(|i|, |j|) ≤ radius links a node to
    /// another (48 directions for 4, at most 14 degrees apart, next to the axes; 80 for 5). Where
    /// the wind is faster than 1.5·V only the directions inside the narrow cone it leaves are
    /// tried, from a stencil of radius 8, 12 or 16, the wider the narrower the cone. Larger radii
    /// resolve directions better and cost more; in [2, 8].
    int stencilRadius = 4;
    /// The work bound of the grid in time (a wind that changes with time): the most Runge–Kutta
    /// steps its segments take in one search; past it the search stops and reports an incomplete
    /// result (GridRoute::workCut). A grid of 200 cells a side takes about two million where the
    /// wind changes slowly against a segment's flight; one that changes much faster takes up to
    /// 1024 steps a segment.
    std::int64_t timeSteps = 8'000'000;
    const std::atomic<bool>* cancel = nullptr;
    /// When set and passed, the solver stops and reports an incomplete result.
    std::optional<std::chrono::steady_clock::time_point> deadline;
};

/// Which value function: the least time to go to the target B, T(x → B), or the least time from
/// the start A, T(A → x). In a wind that changes with time only FromStart is defined (the time
/// from A departing at the scenario's clock time t0); the time to go to B would depend on the
/// arrival time as well.
enum class GridDirection { ToTarget, FromStart };

/// A value function sampled at the nodes of a grid (its cell centres, GridSpec::cellCentre).
///
/// How it is computed (core/MATH.md § The grid scheme): the nodes form a graph whose edges are
/// the straight segments between a node and the nodes at the stencil's offsets. Along a segment
/// with unit direction e the airship holds the heading that cancels the cross wind, so its ground
/// speed is g = w·e + √(V² − (w×e)²); the segment is infeasible where |w×e| ≥ V or g ≤ 0 at
/// any of its three Simpson nodes (its ends and its midpoint), and otherwise takes ∫ ds / g by
/// Simpson's rule. The end point (B, or A) is linked to every node within the stencil's reach by
/// a segment of its own. Dijkstra's algorithm then gives, at every node, the least time over
/// all chains of segments: a time that can really be flown, so an upper bound of the optimum (to
/// the quadrature's accuracy, O(h⁴)) that converges to it as the grid and the stencil refine. Its
/// error is the stencil's directional error (a path whose direction lies between two stencil
/// directions is flown as a zig-zag of the two, up to 1/cos(γ/2) − 1 = 0.75 % slower in calm
/// air for radius 4) plus the error of following a curved path by chords of a few cells.
/// Paths that leave the grid are not seen: the value is then too large or missing.
///
/// In a wind that changes with time (FromStart only) the same graph is searched by Dijkstra in
/// time (core/MATH.md § The grid in time): a node's value is the least time after the departure
/// t0 at which a chain of segments from A reaches it, each segment flown from the clock time its
/// first node is reached, dτ/ds = 1/g(x(s), t0 + τ) integrated by the classical Runge–Kutta method
/// (one step per segment, two for the links to the end points, halved where the wind changes fast
/// against the step), infeasible where the wind leaves no way at any evaluation.
struct ValueGrid {
    GridSpec grid;
    GridDirection direction = GridDirection::ToTarget;
    std::vector<double> values; ///< values[j·nx + i] at cellCentre(i, j) (h); NaN: no way found
    bool complete = true;       ///< false when cancelled or past the deadline (values then partial)
    double at(int i, int j) const { return values[static_cast<std::size_t>(j) * grid.nx + i]; }
    /// Bilinear interpolation between the four surrounding nodes (clamped to the grid); NaN when
    /// one of them has no value.
    double sample(const Vec2& p) const;
};

/// The value function on `grid` (nx, ny in [2, 2048], a valid box). The end point need not lie
/// inside the grid, but only nodes within the stencil's reach of it are linked to it. Throws
/// std::invalid_argument for an invalid scenario, grid or options, and (WindNotStationary) for
/// ToTarget in a wind that changes with time.
ValueGrid gridValueFunction(const Scenario& scenario, const GridSpec& grid, GridDirection direction,
                            const GridSolverOptions& options = {});

/// The grid's answer for A → B: its best chain of segments and that chain's time.
struct GridRoute {
    bool found = false;
    bool complete = true;         ///< false when cancelled, past the deadline, or past the work bound (workCut)
    bool workCut = false;         ///< the grid in time stopped at GridSolverOptions::timeSteps
    double time = kNaN;           ///< h, an upper bound of the optimal time (to quadrature accuracy)
    /// h: stated accuracy, time − T* ≤ resolution: routeResolution of the route plus how much
    /// slower the same search is on a grid of half as many cells (all of `time` where that one
    /// finds no way)
    double resolution = kNaN;
    double initialHeading = kNaN; ///< β at A of the grid's path (the heading flown on its first stretch)
    std::vector<Vec2> path;       ///< A, the nodes passed, B
    /// In a wind that changes with time: the time after the departure at which the route passes
    /// each point of path (0 at A, `time` at B), h; empty for a stationary wind.
    std::vector<double> times;
    GridSpec grid;                ///< the grid used
    /// When no way is found (found false, complete true) in a scenario with no-fly zones: why, where
    /// the zones wall B or A in (TargetEnclosed, StartEnclosed: enclosedByObstacles); nullopt
    /// otherwise (the wind leaves no way, or the way leaves the grid).
    std::optional<Diagnostic> reason;
};

/// Options of gridRoute: the grid is laid automatically over A, B and `include` (e.g. the best
/// extremal found so far) with a margin of half its size on every side, `cells` nodes along its
/// longer side, square cells.
struct GridRouteOptions {
    int cells = 200;
    std::vector<Vec2> include;
    GridSolverOptions solver;
};

/// The least time A → B over the chains of segments of an automatic grid (see ValueGrid), from A at
/// the scenario's departure time t0: in a wind that changes with time by Dijkstra in time, the
/// nodes settled in the order of their times until none pending can improve on the best arrival
/// at B (a flyable route, so again an upper bound of the optimum). Throws std::invalid_argument
/// for an invalid scenario or options.
GridRoute gridRoute(const Scenario& scenario, const GridRouteOptions& options = {});

/// The stated accuracy of the grid time of a route (A, the nodes passed, B) on cells of size h:
/// over every segment, the stencil's directional error in the wind at its midpoint (how much
/// slower the zig-zag of the two stencil directions beside it is than a straight flight in a
/// direction between them: up to 1/cos(γ/2) − 1 for a gap γ in calm air, more where the wind is
/// strong) times the segment's time, plus two cells at the route's slowest ground speed for the
/// links to A and B and the chords across bends. Checked against the closed forms (calm, uniform,
/// linear shear, rotation) in tests/core/value/grid_solver.test.cpp.
double routeResolution(const Scenario& scenario, const std::vector<Vec2>& path, double cellSize, int stencilRadius);

/// The same for a route in a wind that changes with time: times[k] (h after the departure) is when
/// the route passes path[k], and each segment's wind is taken at its midpoint at the clock time
/// depart + (times[k − 1] + times[k])/2. With times empty (or not one per point), the stationary
/// form above.
double routeResolution(const Scenario& scenario, const std::vector<Vec2>& path, const std::vector<double>& times, double cellSize,
                       int stencilRadius);

/// The solver's grid for a view's grid: the view grown by `margin` of its size on every side (paths
/// that detour out of the view stay inside) and taking in `points` (A, B) with two stencil reaches
/// around each, in whole cells of the view's spacing (so that the view's cell centres are nodes)
/// where that fits in the solver's 1024 nodes a side, coarser otherwise.
GridSpec gridAround(const GridSpec& view, double margin, const std::vector<Vec2>& points, int stencilRadius);

/// The map of the view's cells from the grid solver in either direction: `view` is the view's
/// grid; the solver runs on gridAround(view, 0.25, {B} or {A}, radius) (ToTarget in a stationary
/// wind only, FromStart by Dijkstra in time where the wind changes with time). Each cell's value
/// is the node values interpolated bilinearly; with no-fly zones NaN in a zone, and elsewhere
/// interpolated over the surrounding nodes that have a value (those in a zone have none). NaN
/// where no way is found (and everywhere when cancelled: complete false). With `withError`,
/// TimeToGoMap::error holds each cell's stated resolution, as gridRoute states it for a route:
/// routeResolution of the chain of segments from the cell's nodes (interpolated like the values)
/// plus |T_h − T_2h|, the change of the value on the solver's grid of half as many cells (all of
/// the value where that grid has none) — a bound on the value's excess over the optimum under the
/// resolution's caveat (core/MATH.md § Accuracy and resolution). Throws like gridValueFunction.
TimeToGoMap gridMap(const Scenario& scenario, const GridSpec& view, GridDirection direction, const GridSolverOptions& options = {},
                    bool withError = false);

/// The time-to-go map of the view from the grid solver: `grid` is the view's grid; the solver runs
/// on gridAround(grid, 0.25, {B}, radius). NaN where no way to B is found. Throws like
/// gridValueFunction.
TimeToGoMap gridTimeToGoMap(const Scenario& scenario, const GridSpec& grid, const GridSolverOptions& options = {});

/// The time from A of the view's cells from the grid solver, T(A → x) (h after the departure):
/// `grid` is the view's grid; the solver runs FromStart on gridAround(grid, 0.25, {A}, radius). For
/// a stationary wind by the stationary Dijkstra, for a wind that changes with time by Dijkstra in
/// time from A departing at scenario.depart (the map a window shows as "when each point can be
/// reached"). NaN where no way from A is found (and everywhere when cancelled: complete false).
/// Throws like gridValueFunction.
TimeToGoMap gridTimeFromStartMap(const Scenario& scenario, const GridSpec& grid, const GridSolverOptions& options = {});

} // namespace zermelo
