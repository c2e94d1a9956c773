// The caustic and the cut locus of a fan of Jacobi fields (caustic.hpp).
#include "zermelo/theory/caustic.hpp"

#include "search/front_cells.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>

namespace zermelo {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The box around every sample of the fan.
Box sampleBox(const JacobiFan& fan)
{
    Box b{kInf, -kInf, kInf, -kInf};
    for (const JacobiField& r : fan.rays)
        for (const PathSample& p : r.path) {
            b.xMin = std::min(b.xMin, p.x);
            b.xMax = std::max(b.xMax, p.x);
            b.yMin = std::min(b.yMin, p.y);
            b.yMax = std::max(b.yMax, p.y);
        }
    if (!(b.xMin < b.xMax))
        b.xMax = b.xMin + 1e-9;
    if (!(b.yMin < b.yMax))
        b.yMax = b.yMin + 1e-9;
    return b;
}

double gapOrAutomatic(double gap, const JacobiFan& fan)
{
    if (gap > 0.0 && std::isfinite(gap))
        return gap;
    const Box b = sampleBox(fan);
    return 0.05 * std::hypot(b.width(), b.height());
}

/// The sign of J just after the start of a ray: that of the margin V + w·e_β0 (0 when unknown).
int initialSign(const JacobiField& r)
{
    for (std::size_t k = 1; k < r.focus.size(); ++k)
        if (r.focus[k] != 0.0) {
            // Every conjugate point before sample k flipped it once.
            int flips = 0;
            for (const ConjugatePoint& c : r.conjugatePoints)
                flips += c.time <= r.path[k].t;
            return (r.focus[k] > 0.0 ? 1 : -1) * (flips % 2 == 0 ? 1 : -1);
        }
    return 0;
}

/// Whether the fan's rays go all the way round, so that the last ray neighbours the first.
bool wraps(const JacobiFan& fan) { return fan.complete && fan.rays.size() >= 3; }

/// Joins points between consecutive "columns" (rays, or sample times) into polylines: links[i]
/// is the point of the next column joined to point i, or −1; every point has at most one link
/// in and one out. Chains start at points nothing links to; what is left are closed loops.
std::vector<std::vector<int>> chains(const std::vector<int>& next)
{
    const std::size_t n = next.size();
    std::vector<char> hasPrev(n, 0), seen(n, 0);
    for (const int j : next)
        if (j >= 0)
            hasPrev[static_cast<std::size_t>(j)] = 1;
    std::vector<std::vector<int>> out;
    const auto follow = [&](std::size_t start) {
        std::vector<int> chain;
        for (int i = static_cast<int>(start); i >= 0 && !seen[static_cast<std::size_t>(i)]; i = next[static_cast<std::size_t>(i)]) {
            seen[static_cast<std::size_t>(i)] = 1;
            chain.push_back(i);
        }
        return chain;
    };
    for (std::size_t i = 0; i < n; ++i)
        if (!hasPrev[i] && !seen[i])
            out.push_back(follow(i));
    for (std::size_t i = 0; i < n; ++i)
        if (!seen[i]) {
            std::vector<int> loop = follow(i);
            loop.push_back(loop.front()); // closed: the first point again
            out.push_back(std::move(loop));
        }
    return out;
}

/// A candidate link between point i of one column and point j of the next, with its cost.
struct Link {
    double cost;
    int i, j;
};

/// Greedy matching: the cheapest links first, each point linked at most once per side.
std::vector<int> match(std::vector<Link>& links, std::size_t points)
{
    std::sort(links.begin(), links.end(), [](const Link& a, const Link& b) { return a.cost < b.cost; });
    std::vector<int> next(points, -1);
    std::vector<char> taken(points, 0);
    for (const Link& l : links)
        if (next[static_cast<std::size_t>(l.i)] < 0 && !taken[static_cast<std::size_t>(l.j)]) {
            next[static_cast<std::size_t>(l.i)] = l.j;
            taken[static_cast<std::size_t>(l.j)] = 1;
        }
    return next;
}

} // namespace

Caustic caustic(const JacobiFan& fan, const CausticOptions& options)
{
    if (fan.obstacles)
        throw DiagnosticError(Diagnostic(DiagnosticCode::ObstaclesUnsupported));
    if (options.maxOrder < 1)
        throw DiagnosticError(Diagnostic(DiagnosticCode::CausticOrder));
    const double gap = gapOrAutomatic(options.maxGap, fan);
    // The points, flattened, with the first of each ray's.
    struct Point {
        CausticPoint p;
        int ray;
        int sense; ///< the sign ρ takes after it, relative to its start
    };
    std::vector<Point> points;
    std::vector<std::size_t> first(fan.rays.size() + 1, 0);
    for (std::size_t r = 0; r < fan.rays.size(); ++r) {
        first[r] = points.size();
        // Every ray starts with the same sign of ρ = δx·e⊥ (conjugate.cpp: +V t from A, −V t into B),
        // so the order's parity tells the sense in which it changes.
        const JacobiField& ray = fan.rays[r];
        for (const ConjugatePoint& c : ray.conjugatePoints)
            if (c.order <= options.maxOrder)
                points.push_back({{c.position, c.time, ray.heading, c.order}, static_cast<int>(r), c.order % 2 == 0 ? 1 : -1});
    }
    first[fan.rays.size()] = points.size();
    const std::size_t n = fan.rays.size();
    std::vector<Link> links;
    for (std::size_t r = 0; r < n; ++r) {
        if (r + 1 == n && !wraps(fan))
            break;
        const std::size_t q = (r + 1) % n;
        for (std::size_t a = first[r]; a < first[r + 1]; ++a)
            for (std::size_t b = first[q]; b < first[q + 1]; ++b) {
                const double d = (points[a].p.position - points[b].p.position).norm();
                if (points[a].sense == points[b].sense && d <= gap)
                    links.push_back({d, static_cast<int>(a), static_cast<int>(b)});
            }
    }
    Caustic out;
    for (const auto& chain : chains(match(links, points.size()))) {
        std::vector<CausticPoint> branch;
        branch.reserve(chain.size());
        for (const int i : chain)
            branch.push_back(points[static_cast<std::size_t>(i)].p);
        out.branches.push_back(std::move(branch));
    }
    return out;
}

namespace {

/// The fan as the cut locus reads it: rays by index, samples by time index.
class FanView {
public:
    FanView(const JacobiFan& fan) : m_fan(fan), m_n(static_cast<int>(fan.rays.size())), m_wraps(wraps(fan)), m_prefix(fan.stationary)
    {
        m_usable.resize(fan.rays.size());
        if (!m_prefix)
            m_positive.resize(fan.rays.size());
        for (std::size_t r = 0; r < fan.rays.size(); ++r) {
            const JacobiField& ray = fan.rays[r];
            // Samples of a minimum-principle ray before its first conjugate point: on the front's
            // locally optimal sheets. In a stationary wind the margin keeps the sign it has at the
            // origin; in one that changes with time the ray is a minimum-principle extremal to its
            // sample k where the margin there is positive (core/MATH.md § Fans and baselines in time),
            // which before the first conjugate point (ρ keeps its starting sign, J = ±ρ m) is where
            // J_k > 0.
            const double tc = ray.conjugatePoints.empty() ? kInf : ray.conjugatePoints.front().time;
            std::size_t k = 0;
            if (!m_prefix || initialSign(ray) > 0)
                while (k < ray.path.size() && ray.path[k].t < tc)
                    ++k;
            m_usable[r] = k;
            if (!m_prefix) {
                std::vector<char>& positive = m_positive[r];
                positive.assign(k, 0);
                for (std::size_t i = 1; i < k; ++i)
                    positive[i] = ray.focus[i] > 0.0;
                if (k > 0)
                    positive[0] = initialSign(ray) > 0;
            }
        }
        std::size_t samples = 0;
        for (const JacobiField& r : fan.rays)
            samples = std::max(samples, r.path.size());
        m_samples = static_cast<int>(samples);
        m_dt = samples > 1 ? fan.duration / static_cast<double>(samples - 1) : fan.duration;
    }

    int rays() const { return m_n; }
    int samples() const { return m_samples; }
    double dt() const { return m_dt; }
    /// The segments are (r, r + 1); the last one closes the fan when it goes all the way round.
    int segments() const { return m_wraps ? m_n : m_n - 1; }
    int nextRay(int r) const { return r + 1 == m_n ? 0 : r + 1; }
    double dBeta() const { return kTwoPi / m_n; }
    bool has(int r, int k) const { return static_cast<std::size_t>(k) < ray(r).path.size(); }
    bool usable(int r, int k) const
    {
        const auto ray = static_cast<std::size_t>(r), sample = static_cast<std::size_t>(k);
        return sample < m_usable[ray] && (m_prefix || m_positive[ray][sample]);
    }
    /// The usable samples of each ray are a prefix of it (a stationary wind).
    bool prefix() const { return m_prefix; }
    Vec2 x(int r, int k) const { return ray(r).path[static_cast<std::size_t>(k)].position(); }
    Vec2 dx(int r, int k) const { return ray(r).variation[static_cast<std::size_t>(k)]; }
    double t(int k) const { return k * m_dt; }
    double heading(int r) const { return ray(r).heading; }
    /// Cyclic distance between two segment (or ray) indices.
    int distance(int a, int b) const
    {
        const int d = std::abs(a - b);
        return m_wraps ? std::min(d, m_n - d) : d;
    }

private:
    const JacobiField& ray(int r) const { return m_fan.rays[static_cast<std::size_t>(r)]; }
    const JacobiFan& m_fan;
    int m_n;
    bool m_wraps;
    bool m_prefix;
    std::vector<std::size_t> m_usable;
    std::vector<std::vector<char>> m_positive; ///< a wind that changes with time: the margin > 0 at each sample
    int m_samples = 0;
    double m_dt = 0.0;
};

/// A uniform grid of buckets over a box holding item indices (compressed rows).
class Buckets {
public:
    Buckets(const Box& box, int side) : m_box(box), m_side(side), m_start(static_cast<std::size_t>(side) * side + 1, 0) {}

    /// The buckets overlapped by [lo, hi], clamped to the grid.
    std::tuple<int, int, int, int> range(const Vec2& lo, const Vec2& hi) const
    {
        return {cell(lo.x(), m_box.xMin, m_box.width()), cell(hi.x(), m_box.xMin, m_box.width()), cell(lo.y(), m_box.yMin, m_box.height()),
                cell(hi.y(), m_box.yMin, m_box.height())};
    }
    int side() const { return m_side; }
    int bucket(const Vec2& p) const
    {
        return cell(p.y(), m_box.yMin, m_box.height()) * m_side + cell(p.x(), m_box.xMin, m_box.width());
    }

    /// Fills the buckets from (lo, hi) boxes: two passes, counting and placing.
    void fill(const std::vector<std::pair<Vec2, Vec2>>& boxes)
    {
        std::vector<std::tuple<int, int, int, int>> ranges(boxes.size());
        for (std::size_t i = 0; i < boxes.size(); ++i)
            ranges[i] = range(boxes[i].first, boxes[i].second);
        for (int pass = 0; pass < 2; ++pass) {
            std::vector<std::size_t> cursor;
            if (pass == 1) {
                for (std::size_t b = 1; b < m_start.size(); ++b)
                    m_start[b] += m_start[b - 1];
                m_items.assign(m_start.back(), 0);
                cursor.assign(m_start.begin(), m_start.end() - 1);
            }
            for (std::size_t i = 0; i < boxes.size(); ++i) {
                const auto [i0, i1, j0, j1] = ranges[i];
                for (int j = j0; j <= j1; ++j)
                    for (int c = i0; c <= i1; ++c) {
                        const auto b = static_cast<std::size_t>(j * m_side + c);
                        if (pass == 0)
                            ++m_start[b + 1];
                        else
                            m_items[cursor[b]++] = static_cast<int>(i);
                    }
            }
        }
    }

    const int* begin(int b) const { return m_items.data() + m_start[static_cast<std::size_t>(b)]; }
    const int* end(int b) const { return m_items.data() + m_start[static_cast<std::size_t>(b) + 1]; }

private:
    int cell(double v, double lo, double width) const
    {
        return std::clamp(static_cast<int>(std::floor((v - lo) / width * m_side)), 0, m_side - 1);
    }
    Box m_box;
    int m_side;
    std::vector<std::size_t> m_start;
    std::vector<int> m_items;
};

/// Where two segments of one wavefront cross: segment a is (ray a, ray a + 1) at parameter u.
struct Crossing {
    int a, b;
    double u, v;
    Vec2 p;
    double sine; ///< of the angle between them
};

/// p = a0 + u (a1 − a0) = b0 + v (b1 − b0) with u, v ∈ [0, 1), or nothing.
bool intersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1, double& u, double& v)
{
    const Vec2 da = a1 - a0, db = b1 - b0, d0 = b0 - a0;
    const double den = detail::cross(da, db);
    if (!(std::abs(den) > 0.0))
        return false;
    u = detail::cross(d0, db) / den;
    v = detail::cross(d0, da) / den;
    return u >= 0.0 && u < 1.0 && v >= 0.0 && v < 1.0;
}

/// The crossings of the usable, short segments of the wavefront at sample k, by sweeping the
/// segments in order of their smallest x (a few hundred segments: no grid needed).
std::vector<Crossing> frontCrossings(const FanView& fan, int k, double gap)
{
    struct Segment {
        int s;
        Vec2 p, q, lo, hi;
    };
    std::vector<Segment> segs;
    segs.reserve(static_cast<std::size_t>(fan.segments()));
    for (int s = 0; s < fan.segments(); ++s) {
        const int r = fan.nextRay(s);
        if (!fan.usable(s, k) || !fan.usable(r, k))
            continue;
        const Vec2 p = fan.x(s, k), q = fan.x(r, k);
        if ((p - q).norm() <= gap)
            segs.push_back({s, p, q, p.cwiseMin(q), p.cwiseMax(q)});
    }
    // Sorted by their smallest x through a key per segment (moving the segments themselves costs more).
    std::vector<std::pair<double, int>> order(segs.size());
    for (std::size_t i = 0; i < segs.size(); ++i)
        order[i] = {segs[i].lo.x(), static_cast<int>(i)};
    std::sort(order.begin(), order.end());
    std::vector<Crossing> out;
    for (std::size_t i = 0; i < order.size(); ++i)
        for (std::size_t j = i + 1; j < order.size() && order[j].first <= segs[static_cast<std::size_t>(order[i].second)].hi.x(); ++j) {
            const Segment &A = segs[static_cast<std::size_t>(order[i].second)], &B = segs[static_cast<std::size_t>(order[j].second)];
            if (B.lo.y() > A.hi.y() || B.hi.y() < A.lo.y() || fan.distance(A.s, B.s) < 2)
                continue; // apart, or neighbours sharing a ray
            double u = 0.0, v = 0.0;
            if (!intersect(A.p, A.q, B.p, B.q, u, v))
                continue;
            const Vec2 p = A.p + u * (A.q - A.p);
            const double sine = std::abs(detail::cross((A.q - A.p).normalized(), (B.q - B.p).normalized()));
            const bool ordered = A.s < B.s;
            out.push_back({ordered ? A.s : B.s, ordered ? B.s : A.s, ordered ? u : v, ordered ? v : u, p, sine});
        }
    return out;
}

/// The linear interpolant of the vertex times at p, +∞ outside the triangle.
double triangleTime(const Vec2& p, const Vec2& q0, double t0, const Vec2& q1, double t1, const Vec2& q2, double t2)
{
    const double area = detail::cross(q1 - q0, q2 - q0);
    if (!(std::abs(area) > 0.0))
        return kInf;
    const double l1 = detail::cross(p - q0, q2 - q0) / area, l2 = detail::cross(q1 - q0, p - q0) / area, l0 = 1.0 - l1 - l2;
    if (l0 < 0.0 || l1 < 0.0 || l2 < 0.0)
        return kInf;
    return l0 * t0 + l1 * t1 + l2 * t2;
}

/// Marks the crossings that a cell of the fan (rays r, r + 1 between samples k, k + 1) reaches
/// earlier than `slack` before their own time, by linear interpolation of the time over the cell's
/// two triangles. Only cells of rays before their first conjugate point count: the optimal path to
/// a point is an extremal of the fan with none before it, so a point reached earlier at all is
/// reached earlier by those. Cells wider than the gap are skipped (they would claim ground no ray
/// visits). The crossings sit in buckets and every cell is visited once.
std::vector<char> reachedEarlier(const FanView& fan, double gap, const std::vector<std::pair<int, Crossing>>& crossings, double slack)
{
    std::vector<char> out(crossings.size(), 0);
    Box box{kInf, -kInf, kInf, -kInf};
    std::vector<std::pair<Vec2, Vec2>> points;
    int last = 0;
    for (const auto& [k, c] : crossings) {
        points.emplace_back(c.p, c.p);
        box = {std::min(box.xMin, c.p.x()), std::max(box.xMax, c.p.x()), std::min(box.yMin, c.p.y()), std::max(box.yMax, c.p.y())};
        last = std::max(last, k);
    }
    box.xMax = std::max(box.xMax, box.xMin + 1e-9);
    box.yMax = std::max(box.yMax, box.yMin + 1e-9);
    Buckets buckets(box, std::clamp(static_cast<int>(std::sqrt(static_cast<double>(crossings.size()))), 1, 64));
    buckets.fill(points);
    for (int s = 0; s < fan.segments(); ++s) {
        const int r = fan.nextRay(s);
        for (int k = 0; k < last; ++k) {
            if (!fan.usable(s, k + 1) || !fan.usable(r, k + 1)) {
                if (fan.prefix())
                    break; // the usable samples are a prefix: none later is
                continue;
            }
            if (!fan.prefix() && (!fan.usable(s, k) || !fan.usable(r, k)))
                continue;
            const Vec2 a0 = fan.x(s, k), a1 = fan.x(s, k + 1), b0 = fan.x(r, k), b1 = fan.x(r, k + 1);
            const Vec2 lo = a0.cwiseMin(a1).cwiseMin(b0).cwiseMin(b1), hi = a0.cwiseMax(a1).cwiseMax(b0).cwiseMax(b1);
            if (hi.x() < box.xMin || lo.x() > box.xMax || hi.y() < box.yMin || lo.y() > box.yMax)
                continue;
            if ((b0 - a0).norm() > gap || (b1 - a1).norm() > gap)
                continue;
            const double t0 = fan.t(k), t1 = fan.t(k + 1);
            const auto [i0, i1, j0, j1] = buckets.range(lo, hi);
            for (int j = j0; j <= j1; ++j)
                for (int i = i0; i <= i1; ++i)
                    for (const int* m = buckets.begin(j * buckets.side() + i); m != buckets.end(j * buckets.side() + i); ++m) {
                        const auto idx = static_cast<std::size_t>(*m);
                        const double before = fan.t(crossings[idx].first) - slack;
                        if (out[idx] || t0 >= before)
                            continue;
                        const Vec2& p = crossings[idx].second.p;
                        out[idx] = triangleTime(p, a0, t0, a1, t1, b1, t1) < before || triangleTime(p, a0, t0, b1, t1, b0, t0) < before;
                    }
        }
    }
    return out;
}

/// The wavefront between rays s and s + 1 at sample k as the cubic Hermite interpolant in β of
/// their positions and Jacobi fields: its point and derivative at u ∈ [0, 1] (in units of Δβ).
struct HermiteEdge {
    Vec2 p0, m0, p1, m1;
    HermiteEdge(const FanView& fan, int s, int k)
        : p0(fan.x(s, k)), m0(fan.dx(s, k) * fan.dBeta()), p1(fan.x(fan.nextRay(s), k)), m1(fan.dx(fan.nextRay(s), k) * fan.dBeta())
    {
    }
    Vec2 at(double u) const
    {
        const double u2 = u * u, u3 = u2 * u;
        return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
    }
    Vec2 derivative(double u) const
    {
        const double u2 = u * u;
        return (6 * u2 - 6 * u) * p0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * p1 + (3 * u2 - 2 * u) * m1;
    }
};

/// The crossing of the two edges' Hermite curves by Newton's method from the chords' crossing
/// (u, v); false (and u, v unchanged) when it does not converge inside the edges.
bool refineCrossing(const HermiteEdge& a, const HermiteEdge& b, double& u, double& v)
{
    double x = u, y = v;
    for (int it = 0; it < 8; ++it) {
        const Vec2 f = a.at(x) - b.at(y);
        const Vec2 da = a.derivative(x), db = -b.derivative(y);
        const double det = detail::cross(da, db);
        if (!(std::abs(det) > 0.0))
            return false;
        const Vec2 step = detail::solve2(da, db, f, det);
        x -= step.x();
        y -= step.y();
        if (!(x > -0.25 && x < 1.25 && y > -0.25 && y < 1.25))
            return false;
        if (step.norm() < 1e-13)
            break;
    }
    if ((a.at(x) - b.at(y)).norm() > 1e-9 * (1.0 + a.p0.norm()))
        return false;
    u = x;
    v = y;
    return true;
}

/// The cut points at every sample time, each with the segments it lies on.
struct TimedCut {
    CutPoint point;
    int k, a, b;
};

std::vector<TimedCut> cutPoints(const FanView& fan, double gap)
{
    // The crossings of every wavefront first, then the fan's cells up to the last of them.
    std::vector<std::pair<int, Crossing>> crossings;
    for (int k = 1; k < fan.samples(); ++k)
        for (const Crossing& c : frontCrossings(fan, k, gap))
            crossings.emplace_back(k, c);
    std::vector<TimedCut> out;
    if (crossings.empty())
        return out;
    const std::vector<char> earlier = reachedEarlier(fan, gap, crossings, 0.25 * fan.dt());
    for (std::size_t i = 0; i < crossings.size(); ++i) {
        if (earlier[i])
            continue;
        const auto& [k, c] = crossings[i];
        TimedCut cut;
        cut.k = k;
        cut.a = c.a;
        cut.b = c.b;
        // On the Hermite curves of the two edges (the front between the rays, O(Δβ⁴) from it where
        // the chords are O(Δβ²)); how far that moved the point from the chords' crossing is its
        // stated error (the chords' error, an upper estimate of the curves').
        const HermiteEdge ea(fan, c.a, k), eb(fan, c.b, k);
        double u = c.u, v = c.v;
        const bool refined = refineCrossing(ea, eb, u, v);
        cut.point.position = refined ? ea.at(u) : c.p;
        cut.point.time = fan.t(k);
        cut.point.headings[0] = wrapAngle(fan.heading(c.a) + u * fan.dBeta());
        cut.point.headings[1] = wrapAngle(fan.heading(c.b) + v * fan.dBeta());
        cut.point.error = refined ? (cut.point.position - c.p).norm()
                                  : ((ea.at(c.u) - c.p).norm() + (eb.at(c.v) - c.p).norm()) / std::max(c.sine, 1e-6);
        out.push_back(cut);
    }
    return out;
}

} // namespace

CutLocus cutLocus(const JacobiFan& fan, const CutLocusOptions& options)
{
    if (fan.obstacles)
        throw DiagnosticError(Diagnostic(DiagnosticCode::ObstaclesUnsupported));
    CutLocus out;
    if (fan.rays.size() < 3)
        return out;
    const Box box = sampleBox(fan);
    const double gap = options.maxGap > 0.0 && std::isfinite(options.maxGap) ? options.maxGap
                                                                            : 0.05 * std::hypot(box.width(), box.height());
    const FanView view(fan);
    const std::vector<TimedCut> cuts = cutPoints(view, gap);
    // Cut points of successive times are one branch where their segments are near in heading:
    // within a 24th of the circle (and four rays at least) for both, and within the gap in space.
    const int jump = std::max(4, view.rays() / 24);
    std::vector<Link> links;
    for (std::size_t i = 0, j = 0; i < cuts.size(); ++i) {
        while (j < cuts.size() && cuts[j].k <= cuts[i].k)
            ++j;
        for (std::size_t m = j; m < cuts.size() && cuts[m].k == cuts[i].k + 1; ++m) {
            const TimedCut &c = cuts[i], &d = cuts[m];
            const int index = std::min(std::max(view.distance(c.a, d.a), view.distance(c.b, d.b)),
                                       std::max(view.distance(c.a, d.b), view.distance(c.b, d.a)));
            const double dist = (c.point.position - d.point.position).norm();
            if (index <= jump && dist <= gap)
                links.push_back({index + dist / gap, static_cast<int>(i), static_cast<int>(m)});
        }
    }
    for (const auto& chain : chains(match(links, cuts.size()))) {
        std::vector<CutPoint> branch;
        for (const int i : chain) {
            branch.push_back(cuts[static_cast<std::size_t>(i)].point);
            out.resolution = std::max(out.resolution, branch.back().error);
        }
        out.branches.push_back(std::move(branch));
    }
    return out;
}

} // namespace zermelo
