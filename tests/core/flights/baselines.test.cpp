#include "zermelo/flights/baselines.hpp"
#include "zermelo/search/solver.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using namespace zermelo;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

Scenario scenarioWith(WindFieldPtr field, Vec2 start, Vec2 target, double airspeed = 10.0)
{
    Scenario s;
    s.field = std::move(field);
    s.start = start;
    s.target = target;
    s.airspeed = airspeed;
    return s;
}

void checkPath(const BaselineResult& r, const Scenario& s, int samples)
{
    REQUIRE(r.path.size() == static_cast<std::size_t>(samples));
    CHECK(r.path.front().t == 0.0);
    CHECK_THAT((r.path.front().position() - s.start).norm(), WithinAbs(0.0, 1e-12));
    for (std::size_t k = 1; k < r.path.size(); ++k) {
        CHECK(r.path[k].t > r.path[k - 1].t);
        CHECK(isFinite(r.path[k].position()));
        CHECK(std::isfinite(r.path[k].beta));
    }
    if (r.arrived) {
        CHECK_THAT(r.path.back().t, WithinRel(r.time, 1e-12));
        CHECK_THAT((r.path.back().position() - s.target).norm(), WithinAbs(0.0, 1e-12));
    }
}

} // namespace

TEST_CASE("Baselines: calm air, both fly the straight line in |AB|/V", "[core][baselines]")
{
    const Vec2 a = GENERATE(Vec2(1.0, 1.0), Vec2(-3.0, 0.5), Vec2(0.0, -1e-3));
    const Vec2 b(0.2, -0.3);
    const auto s = scenarioWith(std::make_shared<CalmField>(), a, b, 12.0);
    BaselineOptions o;
    o.samples = 50;
    const auto pursuit = flyPursuit(s, o);
    const auto track = flyStraightTrack(s, o);
    REQUIRE(pursuit.arrived);
    REQUIRE(track.arrived);
    CHECK(pursuit.kind == BaselineKind::Pursuit);
    CHECK(track.kind == BaselineKind::StraightTrack);
    CHECK(pursuit.message.empty());
    CHECK(track.message.empty());
    const double exact = (b - a).norm() / 12.0;
    CHECK_THAT(pursuit.time, WithinRel(exact, 1e-8));
    CHECK_THAT(track.time, WithinRel(exact, 1e-12));
    checkPath(pursuit, s, 50);
    checkPath(track, s, 50);
    for (const auto& r : {pursuit, track})
        for (const auto& p : r.path) {
            // on the segment, uniformly in time, heading at B
            const Vec2 d = p.position() - a;
            CHECK_THAT(d.x() * (b - a).y() - d.y() * (b - a).x(), WithinAbs(0.0, 1e-9));
            CHECK_THAT(d.norm(), WithinAbs(12.0 * p.t, 1e-7));
            CHECK_THAT(wrapAngleSigned(p.beta - std::atan2((b - a).y(), (b - a).x())), WithinAbs(0.0, 1e-9));
        }
}

TEST_CASE("Baselines: uniform wind slower than V", "[core][baselines]")
{
    const Vec2 w = GENERATE(Vec2(3.0, 4.0), Vec2(-6.0, 1.0), Vec2(0.0, -9.0));
    const Vec2 a = GENERATE(Vec2(2.0, 1.0), Vec2(-1.0, -2.0));
    const Vec2 b(0.0, 0.0);
    const double v = 10.0;
    const auto s = scenarioWith(std::make_shared<UniformField>(w.x(), w.y()), a, b, v);
    SECTION("straight track: T = L / (w∥ + √(V² − w⊥²))")
    {
        const Vec2 e = (b - a).normalized(), n(-e.y(), e.x());
        const double along = w.dot(e), across = w.dot(n);
        const double exact = (b - a).norm() / (along + std::sqrt(v * v - across * across));
        const auto r = flyStraightTrack(s);
        REQUIRE(r.arrived);
        CHECK_THAT(r.time, WithinRel(exact, 1e-12));
        checkPath(r, s, BaselineOptions{}.samples);
        // the ground velocity V e_β + w points along the track
        for (const auto& p : r.path) {
            const Vec2 g = v * headingVector(p.beta) + w;
            CHECK_THAT(g.normalized().dot(e), WithinAbs(1.0, 1e-12));
        }
    }
    SECTION("pursuit: T = (V |A − B| + w·(A − B)) / (V² − |w|²)")
    {
        // With r = |x − B|, e_r = (x − B)/r and ẋ = −V e_r + w: ṙ = −V + w·e_r and w·ẋ = −V w·e_r + |w|²,
        // so d/dt (V r + w·(x − B)) = |w|² − V², a constant rate: the time follows from the start alone.
        const double exact = (v * (a - b).norm() + w.dot(a - b)) / (v * v - w.squaredNorm());
        BaselineOptions o;
        o.maxTime = 10.0; // pursuit into a head wind may take longer than the automatic bound
        const auto r = flyPursuit(s, o);
        REQUIRE(r.arrived);
        CHECK_THAT(r.time, WithinRel(exact, 1e-7));
        checkPath(r, s, BaselineOptions{}.samples);
        // it is never faster than the straight track, which is optimal in a uniform wind
        CHECK(r.time >= flyStraightTrack(s).time * (1.0 - 1e-9));
    }
}

TEST_CASE("Baselines: uniform wind faster than V", "[core][baselines]")
{
    const Vec2 w(15.0, 0.0);
    const double v = 10.0;
    const Vec2 b(0.0, 0.0);
    SECTION("from straight upwind both arrive with the wind behind them")
    {
        const auto s = scenarioWith(std::make_shared<UniformField>(w.x(), w.y()), {-2.0, 0.0}, b, v);
        const auto pursuit = flyPursuit(s);
        const auto track = flyStraightTrack(s);
        REQUIRE(pursuit.arrived);
        REQUIRE(track.arrived);
        CHECK_THAT(pursuit.time, WithinRel(2.0 / 25.0, 1e-8));
        CHECK_THAT(track.time, WithinRel(2.0 / 25.0, 1e-12));
    }
    SECTION("from the side the pursuit is blown away and the track is impossible")
    {
        const auto s = scenarioWith(std::make_shared<UniformField>(w.x(), w.y()), {0.0, 1.0}, b, v);
        const auto pursuit = flyPursuit(s);
        CHECK_FALSE(pursuit.arrived);
        CHECK(std::isnan(pursuit.time));
        // The plain reason first, the numbers after it, to four digits.
        REQUIRE(pursuit.diagnostic.code == DiagnosticCode::PursuitTimeout);
        CHECK_THAT(pursuit.message, StartsWith("it does not reach B in time (still "));
        // Blown away: said in words, its time to four digits, the far point left out.
        CHECK(describe(Diagnostic(DiagnosticCode::PursuitBlownAway, {1.42446, Vec2(-204.379, 1.43479)}))
              == "the wind carries it away from B (more than 100 × |AB| away by t = 1.424 h)");
        REQUIRE(pursuit.path.size() >= 2);
        for (const auto& p : pursuit.path)
            CHECK(isFinite(p.position()));
        const auto track = flyStraightTrack(s);
        CHECK_FALSE(track.arrived);
        CHECK(std::isnan(track.time));
        CHECK_THAT(track.message, StartsWith("the cross wind blows it off the track (at "));
    }
    SECTION("from downwind: the head wind leaves no ground speed")
    {
        const auto s = scenarioWith(std::make_shared<UniformField>(w.x(), w.y()), {1.0, 0.0}, b, v);
        const auto track = flyStraightTrack(s);
        CHECK_FALSE(track.arrived);
        CHECK_THAT(track.message, StartsWith("the head wind holds it back (at "));
        const auto pursuit = flyPursuit(s);
        CHECK_FALSE(pursuit.arrived);
        CHECK_FALSE(pursuit.message.empty());
    }
}

TEST_CASE("Baselines: straight track in the linear shear", "[core][baselines]")
{
    // Along the y axis u = −(V/h)·y is purely a cross wind: s = V√(1 − y²/h²), so
    // T = ∫₀^{y0} dy / s = (h/V)·asin(y0/h) for |y0| < h, and no track for |y0| > h.
    const double v = 10.0, h = 1.0;
    const auto field = makeField("linear-shear", {{"h", h}}, v);
    SECTION("inside the band |y| < h")
    {
        const double y0 = GENERATE(0.5, -0.9, 0.999);
        const auto r = flyStraightTrack(scenarioWith(field, {0.0, y0}, {0.0, 0.0}, v));
        REQUIRE(r.arrived);
        CHECK_THAT(r.time, WithinRel(h / v * std::asin(std::abs(y0) / h), 1e-9));
    }
    SECTION("along the calm line y = 0")
    {
        const auto r = flyStraightTrack(scenarioWith(field, {-3.0, 0.0}, {0.0, 0.0}, v));
        REQUIRE(r.arrived);
        CHECK_THAT(r.time, WithinRel(0.3, 1e-12));
    }
    SECTION("beyond it")
    {
        const auto r = flyStraightTrack(scenarioWith(field, {0.0, 1.5}, {0.0, 0.0}, v));
        CHECK_FALSE(r.arrived);
        CHECK(r.message == "the cross wind blows it off the track (at (0, 1.5) it is faster than the airspeed)");
    }
}

TEST_CASE("Baselines: bounds and bad input", "[core][baselines]")
{
    const auto calm = std::make_shared<CalmField>();
    SECTION("a maximum flight time shorter than the flight")
    {
        BaselineOptions o;
        o.maxTime = 0.05;
        const auto r = flyPursuit(scenarioWith(calm, {1.0, 0.0}, {0.0, 0.0}), o);
        CHECK_FALSE(r.arrived);
        CHECK_THAT(r.message, StartsWith("it does not reach B in time (") && Contains("T_max = 0.05 h"));
        REQUIRE_FALSE(r.path.empty());
        CHECK_THAT(r.path.back().t, WithinAbs(0.05, 1e-12));
    }
    SECTION("a pursuit that stalls where the wind cancels the airspeed")
    {
        // w = ω·(−y, x − cx) with ω = 30 is 15 km/h > V at B, and the pursuit from (1, 1) settles at
        // an equilibrium where V·e + w = 0, e the unit vector towards B: the result must say so and
        // end at such a point (checked here from the field directly).
        const auto rot = makeField("rotation", {{"omega", 30.0}, {"cx", 0.5}, {"cy", 0.0}}, 10.0);
        const auto s = scenarioWith(rot, {1.0, 1.0}, {0.0, 0.0});
        const auto r = flyPursuit(s);
        CHECK_FALSE(r.arrived);
        CHECK_THAT(r.message, StartsWith("the wind holds it still at ("));
        REQUIRE_FALSE(r.path.empty());
        const Vec2 end = r.path.back().position();
        const Vec2 ground = 10.0 * (s.target - end).normalized() + rot->velocity(end, kStationaryTime);
        CHECK(ground.norm() < 1e-4);
    }
    SECTION("invalid scenarios are reported, not thrown")
    {
        auto s = scenarioWith(calm, {1.0, 0.0}, {0.0, 0.0});
        const double badSpeed = GENERATE(0.0, -1.0, std::nan(""));
        s.airspeed = badSpeed;
        for (const auto& r : {flyPursuit(s), flyStraightTrack(s)}) {
            CHECK_FALSE(r.arrived);
            CHECK(std::isnan(r.time));
            CHECK_THAT(r.message, Contains("airspeed"));
        }
        s.airspeed = 10.0;
        s.start = s.target;
        CHECK_FALSE(flyPursuit(s).arrived);
        CHECK_FALSE(flyStraightTrack(s).message.empty());
        s.field = nullptr;
        CHECK_FALSE(flyPursuit(s).arrived);
    }
    SECTION("invalid options")
    {
        const auto s = scenarioWith(calm, {1.0, 0.0}, {0.0, 0.0});
        BaselineOptions o;
        o.samples = 1;
        CHECK_FALSE(flyPursuit(s, o).arrived);
        o.samples = 10;
        o.maxTime = -1.0;
        CHECK_FALSE(flyPursuit(s, o).message.empty());
    }
}

TEST_CASE("Baselines: the optimal time is never beaten", "[core][baselines][solver]")
{
    // solve() returns the least time over every extremal through A and B; a baseline is one
    // admissible control among all, so when it arrives it cannot be faster.
    const std::string name = GENERATE(as<std::string>{}, "calm", "uniform", "linear-shear", "rotation", "vortex", "jet");
    const Vec2 a = GENERATE(Vec2(1.0, 1.0), Vec2(-0.8, 0.3), Vec2(0.4, -0.9), Vec2(-0.5, -0.5));
    const double v = 10.0;
    const auto s = scenarioWith(makeField(name, {}, v), a, {0.0, 0.0}, v);
    const Solution optimal = solve(s);
    INFO(name << " from (" << a.x() << ", " << a.y() << "): " << optimal.message);
    REQUIRE(optimal);
    BaselineOptions o;
    o.maxTime = 20.0 * optimal.travelTime;
    int arrivals = 0;
    for (const auto& r : {flyPursuit(s, o), flyStraightTrack(s, o)}) {
        INFO((r.kind == BaselineKind::Pursuit ? "pursuit: " : "straight track: ") << r.message);
        if (!r.arrived)
            continue;
        ++arrivals;
        CHECK(r.time >= optimal.travelTime * (1.0 - 1e-7));
    }
    if (name == "calm" || name == "uniform")
        CHECK(arrivals == 2);
}
