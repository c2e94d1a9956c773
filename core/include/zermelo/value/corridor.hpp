/// The corridor of near-optimal paths: the extra time of the best path through each point.
#pragma once

#include "zermelo/flights/families.hpp"
#include "zermelo/value/time_to_go_map.hpp"
#include "zermelo/base/scenario.hpp"

#include <vector>

namespace zermelo {

/// Options of nearOptimalCorridor().
struct CorridorOptions {
    /// Contour levels as fractions of the optimal time: extra(x) = fraction · T*. Each in (0, 10].
    std::vector<double> fractions{0.01, 0.05, 0.10};
    /// T* (h), e.g. the solver's travelTime. NaN (the default) takes the maps' own optimum, the
    /// least T(A→x) + T(x→B) over the cell centres.
    double optimalTime = kNaN;
    /// Of both fans (timeToGoMap: headings, samples, cancellation; the direction is set by the
    /// corridor).
    MapOptions fan;
};

/// One contour of the corridor: the polylines where extra(x) = level.
struct CorridorContour {
    double fraction = 0.0; ///< of T*
    double level = 0.0;    ///< h
    /// Joined polylines through the view's cell centres' grid (marching squares, saddles resolved by
    /// the cell's mean); a closed one repeats its first point at the end. Cells with a corner
    /// without a value are skipped, so a contour may end at the edge of the region with values.
    std::vector<std::vector<Vec2>> lines;
};

/// The near-optimal corridor: extra(x) = T(A→x) + T(x→B) − T*, the least extra time of a flight
/// A → B made to pass through x, from the two value functions on the view's grid: the fan of
/// extremals from A (timeToGoMap, MapDirection::FromStart) and the fan into B (ToTarget), each the
/// least time over every sheet of its fan; where extra(x) ≤ p·T* a pilot may stray to x and lose at
/// most the fraction p.
///
/// With no-fly zones both maps are the grid solver's (timeToGoMap among zones), whose paths avoid
/// the zones: a cell inside a zone has no value in either, so it is never in the corridor, and the
/// corridor bends round the zones as the paths do; its accuracy is then the grid's (first order).
///
/// Accuracy: each map is second order in its fan's spacing (about 1e-4 of the time, see
/// timeToGoMap), so extra is within that of the exact one at every cell centre, and about zero
/// along the optimal path. `resolution` is the maps' best over T*: how far the nearest cell
/// centres of the optimal path lie above it (0 when T* is the maps' own optimum).
struct Corridor {
    GridSpec grid;                  ///< the view's grid: values at its cell centres
    std::vector<double> extra;      ///< h, extra[j·nx + i]; NaN where either value function has none
    std::vector<double> fromStart;  ///< T(A→x) (h), same indexing
    std::vector<double> toTarget;   ///< T(x→B) (h)
    double optimalTime = kNaN;      ///< the T* the extra is measured from (h)
    double gridOptimum = kNaN;      ///< min over the cell centres of T(A→x) + T(x→B) (h)
    double resolution = kNaN;       ///< gridOptimum − optimalTime (h), ≥ 0 up to the maps' error when T* is exact
    std::vector<CorridorContour> contours; ///< one per fraction, in the order given
    bool complete = true;           ///< false when cancelled (then all NaN, no contours)
    double at(int i, int j) const { return extra[static_cast<std::size_t>(j) * grid.nx + i]; }
};

/// The corridor over the view `grid` (nx, ny in [2, kMaxMapGridSide], a valid box). Throws
/// DiagnosticError (a std::invalid_argument) for an invalid scenario, grid or options.
Corridor nearOptimalCorridor(const Scenario& scenario, const GridSpec& grid, const CorridorOptions& options = {});

} // namespace zermelo
