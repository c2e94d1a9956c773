// The grid value function among no-fly zones against closed forms of calm air: round a disk the
// shortest path is tangent–arc–tangent, round a square it runs over corners; no node inside a zone
// gets a value, the map's shadows behind a disk hold the distance round it, and zones far from
// everything change nothing. Also the grid in time (a calm wind that says it changes) round a disk.
#include "../flights/time_test_support.hpp"

#include "zermelo/fields/wind_field.hpp"
#include "zermelo/value/corridor.hpp"
#include "zermelo/value/grid_solver.hpp"
#include "zermelo/value/time_to_go_map.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace zermelo;

namespace {

constexpr double kV = 10.0;

Scenario calm(const Vec2& a, const Vec2& b, std::vector<ObstacleShape> zones)
{
    Scenario s;
    s.start = a;
    s.target = b;
    s.airspeed = kV;
    s.field = makeField("calm", {}, kV);
    s.obstacles.shapes = std::move(zones);
    return s;
}

/// The distance from the segment p–q to the point c.
double segmentToPoint(const Vec2& p, const Vec2& q, const Vec2& c)
{
    const Vec2 d = q - p;
    const double s = std::clamp((c - p).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (p + s * d - c).norm();
}

/// The shortest path from p to q outside the open disk (c, R), both outside it. Where the segment
/// misses the disk, the segment. Otherwise the path is tangent–arc–tangent on the side of the
/// smaller angle: the tangent from p touches the circle at a point t_p with the right angle at t_p,
/// so |p t_p| = √(d_p² − R²) and the angle at c between p − c and t_p − c is arccos(R/d_p); the same
/// for q; the arc between t_p and t_q spans ψ − arccos(R/d_p) − arccos(R/d_q), ψ ∈ [0, π] the angle
/// at c between p − c and q − c (positive exactly when the segment cuts the disk). With p, q at
/// (∓d, 0) and c = 0: 2√(d² − R²) + R(π − 2 arccos(R/d)), the tangent–arc–tangent of the brief.
double roundDisk(const Vec2& p, const Vec2& q, const Vec2& c, double R)
{
    if (segmentToPoint(p, q, c) >= R)
        return (q - p).norm();
    const double dp = (p - c).norm(), dq = (q - c).norm();
    const double psi = std::acos(std::clamp((p - c).dot(q - c) / (dp * dq), -1.0, 1.0));
    return std::sqrt(dp * dp - R * R) + std::sqrt(dq * dq - R * R) + R * (psi - std::acos(R / dp) - std::acos(R / dq));
}

/// gridRoute's time against the exact time T: never below it, within the stated resolution above
/// it, and the resolution below 5 % of the time; the path avoids the zones.
void checkRoute(const Scenario& s, double T)
{
    const GridRoute r = gridRoute(s);
    INFO("exact " << T << " h, grid " << r.time << " ± " << r.resolution);
    REQUIRE(r.found);
    CHECK(r.complete);
    CHECK(r.time >= T - 1e-9);
    CHECK(r.time <= T + r.resolution);
    CHECK(r.resolution < 0.05 * r.time);
    const double tol = obstacleTolerance(s.obstacles, s.start, s.target);
    for (std::size_t k = 1; k < r.path.size(); ++k)
        CHECK(s.obstacles.segmentClear(r.path[k - 1], r.path[k], tol));
    CHECK_FALSE(r.reason.has_value());
}

PolygonZone square(const Vec2& centre, double half)
{
    return PolygonZone{{centre + Vec2(-half, -half), centre + Vec2(half, -half), centre + Vec2(half, half), centre + Vec2(-half, half)}};
}

} // namespace

TEST_CASE("Grid among zones: calm air round a disk, tangent–arc–tangent", "[core][grid][obstacles]")
{
    SECTION("symmetric: A = (−3, 0), B = (3, 0), R = 1 at the origin")
    {
        const double d = 3.0, R = 1.0;
        const double exact = (2.0 * std::sqrt(d * d - R * R) + R * (std::numbers::pi - 2.0 * std::acos(R / d))) / kV;
        CHECK(roundDisk({-3.0, 0.0}, {3.0, 0.0}, {0.0, 0.0}, 1.0) / kV == Approx(exact).epsilon(1e-14));
        checkRoute(calm({-3.0, 0.0}, {3.0, 0.0}, {CircleZone{{0.0, 0.0}, 1.0}}), exact);
    }
    SECTION("off axis: the disk nearer A and off the line, B not symmetric")
    {
        const Vec2 a(-3.0, 0.0), b(2.5, 0.8), c(-0.6, 0.35);
        const double R = 1.1;
        REQUIRE(segmentToPoint(a, b, c) < R);
        checkRoute(calm(a, b, {CircleZone{c, R}}), roundDisk(a, b, c, R) / kV);
    }
    SECTION("the grid in time: the same flight in a calm wind that says it changes with time")
    {
        const Vec2 a(-3.0, 0.0), b(2.5, 0.8), c(-0.6, 0.35);
        const double R = 1.1;
        Scenario s = calm(a, b, {CircleZone{c, R}});
        s.field = std::make_shared<test::ClaimsToChange>(s.field);
        GridRouteOptions o;
        o.cells = 128; // as the solver's check in time
        const GridRoute r = gridRoute(s, o);
        const double T = roundDisk(a, b, c, R) / kV;
        INFO("exact " << T << " h, grid " << r.time << " ± " << r.resolution);
        REQUIRE(r.found);
        CHECK(r.time >= T - 1e-9);
        CHECK(r.time <= T + r.resolution);
        CHECK(r.resolution < 0.05 * r.time);
        const double tol = obstacleTolerance(s.obstacles, a, b);
        for (std::size_t k = 1; k < r.path.size(); ++k)
            CHECK(s.obstacles.segmentClear(r.path[k - 1], r.path[k], tol));
    }
}

TEST_CASE("Grid among zones: calm air round a square, over its corners", "[core][grid][obstacles]")
{
    const PolygonZone box = square({0.0, 0.0}, 1.0);
    SECTION("over two corners: three straight lengths")
    {
        // A = (−3, 0) sees the corner (−1, 1) with the square below the line; along the top edge to
        // (1, 1); B = (3, 0.5) seen from there. Under the square: √5 + 2 + √6.25, longer.
        const double over = std::sqrt(5.0) + 2.0 + std::sqrt(4.25), under = std::sqrt(5.0) + 2.0 + 2.5;
        REQUIRE(over < under);
        checkRoute(calm({-3.0, 0.0}, {3.0, 0.5}, {box}), over / kV);
    }
    SECTION("over one corner: two straight lengths")
    {
        // The segment A B (y = x − 1.5) cuts the square for x in [0.5, 1]; round the corner (1, −1):
        // √(2.5² + 2²) twice; round (−1, 1): √(0.5² + 4²) twice, longer.
        const double one = 2.0 * std::sqrt(6.25 + 4.0), other = 2.0 * std::sqrt(0.25 + 16.0);
        REQUIRE(one < other);
        checkRoute(calm({-1.5, -3.0}, {3.0, 1.5}, {box}), one / kV);
    }
}

TEST_CASE("Grid among zones: nodes in zones, lower bounds and the shadow of a disk", "[core][grid][obstacles]")
{
    const Vec2 b(3.0, 0.0), c(0.0, 0.0);
    const double R = 1.0;
    const Scenario s = calm({-3.5, 0.5}, b, {CircleZone{c, R}, square({-1.0, -2.5}, 0.5)});
    GridSpec grid;
    grid.box = Box{-4.0, 4.0, -4.0, 4.0};
    grid.nx = grid.ny = 161;
    const ValueGrid v = gridValueFunction(s, grid, GridDirection::ToTarget);
    REQUIRE(v.complete);
    const double tol = obstacleTolerance(s.obstacles, s.start, s.target);
    int inside = 0, shadow = 0, valued = 0;
    for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i) {
            const Vec2 p = grid.cellCentre(i, j);
            const double t = v.at(i, j);
            if (s.obstacles.inside(p, tol)) {
                ++inside;
                CHECK(std::isnan(t));
                continue;
            }
            if (!std::isfinite(t))
                continue;
            ++valued;
            // Never faster than the straight line in calm air, nor than the way round the disk
            // alone (a lower bound by geometry: the square only lengthens paths).
            CHECK(t >= (p - b).norm() / kV - 1e-12);
            const double round = roundDisk(p, b, c, R) / kV;
            if (segmentToPoint(p, b, c) < R)
                ++shadow;
            CHECK(t >= round - 1e-9);
        }
    CHECK(inside > 100);
    CHECK(shadow > 100);
    CHECK(valued + inside == grid.nx * grid.ny); // every free node is reached in calm air

    SECTION("the shadow's values hold the way round the disk within the stated error")
    {
        const Scenario disk = calm({-3.5, 0.5}, b, {CircleZone{c, R}});
        GridSpec view;
        view.box = Box{-4.0, 4.0, -4.0, 4.0};
        view.nx = view.ny = 96;
        const TimeToGoMap map = gridMap(disk, view, GridDirection::ToTarget, {}, true);
        REQUIRE(map.complete);
        REQUIRE(map.error.size() == map.values.size());
        int checked = 0, covered = 0;
        for (int j = 0; j < view.ny; ++j)
            for (int i = 0; i < view.nx; ++i) {
                const Vec2 p = view.cellCentre(i, j);
                if (!(segmentToPoint(p, b, c) < R) || disk.obstacles.inside(p))
                    continue;
                const double t = map.at(i, j), exact = roundDisk(p, b, c, R) / kV;
                REQUIRE(std::isfinite(t));
                ++checked;
                CHECK(t >= exact - 1e-9);
                covered += t - exact <= map.errorAt(i, j) ? 1 : 0;
            }
        INFO(covered << " of " << checked << " shadow cells within the stated error");
        CHECK(checked > 200);
        CHECK(covered >= 0.9 * checked);
    }
}

TEST_CASE("Grid among zones: the time-to-go map behind a disk against the closed form", "[core][map][obstacles]")
{
    const Vec2 b(3.0, 0.0), c(0.0, 0.2);
    const double R = 1.0;
    const Scenario s = calm({-3.0, 0.0}, b, {CircleZone{c, R}});
    GridSpec view;
    view.box = Box{-4.0, 4.0, -4.0, 4.0};
    view.nx = view.ny = 128;
    MapOptions o;
    o.estimateError = true;
    const TimeToGoMap map = timeToGoMap(s, view, o);
    REQUIRE(map.complete);
    REQUIRE(map.error.size() == map.values.size());
    std::mt19937 rng(2212);
    std::uniform_int_distribution<int> cell(0, view.nx * view.ny - 1);
    int checked = 0, covered = 0, shadowed = 0;
    while (checked < 200) {
        const int k = cell(rng);
        const int i = k % view.nx, j = k / view.nx;
        const Vec2 p = view.cellCentre(i, j);
        const double t = map.at(i, j);
        if (s.obstacles.inside(p)) {
            CHECK(std::isnan(t));
            continue;
        }
        if ((p - b).norm() < 0.5)
            continue; // within the stencil's reach of B the links are exact, relative errors meaningless
        const double exact = roundDisk(p, b, c, R) / kV;
        REQUIRE(std::isfinite(t));
        ++checked;
        shadowed += segmentToPoint(p, b, c) < R ? 1 : 0;
        INFO("cell (" << p.x() << ", " << p.y() << "): map " << t << " ± " << map.errorAt(i, j) << ", exact " << exact);
        CHECK(t >= exact - 1e-9);
        CHECK(std::abs(t - exact) <= 0.02 * exact);
        covered += std::abs(t - exact) <= map.errorAt(i, j) ? 1 : 0;
    }
    INFO(covered << " of 200 cells within the error column, " << shadowed << " in the shadow");
    CHECK(shadowed >= 10);
    CHECK(covered >= 180);

    SECTION("the corridor: no cell inside the zone, none where the map has no value")
    {
        GridSpec g;
        g.box = Box{-4.0, 4.0, -3.0, 3.0};
        g.nx = 64;
        g.ny = 48;
        const Corridor corridor = nearOptimalCorridor(s, g);
        REQUIRE(corridor.complete);
        const double T = roundDisk(s.start, b, c, R) / kV;
        // The grid's own optimum is a flyable time, so at least the exact one, and close to it.
        CHECK(corridor.gridOptimum >= T - 1e-9);
        CHECK(corridor.gridOptimum <= 1.05 * T);
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i) {
                const Vec2 p = g.cellCentre(i, j);
                if (s.obstacles.inside(p))
                    CHECK(std::isnan(corridor.at(i, j)));
                else if (std::isfinite(corridor.at(i, j)))
                    // Through p the path is at least the way round the disk to p and from p.
                    CHECK(corridor.at(i, j) + corridor.optimalTime >= (roundDisk(s.start, p, c, R) + roundDisk(p, b, c, R)) / kV - 1e-9);
            }
    }
}

TEST_CASE("Grid among zones: zones far from everything change nothing", "[core][grid][obstacles]")
{
    const Vec2 a(-2.0, 0.5), b(1.5, -0.3);
    Scenario plain;
    plain.start = a;
    plain.target = b;
    plain.airspeed = kV;
    plain.field = makeField("vortex", {}, kV);
    Scenario zoned = plain;
    zoned.obstacles.shapes = {CircleZone{{60.0, 40.0}, 2.0}, square({-50.0, -45.0}, 3.0)};
    SECTION("gridRoute")
    {
        const GridRoute r0 = gridRoute(plain), r1 = gridRoute(zoned);
        REQUIRE(r0.found);
        REQUIRE(r1.found);
        CHECK(r1.time == Approx(r0.time).epsilon(1e-13));
        CHECK(r1.resolution == Approx(r0.resolution).epsilon(1e-12));
        CHECK(r1.path.size() == r0.path.size());
    }
    SECTION("the value function and the map from the grid")
    {
        GridSpec view;
        view.box = Box{-3.0, 3.0, -3.0, 3.0};
        view.nx = view.ny = 48;
        const TimeToGoMap m0 = gridMap(plain, view, GridDirection::ToTarget, {}, true);
        // With zones the map is the grid's: the same values, to rounding.
        MapOptions o;
        o.estimateError = true;
        o.horizon = 100.0;
        const TimeToGoMap m1 = timeToGoMap(zoned, view, o);
        REQUIRE(m1.values.size() == m0.values.size());
        int compared = 0;
        for (std::size_t k = 0; k < m0.values.size(); ++k) {
            if (std::isnan(m0.values[k])) {
                CHECK(std::isnan(m1.values[k]));
                continue;
            }
            ++compared;
            CHECK(m1.values[k] == Approx(m0.values[k]).epsilon(1e-12));
            CHECK(m1.error[k] == Approx(m0.error[k]).epsilon(1e-9).margin(1e-15));
        }
        CHECK(compared > 1000);
    }
}

TEST_CASE("Grid among zones: the map from A in time round a disk", "[core][map][obstacles]")
{
    // A calm wind that says it changes with time takes Dijkstra in time; the time from A round the
    // disk is the closed form's, from any departure.
    const Vec2 a(-3.0, 0.2), c(0.0, 0.0);
    const double R = 1.0;
    Scenario s = calm(a, {3.0, 0.0}, {CircleZone{c, R}});
    s.field = std::make_shared<test::ClaimsToChange>(s.field);
    s.depart = 2.5;
    GridSpec view;
    view.box = Box{-4.0, 4.0, -3.0, 3.0};
    view.nx = 80;
    view.ny = 60;
    MapOptions o;
    o.direction = MapDirection::FromStart;
    o.estimateError = true;
    const TimeToGoMap map = timeToGoMap(s, view, o);
    REQUIRE(map.complete);
    int checked = 0, covered = 0;
    for (int j = 0; j < view.ny; ++j)
        for (int i = 0; i < view.nx; ++i) {
            const Vec2 p = view.cellCentre(i, j);
            const double t = map.at(i, j);
            if (s.obstacles.inside(p)) {
                CHECK(std::isnan(t));
                continue;
            }
            if ((p - a).norm() < 0.5)
                continue;
            REQUIRE(std::isfinite(t));
            const double exact = roundDisk(a, p, c, R) / kV;
            ++checked;
            CHECK(t >= exact - 1e-9);
            CHECK(t <= 1.02 * exact);
            covered += t - exact <= map.errorAt(i, j) ? 1 : 0;
        }
    INFO(covered << " of " << checked << " cells within the error column");
    CHECK(covered >= 0.9 * checked);
}
