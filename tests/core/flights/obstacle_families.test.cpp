// The families and their wavefronts with no-fly zones: members stop on the boundary of the zone
// they run into, fronts hold only the members still flying and never span a zone; the caustic and
// the cut locus refuse zones.
#include "zermelo/flights/families.hpp"
#include "zermelo/flights/wavefronts.hpp"
#include "zermelo/theory/caustic.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace zermelo;
using namespace zermelo::test;

namespace {

/// The distance from c to the segment p–q, written out here.
double distanceToSegment(const Vec2& c, const Vec2& p, const Vec2& q)
{
    const Vec2 d = q - p;
    const double s = d.squaredNorm() > 0.0 ? std::clamp((c - p).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return (c - (p + s * d)).norm();
}

Scenario fanScenario(WindFieldPtr field, std::vector<ObstacleShape> zones)
{
    Scenario s;
    s.field = std::move(field);
    s.start = {-1.5, 0.0};
    s.target = {1.5, 0.0};
    s.airspeed = 10.0;
    s.obstacles.shapes = std::move(zones);
    return s;
}

FamilyOptions fanOptions()
{
    FamilyOptions o;
    o.count = 180;
    o.samples = 101;
    o.duration = 0.3;
    return o;
}

} // namespace

TEST_CASE("Families with zones: a fan from A towards a disk stops on its boundary", "[core][families][obstacles]")
{
    const CircleZone disk{{0.0, 0.2}, 0.6};
    // Calm air (straight members, p = A + V t e_β) and the jet (integrated members).
    const bool jet = GENERATE(false, true);
    const WindFieldPtr field = jet ? makeField("jet", {}, 10.0) : WindFieldPtr(std::make_shared<CalmField>());
    const Scenario s = fanScenario(field, {disk});
    const Family zoned = forwardFan(s, fanOptions());
    const Family free = forwardFan(fanScenario(field, {}), fanOptions());
    REQUIRE(zoned.members.size() == free.members.size());
    const double tol = obstacleTolerance(s.obstacles, s.start, s.target);
    int stopped = 0;
    for (std::size_t i = 0; i < zoned.members.size(); ++i) {
        const FamilyMember& m = zoned.members[i];
        const FamilyMember& f = free.members[i];
        INFO("member " << i);
        CHECK(f.stoppedByZone == 0);
        for (const PathSample& p : m.path)
            CHECK((p.position() - disk.center).norm() - disk.radius >= -tol); // no sample deeper than the tolerance
        // Where the free member's polyline first enters the disk (deeper than the tolerance).
        std::size_t entersAt = f.path.size();
        for (std::size_t k = 1; k < f.path.size() && entersAt == f.path.size(); ++k)
            if (distanceToSegment(disk.center, f.path[k - 1].position(), f.path[k].position()) < disk.radius - tol)
                entersAt = k;
        if (entersAt == f.path.size()) {
            // It never enters: it is the free member, whole.
            CHECK(m.stoppedByZone == 0);
            REQUIRE(m.path.size() == f.path.size());
            CHECK(m.path.back().t == f.path.back().t);
            continue;
        }
        ++stopped;
        CHECK(m.stoppedByZone == 1);
        // The free member's samples up to the entry, then the entry on the circle, on that chord.
        REQUIRE(m.path.size() >= entersAt);
        REQUIRE(m.path.size() <= entersAt + 1);
        for (std::size_t k = 0; k < entersAt; ++k)
            CHECK(m.path[k].position() == f.path[k].position());
        const PathSample& end = m.path.back();
        CHECK_THAT((end.position() - disk.center).norm(), WithinAbs(disk.radius, 1e-8));
        const Vec2 a = f.path[entersAt - 1].position(), b = f.path[entersAt].position();
        CHECK(distanceToSegment(end.position(), a, b) < 1e-12);
        CHECK(end.t >= f.path[entersAt - 1].t);
        CHECK(end.t <= f.path[entersAt].t);
        if (!jet) {
            // In calm air the member is the ray A + V t e_β: its entry time is the ray's distance to the circle over V.
            const Vec2 e(std::cos(m.heading), std::sin(m.heading));
            const Vec2 ac = disk.center - s.start;
            const double along = ac.dot(e), off2 = ac.squaredNorm() - along * along;
            const double d = along - std::sqrt(disk.radius * disk.radius - off2);
            CHECK_THAT(end.t, WithinAbs(d / 10.0, 1e-9));
        }
    }
    CHECK(stopped > 0);
    if (!jet) { // the disk subtends 2·asin(0.6 / 1.513) ≈ 46.7° of the fan from A: 23 or 24 members of 180, 2° apart
        CHECK(stopped >= 23);
        CHECK(stopped <= 24);
    }
}

TEST_CASE("Families with zones: wavefronts hold the members still flying and never span a zone", "[core][families][obstacles]")
{
    const CircleZone disk{{0.0, 0.0}, 0.5};
    const Scenario s = fanScenario(std::make_shared<CalmField>(), {disk});
    const Family fan = forwardFan(s, fanOptions());
    // Past 0.1 h the rays into the disk (entering after 1 km) have stopped; the front is the rest of the circle of radius V t.
    const double t = 0.2;
    const auto fronts = wavefronts(fan, {t}, 0.0);
    REQUIRE(fronts.size() == 1);
    std::size_t flying = 0;
    for (const FamilyMember& m : fan.members)
        flying += m.path.back().t >= t ? 1 : 0;
    std::size_t points = 0;
    for (const auto& segment : fronts[0].segments) {
        points += segment.size();
        for (const Vec2& p : segment)
            CHECK_THAT((p - s.start).norm(), WithinAbs(10.0 * t, 1e-9));
        for (std::size_t k = 1; k < segment.size(); ++k)
            CHECK(distanceToSegment(disk.center, segment[k - 1], segment[k]) > disk.radius - 1e-9);
    }
    CHECK(flying < fan.members.size());
    CHECK(points == flying);                // only the members still flying, each once (the front does not close)
    CHECK(fronts[0].segments.size() == 1); // the circle cut open where the disk's shadow is

    SECTION("two neighbours on either side of a small zone are not joined across it")
    {
        // A zone too small to stop any of 8 rays sits between two of them, on their front's chord at
        // 1.5 km from A: the front at 0.15 h breaks there, the one at 0.1 h passes inside it.
        const Scenario few = fanScenario(std::make_shared<CalmField>(), {CircleZone{Vec2(-1.5, 0.0) + 1.5 * std::cos(kPi / 8) * Vec2(std::cos(kPi / 8), std::sin(kPi / 8)), 0.05}});
        FamilyOptions o = fanOptions();
        o.count = 8;
        const Family f = forwardFan(few, o);
        for (const FamilyMember& m : f.members)
            REQUIRE(m.stoppedByZone == 0);
        const auto ring = wavefronts(f, {0.15}, 0.0);
        REQUIRE(ring[0].segments.size() == 1);
        CHECK(ring[0].segments[0].size() == 8); // an open polyline of the eight, not a closed ring of nine points
        const auto inner = wavefronts(f, {0.1}, 0.0);
        REQUIRE(inner[0].segments.size() == 1);
        CHECK(inner[0].segments[0].size() == 9); // at 1 km, inside the zone's distance, the ring closes
    }
}

TEST_CASE("Families with zones: the family into B stops at the zones too", "[core][families][obstacles]")
{
    const CircleZone disk{{0.5, 0.0}, 0.4};
    const Scenario s = fanScenario(std::make_shared<UniformField>(2.0, 1.0), {disk});
    const Family family = backwardFamily(s, fanOptions());
    const double tol = obstacleTolerance(s.obstacles, s.start, s.target);
    int stopped = 0;
    for (const FamilyMember& m : family.members) {
        for (const PathSample& p : m.path)
            CHECK((p.position() - disk.center).norm() - disk.radius >= -tol);
        if (m.stoppedByZone == 1) {
            ++stopped;
            CHECK_THAT((m.path.back().position() - disk.center).norm(), WithinAbs(disk.radius, 1e-8));
        }
    }
    CHECK(stopped > 0);
}

TEST_CASE("Caustic and cut locus refuse no-fly zones", "[core][caustic][obstacles]")
{
    const Scenario s = fanScenario(makeField("vortex", {}, 10.0), {CircleZone{{0.0, 1.0}, 0.3}});
    JacobiFanOptions o;
    o.count = 24;
    o.samples = 20;
    o.duration = 0.2;
    const JacobiFan fan = forwardJacobiFan(s, o);
    CHECK(fan.obstacles);
    const auto refused = [](auto&& compute) {
        try {
            compute();
        } catch (const DiagnosticError& e) {
            return e.diagnostic().code;
        }
        return DiagnosticCode::None;
    };
    CHECK(refused([&] { caustic(fan); }) == DiagnosticCode::ObstaclesUnsupported);
    CHECK(refused([&] { cutLocus(fan); }) == DiagnosticCode::ObstaclesUnsupported);
    // Without zones the same fan is taken.
    const JacobiFan free = forwardJacobiFan(fanScenario(makeField("vortex", {}, 10.0), {}), o);
    CHECK_FALSE(free.obstacles);
    CHECK(refused([&] { caustic(free); }) == DiagnosticCode::None);
    CHECK(refused([&] { cutLocus(free); }) == DiagnosticCode::None);
}
