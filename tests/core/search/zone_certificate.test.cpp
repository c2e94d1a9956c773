// The certificate of the search round no-fly zones (core/MATH.md § The certificate round the zones).
// It must catch a search that lost what it needed (a boundary flight, a corner) with the event it
// lost, where and when the closed form puts it; refuse a best time that is not the fastest; decline
// what it does not cover; and certify the closed-form cases with a lower bound no higher than the
// exact optimum.
#include "search/zone_certificate.hpp"
#include "search/zone_search.hpp"

#include "zermelo/search/solver.hpp"
#include "zermelo/fields/wind_field.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace zermelo;
using namespace zermelo::detail;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

Scenario calmScenario(const Vec2& A, const Vec2& B, std::vector<ObstacleShape> shapes)
{
    Scenario s;
    s.field = makeField("calm", {}, 10.0);
    s.start = A;
    s.target = B;
    s.airspeed = 10.0;
    s.obstacles.shapes = std::move(shapes);
    return s;
}

/// The search with a generous horizon: twice the straight distance round at the airspeed.
ZoneSearchResult searchOf(const Scenario& s)
{
    const double horizon = 4.0 * (s.target - s.start).norm() / s.airspeed;
    ZoneSearchResult found = searchAroundZones(s, horizon, 0);
    REQUIRE(found.complete);
    REQUIRE_FALSE(found.paths.empty());
    return found;
}

} // namespace

TEST_CASE("Zone certificate: certifies the search round a disk in calm air, no higher than the closed form", "[obstacles][certificate]")
{
    const double d = 3.0, R = 1.0;
    const Scenario s = calmScenario({-d, 0.0}, {d, 0.0}, {CircleZone{{0.0, 0.0}, R}});
    const double exact = (2.0 * std::sqrt(d * d - R * R) + R * (kPi - 2.0 * std::acos(R / d))) / 10.0;
    const ZoneSearchResult found = searchOf(s);
    const ZoneCertificate proof = certifyAroundZones(s, found, found.paths.front().time);
    INFO("gap " << static_cast<int>(proof.gap) << ", fans " << proof.fans << ", events " << proof.events);
    CHECK(proof.certified);
    CHECK(proof.gap == ZoneCertificateGap::None);
    CHECK(proof.fans >= 3); // A's fan and a flight each way round
    CHECK(proof.matched >= 2);
    CHECK(proof.best - proof.slack <= exact * (1.0 + 1e-9));
    CHECK_THAT(proof.best, WithinRel(exact, 1e-8));
}

TEST_CASE("Zone certificate: a search that lost its flights round the disk is caught at the tangent point", "[obstacles][certificate]")
{
    const double d = 3.0, R = 1.0;
    const Scenario s = calmScenario({-d, 0.0}, {d, 0.0}, {CircleZone{{0.0, 0.0}, R}});
    ZoneSearchResult found = searchOf(s);
    const auto arcs = std::count_if(found.scanned.begin(), found.scanned.end(), [](const ZoneSource& z) { return z.kind == ZoneSource::Kind::Arc; });
    REQUIRE(arcs >= 2);
    found.scanned.erase(std::remove_if(found.scanned.begin(), found.scanned.end(), [](const ZoneSource& z) { return z.kind == ZoneSource::Kind::Arc; }),
                        found.scanned.end());
    const ZoneCertificate proof = certifyAroundZones(s, found, found.paths.front().time);
    CHECK_FALSE(proof.certified);
    CHECK(proof.gap == ZoneCertificateGap::Missed);
    // Each event it hands back is a tangent from A = (−d, 0), touching the circle at
    // R(−R/d, ±√(1 − R²/d²)) after √(d² − R²)/V; over the top the flight turns clockwise, under
    // the bottom counter-clockwise.
    REQUIRE_FALSE(proof.seeds.empty());
    for (const ZoneSeed& seed : proof.seeds) {
        CHECK(seed.kind == ZoneSource::Kind::Arc);
        CHECK(seed.zone == 0);
        const Vec2 p = seed.point;
        CHECK_THAT(p.x(), WithinAbs(-R * R / d, 1e-7));
        CHECK_THAT(std::abs(p.y()), WithinAbs(R * std::sqrt(1.0 - R * R / (d * d)), 1e-7));
        CHECK_THAT(seed.time, WithinRel(std::sqrt(d * d - R * R) / 10.0, 1e-8));
        CHECK(seed.orientation == (p.y() > 0.0 ? -1 : 1));
    }
}

TEST_CASE("Zone certificate: a search that lost a corner of the square is caught at the corner", "[obstacles][certificate]")
{
    const Vec2 A(-3.0, -0.5), B(2.5, 0.3);
    const Scenario s = calmScenario(A, B, {PolygonZone{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}});
    ZoneSearchResult found = searchOf(s);
    // Under the square, the shorter way: drop the corner A's fan reaches, (−1, −1), or the next,
    // (1, −1), reached along the bottom edge. Without the first the certificate must fail; without
    // the second it may hold, since in calm air no path through it is faster than the best (from it
    // B lies straight ahead at the fastest ground speed: the bound is tight to rounding), but where
    // it fails it must name that corner.
    const Vec2 first(-1.0, -1.0), second(1.0, -1.0);
    struct Lost {
        Vec2 corner;
        double time;
        bool needed;
    };
    const Lost cases[] = {{first, (first - A).norm() / 10.0, true}, {second, ((first - A).norm() + 2.0) / 10.0, false}};
    for (const Lost& c : cases) {
        ZoneSearchResult lost = found;
        const auto at = [&](const ZoneSource& z) { return z.kind == ZoneSource::Kind::Corner && (z.point - c.corner).norm() < 1e-12; };
        REQUIRE(std::any_of(lost.scanned.begin(), lost.scanned.end(), at));
        lost.scanned.erase(std::remove_if(lost.scanned.begin(), lost.scanned.end(), at), lost.scanned.end());
        const ZoneCertificate proof = certifyAroundZones(s, lost, found.paths.front().time);
        INFO("corner (" << c.corner.x() << ", " << c.corner.y() << ")");
        if (!c.needed && proof.certified)
            continue;
        CHECK_FALSE(proof.certified);
        CHECK(proof.gap == ZoneCertificateGap::Missed);
        const auto seed = std::find_if(proof.seeds.begin(), proof.seeds.end(), [&](const ZoneSeed& z) {
            return z.kind == ZoneSource::Kind::Corner && (z.point - c.corner).norm() < 1e-12;
        });
        REQUIRE(seed != proof.seeds.end());
        // The edge flight from the first corner to the second is held to 1e-7 of its time.
        CHECK_THAT(seed->time, WithinRel(c.time, c.needed ? 1e-9 : 1e-6));
    }
}

TEST_CASE("Zone certificate: refuses a best time slower than the fastest path", "[obstacles][certificate]")
{
    const Vec2 A(-3.0, 0.4), B(2.5, -0.9);
    const Scenario s = calmScenario(A, B, {CircleZone{{0.1, 0.2}, 1.1}});
    const ZoneSearchResult found = searchOf(s);
    const double best = found.paths.front().time;
    const ZoneCertificate proof = certifyAroundZones(s, found, 1.01 * best);
    CHECK_FALSE(proof.certified);
    CHECK(proof.gap == ZoneCertificateGap::Missed);
    CHECK(proof.seeds.empty()); // an arrival at B: nothing to seed
    CHECK((proof.where - B).norm() < 1e-6);
    CHECK_THAT(proof.when, WithinRel(best, 1e-7));
}

TEST_CASE("Zone certificate: declines a wind that changes with time and a target on a rim", "[obstacles][certificate]")
{
    SECTION("a tidal stream")
    {
        Scenario s = calmScenario({-3.0, 0.2}, {3.0, -0.1}, {CircleZone{{0.0, 0.0}, 1.0}});
        s.field = makeField("tidal", {}, 10.0);
        REQUIRE_FALSE(s.field->stationary());
        ZoneSearchResult found = searchAroundZones(s, 2.0, 0);
        REQUIRE_FALSE(found.paths.empty());
        const ZoneCertificate proof = certifyAroundZones(s, found, found.paths.front().time);
        CHECK_FALSE(proof.certified);
        CHECK(proof.gap == ZoneCertificateGap::TimeVarying);
    }
    SECTION("B on the disk's rim")
    {
        const Scenario s = calmScenario({-3.0, 0.0}, {1.0, 0.0}, {CircleZone{{0.0, 0.0}, 1.0}});
        const ZoneSearchResult found = searchOf(s);
        const ZoneCertificate proof = certifyAroundZones(s, found, found.paths.front().time);
        CHECK_FALSE(proof.certified);
        CHECK(proof.gap == ZoneCertificateGap::TargetOnRim);
    }
}

TEST_CASE("Zone certificate: a corner the search passes by is handed back to it, and the answer is certified",
          "[obstacles][certificate]")
{
    // In the vortex, rays that pass over the square's corner (−1, 1) are carried into its top: the
    // search sees them all enter the square and so never the corner; the certificate reaches the
    // corner and the solve searches again from it.
    Scenario s = calmScenario({-3.0, 0.2}, {3.0, -0.1}, {PolygonZone{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}});
    s.field = makeField("vortex", {}, 10.0);
    const ZoneSearchResult found = searchAroundZones(s, 2.0, 0);
    REQUIRE_FALSE(found.paths.empty());
    const ZoneCertificate first = certifyAroundZones(s, found, found.paths.front().time);
    REQUIRE_FALSE(first.certified);
    const auto corner = std::find_if(first.seeds.begin(), first.seeds.end(), [](const ZoneSeed& z) {
        return z.kind == ZoneSource::Kind::Corner && (z.point - Vec2(-1.0, 1.0)).norm() < 1e-12;
    });
    REQUIRE(corner != first.seeds.end());
    // No sooner than the straight distance to the corner at the fastest ground speed.
    CHECK(corner->time >= (Vec2(-1.0, 1.0) - s.start).norm() / zoneSpeedBound(s));

    const Solution sol = solve(s);
    REQUIRE(sol);
    CHECK(sol.check.certified);
    CHECK(sol.check.method == CheckMethod::Front);
    CHECK(sol.travelTime <= found.paths.front().time * (1.0 + 1e-12));
    CHECK(sol.check.lowerBound <= sol.travelTime);
    // The grid's route is a flyable path: the certified optimum is no slower.
    REQUIRE(std::isfinite(sol.check.gridTime));
    CHECK(sol.travelTime <= sol.check.gridTime * (1.0 + 1e-9));
}
