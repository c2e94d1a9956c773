// The baselines with no-fly zones: a zone across the segment AB stops both where they enter it,
// a zone beside it changes nothing.
#include "zermelo/flights/baselines.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using namespace zermelo;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

Scenario zoned(WindFieldPtr field, Vec2 a, Vec2 b, std::vector<ObstacleShape> zones)
{
    Scenario s;
    s.field = std::move(field);
    s.start = a;
    s.target = b;
    s.airspeed = 10.0;
    s.obstacles.shapes = std::move(zones);
    return s;
}

/// No sample of the path lies inside the disk deeper than `depth`.
void staysOutside(const BaselineResult& r, const CircleZone& c, double depth)
{
    for (const PathSample& p : r.path)
        CHECK((p.position() - c.center).norm() - c.radius >= -depth);
}

} // namespace

TEST_CASE("Baselines with zones: a disk across AB stops both at its boundary, on A's side", "[core][baselines][obstacles]")
{
    const Vec2 a(-2.0, 0.1), b(2.0, -0.1);
    // A calm day, where both fly the segment, and a cross wind, where pursuit curves.
    const bool windy = GENERATE(false, true);
    const WindFieldPtr field = windy ? WindFieldPtr(std::make_shared<UniformField>(0.0, 3.0)) : std::make_shared<CalmField>();
    const CircleZone disk{{0.1, 0.0}, 0.5};
    // The zone is the second of two, the first far away: the number in the reason counts from 1.
    const auto s = zoned(field, a, b, {CircleZone{{0.0, 5.0}, 0.3}, disk});
    BaselineOptions o;
    o.samples = 101;
    for (const BaselineResult& r : {flyPursuit(s, o), flyStraightTrack(s, o)}) {
        INFO((r.kind == BaselineKind::Pursuit ? "pursuit" : "straight track"));
        REQUIRE_FALSE(r.arrived);
        CHECK(std::isnan(r.time));
        REQUIRE(r.diagnostic.code == DiagnosticCode::TrackEntersObstacle);
        REQUIRE(r.diagnostic.args.size() == 2);
        CHECK(std::get<std::int64_t>(r.diagnostic.args[0]) == 2);
        const Vec2 entry = std::get<Vec2>(r.diagnostic.args[1]);
        CHECK_THAT((entry - disk.center).norm(), WithinAbs(disk.radius, 1e-6));
        CHECK((entry - a).dot(b - a) < (disk.center - a).dot(b - a)); // the side facing A
        CHECK_THAT(r.message, Contains("no-fly zone 2"));
        // The path is kept up to the entry, to be drawn, and it ends there.
        REQUIRE(r.path.size() >= 2);
        CHECK((r.path.front().position() - a).norm() < 1e-12);
        CHECK((r.path.back().position() - entry).norm() < 1e-6);
        staysOutside(r, disk, 1e-6);
        for (std::size_t k = 1; k < r.path.size(); ++k)
            CHECK(r.path[k].t > r.path[k - 1].t);
    }
    if (!windy) {
        // In calm air both fly the segment at V: the entry is where the line meets the circle, reached at its distance / V.
        const Vec2 e = (b - a).normalized();
        const double along = (disk.center - a).dot(e);
        const double off = (disk.center - a - along * e).norm();
        const double d = along - std::sqrt(disk.radius * disk.radius - off * off);
        for (const BaselineResult& r : {flyPursuit(s, o), flyStraightTrack(s, o)}) {
            CHECK_THAT((std::get<Vec2>(r.diagnostic.args[1]) - (a + d * e)).norm(), WithinAbs(0.0, 1e-7));
            CHECK_THAT(r.path.back().t, WithinRel(d / 10.0, 1e-7));
        }
    }
}

TEST_CASE("Baselines with zones: a disk beside AB changes nothing", "[core][baselines][obstacles]")
{
    const Vec2 a(-2.0, 0.3), b(1.5, -0.2);
    const bool windy = GENERATE(false, true);
    const WindFieldPtr field = windy ? WindFieldPtr(std::make_shared<UniformField>(2.0, -3.0)) : std::make_shared<CalmField>();
    Scenario free = zoned(field, a, b, {});
    // A polygon and a disk well clear of both paths (pursuit curves towards −y in the wind).
    const auto s = zoned(field, a, b, {CircleZone{{0.0, 2.0}, 0.8}, PolygonZone{{{-1.0, -3.0}, {1.0, -3.0}, {0.0, -2.5}}}});
    for (const auto fly : {&flyPursuit, &flyStraightTrack}) {
        const BaselineResult without = fly(free, {});
        const BaselineResult with = fly(s, {});
        REQUIRE(without.arrived);
        REQUIRE(with.arrived);
        CHECK(with.diagnostic.code == DiagnosticCode::None);
        CHECK(with.time == without.time);
        REQUIRE(with.path.size() == without.path.size());
        for (std::size_t k = 0; k < with.path.size(); ++k)
            CHECK((with.path[k].position() - without.path[k].position()).norm() == 0.0);
        for (const PathSample& p : with.path)
            CHECK(s.obstacles.clearance(p.position()) > 0.1); // the zones really are beside the path
    }
}

TEST_CASE("Baselines with zones: a polygon across AB stops the track at its edge", "[core][baselines][obstacles]")
{
    // A square with its left edge at x = −0.5 across the x axis: the track from (−2, 0) enters it at (−0.5, 0).
    const auto s = zoned(std::make_shared<CalmField>(), {-2.0, 0.0}, {2.0, 0.0},
                         {PolygonZone{{{-0.5, -1.0}, {0.5, -1.0}, {0.5, 1.0}, {-0.5, 1.0}}}});
    const BaselineResult r = flyStraightTrack(s, {});
    REQUIRE(r.diagnostic.code == DiagnosticCode::TrackEntersObstacle);
    CHECK(std::get<std::int64_t>(r.diagnostic.args[0]) == 1);
    CHECK_THAT((std::get<Vec2>(r.diagnostic.args[1]) - Vec2(-0.5, 0.0)).norm(), WithinAbs(0.0, 1e-8));
    CHECK_THAT(r.path.back().t, WithinRel(1.5 / 10.0, 1e-9));
    const BaselineResult p = flyPursuit(s, {});
    REQUIRE(p.diagnostic.code == DiagnosticCode::TrackEntersObstacle);
    CHECK_THAT((std::get<Vec2>(p.diagnostic.args[1]) - Vec2(-0.5, 0.0)).norm(), WithinAbs(0.0, 1e-7));
}
