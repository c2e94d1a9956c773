// The closed form of a wind uniform in space w(t) (core/MATH.md § A wind uniform in space): the
// time and the constant heading it gives are flown here by an RK4 of x' = V e_β + w(t) written in
// this file, which must land on B at that time; no earlier time reaches B (the reachable disc); a
// constant wind agrees with the quadratic of the uniform closed form; the tidal preset through
// solve() with a departure time ≠ 0.
#include "zermelo/closed_form/closed_form.hpp"
#include "zermelo/fields/time_fields.hpp"
#include "zermelo/search/solver.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

using namespace zermelo;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

struct TimeWind {
    std::string name;
    std::function<Vec2(double)> wind;  ///< w(t)
    std::function<Vec2(double)> drift; ///< W(t), an antiderivative
};

std::vector<TimeWind> winds()
{
    const double P = 3.0, w2 = kTwoPi / P;
    return {
        {"constant (2, -1)", [](double) -> Vec2 { return Vec2(2.0, -1.0); }, [](double t) -> Vec2 { return Vec2(2.0 * t, -t); }},
        {"ramp (0.8 t, 0.3)", [](double t) -> Vec2 { return Vec2(0.8 * t, 0.3); }, [](double t) -> Vec2 { return Vec2(0.4 * t * t, 0.3 * t); }},
        {"tide 5 sin(2πt/3) along x",
         [w2](double t) -> Vec2 { return Vec2(5.0 * std::sin(w2 * t), 0.0); },
         [w2](double t) -> Vec2 { return Vec2(-5.0 * std::cos(w2 * t) / w2, 0.0); }},
        {"tide faster than V, (1, 0) + 6 sin(2πt/3 + 1) (0.6, 0.8)",
         [w2](double t) -> Vec2 { return Vec2(1.0, 0.0) + 6.0 * std::sin(w2 * t + 1.0) * Vec2(0.6, 0.8); },
         [w2](double t) -> Vec2 { return Vec2(t, 0.0) - 6.0 * std::cos(w2 * t + 1.0) / w2 * Vec2(0.6, 0.8); }},
    };
}

/// x(T) from A under the constant heading β, by 4000 RK4 steps of x' = V e_β + w(t0 + t).
Vec2 fly(const Vec2& a, double V, double beta, const std::function<Vec2(double)>& w, double t0, double T)
{
    const int n = 4000;
    const double h = T / n;
    const Vec2 air = V * Vec2(std::cos(beta), std::sin(beta));
    Vec2 x = a;
    for (int k = 0; k < n; ++k) {
        const double t = t0 + k * h;
        const Vec2 k1 = air + w(t), k2 = air + w(t + 0.5 * h), k4 = air + w(t + h);
        x += h / 6.0 * (k1 + 4.0 * k2 + k4); // RK4 with k2 = k3: the right-hand side does not depend on x
    }
    return x;
}

} // namespace

TEST_CASE("Uniform in space: the closed-form time and heading fly from A to B", "[core][closed-form][time]")
{
    const double V = 4.0;
    const std::vector<Vec2> targets{{3.0, 1.0}, {-2.0, 0.5}, {0.0, -4.0}};
    const Vec2 a(0.5, 0.5);
    int reached = 0;
    for (const TimeWind& tw : winds())
        for (const double t0 : {0.0, 1.3, -4.0})
            for (const Vec2& b : targets) {
                INFO(tw.name << ", depart " << t0 << ", B = (" << b.x() << ", " << b.y() << ")");
                const double T = uniformInSpaceTime(a, b, V, t0, tw.drift, 30.0, 4000);
                if (!std::isfinite(T))
                    continue; // B cannot be reached within 30 h in this wind: checked below
                ++reached;
                const Vec2 d = b - a - (tw.drift(t0 + T) - tw.drift(t0));
                CHECK_THAT(d.norm(), WithinRel(V * T, 1e-12));
                const double beta = std::atan2(d.y(), d.x());
                const Vec2 end = fly(a, V, beta, tw.wind, t0, T);
                CHECK((end - b).norm() <= 1e-9 * (1.0 + b.norm()));
                // No earlier time reaches B: at every T' < T the disc of radius V T' round the
                // drifted start A + W(t0 + T') − W(t0) leaves B outside.
                for (int k = 1; k < 2000; ++k) {
                    const double early = T * k / 2000.0;
                    const Vec2 centre = a + tw.drift(t0 + early) - tw.drift(t0);
                    CHECK((b - centre).norm() > V * early);
                }
            }
    CHECK(reached >= 30);
}

TEST_CASE("Uniform in space: a constant wind gives the uniform closed form's time", "[core][closed-form][time]")
{
    for (const Vec2& w : {Vec2(2.0, -1.0), Vec2(-3.0, 3.5), Vec2(5.0, 0.0)}) {
        const Vec2 a(1.0, 1.0), b(-2.0, 4.0);
        const double expected = uniformWindTime(a, b, 4.0, w);
        const double T = uniformInSpaceTime(a, b, 4.0, 2.0, [w](double t) -> Vec2 { return Vec2(w * t); }, 50.0, 1000);
        if (std::isfinite(expected))
            CHECK_THAT(T, WithinRel(expected, 1e-12));
        else
            CHECK(std::isnan(T));
    }
}

TEST_CASE("Uniform in space: the tidal preset through solve(), departing at t0", "[core][closed-form][time][tidal]")
{
    const double V = 3.0;
    Scenario sc;
    sc.start = {0.0, 0.0};
    sc.target = {4.0, 2.0};
    sc.airspeed = V;
    sc.field = makeField("tidal", {{"u0", 0.5}, {"au", 4.0}, {"av", 1.0}, {"period", 2.0}, {"phase", 0.3}}, V);
    REQUIRE_FALSE(sc.field->stationary());
    const auto& tide = dynamic_cast<const TidalField&>(*sc.field);
    CHECK(closedFormFor(*sc.field, sc.target) == ClosedForm::UniformInSpace);
    for (const double t0 : {0.0, 0.5, 7.25}) {
        sc.depart = t0;
        INFO("depart " << t0);
        const Solution s = solve(sc);
        REQUIRE(s);
        CHECK(s.method == SolveMethod::ClosedForm);
        CHECK(s.check.certified);
        const Vec2 end = fly(sc.start, V, s.headingAtStart, [&](double t) -> Vec2 { return tide.velocity(Vec2::Zero(), t); }, t0, s.travelTime);
        CHECK((end - sc.target).norm() <= 1e-9);
        // The returned path is the straight flight relative to the drifting air, ending at B.
        REQUIRE(s.best()->path.size() >= 2);
        CHECK((s.best()->path.back().position() - sc.target).norm() <= 1e-12);
        const PathSample& mid = s.best()->path[s.best()->path.size() / 2];
        const Vec2 there = fly(sc.start, V, s.headingAtStart, [&](double t) -> Vec2 { return tide.velocity(Vec2::Zero(), t); }, t0, mid.t);
        CHECK((mid.position() - there).norm() <= 1e-9);
    }
    // The departure changes the answer: the tide turns in 1 h.
    sc.depart = 0.0;
    const double T0 = solve(sc).travelTime;
    sc.depart = 1.0;
    const double T1 = solve(sc).travelTime;
    CHECK(std::abs(T1 - T0) > 1e-3);
}
