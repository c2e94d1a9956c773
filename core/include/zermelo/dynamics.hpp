/// The equations of motion, Zermelo's navigation equation and the costate/Hamiltonian checks.
#pragma once

#include "zermelo/types.hpp"
#include "zermelo/wind_field.hpp"

#include <array>

namespace zermelo {

/// Ground velocity f = V·e_β + w(p) (MATH.md, dynamics).
inline Vec2 groundVelocity(const WindField& field, double airspeed, const Vec2& p, double beta)
{
    return airspeed * headingVector(beta) + field.velocity(p);
}

/// Zermelo's navigation equation:
///   dβ/dt = v_x sin²β + (u_x − v_y) sin β cos β − u_y cos²β.
double headingRate(const Mat2& jacobian, double beta);

/// Costate λ = −e_β / (V + u cos β + v sin β) of a time-optimal extremal (the seed's eq. 2.14 has
/// the opposite sign). Undefined (infinite) where the denominator vanishes.
Vec2 costate(const WindField& field, double airspeed, const Vec2& p, double beta);

/// The Hamiltonian H = 1 + λ·f, zero along every time-optimal extremal (free final time).
double hamiltonian(const WindField& field, double airspeed, const Vec2& p, double beta);

/// V + w·e_β: positive along a time-optimal (minimum-principle) extremal. Where it is ≤ 0 the
/// extremal maximises rather than minimises the Hamiltonian.
double headingSpeedMargin(const WindField& field, double airspeed, const Vec2& p, double beta);

/// State (x, y, β) of the extremal ODE, as used with Boost.Odeint.
using ExtremalState = std::array<double, 3>;

/// Right-hand side of the extremal system for Boost.Odeint. direction = +1 integrates forward in
/// time; direction = −1 integrates backward (the state then moves along the extremal towards its
/// past, so the parameter is the time-to-go from the starting state).
struct ExtremalRhs {
    const WindField* field;
    double airspeed;
    double direction = 1.0;
    void operator()(const ExtremalState& s, ExtremalState& ds, double /*t*/) const;
};

} // namespace zermelo
