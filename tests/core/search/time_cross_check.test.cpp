// The shooting solver in winds that change with time against what it does not share: a linear
// shear whose strength pulses, u = −k(t)·y, whose extremals turn by tan β(t) = tan β_A + ∫k dt;
// and random winds that change with time (double gyres, drifting vortices, tides, typed winds
// with t, some faster than V) against the grid in time and against a landing integration written
// here (core/MATH.md § Winds that change with time, § The grid in time).
#include "zermelo/closed_form/closed_form.hpp"
#include "zermelo/fields/expression_field.hpp"
#include "zermelo/fields/time_fields.hpp"
#include "zermelo/search/solver.hpp"
#include "zermelo/value/grid_solver.hpp"

#include "flights/time_test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace zermelo;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

/// u = −k(t)·y, v = 0 with k(t) = k0 + k1·sin(ω t): a shear whose strength pulses.
class PulsingShear final : public WindField {
public:
    PulsingShear(double k0, double k1, double omega) : m_k0(k0), m_k1(k1), m_omega(omega) {}
    double k(double t) const { return m_k0 + m_k1 * std::sin(m_omega * t); }
    /// K(t) = ∫ k dt.
    double K(double t) const { return m_k0 * t - m_k1 / m_omega * std::cos(m_omega * t); }
    Vec2 velocity(const Vec2& p, double t) const override { return {-k(t) * p.y(), 0.0}; }
    Mat2 jacobian(const Vec2&, double t) const override { return (Mat2() << 0.0, -k(t), 0.0, 0.0).finished(); }
    Vec2 timeDerivative(const Vec2& p, double t) const override { return {-m_k1 * m_omega * std::cos(m_omega * t) * p.y(), 0.0}; }
    bool stationary() const override { return false; }
    std::string name() const override { return "pulsing-shear"; }
    ParameterMap parameters() const override { return {{"k0", m_k0}, {"k1", m_k1}, {"omega", m_omega}}; }

private:
    double m_k0, m_k1, m_omega;
};

/// The flight from A at the clock time t0 with initial heading β0 for a time T, by classical RK4
/// of x' = V e_β + w(x, t), β' = v_x sin²β + (u_x − v_y) sin β cos β − u_y cos²β (Zermelo's
/// equation, the partials at (x, t) taken here by central differences of the wind), with the
/// number of steps doubled until the end moves by less than 1e-10·scale.
Vec2 fly(const WindField& field, double V, const Vec2& A, double t0, double beta0, double T, double scale)
{
    using S = std::array<double, 3>;
    const auto f = [&](double t, const S& s) {
        const Vec2 p(s[0], s[1]);
        const Vec2 w = field.velocity(p, t);
        const double h = 1e-6 * (1.0 + p.norm());
        const Vec2 wx = (field.velocity(p + Vec2(h, 0.0), t) - field.velocity(p - Vec2(h, 0.0), t)) / (2.0 * h);
        const Vec2 wy = (field.velocity(p + Vec2(0.0, h), t) - field.velocity(p - Vec2(0.0, h), t)) / (2.0 * h);
        const double c = std::cos(s[2]), sn = std::sin(s[2]);
        return S{V * c + w.x(), V * sn + w.y(), wx.y() * sn * sn + (wx.x() - wy.y()) * sn * c - wy.x() * c * c};
    };
    const auto run = [&](int n) {
        S s{A.x(), A.y(), beta0};
        const double h = T / n;
        for (int i = 0; i < n; ++i) {
            const double t = t0 + i * h;
            const S k1 = f(t, s);
            S m;
            for (int c = 0; c < 3; ++c)
                m[c] = s[c] + 0.5 * h * k1[c];
            const S k2 = f(t + 0.5 * h, m);
            for (int c = 0; c < 3; ++c)
                m[c] = s[c] + 0.5 * h * k2[c];
            const S k3 = f(t + 0.5 * h, m);
            for (int c = 0; c < 3; ++c)
                m[c] = s[c] + h * k3[c];
            const S k4 = f(t + h, m);
            for (int c = 0; c < 3; ++c)
                s[c] += h / 6.0 * (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c]);
        }
        return Vec2(s[0], s[1]);
    };
    int n = 256;
    Vec2 previous = run(n);
    for (n *= 2; n <= (1 << 18); n *= 2) {
        const Vec2 next = run(n);
        if ((next - previous).norm() <= 1e-10 * scale)
            return next;
        previous = next;
    }
    return previous;
}

/// What a check of a wind that changes with time may claim: certified only by the front resolved
/// up to the optimum's time (the lower bound then the time itself), otherwise a lower bound at
/// most the time and the note saying why.
void checkClaims(const Solution& sol)
{
    const GlobalCheck& c = sol.check;
    CHECK(c.timeVarying);
    if (c.certified) {
        CHECK(c.method == CheckMethod::Front);
        CHECK(c.certifiedUpTo >= sol.travelTime);
        CHECK(c.lowerBound == sol.travelTime);
        CHECK(c.note().code == DiagnosticCode::None);
    } else {
        CHECK(c.method != CheckMethod::Front);
        CHECK(!(c.certifiedUpTo >= sol.travelTime));
        CHECK(c.note().code == DiagnosticCode::NotCertifiedTimeVarying);
    }
    if (std::isfinite(c.lowerBound))
        CHECK(c.lowerBound <= sol.travelTime);
    CHECK_FALSE(c.timedOut);
}

struct Case {
    std::string label;
    Scenario scenario;
    bool tide = false;
};

/// The random set: double gyres with random A, ε and ω, drifting vortices, tides and typed winds
/// with t, the largest wind between 0.2 V and 2 V, departures in [−2, 6] h.
std::vector<Case> randomCases(int count, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const auto sign = [&] { return uniform(0, 1) < 0.5 ? -1.0 : 1.0; };
    std::vector<Case> out;
    for (int i = 0; i < count; ++i) {
        Case c;
        Scenario& s = c.scenario;
        const double strength = uniform(0.2, 2.0); // the largest |w| / V
        s.depart = uniform(-2.0, 6.0);
        char label[320];
        switch (i % 4) {
        case 0: {
            // |w| ≤ πA(1 + 2ε) in the gyres' box [0, 2L] × [0, L], L = 1 km.
            const double A = uniform(0.5, 1.5), eps = uniform(0.0, 0.5), omega = uniform(0.5, 6.0);
            s.airspeed = kPi * A * (1.0 + 2.0 * eps) / strength;
            s.field = std::make_shared<DoubleGyreField>(A, eps, omega, 1.0);
            do {
                s.start = {uniform(0.1, 1.9), uniform(0.1, 0.9)};
                s.target = {uniform(0.1, 1.9), uniform(0.1, 0.9)};
            } while ((s.target - s.start).norm() < 0.3);
            std::snprintf(label, sizeof label, "double-gyre A=%.4g eps=%.4g omega=%.4g", A, eps, omega);
            break;
        }
        case 1: {
            // |w| = |k| r exp(−r²/r0²) is largest at r = r0/√2: |k| r0 / √(2e).
            s.airspeed = uniform(5.0, 15.0);
            const double V = s.airspeed, r0 = uniform(0.4, 1.5), k = sign() * strength * V * std::sqrt(2.0 * std::exp(1.0)) / r0;
            const double cx = uniform(-1.0, 1.0), cy = uniform(-1.0, 1.0), vx = uniform(-0.5, 0.5) * V, vy = uniform(-0.5, 0.5) * V;
            s.field = std::make_shared<MovingVortexField>(k, r0, cx, cy, vx, vy);
            std::snprintf(label, sizeof label, "moving-vortex k=%.4g r0=%.4g c=(%.3g,%.3g) v=(%.3g,%.3g)", k, r0, cx, cy, vx, vy);
            break;
        }
        case 2: {
            // |w| ≤ |mean| + |amplitude| = strength·V.
            s.airspeed = uniform(5.0, 15.0);
            const double V = s.airspeed, share = uniform(0.0, 0.5), a1 = uniform(0.0, kTwoPi), a2 = uniform(0.0, kTwoPi);
            const Vec2 mean = share * strength * V * Vec2(std::cos(a1), std::sin(a1));
            const Vec2 amp = (1.0 - share) * strength * V * Vec2(std::cos(a2), std::sin(a2));
            const double period = uniform(0.3, 5.0), phase = uniform(0.0, kTwoPi);
            s.field = std::make_shared<TidalField>(mean.x(), mean.y(), amp.x(), amp.y(), period, phase);
            c.tide = true;
            std::snprintf(label, sizeof label, "tidal mean=(%.4g,%.4g) amp=(%.4g,%.4g) P=%.4g phase=%.4g", mean.x(), mean.y(), amp.x(),
                          amp.y(), period, phase);
            break;
        }
        default: {
            // |w| ≤ √(a² + d²) = strength·V.
            s.airspeed = uniform(5.0, 15.0);
            const double V = s.airspeed, share = uniform(0.2, 0.8);
            const double a = strength * V * std::sqrt(share), d = strength * V * std::sqrt(1.0 - share);
            const double b = uniform(0.5, 3.0), p = uniform(0.0, 6.3), e = uniform(0.5, 3.0), q = uniform(0.0, 6.3);
            const double ct = uniform(-4.0, 4.0), ft = uniform(-4.0, 4.0);
            const std::string u = std::to_string(a) + "*sin(" + std::to_string(b) + "*y+" + std::to_string(ct) + "*t+" + std::to_string(p) + ")";
            const std::string v = std::to_string(d) + "*cos(" + std::to_string(e) + "*x+" + std::to_string(ft) + "*t+" + std::to_string(q) + ")";
            s.field = makeExpressionField(u, v);
            std::snprintf(label, sizeof label, "expr u=%s v=%s", u.c_str(), v.c_str());
            break;
        }
        }
        if (i % 4 != 0) {
            const double r = std::exp(uniform(std::log(0.3), std::log(3.0))), phi = uniform(0.0, kTwoPi);
            s.target = uniform(0, 1) < 0.5 ? Vec2(uniform(-1.0, 1.0), uniform(-1.0, 1.0)) : Vec2(0.0, 0.0);
            s.start = s.target + r * Vec2(std::cos(phi), std::sin(phi));
        }
        char where[200];
        std::snprintf(where, sizeof where, ", V=%.4g, depart %.4g, A=(%.4f,%.4f), B=(%.4f,%.4f)", s.airspeed, s.depart, s.start.x(), s.start.y(),
                      s.target.x(), s.target.y());
        c.label = std::string(label) + where;
        out.push_back(std::move(c));
    }
    return out;
}

} // namespace

TEST_CASE("Time cross-check: a shear whose strength pulses turns the heading by the integral of k", "[core][shooting][time]")
{
    // u = −k(t) y: u_y = −k, so Zermelo's equation dβ/dt = −u_y cos²β = k(t) cos²β, i.e.
    // d(tan β)/dt = k(t) and tan β(t) = tan β_A + K(t) − K(t0); cos β keeps its sign (β = ±π/2 is at
    // rest). The solver's answer is flown here with that heading, by RK4 of x' = V cos β − k(t) y,
    // y' = V sin β, and must land on B, arriving with the heading the formula gives.
    const double V = 10.0;
    const auto shear = std::make_shared<PulsingShear>(4.0, 3.0, 6.0);
    struct Flight {
        Vec2 a, b;
        double depart;
    };
    for (const Flight& f : {Flight{{0.0, 0.3}, {1.5, -0.2}, 0.4}, Flight{{0.0, 0.3}, {1.5, -0.2}, 1.1},
                            Flight{{1.0, -0.5}, {-0.8, 0.6}, 0.0}, Flight{{-0.5, 1.0}, {0.7, 1.2}, 2.5}}) {
        const Scenario s = test::timeScenario(shear, f.a, f.b, V, f.depart);
        INFO("A = " << f.a.transpose() << ", B = " << f.b.transpose() << ", depart " << f.depart);
        SolverOptions options;
        options.threads = 1;
        const Solution sol = solveShooting(s, options);
        INFO(sol.message);
        REQUIRE(sol);
        checkClaims(sol);
        CHECK(sol.check.certified);
        const double T = sol.travelTime, t0 = f.depart, b0 = sol.headingAtStart;
        const double side = std::cos(b0) >= 0.0 ? 0.0 : kPi;
        const auto beta = [&](double t) { return std::atan(std::tan(b0) + shear->K(t) - shear->K(t0)) + side; };
        CHECK_THAT(std::remainder(sol.headingAtTarget - beta(t0 + T), kTwoPi), WithinAbs(0.0, 1e-7));
        // The landing, by RK4 with the heading in closed form.
        const int n = 20000;
        const double h = T / n;
        Vec2 x = f.a;
        const auto rhs = [&](double t, const Vec2& p) { return Vec2(V * std::cos(beta(t)) - shear->k(t) * p.y(), V * std::sin(beta(t))); };
        for (int k = 0; k < n; ++k) {
            const double t = t0 + k * h;
            const Vec2 k1 = rhs(t, x), k2 = rhs(t + 0.5 * h, x + 0.5 * h * k1), k3 = rhs(t + 0.5 * h, x + 0.5 * h * k2),
                       k4 = rhs(t + h, x + h * k3);
            x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        CHECK((x - f.b).norm() <= 1e-7 * (f.b - f.a).norm());
        // The grid in time, which shares nothing with the front: a flyable route no faster.
        const GridRoute grid = gridRoute(s);
        REQUIRE(grid.found);
        CHECK(T <= grid.time * (1.0 + 1e-9));
        CHECK(grid.time - T <= grid.resolution);
    }
}

TEST_CASE("Time cross-check: random winds that change with time against the grid in time and a landing",
          "[core][shooting][time][cross-check]")
{
    // Seeds fixed: the same 100 scenarios every run, also under a sanitizer (each solve is small:
    // one thread, the default budget but for 20 000 steps past the optimum, where the slower
    // extremals are not what is checked; the grid of the check 64 cells a side).
    const int count = 100;
    const std::vector<Case> cases = randomCases(count, 20261223);
    int solved = 0, certifiedByFront = 0, byGrid = 0, unreachable = 0, gridNone = 0, disagreements = 0;
    double largestExcess = 0.0; // (grid − solver)/solver
    for (const Case& c : cases) {
        INFO(c.label);
        const Scenario& s = c.scenario;
        SolverOptions options;
        options.threads = 1;
        options.budget.stepsAfterOptimum = 20000; // the slower extremals beyond the optimum are not what is checked
        const Solution sol = solveShooting(s, options);
        GridRouteOptions go;
        go.cells = 64;
        if (sol)
            for (const PathSample& p : sol.best()->path)
                go.include.push_back(p.position());
        const GridRoute grid = gridRoute(s, go);
        INFO("solver: " << statusName(sol.status) << " T = " << sol.travelTime << " " << sol.message << " certified up to "
                        << sol.check.certifiedUpTo);
        INFO("grid: " << (grid.found ? std::to_string(grid.time) : std::string("no way")) << " ± " << grid.resolution);
        bool agree = true;
        if (!sol) {
            // No path only where the grid finds no way either.
            agree = !grid.found;
            unreachable += agree;
        } else {
            ++solved;
            checkClaims(sol);
            certifiedByFront += sol.check.certified;
            byGrid += sol.check.method == CheckMethod::Grid;
            if (grid.found) {
                // A route one can fly: the optimum is never slower; and where the front proves the
                // optimum, the grid is within its stated resolution of it.
                agree = agree && sol.travelTime <= grid.time * (1.0 + 1e-6);
                if (sol.check.certified)
                    agree = agree && grid.time - sol.travelTime <= grid.resolution;
                largestExcess = std::max(largestExcess, (grid.time - sol.travelTime) / sol.travelTime);
            } else {
                ++gridNone;
            }
            // Flown again from A at the departure with the reported heading, for the reported time.
            const double d0 = (s.target - s.start).norm();
            const Vec2 end = fly(*s.field, s.airspeed, s.start, s.depart, sol.headingAtStart, sol.travelTime, d0);
            INFO("landing misses B by " << (end - s.target).norm() << " km");
            agree = agree && (end - s.target).norm() <= 1e-4 * d0;
            if (c.tide) {
                // The closed form of a wind uniform in space: never faster, and equal when proved.
                const Solution closed = solveUniformInSpace(s, options);
                INFO("closed form " << closed.travelTime);
                agree = agree && closed && sol.travelTime >= closed.travelTime * (1.0 - 1e-9);
                if (sol.check.certified)
                    agree = agree && std::abs(sol.travelTime - closed.travelTime) <= 1e-7 * closed.travelTime;
            }
        }
        CHECK(agree);
        disagreements += !agree;
    }
    CHECK(disagreements == 0);
    WARN("time cross-check: " << count << " scenarios, " << solved << " solved, " << certifiedByFront << " certified by the front, "
                              << byGrid << " checked by the grid, " << unreachable << " without a path, " << gridNone
                              << " where the check's grid found no way, " << disagreements << " disagreements; the grid at most "
                              << 100.0 * largestExcess << " % above");
}
