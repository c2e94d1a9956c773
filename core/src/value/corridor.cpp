// The near-optimal corridor (corridor.hpp): the value functions of the fan from A and of the fan
// into B summed, and its contours by marching squares.
#include "zermelo/value/corridor.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <thread>

namespace zermelo {

namespace {

void requireInput(const Scenario& scenario, const GridSpec& grid, const CorridorOptions& options)
{
    if (const auto problem = validateStationaryScenario(scenario))
        throw DiagnosticError(*problem);
    if (grid.nx < 2 || grid.ny < 2 || grid.nx > kMaxMapGridSide || grid.ny > kMaxMapGridSide)
        throw DiagnosticError(Diagnostic(DiagnosticCode::MapGridSize, {std::int64_t{kMaxMapGridSide}}));
    if (!grid.box.valid())
        throw DiagnosticError(Diagnostic(DiagnosticCode::MapGridBox));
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
    MapOptions fromOptions = options.fan, toOptions = options.fan;
    fromOptions.direction = MapDirection::FromStart;
    toOptions.direction = MapDirection::ToTarget;
    fromOptions.estimateError = toOptions.estimateError = false;
    // The two fans are independent: one on a thread of its own, one here (each on its thread's pool).
    TimeToGoMap from;
    std::exception_ptr failure;
    std::thread worker([&] {
        try {
            from = timeToGoMap(scenario, grid, fromOptions);
        } catch (...) {
            failure = std::current_exception();
        }
    });
    TimeToGoMap to;
    try {
        to = timeToGoMap(scenario, grid, toOptions);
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
    for (std::size_t c = 0; c < cells; ++c)
        if (std::isfinite(from.values[c]) && std::isfinite(to.values[c]))
            best = std::min(best, from.values[c] + to.values[c]);
    if (!std::isfinite(best))
        return out; // no cell lies on a way from A to B
    out.gridOptimum = best;
    out.optimalTime = std::isnan(options.optimalTime) ? best : options.optimalTime;
    out.resolution = out.gridOptimum - out.optimalTime;
    out.fromStart = std::move(from.values);
    out.toTarget = std::move(to.values);
    for (std::size_t c = 0; c < cells; ++c)
        out.extra[c] = out.fromStart[c] + out.toTarget[c] - out.optimalTime; // NaN where either is
    for (const double f : options.fractions)
        out.contours.push_back({f, f * out.optimalTime, isolineOnCells(out.extra, grid, f * out.optimalTime).lines});
    return out;
}

} // namespace zermelo
