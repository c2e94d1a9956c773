// Whether no-fly zones wall in B or A (enclosedByObstacles), on shapes whose answer is plain by
// construction: a closed ring of overlapping disks, the same ring with a gap, a room of four walls,
// a U open on one side; and gridRoute's reason where it finds no way.
#include "zermelo/fields/wind_field.hpp"
#include "zermelo/value/enclosure.hpp"
#include "zermelo/value/grid_solver.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

using namespace zermelo;

namespace {

Scenario calm(const Vec2& a, const Vec2& b, std::vector<ObstacleShape> zones)
{
    Scenario s;
    s.start = a;
    s.target = b;
    s.airspeed = 10.0;
    s.field = makeField("calm", {}, 10.0);
    s.obstacles.shapes = std::move(zones);
    return s;
}

/// n disks of radius r with centres on the circle of radius ring round c, the one at index `skip`
/// left out (−1: none). Neighbours' centres lie 2·ring·sin(π/n) apart.
std::vector<ObstacleShape> ring(const Vec2& c, double ringRadius, int n, double r, int skip = -1)
{
    std::vector<ObstacleShape> out;
    for (int k = 0; k < n; ++k)
        if (k != skip) {
            const double a = 2.0 * std::numbers::pi * k / n;
            out.push_back(CircleZone{c + ringRadius * Vec2(std::cos(a), std::sin(a)), r});
        }
    return out;
}

PolygonZone rectangle(double x0, double y0, double x1, double y1) { return PolygonZone{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}; }

} // namespace

TEST_CASE("Enclosure: a ring of disks round B, with and without a gap", "[core][obstacles][enclosure]")
{
    // 12 disks of radius 0.6 on a circle of radius 2: neighbours 2·2·sin(15°) = 1.035 apart, so
    // they overlap by 0.165; without one, its neighbours are 2·2·sin(30°) = 2 apart: a gap of 0.8.
    REQUIRE(2.0 * 2.0 * std::sin(std::numbers::pi / 12.0) < 1.2);
    const Vec2 b(0.3, -0.2), a(5.0, 1.0);
    SECTION("closed: B is enclosed, and gridRoute says so")
    {
        const Scenario s = calm(a, b, ring({0.0, 0.0}, 2.0, 12, 0.6));
        const auto why = enclosedByObstacles(s);
        REQUIRE(why.has_value());
        CHECK(why->code == DiagnosticCode::TargetEnclosed);
        const GridRoute r = gridRoute(s);
        CHECK_FALSE(r.found);
        CHECK(r.complete);
        REQUIRE(r.reason.has_value());
        CHECK(r.reason->code == DiagnosticCode::TargetEnclosed);
        // The other way round: A inside, B outside.
        const auto back = enclosedByObstacles(calm(b, a, ring({0.0, 0.0}, 2.0, 12, 0.6)));
        REQUIRE(back.has_value());
        CHECK(back->code == DiagnosticCode::StartEnclosed);
    }
    SECTION("a gap of 0.8 km: not enclosed, and the grid finds the way through it")
    {
        for (const int skip : {0, 4, 7}) {
            INFO("without disk " << skip);
            const Scenario s = calm(a, b, ring({0.0, 0.0}, 2.0, 12, 0.6, skip));
            CHECK_FALSE(enclosedByObstacles(s).has_value());
            const GridRoute r = gridRoute(s);
            CHECK(r.found);
            CHECK_FALSE(r.reason.has_value());
        }
    }
}

TEST_CASE("Enclosure: a room of four walls, a U and shapes that do not enclose", "[core][obstacles][enclosure]")
{
    // Four overlapping rectangles bounding the free square (−1, 1)².
    const std::vector<ObstacleShape> room{rectangle(-1.5, -1.5, 1.5, -1.0), rectangle(1.0, -1.5, 1.5, 1.5),
                                          rectangle(-1.5, 1.0, 1.5, 1.5), rectangle(-1.5, -1.5, -1.0, 1.5)};
    SECTION("A in the room, B outside: StartEnclosed; B in it: TargetEnclosed; both in it: none")
    {
        const auto start = enclosedByObstacles(calm({0.2, 0.3}, {4.0, -3.0}, room));
        REQUIRE(start.has_value());
        CHECK(start->code == DiagnosticCode::StartEnclosed);
        const auto target = enclosedByObstacles(calm({4.0, -3.0}, {0.2, 0.3}, room));
        REQUIRE(target.has_value());
        CHECK(target->code == DiagnosticCode::TargetEnclosed);
        CHECK_FALSE(enclosedByObstacles(calm({0.2, 0.3}, {-0.7, -0.8}, room)).has_value());
        const GridRoute r = gridRoute(calm({0.2, 0.3}, {4.0, -3.0}, room));
        CHECK_FALSE(r.found);
        REQUIRE(r.reason.has_value());
        CHECK(r.reason->code == DiagnosticCode::StartEnclosed);
    }
    SECTION("a door 0.3 km wide in one wall: open")
    {
        std::vector<ObstacleShape> door = room;
        door[1] = rectangle(1.0, -1.5, 1.5, -0.15);
        door.push_back(rectangle(1.0, 0.15, 1.5, 1.5));
        CHECK_FALSE(enclosedByObstacles(calm({0.2, 0.3}, {4.0, -3.0}, door)).has_value());
    }
    SECTION("a non-convex U round B, open upwards: not enclosed, and the grid flies out of it")
    {
        const PolygonZone u{{{-2.0, -2.0}, {2.0, -2.0}, {2.0, 2.0}, {1.5, 2.0}, {1.5, -1.5}, {-1.5, -1.5}, {-1.5, 2.0}, {-2.0, 2.0}}};
        const Scenario s = calm({0.0, -4.0}, {0.0, -1.0}, {u});
        CHECK_FALSE(enclosedByObstacles(s).has_value());
        const GridRoute r = gridRoute(s);
        REQUIRE(r.found);
        // Out of the U over its top: at least down to B from above the arms' tops, (2, 2) or (−2, 2)
        // ... the path must rise above y = 2 somewhere.
        double highest = -1e9;
        for (const Vec2& p : r.path)
            highest = std::max(highest, p.y());
        CHECK(highest >= 2.0);
    }
    SECTION("no zones, or a clear segment A B: none")
    {
        CHECK_FALSE(enclosedByObstacles(calm({0.0, 0.0}, {1.0, 0.0}, {})).has_value());
        CHECK_FALSE(enclosedByObstacles(calm({-5.0, 3.0}, {5.0, 3.0}, room)).has_value());
    }
}
