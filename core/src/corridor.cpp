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
        throw std::invalid_argument("a corridor grid needs between 2 and " + std::to_string(kMaxNodesPerSide) + " cells a side");
    if (!grid.box.valid())
        throw std::invalid_argument("the box of a corridor grid must be finite with xMin < xMax and yMin < yMax");
    if (!(options.margin >= 0.0 && options.margin <= 2.0))
        throw std::invalid_argument("the margin of a corridor grid must lie in [0, 2]");
    for (const double f : options.fractions)
        if (!(f > 0.0 && f <= 10.0))
            throw std::invalid_argument("the fractions of the corridor's contours must lie in (0, 10]");
    if (!std::isnan(options.optimalTime) && !(options.optimalTime > 0.0 && std::isfinite(options.optimalTime)))
        throw std::invalid_argument("the optimal time of a corridor must be positive and finite (or NaN)");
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
        out.contours.push_back({f, f * out.optimalTime, corridorContour(out.extra, grid, f * out.optimalTime)});
    return out;
}

namespace {

/// The crossings of a level with the edges between cell centres, joined cell by cell. Edge ids:
/// 2·(j·nx + i) for the edge from centre (i, j) to (i + 1, j), that + 1 for (i, j) to (i, j + 1).
class MarchingSquares {
public:
    MarchingSquares(const std::vector<double>& values, const GridSpec& grid, double level)
        : m_v(values), m_grid(grid), m_level(level), m_adjacent(4 * static_cast<std::size_t>(grid.nx) * grid.ny, -1)
    {
    }

    std::vector<std::vector<Vec2>> run()
    {
        for (int j = 0; j + 1 < m_grid.ny; ++j)
            for (int i = 0; i + 1 < m_grid.nx; ++i)
                cell(i, j);
        return chains();
    }

private:
    double at(int i, int j) const { return m_v[static_cast<std::size_t>(j) * m_grid.nx + i]; }

    /// The crossing on an edge, always interpolated from its lower-left end.
    Vec2 point(int id) const
    {
        const int node = id / 2, i = node % m_grid.nx, j = node / m_grid.nx;
        const int i1 = id % 2 == 0 ? i + 1 : i, j1 = id % 2 == 0 ? j : j + 1;
        const double a = at(i, j), b = at(i1, j1);
        const double s = b != a ? std::clamp((m_level - a) / (b - a), 0.0, 1.0) : 0.5;
        return m_grid.cellCentre(i, j) + s * (m_grid.cellCentre(i1, j1) - m_grid.cellCentre(i, j));
    }

    void cell(int i, int j)
    {
        const std::array<double, 4> v{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}; // counter-clockwise
        if (!std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
            return;
        int code = 0;
        for (int k = 0; k < 4; ++k)
            code |= (v[static_cast<std::size_t>(k)] >= m_level ? 1 : 0) << k;
        if (code == 0 || code == 15)
            return;
        // The edge between corners k and k + 1 (bottom, right, top, left).
        const int n = j * m_grid.nx + i;
        const std::array<int, 4> edge{2 * n, 2 * (n + 1) + 1, 2 * (n + m_grid.nx), 2 * n + 1};
        const auto seg = [&](int e1, int e2) { add(edge[static_cast<std::size_t>(e1)], edge[static_cast<std::size_t>(e2)]); };
        const bool centreHigh = (v[0] + v[1] + v[2] + v[3]) / 4.0 >= m_level;
        switch (code) {
        case 1: case 14: seg(3, 0); break;
        case 2: case 13: seg(0, 1); break;
        case 3: case 12: seg(3, 1); break;
        case 4: case 11: seg(1, 2); break;
        case 6: case 9: seg(0, 2); break;
        case 7: case 8: seg(2, 3); break;
        case 5: // saddles: by the mean of the corners
            if (centreHigh) { seg(0, 1); seg(2, 3); } else { seg(3, 0); seg(1, 2); }
            break;
        case 10:
            if (centreHigh) { seg(3, 0); seg(1, 2); } else { seg(0, 1); seg(2, 3); }
            break;
        default: break;
        }
    }

    void add(int a, int b)
    {
        const int s = static_cast<int>(m_segments.size());
        m_segments.push_back({a, b});
        for (const int id : {a, b}) {
            int* slot = &m_adjacent[2 * static_cast<std::size_t>(id)];
            (slot[0] < 0 ? slot[0] : slot[1]) = s;
        }
    }

    /// The other segment at an edge, or −1.
    int other(int id, int segment) const
    {
        const int* slot = &m_adjacent[2 * static_cast<std::size_t>(id)];
        return slot[0] == segment ? slot[1] : slot[0];
    }

    std::vector<Vec2> walk(int id, int segment, std::vector<char>& used) const
    {
        std::vector<Vec2> line{point(id)};
        while (segment >= 0 && !used[static_cast<std::size_t>(segment)]) {
            used[static_cast<std::size_t>(segment)] = 1;
            const auto& [a, b] = m_segments[static_cast<std::size_t>(segment)];
            id = a == id ? b : a;
            line.push_back(point(id));
            segment = other(id, segment);
        }
        return line;
    }

    /// Open lines from their ends first, then the closed ones (which come back to their start).
    std::vector<std::vector<Vec2>> chains() const
    {
        std::vector<std::vector<Vec2>> out;
        std::vector<char> used(m_segments.size(), 0);
        for (std::size_t s = 0; s < m_segments.size(); ++s)
            for (const int id : {m_segments[s].first, m_segments[s].second})
                if (!used[s] && other(id, static_cast<int>(s)) < 0)
                    out.push_back(walk(id, static_cast<int>(s), used));
        for (std::size_t s = 0; s < m_segments.size(); ++s)
            if (!used[s])
                out.push_back(walk(m_segments[s].first, static_cast<int>(s), used));
        return out;
    }

    const std::vector<double>& m_v;
    const GridSpec& m_grid;
    double m_level;
    std::vector<std::pair<int, int>> m_segments;
    std::vector<int> m_adjacent; ///< two segment slots per edge id
};

} // namespace

std::vector<std::vector<Vec2>> corridorContour(const std::vector<double>& values, const GridSpec& grid, double level)
{
    if (values.size() != static_cast<std::size_t>(grid.nx) * grid.ny || grid.nx < 1 || grid.ny < 1)
        throw std::invalid_argument("the values of a contour must be one per cell of its grid");
    return MarchingSquares(values, grid, level).run();
}

} // namespace zermelo
