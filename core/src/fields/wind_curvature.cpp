// Second derivatives of a wind field where no exact formula is given: central differences.
#include "zermelo/fields/expression_field.hpp"
#include "zermelo/fields/wind_field.hpp"

#include <algorithm>
#include <cmath>

namespace zermelo {

void WindField::velocityJacobianCurvature(const Vec2& p, double t, Vec2& w, Mat2& j, WindCurvature& c) const
{
    // Central differences of the Jacobian, step 1e-5·max(1, |p|) km: with an exact Jacobian the
    // truncation error is O(step²·|w''''|) and the rounding error O(ε·|w'|/step).
    velocityAndJacobian(p, t, w, j);
    const double s = 1e-5 * std::max(1.0, p.norm());
    const Mat2 jx = (jacobian(p + Vec2(s, 0.0), t) - jacobian(p - Vec2(s, 0.0), t)) / (2.0 * s);
    const Mat2 jy = (jacobian(p + Vec2(0.0, s), t) - jacobian(p - Vec2(0.0, s), t)) / (2.0 * s);
    c.uxx = jx(0, 0);
    c.uxy = 0.5 * (jy(0, 0) + jx(0, 1)); // ∂²u/∂x∂y both ways, averaged
    c.uyy = jy(0, 1);
    c.vxx = jx(1, 0);
    c.vxy = 0.5 * (jy(1, 0) + jx(1, 1));
    c.vyy = jy(1, 1);
}

void ExpressionField::velocityJacobianCurvature(const Vec2& p, double t, Vec2& w, Mat2& j, WindCurvature& c) const
{
    // The nine-point stencil of step h = jacobianStep(): its four axis points give the Jacobian
    // exactly as jacobian() does, and with the centre and the diagonals the second differences
    //   f_xx ≈ (f(+x) − 2 f + f(−x)) / h²,  f_xy ≈ (f(+x+y) − f(+x−y) − f(−x+y) + f(−x−y)) / (4h²),
    // accurate to O(h²) plus rounding O(ε·|w|/h²), about 1e-5 relative at the default step.
    const double h = m_step;
    w = velocity(p, t);
    const Vec2 xp = velocity(p + Vec2(h, 0.0), t), xm = velocity(p - Vec2(h, 0.0), t);
    const Vec2 yp = velocity(p + Vec2(0.0, h), t), ym = velocity(p - Vec2(0.0, h), t);
    const Vec2 pp = velocity(p + Vec2(h, h), t), pm = velocity(p + Vec2(h, -h), t);
    const Vec2 mp = velocity(p + Vec2(-h, h), t), mm = velocity(p + Vec2(-h, -h), t);
    j.col(0) = (xp - xm) / (2.0 * h);
    j.col(1) = (yp - ym) / (2.0 * h);
    const double h2 = h * h;
    const Vec2 dxx = (xp - 2.0 * w + xm) / h2, dyy = (yp - 2.0 * w + ym) / h2;
    const Vec2 dxy = (pp - pm - mp + mm) / (4.0 * h2);
    c = {dxx.x(), dxy.x(), dyy.x(), dxx.y(), dxy.y(), dyy.y()};
}

} // namespace zermelo
