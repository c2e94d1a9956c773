#include "zermelo/numerics/dynamics.hpp"

namespace zermelo {

double headingRate(const Mat2& j, double beta)
{
    // Zermelo's navigation equation (seed eq. 2.15, core/MATH.md § Zermelo's navigation equation):
    //   dβ/dt = v_x sin²β + (u_x − v_y) sin β cos β − u_y cos²β.
    return headingRate(j, std::cos(beta), std::sin(beta));
}

double headingSpeedMargin(const WindField& field, double airspeed, const Vec2& p, double beta, double t)
{
    return airspeed + field.velocity(p, t).dot(headingVector(beta));
}

Vec2 costate(const WindField& field, double airspeed, const Vec2& p, double beta, double t)
{
    // λ = −e_β / (V + w·e_β): solves 1 + λ·f = 0 and λ·∂f/∂β = 0 (seed eq. 2.13; the seed's 2.14
    // has the opposite sign, which would give H = 2: core/MATH.md § Hamiltonian and costate).
    return -headingVector(beta) / headingSpeedMargin(field, airspeed, p, beta, t);
}

double hamiltonian(const WindField& field, double airspeed, const Vec2& p, double beta, double t)
{
    return 1.0 + costate(field, airspeed, p, beta, t).dot(groundVelocity(field, airspeed, p, beta, t));
}

void ExtremalRhs::operator()(const ExtremalState& s, ExtremalState& ds, double tau) const
{
    const Vec2 p(s[0], s[1]);
    const double beta = s[2];
    Vec2 w;
    Mat2 j;
    field->velocityAndJacobian(p, clock + direction * tau, w, j);
    ds[0] = direction * (airspeed * std::cos(beta) + w.x());
    ds[1] = direction * (airspeed * std::sin(beta) + w.y());
    ds[2] = direction * headingRate(j, std::cos(beta), std::sin(beta));
}

} // namespace zermelo
