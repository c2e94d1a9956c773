// The winds that change with time (core/include/zermelo/fields/time_fields.hpp): their Jacobians
// and ∂w/∂t against differences of velocity(), the double gyre's walls and incompressibility, the
// drifting vortex against the vortex moved by hand, the tide's drift against its wind, and the
// typed wind's variable t.
#include "zermelo/fields/time_fields.hpp"
#include "zermelo/fields/expression_field.hpp"
#include "zermelo/fields/wind_field.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace zermelo;
using Catch::Matchers::WithinAbs;

namespace {

/// ∂w/∂t by central differences of velocity() (step 1e-5 h).
Vec2 timeDifference(const WindField& f, const Vec2& p, double t)
{
    const double h = 1e-5;
    return (f.velocity(p, t + h) - f.velocity(p, t - h)) / (2.0 * h);
}

} // namespace

TEST_CASE("Time fields: Jacobians and ∂w/∂t agree with differences of the velocity", "[core][fields][time]")
{
    const double V = 4.0;
    struct Case {
        const char* name;
        WindFieldPtr field;
    };
    const std::vector<Case> cases{
        {"tidal", makeField("tidal", {{"u0", 1.0}, {"v0", -0.5}, {"au", 3.0}, {"av", 2.0}, {"period", 6.0}, {"phase", 0.4}}, V)},
        {"moving-vortex", makeField("moving-vortex", {{"vx", -2.0}, {"vy", 0.7}}, V)},
        {"double-gyre", makeField("double-gyre", {{"A", 1.0}, {"eps", 0.25}, {"omega", 0.7}, {"L", 2.0}}, V)},
        {"expr", makeExpressionField("x*sin(t) - y^2*cos(2*t)", "exp(-t)*x*y + t", {})},
    };
    const std::vector<Vec2> points{{0.3, 0.2}, {1.1, 0.45}, {-0.4, 0.9}, {1.7, 1.6}, {3.2, 0.1}};
    const std::vector<double> times{-3.0, 0.0, 0.8, 2.5, 11.0};
    for (const Case& c : cases) {
        CHECK_FALSE(c.field->stationary());
        for (const Vec2& p : points)
            for (const double t : times) {
                INFO(c.name << " at (" << p.x() << ", " << p.y() << "), t = " << t);
                const Vec2 w = c.field->velocity(p, t);
                const double scale = 1.0 + w.norm();
                const Mat2 j = c.field->jacobian(p, t);
                const Mat2 fd = numericJacobian(*c.field, p, t, 1e-5);
                CHECK((j - fd).cwiseAbs().maxCoeff() <= 1e-6 * (scale + j.norm()));
                Vec2 w2;
                Mat2 j2;
                c.field->velocityAndJacobian(p, t, w2, j2);
                CHECK((w2 - w).norm() <= 1e-14 * scale);
                CHECK((j2 - j).cwiseAbs().maxCoeff() <= 1e-13 * (1.0 + j.norm()));
                const Vec2 dt = c.field->timeDerivative(p, t), dtRef = timeDifference(*c.field, p, t);
                CHECK((dt - dtRef).norm() <= 1e-5 * (scale + dtRef.norm()));
                // The curvature's second derivatives against differences of the Jacobian.
                WindCurvature k;
                c.field->velocityJacobianCurvature(p, t, w2, j2, k);
                const double s = 1e-4;
                const Mat2 jx = (c.field->jacobian(p + Vec2(s, 0.0), t) - c.field->jacobian(p - Vec2(s, 0.0), t)) / (2.0 * s);
                const Mat2 jy = (c.field->jacobian(p + Vec2(0.0, s), t) - c.field->jacobian(p - Vec2(0.0, s), t)) / (2.0 * s);
                const double tol = 1e-3 * (1.0 + jx.norm() + jy.norm());
                CHECK_THAT(k.uxx, WithinAbs(jx(0, 0), tol));
                CHECK_THAT(k.vyy, WithinAbs(jy(1, 1), tol));
                CHECK_THAT(k.uxy, WithinAbs(jy(0, 0), tol));
                CHECK_THAT(k.vxy, WithinAbs(jx(1, 1), tol));
                CHECK_THAT(k.uyy, WithinAbs(jy(0, 1), tol));
                CHECK_THAT(k.vxx, WithinAbs(jx(1, 0), tol));
                CHECK_THAT(k.uxy, WithinAbs(jx(0, 1), tol));
                CHECK_THAT(k.vxy, WithinAbs(jy(1, 0), tol));
            }
    }
    // The double gyre's and the drifting vortex's w and ∂w/∂t at once (the front's wind bound):
    // the velocity of velocity() and the rate of the differences in time; and the double gyre's
    // curvature's w and Jacobian those of velocityAndJacobian (all of the same sines and cosines).
    const DoubleGyreField gyre(1.0, 0.25, 0.7, 2.0);
    const MovingVortexField vortex(8.0, 1.0, 0.5, -0.2, -2.0, 0.7);
    const auto both = [&](const auto& field, const char* name) {
        for (const Vec2& p : points)
            for (const double t : times) {
                INFO(name << " at (" << p.x() << ", " << p.y() << "), t = " << t);
                Vec2 w, wt;
                field.velocityAndTimeDerivative(p, t, w, wt);
                const Vec2 ref = field.velocity(p, t), rateRef = timeDifference(field, p, t);
                CHECK((w - ref).norm() <= 1e-14 * (1.0 + ref.norm()));
                CHECK((wt - rateRef).norm() <= 1e-5 * (1.0 + ref.norm() + rateRef.norm()));
            }
    };
    both(gyre, "double gyre");
    both(vortex, "drifting vortex");
    for (const Vec2& p : points)
        for (const double t : times) {
            Vec2 w1, w2;
            Mat2 j1, j2;
            WindCurvature k;
            gyre.velocityAndJacobian(p, t, w1, j1);
            gyre.velocityJacobianCurvature(p, t, w2, j2, k);
            const Vec2 ref = gyre.velocity(p, t);
            CHECK((w1 - ref).norm() <= 1e-14 * (1.0 + ref.norm()));
            CHECK((w2 - w1).norm() <= 1e-14 * (1.0 + ref.norm()));
            CHECK((j2 - j1).cwiseAbs().maxCoeff() <= 1e-14 * (1.0 + j1.norm()));
        }
}

TEST_CASE("Time fields: the double gyre lets no air through the walls of its box, at every time", "[core][fields][time][gyre]")
{
    const double L = 3.0, A = 1.2;
    const DoubleGyreField gyre(A, 0.25, 0.9, L);
    CHECK_FALSE(gyre.stationary());
    CHECK(DoubleGyreField(A, 0.0, 0.9, L).stationary());
    for (int it = 0; it <= 40; ++it) {
        const double t = -5.0 + 0.37 * it;
        for (int k = 0; k <= 50; ++k) {
            const double s = k / 50.0;
            INFO("t = " << t << ", s = " << s);
            // The side walls x = 0 and x = 2L: u = 0; the floor and the ceiling y = 0 and y = L: v = 0.
            CHECK_THAT(gyre.velocity({0.0, s * L}, t).x(), WithinAbs(0.0, 1e-12));
            CHECK_THAT(gyre.velocity({2.0 * L, s * L}, t).x(), WithinAbs(0.0, 1e-12));
            CHECK_THAT(gyre.velocity({2.0 * s * L, 0.0}, t).y(), WithinAbs(0.0, 1e-12));
            CHECK_THAT(gyre.velocity({2.0 * s * L, L}, t).y(), WithinAbs(0.0, 1e-12));
            // Incompressible: u_x + v_y = 0, by differences inside the box.
            const Vec2 p(2.0 * L * (0.05 + 0.9 * s), L * (0.1 + 0.8 * std::fmod(7.0 * s, 1.0)));
            const Mat2 fd = numericJacobian(gyre, p, t, 1e-5);
            CHECK_THAT(fd(0, 0) + fd(1, 1), WithinAbs(0.0, 1e-6));
        }
    }
    // The speed scale: |w| ≤ πA·max over the box of max(1, ∂f/∂x̂) ≤ πA(1 + 2ε).
    double largest = 0.0;
    for (int i = 0; i <= 80; ++i)
        for (int j = 0; j <= 40; ++j)
            for (const double t : {0.0, 0.5 * kPi / 0.9, 1.5 * kPi / 0.9})
                largest = std::max(largest, gyre.velocity({2.0 * L * i / 80.0, L * j / 40.0}, t).norm());
    CHECK(largest <= kPi * A * 1.5 + 1e-12);
    CHECK(largest >= kPi * A * 0.99); // reached on the walls' midpoints
}

TEST_CASE("Time fields: the drifting vortex is the vortex moved to its centre of the moment", "[core][fields][time]")
{
    const MovingVortexField moving(15.0, 0.8, 0.5, -0.2, -1.5, 0.75);
    CHECK_FALSE(moving.stationary());
    CHECK(MovingVortexField(15.0, 0.8, 0.5, -0.2, 0.0, 0.0).stationary());
    for (const double t : {-2.0, 0.0, 0.4, 3.0}) {
        const VortexField there(15.0, 0.8, 0.5 - 1.5 * t, -0.2 + 0.75 * t);
        for (const Vec2& p : {Vec2(0.0, 0.0), Vec2(-1.0, 1.5), Vec2(0.7, -0.3)}) {
            CHECK((moving.velocity(p, t) - there.velocity(p, kStationaryTime)).norm() <= 1e-13);
            CHECK((moving.jacobian(p, t) - there.jacobian(p, kStationaryTime)).cwiseAbs().maxCoeff() <= 1e-12);
        }
    }
}

TEST_CASE("Time fields: the tide's drift is an antiderivative of its wind", "[core][fields][time][tidal]")
{
    const TidalField tide(0.5, -1.0, 3.0, 1.5, 12.42, 0.3);
    CHECK(TidalField(0.5, -1.0, 0.0, 0.0, 12.42, 0.3).stationary());
    for (const double t : {-7.0, 0.0, 1.0, 6.21, 30.0}) {
        const double h = 1e-4;
        const Vec2 diff = (tide.drift(t + h) - tide.drift(t - h)) / (2.0 * h);
        CHECK((diff - tide.velocity({3.0, -2.0}, t)).norm() <= 1e-7);
        CHECK(tide.jacobian({1.0, 2.0}, t).isZero(0.0));
    }
    // Over one period the oscillation drifts nothing: only the mean wind remains.
    const Vec2 net = tide.drift(2.0 + 12.42) - tide.drift(2.0);
    CHECK((net - 12.42 * Vec2(0.5, -1.0)).norm() <= 1e-12);
}

TEST_CASE("Time fields: a typed wind may use t, and is stationary exactly when it does not", "[core][fields][time][expr]")
{
    const auto timed = ExpressionField::create("2*t + x", "y", {});
    REQUIRE(timed);
    CHECK_FALSE(timed.field->stationary());
    CHECK_THAT(timed.field->velocity({1.0, 3.0}, 2.5).x(), WithinAbs(6.0, 1e-14));
    CHECK_THAT(timed.field->timeDerivative({1.0, 3.0}, 2.5).x(), WithinAbs(2.0, 1e-6));
    const auto still = ExpressionField::create("x + y", "sin(x)", {});
    REQUIRE(still);
    CHECK(still.field->stationary());
    CHECK(still.field->timeDerivative({1.0, 3.0}, 2.5).isZero(0.0));
    // t is a variable: a parameter may not take its name; an unknown name is still refused.
    CHECK_FALSE(ExpressionField::create("k*x", "0", {{"t", 1.0}}));
    const auto unknown = ExpressionField::create("s*x", "0", {});
    REQUIRE_FALSE(unknown);
    CHECK(unknown.error->diagnostic.code == DiagnosticCode::ExpressionUnknownName);
    // Stationary-only computations refuse a wind that changes with time.
    REQUIRE(requireStationary(*timed.field));
    CHECK(requireStationary(*timed.field)->code == DiagnosticCode::WindNotStationary);
    CHECK_FALSE(requireStationary(*still.field));
}
