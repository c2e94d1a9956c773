// The value function on a grid: Dijkstra over straight segments (core/MATH.md § The grid scheme).
#include "zermelo/value/grid_solver.hpp"

#include "numerics/task_pool.hpp"
#include "value/grid_in_time.hpp"

#include "zermelo/base/diagnostic.hpp"
#include "zermelo/numerics/dynamics.hpp"
#include "zermelo/value/enclosure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>
#include <variant>

namespace zermelo {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Where the wind is faster than this many times V, the cone of possible ground directions is
/// narrower than ±42° and the grid uses the stencil of twice the radius inside it.
constexpr double kWideStencilWind = 1.5;
/// The radii of the wide stencils: the narrower the cone, the wider the stencil, so that about
/// three directions lie in each half of it (segments stay within 16 cells, where Simpson's rule
/// on three lattice points is still accurate).
constexpr std::array<int, 3> kWideRadii{8, 12, 16};

/// Which wide stencil (an index into kWideRadii) serves a wind of `speed` > 1.5·V.
std::size_t wideStencil(double speed, double V)
{
    const double wanted = 3.0 / std::asin(V / speed);
    std::size_t k = 0;
    while (k + 1 < kWideRadii.size() && kWideRadii[k] < wanted)
        ++k;
    return k;
}

/// One direction of the stencil: the offset in nodes and the segment it makes.
struct Direction {
    int di = 0, dj = 0;
    double angle = 0.0;  ///< atan2 of the offset, in (−π, π]
    Vec2 e, n;          ///< unit direction of the segment and its left normal
    double length = 0.0; ///< km
};

/// The primitive offsets (i, j) with max(|i|, |j|) ≤ radius (gcd(i, j) = 1: a longer offset in
/// the same direction is a chain of shorter ones).
std::vector<Direction> stencil(int radius, double hx, double hy)
{
    std::vector<Direction> out;
    for (int i = -radius; i <= radius; ++i)
        for (int j = -radius; j <= radius; ++j) {
            if ((i == 0 && j == 0) || std::gcd(i, j) != 1)
                continue;
            Direction d;
            d.di = i;
            d.dj = j;
            const Vec2 v(i * hx, j * hy);
            d.length = v.norm();
            d.e = v / d.length;
            d.n = Vec2(-d.e.y(), d.e.x());
            d.angle = std::atan2(static_cast<double>(j), static_cast<double>(i));
            out.push_back(d);
        }
    std::sort(out.begin(), out.end(), [](const Direction& a, const Direction& b) { return a.angle < b.angle; });
    return out;
}

/// The wind at a lattice point with what the inverse ground speed needs: 1/(V² − |w|²), or 0
/// where |w| is within 5 % of V (there the quotient below cancels; 1/g is then taken directly).
struct LatticeWind {
    Vec2 w;
    double inverseExcess = 0.0;
    LatticeWind() = default;
    LatticeWind(const Vec2& wind, double V) : w(wind)
    {
        const double excess = V * V - wind.squaredNorm();
        inverseExcess = std::abs(excess) > 0.1 * V * V ? 1.0 / excess : 0.0;
    }
};

/// 1/g for ground direction e: the inverse of the ground speed g = w·e + √(V² − (w·n)²) when the
/// heading cancels the cross wind, or infinity where the wind leaves no way along e. With
/// a = w·e, s = √(V² − (w·n)²): 1/(a + s) = (s − a)/(s² − a²) = (s − a)/(V² − |w|²), which needs no
/// division per direction.
inline double inverseSpeed(const LatticeWind& p, const Vec2& e, const Vec2& n, double V)
{
    const double across = p.w.dot(n);
    if (!(std::abs(across) < V))
        return kInf;
    const double along = p.w.dot(e), s = trackAirspeed(V, across);
    if (!(along + s > 1e-9 * V))
        return kInf;
    return p.inverseExcess != 0.0 ? (s - along) * p.inverseExcess : 1.0 / (along + s);
}

/// Simpson's rule for ∫ ds / g over a segment of length L from the winds at its ends and midpoint.
inline double segmentTime(const LatticeWind& w0, const LatticeWind& wm, const LatticeWind& w1, const Direction& d, double V)
{
    return d.length / 6.0 * (inverseSpeed(w0, d.e, d.n, V) + 4.0 * inverseSpeed(wm, d.e, d.n, V) + inverseSpeed(w1, d.e, d.n, V));
}

/// The time of the straight flight p0 → p1 by composite Simpson over `panels` panels, wind
/// evaluated directly; infinity where infeasible.
double straightTime(const WindField& field, double V, const Vec2& p0, const Vec2& p1, int panels)
{
    const Vec2 D = p1 - p0;
    const double L = D.norm();
    if (!(L > 0.0))
        return 0.0;
    const Vec2 e = D / L, n(-e.y(), e.x());
    double sum = 0.0;
    for (int k = 0; k <= 2 * panels; ++k) {
        const double weight = (k == 0 || k == 2 * panels) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
        const double inv = inverseSpeed(LatticeWind(field.velocity(p0 + D * (static_cast<double>(k) / (2 * panels)), kStationaryTime), V), e, n, V);
        if (!std::isfinite(inv))
            return kInf;
        sum += weight * inv;
    }
    return sum * L / (6.0 * panels);
}

/// The winds on the half lattice: node (i, j) at (2i, 2j), the midpoints of segments between.
class HalfLattice {
public:
    HalfLattice(const WindField& field, double V, const GridSpec& grid, detail::TaskPool& pool)
        : m_nx(2 * grid.nx - 1), m_ny(2 * grid.ny - 1), m_w(static_cast<std::size_t>(m_nx) * m_ny)
    {
        const double hx = 0.5 * grid.box.width() / grid.nx, hy = 0.5 * grid.box.height() / grid.ny;
        const Vec2 origin = grid.cellCentre(0, 0);
        pool.run(m_ny, [&](int J) {
            for (int I = 0; I < m_nx; ++I) {
                const Vec2 w = field.velocity(origin + Vec2(I * hx, J * hy), kStationaryTime);
                m_w[static_cast<std::size_t>(J) * m_nx + I] = LatticeWind(isFinite(w) ? w : Vec2(kInf, kInf), V);
            }
        });
    }
    const LatticeWind& at(int I, int J) const { return m_w[static_cast<std::size_t>(J) * m_nx + I]; }

private:
    int m_nx, m_ny;
    std::vector<LatticeWind> m_w;
};

void requireGrid(const GridSpec& grid)
{
    if (grid.nx < 2 || grid.ny < 2 || grid.nx > kMaxGridNodesPerSide || grid.ny > kMaxGridNodesPerSide)
        throw DiagnosticError(Diagnostic(DiagnosticCode::GridNodes, {std::int64_t{kMaxGridNodesPerSide}}));
    if (!grid.box.valid())
        throw DiagnosticError(Diagnostic(DiagnosticCode::MapGridBox));
}

void requireOptions(const GridSolverOptions& options)
{
    if (options.stencilRadius < 2 || options.stencilRadius > 8)
        throw DiagnosticError(Diagnostic(DiagnosticCode::GridStencil, {std::int64_t{2}, std::int64_t{8}}));
}

/// The stencil's directions worth trying from a node with the wind w there, handed to
/// fn(directions, begin, end) as one or two ranges of indices. Where the wind outruns the airship
/// only ground directions within asin(V/|w|) of the wind's are possible (the window, with a margin
/// for the wind along the segment): those of the wide stencil where the cone is narrow, of the
/// usual one otherwise.
template <class Fn>
void forPossibleDirections(const Vec2& w, double V, const std::vector<Direction>& usual,
                           const std::array<std::vector<Direction>, kWideRadii.size()>& wide, Fn&& fn)
{
    const double speed = w.norm();
    if (!(speed > V)) {
        fn(usual, 0, usual.size());
        return;
    }
    const std::vector<Direction>& dirs = speed > kWideStencilWind * V ? wide[wideStencil(speed, V)] : usual;
    const double half = std::asin(V / speed) + 0.05;
    const double centre = std::atan2(w.y(), w.x()); // segments are flown along +d either way
    const auto first = [&](double angle) {
        return static_cast<std::size_t>(std::lower_bound(dirs.begin(), dirs.end(), angle,
                                                         [](const Direction& d, double a) { return d.angle < a; })
                                        - dirs.begin());
    };
    const double lo = centre - half, hi = centre + half;
    if (lo < -kPi) {
        fn(dirs, first(lo + kTwoPi), dirs.size());
        fn(dirs, 0, first(hi));
    } else if (hi > kPi) {
        fn(dirs, first(lo), dirs.size());
        fn(dirs, 0, first(hi - kTwoPi));
    } else {
        fn(dirs, first(lo), first(hi));
    }
}

/// Calls fn(node) for every node of `grid` within r of p (node = j·nx + i).
template <class Fn>
void forNodesWithin(const GridSpec& grid, const Vec2& p, double r, Fn&& fn)
{
    const double hx = grid.box.width() / grid.nx, hy = grid.box.height() / grid.ny;
    const int i0 = std::max(0, static_cast<int>(std::floor((p.x() - r - grid.box.xMin) / hx - 0.5)));
    const int i1 = std::min(grid.nx - 1, static_cast<int>(std::ceil((p.x() + r - grid.box.xMin) / hx - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::floor((p.y() - r - grid.box.yMin) / hy - 0.5)));
    const int j1 = std::min(grid.ny - 1, static_cast<int>(std::ceil((p.y() + r - grid.box.yMin) / hy - 0.5)));
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i)
            if ((grid.cellCentre(i, j) - p).norm() <= r)
                fn(j * grid.nx + i);
}

/// The box of one zone (its vertices', or the circle's square).
Box shapeBox(const ObstacleShape& shape)
{
    if (const auto* c = std::get_if<CircleZone>(&shape))
        return {c->center.x() - c->radius, c->center.x() + c->radius, c->center.y() - c->radius, c->center.y() + c->radius};
    Box box{kInf, -kInf, kInf, -kInf};
    for (const Vec2& p : std::get<PolygonZone>(shape).vertices)
        box = {std::min(box.xMin, p.x()), std::max(box.xMax, p.x()), std::min(box.yMin, p.y()), std::max(box.yMax, p.y())};
    return box;
}

/// The no-fly zones seen from the nodes of a grid (core/MATH.md § No-fly zones on the grid): each
/// node's clearance, the least signed distance to a zone's boundary over the zones within `reach`
/// of it (+∞ farther), so that a node is removed where it lies deeper than the tolerance in a zone
/// and an edge is tested against the zones only where it may reach one: an edge of length L from a
/// node of clearance c > L lies in the disk of radius c round it, which no zone enters.
class ZoneGuard {
public:
    /// `reach` (km): the longest edge or link the grid tests.
    ZoneGuard(const Scenario& scenario, const GridSpec& grid, double reach)
        : m_obstacles(&scenario.obstacles), m_active(!scenario.obstacles.empty()),
          m_tolerance(obstacleTolerance(scenario.obstacles, scenario.start, scenario.target))
    {
        if (!m_active)
            return;
        m_clearance.assign(static_cast<std::size_t>(grid.nx) * grid.ny, kInf);
        const double hx = grid.box.width() / grid.nx, hy = grid.box.height() / grid.ny;
        for (const ObstacleShape& shape : scenario.obstacles.shapes) {
            const Box b = shapeBox(shape);
            // The nodes within reach of the zone's box (clamped before the conversion: a zone may lie
            // very far away in cells).
            const auto index = [](double f, int n) { return static_cast<int>(std::clamp(f, -1.0, static_cast<double>(n))); };
            const int i0 = std::max(0, index(std::floor((b.xMin - reach - grid.box.xMin) / hx - 0.5), grid.nx));
            const int i1 = std::min(grid.nx - 1, index(std::ceil((b.xMax + reach - grid.box.xMin) / hx - 0.5), grid.nx));
            const int j0 = std::max(0, index(std::floor((b.yMin - reach - grid.box.yMin) / hy - 0.5), grid.ny));
            const int j1 = std::min(grid.ny - 1, index(std::ceil((b.yMax + reach - grid.box.yMin) / hy - 0.5), grid.ny));
            if (i0 > i1 || j0 > j1)
                continue;
            detail::TaskPool::ofThisThread().run(j1 - j0 + 1, [&](int row) {
                const int j = j0 + row;
                for (int i = i0; i <= i1; ++i) {
                    double& c = m_clearance[static_cast<std::size_t>(j) * grid.nx + i];
                    c = std::min(c, shapeClearance(shape, grid.cellCentre(i, j)));
                }
            });
        }
    }

    /// There are zones at all.
    bool active() const { return m_active; }
    /// The node lies in a zone deeper than the tolerance (it gets no value).
    bool blocked(std::size_t node) const { return m_active && m_clearance[node] < -m_tolerance; }
    /// The edge a → b (nodes, at pa and pb, of length L) leaves every zone's interior.
    bool edgeClear(std::size_t a, std::size_t b, const Vec2& pa, const Vec2& pb, double length) const
    {
        if (!m_active || m_clearance[a] > length || m_clearance[b] > length)
            return true;
        return m_obstacles->segmentClear(pa, pb, m_tolerance);
    }
    /// The link between a free point p (A or B) and the node at q.
    bool linkClear(const Vec2& p, std::size_t node, const Vec2& q) const
    {
        return !m_active || (!blocked(node) && (m_clearance[node] > (q - p).norm() || m_obstacles->segmentClear(p, q, m_tolerance)));
    }
    /// The straight link between two free points.
    bool pointsClear(const Vec2& p, const Vec2& q) const { return !m_active || m_obstacles->segmentClear(p, q, m_tolerance); }

private:
    const Obstacles* m_obstacles;
    bool m_active;
    double m_tolerance;
    std::vector<double> m_clearance; ///< per node (km), empty without zones
};

/// The longest edge of any stencil on a grid of spacing hx, hy, with a margin (km).
double longestEdge(double hx, double hy) { return kWideRadii.back() * std::hypot(hx, hy) * 1.0001; }

/// Dijkstra over the grid graph from one end point, with a predecessor per node (the next node
/// towards the end point; −1 for a node linked to the end point itself).
class Dijkstra {
public:
    Dijkstra(const Scenario& scenario, const GridSpec& grid, GridDirection direction, const GridSolverOptions& options)
        : m_sc(scenario), m_grid(grid), m_direction(direction), m_options(options),
          m_hx(grid.box.width() / grid.nx), m_hy(grid.box.height() / grid.ny),
          m_stencil(stencil(options.stencilRadius, m_hx, m_hy)),
          m_wide{stencil(kWideRadii[0], m_hx, m_hy), stencil(kWideRadii[1], m_hx, m_hy), stencil(kWideRadii[2], m_hx, m_hy)},
          m_lattice(*scenario.field, scenario.airspeed, grid, detail::TaskPool::ofThisThread()),
          m_zones(scenario, grid, longestEdge(m_hx, m_hy)),
          m_time(static_cast<std::size_t>(grid.nx) * grid.ny, kInf),
          m_next(m_time.size(), -2)
    {
        seed();
    }

    /// The end point the values refer to: B for ToTarget, A for FromStart.
    const Vec2& endPoint() const { return m_direction == GridDirection::ToTarget ? m_sc.target : m_sc.start; }
    /// How far the end point is linked to nodes directly (km).
    double reach() const { return m_options.stencilRadius * std::max(m_hx, m_hy) * 1.0001; }

    /// Runs until the heap is empty, or its least time reaches `stopAt`, or a bound cuts it short.
    /// Returns false when cancelled or past the deadline.
    bool run(double stopAt = kInf)
    {
        std::size_t pops = 0;
        while (!m_heap.empty()) {
            const auto [t, node] = m_heap.top();
            if (t >= stopAt)
                return true;
            m_heap.pop();
            if (t > m_time[static_cast<std::size_t>(node)])
                continue; // a stale entry
            if ((++pops & 4095) == 0 && stopped())
                return false;
            relax(node, t);
        }
        return true;
    }

    double time(int node) const { return m_time[static_cast<std::size_t>(node)]; }
    int next(int node) const { return m_next[static_cast<std::size_t>(node)]; }
    int index(int i, int j) const { return j * m_grid.nx + i; }
    Vec2 position(int node) const { return m_grid.cellCentre(node % m_grid.nx, node / m_grid.nx); }
    double leastPending() const { return m_heap.empty() ? kInf : m_heap.top().first; }

    /// The nodes within reach of p, with the time of the straight flight between p and the node
    /// in the sense of the value function (p → node for ToTarget's start A, node → p otherwise).
    template <class Fn>
    void forNodesNear(const Vec2& p, Fn&& fn) const
    {
        forNodesWithin(m_grid, p, reach(), fn);
    }

    /// The time of the straight segment between a free point and a node, flown from → to.
    double linkTime(const Vec2& from, const Vec2& to) const { return straightTime(*m_sc.field, m_sc.airspeed, from, to, 2); }

    /// The no-fly zones on this grid.
    const ZoneGuard& zones() const { return m_zones; }

private:
    using Entry = std::pair<double, int>;

    bool stopped() const
    {
        if (m_options.cancel && m_options.cancel->load(std::memory_order_relaxed))
            return true;
        return m_options.deadline && std::chrono::steady_clock::now() > *m_options.deadline;
    }

    void seed()
    {
        const Vec2 end = endPoint();
        forNodesNear(end, [&](int node) {
            const Vec2 p = position(node);
            if (!m_zones.linkClear(end, static_cast<std::size_t>(node), p))
                return;
            const double t = m_direction == GridDirection::ToTarget ? linkTime(p, end) : linkTime(end, p);
            if (t < m_time[static_cast<std::size_t>(node)]) {
                m_time[static_cast<std::size_t>(node)] = t;
                m_next[static_cast<std::size_t>(node)] = -1;
                m_heap.push({t, node});
            }
        });
    }

    void relax(int node, double t)
    {
        const int i = node % m_grid.nx, j = node / m_grid.nx;
        forPossibleDirections(m_lattice.at(2 * i, 2 * j).w, m_sc.airspeed, m_stencil, m_wide,
                              [&](const std::vector<Direction>& dirs, std::size_t begin, std::size_t end) {
                                  relaxAlong(node, t, dirs, begin, end);
                              });
    }

    void relaxAlong(int node, double t, const std::vector<Direction>& dirs, std::size_t begin, std::size_t end)
    {
        const int i = node % m_grid.nx, j = node / m_grid.nx;
        const int sign = m_direction == GridDirection::ToTarget ? -1 : 1; // where the other node lies
        const double V = m_sc.airspeed;
        for (std::size_t k = begin; k < end; ++k) {
            const Direction& d = dirs[k];
            const int oi = i + sign * d.di, oj = j + sign * d.dj;
            if (oi < 0 || oj < 0 || oi >= m_grid.nx || oj >= m_grid.ny)
                continue;
            const std::size_t other = static_cast<std::size_t>(index(oi, oj));
            if (m_time[other] <= t || m_zones.blocked(other))
                continue; // settled already (or as good: no segment takes a negative time), or in a zone
            const int ai = sign > 0 ? i : oi, aj = sign > 0 ? j : oj; // the segment's first node along +d
            const double candidate = t + segmentTime(m_lattice.at(2 * ai, 2 * aj), m_lattice.at(2 * ai + d.di, 2 * aj + d.dj),
                                                     m_lattice.at(2 * (ai + d.di), 2 * (aj + d.dj)), d, V);
            if (candidate < m_time[other]
                && m_zones.edgeClear(static_cast<std::size_t>(node), other, position(node), position(static_cast<int>(other)), d.length)) {
                m_time[other] = candidate;
                m_next[other] = node;
                m_heap.push({candidate, static_cast<int>(other)});
            }
        }
    }

    const Scenario& m_sc;
    const GridSpec& m_grid;
    GridDirection m_direction;
    GridSolverOptions m_options;
    double m_hx, m_hy;
    std::vector<Direction> m_stencil;
    std::array<std::vector<Direction>, kWideRadii.size()> m_wide; ///< where the wind is much faster than V
    HalfLattice m_lattice;
    ZoneGuard m_zones;
    std::vector<double> m_time;
    std::vector<int> m_next;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> m_heap;
};

/// 1/g at p and clock time t along the ground direction e (n its left normal) with the heading
/// that cancels the cross wind; infinity where the wind leaves no way along e there.
inline double inverseGroundSpeed(const WindField& field, double V, const Vec2& p, double t, const Vec2& e, const Vec2& n)
{
    const Vec2 w = field.velocity(p, t);
    const double across = w.dot(n);
    if (!(std::abs(across) < V))
        return kInf;
    const double g = w.dot(e) + trackAirspeed(V, across);
    return g > 1e-9 * V ? 1.0 / g : kInf;
}

/// Dijkstra in time over the grid graph from A departing at the scenario's clock time t0
/// (core/MATH.md § The grid in time): a node's label is the least time τ after t0 at which a chain of segments
/// reaches it, a segment from a node is flown from the clock time t0 + τ of its label
/// (detail::segmentDuration), and each node keeps its predecessor (−1 for a node linked to A).
/// Label-setting is exact because a segment's arrival does not decrease with its departure.
class TimeDijkstra {
public:
    TimeDijkstra(const Scenario& scenario, const GridSpec& grid, const GridSolverOptions& options)
        : m_sc(scenario), m_grid(grid), m_options(options), m_hx(grid.box.width() / grid.nx), m_hy(grid.box.height() / grid.ny),
          m_stencil(stencil(options.stencilRadius, m_hx, m_hy)),
          m_wide{stencil(kWideRadii[0], m_hx, m_hy), stencil(kWideRadii[1], m_hx, m_hy), stencil(kWideRadii[2], m_hx, m_hy)},
          m_zones(scenario, grid, longestEdge(m_hx, m_hy)), m_time(static_cast<std::size_t>(grid.nx) * grid.ny, kInf),
          m_prev(m_time.size(), -2)
    {
        forNodesNear(m_sc.start, [&](int node) {
            if (!m_zones.linkClear(m_sc.start, static_cast<std::size_t>(node), position(node)))
                return;
            const double t = linkDuration(m_sc.start, position(node), 0.0);
            if (t < m_time[static_cast<std::size_t>(node)]) {
                m_time[static_cast<std::size_t>(node)] = t;
                m_prev[static_cast<std::size_t>(node)] = -1;
                m_heap.push({t, node});
            }
        });
    }

    double reach() const { return m_options.stencilRadius * std::max(m_hx, m_hy) * 1.0001; }

    /// Settles nodes in the order of their labels, calling settled(node, τ) for each, until the heap
    /// is empty or its least label reaches `stopAt` (which settled may lower). Returns false when
    /// cancelled or past the deadline.
    template <class Fn>
    bool run(const double& stopAt, Fn&& settled)
    {
        std::size_t pops = 0;
        while (!m_heap.empty()) {
            const auto [t, node] = m_heap.top();
            if (t >= stopAt)
                return true;
            m_heap.pop();
            if (t > m_time[static_cast<std::size_t>(node)])
                continue; // a stale entry
            if ((++pops & 15) == 0 && stopped()) // a node's edges may take many steps each: checked often
                return false;
            if (m_steps > m_options.timeSteps) {
                m_workCut = true;
                return false;
            }
            settled(node, t);
            relax(node, t);
        }
        return true;
    }

    double time(int node) const { return m_time[static_cast<std::size_t>(node)]; }
    /// The work bound (GridSolverOptions::timeSteps) stopped the search.
    bool workCut() const { return m_workCut; }
    int previous(int node) const { return m_prev[static_cast<std::size_t>(node)]; }
    Vec2 position(int node) const { return m_grid.cellCentre(node % m_grid.nx, node / m_grid.nx); }

    template <class Fn>
    void forNodesNear(const Vec2& p, Fn&& fn) const
    {
        forNodesWithin(m_grid, p, reach(), fn);
    }

    /// The no-fly zones on this grid.
    const ZoneGuard& zones() const { return m_zones; }

    /// The straight link between a free point and a node (or B), flown from τ after the departure.
    double linkDuration(const Vec2& from, const Vec2& to, double tau) const
    {
        return detail::segmentDuration(*m_sc.field, m_sc.airspeed, from, to, m_sc.depart + tau, 2);
    }

private:
    using Entry = std::pair<double, int>;

    bool stopped() const
    {
        if (m_options.cancel && m_options.cancel->load(std::memory_order_relaxed))
            return true;
        return m_options.deadline && std::chrono::steady_clock::now() > *m_options.deadline;
    }

    /// A node where the lattice of the stationary grid has it (HalfLattice), for the same winds.
    Vec2 latticePoint(int i, int j) const
    {
        return m_origin + Vec2(2 * i * (0.5 * m_grid.box.width() / m_grid.nx), 2 * j * (0.5 * m_grid.box.height() / m_grid.ny));
    }

    void relax(int node, double tau)
    {
        const Vec2 p = latticePoint(node % m_grid.nx, node / m_grid.nx);
        const double clock = m_sc.depart + tau, V = m_sc.airspeed;
        const Vec2 w = m_sc.field->velocity(p, clock);
        if (!isFinite(w))
            return;
        const int i = node % m_grid.nx, j = node / m_grid.nx;
        forPossibleDirections(w, V, m_stencil, m_wide, [&](const std::vector<Direction>& dirs, std::size_t begin, std::size_t end) {
            for (std::size_t k = begin; k < end; ++k) {
                const Direction& d = dirs[k];
                const int oi = i + d.di, oj = j + d.dj;
                if (oi < 0 || oj < 0 || oi >= m_grid.nx || oj >= m_grid.ny)
                    continue;
                const std::size_t other = static_cast<std::size_t>(oj * m_grid.nx + oi);
                if (m_time[other] <= tau || m_zones.blocked(other))
                    continue; // settled already (or as good: no segment takes a negative time), or in a zone
                // One Runge–Kutta step, halved where the wind changes fast against it: Simpson's
                // rule on the stationary grid's three points when the wind does not change.
                const double candidate =
                    tau + detail::segmentDurationAlong(*m_sc.field, V, p, latticePoint(oi, oj), d.e, d.n, d.length, clock, 1, &m_steps);
                if (candidate < m_time[other] && m_zones.edgeClear(static_cast<std::size_t>(node), other, p, latticePoint(oi, oj), d.length)) {
                    m_time[other] = candidate;
                    m_prev[other] = node;
                    m_heap.push({candidate, static_cast<int>(other)});
                }
            }
        });
    }

    const Scenario& m_sc;
    const GridSpec& m_grid;
    GridSolverOptions m_options;
    double m_hx, m_hy;
    std::vector<Direction> m_stencil;
    std::array<std::vector<Direction>, kWideRadii.size()> m_wide;
    Vec2 m_origin = m_grid.cellCentre(0, 0);
    ZoneGuard m_zones;
    std::int64_t m_steps = 0; ///< Runge–Kutta steps of the segments flown so far
    bool m_workCut = false;
    std::vector<double> m_time; ///< τ of each node's label (h after the departure)
    std::vector<int> m_prev;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> m_heap;
};

} // namespace

double ValueGrid::sample(const Vec2& p) const
{
    const double fx = std::clamp((p.x() - grid.box.xMin) / (grid.box.width() / grid.nx) - 0.5, 0.0, grid.nx - 1.0);
    const double fy = std::clamp((p.y() - grid.box.yMin) / (grid.box.height() / grid.ny) - 0.5, 0.0, grid.ny - 1.0);
    const int i = std::min(static_cast<int>(fx), grid.nx - 2), j = std::min(static_cast<int>(fy), grid.ny - 2);
    const double u = fx - i, v = fy - j;
    double sum = 0.0;
    for (const auto& [di, dj, weight] : {std::tuple{0, 0, (1 - u) * (1 - v)}, std::tuple{1, 0, u * (1 - v)},
                                         std::tuple{0, 1, (1 - u) * v}, std::tuple{1, 1, u * v}}) {
        if (weight < 1e-9)
            continue; // on a node or an edge: the far nodes do not count
        const double value = at(i + di, j + dj);
        if (!std::isfinite(value))
            return kNaN;
        sum += weight * value;
    }
    return sum;
}

namespace {

/// The stencil directions' angles, sorted, in (−π, π].
std::vector<double> stencilAngles(int radius)
{
    std::vector<double> angles;
    for (const Direction& d : stencil(radius, 1.0, 1.0))
        angles.push_back(std::atan2(d.e.y(), d.e.x()));
    std::sort(angles.begin(), angles.end());
    return angles;
}

/// Ground speed along unit direction u with the cross wind cancelled, 0 where impossible.
double groundSpeedAlong(const Vec2& w, double V, const Vec2& u)
{
    const double across = w.x() * u.y() - w.y() * u.x();
    if (!(std::abs(across) < V))
        return 0.0;
    return std::max(0.0, trackGroundSpeed(V, w.dot(u), across));
}

/// How much slower than the straight flight along a direction near u the stencil's zig-zag can
/// be, in the wind w: the largest over the two angular gaps of the stencil beside u of
/// t(zig-zag)/t(direct) − 1, where a direction v = α e1 + β e2 between the gap's directions e1, e2
/// (α, β ≥ 0) is flown as α along e1 and β along e2. A gap at the edge of the cone of possible
/// directions (the wind faster than V) cannot be flown as a zig-zag at all: its directions are
/// reached only by bending the route elsewhere, which is taken to cost twice the zig-zag of e1
/// with the cone's edge.
double directionalError(const Vec2& w, double V, const Vec2& u, const std::vector<double>& angles)
{
    const double theta = std::atan2(u.y(), u.x());
    const auto above = std::upper_bound(angles.begin(), angles.end(), theta + 1e-12);
    const std::size_t n = angles.size();
    const std::size_t k = static_cast<std::size_t>(above - angles.begin()) % n; // first direction past u
    const double speed = w.norm();
    const double edgeHalf = speed > V ? std::asin(V / speed) : kPi; // the cone's half-angle
    const double windAngle = std::atan2(w.y(), w.x());
    double worst = 0.0;
    for (const std::size_t lo : {(k + n - 1) % n, (k + n - 2) % n}) { // the gaps [lo, lo + 1] beside u
        double a1 = angles[lo], a2 = angles[(lo + 1) % n] + (lo + 1 == n ? kTwoPi : 0.0);
        double factor = 1.0;
        const auto inCone = [&](double a) { return std::abs(wrapAngleSigned(a - windAngle)) < edgeHalf - 1e-9; };
        const bool in1 = inCone(a1), in2 = inCone(a2);
        if (!in1 && !in2)
            continue;
        if (!in1 || !in2) {
            // An edge gap: the outer end is replaced by the cone's edge between the two.
            const double inside = in1 ? a1 : a2, outside = in1 ? a2 : a1;
            const double side = wrapAngleSigned(outside - inside) > 0.0 ? 1.0 : -1.0;
            const double edge = inside + wrapAngleSigned(windAngle + side * edgeHalf - inside);
            (in1 ? a2 : a1) = edge;
            factor = 2.0;
        }
        const Vec2 e1(std::cos(a1), std::sin(a1)), e2(std::cos(a2), std::sin(a2));
        const double g1 = groundSpeedAlong(w, V, e1), g2 = groundSpeedAlong(w, V, e2);
        if (!(g1 > 0.0) || !(g2 > 0.0))
            continue;
        const double det = e1.x() * e2.y() - e1.y() * e2.x();
        if (!(std::abs(det) > 1e-12))
            continue;
        for (int m = 1; m < 8; ++m) {
            const double a = a1 + (a2 - a1) * m / 8.0;
            const Vec2 v(std::cos(a), std::sin(a));
            const double gv = groundSpeedAlong(w, V, v);
            if (!(gv > 0.0))
                continue;
            // v = α e1 + β e2 by Cramer's rule.
            const double alpha = (v.x() * e2.y() - v.y() * e2.x()) / det, beta = (e1.x() * v.y() - e1.y() * v.x()) / det;
            worst = std::max(worst, factor * ((alpha / g1 + beta / g2) * gv - 1.0));
        }
    }
    return worst;
}

} // namespace

double routeResolution(const Scenario& scenario, const std::vector<Vec2>& path, double cellSize, int stencilRadius)
{
    return routeResolution(scenario, path, {}, cellSize, stencilRadius);
}

double routeResolution(const Scenario& scenario, const std::vector<Vec2>& path, const std::vector<double>& times, double cellSize,
                       int stencilRadius)
{
    const bool inTime = times.size() == path.size();
    const std::vector<double> angles = stencilAngles(stencilRadius);
    const std::array<std::vector<double>, kWideRadii.size()> wide{stencilAngles(kWideRadii[0]), stencilAngles(kWideRadii[1]),
                                                                  stencilAngles(kWideRadii[2])};
    const double V = scenario.airspeed;
    double sum = 0.0, slowest = 0.0;
    for (std::size_t k = 1; k < path.size(); ++k) {
        const Vec2 d = path[k] - path[k - 1];
        const double length = d.norm();
        if (!(length > 0.0))
            continue;
        const Vec2 u = d / length, mid = 0.5 * (path[k] + path[k - 1]);
        // The wind at the segment's midpoint, at the clock time the route passes it.
        const double clock = inTime ? scenario.depart + 0.5 * (times[k] + times[k - 1]) : kStationaryTime;
        const Vec2 w = scenario.field->velocity(mid, clock);
        const double g = groundSpeedAlong(w, V, u);
        if (!(g > 0.0))
            continue;
        const double speed = w.norm();
        sum += directionalError(w, V, u, speed > kWideStencilWind * V ? wide[wideStencil(speed, V)] : angles) * length / g;
        slowest = std::max(slowest, 1.0 / g);
    }
    // Plus two cells at the slowest ground speed of the route: the links to A and B and the chords
    // across the bends.
    return sum + 2.0 * cellSize * slowest;
}

namespace {

/// The value function on a grid and, when asked, each node's stated resolution: routeResolution of
/// the node's chain of segments to the end point (its directional error and two cells at its
/// slowest ground speed), NaN where the node has no value.
struct SolvedGrid {
    ValueGrid values;
    std::vector<double> resolution;
};

/// Each node's routeResolution along its chain: nodes in the order of their values (a node's
/// successor on its chain, `link(node)`, −1 for the end point, has the smaller value), each adding
/// its own segment's directional error and ground speed to its successor's. `forward`: the chain
/// is flown from the end point to the node (FromStart), else from the node to it; `inTime`: the
/// wind of a segment at the clock time its midpoint is passed (values are times after t0).
template <class Link, class Position>
std::vector<double> chainResolution(const Scenario& scenario, const GridSpec& grid, const std::vector<double>& values, const Vec2& end,
                                    bool forward, bool inTime, int stencilRadius, Link&& link, Position&& position)
{
    const std::size_t n = values.size();
    const std::vector<double> angles = stencilAngles(stencilRadius);
    const std::array<std::vector<double>, kWideRadii.size()> wide{stencilAngles(kWideRadii[0]), stencilAngles(kWideRadii[1]),
                                                                  stencilAngles(kWideRadii[2])};
    const double V = scenario.airspeed;
    // The segment of each node's own: its directional error times its time, and 1/g.
    std::vector<double> own(n, 0.0), slow(n, 0.0);
    detail::TaskPool::ofThisThread().run(grid.ny, [&](int j) {
        for (int i = 0; i < grid.nx; ++i) {
            const std::size_t node = static_cast<std::size_t>(j) * grid.nx + i;
            if (!std::isfinite(values[node]))
                continue;
            const int next = link(static_cast<int>(node));
            const Vec2 p = position(static_cast<int>(node)), q = next >= 0 ? position(next) : end;
            const double tq = next >= 0 ? values[static_cast<std::size_t>(next)] : 0.0;
            const Vec2 d = forward ? p - q : q - p;
            const double length = d.norm();
            if (!(length > 0.0))
                continue;
            const double clock = inTime ? scenario.depart + 0.5 * (values[node] + tq) : kStationaryTime;
            const Vec2 u = d / length, w = scenario.field->velocity(0.5 * (p + q), clock);
            const double g = groundSpeedAlong(w, V, u);
            if (!(g > 0.0))
                continue;
            const double speed = w.norm();
            own[node] = directionalError(w, V, u, speed > kWideStencilWind * V ? wide[wideStencil(speed, V)] : angles) * length / g;
            slow[node] = 1.0 / g;
        }
    });
    std::vector<std::size_t> order;
    for (std::size_t node = 0; node < n; ++node)
        if (std::isfinite(values[node]))
            order.push_back(node);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    std::vector<double> sum(n, 0.0);
    for (const std::size_t node : order) {
        const int next = link(static_cast<int>(node));
        if (next >= 0) {
            sum[node] = sum[static_cast<std::size_t>(next)] + own[node];
            slow[node] = std::max(slow[node], slow[static_cast<std::size_t>(next)]);
        } else {
            sum[node] = own[node];
        }
    }
    const double cell = std::max(grid.box.width() / grid.nx, grid.box.height() / grid.ny);
    std::vector<double> out(n, kNaN);
    for (const std::size_t node : order)
        out[node] = sum[node] + 2.0 * cell * slow[node];
    return out;
}

/// The node values of a finished search, NaN where none.
template <class Search>
std::vector<double> nodeValues(const Search& search, const GridSpec& grid)
{
    std::vector<double> values(static_cast<std::size_t>(grid.nx) * grid.ny);
    for (int node = 0; node < grid.nx * grid.ny; ++node) {
        const double t = search.time(node);
        values[static_cast<std::size_t>(node)] = std::isfinite(t) ? t : kNaN;
    }
    return values;
}

/// The value function from A departing at t0 in a wind that changes with time (TimeDijkstra); the
/// time to go to B would depend on the arrival time as well, and is refused.
SolvedGrid solveGridInTime(const Scenario& scenario, const GridSpec& grid, GridDirection direction, const GridSolverOptions& options,
                           bool withResolution)
{
    if (const auto problem = validateScenario(scenario))
        throw DiagnosticError(*problem);
    if (direction == GridDirection::ToTarget)
        throw DiagnosticError(*requireStationary(*scenario.field));
    requireGrid(grid);
    requireOptions(options);
    TimeDijkstra dijkstra(scenario, grid, options);
    SolvedGrid out;
    out.values.grid = grid;
    out.values.direction = direction;
    out.values.complete = dijkstra.run(kInf, [](int, double) {});
    out.values.values = nodeValues(dijkstra, grid);
    if (withResolution && out.values.complete)
        out.resolution = chainResolution(
            scenario, grid, out.values.values, scenario.start, true, true, options.stencilRadius,
            [&](int node) { return dijkstra.previous(node); }, [&](int node) { return dijkstra.position(node); });
    return out;
}

SolvedGrid solveGrid(const Scenario& scenario, const GridSpec& grid, GridDirection direction, const GridSolverOptions& options,
                     bool withResolution)
{
    if (scenario.field && !scenario.field->stationary())
        return solveGridInTime(scenario, grid, direction, options, withResolution);
    if (const auto problem = validateStationaryScenario(scenario))
        throw DiagnosticError(*problem);
    requireGrid(grid);
    requireOptions(options);
    Dijkstra dijkstra(scenario, grid, direction, options);
    SolvedGrid out;
    out.values.grid = grid;
    out.values.direction = direction;
    out.values.complete = dijkstra.run();
    out.values.values = nodeValues(dijkstra, grid);
    if (withResolution && out.values.complete)
        out.resolution = chainResolution(
            scenario, grid, out.values.values, dijkstra.endPoint(), direction == GridDirection::FromStart, false,
            options.stencilRadius, [&](int node) { return dijkstra.next(node); }, [&](int node) { return dijkstra.position(node); });
    return out;
}

} // namespace

ValueGrid gridValueFunction(const Scenario& scenario, const GridSpec& grid, GridDirection direction,
                            const GridSolverOptions& options)
{
    return solveGrid(scenario, grid, direction, options, false).values;
}

namespace {

/// The square-celled grid over A, B and the points to include, with half their extent as margin
/// on every side and `cells` nodes along its longer side.
GridSpec routeGrid(const Scenario& scenario, const std::vector<Vec2>& include, int cells)
{
    const Vec2 A = scenario.start, B = scenario.target;
    Box box{std::min(A.x(), B.x()), std::max(A.x(), B.x()), std::min(A.y(), B.y()), std::max(A.y(), B.y())};
    for (const Vec2& p : include)
        if (isFinite(p)) {
            box.xMin = std::min(box.xMin, p.x());
            box.xMax = std::max(box.xMax, p.x());
            box.yMin = std::min(box.yMin, p.y());
            box.yMax = std::max(box.yMax, p.y());
        }
    const auto grown = [&](const Box& b) {
        const double extent = std::max({b.width(), b.height(), 1e-9 * (1.0 + A.norm() + B.norm())});
        const double margin = 0.5 * extent;
        return Box{b.xMin - margin, b.xMax + margin, b.yMin - margin, b.yMax + margin};
    };
    // A zone that reaches into the grid is taken in whole, with the margin, so that the ways round
    // it lie on the grid; taking one in may bring others in (at most once each).
    std::vector<char> taken(scenario.obstacles.size(), 0);
    for (bool more = true; more;) {
        more = false;
        const Box outer = grown(box);
        for (std::size_t k = 0; k < scenario.obstacles.size(); ++k) {
            const Box z = shapeBox(scenario.obstacles.shapes[k]);
            if (taken[k] || z.xMin > outer.xMax || z.xMax < outer.xMin || z.yMin > outer.yMax || z.yMax < outer.yMin)
                continue;
            taken[k] = 1;
            more = true;
            box = {std::min(box.xMin, z.xMin), std::max(box.xMax, z.xMax), std::min(box.yMin, z.yMin), std::max(box.yMax, z.yMax)};
        }
    }
    box = grown(box);
    const double h = std::max(box.width(), box.height()) / cells;
    GridSpec grid;
    grid.nx = std::max(2, static_cast<int>(std::ceil(box.width() / h)));
    grid.ny = std::max(2, static_cast<int>(std::ceil(box.height() / h)));
    const Vec2 centre(0.5 * (box.xMin + box.xMax), 0.5 * (box.yMin + box.yMax));
    grid.box = {centre.x() - 0.5 * grid.nx * h, centre.x() + 0.5 * grid.nx * h, centre.y() - 0.5 * grid.ny * h,
                centre.y() + 0.5 * grid.ny * h};
    return grid;
}

/// The best chain A → nodes → B on one grid (no resolution yet).
GridRoute routeOn(const Scenario& scenario, const GridSpec& grid, const GridSolverOptions& options)
{
    const Vec2 A = scenario.start, B = scenario.target;
    GridRoute out;
    out.grid = grid;
    Dijkstra dijkstra(scenario, grid, GridDirection::ToTarget, options);
    // A is linked to the nodes within reach; the route is found once no pending node can improve
    // on the best link from A (every link takes a positive time).
    std::vector<std::pair<int, double>> links; // node, time A → node
    dijkstra.forNodesNear(A, [&](int node) {
        if (dijkstra.zones().linkClear(A, static_cast<std::size_t>(node), dijkstra.position(node)))
            links.push_back({node, dijkstra.linkTime(A, dijkstra.position(node))});
    });
    double best = kInf;
    int bestNode = -1;
    for (;;) {
        if (!dijkstra.run(best)) {
            out.complete = false;
            break;
        }
        for (const auto& [node, t] : links)
            if (t + dijkstra.time(node) < best) {
                best = t + dijkstra.time(node);
                bestNode = node;
            }
        if (!(dijkstra.leastPending() < best))
            break;
    }
    if (const double direct = (B - A).norm() <= dijkstra.reach() && dijkstra.zones().pointsClear(A, B) ? dijkstra.linkTime(A, B) : kInf;
        direct < best) {
        best = direct;
        bestNode = -2;
    }
    if (!std::isfinite(best))
        return out;
    out.found = true;
    out.time = best;
    out.path.push_back(A);
    for (int node = bestNode; node >= 0; node = dijkstra.next(node))
        out.path.push_back(dijkstra.position(node));
    out.path.push_back(B);
    // The heading that holds the first stretch's ground direction against the wind at A.
    const Vec2 e = (out.path[1] - A).normalized(), n(-e.y(), e.x());
    const Vec2 w = scenario.field->velocity(A, kStationaryTime);
    const Vec2 air = trackAirVelocity(scenario.airspeed, w.dot(n), e, n);
    out.initialHeading = wrapAngle(std::atan2(air.y(), air.x()));
    return out;
}

/// The best chain A → nodes → B on one grid in a wind that changes with time, from A at t0 (no
/// resolution yet): the nodes are settled in the order of their labels, each within reach of B
/// linked to it from its label's clock time, until no pending label can improve on the best
/// arrival (every link takes a positive time).
GridRoute routeOnInTime(const Scenario& scenario, const GridSpec& grid, const GridSolverOptions& options)
{
    const Vec2 A = scenario.start, B = scenario.target;
    GridRoute out;
    out.grid = grid;
    TimeDijkstra dijkstra(scenario, grid, options);
    std::vector<char> nearB(static_cast<std::size_t>(grid.nx) * grid.ny, 0);
    dijkstra.forNodesNear(B, [&](int node) {
        nearB[static_cast<std::size_t>(node)] = dijkstra.zones().linkClear(B, static_cast<std::size_t>(node), dijkstra.position(node)) ? 1 : 0;
    });
    double best = (B - A).norm() <= dijkstra.reach() && dijkstra.zones().pointsClear(A, B) ? dijkstra.linkDuration(A, B, 0.0) : kInf;
    int bestNode = -2;
    out.complete = dijkstra.run(best, [&](int node, double tau) {
        if (!nearB[static_cast<std::size_t>(node)])
            return;
        const double arrival = tau + dijkstra.linkDuration(dijkstra.position(node), B, tau);
        if (arrival < best) {
            best = arrival;
            bestNode = node;
        }
    });
    out.workCut = dijkstra.workCut();
    if (!std::isfinite(best))
        return out;
    out.found = true;
    out.time = best;
    std::vector<int> chain;
    for (int node = bestNode; node >= 0; node = dijkstra.previous(node))
        chain.push_back(node);
    out.path.push_back(A);
    out.times.push_back(0.0);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        out.path.push_back(dijkstra.position(*it));
        out.times.push_back(dijkstra.time(*it));
    }
    out.path.push_back(B);
    out.times.push_back(best);
    const Vec2 e = (out.path[1] - A).normalized(), n(-e.y(), e.x());
    const Vec2 w = scenario.field->velocity(A, scenario.depart);
    const Vec2 air = trackAirVelocity(scenario.airspeed, w.dot(n), e, n);
    out.initialHeading = wrapAngle(std::atan2(air.y(), air.x()));
    return out;
}

} // namespace

namespace {

/// gridRoute in a wind that changes with time: the same grids, Dijkstra in time from A at t0, the
/// resolution with the wind at the clock times the route passes.
GridRoute gridRouteInTime(const Scenario& scenario, const GridRouteOptions& options)
{
    if (const auto problem = validateScenario(scenario))
        throw DiagnosticError(*problem);
    requireOptions(options.solver);
    if (options.cells < 8 || options.cells > kMaxGridNodesPerSide)
        throw DiagnosticError(Diagnostic(DiagnosticCode::GridRouteCells, {std::int64_t{8}, std::int64_t{kMaxGridNodesPerSide}}));
    const GridSpec grid = routeGrid(scenario, options.include, options.cells);
    GridRoute out = routeOnInTime(scenario, grid, options.solver);
    if (!out.found) {
        if (out.complete && !scenario.obstacles.empty())
            out.reason = enclosedByObstacles(scenario);
        return out;
    }
    const double h = grid.box.width() / grid.nx;
    out.resolution = routeResolution(scenario, out.path, out.times, h, options.solver.stencilRadius);
    const GridRoute coarse = routeOnInTime(scenario, routeGrid(scenario, options.include, std::max(8, options.cells / 2)), options.solver);
    out.complete = out.complete && coarse.complete;
    out.workCut = out.workCut || coarse.workCut;
    out.resolution += coarse.found ? std::max(0.0, coarse.time - out.time) : out.time;
    return out;
}

} // namespace

GridRoute gridRoute(const Scenario& scenario, const GridRouteOptions& options)
{
    if (scenario.field && !scenario.field->stationary())
        return gridRouteInTime(scenario, options);
    if (const auto problem = validateStationaryScenario(scenario))
        throw DiagnosticError(*problem);
    requireOptions(options.solver);
    if (options.cells < 8 || options.cells > kMaxGridNodesPerSide)
        throw DiagnosticError(Diagnostic(DiagnosticCode::GridRouteCells, {std::int64_t{8}, std::int64_t{kMaxGridNodesPerSide}}));
    const GridSpec grid = routeGrid(scenario, options.include, options.cells);
    GridRoute out = routeOn(scenario, grid, options.solver);
    if (!out.found) {
        if (out.complete && !scenario.obstacles.empty())
            out.reason = enclosedByObstacles(scenario);
        return out;
    }
    // The resolution: the directional error along the route, plus how much the time changed from
    // the grid of half as many cells (the spatial error shrinks at least linearly with the cells,
    // so the difference bounds what is left of it).
    const double h = grid.box.width() / grid.nx;
    out.resolution = routeResolution(scenario, out.path, h, options.solver.stencilRadius);
    const GridRoute coarse = routeOn(scenario, routeGrid(scenario, options.include, std::max(8, options.cells / 2)), options.solver);
    out.complete = out.complete && coarse.complete;
    out.resolution += coarse.found ? std::max(0.0, coarse.time - out.time) : out.time;
    return out;
}

GridSpec gridAround(const GridSpec& view, double margin, const std::vector<Vec2>& points, int stencilRadius)
{
    const double hx = view.box.width() / view.nx, hy = view.box.height() / view.ny;
    const double rx = 2.0 * stencilRadius * hx, ry = 2.0 * stencilRadius * hy;
    double x0 = view.box.xMin - margin * view.box.width(), x1 = view.box.xMax + margin * view.box.width();
    double y0 = view.box.yMin - margin * view.box.height(), y1 = view.box.yMax + margin * view.box.height();
    for (const Vec2& p : points) {
        x0 = std::min(x0, p.x() - rx);
        x1 = std::max(x1, p.x() + rx);
        y0 = std::min(y0, p.y() - ry);
        y1 = std::max(y1, p.y() + ry);
    }
    const int left = static_cast<int>(std::ceil((view.box.xMin - x0) / hx)), right = static_cast<int>(std::ceil((x1 - view.box.xMax) / hx));
    const int below = static_cast<int>(std::ceil((view.box.yMin - y0) / hy)), above = static_cast<int>(std::ceil((y1 - view.box.yMax) / hy));
    const double fx = std::ceil((view.nx + left + right) / static_cast<double>(kMaxGridNodesPerSide));
    const double fy = std::ceil((view.ny + below + above) / static_cast<double>(kMaxGridNodesPerSide));
    GridSpec grid;
    grid.box = {view.box.xMin - left * hx, view.box.xMax + right * hx, view.box.yMin - below * hy, view.box.yMax + above * hy};
    grid.nx = std::max(2, static_cast<int>(std::ceil((view.nx + left + right) / fx)));
    grid.ny = std::max(2, static_cast<int>(std::ceil((view.ny + below + above) / fy)));
    return grid;
}

namespace {

/// Bilinear interpolation of node values at p over the surrounding nodes that have one, their
/// weights renormalised (the nodes inside a zone have none); NaN where none has a value.
double sampleOverFinite(const GridSpec& grid, const std::vector<double>& values, const Vec2& p)
{
    const double fx = std::clamp((p.x() - grid.box.xMin) / (grid.box.width() / grid.nx) - 0.5, 0.0, grid.nx - 1.0);
    const double fy = std::clamp((p.y() - grid.box.yMin) / (grid.box.height() / grid.ny) - 0.5, 0.0, grid.ny - 1.0);
    const int i = std::min(static_cast<int>(fx), grid.nx - 2), j = std::min(static_cast<int>(fy), grid.ny - 2);
    const double u = fx - i, v = fy - j;
    double sum = 0.0, weights = 0.0;
    for (const auto& [di, dj, weight] : {std::tuple{0, 0, (1 - u) * (1 - v)}, std::tuple{1, 0, u * (1 - v)},
                                         std::tuple{0, 1, (1 - u) * v}, std::tuple{1, 1, u * v}}) {
        const double value = values[static_cast<std::size_t>(j + dj) * grid.nx + i + di];
        if (weight < 1e-9 || !std::isfinite(value))
            continue;
        sum += weight * value;
        weights += weight;
    }
    return weights > 0.0 ? sum / weights : kNaN;
}

/// A solver's node values at the view's cell centres: bilinearly (ValueGrid::sample) without
/// zones; with zones NaN inside one, and elsewhere over the surrounding nodes that have a value.
std::vector<double> sampledValues(const Scenario& scenario, const GridSpec& grid, const std::vector<double>& values, const GridSpec& view)
{
    std::vector<double> out(static_cast<std::size_t>(view.nx) * view.ny, kNaN);
    const bool zones = !scenario.obstacles.empty();
    const double tolerance = obstacleTolerance(scenario.obstacles, scenario.start, scenario.target);
    ValueGrid plain;
    plain.grid = grid;
    if (!zones)
        plain.values = values;
    detail::TaskPool::ofThisThread().run(view.ny, [&](int j) {
        for (int i = 0; i < view.nx; ++i) {
            const Vec2 p = view.cellCentre(i, j);
            double& cell = out[static_cast<std::size_t>(j) * view.nx + i];
            if (!zones)
                cell = plain.sample(p);
            else if (!scenario.obstacles.inside(p, tolerance))
                cell = sampleOverFinite(grid, values, p);
        }
    });
    return out;
}

/// The map of the view's cell centres from the solver's values (sampledValues); NaN everywhere when
/// the solver did not finish.
TimeToGoMap sampledMap(const Scenario& scenario, const SolvedGrid& solved, const GridSpec& view)
{
    TimeToGoMap out;
    out.grid = view;
    out.complete = solved.values.complete;
    out.values.assign(static_cast<std::size_t>(view.nx) * view.ny, kNaN);
    if (!out.complete)
        return out;
    out.values = sampledValues(scenario, solved.values.grid, solved.values.values, view);
    double largest = 0.0;
    for (const double t : out.values)
        if (std::isfinite(t))
            largest = std::max(largest, t);
    out.horizon = largest;
    return out;
}

} // namespace

TimeToGoMap gridMap(const Scenario& scenario, const GridSpec& view, GridDirection direction, const GridSolverOptions& options,
                    bool withError)
{
    if (view.nx < 1 || view.ny < 1 || view.nx > kMaxMapGridSide || view.ny > kMaxMapGridSide)
        throw DiagnosticError(Diagnostic(DiagnosticCode::MapGridSize, {std::int64_t{kMaxMapGridSide}}));
    if (!view.box.valid())
        throw DiagnosticError(Diagnostic(DiagnosticCode::MapGridBox));
    const Vec2 end = direction == GridDirection::ToTarget ? scenario.target : scenario.start;
    const GridSpec grid = gridAround(view, 0.25, {end}, options.stencilRadius);
    const SolvedGrid fine = solveGrid(scenario, grid, direction, options, withError);
    TimeToGoMap out = sampledMap(scenario, fine, view);
    if (!withError || !out.complete)
        return out;
    // The error column: each cell's stated resolution, as gridRoute states it for a route (the
    // chain's directional error, two cells at its slowest ground speed, and the change on the grid
    // of half as many cells: all of the value where that one has none).
    GridSpec half = grid;
    half.nx = std::max(2, grid.nx / 2);
    half.ny = std::max(2, grid.ny / 2);
    const SolvedGrid coarse = solveGrid(scenario, half, direction, options, false);
    if (!coarse.values.complete) {
        out.complete = false;
        out.values.assign(out.values.size(), kNaN);
        return out;
    }
    const std::vector<double> resolution = sampledValues(scenario, grid, fine.resolution, view);
    const std::vector<double> coarser = sampledValues(scenario, half, coarse.values.values, view);
    out.error.assign(out.values.size(), kNaN);
    for (std::size_t c = 0; c < out.values.size(); ++c) {
        const double t = out.values[c];
        if (std::isfinite(t))
            out.error[c] = (std::isfinite(resolution[c]) ? resolution[c] : 0.0) + (std::isfinite(coarser[c]) ? std::abs(coarser[c] - t) : t);
    }
    return out;
}

TimeToGoMap gridTimeToGoMap(const Scenario& scenario, const GridSpec& view, const GridSolverOptions& options)
{
    return gridMap(scenario, view, GridDirection::ToTarget, options, false);
}

TimeToGoMap gridTimeFromStartMap(const Scenario& scenario, const GridSpec& view, const GridSolverOptions& options)
{
    return gridMap(scenario, view, GridDirection::FromStart, options, false);
}

namespace {

/// One classical Runge–Kutta step of dτ/ds = 1/g(x, θ) from x0 (clock θ, first stage k1 given) to
/// x1: its increment of τ, infinity where a stage finds no way; `timed` when the clock changed a
/// stage (k3 ≠ k2, one place at two clock times, or a stage with no way at its clock time that has
/// one at the step's start).
struct StepInTime {
    double dtau = 0.0;
    bool timed = false;
};

StepInTime rk4InTime(const WindField& field, double V, const Vec2& e, const Vec2& n, const Vec2& x0, const Vec2& x1, double theta,
                     double h, double k1)
{
    StepInTime out;
    const Vec2 xm = x0 + 0.5 * h * e;
    const auto stage = [&](const Vec2& x, double clock) {
        const double k = inverseGroundSpeed(field, V, x, clock, e, n);
        if (!std::isfinite(k) && !out.timed && std::isfinite(inverseGroundSpeed(field, V, x, theta, e, n)))
            out.timed = true;
        return k;
    };
    const double k2 = stage(xm, theta + 0.5 * h * k1);
    const double k3 = std::isfinite(k2) ? stage(xm, theta + 0.5 * h * k2) : kInf;
    const double k4 = std::isfinite(k3) ? stage(x1, theta + h * k3) : kInf;
    out.timed = out.timed || (std::isfinite(k3) && k3 != k2);
    out.dtau = std::isfinite(k4) ? h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4) : kInf;
    return out;
}

} // namespace

double detail::segmentDuration(const WindField& field, double airspeed, const Vec2& p0, const Vec2& p1, double clock, int substeps)
{
    const Vec2 D = p1 - p0;
    const double L = D.norm();
    if (!(L > 0.0))
        return 0.0;
    const Vec2 e = D / L;
    return segmentDurationAlong(field, airspeed, p0, p1, e, Vec2(-e.y(), e.x()), L, clock, substeps);
}

double detail::segmentDurationAlong(const WindField& field, double airspeed, const Vec2& p0, const Vec2& p1, const Vec2& e, const Vec2& n,
                                    double L, double clock, int substeps, std::int64_t* steps)
{
    // dτ/ds = F(s, θ) = 1/g(p0 + s e, θ), θ = clock + τ, by the classical Runge–Kutta method; where
    // the wind does not change, k2 = k3 and each step is Simpson's rule. Where the clock changes a
    // step's stages, the step is checked against its two halves (step doubling) and halved, down to
    // 1/1024 of the segment, while they differ by more than 1e-4 of its time or either finds no
    // way; and it is halved first while h·|∂F/∂θ| > 1/4 at its start (∂F/∂θ = −(∂g/∂θ)/g² from
    // ∂w/∂t). The steps then stay short against the time scale on which the wind changes the
    // ground speed, and the arrival non-decreasing in the departure (core/MATH.md § The grid in time).
    const double V = airspeed, shortest = L / 1024.0;
    double h = L / std::max(1, substeps), s = 0.0, tau = 0.0;
    while (s < L) {
        if (steps)
            ++*steps;
        const bool last = s + h >= L * (1.0 - 1e-12);
        if (last)
            h = L - s;
        const Vec2 x0 = s == 0.0 ? p0 : p0 + s * e, x1 = last ? p1 : p0 + (s + h) * e;
        const double theta = clock + tau;
        const Vec2 w = field.velocity(x0, theta);
        const double across = w.dot(n);
        if (!(std::abs(across) < V))
            return kInf;
        const double air = trackAirspeed(V, across), g = w.dot(e) + air;
        if (!(g > 1e-9 * V))
            return kInf;
        const double k1 = 1.0 / g;
        const bool refinable = h > shortest;
        if (refinable) {
            // ∂g/∂θ = ∂w/∂t·e − (w·n)(∂w/∂t·n)/√(V² − (w·n)²)
            const Vec2 dw = field.timeDerivative(x0, theta);
            const double dg = dw.dot(e) - across * dw.dot(n) / air;
            if (!(h * std::abs(dg) * k1 * k1 <= 0.25)) {
                h *= 0.5;
                continue;
            }
        }
        const StepInTime one = rk4InTime(field, V, e, n, x0, x1, theta, h, k1);
        double dtau = one.dtau;
        if (one.timed && refinable) {
            const Vec2 xh = x0 + 0.5 * h * e;
            const StepInTime a = rk4InTime(field, V, e, n, x0, xh, theta, 0.5 * h, k1);
            const double kh = std::isfinite(a.dtau) ? inverseGroundSpeed(field, V, xh, theta + a.dtau, e, n) : kInf;
            const double two = std::isfinite(kh) ? a.dtau + rk4InTime(field, V, e, n, xh, x1, theta + a.dtau, 0.5 * h, kh).dtau : kInf;
            if (!std::isfinite(one.dtau) || !std::isfinite(two) || !(std::abs(one.dtau - two) <= 1e-4 * two)) {
                h *= 0.5;
                continue;
            }
            dtau = two;
        }
        if (!std::isfinite(dtau))
            return kInf;
        tau += dtau;
        if (last)
            break;
        s += h;
    }
    return tau;
}

} // namespace zermelo
