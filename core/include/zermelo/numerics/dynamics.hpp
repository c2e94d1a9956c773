/// The equations of motion, Zermelo's navigation equation and the costate/Hamiltonian checks.
#pragma once

#include "zermelo/base/types.hpp"
#include "zermelo/fields/wind_field.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace zermelo {

/// Ground velocity f = V·e_β + w(p, t) at clock time t (core/MATH.md § Dynamics).
inline Vec2 groundVelocity(const WindField& field, double airspeed, const Vec2& p, double beta, double t)
{
    return airspeed * headingVector(beta) + field.velocity(p, t);
}

/// √(V² − w⊥²): the part of the airspeed V left along a straight ground track once the heading
/// cancels the cross wind w⊥ (the wind's component across the track); NaN where |w⊥| > V, where
/// no heading holds the track (core/MATH.md § Straight tracks).
inline double trackAirspeed(double airspeed, double crossWind) { return std::sqrt(airspeed * airspeed - crossWind * crossWind); }

/// The ground speed along a straight track with the heading that cancels the cross wind:
/// w∥ + √(V² − w⊥²), w = w∥ e + w⊥ n for the track's direction e and its normal n; NaN where
/// |w⊥| > V. The track can be flown where this is positive.
inline double trackGroundSpeed(double airspeed, double alongWind, double crossWind)
{
    return alongWind + trackAirspeed(airspeed, crossWind);
}

/// The air velocity V e_β that holds the ground track e (n: e turned by +90°) against the cross
/// wind w⊥: √(V² − w⊥²) e − w⊥ n, with w⊥ clamped to [−V, V] (where the cross wind is too strong,
/// the heading straight across the track, the nearest to holding it).
inline Vec2 trackAirVelocity(double airspeed, double crossWind, const Vec2& e, const Vec2& n)
{
    const double across = std::clamp(crossWind, -airspeed, airspeed);
    return trackAirspeed(airspeed, across) * e - across * n;
}

/// Zermelo's navigation equation with the heading given by its cosine and sine:
///   dβ/dt = v_x sin²β + (u_x − v_y) sin β cos β − u_y cos²β,
/// the Jacobian taken at the point and the time (core/MATH.md § Winds that change with time).
inline double headingRate(const Mat2& j, double cosBeta, double sinBeta)
{
    return j(1, 0) * sinBeta * sinBeta + (j(0, 0) - j(1, 1)) * sinBeta * cosBeta - j(0, 1) * cosBeta * cosBeta;
}

/// Zermelo's navigation equation, dβ/dt at heading β.
double headingRate(const Mat2& jacobian, double beta);

/// Costate λ = −e_β / (V + u cos β + v sin β) at (p, t), the costate normalised to H = 0 at that
/// instant (the seed's eq. 2.14 has the opposite sign). In a stationary wind it is the costate of
/// the extremal all along; in one that changes with time only at arrival, where H = 0 holds
/// (core/MATH.md § Winds that change with time). Undefined (infinite) where the denominator vanishes.
Vec2 costate(const WindField& field, double airspeed, const Vec2& p, double beta, double t);

/// H = 1 + λ·f with λ = costate(…): zero by construction (to rounding), a check of the formulas
/// only. The Hamiltonian of an independently integrated costate is conserved only in a
/// stationary wind (core/MATH.md § Conservation of the Hamiltonian).
double hamiltonian(const WindField& field, double airspeed, const Vec2& p, double beta, double t);

/// V + w(p, t)·e_β: positive along a time-optimal (minimum-principle) extremal of a stationary
/// wind. Where it is ≤ 0 the extremal maximises rather than minimises the Hamiltonian. In a wind
/// that changes with time its sign at arrival decides (core/MATH.md § Winds that change with time).
double headingSpeedMargin(const WindField& field, double airspeed, const Vec2& p, double beta, double t);

/// State (x, y, β) of the extremal ODE, as used with Boost.Odeint.
using ExtremalState = std::array<double, 3>;

/// Right-hand side of the extremal system for Boost.Odeint. direction = +1 integrates forward in
/// time; direction = −1 integrates backward (the state then moves along the extremal towards its
/// past, so the parameter is the time-to-go from the starting state). The integration's parameter
/// τ starts at 0; the wind is taken at the clock time clock + direction·τ, clock being the time of
/// the starting state (the departure forward, the arrival backward).
struct ExtremalRhs {
    const WindField* field;
    double airspeed;
    double direction = 1.0;
    double clock = 0.0;
    void operator()(const ExtremalState& s, ExtremalState& ds, double tau) const;
};

/// State (x, y, c, s) of the extremal ODE with the heading carried as the vector (c, s) ∝ e_β.
/// The integrators use this form: it needs no trigonometry (e_β turns at the rate dβ/dt, so
/// d(c, s)/dt = dβ/dt · (−s, c)) and its error control does not loosen as β winds up.
using HeadingVectorState = std::array<double, 4>;

/// Right-hand side of the extremal system in the (x, y, c, s) form; direction as in ExtremalRhs.
/// The exact flow keeps |(c, s)| = 1; the heading is normalised before use to second order in the
/// integration's drift from there (one Newton step for 1/|(c, s)| from 1, no square root or
/// division), so that drift, of the order of the tolerance, changes neither motion nor heading.
/// Field is WindField or one of its final classes (whose evaluation then inlines). The clock as in
/// ExtremalRhs.
template <class Field = WindField>
struct HeadingVectorRhs {
    const Field* field;
    double airspeed;
    double direction = 1.0;
    double clock = 0.0;
    void operator()(const HeadingVectorState& s, HeadingVectorState& ds, double tau) const
    {
        const double inv = 1.5 - 0.5 * (s[2] * s[2] + s[3] * s[3]); // 1/r + O((r − 1)²)
        const double c = s[2] * inv, sn = s[3] * inv;
        Vec2 w;
        Mat2 j;
        field->velocityAndJacobian(Vec2(s[0], s[1]), clock + direction * tau, w, j);
        const double rate = direction * headingRate(j, c, sn);
        ds[0] = direction * (airspeed * c + w.x());
        ds[1] = direction * (airspeed * sn + w.y());
        ds[2] = -rate * sn;
        ds[3] = rate * c;
    }
};

/// State (x, y, c, s, δx, δy, δβ) of an extremal with its Jacobi field: (x, y, c, s) as in
/// HeadingVectorState, and (δx, δy, δβ) = ∂(x, y, β)/∂β0, the derivative with respect to the
/// heading the extremal starts with (δx = δy = 0, δβ = 1 at the start).
using JacobiState = std::array<double, 7>;

/// Right-hand side of the extremal system with its variational equations (direction as in
/// ExtremalRhs). Writing r(x, β) = v_x sin²β + (u_x − v_y) sin β cos β − u_y cos²β for Zermelo's
/// equation, the variations obey
///   d(δx)/dt = −V sin β δβ + u_x δx + u_y δy,    d(δy)/dt = V cos β δβ + v_x δx + v_y δy,
///   d(δβ)/dt = r_β δβ + r_x δx + r_y δy,
///   r_β = 2 sin β cos β (v_x + u_y) + (u_x − v_y)(cos²β − sin²β),
///   r_x = v_xx sin²β + (u_xx − v_xy) sin β cos β − u_xy cos²β,
///   r_y = v_xy sin²β + (u_xy − v_yy) sin β cos β − u_yy cos²β,
/// all multiplied by the direction, every coefficient at the clock time clock + direction·τ (as in
/// ExtremalRhs; core/MATH.md § Winds that change with time). The fan of extremals from the start
/// focuses where (δx, δy) × dx/dt changes sign: a conjugate point (core/MATH.md § Conjugate points).
template <class Field = WindField>
struct JacobiRhs {
    const Field* field;
    double airspeed;
    double direction = 1.0;
    double clock = 0.0;
    void operator()(const JacobiState& s, JacobiState& ds, double tau) const
    {
        const double inv = 1.5 - 0.5 * (s[2] * s[2] + s[3] * s[3]); // as in HeadingVectorRhs
        const double c = s[2] * inv, sn = s[3] * inv;
        Vec2 w;
        Mat2 j;
        WindCurvature k;
        field->velocityJacobianCurvature(Vec2(s[0], s[1]), clock + direction * tau, w, j, k);
        const double ux = j(0, 0), uy = j(0, 1), vx = j(1, 0), vy = j(1, 1);
        const double ss = sn * sn, sc = sn * c, cc = c * c;
        const double rate = direction * (vx * ss + (ux - vy) * sc - uy * cc);
        const double rBeta = 2.0 * sc * (vx + uy) + (ux - vy) * (cc - ss);
        const double rX = k.vxx * ss + (k.uxx - k.vxy) * sc - k.uxy * cc;
        const double rY = k.vxy * ss + (k.uxy - k.vyy) * sc - k.uyy * cc;
        const double dx = s[4], dy = s[5], db = s[6];
        ds[0] = direction * (airspeed * c + w.x());
        ds[1] = direction * (airspeed * sn + w.y());
        ds[2] = -rate * sn;
        ds[3] = rate * c;
        ds[4] = direction * (-airspeed * sn * db + ux * dx + uy * dy);
        ds[5] = direction * (airspeed * c * db + vx * dx + vy * dy);
        ds[6] = direction * (rBeta * db + rX * dx + rY * dy);
    }
};

/// Crossings of the short arc of heading vectors from (cP, sP) to (cQ, sQ) through the branch cut
/// of atan2 (the −x axis): +1 counter-clockwise, −1 clockwise, 0 for none. Valid for turns of less
/// than π, as within one integration step; atan2(s, c) plus 2π times the crossings summed along a
/// path is then a continuous heading, with no trigonometry per step.
inline int branchCrossings(double cP, double sP, double cQ, double sQ)
{
    // atan2 puts s = −0 on the lower side (−π), so the halves are told apart by the sign bit.
    const bool upperP = !std::signbit(sP), upperQ = !std::signbit(sQ);
    if (upperP == upperQ)
        return 0;
    const double cross = cP * sQ - sP * cQ;
    if (cross == 0.0) // no turn at all, from s = +0 to s = −0 (or back)
        return cP + cQ < 0.0 ? (upperP ? 1 : -1) : 0;
    if (cross > 0.0)
        return upperP ? 1 : 0; // counter-clockwise: upper → lower through −x, lower → upper through +x
    return upperP ? 0 : -1;    // clockwise: upper → lower through +x, lower → upper through −x
}

} // namespace zermelo
