// Dynamics: Zermelo's navigation equation and the costate form of the necessary condition, checked
// against an independent integration of the Hamiltonian system (x, λ) written in this file.
#include "zermelo/numerics/dynamics.hpp"
#include "zermelo/numerics/integrate.hpp"
#include "zermelo/fields/expression_field.hpp"
#include "zermelo/fields/wind_field.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

using namespace zermelo;
using namespace zermelo::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

/// Classical fixed-step RK4 for y' = f(y), written here so the reference owes nothing to odeint.
template <std::size_t N, class F>
std::array<double, N> rk4Step(const F& f, const std::array<double, N>& y, double dt)
{
    const auto axpy = [](const std::array<double, N>& a, double s, const std::array<double, N>& b) {
        std::array<double, N> r{};
        for (std::size_t i = 0; i < N; ++i)
            r[i] = a[i] + s * b[i];
        return r;
    };
    const auto k1 = f(y);
    const auto k2 = f(axpy(y, 0.5 * dt, k1));
    const auto k3 = f(axpy(y, 0.5 * dt, k2));
    const auto k4 = f(axpy(y, dt, k3));
    std::array<double, N> r{};
    for (std::size_t i = 0; i < N; ++i)
        r[i] = y[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    return r;
}

/// The Hamiltonian system of the minimum principle, H = 1 + λ·(V e_β + w) minimised over β:
///   e_β = −λ/|λ| (β = atan2(−λ_y, −λ_x)),  x' = V e_β + w(x),  λ' = −∂H/∂x = −Jᵀλ.
/// State (x, y, λ_x, λ_y).
struct CostateSystem {
    const WindField& field;
    double V;
    std::array<double, 4> operator()(const std::array<double, 4>& s) const
    {
        const Vec2 p(s[0], s[1]);
        const Vec2 lambda(s[2], s[3]);
        const Vec2 e = -lambda / lambda.norm();
        const Vec2 w = field.velocity(p, kStationaryTime);
        const Mat2 J = field.jacobian(p, kStationaryTime);
        const Vec2 dl = -J.transpose() * lambda;
        return {V * e.x() + w.x(), V * e.y() + w.y(), dl.x(), dl.y()};
    }
};

double headingOf(const std::array<double, 4>& s) { return std::atan2(-s[3], -s[2]); }

/// λ fixed by β and H = 0 at the start: λ = −e_β / (V + w·e_β)
/// (core/MATH.md § Hamiltonian and costate, written out here).
Vec2 myCostate(const WindField& f, double V, const Vec2& p, double beta)
{
    const Vec2 e(std::cos(beta), std::sin(beta));
    return -e / (V + f.velocity(p, kStationaryTime).dot(e));
}

double myHamiltonian(const WindField& f, double V, const Vec2& p, const Vec2& lambda)
{
    // With the minimising heading e = −λ/|λ|: H = 1 + λ·(V e + w) = 1 − V|λ| + λ·w.
    return 1.0 - V * lambda.norm() + lambda.dot(f.velocity(p, kStationaryTime));
}

struct DynCase {
    const char* name;
    ParameterMap params;
    std::vector<Vec2> starts;
};

std::vector<DynCase> dynCases()
{
    // Fields and starts chosen so that |w| < V along the short paths (the costate is then finite).
    return {
        {"calm", {}, {{0.2, -0.4}, {-1.0, 0.5}}},
        {"uniform", {{"u0", 3.0}, {"v0", -4.0}}, {{0.2, -0.4}, {-1.0, 0.5}}},
        {"linear-shear", {{"h", 3.0}}, {{0.2, -0.4}, {-1.0, 0.5}, {0.7, 0.0}}},
        {"linear-shear", {{"h", -4.0}}, {{0.2, 0.4}, {-1.0, -0.5}}},
        {"rotation", {{"omega", 1.5}, {"cx", 0.3}, {"cy", -0.2}}, {{0.2, -0.4}, {-1.0, 0.5}, {1.1, 0.9}}},
        {"rotation", {{"omega", -2.0}, {"cx", 0.0}, {"cy", 0.0}}, {{0.5, 0.5}, {-1.0, 0.2}}},
        {"vortex", {}, {{0.2, -0.4}, {0.5, 0.9}, {1.2, 0.5}, {0.55, 0.45}}},
        {"vortex", {{"k", -15.0}, {"r0", 0.5}, {"cx", 0.0}, {"cy", 0.0}}, {{0.3, 0.1}, {-0.4, -0.4}}},
        {"jet", {}, {{0.2, -0.4}, {-1.0, 0.5}, {0.0, 0.0}}},
        {"jet", {{"U", -9.0}, {"L", 0.4}}, {{0.2, -0.3}, {1.0, 0.1}}},
    };
}

} // namespace

TEST_CASE("Dynamics: the extremal system agrees with the costate system λ' = -Jᵀλ", "[core][dynamics][costate]")
{
    const auto cases = dynCases();
    const auto& c = cases[static_cast<std::size_t>(GENERATE(range(0, 10)))];
    const double V = 10.0;
    const auto field = makeField(c.name, c.params, V);
    const double duration = 0.08; // h; at most ~1.6 km flown
    constexpr int kSteps = 2000;  // RK4 steps of the reference
    constexpr int kSamples = 41;  // compared every 50 steps
    const double dt = duration / kSteps;

    IntegrationOptions io;
    io.duration = duration;
    io.samples = kSamples;
    io.tolerances.relTol = 1e-11;
    io.tolerances.absTol = 1e-13;

    for (const Vec2& a : c.starts) {
        for (int i = 0; i < 16; ++i) {
            const double beta0 = 0.1 + i * kTwoPi / 16.0;
            INFO(c.name << " from (" << a.x() << ", " << a.y() << "), beta0 = " << beta0);
            REQUIRE(headingSpeedMargin(*field, V, a, beta0, kStationaryTime) > 0.0);
            const IntegratedPath ip = integrateExtremal(*field, V, a, beta0, 1.0, io);
            REQUIRE(ip.completed);
            REQUIRE_FALSE(ip.failed);
            REQUIRE(ip.path.size() == static_cast<std::size_t>(kSamples));

            const Vec2 l0 = myCostate(*field, V, a, beta0);
            std::array<double, 4> s{a.x(), a.y(), l0.x(), l0.y()};
            const CostateSystem sys{*field, V};
            CHECK_THAT(myHamiltonian(*field, V, a, l0), WithinAbs(0.0, 1e-14));
            for (int k = 0; k <= kSteps; ++k) {
                if (k % (kSteps / (kSamples - 1)) == 0) {
                    const PathSample& ps = ip.path[static_cast<std::size_t>(k / (kSteps / (kSamples - 1)))];
                    const Vec2 p(s[0], s[1]), lambda(s[2], s[3]);
                    CHECK_THAT(ps.t, WithinAbs(k * dt, 1e-12));
                    // Same trajectory and the heading is the direction of −λ.
                    CHECK_THAT(ps.x, WithinAbs(p.x(), 1e-8));
                    CHECK_THAT(ps.y, WithinAbs(p.y(), 1e-8));
                    CHECK_THAT(angleDiff(ps.beta, headingOf(s)), WithinAbs(0.0, 1e-8));
                    // H = 0 is conserved by the costate system, and λ is the closed-form costate of
                    // the extremal's state (magnitude included).
                    CHECK_THAT(myHamiltonian(*field, V, p, lambda), WithinAbs(0.0, 1e-9));
                    const Vec2 lib = costate(*field, V, ps.position(), ps.beta, kStationaryTime);
                    CHECK_THAT(lib.x(), WithinAbs(lambda.x(), 1e-8 * lambda.norm()));
                    CHECK_THAT(lib.y(), WithinAbs(lambda.y(), 1e-8 * lambda.norm()));
                    // H evaluated by the library along the extremal.
                    CHECK_THAT(hamiltonian(*field, V, ps.position(), ps.beta, kStationaryTime), WithinAbs(0.0, 1e-12));
                }
                if (k < kSteps)
                    s = rk4Step(sys, s, dt);
            }
        }
    }
}

/// The costate system of a wind that changes with time, with the clock and the integral
/// I = ∫ λ·∂w/∂t dt carried along: state (x, y, λ_x, λ_y, t, I), e_β = −λ/|λ|, λ' = −J(x, t)ᵀλ
/// (core/MATH.md § Winds that change with time). ∂w/∂t by central differences of velocity()
/// here, owing nothing to timeDerivative().
struct TimedCostateSystem {
    const WindField& field;
    double V;
    std::array<double, 6> operator()(const std::array<double, 6>& s) const
    {
        const Vec2 p(s[0], s[1]), lambda(s[2], s[3]);
        const double t = s[4];
        const Vec2 e = -lambda / lambda.norm();
        const Vec2 w = field.velocity(p, t);
        const Mat2 J = field.jacobian(p, t);
        const Vec2 dl = -J.transpose() * lambda;
        const double h = 1e-5;
        const Vec2 wt = (field.velocity(p, t + h) - field.velocity(p, t - h)) / (2.0 * h);
        return {V * e.x() + w.x(), V * e.y() + w.y(), dl.x(), dl.y(), 1.0, lambda.dot(wt)};
    }
};

TEST_CASE("Dynamics: in a wind that changes with time the extremal system agrees with λ' = -J(x, t)ᵀλ, and dH/dt = λ·∂w/∂t",
          "[core][dynamics][costate][time]")
{
    struct TimedCase {
        WindFieldPtr field;
        const char* what;
        Vec2 start;
        double depart;
    };
    const double V = 4.0;
    const auto gyre = makeField("double-gyre", {{"A", 0.5}, {"eps", 0.25}, {"omega", 2.0}, {"L", 1.0}}, V);
    const auto drifting = makeField("moving-vortex", {{"k", 3.0}, {"r0", 0.6}, {"cx", 0.5}, {"cy", 0.2}, {"vx", -1.5}, {"vy", 1.0}}, V);
    const auto typed = makeExpressionField("1.5*sin(2*t) - 0.4*y", "0.8*cos(t)*x", {});
    const std::vector<TimedCase> cases{{gyre, "double gyre", {0.6, 0.3}, 0.0},
                                       {gyre, "double gyre", {1.3, 0.7}, 2.5},
                                       {drifting, "moving vortex", {0.2, -0.1}, -1.0},
                                       {typed, "typed u = 1.5 sin 2t - 0.4 y, v = 0.8 cos(t) x", {0.3, 0.4}, 0.7}};
    const double duration = 0.3;
    constexpr int kSteps = 3000, kSamples = 31;
    const double dt = duration / kSteps;
    IntegrationOptions io;
    io.duration = duration;
    io.samples = kSamples;
    io.tolerances.relTol = 1e-11;
    io.tolerances.absTol = 1e-13;
    for (const TimedCase& c : cases) {
        REQUIRE_FALSE(c.field->stationary());
        double largestChange = 0.0;
        for (int i = 0; i < 8; ++i) {
            const double beta0 = 0.3 + i * kTwoPi / 8.0;
            INFO(c.what << " from (" << c.start.x() << ", " << c.start.y() << ") at t0 = " << c.depart << ", beta0 = " << beta0);
            io.clock = c.depart;
            const IntegratedPath ip = integrateExtremal(*c.field, V, c.start, beta0, 1.0, io);
            REQUIRE(ip.completed);
            // λ(t0) scaled to H(t0) = 0; the heading does not depend on the scale.
            const Vec2 e0(std::cos(beta0), std::sin(beta0));
            const Vec2 lam0 = -e0 / (V + c.field->velocity(c.start, c.depart).dot(e0));
            std::array<double, 6> s{c.start.x(), c.start.y(), lam0.x(), lam0.y(), c.depart, 0.0};
            const TimedCostateSystem sys{*c.field, V};
            const auto H = [&](const std::array<double, 6>& st) {
                const Vec2 lambda(st[2], st[3]);
                return 1.0 - V * lambda.norm() + lambda.dot(c.field->velocity({st[0], st[1]}, st[4]));
            };
            const double h0 = H(s);
            CHECK_THAT(h0, WithinAbs(0.0, 1e-14));
            for (int k = 0; k <= kSteps; ++k) {
                if (k % (kSteps / (kSamples - 1)) == 0) {
                    const PathSample& ps = ip.path[static_cast<std::size_t>(k / (kSteps / (kSamples - 1)))];
                    CHECK_THAT(ps.x, WithinAbs(s[0], 1e-8));
                    CHECK_THAT(ps.y, WithinAbs(s[1], 1e-8));
                    CHECK_THAT(angleDiff(ps.beta, std::atan2(-s[3], -s[2])), WithinAbs(0.0, 1e-8));
                    // The invariant that holds: H(t) − H(t0) = ∫ λ·∂w/∂t dt.
                    CHECK_THAT(H(s) - h0, WithinAbs(s[5], 1e-7));
                    largestChange = std::max(largestChange, std::abs(H(s) - h0));
                }
                if (k < kSteps)
                    s = rk4Step(sys, s, dt);
            }
        }
        // H is not conserved here: a check that assumed it would fail.
        INFO(c.what << ": the largest |H(t) - H(t0)| " << largestChange);
        CHECK(largestChange > 1e-3);
    }
}

TEST_CASE("Dynamics: headingRate is the derivative of the costate heading", "[core][dynamics][heading-rate]")
{
    SECTION("algebraically, for arbitrary Jacobians")
    {
        // β = atan2(−λ_y, −λ_x) ⇒ β' = (λ_x λ_y' − λ_y λ_x') / |λ|² with λ' = −Jᵀλ; any |λ| > 0.
        std::mt19937 rng(12345);
        std::uniform_real_distribution<double> u(-5.0, 5.0);
        for (int n = 0; n < 200; ++n) {
            Mat2 J;
            J << u(rng), u(rng), u(rng), u(rng);
            const double beta = 0.5 * u(rng) * kPi;
            const double scale = 0.1 + std::abs(u(rng));
            const Vec2 lambda = -scale * Vec2(std::cos(beta), std::sin(beta));
            const Vec2 dl = -J.transpose() * lambda;
            const double expected = (lambda.x() * dl.y() - lambda.y() * dl.x()) / lambda.squaredNorm();
            INFO("J = [" << J(0, 0) << ", " << J(0, 1) << "; " << J(1, 0) << ", " << J(1, 1) << "], beta = " << beta);
            CHECK_THAT(headingRate(J, beta), WithinAbs(expected, 1e-12 * (1.0 + J.norm())));
        }
    }
    SECTION("numerically, along costate trajectories of every preset")
    {
        const auto cases = dynCases();
        const double V = 10.0, dt = 1e-4;
        for (const auto& c : cases) {
            const auto field = makeField(c.name, c.params, V);
            const CostateSystem sys{*field, V};
            for (const Vec2& a : c.starts)
                for (int i = 0; i < 8; ++i) {
                    const double beta0 = 0.3 + i * kTwoPi / 8.0;
                    const Vec2 l0 = myCostate(*field, V, a, beta0);
                    std::array<double, 4> s{a.x(), a.y(), l0.x(), l0.y()};
                    for (int k = 0; k < 300; ++k)
                        s = rk4Step(sys, s, dt);
                    // Central difference with a short step: error ~ δ²/6 · β''' ~ δ² · rate³.
                    const double delta = 1e-5;
                    const auto sPlus = rk4Step(sys, s, delta), sMinus = rk4Step(sys, s, -delta);
                    const double numeric = angleDiff(headingOf(sPlus), headingOf(sMinus)) / (2.0 * delta);
                    const double beta = headingOf(s);
                    INFO(c.name << " from (" << a.x() << ", " << a.y() << "), beta0 = " << beta0);
                    CHECK_THAT(headingRate(field->jacobian({s[0], s[1]}, kStationaryTime), beta), WithinAbs(numeric, 1e-7 * std::pow(1.0 + std::abs(numeric), 2)));
                }
        }
    }
    SECTION("the linear shear: dβ/dt = (V/h) cos²β")
    {
        for (const double h : {0.1, 1.0, -3.0})
            for (int i = 0; i < 24; ++i) {
                const LinearShearField f(10.0, h);
                const double beta = i * kTwoPi / 24.0 + 0.05;
                CHECK_THAT(headingRate(f.jacobian({0.0, 1.0}, kStationaryTime), beta),
                           WithinAbs(10.0 / h * std::cos(beta) * std::cos(beta), 1e-12 * 10.0 / std::abs(h)));
            }
    }
}

TEST_CASE("Dynamics: the right-hand side and the costate helpers", "[core][dynamics][rhs]")
{
    const double V = 7.0;
    const auto field = makeField("vortex", {{"k", 9.0}, {"r0", 0.8}, {"cx", 0.1}, {"cy", -0.3}}, V);
    for (const double direction : {1.0, -1.0})
        for (int i = 0; i < 12; ++i) {
            const Vec2 p(0.3 * i - 1.5, 0.2 * i - 0.9);
            const double beta = 0.55 * i;
            const Vec2 w = field->velocity(p, kStationaryTime);
            const Mat2 J = field->jacobian(p, kStationaryTime);
            const double s = std::sin(beta), co = std::cos(beta);
            const double rate = J(1, 0) * s * s + (J(0, 0) - J(1, 1)) * s * co - J(0, 1) * co * co;
            ExtremalState ds{};
            ExtremalRhs{field.get(), V, direction}({p.x(), p.y(), beta}, ds, 0.0);
            CHECK_THAT(ds[0], WithinAbs(direction * (V * co + w.x()), 1e-12));
            CHECK_THAT(ds[1], WithinAbs(direction * (V * s + w.y()), 1e-12));
            CHECK_THAT(ds[2], WithinAbs(direction * rate, 1e-12));
            const Vec2 g = groundVelocity(*field, V, p, beta, kStationaryTime);
            CHECK_THAT(g.x(), WithinAbs(V * co + w.x(), 1e-12));
            CHECK_THAT(headingSpeedMargin(*field, V, p, beta, kStationaryTime), WithinAbs(V + w.x() * co + w.y() * s, 1e-12));
            const Vec2 l = costate(*field, V, p, beta, kStationaryTime), lm = myCostate(*field, V, p, beta);
            CHECK_THAT(l.x(), WithinAbs(lm.x(), 1e-14));
            CHECK_THAT(l.y(), WithinAbs(lm.y(), 1e-14));
            // The seed's sign (λ = +e_β/(…)) would give H = 2: the library's sign gives 0.
            CHECK_THAT(1.0 + l.dot(g), WithinAbs(0.0, 1e-13));
            CHECK_THAT(1.0 - lm.dot(g), WithinAbs(2.0, 1e-13));
        }
}

TEST_CASE("Dynamics: the heading-vector form of the right-hand side", "[core][dynamics][rhs]")
{
    // (x, y, c, s) with (c, s) ∝ e_β: the motion is the β form's, and (c, s) turns at dβ/dt without
    // changing its length; lengths off 1 by up to 1e-6 are normalised to second order, ε² ≤ 1e-12.
    const double V = 7.0;
    for (const auto& preset : fieldPresets()) {
        const auto field = makeField(preset.name, {}, V);
        INFO(preset.name);
        for (const double direction : {1.0, -1.0})
            for (int i = 0; i < 16; ++i) {
                const Vec2 p(0.37 * i - 2.1, 1.3 - 0.21 * i);
                const double beta = 0.41 * i - 1.0;
                const double length = 1.0 + (i - 8) * 1.25e-7; // a heading vector off unit length
                ExtremalState ref{};
                // Both at the clock time 0.7 + direction·0.3 (the presets that change with time too).
                ExtremalRhs{field.get(), V, direction, 0.7}({p.x(), p.y(), beta}, ref, 0.3);
                HeadingVectorState ds{};
                const double c = length * std::cos(beta), sn = length * std::sin(beta);
                HeadingVectorRhs{field.get(), V, direction, 0.7}({p.x(), p.y(), c, sn}, ds, 0.3);
                const double scale = 1.0 + std::abs(ref[0]) + std::abs(ref[1]) + std::abs(ref[2]);
                // The normalisation leaves (c, s) off by 1.5ε² (ε = |length − 1|), the rate, quadratic in
                // them, by 3ε² relative, and the turn rate·(c, s) by 4.5ε²: up to 4.5e-12·|dβ/dt|.
                const double eps = std::abs(length - 1.0), tol = 2e-12 * scale + 6.0 * eps * eps * std::abs(ref[2]);
                CHECK_THAT(ds[0], WithinAbs(ref[0], 2e-12 * scale));
                CHECK_THAT(ds[1], WithinAbs(ref[1], 2e-12 * scale));
                CHECK_THAT(ds[2], WithinAbs(-ref[2] * std::sin(beta), tol));
                CHECK_THAT(ds[3], WithinAbs(ref[2] * std::cos(beta), tol));
                CHECK_THAT(c * ds[2] + sn * ds[3], WithinAbs(0.0, 1e-13 * scale)); // |(c, s)| is conserved
            }
    }
}

TEST_CASE("Dynamics: the integrated heading is continuous over many turns", "[core][dynamics][integrate]")
{
    // In solid-body rotation w = ω (−y, x) the Jacobian is [[0, −ω], [ω, 0]], so dβ/dt = ω exactly:
    // β(t) = β0 + ω t, unwrapped, through several full turns either way.
    const double V = 10.0;
    for (const double omega : {9.0, -7.5})
        for (const double direction : {1.0, -1.0}) {
            const auto field = makeField("rotation", {{"omega", omega}}, V);
            IntegrationOptions io;
            io.duration = 3.0; // |ω| t up to 27 rad: more than four turns
            io.samples = 37;   // fewer samples than turns would need to unwrap sample by sample
            const double beta0 = 5.0;
            const auto ip = integrateExtremal(*field, V, {0.3, -0.2}, beta0, direction, io);
            REQUIRE(ip.completed);
            INFO("omega = " << omega << ", direction = " << direction);
            for (const PathSample& s : ip.path)
                CHECK_THAT(s.beta, WithinAbs(beta0 + direction * omega * s.t, 1e-7));
        }
}

TEST_CASE("Dynamics: turns of the heading vector through atan2's branch cut", "[core][dynamics][integrate]")
{
    // Every pair of headings less than π apart: the crossings of the −x axis counted from the
    // angles themselves (how many odd multiples of π lie between them) against the function's.
    for (int i = -40; i <= 40; ++i)
        for (int j = -13; j <= 13; ++j) {
            const double a = 0.157 * i, b = a + 0.23 * j; // |b − a| ≤ 2.99 < π
            const auto oddPiBelow = [](double x) { return std::floor((x + kPi) / kTwoPi); }; // # of π(2m+1) ≤ x
            const int expected = static_cast<int>(oddPiBelow(b) - oddPiBelow(a));
            INFO("from " << a << " to " << b);
            CHECK(branchCrossings(std::cos(a), std::sin(a), std::cos(b), std::sin(b)) == expected);
        }
    // Exactly on the cut: from s = +0 to s = −0 on the −x axis is a counter-clockwise crossing (π to
    // −π in atan2's terms), on the +x axis none.
    CHECK(branchCrossings(-1.0, 0.0, -1.0, -0.0) == 1);
    CHECK(branchCrossings(-1.0, -0.0, -1.0, 0.0) == -1);
    CHECK(branchCrossings(1.0, 0.0, 1.0, -0.0) == 0);
}

TEST_CASE("Dynamics: integrated extremals", "[core][dynamics][integrate]")
{
    SECTION("calm air gives straight lines at constant heading, forward and backward")
    {
        const auto calm = makeField("calm", {}, 10.0);
        const double V = GENERATE(1.0, 10.0, 250.0);
        const double beta0 = GENERATE(0.0, 1.0, 2.5, 4.0, 5.9);
        const double direction = GENERATE(1.0, -1.0);
        const Vec2 a(3.0, -2.0);
        IntegrationOptions io;
        io.duration = 2.0;
        io.samples = 51;
        const IntegratedPath ip = integrateExtremal(*calm, V, a, beta0, direction, io);
        REQUIRE(ip.completed);
        REQUIRE(ip.path.size() == 51);
        for (std::size_t k = 0; k < ip.path.size(); ++k) {
            const PathSample& s = ip.path[k];
            CHECK_THAT(s.t, WithinAbs(2.0 * static_cast<double>(k) / 50.0, 1e-13));
            CHECK_THAT(s.x, WithinAbs(a.x() + direction * V * s.t * std::cos(beta0), 1e-9 * V));
            CHECK_THAT(s.y, WithinAbs(a.y() + direction * V * s.t * std::sin(beta0), 1e-9 * V));
            CHECK_THAT(s.beta, WithinAbs(beta0, 1e-15));
        }
        CHECK(ip.path.back().t == 2.0);
    }
    SECTION("backward integration retraces the forward extremal")
    {
        const double V = 10.0;
        const auto shear = makeField("linear-shear", {{"h", 1.0}}, V);
        const auto jet = makeField("jet", {}, V);
        const auto rot = makeField("rotation", {{"omega", 2.0}}, V);
        for (const auto* f : {shear.get(), jet.get(), rot.get()})
            for (const double beta0 : {0.4, 2.0, 3.7, 5.5}) {
                IntegrationOptions io;
                io.duration = 0.15;
                io.samples = 2;
                const Vec2 a(0.4, -0.3);
                const auto fwd = integrateExtremal(*f, V, a, beta0, 1.0, io);
                REQUIRE(fwd.completed);
                const PathSample e = fwd.path.back();
                const auto back = integrateExtremal(*f, V, e.position(), e.beta, -1.0, io);
                REQUIRE(back.completed);
                INFO(f->name() << ", beta0 = " << beta0);
                CHECK_THAT(back.path.back().x, WithinAbs(a.x(), 1e-8));
                CHECK_THAT(back.path.back().y, WithinAbs(a.y(), 1e-8));
                CHECK_THAT(angleDiff(back.path.back().beta, beta0), WithinAbs(0.0, 1e-8));
            }
    }
    SECTION("bounds, step limits and bad options")
    {
        const auto calm = makeField("calm", {}, 10.0);
        IntegrationOptions io;
        io.duration = 1.0;
        io.samples = 101;
        io.bounds = Box{-1.0, 1.0, -1.0, 1.0};
        const auto ip = integrateExtremal(*calm, 10.0, {0.0, 0.0}, 0.0, 1.0, io);
        CHECK(ip.leftBounds);
        CHECK_FALSE(ip.completed);
        REQUIRE_FALSE(ip.path.empty());
        CHECK(ip.path.back().x > 1.0);           // the last sample is the exit
        CHECK(ip.path.back().x < 1.0 + 10.0 * 0.011);
        io.bounds.reset();
        io.tolerances.maxSteps = 3;
        const auto failed = integrateExtremal(*makeField("vortex", {}, 10.0), 10.0, {0.0, 0.0}, 0.0, 1.0, io);
        CHECK(failed.failed);
        CHECK_FALSE(failed.completed);
        io.tolerances.maxSteps = 1000;
        io.duration = 0.0;
        CHECK_THROWS_AS(integrateExtremal(*calm, 10.0, {0.0, 0.0}, 0.0, 1.0, io), std::invalid_argument);
        io.duration = std::numeric_limits<double>::quiet_NaN();
        CHECK_THROWS_AS(integrateExtremal(*calm, 10.0, {0.0, 0.0}, 0.0, 1.0, io), std::invalid_argument);
        io.duration = 1.0;
        io.samples = 1;
        CHECK_THROWS_AS(integrateExtremal(*calm, 10.0, {0.0, 0.0}, 0.0, 1.0, io), std::invalid_argument);
    }
}
