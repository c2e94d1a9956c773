// The oracles of tests/core/obstacles_oracle.hpp against hand closed forms and against each other:
// the tangent visibility graph round a disk (on and off the axis), a square over two corners, a
// U-shaped polygon, two overlapping disks and a ring of disks walling B in; the brute-force
// lattice on random layouts; and the minimisation over the junction angles round a disk in a
// uniform wind, whose optimum must be tangential.
#include "obstacles_oracle.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

using namespace zermelo;
using namespace zermelo::test::oracle;

namespace {

Obstacles zonesOf(std::vector<ObstacleShape> shapes) { return Obstacles{std::move(shapes)}; }

/// Every point of the oracle's path outside the zones (to tol), A first and B last.
void checkPathClear(const Obstacles& zones, const ShortestPath& path, const Vec2& A, const Vec2& B, double tol)
{
    REQUIRE(path.points.size() >= 2);
    CHECK((path.points.front() - A).norm() == 0.0);
    CHECK((path.points.back() - B).norm() == 0.0);
    for (const Vec2& p : path.points)
        CHECK(leastDistance(zones, p) >= -tol);
}

/// A box holding A, B and the zones with a margin of a quarter of its size.
Box boxAround(const Obstacles& zones, const Vec2& A, const Vec2& B)
{
    Box box{std::min(A.x(), B.x()), std::max(A.x(), B.x()), std::min(A.y(), B.y()), std::max(A.y(), B.y())};
    for (const ObstacleShape& s : zones.shapes) {
        if (const auto* c = std::get_if<CircleZone>(&s)) {
            box.xMin = std::min(box.xMin, c->center.x() - c->radius);
            box.xMax = std::max(box.xMax, c->center.x() + c->radius);
            box.yMin = std::min(box.yMin, c->center.y() - c->radius);
            box.yMax = std::max(box.yMax, c->center.y() + c->radius);
        } else {
            for (const Vec2& v : std::get<PolygonZone>(s).vertices) {
                box.xMin = std::min(box.xMin, v.x());
                box.xMax = std::max(box.xMax, v.x());
                box.yMin = std::min(box.yMin, v.y());
                box.yMax = std::max(box.yMax, v.y());
            }
        }
    }
    const double m = 0.25 * std::max(box.xMax - box.xMin, box.yMax - box.yMin);
    return {box.xMin - m, box.xMax + m, box.yMin - m, box.yMax + m};
}

const auto kCalmLength = [](const Vec2& p, const Vec2& q) { return (q - p).norm(); };

} // namespace

TEST_CASE("oracle: the point and segment tests against the zones", "[obstacles][oracle]")
{
    // A non-convex U open upwards, clockwise.
    const Obstacles zones = zonesOf({CircleZone{{4.0, 0.0}, 1.0},
                                     PolygonZone{{{-1, 0}, {-1, 2}, {-0.5, 2}, {-0.5, 0.5}, {0.5, 0.5}, {0.5, 2}, {1, 2}, {1, 0}}}});
    CHECK(signedDistance(zones.shapes[1], {0.0, 1.5}) == Approx(0.5));
    CHECK(signedDistance(zones.shapes[1], {-0.75, 1.0}) == Approx(-0.25));
    CHECK(signedDistance(zones.shapes[0], {4.0, 0.5}) == Approx(-0.5));
    CHECK(leastDistance(zones, {0.0, 1.5}) == Approx(0.5));
    // Through the notch: clear; across an arm: blocked; along an edge and touching a corner: clear.
    CHECK_FALSE(segmentBlocked(zones, {0.0, 0.6}, {0.0, 3.0}, 1e-12));
    CHECK(segmentBlocked(zones, {-2.0, 1.0}, {0.0, 1.0}, 1e-12));
    CHECK_FALSE(segmentBlocked(zones, {-1.0, -1.0}, {-1.0, 3.0}, 1e-12));
    CHECK_FALSE(segmentBlocked(zones, {-2.0, 1.0}, {0.0, 3.0}, 1e-12)); // touches the corner (−1, 2) only
    CHECK(segmentBlocked(zones, {-2.0, 3.0}, {0.0, 1.0}, 1e-12));       // past the corner into the arm
    // The diagonal of the U's bottom between two of its vertices runs inside it.
    CHECK(segmentBlocked(zones, {-1.0, 0.0}, {1.0, 2.0}, 1e-12));
    // The disk: tangent is clear, a chord is not.
    CHECK_FALSE(segmentBlocked(zones, {3.0, 1.0}, {5.0, 1.0}, 1e-12));
    CHECK(segmentBlocked(zones, {3.0, 0.99}, {5.0, 0.99}, 1e-12));
}

TEST_CASE("oracle: calm air round a disk, the tangent-arc-tangent closed form", "[obstacles][oracle]")
{
    const double tol = 1e-12;
    SECTION("symmetric: 2 sqrt(d^2 - R^2) + R (pi - 2 arccos(R/d))")
    {
        for (const auto& [d, R] : {std::pair{3.0, 1.0}, std::pair{1.5, 1.4}, std::pair{10.0, 0.3}}) {
            const Vec2 A(-d, 0.0), B(d, 0.0);
            const Obstacles zones = zonesOf({CircleZone{{0.0, 0.0}, R}});
            const ShortestPath path = shortestCalmPath(zones, A, B, tol * d);
            CHECK_THAT(path.length, Catch::Matchers::WithinRel(2.0 * std::sqrt(d * d - R * R) + R * (kPi - 2.0 * std::acos(R / d)), 1e-12));
            CHECK(path.arcs == 1);
            checkPathClear(zones, path, A, B, 1e-9);
        }
    }
    SECTION("off the axis: the two tangents and the shorter arc between them")
    {
        const Vec2 A(-3.0, 0.4), B(2.5, -0.9), c(0.1, 0.2);
        const double R = 1.1;
        const Obstacles zones = zonesOf({CircleZone{c, R}});
        REQUIRE(segmentBlocked(zones, A, B, 0.0));
        const ShortestPath path = shortestCalmPath(zones, A, B, tol);
        CHECK_THAT(path.length, Catch::Matchers::WithinRel(calmDiskLength(A, B, c, R), 1e-12));
        checkPathClear(zones, path, A, B, 1e-9);
        // The way the path goes round: below the centre (B is below A's line through c).
        double lowest = 0.0;
        for (const Vec2& p : path.points)
            lowest = std::min(lowest, p.y() - c.y());
        CHECK(lowest < -R * 0.9);
    }
    SECTION("a clear segment is the answer")
    {
        const Obstacles zones = zonesOf({CircleZone{{0.0, 2.0}, 1.0}});
        const ShortestPath path = shortestCalmPath(zones, {-3.0, 0.0}, {3.0, 0.5}, tol);
        CHECK_THAT(path.length, Catch::Matchers::WithinRel(std::hypot(6.0, 0.5), 1e-14));
        CHECK(path.arcs == 0);
    }
}

TEST_CASE("oracle: calm air round polygons and overlapping disks", "[obstacles][oracle]")
{
    const double tol = 1e-12;
    SECTION("a square over two corners")
    {
        const Obstacles square = zonesOf({PolygonZone{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}});
        CHECK_THAT(shortestCalmPath(square, {-3.0, 0.0}, {3.0, 0.0}, tol).length, Catch::Matchers::WithinRel(2.0 * std::sqrt(5.0) + 2.0, 1e-14));
        // Off the axis, clockwise vertices: the shorter of over the top and under the bottom.
        const Obstacles clockwise = zonesOf({PolygonZone{{{-1, 1}, {1, 1}, {1, -1}, {-1, -1}}}});
        const Vec2 A(-3.0, -0.5), B(2.5, 0.3);
        const double top = (A - Vec2(-1, 1)).norm() + 2.0 + (B - Vec2(1, 1)).norm();
        const double bottom = (A - Vec2(-1, -1)).norm() + 2.0 + (B - Vec2(1, -1)).norm();
        const ShortestPath path = shortestCalmPath(clockwise, A, B, tol);
        CHECK_THAT(path.length, Catch::Matchers::WithinRel(std::min(top, bottom), 1e-14));
        checkPathClear(clockwise, path, A, B, 1e-12);
    }
    SECTION("a U-shaped polygon: out of its notch over an inner corner, down its outer side")
    {
        const Obstacles u = zonesOf({PolygonZone{{{-1, 0}, {-1, 2}, {-0.5, 2}, {-0.5, 0.5}, {0.5, 0.5}, {0.5, 2}, {1, 2}, {1, 0}}}});
        const Vec2 A(0.0, 1.0), B(0.0, -1.0);
        const ShortestPath path = shortestCalmPath(u, A, B, tol);
        CHECK_THAT(path.length, Catch::Matchers::WithinRel(std::sqrt(1.25) + 0.5 + 2.0 + std::sqrt(2.0), 1e-14));
        checkPathClear(u, path, A, B, 1e-12);
    }
    SECTION("two overlapping disks: the outer common tangent over the notch between them")
    {
        const double R = 1.2, dA = 4.0;
        const Obstacles zones = zonesOf({CircleZone{{-1.0, 0.0}, R}, CircleZone{{1.0, 0.0}, R}});
        const ShortestPath path = shortestCalmPath(zones, {-5.0, 0.0}, {5.0, 0.0}, tol);
        CHECK_THAT(path.length, Catch::Matchers::WithinRel(2.0 * (std::sqrt(dA * dA - R * R) + R * (kPi / 2.0 - std::acos(R / dA))) + 2.0, 1e-13));
        CHECK(path.arcs == 2);
        checkPathClear(zones, path, {-5.0, 0.0}, {5.0, 0.0}, 1e-9);
    }
    SECTION("two disks apart: between them on the inner tangent when it is shorter")
    {
        // Disks at (0, ±2) of radius 1, A and B on the axis: the straight line between them is clear.
        const Obstacles zones = zonesOf({CircleZone{{0.0, 2.0}, 1.0}, CircleZone{{0.0, -2.0}, 1.0}});
        CHECK_THAT(shortestCalmPath(zones, {-4.0, 0.0}, {4.0, 0.0}, tol).length, Catch::Matchers::WithinRel(8.0, 1e-14));
        // From above the upper disk to below the lower one, through the gap: A's tangent to the
        // upper disk, the inner common tangent (through the origin, by symmetry), B's tangent to
        // the lower disk; the brute force agrees to its resolution below.
        const Vec2 A(-0.2, 4.0), B(0.2, -4.0);
        const ShortestPath path = shortestCalmPath(zones, A, B, tol);
        checkPathClear(zones, path, A, B, 1e-9);
        const Box box = boxAround(zones, A, B);
        const double lattice = latticeTime(zones, A, B, box, 160, 5, kCalmLength, 1e-12);
        CHECK(path.length <= lattice * (1.0 + 1e-12));
        CHECK(lattice <= path.length * 1.006 + std::max(box.xMax - box.xMin, box.yMax - box.yMin) / 160);
        CHECK(path.arcs == 2);
    }
    SECTION("B walled in by a ring of five overlapping disks: no path")
    {
        Obstacles ring;
        for (int k = 0; k < 5; ++k)
            ring.shapes.push_back(CircleZone{{2.0 * std::cos(k * kTwoPi / 5), 2.0 * std::sin(k * kTwoPi / 5)}, 1.5});
        CHECK(shortestCalmPath(ring, {6.0, 0.5}, {0.0, 0.0}, tol).length == kInf);
        CHECK(shortestCalmPath(ring, {0.0, 0.0}, {6.0, 0.5}, tol).length == kInf);
        CHECK(latticeTime(ring, {6.0, 0.5}, {0.0, 0.0}, {-7, 7, -7, 7}, 80, 4, kCalmLength, 1e-12) == kInf);
        // A ring with a gap: a way out.
        ring.shapes.pop_back();
        CHECK(std::isfinite(shortestCalmPath(ring, {6.0, 0.5}, {0.0, 0.0}, tol).length));
    }
}

TEST_CASE("oracle: the visibility graph against the brute-force lattice on random layouts", "[obstacles][oracle]")
{
    std::mt19937_64 rng(20261224);
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    int checked = 0;
    for (int layout = 0; layout < 8; ++layout) {
        const Vec2 A(-4.0, uniform(-1.0, 1.0)), B(4.0, uniform(-1.0, 1.0));
        Obstacles zones;
        const int count = 1 + layout % 4;
        for (int k = 0; k < count; ++k) {
            const Vec2 c(uniform(-2.5, 2.5), uniform(-1.2, 1.2));
            if (uniform(0.0, 1.0) < 0.5) {
                zones.shapes.push_back(CircleZone{c, uniform(0.4, 1.3)});
            } else {
                // A star-shaped polygon (non-convex when its radii differ enough), simple by
                // construction: vertices at increasing angles.
                const int n = 3 + static_cast<int>(uniform(0.0, 6.0));
                std::vector<Vec2> v;
                for (int m = 0; m < n; ++m) {
                    const double t = (m + uniform(0.1, 0.9)) * kTwoPi / n;
                    v.push_back(c + uniform(0.4, 1.4) * Vec2(std::cos(t), std::sin(t)));
                }
                zones.shapes.push_back(PolygonZone{v});
            }
        }
        if (leastDistance(zones, A) < 0.1 || leastDistance(zones, B) < 0.1)
            continue;
        INFO("layout " << layout);
        const ShortestPath path = shortestCalmPath(zones, A, B, 1e-12);
        const Box box = boxAround(zones, A, B);
        const int n = 160;
        const double h = std::max(box.xMax - box.xMin, box.yMax - box.yMin) / n;
        const double lattice = latticeTime(zones, A, B, box, n, 5, kCalmLength, 1e-12);
        INFO("graph " << path.length << " lattice " << lattice);
        REQUIRE(std::isfinite(lattice) == std::isfinite(path.length));
        if (!std::isfinite(lattice))
            continue;
        ++checked;
        checkPathClear(zones, path, A, B, 1e-9);
        // The lattice's path can be flown: the shortest is never longer; and the lattice is within
        // its directional error (1/cos of half the widest gap of the radius-5 stencil, under 0.6 %)
        // and a cell of it.
        CHECK(path.length <= lattice * (1.0 + 1e-12));
        CHECK(lattice <= path.length * 1.006 + h);
    }
    CHECK(checked >= 6);
}

TEST_CASE("oracle: a uniform wind round a disk, minimised over the junction angles", "[obstacles][oracle]")
{
    struct Case {
        Vec2 A, B, w, c;
        double V, R;
    };
    const Case cases[] = {
        {{-3.0, 0.0}, {3.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, 10.0, 1.0},
        {{-3.0, 0.0}, {3.0, 0.0}, {0.0, 6.0}, {0.0, 0.0}, 10.0, 1.0},
        {{-3.0, 0.4}, {2.5, -0.9}, {-4.0, 5.0}, {0.1, 0.2}, 10.0, 1.1},
        {{-2.0, -2.0}, {2.5, 1.5}, {8.0, -3.0}, {0.0, 0.0}, 9.0, 1.3},
        {{0.0, -5.0}, {0.3, 4.0}, {0.0, -9.5}, {0.0, 0.0}, 10.0, 2.0},
    };
    for (const Case& k : cases) {
        INFO("A = (" << k.A.x() << ", " << k.A.y() << "), w = (" << k.w.x() << ", " << k.w.y() << ")");
        const WindDiskPath best = uniformWindRoundDisk(k.A, k.B, k.V, k.w, k.c, k.R);
        REQUIRE(best.orientation != 0);
        // The junctions are tangential: the segments A → P1 and P2 → B meet the circle at right
        // angles to its radius (the visibility constraint active), although nothing in the
        // minimisation put them there. T is stationary to third order there (moving the junction
        // along the tangent trades segment for arc at the same rate), so the times' rounding
        // places it only to about (1e-16)^(1/3) rad: the cosine of the angle between segment and
        // radius below 1e-3 (it ranges over [0, 1] in the visible arc).
        const Vec2 p1 = k.c + k.R * Vec2(std::cos(best.phi1), std::sin(best.phi1));
        const Vec2 p2 = k.c + k.R * Vec2(std::cos(best.phi2), std::sin(best.phi2));
        CHECK(std::abs((p1 - k.A).dot(p1 - k.c)) <= 1e-3 * (p1 - k.A).norm() * k.R);
        CHECK(std::abs((k.B - p2).dot(p2 - k.c)) <= 1e-3 * (k.B - p2).norm() * k.R);
        // And each orientation's optimum is the closed form through the geometric tangent points:
        // counter-clockwise φ1 = θ_A + arccos(R/d_A), φ2 = θ_B − arccos(R/d_B), clockwise mirrored.
        const Vec2 ra = k.A - k.c, rb = k.B - k.c;
        const double thetaA = std::atan2(ra.y(), ra.x()), alphaA = std::acos(k.R / ra.norm());
        const double thetaB = std::atan2(rb.y(), rb.x()), alphaB = std::acos(k.R / rb.norm());
        for (int o = 0; o < 2; ++o) {
            const double sigma = o == 0 ? 1.0 : -1.0;
            const double f1 = thetaA + sigma * alphaA, f2 = thetaB - sigma * alphaB;
            const double span = sigma * std::fmod(std::fmod(sigma * (f2 - f1), kTwoPi) + kTwoPi, kTwoPi);
            const Vec2 q1 = k.c + k.R * Vec2(std::cos(f1), std::sin(f1)), q2 = k.c + k.R * Vec2(std::cos(f2), std::sin(f2));
            const double closed = straightTime(k.A, q1, k.V, k.w) + arcTime(k.c, k.R, f1, span, k.V, k.w) + straightTime(q2, k.B, k.V, k.w);
            CHECK_THAT(best.orientationTimes[o], Catch::Matchers::WithinRel(closed, 1e-12));
        }
        if (k.w.norm() == 0.0)
            CHECK_THAT(best.time, Catch::Matchers::WithinRel(calmDiskLength(k.A, k.B, k.c, k.R) / k.V, 1e-12));
        // The brute force in the same wind (its segments' times exact, L/g), directed.
        const Obstacles zones = zonesOf({CircleZone{k.c, k.R}});
        const auto windTime = [&](const Vec2& p, const Vec2& q) { return straightTime(p, q, k.V, k.w); };
        const Box box = boxAround(zones, k.A, k.B);
        const int n = 160;
        const double h = std::max(box.xMax - box.xMin, box.yMax - box.yMin) / n;
        const double lattice = latticeTime(zones, k.A, k.B, box, n, 5, windTime, 1e-12);
        INFO("minimised " << best.time << " h, lattice " << lattice << " h");
        CHECK(best.time <= lattice * (1.0 + 1e-12));
        // The lattice's directional error, under 0.6 % in calm air, grows in a strong wind: 1.5 %
        // and a cell allowed (it stays below 0.8 % here).
        CHECK(lattice <= best.time * 1.015 + h / k.V);
    }
}

TEST_CASE("oracle: a uniform wind past a disk the segment misses is the straight flight", "[obstacles][oracle]")
{
    const Vec2 A(-3.0, 0.0), B(3.0, 0.5), w(3.0, -4.0);
    const WindDiskPath path = uniformWindRoundDisk(A, B, 10.0, w, {0.0, 2.0}, 1.0);
    CHECK(path.orientation == 0);
    // The straight flight: the positive root of |d − w T| = V T, (|w|² − V²) T² − 2 (d·w) T + |d|² = 0.
    const Vec2 d = B - A;
    const double qa = w.squaredNorm() - 100.0, qb = -2.0 * d.dot(w), qc = d.squaredNorm();
    CHECK_THAT(path.time, Catch::Matchers::WithinRel((-qb - std::sqrt(qb * qb - 4.0 * qa * qc)) / (2.0 * qa), 1e-13));
}

TEST_CASE("oracle: the arc's time is the quadrature of ds/g", "[obstacles][oracle]")
{
    // Calm: R·|span|/V. A wind along x on the half circle from −π/2 to π/2 counter-clockwise:
    // the tangent (−sin φ, cos φ), g = −w sin φ + √(V² − w² cos² φ); the integral by a
    // 200001-point Simpson rule here.
    CHECK_THAT(arcTime({0, 0}, 2.0, 0.3, -1.7, 10.0, {0.0, 0.0}), Catch::Matchers::WithinRel(2.0 * 1.7 / 10.0, 1e-14));
    const double V = 10.0, w = 7.0, R = 1.5;
    const int n = 200000;
    double simpson = 0.0;
    for (int k = 0; k <= n; ++k) {
        const double phi = -kPi / 2 + kPi * k / n;
        const double g = -w * std::sin(phi) + std::sqrt(V * V - w * w * std::cos(phi) * std::cos(phi));
        simpson += (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * R / g;
    }
    simpson *= kPi / n / 3.0;
    CHECK_THAT(arcTime({0, 0}, R, -kPi / 2, kPi, V, {w, 0.0}), Catch::Matchers::WithinRel(simpson, 1e-12));
}
