// The closed-form extremals of the linear shear, shared by the solver and the families
// (not part of the public API).
#pragma once

#include "zermelo/base/solution.hpp"
#include "zermelo/base/types.hpp"

#include <cmath>

namespace zermelo::detail {

// Closed form of the extremals of the linear shear u = −r·y, v = 0 with r = V_field/h
// (core/MATH.md § The linear shear).
// Zermelo's equation reduces to dβ/dt = r cos²β, so along an extremal tan β − tan β0 = r (t − t0) and
// β stays on the branch of β0 (sec β keeps its sign σ). With h = V/r (V the scenario's airspeed):
//   y − y0 = h (sec β − sec β0),
//   x − x0 = (h/2)[artanh(sin β) − artanh(sin β0) − sec β0 tan β0 + 2 sec β0 tan β − sec β tan β]
//            − y0 (tan β − tan β0),
// the last term appearing when the reference point is off the zero-wind line. Near β0 = ±π/2 the
// secants are huge and the printed form cancels catastrophically, so it is evaluated in the
// algebraically equal form below, with a = tan β0, b = tan β, d = b − a, sa = sec β0, sb = sec β:
//   sb − sa = d (a + b) / (sa + sb),
//   −sa a + 2 sa b − sb b = d [1 − d (a + b) + P] / (sa + sb),   P = sa sb − a b = (1 + a² + b²)/(sa sb + a b),
//   artanh(sin β) = σ asinh(tan β).
// Every term is then a product or a sum of like-signed quantities.
class ShearExtremal {
public:
    ShearExtremal(const Vec2& p0, double beta0, double rate, double airspeed)
        : m_p0(p0), m_beta0(beta0), m_h(airspeed / rate)
    {
        double c = std::cos(beta0);
        const double s = std::sin(beta0);
        if (std::abs(c) < 1e-150) // never for a double angle, but keeps a, sa finite regardless
            c = std::copysign(1e-150, c == 0.0 ? 1.0 : c);
        m_sigma = c > 0.0 ? 1.0 : -1.0;
        m_a = s / c;
        m_sa = 1.0 / c;
        m_asinhA = std::asinh(m_a);
        m_atanA = std::atan(m_a);
    }

    /// The same from tan β0 and the branch σ = sign(cos β0) directly, exact where β0 is close to
    /// ±π/2 and tan β0 huge (the angle itself would lose those digits).
    ShearExtremal(const Vec2& p0, double tanBeta0, double sigma, double rate, double airspeed)
        : m_p0(p0), m_beta0(wrapAngle(std::atan(tanBeta0) + (sigma < 0.0 ? kPi : 0.0))),
          m_h(airspeed / rate), m_sigma(sigma < 0.0 ? -1.0 : 1.0), m_a(tanBeta0),
          m_sa(m_sigma * std::sqrt(1.0 + tanBeta0 * tanBeta0)), m_asinhA(std::asinh(tanBeta0)),
          m_atanA(std::atan(tanBeta0))
    {
    }

    /// The point where tan β has changed by d = r·(t − t0).
    PathSample at(double d, double t) const
    {
        const double b = m_a + d;
        const Vec2 x = m_p0 + displacement(m_a, m_sa, m_sigma, m_h, d, std::asinh(b) - m_asinhA, m_p0.y());
        return {t, x.x(), x.y(), m_beta0 + (std::atan(b) - m_atanA)};
    }

    /// asinh b − asinh a = asinh(b √(1+a²) − a √(1+b²)) (sinh of a difference), one logarithm
    /// instead of two; the argument is d(a + b)/(b √(1+a²) + a √(1+b²)) where a and b have one
    /// sign, so it keeps its digits when b is close to a, where the two asinh would cancel.
    /// (b = a = 0 makes it 0/0: the two asinh then.)
    static double asinhDifference(double b, double a)
    {
        const double ra = std::sqrt(1.0 + a * a), rb = std::sqrt(1.0 + b * b);
        const double arg = a * b >= 0.0 ? (b - a) * (a + b) / (b * ra + a * rb) : b * ra - a * rb;
        return std::isfinite(arg) ? std::asinh(arg) : std::asinh(b) - std::asinh(a); // (overflow: tan β beyond 1e154)
    }

    /// The displacement x − x0 along the extremal of branch sigma from tan β0 = a (sa = sec β0, y0
    /// its ordinate) to where tan β = b = a + d, in the cancellation-free form above, given
    /// asinh b − asinh a. Needs no angle, so a root search over extremals pays for no arctangent.
    static Vec2 displacement(double a, double sa, double sigma, double h, double d, double asinhDiff, double y0)
    {
        const double b = a + d;
        const double sb = sigma * std::sqrt(1.0 + b * b);
        const double ab = a * b;
        const double p = ab >= 0.0 ? (1.0 + a * a + b * b) / (sa * sb + ab) : sa * sb - ab;
        const double inv = 1.0 / (sa + sb);
        const double dy = h * d * (a + b) * inv;
        const double e = d * (1.0 - d * (a + b) + p) * inv;
        const double dx = 0.5 * h * (sigma * asinhDiff + e) - y0 * d;
        return {dx, dy};
    }

private:
    Vec2 m_p0;
    double m_beta0, m_h;
    double m_sigma = 1.0, m_a = 0.0, m_sa = 1.0, m_asinhA = 0.0, m_atanA = 0.0;
};

} // namespace zermelo::detail
