// The global optimum against methods that share nothing with the extremal search: the grid value
// function (Dijkstra over straight segments, an upper bound of the optimum) on random scenarios,
// and every returned heading flown again by a fixed-step Runge–Kutta integration of the β form of
// Zermelo's equation written out here.
#include "zermelo/fields/expression_field.hpp"
#include "zermelo/value/grid_solver.hpp"
#include "zermelo/search/solver.hpp"
#include "zermelo/fields/wind_field.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

using namespace zermelo;

namespace {

/// The end of the extremal from A with heading beta0 after time T: classical RK4 on (x, y, β)
/// with dβ/dt = v_x sin²β + (u_x − v_y) sin β cos β − u_y cos²β, the step halved until two
/// results agree to 1e-10 of the flight's length (or 2^20 steps).
Vec2 flyIndependently(const WindField& field, double V, const Vec2& A, double beta0, double T, double scale)
{
    using S = std::array<double, 3>;
    const auto f = [&](const S& s) {
        const Vec2 p(s[0], s[1]);
        const Vec2 w = field.velocity(p, kStationaryTime);
        const Mat2 j = field.jacobian(p, kStationaryTime);
        const double c = std::cos(s[2]), sn = std::sin(s[2]);
        return S{V * c + w.x(), V * sn + w.y(), j(1, 0) * sn * sn + (j(0, 0) - j(1, 1)) * sn * c - j(0, 1) * c * c};
    };
    const auto run = [&](int n) {
        S s{A.x(), A.y(), beta0};
        const double h = T / n;
        for (int i = 0; i < n; ++i) {
            const S k1 = f(s);
            S t;
            for (int m = 0; m < 3; ++m)
                t[m] = s[m] + 0.5 * h * k1[m];
            const S k2 = f(t);
            for (int m = 0; m < 3; ++m)
                t[m] = s[m] + 0.5 * h * k2[m];
            const S k3 = f(t);
            for (int m = 0; m < 3; ++m)
                t[m] = s[m] + h * k3[m];
            const S k4 = f(t);
            for (int m = 0; m < 3; ++m)
                s[m] += h / 6.0 * (k1[m] + 2.0 * k2[m] + 2.0 * k3[m] + k4[m]);
        }
        return Vec2(s[0], s[1]);
    };
    int n = 512;
    Vec2 previous = run(n);
    for (n *= 2; n <= (1 << 20); n *= 2) {
        const Vec2 next = run(n);
        if ((next - previous).norm() <= 1e-10 * scale)
            return next;
        previous = next;
    }
    return previous;
}

struct Case {
    std::string label;
    Scenario scenario;
};

/// The random scenarios: jets with U up to 2V, vortices of both signs, rotations both ways, typed
/// fields, starts near (0.2 km) and far (5 km) from B, B not always at the origin.
std::vector<Case> randomCases(int count, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    std::vector<Case> out;
    for (int i = 0; i < count; ++i) {
        Case c;
        Scenario& s = c.scenario;
        s.airspeed = uniform(5.0, 15.0);
        const double V = s.airspeed;
        const int kind = i % 5;
        char label[256];
        if (kind == 0 || kind == 1) {
            const double U = uniform(0.1, 2.0) * V * (uniform(0, 1) < 0.5 ? -1.0 : 1.0), L = uniform(0.5, 3.0);
            s.field = makeField("jet", {{"U", U}, {"L", L}}, V);
            std::snprintf(label, sizeof label, "jet U=%.4g L=%.4g", U, L);
        } else if (kind == 2) {
            const double k = uniform(-30.0, 30.0), r0 = uniform(0.4, 2.0);
            const double cx = uniform(-1.5, 1.5), cy = uniform(-1.5, 1.5);
            s.field = makeField("vortex", {{"k", k}, {"r0", r0}, {"cx", cx}, {"cy", cy}}, V);
            std::snprintf(label, sizeof label, "vortex k=%.4g r0=%.4g c=(%.3g,%.3g)", k, r0, cx, cy);
        } else if (kind == 3) {
            const double omega = uniform(-6.0, 6.0), cx = uniform(-1.0, 1.0), cy = uniform(-1.0, 1.0);
            s.field = makeField("rotation", {{"omega", omega}, {"cx", cx}, {"cy", cy}}, V);
            std::snprintf(label, sizeof label, "rotation omega=%.4g c=(%.3g,%.3g)", omega, cx, cy);
        } else {
            const double a = uniform(0.2, 1.2) * V, b = uniform(0.5, 3.0), p = uniform(0.0, 6.3);
            const double d = uniform(0.0, 0.8) * V, e = uniform(0.5, 3.0), q = uniform(0.0, 6.3);
            const std::string u = std::to_string(a) + "*sin(" + std::to_string(b) + "*y+" + std::to_string(p) + ")";
            const std::string v = std::to_string(d) + "*cos(" + std::to_string(e) + "*x+" + std::to_string(q) + ")";
            s.field = makeExpressionField(u, v);
            std::snprintf(label, sizeof label, "expr u=%s v=%s", u.c_str(), v.c_str());
        }
        const double r = std::exp(uniform(std::log(0.2), std::log(5.0))), phi = uniform(0.0, kTwoPi);
        s.target = uniform(0, 1) < 0.3 ? Vec2(uniform(-1.0, 1.0), uniform(-1.0, 1.0)) : Vec2(0.0, 0.0);
        s.start = s.target + r * Vec2(std::cos(phi), std::sin(phi));
        char where[160];
        std::snprintf(where, sizeof where, ", V=%.4g, A=(%.4f,%.4f), B=(%.4f,%.4f)", V, s.start.x(), s.start.y(), s.target.x(),
                      s.target.y());
        c.label = std::string(label) + where;
        out.push_back(std::move(c));
    }
    return out;
}

/// The strong-wind set: the wind's largest speed between V and 2V, jets, vortices and typed
/// winds, starts near and far.
std::vector<Case> strongCases(int count, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const auto sign = [&] { return uniform(0, 1) < 0.5 ? -1.0 : 1.0; };
    std::vector<Case> out;
    for (int i = 0; i < count; ++i) {
        Case c;
        Scenario& s = c.scenario;
        s.airspeed = uniform(5.0, 15.0);
        const double V = s.airspeed, strength = uniform(1.0, 2.0); // the largest |w| / V
        char label[256];
        if (i % 3 == 0) {
            const double U = strength * V * sign(), L = uniform(0.5, 3.0);
            s.field = makeField("jet", {{"U", U}, {"L", L}}, V);
            std::snprintf(label, sizeof label, "jet U=%.4g L=%.4g", U, L);
        } else if (i % 3 == 1) {
            // |w| = |k| r exp(−r²/r0²) is largest at r = r0/√2: |k| r0 / √(2e).
            const double r0 = uniform(0.5, 2.0), k = sign() * strength * V * std::sqrt(2.0 * std::exp(1.0)) / r0;
            const double cx = uniform(-1.0, 1.0), cy = uniform(-1.0, 1.0);
            s.field = makeField("vortex", {{"k", k}, {"r0", r0}, {"cx", cx}, {"cy", cy}}, V);
            std::snprintf(label, sizeof label, "vortex k=%.4g r0=%.4g c=(%.3g,%.3g)", k, r0, cx, cy);
        } else {
            // |w| ≤ √(a² + d²) = strength·V
            const double share = uniform(0.2, 0.8);
            const double a = strength * V * std::sqrt(share), d = strength * V * std::sqrt(1.0 - share);
            const double b = uniform(0.5, 3.0), p = uniform(0.0, 6.3), e = uniform(0.5, 3.0), q = uniform(0.0, 6.3);
            const std::string u = std::to_string(a) + "*sin(" + std::to_string(b) + "*y+" + std::to_string(p) + ")";
            const std::string v = std::to_string(d) + "*cos(" + std::to_string(e) + "*x+" + std::to_string(q) + ")";
            s.field = makeExpressionField(u, v);
            std::snprintf(label, sizeof label, "expr u=%s v=%s", u.c_str(), v.c_str());
        }
        const double r = std::exp(uniform(std::log(0.2), std::log(5.0))), phi = uniform(0.0, kTwoPi);
        s.start = s.target + r * Vec2(std::cos(phi), std::sin(phi));
        char where[160];
        std::snprintf(where, sizeof where, ", V=%.4g, A=(%.4f,%.4f)", V, s.start.x(), s.start.y());
        c.label = std::string(label) + where;
        out.push_back(std::move(c));
    }
    return out;
}

/// The solver's answer and the grid's route, which takes in the optimal path's points.
struct Checked {
    Solution sol;
    GridRoute grid;
};

Checked solveAndCheck(const Scenario& s)
{
    Checked c;
    c.sol = solve(s);
    GridRouteOptions go;
    if (c.sol)
        for (const PathSample& p : c.sol.best()->path)
            go.include.push_back(p.position());
    c.grid = gridRoute(s, go);
    return c;
}

/// "Certified" is said only with a proof: the closed form, or the front complete up to the
/// optimum's time (the proven lower bound is then the time itself); the grid's agreement alone
/// never certifies. A lower
/// bound, where there is one, lies at or below the time.
void checkCertificateClaims(const Solution& sol)
{
    const GlobalCheck& c = sol.check;
    if (c.certified) {
        REQUIRE((c.method == CheckMethod::Front || c.method == CheckMethod::ClosedForm));
        if (c.method == CheckMethod::Front)
            CHECK(c.certifiedUpTo >= sol.travelTime);
        CHECK(c.lowerBound == sol.travelTime);
    } else {
        CHECK(c.method != CheckMethod::Front);
        CHECK(!(c.certifiedUpTo >= sol.travelTime));
    }
    if (std::isfinite(c.lowerBound))
        CHECK(c.lowerBound <= sol.travelTime);
    CHECK_FALSE(c.timedOut); // the work budget ends a search, never the clock
}

} // namespace

TEST_CASE("Global optimum: random scenarios against the grid value function", "[core][global][cross-check]")
{
    // Seeds fixed: the same 300 scenarios every run. The sanitizer build, many times slower, runs
    // the first ZERMELO_CROSS_CHECK_CASES of them (its .ci/run sets 40).
    const char* limit = std::getenv("ZERMELO_CROSS_CHECK_CASES");
    const int count = limit ? std::clamp(std::atoi(limit), 1, 300) : 300;
    const std::vector<Case> cases = randomCases(count, 20261216);
    int extremals = 0, certifiedByFront = 0, gridChecks = 0, unreachable = 0, certified = 0;
    double worstBelowGrid = 0.0; // (grid − solver)/grid, how far the grid's upper bound sits above
    for (const Case& c : cases) {
        INFO(c.label);
        const Scenario& s = c.scenario;
        const auto [sol, grid] = solveAndCheck(s);
        INFO("solver: " << statusName(sol.status) << " T = " << sol.travelTime << " " << sol.message);
        INFO("grid: " << (grid.found ? std::to_string(grid.time) : std::string("no way")) << " ± " << grid.resolution);
        // Not-found only where the grid finds no way either.
        if (grid.found)
            REQUIRE(sol);
        if (!sol) {
            ++unreachable;
            continue;
        }
        // The grid's time is that of a path one can fly: the optimum is never slower.
        CHECK(sol.travelTime <= grid.time * (1.0 + 1e-6));
        // And the grid is within its stated resolution of the optimum.
        CHECK(grid.time - sol.travelTime <= grid.resolution);
        worstBelowGrid = std::max(worstBelowGrid, (grid.time - sol.travelTime) / grid.time);
        // The optimum has no conjugate point before B (its classification, core/src/theory/classify.cpp).
        CHECK_FALSE(std::isfinite(sol.best()->conjugateTime));
        CHECK(sol.best()->kind != ExtremalClass::NotLocallyOptimal);
        checkCertificateClaims(sol);
        certifiedByFront += sol.check.method == CheckMethod::Front && sol.check.certified;
        gridChecks += sol.check.method == CheckMethod::Grid;
        certified += sol.check.certified;
        // Every extremal flown again from its heading at A lands on B.
        const double d0 = (s.target - s.start).norm();
        for (const Extremal& e : sol.candidates) {
            ++extremals;
            const Vec2 end = flyIndependently(*s.field, s.airspeed, s.start, e.headingStart, e.time, d0);
            INFO("extremal T = " << e.time << ", beta_A = " << e.headingStart);
            const double miss = (end - s.target).norm();
            if (miss > 1e-6 * d0) {
                // A long flight amplifies the rounding of β_A: allowed is 1e-8 rad of heading times
                // the flight's sensitivity |∂x(T)/∂β_A|, by differences of the same integration.
                const double eps = 1e-6;
                const Vec2 plus = flyIndependently(*s.field, s.airspeed, s.start, e.headingStart + eps, e.time, d0);
                const Vec2 minus = flyIndependently(*s.field, s.airspeed, s.start, e.headingStart - eps, e.time, d0);
                const double sensitivity = (plus - minus).norm() / (2.0 * eps);
                INFO("miss " << miss << " km, sensitivity " << sensitivity << " km/rad");
                CHECK(miss <= 1e-6 * d0 + 1e-8 * sensitivity);
            }
        }
    }
    // Certified by proof (the search is bounded by its work, so this holds on every machine and
    // under a sanitizer): at least 99 % of the cases with a path.
    CHECK(certified >= 0.99 * (count - unreachable));
    WARN("cross-check: " << cases.size() << " scenarios, " << extremals << " extremals, " << certifiedByFront
                         << " certified by the front, " << certified << " certified in all, " << gridChecks << " by the grid, " << unreachable
                         << " without a path; the grid at most " << 100.0 * worstBelowGrid << " % above");
}

TEST_CASE("Global optimum: the cases that broke version 0.1", "[core][global]")
{
    SECTION("jet: the fast extremal that flies west with the jet, and the slow one beside 180 degrees")
    {
        Scenario s;
        s.airspeed = 5.5;
        s.start = {0.742, -0.28};
        s.field = makeField("jet", {{"U", 8.76}, {"L", 1.04}}, s.airspeed);
        const Solution sol = solve(s);
        REQUIRE(sol);
        const GridRoute grid = gridRoute(s);
        REQUIRE(grid.found);
        CHECK(sol.travelTime <= grid.time * (1.0 + 1e-6));
        CHECK(sol.travelTime < 0.1); // 0.1.0 answered 0.4428 h
        CHECK(std::abs(std::remainder(sol.headingAtStart - kPi, kTwoPi)) < 0.05);
        bool slow = false;
        for (const Extremal& e : sol.candidates)
            slow = slow || (std::abs(e.time - 0.6657) < 2e-3 && std::abs(std::remainder(e.headingStart - kPi, kTwoPi)) < 0.05);
        CHECK(slow);
        CHECK(sol.check.certified);
    }
    SECTION("jet: due south, at rest in heading, the drift cancelling over one period")
    {
        // From (0, 3) with U = 12, L = 1.5, V = 10: β ≡ −π/2 is at rest (dβ/dt = −u_y cos²β = 0) and
        // x(T) = ∫ U sin(π(3 − V t)/L) dt over T = 3/V vanishes: B is reached in exactly 0.3 h.
        Scenario s;
        s.airspeed = 10.0;
        s.start = {0.0, 3.0};
        s.field = makeField("jet", {{"U", 12.0}, {"L", 1.5}}, s.airspeed);
        const Solution sol = solve(s);
        REQUIRE(sol);
        bool south = false;
        for (const Extremal& e : sol.candidates)
            south = south || (std::abs(e.time - 0.3) < 1e-9 && std::abs(e.headingStart - 1.5 * kPi) < 1e-9);
        CHECK(south);
        CHECK(sol.travelTime <= 0.3 + 1e-9);
    }
    SECTION("a typed wind that took 131 s answers within its work budget")
    {
        Scenario s;
        s.airspeed = 13.0;
        s.start = {1.13, 3.769};
        s.field = makeExpressionField("11.6*sin(2.87*y+0.57)", "14.33*sin(2.09*x+6.12)");
        const Solution sol = solve(s);
        INFO(sol.message);
        REQUIRE(sol);
        const GridRoute grid = gridRoute(s);
        REQUIRE(grid.found);
        CHECK(sol.travelTime <= grid.time * (1.0 + 1e-6));
        checkCertificateClaims(sol);
        // Work, not the clock: at most the budgets of the four searches a solve may run.
        const SearchBudget budget;
        CHECK(sol.check.steps > 0);
        CHECK(sol.check.steps <= 4 * (budget.steps + budget.stepsAfterOptimum));
        CHECK(sol.check.rays <= 4 * budget.rays);
    }
}

TEST_CASE("Global optimum: strong winds (up to 2V) are certified by proof", "[core][global][cross-check]")
{
    // The grid is the independent check of each answer; the certificate must be a proof. The
    // sanitizer build runs the first half of ZERMELO_CROSS_CHECK_CASES of the 100 (these take
    // longer than the random ones).
    const char* limit = std::getenv("ZERMELO_CROSS_CHECK_CASES");
    const int count = limit ? std::clamp(std::atoi(limit) / 2, 1, 100) : 100;
    int withPath = 0, certified = 0;
    for (const Case& c : strongCases(count, 20261223)) {
        INFO(c.label);
        const auto [sol, grid] = solveAndCheck(c.scenario);
        INFO("solver: " << statusName(sol.status) << " T = " << sol.travelTime << " " << sol.message);
        if (grid.found)
            REQUIRE(sol);
        if (!sol)
            continue;
        ++withPath;
        CHECK(sol.travelTime <= grid.time * (1.0 + 1e-6));
        checkCertificateClaims(sol);
        certified += sol.check.certified;
    }
    WARN("strong winds: " << count << " scenarios, " << withPath << " with a path, " << certified << " certified by proof");
    CHECK(certified >= 0.95 * withPath);
}

TEST_CASE("Global optimum: the same answer on any number of threads, bounded by work", "[core][global][threads]")
{
    // Cases whose answer a wall-clock limit once decided: the jet from (15, 3), whose paths are too
    // sensitive to refine (five runs traced between 2,819 and 3,163 rays), and a typed wind.
    std::vector<Scenario> cases(2);
    cases[0].airspeed = 10.0;
    cases[0].start = {15.0, 3.0};
    cases[0].field = makeField("jet", {{"U", 8.0}, {"L", 1.0}}, 10.0);
    cases[1].airspeed = 14.27;
    cases[1].start = {-0.496, 1.47};
    cases[1].field = makeExpressionField("16.76*sin(2.68*y+5.85)", "17.9*sin(0.72*x+2.76)");
    for (const Scenario& s : cases) {
        // A small budget, which both cases spend: the cut falls at the same work on every count.
        SolverOptions one;
        one.pathSamples = 0;
        one.budget.steps = 150000;
        one.budget.stepsAfterOptimum = 20000;
        SolverOptions two = one;
        one.threads = 1;
        two.threads = 2;
        const Solution a = solve(s, one), b = solve(s, two);
        INFO(a.message);
        CHECK(a.status == b.status);
        CHECK(a.message == b.message);
        CHECK(a.check.rays == b.check.rays);
        CHECK(a.check.steps == b.check.steps);
        CHECK(a.check.certified == b.check.certified);
        CHECK(a.check.certifiedUpTo == b.check.certifiedUpTo);
        CHECK_FALSE(a.check.timedOut);
        CHECK(a.check.searchCut);
        REQUIRE(a.candidates.size() == b.candidates.size());
        for (std::size_t i = 0; i < a.candidates.size(); ++i) {
            CHECK(a.candidates[i].time == b.candidates[i].time);
            CHECK(a.candidates[i].headingStart == b.candidates[i].headingStart);
        }
    }
}
