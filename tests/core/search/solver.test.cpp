// The dispatcher and the analytic oracles: calm and uniform wind (times found here by bracketing
// |B − A − w·T| = V·T, not by the quadratic the library solves), solid-body rotation (a straight line
// in the co-rotating frame), and a brute-force sweep of extremals that must never beat the solver in
// the jet and the vortex. Bad input, cancellation and the method choice.
#include "zermelo/search/solver.hpp"
#include "zermelo/fields/wind_field.hpp"

#include "numerics/task_pool.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

using namespace zermelo;
using namespace zermelo::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kQNaN = std::numeric_limits<double>::quiet_NaN();

Scenario scenario(WindFieldPtr field, const Vec2& a, const Vec2& b, double V = 10.0)
{
    Scenario s;
    s.start = a;
    s.target = b;
    s.airspeed = V;
    s.field = std::move(field);
    return s;
}

/// Root of a continuous g on [lo, hi] with g(lo), g(hi) of opposite signs, by plain bisection.
double bisect(const std::function<double(double)>& g, double lo, double hi)
{
    double glo = g(lo);
    for (int i = 0; i < 200 && hi - lo > 1e-16 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        const double gm = g(mid);
        if ((gm > 0.0) == (glo > 0.0)) {
            lo = mid;
            glo = gm;
        } else {
            hi = mid;
        }
    }
    return 0.5 * (lo + hi);
}

/// Every T > 0 with |D − w T| = V T, by bracketing g(T) = |D − w T| − V T (convex, g(0) = |D| > 0).
std::vector<double> uniformTimesByBracketing(const Vec2& D, const Vec2& w, double V)
{
    const auto g = [&](double T) { return (D - w * T).norm() - V * T; };
    const double wn = w.norm();
    if (wn < V) // one root, bracketed by |D|/(V − |w|) where g ≤ |D| + |w|T − VT = 0
        return {bisect(g, 0.0, D.norm() / (V - wn))};
    // g is convex: its minimum by golden section over a range where g is surely growing again.
    double a = 0.0, b = 4.0 * D.norm() / std::max(wn - V, 1e-9 * V) + 4.0 * D.norm() / V;
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int i = 0; i < 300; ++i) {
        const double c = b - phi * (b - a), d = a + phi * (b - a);
        if (g(c) < g(d))
            b = d;
        else
            a = c;
    }
    const double tMin = 0.5 * (a + b);
    if (g(tMin) >= 0.0)
        return {};
    double hi = 2.0 * tMin + 1.0;
    while (g(hi) < 0.0)
        hi *= 2.0;
    return {bisect(g, 0.0, tMin), bisect(g, tMin, hi)};
}

// --- An independent reference integrator: fixed-step RK4 of (x, y, β) --------------------------

using State = std::array<double, 3>;

State extremalRhs(const WindField& f, double V, const State& s)
{
    const Vec2 p(s[0], s[1]);
    const Vec2 w = f.velocity(p, kStationaryTime);
    const Mat2 J = f.jacobian(p, kStationaryTime);
    const double sn = std::sin(s[2]), cs = std::cos(s[2]);
    return {V * cs + w.x(), V * sn + w.y(), J(1, 0) * sn * sn + (J(0, 0) - J(1, 1)) * sn * cs - J(0, 1) * cs * cs};
}

State rk4(const std::function<State(const State&)>& f, const State& y, double dt)
{
    const auto add = [](const State& a, double s, const State& b) {
        return State{a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]};
    };
    const State k1 = f(y), k2 = f(add(y, 0.5 * dt, k1)), k3 = f(add(y, 0.5 * dt, k2)), k4 = f(add(y, dt, k3));
    State r{};
    for (int i = 0; i < 3; ++i)
        r[static_cast<std::size_t>(i)] = y[static_cast<std::size_t>(i)]
            + dt / 6.0 * (k1[static_cast<std::size_t>(i)] + 2.0 * k2[static_cast<std::size_t>(i)]
                          + 2.0 * k3[static_cast<std::size_t>(i)] + k4[static_cast<std::size_t>(i)]);
    return r;
}

struct Closest {
    double distance = kInf;
    double time = kInf;
};

/// Closest approach to B of a path x(t), sampled by `step`, over [0, tCap]; between samples the
/// path is taken as the chord (exact to O(ds²·curvature)).
template <class Step>
Closest closestApproach(Step step, State s, const Vec2& B, double dt, double tCap)
{
    Closest best;
    const int n = static_cast<int>(std::ceil(tCap / dt));
    for (int k = 0; k < n; ++k) {
        const State next = step(s, dt);
        const Vec2 p(s[0], s[1]), q(next[0], next[1]);
        const Vec2 d = q - p;
        const double u = d.squaredNorm() > 0.0 ? std::clamp((B - p).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
        const double dist = (p + u * d - B).norm();
        if (dist < best.distance) {
            best.distance = dist;
            best.time = (k + u) * dt;
        }
        s = next;
    }
    return best;
}

/// A feasible arrival time from a point within `dist` of B: fly the rest with a ground track
/// straight at B, whose ground speed is at least V − max|w| near B.
double dashBound(const WindField& f, double V, const Vec2& B, double dist)
{
    double wMax = 0.0;
    for (int i = 0; i < 64; ++i)
        for (const double r : {0.0, 0.5 * dist, dist}) {
            const double a = i * kTwoPi / 64.0;
            wMax = std::max(wMax, f.velocity(B + r * Vec2(std::cos(a), std::sin(a)), kStationaryTime).norm());
        }
    // Small margin for the wind's variation between the probes (dist is tiny).
    return dist / (V - 1.01 * wMax);
}

/// The best arrival time of the forward fan of extremals from A found by brute force: a dense
/// sweep of initial headings, then golden-section refinement of every local minimum of the miss.
/// Every value it returns is an upper bound of the optimal time (a feasible flight: an extremal to
/// within `distance` of B, then a dash).
double bruteForceUpperBound(const WindField& f, double V, const Vec2& A, const Vec2& B, double tCap)
{
    const auto rhs = [&](const State& s) { return extremalRhs(f, V, s); };
    const auto step = [&](const State& s, double dt) { return rk4(rhs, s, dt); };
    const double d0 = (B - A).norm();
    const auto miss = [&](double beta, double dt) { return closestApproach(step, {A.x(), A.y(), beta}, B, dt, tCap); };
    constexpr int kSweep = 360;
    const double dtCoarse = tCap / 1500.0, dtFine = tCap / 12000.0;
    std::vector<double> d(kSweep);
    for (int i = 0; i < kSweep; ++i)
        d[static_cast<std::size_t>(i)] = miss(i * kTwoPi / kSweep, dtCoarse).distance;
    double best = kInf;
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int i = 0; i < kSweep; ++i) {
        const double here = d[static_cast<std::size_t>(i)];
        const double prev = d[static_cast<std::size_t>((i + kSweep - 1) % kSweep)];
        const double next = d[static_cast<std::size_t>((i + 1) % kSweep)];
        if (!(here <= prev && here <= next) || here > 0.3 * d0)
            continue;
        double a = (i - 1) * kTwoPi / kSweep, b = (i + 1) * kTwoPi / kSweep;
        for (int it = 0; it < 45; ++it) {
            const double c = b - phi * (b - a), e = a + phi * (b - a);
            if (miss(c, dtFine).distance < miss(e, dtFine).distance)
                b = e;
            else
                a = c;
        }
        const Closest cl = miss(0.5 * (a + b), dtFine);
        if (cl.distance < 1e-3 * d0)
            best = std::min(best, cl.time + dashBound(f, V, B, cl.distance));
    }
    return best;
}

/// Pursuit (always point at B), flown here with RK4 until within 1e-6·|A − B| of B; kInf when it
/// does not get there within tCap.
double pursuitUpperBound(const WindField& f, double V, const Vec2& A, const Vec2& B, double tCap)
{
    const double d0 = (B - A).norm();
    const auto rhs = [&](const State& s) {
        const Vec2 p(s[0], s[1]);
        const Vec2 to = (B - p).normalized();
        const Vec2 w = f.velocity(p, kStationaryTime);
        return State{V * to.x() + w.x(), V * to.y() + w.y(), 0.0};
    };
    State s{A.x(), A.y(), 0.0};
    double t = 0.0;
    while (t < tCap) {
        const double r = (Vec2(s[0], s[1]) - B).norm();
        if (r < 1e-6 * d0)
            return t + dashBound(f, V, B, r);
        // Steps shrink near B so the pursuit does not overshoot.
        const double dt = std::min(tCap / 4000.0, 0.1 * r / (V + f.velocity({s[0], s[1]}, kStationaryTime).norm()));
        s = rk4(rhs, s, dt);
        t += dt;
    }
    return kInf;
}

} // namespace

TEST_CASE("Solver: calm air flies the straight line", "[core][solver][calm]")
{
    const double V = GENERATE(1.0, 10.0, 300.0);
    // (−1, 0) → (0, 0) puts a scan heading (β = 0) exactly on the answer.
    const Vec2 a = GENERATE(Vec2(1.0, 1.0), Vec2(-3.0, 0.5), Vec2(0.0, -2.0), Vec2(-1.0, 0.0), Vec2(1e5, -2e5));
    const Vec2 b = GENERATE(Vec2(0.0, 0.0), Vec2(2.0, -1.0));
    const Scenario s = scenario(makeField("calm", {}, V), a, b, V);
    const Solution sol = solve(s);
    REQUIRE(sol);
    CHECK(sol.method == SolveMethod::ClosedForm);
    CHECK_THAT(sol.travelTime, WithinRel((b - a).norm() / V, 1e-14));
    const double dir = std::atan2(b.y() - a.y(), b.x() - a.x());
    CHECK_THAT(angleDiff(sol.headingAtStart, dir), WithinAbs(0.0, 1e-14));
    CHECK_THAT(angleDiff(sol.headingAtTarget, dir), WithinAbs(0.0, 1e-14));
    REQUIRE(sol.candidates.size() == 1);
    const auto& path = sol.best()->path;
    REQUIRE(path.size() >= 2);
    CHECK((path.back().position() - b).norm() <= 1e-12 * (1.0 + b.norm()));
    for (const PathSample& p : path) {
        // On the segment AB at distance V·t from A.
        CHECK_THAT((p.position() - a).norm(), WithinAbs(V * p.t, 1e-9 * (a - b).norm()));
        const Vec2 u = (b - a).normalized();
        CHECK_THAT(std::abs((p.position() - a).x() * u.y() - (p.position() - a).y() * u.x()),
                   WithinAbs(0.0, 1e-9 * (a - b).norm()));
    }
    if (a.norm() < 100.0) {
        const Solution shot = solveShooting(s);
        REQUIRE(shot);
        CHECK_THAT(shot.travelTime, WithinRel(sol.travelTime, 1e-9));
        CHECK_THAT(angleDiff(shot.headingAtStart, dir), WithinAbs(0.0, 1e-7));
    }
}

TEST_CASE("Solver: uniform wind against the bracketed analytic time", "[core][solver][uniform]")
{
    const double V = 10.0;
    SECTION("wind slower than V: one extremal, and shooting agrees")
    {
        const Vec2 w = GENERATE(Vec2(3.0, 0.0), Vec2(-5.0, 6.0), Vec2(0.0, -9.5), Vec2(0.1, 0.2));
        const Vec2 a = GENERATE(Vec2(1.0, 1.0), Vec2(-2.0, 0.3), Vec2(0.5, -1.5));
        const Vec2 b(0.2, -0.1);
        INFO("w = (" << w.x() << ", " << w.y() << "), A = (" << a.x() << ", " << a.y() << ")");
        const Scenario s = scenario(makeField("uniform", {{"u0", w.x()}, {"v0", w.y()}}, V), a, b, V);
        const auto roots = uniformTimesByBracketing(b - a, w, V);
        REQUIRE(roots.size() == 1);
        const Solution sol = solve(s);
        REQUIRE(sol);
        CHECK(sol.method == SolveMethod::ClosedForm);
        REQUIRE(sol.candidates.size() == 1);
        CHECK_THAT(sol.travelTime, WithinRel(roots[0], 1e-12));
        // The air velocity V·e_β = (B − A)/T − w has length V and the heading's direction.
        const Vec2 air = (b - a) / sol.travelTime - w;
        CHECK_THAT(air.norm(), WithinRel(V, 1e-10));
        CHECK_THAT(angleDiff(sol.headingAtStart, std::atan2(air.y(), air.x())), WithinAbs(0.0, 1e-10));
        CHECK(sol.headingAtStart == sol.headingAtTarget);
        CHECK_THAT((sol.best()->path.back().position() - b).norm(), WithinAbs(0.0, 1e-12));
        // Library helper, compared with the bracketed root.
        CHECK_THAT(uniformWindTime(a, b, V, w), WithinRel(roots[0], 1e-12));

        // A head wind near V makes the flight far longer than the automatic time bound expects.
        SolverOptions o;
        o.maxTime = 2.0 * roots[0];
        const Solution shot = solveShooting(s, o);
        INFO(shot.message);
        REQUIRE(shot);
        CHECK_THAT(shot.travelTime, WithinRel(roots[0], 1e-9));
        CHECK_THAT(angleDiff(shot.headingAtStart, sol.headingAtStart), WithinAbs(0.0, 1e-7));
        checkExtremalPath(*s.field, V, *shot.best(), a, b);
    }
    SECTION("wind faster than V, A downwind of B: unreachable")
    {
        const Vec2 w(15.0, 0.0);
        const Vec2 a = GENERATE(Vec2(5.0, 0.0), Vec2(2.0, 1.0), Vec2(0.0, 3.0), Vec2(-0.1, 4.0));
        INFO("A = (" << a.x() << ", " << a.y() << ")");
        REQUIRE(uniformTimesByBracketing(-a, w, V).empty());
        const Scenario s = scenario(makeField("uniform", {{"u0", w.x()}, {"v0", w.y()}}, V), a, {0.0, 0.0}, V);
        const Solution sol = solve(s);
        CHECK(sol.status == SolveStatus::Unreachable);
        CHECK_FALSE(static_cast<bool>(sol));
        CHECK_FALSE(sol.message.empty());
        CHECK(sol.candidates.empty());
        CHECK(std::isnan(sol.travelTime));
        CHECK(std::isnan(sol.headingAtStart));
        CHECK(std::isnan(uniformWindTime(a, {0.0, 0.0}, V, w)));
        const Solution shot = solveShooting(s);
        CHECK(shot.status == SolveStatus::NotFound);
        CHECK_FALSE(shot.message.empty());
        CHECK(shot.candidates.empty());
        CHECK(std::isnan(shot.travelTime));
    }
    SECTION("wind faster than V, A upwind of B inside the cone: both roots")
    {
        const Vec2 w = GENERATE(Vec2(15.0, 0.0), Vec2(-9.0, 12.0));
        const double along = GENERATE(1.0, 3.0);
        const double across = GENERATE(0.0, 0.3, -0.6);
        const Vec2 u = w.normalized(), n(-u.y(), u.x());
        const Vec2 a = -along * u + across * n; // B = 0 lies downwind of A
        INFO("w = (" << w.x() << ", " << w.y() << "), A = (" << a.x() << ", " << a.y() << ")");
        const auto roots = uniformTimesByBracketing(-a, w, V);
        REQUIRE(roots.size() == 2);
        const Scenario s = scenario(makeField("uniform", {{"u0", w.x()}, {"v0", w.y()}}, V), a, {0.0, 0.0}, V);
        const Solution sol = solve(s);
        REQUIRE(sol);
        REQUIRE(sol.candidates.size() == 2);
        CHECK_THAT(sol.candidates[0].time, WithinRel(roots[0], 1e-11));
        CHECK_THAT(sol.candidates[1].time, WithinRel(roots[1], 1e-11));
        CHECK(sol.travelTime == sol.candidates[0].time);
        for (const Extremal& e : sol.candidates) {
            const Vec2 air = -a / e.time - w;
            CHECK_THAT(air.norm(), WithinRel(V, 1e-10));
            CHECK_THAT(angleDiff(e.headingStart, std::atan2(air.y(), air.x())), WithinAbs(0.0, 1e-10));
            CHECK_THAT(e.path.back().position().norm(), WithinAbs(0.0, 1e-12));
        }
        // The fastest is what shooting finds too (the second root flies against the wind with
        // V + w·e_β < 0 when across = 0: a maximiser of H, which shooting rightly rejects).
        const Solution shot = solveShooting(s);
        REQUIRE(shot);
        CHECK_THAT(shot.travelTime, WithinRel(roots[0], 1e-9));
        for (const Extremal& e : shot.candidates) {
            bool matched = false;
            for (const double r : roots)
                matched = matched || std::abs(e.time - r) <= 1e-8 * r;
            CHECK(matched);
        }
    }
}

TEST_CASE("Solver: solid-body rotation against the co-rotating-frame oracle", "[core][solver][rotation]")
{
    // In the frame turning with the wind the air is still: the airship flies a straight line at V
    // while the target turns about the centre c at −ω. So T is the first root of
    //   |c + R(−ω T)(B − c) − A| = V T
    // and β_A points at the target's position at that time (the frames agree at t = 0).
    const double V = 10.0;
    struct Case {
        double omega;
        Vec2 c, a, b;
    };
    const auto cases = std::vector<Case>{
        {1.0, {0.0, 0.0}, {1.0, 0.5}, {0.0, 0.0}},   // B at the centre: T = |A − c|/V
        {1.0, {0.0, 0.0}, {1.0, 0.5}, {-0.5, 0.3}},
        {3.0, {0.2, -0.1}, {-1.2, 0.4}, {0.8, 0.9}},
        {-2.0, {0.3, 0.2}, {1.5, -0.5}, {-0.4, -0.6}},
        {6.0, {0.0, 0.0}, {0.0, 1.2}, {1.0, 0.0}},
    };
    const auto& k = cases[static_cast<std::size_t>(GENERATE(range(0, 5)))];
    INFO("omega = " << k.omega << ", A = (" << k.a.x() << ", " << k.a.y() << "), B = (" << k.b.x() << ", " << k.b.y() << ")");
    const auto targetAt = [&](double T) {
        const double c = std::cos(-k.omega * T), s = std::sin(-k.omega * T);
        const Vec2 r = k.b - k.c;
        return Vec2(k.c + Vec2(c * r.x() - s * r.y(), s * r.x() + c * r.y()));
    };
    const auto g = [&](double T) { return (targetAt(T) - k.a).norm() - V * T; };
    double lo = 0.0, dT = 1e-4 * (k.b - k.a).norm() / V;
    while (g(lo + dT) > 0.0)
        lo += dT;
    const double T = bisect(g, lo, lo + dT);
    const Vec2 aim = targetAt(T) - k.a;

    const Scenario s = scenario(makeField("rotation", {{"omega", k.omega}, {"cx", k.c.x()}, {"cy", k.c.y()}}, V), k.a, k.b, V);
    const Solution sol = solve(s);
    INFO(sol.message);
    REQUIRE(sol);
    CHECK(sol.method == SolveMethod::Shooting);
    CHECK_THAT(sol.travelTime, WithinRel(T, 1e-9));
    CHECK_THAT(angleDiff(sol.headingAtStart, std::atan2(aim.y(), aim.x())), WithinAbs(0.0, 1e-7));
    // The heading turns with the frame: β(t) = β_A + ω t.
    CHECK_THAT(angleDiff(sol.headingAtTarget, sol.headingAtStart + k.omega * T), WithinAbs(0.0, 1e-7));
    checkExtremalPath(*s.field, V, *sol.best(), k.a, k.b);
    for (const PathSample& p : sol.best()->path)
        CHECK_THAT(angleDiff(p.beta, sol.headingAtStart + k.omega * p.t), WithinAbs(0.0, 1e-7));
    if (k.b == k.c)
        CHECK_THAT(sol.travelTime, WithinRel((k.a - k.c).norm() / V, 1e-9));
}

TEST_CASE("Solver: jet and vortex by shooting are never beaten by brute force", "[core][solver][brute-force]")
{
    const double V = 10.0;
    struct Case {
        const char* field;
        ParameterMap params;
        Vec2 a, b;
        double windMax; ///< a global bound of |w|
    };
    const double vortexMax = 20.0 * 1.0 * std::exp(-0.5) / std::sqrt(2.0);
    const auto cases = std::vector<Case>{
        {"jet", {}, {-1.0, 0.6}, {0.0, 0.0}, 8.0},
        {"jet", {}, {1.5, -0.4}, {0.2, 0.3}, 8.0},
        {"jet", {}, {0.0, 1.2}, {0.0, 0.0}, 8.0},
        {"jet", {{"U", 14.0}, {"L", 0.5}}, {-0.3, 0.9}, {0.4, -0.2}, 14.0},
        {"vortex", {}, {1.0, 1.0}, {0.0, 0.0}, vortexMax},
        {"vortex", {}, {-0.5, 1.5}, {1.2, -0.3}, vortexMax},
        {"vortex", {}, {1.5, 0.5}, {-0.5, 0.5}, vortexMax},
    };
    const auto& k = cases[static_cast<std::size_t>(GENERATE(range(0, 7)))];
    INFO(k.field << ": A = (" << k.a.x() << ", " << k.a.y() << "), B = (" << k.b.x() << ", " << k.b.y() << ")");
    const auto field = makeField(k.field, k.params, V);
    const Scenario s = scenario(field, k.a, k.b, V);
    const Solution sol = solve(s);
    INFO(sol.message);
    REQUIRE(sol);
    CHECK(sol.method == SolveMethod::Shooting);
    const double d0 = (k.b - k.a).norm();
    for (std::size_t i = 0; i < sol.candidates.size(); ++i) {
        if (i > 0)
            CHECK(sol.candidates[i].time >= sol.candidates[i - 1].time);
        checkExtremalPath(*field, V, sol.candidates[i], k.a, k.b);
    }
    const double T = sol.travelTime;
    // Lower bounds: the ground speed never exceeds V + max|w|; in the jet v = 0, so |dy/dt| ≤ V.
    CHECK(T >= d0 / (V + k.windMax));
    if (std::string(k.field) == "jet")
        CHECK(T >= std::abs(k.b.y() - k.a.y()) / V);
    // Upper bounds: flights found independently are never faster (up to the bound's own error).
    const double brute = bruteForceUpperBound(*field, V, k.a, k.b, 1.5 * T);
    INFO("solver T = " << T << ", brute force " << brute);
    CHECK(std::isfinite(brute)); // the sweep finds the optimum's neighbourhood itself
    CHECK(T <= brute * (1.0 + 1e-5));
    CHECK_THAT(brute, WithinRel(T, 1e-4)); // and nothing else faster: it finds the same optimum
    const double pursuit = pursuitUpperBound(*field, V, k.a, k.b, 20.0 * T);
    INFO("pursuit " << pursuit);
    CHECK(T <= pursuit * (1.0 + 1e-9));
}

TEST_CASE("Solver: the method chosen", "[core][solver][dispatch]")
{
    const double V = 10.0;
    struct Case {
        const char* field;
        Vec2 b;
        SolveMethod expected;
    };
    const auto cases = std::vector<Case>{
        {"calm", {0.0, 0.0}, SolveMethod::ClosedForm},
        {"uniform", {0.5, 0.5}, SolveMethod::ClosedForm},
        {"linear-shear", {0.0, 0.0}, SolveMethod::ClosedForm},
        {"linear-shear", {-0.7, 0.0}, SolveMethod::ClosedForm},
        {"linear-shear", {0.0, 0.3}, SolveMethod::Shooting},
        {"rotation", {0.0, 0.0}, SolveMethod::Shooting},
        {"vortex", {0.0, 0.0}, SolveMethod::Shooting},
        {"jet", {0.0, 0.0}, SolveMethod::Shooting},
    };
    for (const auto& c : cases) {
        INFO(c.field << " with B = (" << c.b.x() << ", " << c.b.y() << ")");
        const Scenario s = scenario(makeField(c.field, {}, V), {1.0, 0.7}, c.b, V);
        const Solution sol = solve(s);
        REQUIRE(sol);
        CHECK(sol.method == c.expected);
        CHECK(std::string(methodName(sol.method)) == (c.expected == SolveMethod::ClosedForm ? "closed-form" : "shooting"));
        // Forcing shooting gives the same optimum.
        SolverOptions forced;
        forced.method = MethodChoice::Shooting;
        const Solution shot = solve(s, forced);
        REQUIRE(shot);
        CHECK(shot.method == SolveMethod::Shooting);
        CHECK_THAT(shot.travelTime, WithinRel(sol.travelTime, 1e-9));
        // Forcing the closed form works exactly where one exists.
        SolverOptions closed;
        closed.method = MethodChoice::ClosedForm;
        const Solution cf = solve(s, closed);
        if (c.expected == SolveMethod::ClosedForm) {
            REQUIRE(cf);
            CHECK_THAT(cf.travelTime, WithinRel(sol.travelTime, 1e-15));
        } else {
            CHECK(cf.status == SolveStatus::InvalidInput);
            CHECK_FALSE(cf.message.empty());
        }
    }
    CHECK(std::string(statusName(SolveStatus::Converged)) == "ok");
    CHECK(std::string(statusName(SolveStatus::Unreachable)) == "unreachable");
    CHECK(std::string(statusName(SolveStatus::NotFound)) == "not-found");
    CHECK(std::string(statusName(SolveStatus::IntegrationFailed)) == "integration-failed");
    CHECK(std::string(statusName(SolveStatus::InvalidInput)) == "invalid-input");
    CHECK(std::string(statusName(SolveStatus::Cancelled)) == "cancelled");
}

TEST_CASE("Solver: bad input gives InvalidInput with a message, before any work", "[core][solver][invalid]")
{
    struct Bad {
        const char* what;
        Scenario s;
    };
    const auto calm = makeField("calm", {}, 10.0);
    const auto jet = makeField("jet", {}, 10.0);
    const auto shear = makeField("linear-shear", {}, 10.0);
    std::vector<Bad> bad;
    for (const auto& f : {calm, jet, shear}) {
        bad.push_back({"V = 0", scenario(f, {1.0, 1.0}, {0.0, 0.0}, 0.0)});
        bad.push_back({"V < 0", scenario(f, {1.0, 1.0}, {0.0, 0.0}, -10.0)});
        bad.push_back({"V NaN", scenario(f, {1.0, 1.0}, {0.0, 0.0}, kQNaN)});
        bad.push_back({"V inf", scenario(f, {1.0, 1.0}, {0.0, 0.0}, kInf)});
        bad.push_back({"A NaN", scenario(f, {kQNaN, 1.0}, {0.0, 0.0})});
        bad.push_back({"A inf", scenario(f, {1.0, -kInf}, {0.0, 0.0})});
        bad.push_back({"B NaN", scenario(f, {1.0, 1.0}, {0.0, kQNaN})});
        bad.push_back({"A = B", scenario(f, {1.0, 1.0}, {1.0, 1.0})});
        bad.push_back({"A = B = 0", scenario(f, {0.0, 0.0}, {0.0, 0.0})});
        bad.push_back({"huge A", scenario(f, {1e7, 0.0}, {0.0, 0.0})});
        bad.push_back({"huge B", scenario(f, {0.0, 1.0}, {0.0, -1e300})});
        bad.push_back({"no field", scenario(nullptr, {1.0, 1.0}, {0.0, 0.0})});
    }
    for (const auto& b : bad) {
        INFO(b.what << " in " << (b.s.field ? b.s.field->name() : std::string("(no field)")));
        for (const MethodChoice m : {MethodChoice::Automatic, MethodChoice::Shooting, MethodChoice::ClosedForm}) {
            SolverOptions o;
            o.method = m;
            const Solution sol = solve(b.s, o);
            CHECK(sol.status == SolveStatus::InvalidInput);
            CHECK_FALSE(sol.message.empty());
            CHECK(sol.candidates.empty());
            CHECK(std::isnan(sol.travelTime));
            CHECK(sol.check.rays == 0); // refused before any extremal was traced
            CHECK_FALSE(sol.check.gridRan);
        }
        CHECK(solveShooting(b.s).status == SolveStatus::InvalidInput);
        CHECK(solveShooting(b.s).check.rays == 0);
        CHECK(solveLinearShear(b.s).status == SolveStatus::InvalidInput);
        CHECK(solveUniformWind(b.s).status == SolveStatus::InvalidInput);
    }
    // Refused before the wind is evaluated anywhere but at A and B (validateScenario's check).
    std::atomic<bool> unused{false};
    const auto counted = std::make_shared<CountingField>(jet, &unused, -1);
    CHECK(solve(scenario(counted, {1.0, 1.0}, {0.0, 0.0}, -10.0)).status == SolveStatus::InvalidInput);
    CHECK(counted->evaluations() == 0); // the airspeed is refused first
    CHECK(solve(scenario(counted, {1.0, 1.0}, {1.0, 1.0})).status == SolveStatus::InvalidInput);
    CHECK(counted->evaluations() == 0);
}

TEST_CASE("Solver: cancellation", "[core][solver][cancel]")
{
    SECTION("a flag set beforehand cancels every method")
    {
        std::atomic<bool> cancel{true};
        SolverOptions o;
        o.cancel = &cancel;
        for (const char* name : {"calm", "uniform", "linear-shear", "rotation", "vortex", "jet"}) {
            INFO(name);
            const Solution sol = solve(scenario(makeField(name, {}, 10.0), {1.0, 0.7}, {0.0, 0.0}), o);
            CHECK(sol.status == SolveStatus::Cancelled);
            CHECK_FALSE(sol.message.empty());
            CHECK(sol.candidates.empty());
        }
    }
    SECTION("a flag raised during a long shooting solve stops it within the jobs in hand")
    {
        // The flag goes up at the 200,000th evaluation of the wind (a few hundred rays into the
        // first 100,000); past it each of the pool's threads finishes at most the ray it traces,
        // at most maxSteps steps of Dormand–Prince's six evaluations (and its first one).
        std::atomic<bool> cancel{false};
        SolverOptions o;
        o.cancel = &cancel;
        o.headingSamples = 100000; // seconds of work if it ran to the end
        constexpr std::int64_t kRaiseAt = 200000;
        const auto counted = std::make_shared<CountingField>(makeField("vortex", {}, 10.0), &cancel, kRaiseAt);
        const Solution sol = solveShooting(scenario(counted, {1.0, 1.0}, {0.0, 0.0}), o);
        CHECK(sol.status == SolveStatus::Cancelled);
        REQUIRE(cancel);
        const auto threads = static_cast<std::int64_t>(detail::TaskPool::ofThisThread(o.threads).threads());
        const std::int64_t perRay = 6 * static_cast<std::int64_t>(o.tolerances.maxSteps) + 1;
        INFO("evaluations after the flag: " << counted->evaluations() - kRaiseAt);
        CHECK(counted->evaluations() - kRaiseAt <= threads * perRay);
    }
}
