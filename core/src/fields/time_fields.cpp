// The presets that change with time (core/MATH.md § Winds that change with time).
#include "zermelo/fields/time_fields.hpp"

#include <cmath>

namespace zermelo {

namespace {

void requireFinite(double value, const char* what)
{
    if (!std::isfinite(value))
        throw DiagnosticError(Diagnostic(DiagnosticCode::FieldArgumentNotFinite, {std::string(what)}));
}

} // namespace

TidalField::TidalField(double u0, double v0, double au, double av, double period, double phase)
    : m_mean(u0, v0), m_amplitude(au, av), m_period(period), m_phase(phase), m_omega(0.0)
{
    requireFinite(u0, "u0");
    requireFinite(v0, "v0");
    requireFinite(au, "au");
    requireFinite(av, "av");
    requireFinite(period, "period");
    requireFinite(phase, "phase");
    if (!(period > 0.0))
        throw DiagnosticError(Diagnostic(DiagnosticCode::ParameterOutOfRange, {std::string("period"), std::string("tidal"), 0.0, 1e6, period}));
    m_omega = kTwoPi / period;
}

Vec2 TidalField::velocity(const Vec2&, double t) const { return m_mean + m_amplitude * std::sin(m_omega * t + m_phase); }

Vec2 TidalField::timeDerivative(const Vec2&, double t) const { return m_amplitude * (m_omega * std::cos(m_omega * t + m_phase)); }

Vec2 TidalField::drift(double t) const { return m_mean * t - m_amplitude * (std::cos(m_omega * t + m_phase) / m_omega); }

ParameterMap TidalField::parameters() const
{
    return {{"u0", m_mean.x()}, {"v0", m_mean.y()}, {"au", m_amplitude.x()}, {"av", m_amplitude.y()},
            {"period", m_period}, {"phase", m_phase}};
}

MovingVortexField::MovingVortexField(double k, double r0, double cx, double cy, double vx, double vy)
    : m_vortex(k, r0, cx, cy), m_drift(vx, vy)
{
    requireFinite(vx, "vx");
    requireFinite(vy, "vy");
}

ParameterMap MovingVortexField::parameters() const
{
    ParameterMap p = m_vortex.parameters();
    p["vx"] = m_drift.x();
    p["vy"] = m_drift.y();
    return p;
}

DoubleGyreField::DoubleGyreField(double A, double eps, double omega, double L) : m_A(A), m_eps(eps), m_omega(omega), m_L(L)
{
    requireFinite(A, "A");
    requireFinite(eps, "eps");
    requireFinite(omega, "omega");
    requireFinite(L, "L");
    if (!(L > 0.0))
        throw DiagnosticError(Diagnostic(DiagnosticCode::ParameterOutOfRange, {std::string("L"), std::string("double-gyre"), 1e-6, 1e4, L}));
}

// With x̂ = x/L, ŷ = y/L, a = ε sin(ωt), f = a x̂² + (1 − 2a) x̂, f' = ∂f/∂x̂ = 2a x̂ + 1 − 2a, f'' = 2a:
//   u = −πA sin(πf) cos(πŷ),  v = πA cos(πf) sin(πŷ) f',
//   u_x = −π²A cos(πf) f' cos(πŷ) / L,  u_y = π²A sin(πf) sin(πŷ) / L,
//   v_x = πA (−π sin(πf) f'² + cos(πf) f'') sin(πŷ) / L,  v_y = π²A cos(πf) f' cos(πŷ) / L = −u_x.

namespace {

/// What the double gyre's derivatives at (x̂, ŷ) and a = a(t) are made of: f and its x̂-derivatives,
/// and the sines and cosines of πf and πŷ, each computed once.
struct GyreTerms {
    double f, fx, fxx, sf, cf, sy, cy;
};

GyreTerms gyreTerms(double xh, double yh, double a)
{
    GyreTerms g;
    g.f = a * xh * xh + (1.0 - 2.0 * a) * xh;
    g.fx = 2.0 * a * xh + 1.0 - 2.0 * a;
    g.fxx = 2.0 * a;
    g.sf = std::sin(kPi * g.f);
    g.cf = std::cos(kPi * g.f);
    g.sy = std::sin(kPi * yh);
    g.cy = std::cos(kPi * yh);
    return g;
}

Vec2 gyreVelocity(const GyreTerms& g, double A) { return {-kPi * A * g.sf * g.cy, kPi * A * g.cf * g.sy * g.fx}; }

void gyreVelocityAndJacobian(const GyreTerms& g, double A, double L, Vec2& w, Mat2& j)
{
    const double k = kPi * A / L;
    w = gyreVelocity(g, A);
    const double ux = -kPi * k * g.cf * g.fx * g.cy;
    j << ux, kPi * k * g.sf * g.sy,
         k * (-kPi * g.sf * g.fx * g.fx + g.cf * g.fxx) * g.sy, -ux;
}

} // namespace

Vec2 DoubleGyreField::velocity(const Vec2& p, double t) const
{
    return gyreVelocity(gyreTerms(p.x() / m_L, p.y() / m_L, m_eps * std::sin(m_omega * t)), m_A);
}

void DoubleGyreField::velocityAndJacobian(const Vec2& p, double t, Vec2& w, Mat2& j) const
{
    gyreVelocityAndJacobian(gyreTerms(p.x() / m_L, p.y() / m_L, m_eps * std::sin(m_omega * t)), m_A, m_L, w, j);
}

// The second derivatives, with d/dx = (1/L) d/dx̂, f'' = 2a and f''' = 0:
//   u_xx = −π²A (cos(πf) f'' − π sin(πf) f'²) cos(πŷ) / L²,  u_xy = π³A cos(πf) f' sin(πŷ) / L²,
//   u_yy = π³A sin(πf) cos(πŷ) / L²,
//   v_xx = −πA (π² cos(πf) f'³ + 3π sin(πf) f' f'') sin(πŷ) / L²,
//   v_xy = π²A (cos(πf) f'' − π sin(πf) f'²) cos(πŷ) / L²,  v_yy = −π³A cos(πf) f' sin(πŷ) / L².
void DoubleGyreField::velocityJacobianCurvature(const Vec2& p, double t, Vec2& w, Mat2& j, WindCurvature& c) const
{
    const GyreTerms g = gyreTerms(p.x() / m_L, p.y() / m_L, m_eps * std::sin(m_omega * t));
    gyreVelocityAndJacobian(g, m_A, m_L, w, j);
    const double k2 = kPi * m_A / (m_L * m_L), bend = g.cf * g.fxx - kPi * g.sf * g.fx * g.fx;
    c.uxx = -kPi * k2 * bend * g.cy;
    c.uxy = kPi * kPi * k2 * g.cf * g.fx * g.sy;
    c.uyy = kPi * kPi * k2 * g.sf * g.cy;
    c.vxx = -k2 * (kPi * kPi * g.cf * g.fx * g.fx * g.fx + 3.0 * kPi * g.sf * g.fx * g.fxx) * g.sy;
    c.vxy = kPi * k2 * bend * g.cy;
    c.vyy = -kPi * kPi * k2 * g.cf * g.fx * g.sy;
}

Mat2 DoubleGyreField::jacobian(const Vec2& p, double t) const
{
    Vec2 w;
    Mat2 j;
    velocityAndJacobian(p, t, w, j);
    return j;
}

// ∂a/∂t = εω cos(ωt), ∂f/∂t = ȧ (x̂² − 2x̂), ∂f'/∂t = ȧ (2x̂ − 2):
//   ∂u/∂t = −π²A cos(πf) ∂f/∂t cos(πŷ),  ∂v/∂t = πA (−π sin(πf) ∂f/∂t f' + cos(πf) ∂f'/∂t) sin(πŷ).
void DoubleGyreField::velocityAndTimeDerivative(const Vec2& p, double t, Vec2& w, Vec2& wt) const
{
    const double xh = p.x() / m_L, phase = m_omega * t;
    const GyreTerms g = gyreTerms(xh, p.y() / m_L, m_eps * std::sin(phase));
    const double da = m_eps * m_omega * std::cos(phase), ft = da * (xh * xh - 2.0 * xh), fxt = da * (2.0 * xh - 2.0);
    const double pa = kPi * m_A;
    w = gyreVelocity(g, m_A);
    wt = Vec2(-pa * kPi * g.cf * ft * g.cy, pa * (-kPi * g.sf * ft * g.fx + g.cf * fxt) * g.sy);
}

Vec2 DoubleGyreField::timeDerivative(const Vec2& p, double t) const
{
    Vec2 w, wt;
    velocityAndTimeDerivative(p, t, w, wt);
    return wt;
}

ParameterMap DoubleGyreField::parameters() const { return {{"A", m_A}, {"eps", m_eps}, {"omega", m_omega}, {"L", m_L}}; }

} // namespace zermelo
