/// 2-D wind fields w(x, y, t) = (u, v): the interface, the stationary presets and a factory by name.
#pragma once

#include "zermelo/base/diagnostic.hpp"
#include "zermelo/base/types.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace zermelo {

/// Second derivatives of the wind w = (u, v) at a point, in 1/(km·h).
struct WindCurvature {
    double uxx = 0.0, uxy = 0.0, uyy = 0.0;
    double vxx = 0.0, vxy = 0.0, vyy = 0.0;
};

/// Named numeric parameters of a field, e.g. {"h": 1.0}.
using ParameterMap = std::map<std::string, double, std::less<>>;

/// A wind field w(x, y, t), t the scenario's clock in hours
/// (core/MATH.md § Winds that change with time). Immutable and thread-safe: every method is const and pure.
/// Units: positions in km, velocities in km/h, Jacobian entries in 1/h, ∂w/∂t in km/h².
/// A stationary field (stationary() true) gives the same values at every t; code that is only
/// meaningful for stationary winds checks stationary() and refuses the others.
class WindField {
public:
    virtual ~WindField() = default;

    /// Wind velocity w = (u, v) at p and clock time t (h).
    virtual Vec2 velocity(const Vec2& p, double t) const = 0;

    /// Jacobian J = [[∂u/∂x, ∂u/∂y], [∂v/∂x, ∂v/∂y]] at p and time t.
    virtual Mat2 jacobian(const Vec2& p, double t) const = 0;

    /// Both at once, for the extremal equations' hot loop; fields whose velocity and Jacobian
    /// share work (a sine and its cosine, one exponential) override it. Same values as the two
    /// calls above.
    virtual void velocityAndJacobian(const Vec2& p, double t, Vec2& w, Mat2& j) const
    {
        w = velocity(p, t);
        j = jacobian(p, t);
    }

    /// The velocity, the Jacobian and the second derivatives in space at once, for the variational
    /// equations of the extremals (Jacobi fields). The default differentiates jacobian() by central
    /// differences with a step of curvatureStep(p); the presets override it with exact formulas.
    virtual void velocityJacobianCurvature(const Vec2& p, double t, Vec2& w, Mat2& j, WindCurvature& c) const;

    /// ∂w/∂t at (p, t) in km/h². Zero for a stationary field; the default differentiates
    /// velocity() in t by central differences with a step of 1e-4·max(1, |t|) h.
    virtual Vec2 timeDerivative(const Vec2& p, double t) const;

    /// True when the wind does not depend on t (the default): every preset of fieldPresets()
    /// marked stationary, and the time-varying ones whose parameters freeze them.
    virtual bool stationary() const { return true; }

    /// Preset name as used by the factory and the command line ("linear-shear", …).
    virtual std::string name() const = 0;

    /// The parameters the field was built from (the airspeed is not among them).
    virtual ParameterMap parameters() const = 0;
};

/// The clock time at which code meant for stationary winds evaluates a field it has checked to be
/// stationary (any time gives the same values).
inline constexpr double kStationaryTime = 0.0;

/// WindNotStationary ("the wind changes with time: …") when `field` is not stationary, else
/// std::nullopt: the refusal of the computations meant for stationary winds only.
std::optional<Diagnostic> requireStationary(const WindField& field);

using WindFieldPtr = std::shared_ptr<const WindField>;

/// w = 0.
class CalmField final : public WindField {
public:
    Vec2 velocity(const Vec2&, double) const override { return Vec2::Zero(); }
    Mat2 jacobian(const Vec2&, double) const override { return Mat2::Zero(); }
    void velocityJacobianCurvature(const Vec2&, double, Vec2& w, Mat2& j, WindCurvature& c) const override
    {
        w.setZero();
        j.setZero();
        c = {};
    }
    std::string name() const override; ///< its preset's name (fieldPresets)
    ParameterMap parameters() const override { return {}; }
};

/// w = (u0, v0) everywhere.
class UniformField final : public WindField {
public:
    UniformField(double u0, double v0);
    Vec2 velocity(const Vec2&, double) const override { return m_w; }
    Mat2 jacobian(const Vec2&, double) const override { return Mat2::Zero(); }
    void velocityJacobianCurvature(const Vec2&, double, Vec2& w, Mat2& j, WindCurvature& c) const override
    {
        w = m_w;
        j.setZero();
        c = {};
    }
    std::string name() const override; ///< its preset's name (fieldPresets)
    ParameterMap parameters() const override;
    const Vec2& wind() const { return m_w; }

private:
    Vec2 m_w;
};

/// The seed paper's field u = −(V/h)·y, v = 0 (eq. 4.3–4.4). The wind is zero on y = 0 and exceeds
/// the airspeed V wherever |y| > |h|. Coupled to the airspeed V as in the paper.
class LinearShearField final : public WindField {
public:
    /// Throws std::invalid_argument unless V > 0, h ≠ 0 and both are finite.
    LinearShearField(double airspeed, double h);
    Vec2 velocity(const Vec2& p, double) const override { return {-m_rate * p.y(), 0.0}; }
    Mat2 jacobian(const Vec2&, double) const override;
    void velocityAndJacobian(const Vec2& p, double, Vec2& w, Mat2& j) const override;
    void velocityJacobianCurvature(const Vec2& p, double, Vec2& w, Mat2& j, WindCurvature& c) const override;
    std::string name() const override; ///< its preset's name (fieldPresets)
    ParameterMap parameters() const override { return {{"h", m_h}}; }
    double airspeed() const { return m_airspeed; }
    double h() const { return m_h; }
    /// The shear rate V/h in 1/h.
    double rate() const { return m_rate; }

private:
    double m_airspeed, m_h, m_rate;
};

/// Solid-body rotation w = ω·(−(y − cy), x − cx), counter-clockwise for ω > 0.
class RotationField final : public WindField {
public:
    RotationField(double omega, double cx, double cy);
    Vec2 velocity(const Vec2& p, double) const override;
    Mat2 jacobian(const Vec2& p, double) const override;
    void velocityAndJacobian(const Vec2& p, double, Vec2& w, Mat2& j) const override;
    void velocityJacobianCurvature(const Vec2& p, double, Vec2& w, Mat2& j, WindCurvature& c) const override;
    std::string name() const override; ///< its preset's name (fieldPresets)
    ParameterMap parameters() const override;

private:
    double m_omega;
    Vec2 m_c;
};

/// Smooth vortex w = k·(−(y − cy), x − cx)·exp(−r²/r0²), r² = (x − cx)² + (y − cy)².
class VortexField final : public WindField {
public:
    /// Throws std::invalid_argument unless r0 > 0.
    VortexField(double k, double r0, double cx, double cy);
    Vec2 velocity(const Vec2& p, double) const override;
    Mat2 jacobian(const Vec2& p, double) const override;
    void velocityAndJacobian(const Vec2& p, double, Vec2& w, Mat2& j) const override;
    void velocityJacobianCurvature(const Vec2& p, double, Vec2& w, Mat2& j, WindCurvature& c) const override;
    std::string name() const override; ///< its preset's name (fieldPresets)
    ParameterMap parameters() const override;

private:
    double m_k, m_r0;
    Vec2 m_c;
};

/// Sinusoidal jet u = U·sin(π·y/L), v = 0.
class JetField final : public WindField {
public:
    /// Throws std::invalid_argument unless L ≠ 0.
    JetField(double U, double L);
    Vec2 velocity(const Vec2& p, double) const override;
    Mat2 jacobian(const Vec2& p, double) const override;
    void velocityAndJacobian(const Vec2& p, double, Vec2& w, Mat2& j) const override;
    void velocityJacobianCurvature(const Vec2& p, double, Vec2& w, Mat2& j, WindCurvature& c) const override;
    std::string name() const override; ///< its preset's name (fieldPresets)
    ParameterMap parameters() const override { return {{"U", m_U}, {"L", m_L}}; }

private:
    double m_U, m_L;
    double m_k, m_shear; ///< π/L (1/km) and U·π/L (1/h), so that the hot loop does not divide
};

/// One parameter of a preset: its key, meaning, default and allowed range [minValue, maxValue].
struct ParameterSpec {
    std::string key;
    std::string description; ///< with units, e.g. "shear length scale (km)"
    double defaultValue = 0.0;
    double minValue = -1e6;
    double maxValue = 1e6;
    bool nonZero = false; ///< the value 0 is refused (e.g. h of the linear shear)
};

/// A named preset with its parameters.
struct FieldPreset {
    std::string name;        ///< "linear-shear"
    std::string title;       ///< "Linear shear"
    std::string description; ///< formula, e.g. "u = −(V/h)·y, v = 0"
    std::vector<ParameterSpec> parameters;
};

/// Every preset, in menu order: calm, uniform, linear-shear, rotation, vortex, jet, and those that
/// change with time: tidal, moving-vortex, double-gyre.
const std::vector<FieldPreset>& fieldPresets();

/// The preset of that name, or nullptr.
const FieldPreset* findPreset(std::string_view name);

/// Why `value` cannot be the parameter `key` of the preset `field` (unknown field or key, not
/// finite, out of its ParameterSpec range, zero where that is refused), or std::nullopt.
std::optional<Diagnostic> checkParameter(std::string_view field, std::string_view key, double value);

/// checkParameter for every entry of params, in key order; the first refusal.
std::optional<Diagnostic> checkParameters(std::string_view field, const ParameterMap& params);

/// Builds a preset. Missing parameters take their defaults; unknown keys, values out of range,
/// non-finite values and an unknown name throw DiagnosticError (an std::invalid_argument) with a
/// message naming the offending key (checkParameters). The airspeed is used only by
/// "linear-shear" and must then be finite and > 0.
WindFieldPtr makeField(std::string_view name, const ParameterMap& params, double airspeed);

/// Central-difference Jacobian of field.velocity at p and time t with step `step` (km); for checks and for
/// fields without an analytic Jacobian.
Mat2 numericJacobian(const WindField& field, const Vec2& p, double t, double step);

// The presets' evaluations are defined here, inline: the integrators call them through the final
// classes (see core/src/fields/field_dispatch.hpp), so they inline into the extremal equations' hot loop.

inline Mat2 LinearShearField::jacobian(const Vec2&, double) const
{
    Mat2 j;
    j << 0.0, -m_rate, 0.0, 0.0;
    return j;
}

inline void LinearShearField::velocityAndJacobian(const Vec2& p, double, Vec2& w, Mat2& j) const
{
    w = velocity(p, kStationaryTime);
    j = jacobian(p, kStationaryTime);
}

inline Vec2 RotationField::velocity(const Vec2& p, double) const
{
    const Vec2 r = p - m_c;
    return {-m_omega * r.y(), m_omega * r.x()};
}

inline Mat2 RotationField::jacobian(const Vec2&, double) const
{
    Mat2 j;
    j << 0.0, -m_omega, m_omega, 0.0;
    return j;
}

inline void RotationField::velocityAndJacobian(const Vec2& p, double, Vec2& w, Mat2& j) const
{
    w = velocity(p, kStationaryTime);
    j = jacobian(p, kStationaryTime);
}

inline Vec2 VortexField::velocity(const Vec2& p, double) const
{
    const Vec2 r = p - m_c;
    const double g = m_k * std::exp(-r.squaredNorm() / (m_r0 * m_r0));
    return {-g * r.y(), g * r.x()};
}

inline void VortexField::velocityAndJacobian(const Vec2& p, double, Vec2& w, Mat2& j) const
{
    // w = g(r)·(−ry, rx) with g = k·exp(−|r|²/r0²), ∂g/∂r = −2g·r/r0².
    const Vec2 r = p - m_c;
    const double g = m_k * std::exp(-r.squaredNorm() / (m_r0 * m_r0));
    const double s = -2.0 * g / (m_r0 * m_r0);
    const double gx = s * r.x(), gy = s * r.y();
    w = Vec2(-g * r.y(), g * r.x());
    j << -gx * r.y(), -gy * r.y() - g,
         gx * r.x() + g, gy * r.x();
}

inline Mat2 VortexField::jacobian(const Vec2& p, double) const
{
    Vec2 w;
    Mat2 j;
    velocityAndJacobian(p, kStationaryTime, w, j);
    return j;
}

inline Vec2 JetField::velocity(const Vec2& p, double) const { return {m_U * std::sin(m_k * p.y()), 0.0}; }

inline void JetField::velocityAndJacobian(const Vec2& p, double, Vec2& w, Mat2& j) const
{
    const double phase = m_k * p.y();
    const double sn = std::sin(phase), cs = std::cos(phase); // one sincos
    w = Vec2(m_U * sn, 0.0);
    j << 0.0, m_shear * cs, 0.0, 0.0;
}

inline void LinearShearField::velocityJacobianCurvature(const Vec2& p, double, Vec2& w, Mat2& j, WindCurvature& c) const
{
    velocityAndJacobian(p, kStationaryTime, w, j);
    c = {}; // linear in y
}

inline void RotationField::velocityJacobianCurvature(const Vec2& p, double, Vec2& w, Mat2& j, WindCurvature& c) const
{
    velocityAndJacobian(p, kStationaryTime, w, j);
    c = {}; // linear
}

inline void VortexField::velocityJacobianCurvature(const Vec2& p, double, Vec2& w, Mat2& j, WindCurvature& c) const
{
    // With a = −2/r0², g = k·exp(−|r|²/r0²), ∂g/∂x = a g rx, ∂g/∂y = a g ry, u = −g ry, v = g rx:
    //   u_xx = −a g ry (a rx² + 1),  u_xy = −a g rx (a ry² + 1),  u_yy = −a g ry (a ry² + 3),
    //   v_xx =  a g rx (a rx² + 3),  v_xy =  a g ry (a rx² + 1),  v_yy =  a g rx (a ry² + 1).
    velocityAndJacobian(p, kStationaryTime, w, j);
    const Vec2 r = p - m_c;
    const double a = -2.0 / (m_r0 * m_r0);
    const double g = m_k * std::exp(-r.squaredNorm() / (m_r0 * m_r0));
    const double ag = a * g, ax2 = a * r.x() * r.x(), ay2 = a * r.y() * r.y();
    c.uxx = -ag * r.y() * (ax2 + 1.0);
    c.uxy = -ag * r.x() * (ay2 + 1.0);
    c.uyy = -ag * r.y() * (ay2 + 3.0);
    c.vxx = ag * r.x() * (ax2 + 3.0);
    c.vxy = ag * r.y() * (ax2 + 1.0);
    c.vyy = ag * r.x() * (ay2 + 1.0);
}

inline void JetField::velocityJacobianCurvature(const Vec2& p, double, Vec2& w, Mat2& j, WindCurvature& c) const
{
    const double phase = m_k * p.y();
    const double sn = std::sin(phase), cs = std::cos(phase);
    w = Vec2(m_U * sn, 0.0);
    j << 0.0, m_shear * cs, 0.0, 0.0;
    c = {};
    c.uyy = -m_shear * m_k * sn; // u = U sin(k y): u_yy = −U k² sin(k y)
}

inline Mat2 JetField::jacobian(const Vec2& p, double) const
{
    Mat2 j;
    j << 0.0, m_shear * std::cos(m_k * p.y()), 0.0, 0.0;
    return j;
}

} // namespace zermelo
