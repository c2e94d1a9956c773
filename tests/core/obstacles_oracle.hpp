// Oracles of the fastest paths round no-fly zones, written for the tests and sharing nothing with
// the solver (nor with Obstacles' own geometry): the point's and the segment's tests against the
// zones, the calm-air shortest path by the tangent visibility graph, a brute-force Dijkstra on a
// fine lattice of straight segments, and the fastest path round a disk in a uniform wind by a
// minimisation over the two junction angles.
#pragma once

#include "zermelo/base/obstacles.hpp"
#include "zermelo/base/types.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>
#include <variant>
#include <vector>

namespace zermelo::test::oracle {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The distance from p to the segment a–b.
inline double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b)
{
    const Vec2 d = b - a;
    const double len2 = d.squaredNorm();
    double s = len2 > 0.0 ? (p - a).dot(d) / len2 : 0.0;
    s = std::min(1.0, std::max(0.0, s));
    return (a + s * d - p).norm();
}

/// p strictly inside the polygon, by its winding number (the polygon's orientation does not matter).
inline bool insidePolygon(const std::vector<Vec2>& v, const Vec2& p)
{
    int winding = 0;
    for (std::size_t k = 0; k < v.size(); ++k) {
        const Vec2& a = v[k];
        const Vec2& b = v[(k + 1) % v.size()];
        const double side = cross2(b - a, p - a);
        if (a.y() <= p.y()) {
            if (b.y() > p.y() && side > 0.0)
                ++winding;
        } else if (b.y() <= p.y() && side < 0.0) {
            --winding;
        }
    }
    return winding != 0;
}

/// The signed distance from p to one zone's boundary, negative inside.
inline double signedDistance(const ObstacleShape& shape, const Vec2& p)
{
    if (const auto* c = std::get_if<CircleZone>(&shape))
        return (p - c->center).norm() - c->radius;
    const auto& v = std::get<PolygonZone>(shape).vertices;
    double d = kInf;
    for (std::size_t k = 0; k < v.size(); ++k)
        d = std::min(d, distanceToSegment(p, v[k], v[(k + 1) % v.size()]));
    return insidePolygon(v, p) ? -d : d;
}

/// The least signed distance from p over the zones (but `skip`): negative when p lies in one,
/// +infinity without zones.
inline double leastDistance(const Obstacles& zones, const Vec2& p, int skip = -1)
{
    double d = kInf;
    for (std::size_t i = 0; i < zones.shapes.size(); ++i)
        if (static_cast<int>(i) != skip)
            d = std::min(d, signedDistance(zones.shapes[i], p));
    return d;
}

/// The segment a–b goes deeper than `tol` into a zone. A disk: the segment's distance from the
/// centre below R − tol. A polygon: the segment cut at every meeting with an edge (and at the
/// feet of the vertices, for edges along it) into pieces each wholly inside or outside, nine
/// points of each piece tested.
inline bool segmentBlocked(const Obstacles& zones, const Vec2& a, const Vec2& b, double tol)
{
    const Vec2 d = b - a;
    const double len = d.norm();
    for (const ObstacleShape& shape : zones.shapes) {
        if (const auto* c = std::get_if<CircleZone>(&shape)) {
            if (distanceToSegment(c->center, a, b) < c->radius - tol)
                return true;
            continue;
        }
        const auto& v = std::get<PolygonZone>(shape).vertices;
        // Far from the polygon's bounding box: clear of it.
        double x0 = kInf, x1 = -kInf, y0 = kInf, y1 = -kInf;
        for (const Vec2& p : v) {
            x0 = std::min(x0, p.x());
            x1 = std::max(x1, p.x());
            y0 = std::min(y0, p.y());
            y1 = std::max(y1, p.y());
        }
        if (std::max(a.x(), b.x()) <= x0 || std::min(a.x(), b.x()) >= x1 || std::max(a.y(), b.y()) <= y0 || std::min(a.y(), b.y()) >= y1)
            continue;
        if (len == 0.0) {
            if (signedDistance(shape, a) < -tol)
                return true;
            continue;
        }
        std::vector<double> cuts{0.0, 1.0};
        for (std::size_t k = 0; k < v.size(); ++k) {
            const Vec2& p = v[k];
            const Vec2& q = v[(k + 1) % v.size()];
            const Vec2 e = q - p;
            const double den = cross2(d, e);
            if (std::abs(den) > 1e-13 * len * e.norm()) {
                const double s = cross2(p - a, e) / den, u = cross2(p - a, d) / den;
                if (s > 0.0 && s < 1.0 && u >= -1e-9 && u <= 1.0 + 1e-9)
                    cuts.push_back(s);
            }
            const double foot = (p - a).dot(d) / (len * len);
            if (foot > 0.0 && foot < 1.0)
                cuts.push_back(foot);
        }
        std::sort(cuts.begin(), cuts.end());
        for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
            const double s0 = cuts[k], s1 = cuts[k + 1];
            if ((s1 - s0) * len <= 2.0 * tol)
                continue; // no point of it can be deeper than tol
            for (int m = 1; m <= 9; ++m)
                if (signedDistance(shape, a + (s0 + (s1 - s0) * m / 10.0) * d) < -tol)
                    return true;
        }
    }
    return false;
}

/// The scale of a layout: the largest of |A|, |B|, |B − A| and the zones' extents (km).
inline double layoutScale(const Obstacles& zones, const Vec2& A, const Vec2& B)
{
    double s = std::max({A.norm(), B.norm(), (B - A).norm()});
    for (const ObstacleShape& shape : zones.shapes) {
        if (const auto* c = std::get_if<CircleZone>(&shape))
            s = std::max(s, c->center.norm() + c->radius);
        else
            for (const Vec2& p : std::get<PolygonZone>(shape).vertices)
                s = std::max(s, p.norm());
    }
    return s;
}

/// The angles (rad) at which the circle (c, r) meets another zone's boundary.
inline std::vector<double> circleCrossings(const Vec2& c, double r, const ObstacleShape& other)
{
    std::vector<double> out;
    if (const auto* o = std::get_if<CircleZone>(&other)) {
        const Vec2 dc = o->center - c;
        const double d = dc.norm();
        if (d == 0.0 || d > r + o->radius || d < std::abs(r - o->radius))
            return out;
        const double theta = std::atan2(dc.y(), dc.x());
        const double half = std::acos(std::clamp((r * r + d * d - o->radius * o->radius) / (2.0 * r * d), -1.0, 1.0));
        out = {theta - half, theta + half};
        return out;
    }
    const auto& v = std::get<PolygonZone>(other).vertices;
    for (std::size_t k = 0; k < v.size(); ++k) {
        const Vec2 p = v[k] - c, e = v[(k + 1) % v.size()] - v[k];
        // |p + s e|² = r²
        const double qa = e.squaredNorm(), qb = 2.0 * p.dot(e), qc = p.squaredNorm() - r * r;
        const double disc = qb * qb - 4.0 * qa * qc;
        if (qa == 0.0 || disc < 0.0)
            continue;
        for (double sgn : {-1.0, 1.0}) {
            const double s = (-qb + sgn * std::sqrt(disc)) / (2.0 * qa);
            if (s >= 0.0 && s <= 1.0) {
                const Vec2 q = p + s * e;
                out.push_back(std::atan2(q.y(), q.x()));
            }
        }
    }
    return out;
}

/// The arc of circle `circle` (zone index) from angle a0 to a1 > a0 (counter-clockwise) stays out
/// of every other zone, to `tol`: cut at its meetings with their boundaries, three points of each
/// piece tested.
inline bool arcBlocked(const Obstacles& zones, int circle, double a0, double a1, double tol)
{
    const auto& c = std::get<CircleZone>(zones.shapes[static_cast<std::size_t>(circle)]);
    std::vector<double> cuts{a0, a1};
    for (std::size_t i = 0; i < zones.shapes.size(); ++i) {
        if (static_cast<int>(i) == circle)
            continue;
        for (double t : circleCrossings(c.center, c.radius, zones.shapes[i])) {
            // Its representative in [a0, a0 + 2π).
            t = a0 + std::fmod(std::fmod(t - a0, kTwoPi) + kTwoPi, kTwoPi);
            if (t > a0 && t < a1)
                cuts.push_back(t);
        }
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
        for (double f : {0.25, 0.5, 0.75}) {
            const double t = cuts[k] + f * (cuts[k + 1] - cuts[k]);
            if (leastDistance(zones, c.center + c.radius * Vec2(std::cos(t), std::sin(t)), circle) < -tol)
                return true;
        }
    return false;
}

/// The calm-air shortest path A → B round the zones: its length (km; +infinity when the zones
/// wall A or B in) and the path, its arcs sampled every ~1°.
struct ShortestPath {
    double length = kInf;
    std::vector<Vec2> points;
    int arcs = 0; ///< the arcs of circles on it
};

/// The tangent visibility graph: the nodes are A, B, every polygon vertex and, on every circle,
/// the tangent points of the common tangents to the other circles and of the tangents from A, B
/// and the vertices; the edges the straight segments between them clear of every zone (to
/// `tol`), tangent to the circles at circle nodes, and the arcs between consecutive nodes of a
/// circle that stay out of the other zones. Dijkstra then gives the shortest path: the shortest
/// path round disks and polygons is made of such pieces (segments tangent to the circles or
/// through convex vertices, and arcs of circles).
inline ShortestPath shortestCalmPath(const Obstacles& zones, const Vec2& A, const Vec2& B, double tol)
{
    struct Node {
        Vec2 p;
        int circle = -1;
        double angle = 0.0;
    };
    struct Edge {
        int to;
        double length;
        int circle;    // −1: a segment; else an arc counter-clockwise (forward) or clockwise
        double from, span; // the arc's start angle and signed span
    };
    std::vector<Node> nodes{{A}, {B}};
    std::vector<std::vector<Edge>> adj(2);
    const auto addNode = [&](const Vec2& p, int circle = -1, double angle = 0.0) {
        nodes.push_back({p, circle, angle});
        adj.emplace_back();
        return static_cast<int>(nodes.size()) - 1;
    };
    const auto addSegment = [&](int i, int j) {
        const Vec2 a = nodes[static_cast<std::size_t>(i)].p, b = nodes[static_cast<std::size_t>(j)].p;
        if (segmentBlocked(zones, a, b, tol))
            return;
        const double len = (b - a).norm();
        adj[static_cast<std::size_t>(i)].push_back({j, len, -1, 0.0, 0.0});
        adj[static_cast<std::size_t>(j)].push_back({i, len, -1, 0.0, 0.0});
    };
    std::vector<int> points{0, 1}; // A, B and the vertices
    for (const ObstacleShape& shape : zones.shapes)
        if (const auto* poly = std::get_if<PolygonZone>(&shape))
            for (const Vec2& v : poly->vertices)
                points.push_back(addNode(v));
    std::vector<int> circles;
    for (std::size_t i = 0; i < zones.shapes.size(); ++i)
        if (std::holds_alternative<CircleZone>(zones.shapes[i]))
            circles.push_back(static_cast<int>(i));
    const auto circleOf = [&](int i) -> const CircleZone& { return std::get<CircleZone>(zones.shapes[static_cast<std::size_t>(i)]); };
    const auto onCircle = [&](int i, double angle) {
        const CircleZone& c = circleOf(i);
        return addNode(c.center + c.radius * Vec2(std::cos(angle), std::sin(angle)), i, angle);
    };
    // Point to point.
    for (std::size_t a = 0; a < points.size(); ++a)
        for (std::size_t b = a + 1; b < points.size(); ++b)
            addSegment(points[a], points[b]);
    // The tangents from the points to the circles.
    for (int i : circles) {
        const CircleZone& c = circleOf(i);
        for (int k : points) {
            const Vec2 rel = nodes[static_cast<std::size_t>(k)].p - c.center;
            const double d = rel.norm();
            if (d <= c.radius)
                continue;
            const double theta = std::atan2(rel.y(), rel.x()), alpha = std::acos(c.radius / d);
            for (double sgn : {-1.0, 1.0})
                addSegment(k, onCircle(i, theta + sgn * alpha));
        }
    }
    // The common tangents of two circles: n·(c2 − c1) = r1 ∓ r2, touching at c1 + r1 n and
    // c2 ± r2 n (outer: the same side, inner: opposite sides).
    for (std::size_t a = 0; a < circles.size(); ++a)
        for (std::size_t b = a + 1; b < circles.size(); ++b) {
            const CircleZone& c1 = circleOf(circles[a]);
            const CircleZone& c2 = circleOf(circles[b]);
            const Vec2 dc = c2.center - c1.center;
            const double d = dc.norm(), theta = std::atan2(dc.y(), dc.x());
            for (double side : {1.0, -1.0}) { // outer, inner
                const double q = (c1.radius - side * c2.radius) / d;
                if (!(std::abs(q) < 1.0))
                    continue;
                const double alpha = std::acos(q);
                for (double sgn : {-1.0, 1.0}) {
                    const double phi = theta + sgn * alpha;
                    addSegment(onCircle(circles[a], phi), onCircle(circles[b], side > 0.0 ? phi : phi + kPi));
                }
            }
        }
    // The arcs between consecutive nodes of each circle, where they keep out of the other zones.
    for (int i : circles) {
        const CircleZone& c = circleOf(i);
        std::vector<std::pair<double, int>> on;
        for (std::size_t k = 0; k < nodes.size(); ++k)
            if (nodes[k].circle == i)
                on.emplace_back(std::fmod(std::fmod(nodes[k].angle, kTwoPi) + kTwoPi, kTwoPi), static_cast<int>(k));
        if (on.size() < 2)
            continue;
        std::sort(on.begin(), on.end());
        for (std::size_t k = 0; k < on.size(); ++k) {
            const auto [a0, n0] = on[k];
            const auto [a1raw, n1] = on[(k + 1) % on.size()];
            const double a1 = k + 1 < on.size() ? a1raw : a1raw + kTwoPi;
            if (arcBlocked(zones, i, a0, a1, tol))
                continue;
            const double len = c.radius * (a1 - a0);
            adj[static_cast<std::size_t>(n0)].push_back({n1, len, i, a0, a1 - a0});
            adj[static_cast<std::size_t>(n1)].push_back({n0, len, i, a1, a0 - a1});
        }
    }
    // Dijkstra from A.
    std::vector<double> dist(nodes.size(), kInf);
    std::vector<std::pair<int, Edge>> previous(nodes.size(), {-1, Edge{}});
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    dist[0] = 0.0;
    queue.push({0.0, 0});
    while (!queue.empty()) {
        const auto [du, u] = queue.top();
        queue.pop();
        if (du > dist[static_cast<std::size_t>(u)])
            continue;
        for (const Edge& e : adj[static_cast<std::size_t>(u)])
            if (du + e.length < dist[static_cast<std::size_t>(e.to)]) {
                dist[static_cast<std::size_t>(e.to)] = du + e.length;
                previous[static_cast<std::size_t>(e.to)] = {u, e};
                queue.push({du + e.length, e.to});
            }
    }
    ShortestPath out;
    out.length = dist[1];
    if (!std::isfinite(out.length))
        return out;
    std::vector<Vec2> reversed{B};
    for (int v = 1; v != 0;) {
        const auto& [u, e] = previous[static_cast<std::size_t>(v)];
        if (e.circle >= 0) {
            ++out.arcs;
            const CircleZone& c = circleOf(e.circle);
            const int n = std::max(1, static_cast<int>(std::ceil(std::abs(e.span) / (kPi / 180.0))));
            for (int m = n - 1; m >= 1; --m) {
                const double t = e.from + e.span * m / n;
                reversed.push_back(c.center + c.radius * Vec2(std::cos(t), std::sin(t)));
            }
        }
        reversed.push_back(nodes[static_cast<std::size_t>(u)].p);
        v = u;
    }
    out.points.assign(reversed.rbegin(), reversed.rend());
    return out;
}

/// The brute force: Dijkstra on the lattice of `n` cells along the box's longer side (square
/// cells), every node outside the zones linked to the nodes at the primitive offsets (i, j),
/// max(|i|, |j|) ≤ radius, by the straight segments clear of the zones (to `tol`), A and B to every
/// node within radius cells and to each other. `cost(a, b)` is the time of the straight flight
/// a → b (+infinity where it cannot be flown). Returns the least time A → B over the chains of
/// such segments (+infinity when there is none): a path that can be flown, so an upper bound of
/// the optimum, within the stencil's directional error and a few cells of it.
template <class Cost>
double latticeTime(const Obstacles& zones, const Vec2& A, const Vec2& B, const Box& box, int n, int radius, Cost cost, double tol)
{
    const double h = std::max(box.xMax - box.xMin, box.yMax - box.yMin) / n;
    const int nx = static_cast<int>(std::ceil((box.xMax - box.xMin) / h)) + 1;
    const int ny = static_cast<int>(std::ceil((box.yMax - box.yMin) / h)) + 1;
    const auto at = [&](int i, int j) { return Vec2(box.xMin + i * h, box.yMin + j * h); };
    const int cells = nx * ny, a = cells, b = cells + 1;
    std::vector<char> free(static_cast<std::size_t>(cells));
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            free[static_cast<std::size_t>(j * nx + i)] = leastDistance(zones, at(i, j)) >= -tol;
    std::vector<std::pair<int, int>> offsets;
    for (int i = -radius; i <= radius; ++i)
        for (int j = -radius; j <= radius; ++j)
            if ((i != 0 || j != 0) && std::gcd(std::abs(i), std::abs(j)) == 1)
                offsets.emplace_back(i, j);
    const auto position = [&](int k) { return k == a ? A : (k == b ? B : at(k % nx, k / nx)); };
    std::vector<double> dist(static_cast<std::size_t>(cells + 2), kInf);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    dist[static_cast<std::size_t>(a)] = 0.0;
    queue.push({0.0, a});
    const auto relax = [&](int u, int v, double du) {
        const Vec2 p = position(u), q = position(v);
        if (segmentBlocked(zones, p, q, tol))
            return;
        const double t = du + cost(p, q);
        if (t < dist[static_cast<std::size_t>(v)]) {
            dist[static_cast<std::size_t>(v)] = t;
            queue.push({t, v});
        }
    };
    const double reach = radius * h * (1.0 + 1e-12);
    while (!queue.empty()) {
        const auto [du, u] = queue.top();
        queue.pop();
        if (du > dist[static_cast<std::size_t>(u)])
            continue;
        if (u == b)
            break;
        const Vec2 p = position(u);
        if (u == a) {
            relax(a, b, du);
            for (int k = 0; k < cells; ++k)
                if (free[static_cast<std::size_t>(k)] && (position(k) - A).norm() <= reach)
                    relax(a, k, du);
            continue;
        }
        const int i = u % nx, j = u / nx;
        for (const auto& [di, dj] : offsets) {
            const int i2 = i + di, j2 = j + dj;
            if (i2 < 0 || j2 < 0 || i2 >= nx || j2 >= ny || !free[static_cast<std::size_t>(j2 * nx + i2)])
                continue;
            relax(u, j2 * nx + i2, du);
        }
        if ((p - B).norm() <= reach)
            relax(u, b, du);
    }
    return dist[static_cast<std::size_t>(b)];
}

/// The ground speed along the unit direction e in the uniform wind w at airspeed V (|w| < V): the
/// heading cancels the cross wind, g = w·e + √(V² − (w×e)²).
inline double groundSpeed(const Vec2& w, double V, const Vec2& e)
{
    const double across = cross2(w, e);
    return w.dot(e) + std::sqrt(V * V - across * across);
}

/// The time of the straight flight p → q in the uniform wind w (straight ground tracks are its
/// geodesics).
inline double straightTime(const Vec2& p, const Vec2& q, double V, const Vec2& w)
{
    const double len = (q - p).norm();
    return len == 0.0 ? 0.0 : len / groundSpeed(w, V, (q - p) / len);
}

/// The time along the circle (c, R) from angle a0 through the signed span (counter-clockwise
/// positive), the ground track held on the circle: ∫ R dφ / g(tangent), by 64 panels of 8-point
/// Gauss–Legendre.
inline double arcTime(const Vec2& c, double R, double a0, double span, double V, const Vec2& w)
{
    (void)c; // a uniform wind: the time depends on the tangent's direction only
    static constexpr double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
    static constexpr double wt[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
    const double sigma = span >= 0.0 ? 1.0 : -1.0;
    const int panels = 64;
    const double hp = span / panels;
    double sum = 0.0;
    for (int k = 0; k < panels; ++k) {
        const double mid = a0 + (k + 0.5) * hp;
        for (int m = 0; m < 4; ++m)
            for (double sgn : {-1.0, 1.0}) {
                const double phi = mid + sgn * x[m] * 0.5 * hp;
                sum += wt[m] * R / groundSpeed(w, V, sigma * Vec2(-std::sin(phi), std::cos(phi)));
            }
    }
    return sum * 0.5 * std::abs(hp);
}

/// The fastest path A → B round the disk (c, R) in the uniform wind w, |w| < V: the direct
/// segment when it is clear, else the faster orientation of A → P1 → arc → P2 → B.
struct WindDiskPath {
    double time = kInf;
    int orientation = 0;        ///< 0: the direct segment; +1 counter-clockwise, −1 clockwise round the disk
    double phi1 = 0.0, phi2 = 0.0; ///< the junction angles of P1 and P2 on the circle
    double orientationTimes[2] = {kInf, kInf}; ///< the optimum of each orientation (+1, −1)
};

/// The minimisation of T(φ1, φ2) = t(A → P1) + ∫arc ds/g + t(P2 → B) over the junction angles,
/// each in the arc of the circle its end point sees (P visible from A when (A − P)·(P − c) ≥ 0,
/// i.e. |φ − θ_A| ≤ arccos(R/|A − c|): the segment A → P then stays out of the disk), for each
/// orientation: a scan of 41 × 41 angles, then golden sections in φ1 and φ2 in turn round the
/// best. It knows nothing of where the optimum lies: that its junctions are the geometric tangent
/// points (the constraint active, the segments tangent) is for the tests to verify.
inline WindDiskPath uniformWindRoundDisk(const Vec2& A, const Vec2& B, double V, const Vec2& w, const Vec2& c, double R)
{
    WindDiskPath out;
    if (distanceToSegment(c, A, B) >= R) {
        out.time = straightTime(A, B, V, w);
        return out;
    }
    const Vec2 ra = A - c, rb = B - c;
    const double thetaA = std::atan2(ra.y(), ra.x()), alphaA = std::acos(R / ra.norm());
    const double thetaB = std::atan2(rb.y(), rb.x()), alphaB = std::acos(R / rb.norm());
    const auto point = [&](double phi) -> Vec2 { return c + R * Vec2(std::cos(phi), std::sin(phi)); };
    for (int o = 0; o < 2; ++o) {
        const double sigma = o == 0 ? 1.0 : -1.0;
        const auto T = [&](double p1, double p2) {
            // The span from φ1 to φ2 the orientation's way, in [0, 2π).
            const double span = sigma * std::fmod(std::fmod(sigma * (p2 - p1), kTwoPi) + kTwoPi, kTwoPi);
            return straightTime(A, point(p1), V, w) + arcTime(c, R, p1, span, V, w) + straightTime(point(p2), B, V, w);
        };
        const double lo1 = thetaA - alphaA, hi1 = thetaA + alphaA, lo2 = thetaB - alphaB, hi2 = thetaB + alphaB;
        constexpr int kScan = 40;
        double best = kInf, p1 = lo1, p2 = lo2;
        for (int i = 0; i <= kScan; ++i)
            for (int j = 0; j <= kScan; ++j) {
                const double q1 = lo1 + (hi1 - lo1) * i / kScan, q2 = lo2 + (hi2 - lo2) * j / kScan;
                const double t = T(q1, q2);
                if (t < best) {
                    best = t;
                    p1 = q1;
                    p2 = q2;
                }
            }
        const auto golden = [](auto f, double a, double b) {
            const double g = 0.5 * (std::sqrt(5.0) - 1.0);
            double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = f(x1), f2 = f(x2);
            for (int k = 0; k < 100; ++k) {
                if (f1 <= f2) {
                    b = x2;
                    x2 = x1;
                    f2 = f1;
                    x1 = b - g * (b - a);
                    f1 = f(x1);
                } else {
                    a = x1;
                    x1 = x2;
                    f1 = f2;
                    x2 = a + g * (b - a);
                    f2 = f(x2);
                }
            }
            // The bracket's ends are candidates too: the minimum may sit on the constraint.
            double xb = 0.5 * (a + b), fb = f(xb);
            for (double x : {a, b})
                if (const double fx = f(x); fx < fb) {
                    fb = fx;
                    xb = x;
                }
            return xb;
        };
        const double step1 = (hi1 - lo1) / kScan, step2 = (hi2 - lo2) / kScan;
        for (int round = 0; round < 3; ++round) {
            p1 = golden([&](double q) { return T(q, p2); }, std::max(lo1, p1 - step1), std::min(hi1, p1 + step1));
            p2 = golden([&](double q) { return T(p1, q); }, std::max(lo2, p2 - step2), std::min(hi2, p2 + step2));
        }
        const double t = T(p1, p2);
        out.orientationTimes[o] = t;
        if (t < out.time) {
            out.time = t;
            out.orientation = static_cast<int>(sigma);
            out.phi1 = p1;
            out.phi2 = p2;
        }
    }
    return out;
}

/// A path's own time, integrated from its samples alone: along every interval between two
/// samples, flown straight, ∫ ds/g by Simpson's rule with the wind at its ends and its middle,
/// g = w·e + √(V² − (w×e)²). `at[k]` is the time so found at sample k. Where the path bends, θ
/// the turn at an interval's ends, a chord is shorter than the arc it stands for by about θ²/24
/// of it, and its direction is off the path's by up to θ/2, which changes the ground speed to
/// second order, by about the second difference of g over ±θ/2: `allowed[k]` is the two summed
/// up to sample k (four and two times over), with 1e-7 of the whole time besides. `flyable` is
/// false where the cross wind on an interval is V or more, or the ground speed not positive.
struct OwnTime {
    std::vector<double> at, allowed;
    bool flyable = true;
};

template <class Wind>
OwnTime ownTime(const std::vector<Vec2>& points, double V, Wind wind, double total)
{
    OwnTime out;
    std::vector<double> turn(points.size(), 0.0);
    for (std::size_t k = 1; k + 1 < points.size(); ++k) {
        const Vec2 d0 = points[k] - points[k - 1], d1 = points[k + 1] - points[k];
        if (d0.norm() > 0.0 && d1.norm() > 0.0)
            turn[k] = std::abs(std::atan2(cross2(d0, d1), d0.dot(d1)));
    }
    double tau = 0.0, allowed = 1e-7 * total;
    out.at.push_back(0.0);
    out.allowed.push_back(allowed);
    for (std::size_t k = 1; k < points.size(); ++k) {
        const Vec2 a = points[k - 1], b = points[k];
        const double len = (b - a).norm();
        if (len > 0.0) {
            const Vec2 e = (b - a) / len;
            const auto speed = [&](const Vec2& w, const Vec2& dir) {
                const double across = cross2(w, dir);
                return across * across < V * V ? w.dot(dir) + std::sqrt(V * V - across * across) : kNaN;
            };
            double sum = 0.0;
            for (const auto& [f, weight] : {std::pair{0.0, 1.0}, std::pair{0.5, 4.0}, std::pair{1.0, 1.0}}) {
                const double g = speed(wind(a + f * (b - a)), e);
                if (!(g > 0.0))
                    out.flyable = false;
                sum += weight / g;
            }
            const double dt = len * sum / 6.0;
            tau += dt;
            const double theta = std::max(turn[k - 1], turn[k]);
            const Vec2 wm = wind(0.5 * (a + b));
            const double h = 0.5 * theta, c = std::cos(h), sn = std::sin(h);
            const double g0 = speed(wm, e), gp = speed(wm, Vec2(c * e.x() - sn * e.y(), sn * e.x() + c * e.y())),
                         gm = speed(wm, Vec2(c * e.x() + sn * e.y(), -sn * e.x() + c * e.y()));
            const double bend = std::isfinite(gp + gm) ? std::abs(gp + gm - 2.0 * g0) / g0 : 0.0;
            allowed += dt * (4.0 * theta * theta / 24.0 + 2.0 * bend);
        }
        out.at.push_back(tau);
        out.allowed.push_back(allowed);
    }
    return out;
}

/// The calm-air shortest path round one disk when the segment A–B crosses it: the tangents from
/// A and B and the shorter arc between their tangent points, √(d_A² − R²) + √(d_B² − R²)
/// + R(ψ − arccos(R/d_A) − arccos(R/d_B)), ψ the angle A–c–B.
inline double calmDiskLength(const Vec2& A, const Vec2& B, const Vec2& c, double R)
{
    const double dA = (A - c).norm(), dB = (B - c).norm();
    const double psi = std::acos(std::clamp((A - c).dot(B - c) / (dA * dB), -1.0, 1.0));
    return std::sqrt(dA * dA - R * R) + std::sqrt(dB * dB - R * R) + R * (psi - std::acos(R / dA) - std::acos(R / dB));
}

} // namespace zermelo::test::oracle
