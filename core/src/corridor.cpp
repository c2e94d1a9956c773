// The near-optimal corridor (corridor.hpp): two grid value functions summed, and its contours by
// marching squares.
#include "zermelo/corridor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

namespace zermelo {

namespace {

constexpr int kMaxNodesPerSide = 1024; // as gridValueFunction allows

/// The solver's grid: the view grown by `margin` of its size on every side and taking in A and B
/// with two stencil reaches around them, in whole cells of the view's spacing (so that the view's
/// cell centres are nodes) where that fits in kMaxNodesPerSide, coarser otherwise.
GridSpec solverGrid(const Scenario& scenario, const GridSpec& view, double margin, int stencilRadius)
{
    const double hx = view.box.width() / view.nx, hy = view.box.height() / view.ny;
    const double rx = 2.0 * stencilRadius * hx, ry = 2.0 * stencilRadius * hy;
    const Vec2 &A = scenario.start, &B = scenario.target;
    const double x0 = std::min({view.box.xMin - margin * view.box.width(), A.x() - rx, B.x() - rx});
    const double x1 = std::max({view.box.xMax + margin * view.box.width(), A.x() + rx, B.x() + rx});
    const double y0 = std::min({view.box.yMin - margin * view.box.height(), A.y() - ry, B.y() - ry});
    const double y1 = std::max({view.box.yMax + margin * view.box.height(), A.y() + ry, B.y() + ry});
    const int left = static_cast<int>(std::ceil((view.box.xMin - x0) / hx)), right = static_cast<int>(std::ceil((x1 - view.box.xMax) / hx));
    const int below = static_cast<int>(std::ceil((view.box.yMin - y0) / hy)), above = static_cast<int>(std::ceil((y1 - view.box.yMax) / hy));
    const double fx = std::ceil((view.nx + left + right) / static_cast<double>(kMaxNodesPerSide));
    const double fy = std::ceil((view.ny + below + above) / static_cast<double>(kMaxNodesPerSide));
    GridSpec grid;
    grid.box = {view.box.xMin - left * hx, view.box.xMax + right * hx, view.box.yMin - below * hy, view.box.yMax + above * hy};
    grid.nx = std::max(2, static_cast<int>(std::ceil((view.nx + left + right) / fx)));
    grid.ny = std::max(2, static_cast<int>(std::ceil((view.ny + below + above) / fy)));
    return grid;
}

void requireInput(const Scenario& scenario, const GridSpec& grid, const CorridorOptions& options)
{
    if (const auto problem = validateScenario(scenario))
        throw DiagnosticError(*problem);
    if (grid.nx < 2 || grid.ny < 2 || grid.nx > kMaxNodesPerSide || grid.ny > kMaxNodesPerSide)
        throw DiagnosticError(Diagnostic(DiagnosticCode::GridNodes, {std::int64_t{kMaxNodesPerSide}}));
    if (!grid.box.valid())
        throw DiagnosticError(Diagnostic(DiagnosticCode::MapGridBox));
    if (!(options.margin >= 0.0 && options.margin <= 2.0))
        throw DiagnosticError(Diagnostic(DiagnosticCode::CorridorMargin, {2.0}));
    for (const double f : options.fractions)
        if (!(f > 0.0 && f <= 10.0))
            throw DiagnosticError(Diagnostic(DiagnosticCode::CorridorFractions, {10.0}));
    if (!std::isnan(options.optimalTime) && !(options.optimalTime > 0.0 && std::isfinite(options.optimalTime)))
        throw DiagnosticError(Diagnostic(DiagnosticCode::CorridorOptimalTime));
}

} // namespace

Corridor nearOptimalCorridor(const Scenario& scenario, const GridSpec& grid, const CorridorOptions& options)
{
    requireInput(scenario, grid, options);
    const GridSpec solver = solverGrid(scenario, grid, options.margin, options.solver.stencilRadius);
    // The two value functions are independent: one on a thread of its own, one here.
    ValueGrid from;
    std::exception_ptr failure;
    std::thread worker([&] {
        try {
            from = gridValueFunction(scenario, solver, GridDirection::FromStart, options.solver);
        } catch (...) {
            failure = std::current_exception();
        }
    });
    ValueGrid to;
    try {
        to = gridValueFunction(scenario, solver, GridDirection::ToTarget, options.solver);
    } catch (...) {
        worker.join();
        throw;
    }
    worker.join();
    if (failure)
        std::rethrow_exception(failure);

    Corridor out;
    out.grid = grid;
    const std::size_t cells = static_cast<std::size_t>(grid.nx) * grid.ny;
    out.extra.assign(cells, kNaN);
    out.fromStart.assign(cells, kNaN);
    out.toTarget.assign(cells, kNaN);
    out.complete = from.complete && to.complete;
    if (!out.complete)
        return out;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t n = 0; n < from.values.size(); ++n)
        if (std::isfinite(from.values[n]) && std::isfinite(to.values[n]))
            best = std::min(best, from.values[n] + to.values[n]);
    if (!std::isfinite(best))
        return out; // no node lies on a way from A to B
    out.gridOptimum = best;
    out.optimalTime = std::isnan(options.optimalTime) ? best : options.optimalTime;
    out.resolution = out.gridOptimum - out.optimalTime;
    for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i) {
            const Vec2 p = grid.cellCentre(i, j);
            const auto c = static_cast<std::size_t>(j) * grid.nx + i;
            out.fromStart[c] = from.sample(p);
            out.toTarget[c] = to.sample(p);
            out.extra[c] = out.fromStart[c] + out.toTarget[c] - out.optimalTime; // NaN where either is
        }
    for (const double f : options.fractions)
        out.contours.push_back({f, f * out.optimalTime, isolineOnCells(out.extra, grid, f * out.optimalTime).lines});
    return out;
}

} // namespace zermelo
