// The baselines in a wind that changes with time (core/MATH.md § Fans and baselines in time):
// pursuit and the straight track in a tide against this file's own
// integration of their equations, their dependence on the departure, and a stationary wind that
// only claims to change against the stationary answers.
#include "zermelo/flights/baselines.hpp"
#include "zermelo/search/solver.hpp"

#include "flights/time_test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

using namespace zermelo;
using namespace zermelo::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

/// Pursuit in a wind uniform in space, x' = V (B − x)/|B − x| + w(t0 + t), by RK4 with step h,
/// shortened near B to a tenth of the distance left over the speed, until within 1e-10 |AB| of B;
/// the last stretch at the closing speed V + w·e there.
double pursuitTime(const WindField& f, double V, const Vec2& a, const Vec2& b, double t0, double h)
{
    const auto rate = [&](const Vec2& p, double t) { return Vec2(V * (b - p).normalized() + f.velocity(p, t0 + t)); };
    Vec2 p = a;
    double t = 0.0;
    const double close = 1e-10 * (b - a).norm();
    for (int i = 0; i < 10000000; ++i) {
        const double r = (b - p).norm();
        if (r < close)
            return t + r / (V + f.velocity(p, t0 + t).dot((b - p) / r));
        const double step = std::min(h, 0.1 * r / (V + f.velocity(p, t0 + t).norm()));
        const Vec2 k1 = rate(p, t), k2 = rate(p + 0.5 * step * k1, t + 0.5 * step), k3 = rate(p + 0.5 * step * k2, t + 0.5 * step),
                   k4 = rate(p + step * k3, t + step);
        p += step / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        t += step;
    }
    return kNaN;
}

/// The straight track in a wind uniform in space: dT/dℓ = 1 / (w∥ + √(V² − w⊥²)) with the wind at
/// t0 + T, by RK4 in ℓ over n steps.
double trackTime(const WindField& f, double V, const Vec2& a, const Vec2& b, double t0, int n)
{
    const double length = (b - a).norm();
    const Vec2 e = (b - a) / length, en(-e.y(), e.x());
    const auto rate = [&](double T) {
        const Vec2 w = f.velocity(Vec2::Zero(), t0 + T);
        const double across = w.dot(en);
        return 1.0 / (w.dot(e) + std::sqrt(V * V - across * across));
    };
    const double h = length / n;
    double T = 0.0;
    for (int i = 0; i < n; ++i) {
        const double k1 = rate(T), k2 = rate(T + 0.5 * h * k1), k3 = rate(T + 0.5 * h * k2), k4 = rate(T + h * k3);
        T += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return T;
}

Scenario tide(double depart)
{
    Scenario sc;
    sc.start = {0.0, 0.0};
    sc.target = {4.0, 1.5};
    sc.airspeed = 5.0;
    sc.field = makeField("tidal", {{"u0", 0.3}, {"v0", -0.2}, {"au", 2.0}, {"av", 1.5}, {"period", 1.5}, {"phase", 0.4}}, sc.airspeed);
    sc.depart = depart;
    return sc;
}

} // namespace

TEST_CASE("Baselines in time: pursuit in a tide takes the time of its own integration, which depends on the departure", "[core][baselines][time]")
{
    double first = kNaN;
    for (const double t0 : {0.0, 0.5, -7.3}) {
        const Scenario sc = tide(t0);
        INFO("depart " << t0);
        const BaselineResult p = flyPursuit(sc);
        REQUIRE(p.arrived);
        const double expected = pursuitTime(*sc.field, sc.airspeed, sc.start, sc.target, t0, 1e-5);
        CHECK_THAT(p.time, WithinRel(expected, 1e-7));
        CHECK((p.path.back().position() - sc.target).norm() <= 1e-9);
        CHECK((p.path.front().position() - sc.start).norm() == 0.0);
        // The path is a pursuit: between samples, x' = V e_B + w(t0 + t) (central differences).
        for (std::size_t k = 1; k + 1 < p.path.size() / 2; k += 17) {
            const PathSample &lo = p.path[k - 1], &mid = p.path[k], &hi = p.path[k + 1];
            const Vec2 v = (hi.position() - lo.position()) / (hi.t - lo.t);
            const Vec2 expect = sc.airspeed * (sc.target - mid.position()).normalized() + sc.field->velocity(mid.position(), t0 + mid.t);
            CHECK((v - expect).norm() <= 1e-3 * sc.airspeed);
        }
        if (std::isnan(first))
            first = p.time;
        else
            CHECK(std::abs(p.time - first) > 1e-3);
    }
}

TEST_CASE("Baselines in time: the straight track in a tide takes the time of its own ODE in arc length", "[core][baselines][time]")
{
    double first = kNaN;
    for (const double t0 : {0.0, 0.5, -7.3}) {
        const Scenario sc = tide(t0);
        INFO("depart " << t0);
        const BaselineResult s = flyStraightTrack(sc);
        REQUIRE(s.arrived);
        const double expected = trackTime(*sc.field, sc.airspeed, sc.start, sc.target, t0, 20000);
        CHECK_THAT(s.time, WithinRel(expected, 1e-10));
        // Every sample on the segment AB, its heading cancelling the cross wind at its time.
        const Vec2 e = (sc.target - sc.start).normalized(), en(-e.y(), e.x());
        for (const PathSample& q : s.path) {
            CHECK(std::abs((q.position() - sc.start).dot(en)) <= 1e-12);
            const Vec2 w = sc.field->velocity(q.position(), t0 + q.t);
            const Vec2 ground = sc.airspeed * Vec2(std::cos(q.beta), std::sin(q.beta)) + w;
            CHECK(std::abs(ground.dot(en)) <= 1e-9);
            CHECK(ground.dot(e) > 0.0);
        }
        CHECK((s.path.back().position() - sc.target).norm() == 0.0);
        if (std::isnan(first))
            first = s.time;
        else
            CHECK(std::abs(s.time - first) > 1e-3);
    }
}

TEST_CASE("Baselines in time: the straight track says where a tide's cross wind grows too strong", "[core][baselines][time]")
{
    Scenario sc = tide(0.0);
    // Across the track (the y axis for a track along x), up to 1.2 V at its peak.
    sc.target = {6.0, 0.0};
    sc.field = makeField("tidal", {{"u0", 0.0}, {"v0", 0.0}, {"au", 0.0}, {"av", 6.0}, {"period", 2.0}, {"phase", 0.0}}, sc.airspeed);
    const BaselineResult s = flyStraightTrack(sc);
    CHECK_FALSE(s.arrived);
    // Where the ground speed √(V² − w⊥²) reaches 0 the cross wind is about to exceed V.
    CHECK((s.diagnostic.code == DiagnosticCode::CrossWindTooStrong || s.diagnostic.code == DiagnosticCode::HeadWindTooStrong));
    CHECK_FALSE(s.message.empty());
    // It gets as far as the time when |w⊥| = V: 6 sin(πt) = 5 first at t = asin(5/6)/π, flown at
    // √(V² − w⊥²) along the track until then; the path ends at the last piece flown (7.5 m
    // before, which at the vanishing ground speed there is about 0.01 h).
    REQUIRE(s.path.size() >= 2);
    const double tStop = std::asin(5.0 / 6.0) / std::numbers::pi;
    CHECK(s.path.back().t <= tStop);
    CHECK(s.path.back().t >= tStop - 0.03);
}

TEST_CASE("Baselines in time: a stationary wind that claims to change gives the stationary baselines", "[core][baselines][time]")
{
    const double V = 10.0;
    for (const char* name : {"jet", "vortex", "linear-shear"}) {
        INFO(name);
        Scenario still;
        still.start = {1.0, 1.0};
        still.target = {0.0, 0.0};
        still.airspeed = V;
        still.field = makeField(name, {}, V);
        Scenario timed = still;
        timed.field = std::make_shared<ClaimsToChange>(still.field);
        timed.depart = 12.5;
        for (const auto fly : {&flyPursuit, &flyStraightTrack}) {
            const BaselineResult a = fly(still, {}), b = fly(timed, {});
            REQUIRE(a.arrived == b.arrived);
            if (!a.arrived)
                continue;
            CHECK_THAT(b.time, WithinRel(a.time, 1e-12));
            REQUIRE(a.path.size() == b.path.size());
            for (std::size_t k = 0; k < a.path.size(); ++k) {
                CHECK((a.path[k].position() - b.path[k].position()).norm() <= 1e-12 * (1.0 + a.path[k].position().norm()) * 10.0);
                CHECK(std::abs(std::remainder(a.path[k].beta - b.path[k].beta, kTwoPi)) <= 1e-10);
            }
        }
    }
}
