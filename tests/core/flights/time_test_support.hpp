// Winds that change with time for the tests of the families, the Jacobi fields and the baselines
// in time (core/MATH.md § Fans and baselines in time), and the tests' own
// integrators: a fixed-step RK4 of (x, y, β) written out from Zermelo's equation, independent of
// the library's steppers and right-hand sides.
#pragma once

#include "zermelo/base/diagnostic.hpp"
#include "zermelo/base/scenario.hpp"
#include "zermelo/fields/wind_field.hpp"

#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace zermelo::test {

/// A scenario from A to B at airspeed V in `field`, leaving at `depart` (h).
inline Scenario timeScenario(WindFieldPtr field, const Vec2& a, const Vec2& b, double V, double depart = 0.0)
{
    Scenario s;
    s.start = a;
    s.target = b;
    s.airspeed = V;
    s.depart = depart;
    s.field = std::move(field);
    return s;
}

/// Whether `call` throws the refusal of a computation meant for stationary winds only
/// (DiagnosticCode::WindNotStationary).
template <class Call>
bool refusedAsNotStationary(const Call& call)
{
    try {
        call();
    } catch (const DiagnosticError& e) {
        return e.diagnostic().code == DiagnosticCode::WindNotStationary;
    }
    return false;
}

/// A stationary wind that says it changes with time: every value is the inner field's, and
/// stationary() is false, so every computation takes its time-varying road.
class ClaimsToChange final : public WindField {
public:
    explicit ClaimsToChange(WindFieldPtr inner) : m_inner(std::move(inner)) {}
    Vec2 velocity(const Vec2& p, double t) const override { return m_inner->velocity(p, t); }
    Mat2 jacobian(const Vec2& p, double t) const override { return m_inner->jacobian(p, t); }
    void velocityAndJacobian(const Vec2& p, double t, Vec2& w, Mat2& j) const override { m_inner->velocityAndJacobian(p, t, w, j); }
    void velocityJacobianCurvature(const Vec2& p, double t, Vec2& w, Mat2& j, WindCurvature& c) const override
    {
        m_inner->velocityJacobianCurvature(p, t, w, j, c);
    }
    bool stationary() const override { return false; }
    std::string name() const override { return m_inner->name(); }
    ParameterMap parameters() const override { return m_inner->parameters(); }

private:
    WindFieldPtr m_inner;
};

/// The linear shear with a strength that changes with time: u = −k(t) y, v = 0,
/// k(t) = k0 (1 + a sin(ω t)). Zermelo's equation gives β' = −u_y cos²β = k(t) cos²β.
class ShearInTime final : public WindField {
public:
    ShearInTime(double k0, double a, double omega) : m_k0(k0), m_a(a), m_omega(omega) {}
    double k(double t) const { return m_k0 * (1.0 + m_a * std::sin(m_omega * t)); }
    Vec2 velocity(const Vec2& p, double t) const override { return {-k(t) * p.y(), 0.0}; }
    Mat2 jacobian(const Vec2&, double t) const override
    {
        Mat2 j;
        j << 0.0, -k(t), 0.0, 0.0;
        return j;
    }
    void velocityJacobianCurvature(const Vec2& p, double t, Vec2& w, Mat2& j, WindCurvature& c) const override
    {
        w = velocity(p, t);
        j = jacobian(p, t);
        c = {};
    }
    bool stationary() const override { return false; }
    std::string name() const override { return "shear-in-time"; }
    ParameterMap parameters() const override { return {{"k0", m_k0}, {"a", m_a}, {"omega", m_omega}}; }

private:
    double m_k0, m_a, m_omega;
};

/// A jet whose strength pulses: u = U(t) sin(π y / L), v = 0, U(t) = U0 (1 + a sin(ω t)). Its fan
/// focuses (the stationary jet has a caustic), so its rays have conjugate points.
class PulsingJet final : public WindField {
public:
    PulsingJet(double u0, double a, double omega, double length) : m_u0(u0), m_a(a), m_omega(omega), m_l(length) {}
    double strength(double t) const { return m_u0 * (1.0 + m_a * std::sin(m_omega * t)); }
    Vec2 velocity(const Vec2& p, double t) const override { return {strength(t) * std::sin(kappa() * p.y()), 0.0}; }
    Mat2 jacobian(const Vec2& p, double t) const override
    {
        Mat2 j;
        j << 0.0, strength(t) * kappa() * std::cos(kappa() * p.y()), 0.0, 0.0;
        return j;
    }
    void velocityJacobianCurvature(const Vec2& p, double t, Vec2& w, Mat2& j, WindCurvature& c) const override
    {
        w = velocity(p, t);
        j = jacobian(p, t);
        c = {};
        c.uyy = -strength(t) * kappa() * kappa() * std::sin(kappa() * p.y());
    }
    bool stationary() const override { return false; }
    std::string name() const override { return "pulsing-jet"; }
    ParameterMap parameters() const override { return {{"U0", m_u0}, {"a", m_a}, {"omega", m_omega}, {"L", m_l}}; }

private:
    double kappa() const { return std::numbers::pi / m_l; }
    double m_u0, m_a, m_omega, m_l;
};

/// (x, y, β) of an extremal.
using Ray = std::array<double, 3>;

/// The extremal system written out: x' = V cos β + u, y' = V sin β + v and Zermelo's equation
/// β' = v_x sin²β + (u_x − v_y) sin β cos β − u_y cos²β, the wind at (x, y) and the clock time t;
/// direction −1 traces it backward (the parameter is then the time-to-go).
inline Ray rayRate(const WindField& f, double V, const Ray& s, double t, double direction)
{
    const Vec2 p(s[0], s[1]);
    const Vec2 w = f.velocity(p, t);
    const Mat2 J = f.jacobian(p, t);
    const double c = std::cos(s[2]), sn = std::sin(s[2]);
    const double ux = J(0, 0), uy = J(0, 1), vx = J(1, 0), vy = J(1, 1);
    return {direction * (V * c + w.x()), direction * (V * sn + w.y()),
            direction * (vx * sn * sn + (ux - vy) * sn * c - uy * c * c)};
}

/// One classical RK4 step of the extremal system over dτ from the clock time t (moving to
/// t + direction·dτ).
inline Ray rk4Step(const WindField& f, double V, const Ray& s, double t, double dtau, double direction)
{
    const auto add = [](const Ray& a, const Ray& b, double h) { return Ray{a[0] + h * b[0], a[1] + h * b[1], a[2] + h * b[2]}; };
    const double d = direction;
    const Ray k1 = rayRate(f, V, s, t, d);
    const Ray k2 = rayRate(f, V, add(s, k1, 0.5 * dtau), t + d * 0.5 * dtau, d);
    const Ray k3 = rayRate(f, V, add(s, k2, 0.5 * dtau), t + d * 0.5 * dtau, d);
    const Ray k4 = rayRate(f, V, add(s, k3, dtau), t + d * dtau, d);
    Ray out;
    for (int i = 0; i < 3; ++i)
        out[static_cast<std::size_t>(i)] = s[static_cast<std::size_t>(i)]
                                           + dtau / 6.0 * (k1[static_cast<std::size_t>(i)] + 2.0 * k2[static_cast<std::size_t>(i)]
                                                           + 2.0 * k3[static_cast<std::size_t>(i)] + k4[static_cast<std::size_t>(i)]);
    return out;
}

/// The extremal from (p0, β0) at the clock time clock, flown for τ in `steps` RK4 steps.
inline Ray flyRay(const WindField& f, double V, const Vec2& p0, double beta0, double clock, double tau, int steps,
                  double direction = 1.0)
{
    Ray s{p0.x(), p0.y(), beta0};
    const double h = tau / steps;
    for (int i = 0; i < steps; ++i)
        s = rk4Step(f, V, s, clock + direction * i * h, h, direction);
    return s;
}

/// ∫ w(t) dt over [t0, t1] of a wind uniform in space (read at the origin) by composite Simpson.
inline Vec2 drift(const WindField& f, double t0, double t1, int pieces = 2000)
{
    const double h = (t1 - t0) / pieces;
    Vec2 sum = f.velocity(Vec2::Zero(), t0) + f.velocity(Vec2::Zero(), t1);
    for (int i = 1; i < pieces; ++i)
        sum += (i % 2 == 1 ? 4.0 : 2.0) * f.velocity(Vec2::Zero(), t0 + i * h);
    return sum * (h / 3.0);
}

} // namespace zermelo::test

namespace zermelo::test {

/// The extremal from (p0, β0) at the clock time clock sampled at τ = k·duration/n, k = 0 … n,
/// with `substeps` RK4 steps between samples.
inline std::vector<Ray> traceRay(const WindField& f, double V, const Vec2& p0, double beta0, double clock, double duration, int n,
                                 int substeps, double direction = 1.0)
{
    std::vector<Ray> out{Ray{p0.x(), p0.y(), beta0}};
    out.reserve(static_cast<std::size_t>(n) + 1);
    const double h = duration / (static_cast<double>(n) * substeps);
    Ray s = out.front();
    for (int k = 0; k < n; ++k) {
        for (int i = 0; i < substeps; ++i)
            s = rk4Step(f, V, s, clock + direction * h * (k * substeps + i), h, direction);
        out.push_back(s);
    }
    return out;
}

} // namespace zermelo::test
