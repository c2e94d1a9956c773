// Whether no-fly zones wall in B or A: connected free cells of a fine grid over the zones
// (core/MATH.md § No-fly zones on the grid).
#include "zermelo/value/enclosure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>
#include <vector>

namespace zermelo {

namespace {

/// The free cells of a grid over the zones, labelled by the region (4- and diagonally connected
/// through clear segments) they belong to; label 0 is the region of the grid's rim, −1 a cell in
/// a zone.
class FreeRegions {
public:
    FreeRegions(const Scenario& scenario, int cells)
        : m_zones(scenario.obstacles), m_tolerance(obstacleTolerance(scenario.obstacles, scenario.start, scenario.target))
    {
        const Box b = m_zones.bounds();
        const double extent = std::max({b.width(), b.height(), 1e-9});
        m_h = extent / std::max(cells - 8, 8);
        m_nx = static_cast<int>(std::ceil(b.width() / m_h)) + 8;
        m_ny = static_cast<int>(std::ceil(b.height() / m_h)) + 8;
        m_x0 = 0.5 * (b.xMin + b.xMax) - 0.5 * m_nx * m_h;
        m_y0 = 0.5 * (b.yMin + b.yMax) - 0.5 * m_ny * m_h;
        clearances();
        label();
    }

    /// The labels of the regions p joins (empty when undecided), or {0} outside the grid.
    std::vector<int> regionsOf(const Vec2& p) const
    {
        const double fx = (p.x() - m_x0) / m_h - 0.5, fy = (p.y() - m_y0) / m_h - 0.5;
        if (!(fx >= 1.0 && fy >= 1.0 && fx <= m_nx - 2.0 && fy <= m_ny - 2.0))
            return {0}; // on or past the rim, which is free and joined all round
        const int ci = static_cast<int>(std::lround(fx)), cj = static_cast<int>(std::lround(fy));
        std::vector<int> out;
        for (const int radius : {2, 4}) {
            for (int j = std::max(0, cj - radius); j <= std::min(m_ny - 1, cj + radius); ++j)
                for (int i = std::max(0, ci - radius); i <= std::min(m_nx - 1, ci + radius); ++i) {
                    const int l = m_label[index(i, j)];
                    if (l < 0 || std::find(out.begin(), out.end(), l) != out.end())
                        continue;
                    const Vec2 q = centre(i, j);
                    if (m_clearance[index(i, j)] > (q - p).norm() || m_zones.segmentClear(p, q, m_tolerance))
                        out.push_back(l);
                }
            if (!out.empty())
                break;
        }
        return out;
    }

private:
    std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * m_nx + i; }
    Vec2 centre(int i, int j) const { return {m_x0 + (i + 0.5) * m_h, m_y0 + (j + 0.5) * m_h}; }

    /// Each centre's clearance over the zones within two cells of it (+∞ farther).
    void clearances()
    {
        m_clearance.assign(static_cast<std::size_t>(m_nx) * m_ny, std::numeric_limits<double>::infinity());
        const double reach = 2.0 * m_h;
        for (const ObstacleShape& shape : m_zones.shapes) {
            Obstacles one;
            one.shapes = {shape};
            const Box b = one.bounds();
            const int i0 = std::max(0, static_cast<int>(std::floor((b.xMin - reach - m_x0) / m_h)));
            const int i1 = std::min(m_nx - 1, static_cast<int>(std::ceil((b.xMax + reach - m_x0) / m_h)));
            const int j0 = std::max(0, static_cast<int>(std::floor((b.yMin - reach - m_y0) / m_h)));
            const int j1 = std::min(m_ny - 1, static_cast<int>(std::ceil((b.yMax + reach - m_y0) / m_h)));
            for (int j = j0; j <= j1; ++j)
                for (int i = i0; i <= i1; ++i) {
                    double& c = m_clearance[index(i, j)];
                    c = std::min(c, shapeClearance(shape, centre(i, j)));
                }
        }
    }

    /// Two free neighbours are joined where the segment between them is clear (certainly so where
    /// either centre's clearance exceeds its length).
    bool joined(std::size_t a, std::size_t b, const Vec2& pa, const Vec2& pb, double length) const
    {
        return m_clearance[a] > length || m_clearance[b] > length || m_zones.segmentClear(pa, pb, m_tolerance);
    }

    /// Flood fill from the rim (label 0), then every other free cell not yet labelled.
    void label()
    {
        const std::size_t n = static_cast<std::size_t>(m_nx) * m_ny;
        m_label.assign(n, -2);
        for (std::size_t c = 0; c < n; ++c)
            if (m_clearance[c] < -m_tolerance)
                m_label[c] = -1;
        std::vector<std::size_t> stack;
        int next = 0;
        const auto fill = [&](std::size_t seed) {
            m_label[seed] = next;
            stack.push_back(seed);
            while (!stack.empty()) {
                const std::size_t c = stack.back();
                stack.pop_back();
                const int i = static_cast<int>(c % m_nx), j = static_cast<int>(c / m_nx);
                for (int dj = -1; dj <= 1; ++dj)
                    for (int di = -1; di <= 1; ++di) {
                        const int oi = i + di, oj = j + dj;
                        if ((di == 0 && dj == 0) || oi < 0 || oj < 0 || oi >= m_nx || oj >= m_ny)
                            continue;
                        const std::size_t o = index(oi, oj);
                        if (m_label[o] != -2 || !joined(c, o, centre(i, j), centre(oi, oj), m_h * std::hypot(di, dj) * 1.0001))
                            continue;
                        m_label[o] = next;
                        stack.push_back(o);
                    }
            }
            ++next;
        };
        fill(0); // a corner of the rim: the rim lies four cells outside every zone
        for (std::size_t c = 0; c < n; ++c)
            if (m_label[c] == -2)
                fill(c);
    }

    const Obstacles& m_zones;
    double m_tolerance;
    double m_h = 1.0, m_x0 = 0.0, m_y0 = 0.0;
    int m_nx = 0, m_ny = 0;
    std::vector<double> m_clearance;
    std::vector<int> m_label;
};

} // namespace

std::optional<Diagnostic> enclosedByObstacles(const Scenario& scenario, int cells)
{
    if (scenario.obstacles.empty() || validateObstacles(scenario.obstacles) || !isFinite(scenario.start) || !isFinite(scenario.target))
        return std::nullopt;
    const double tolerance = obstacleTolerance(scenario.obstacles, scenario.start, scenario.target);
    if (scenario.obstacles.inside(scenario.start, tolerance) || scenario.obstacles.inside(scenario.target, tolerance))
        return std::nullopt; // refused by validateScenario with its own reason
    if (scenario.obstacles.segmentClear(scenario.start, scenario.target, tolerance))
        return std::nullopt;
    // Each cell's clearance costs a distance to every edge of the zones near it: past kWork in all,
    // the cells are fewer.
    double edges = 0.0;
    for (const ObstacleShape& shape : scenario.obstacles.shapes)
        edges += std::holds_alternative<CircleZone>(shape) ? 1.0 : static_cast<double>(std::get<PolygonZone>(shape).vertices.size());
    constexpr double kWork = 4e8;
    const int affordable = static_cast<int>(std::sqrt(kWork / edges));
    const FreeRegions regions(scenario, std::clamp(std::min(cells, affordable), 32, 4096));
    const std::vector<int> a = regions.regionsOf(scenario.start), b = regions.regionsOf(scenario.target);
    if (a.empty() || b.empty())
        return std::nullopt;
    for (const int l : a)
        if (std::find(b.begin(), b.end(), l) != b.end())
            return std::nullopt;
    if (std::find(b.begin(), b.end(), 0) == b.end())
        return Diagnostic(DiagnosticCode::TargetEnclosed);
    return Diagnostic(DiagnosticCode::StartEnclosed);
}

} // namespace zermelo
