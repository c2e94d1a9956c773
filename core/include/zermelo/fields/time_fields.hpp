/// The presets whose wind changes with time w(x, y, t): a tide, a drifting vortex, the double gyre.
#pragma once

#include "zermelo/fields/wind_field.hpp"

namespace zermelo {

/// A wind uniform in space that oscillates: w(t) = (u0, v0) + (au, av)·sin(2π t/P + φ), with t the
/// scenario's clock (h) and P the period (h). Its antiderivative is closed:
/// W(t) = (u0, v0)·t − (au, av)·P/(2π)·cos(2π t/P + φ) (core/MATH.md § A wind uniform in space).
class TidalField final : public WindField {
public:
    /// Throws DiagnosticError unless every argument is finite and P > 0.
    TidalField(double u0, double v0, double au, double av, double period, double phase);
    Vec2 velocity(const Vec2&, double t) const override;
    Mat2 jacobian(const Vec2&, double) const override { return Mat2::Zero(); }
    void velocityJacobianCurvature(const Vec2& p, double t, Vec2& w, Mat2& j, WindCurvature& c) const override
    {
        w = velocity(p, t);
        j.setZero();
        c = {};
    }
    Vec2 timeDerivative(const Vec2&, double t) const override;
    bool stationary() const override { return m_amplitude.isZero(0.0); }
    std::string name() const override; ///< its preset's name (fieldPresets)
    ParameterMap parameters() const override;
    /// W(t), an antiderivative of w (km): W(t1) − W(t0) is the air's drift between t0 and t1.
    Vec2 drift(double t) const;

private:
    Vec2 m_mean, m_amplitude;
    double m_period, m_phase, m_omega; ///< m_omega = 2π/P (1/h)
};

/// The smooth vortex of VortexField whose centre drifts at a constant velocity:
/// w = k·(−r_y, r_x)·exp(−|r|²/r0²), r = p − c(t), c(t) = (cx, cy) + (vx, vy)·t.
/// So w(p, t) = w_0(p − c_v t) and ∂w/∂t = −J·(vx, vy).
class MovingVortexField final : public WindField {
public:
    /// Throws DiagnosticError unless r0 > 0 and every argument is finite.
    MovingVortexField(double k, double r0, double cx, double cy, double vx, double vy);
    Vec2 velocity(const Vec2& p, double t) const override { return m_vortex.velocity(p - m_drift * t, 0.0); }
    Mat2 jacobian(const Vec2& p, double t) const override { return m_vortex.jacobian(p - m_drift * t, 0.0); }
    void velocityAndJacobian(const Vec2& p, double t, Vec2& w, Mat2& j) const override
    {
        m_vortex.velocityAndJacobian(p - m_drift * t, 0.0, w, j);
    }
    void velocityJacobianCurvature(const Vec2& p, double t, Vec2& w, Mat2& j, WindCurvature& c) const override
    {
        m_vortex.velocityJacobianCurvature(p - m_drift * t, 0.0, w, j, c);
    }
    Vec2 timeDerivative(const Vec2& p, double t) const override { return -jacobian(p, t) * m_drift; }
    /// w and ∂w/∂t at once, on one evaluation of the vortex (the front search's wind bound samples both).
    void velocityAndTimeDerivative(const Vec2& p, double t, Vec2& w, Vec2& wt) const
    {
        Mat2 j;
        velocityAndJacobian(p, t, w, j);
        wt = -j * m_drift;
    }
    bool stationary() const override { return m_drift.isZero(0.0); }
    std::string name() const override; ///< its preset's name (fieldPresets)
    ParameterMap parameters() const override;

private:
    VortexField m_vortex; ///< the vortex at t = 0
    Vec2 m_drift;         ///< the centre's velocity (km/h)
};

/// The double gyre of Shadden, Lekien and Marsden (2005), in km and km/h: with x̂ = x/L, ŷ = y/L,
///   a(t) = ε sin(ωt),  f(x̂, t) = a x̂² + (1 − 2a) x̂,
///   u = −πA sin(πf) cos(πŷ),   v = πA cos(πf) sin(πŷ) ∂f/∂x̂,
/// the stream function L·A sin(πf) sin(πŷ). Two counter-rotating gyres fill the box [0, 2L] × [0, L],
/// whose walls no air crosses at any time (u = 0 at x̂ = 0 and x̂ = 2, v = 0 at ŷ = 0 and ŷ = 1); the
/// line between them swings by about ±ε·L about x = L with the period 2π/ω. A (km/h) sets the
/// speed: |w| ≤ πA·max(1, max ∂f/∂x̂) ≈ πA(1 + 2ε); the default A = 1 gives gusts of about
/// 3–5 km/h, usable with an airspeed of a few km/h. ω in 1/h, L in km.
class DoubleGyreField final : public WindField {
public:
    /// Throws DiagnosticError unless every argument is finite and L > 0.
    DoubleGyreField(double A, double eps, double omega, double L);
    Vec2 velocity(const Vec2& p, double t) const override;
    Mat2 jacobian(const Vec2& p, double t) const override;
    void velocityAndJacobian(const Vec2& p, double t, Vec2& w, Mat2& j) const override;
    /// Exact second derivatives (so the front shoots it by Bulirsch–Stoer).
    void velocityJacobianCurvature(const Vec2& p, double t, Vec2& w, Mat2& j, WindCurvature& c) const override;
    Vec2 timeDerivative(const Vec2& p, double t) const override;
    /// w and ∂w/∂t at once, on the same sines and cosines (the front search's wind bound samples both).
    void velocityAndTimeDerivative(const Vec2& p, double t, Vec2& w, Vec2& wt) const;
    bool stationary() const override { return m_eps == 0.0 || m_omega == 0.0; }
    std::string name() const override; ///< its preset's name (fieldPresets)
    ParameterMap parameters() const override;

private:
    double m_A, m_eps, m_omega, m_L;
};

} // namespace zermelo
