/// When a closed form answers Zermelo's problem: the one rule the solver, the document and the
/// command line share.
#pragma once

#include "zermelo/base/types.hpp"
#include "zermelo/fields/wind_field.hpp"

#include <functional>

namespace zermelo {

/// The closed forms of the core.
enum class ClosedForm {
    None,         ///< no closed form: shooting
    StraightLine, ///< calm or uniform wind: constant heading, straight ground track (solveUniformWind)
    LinearShear,  ///< the linear shear with B on its zero-wind line y = 0 (solveLinearShear)
    UniformInSpace ///< a wind uniform in space that changes with time, w(t) (solveUniformInSpace)
};

/// The closed form for this field and target: StraightLine for CalmField and UniformField,
/// LinearShear for a LinearShearField when |y_B| ≤ 1e-12·(1 + |B|), UniformInSpace for a
/// TidalField, None otherwise.
ClosedForm closedFormFor(const WindField& field, const Vec2& target);

/// B lies on the linear shear's zero-wind line y = 0, to 1e-12·(1 + |B|).
bool onShearAxis(const Vec2& target);

/// The least flight time of a wind uniform in space w(t), with drift(t) = W(t) an antiderivative
/// of w (km): the least root T in (0, tMax] of g(T) = |B − A − (W(t0 + T) − W(t0))| − V·T
/// (core/MATH.md § A wind uniform in space). No initial guess: g is sampled on `steps` equal steps
/// of (0, tMax] and its first change of sign bisected to round-off; the work is `steps` + 200
/// evaluations of drift. NaN when g keeps its sign on the samples (no arrival by tMax, or one
/// only where g touches zero between two samples). Throws std::invalid_argument unless V > 0,
/// tMax > 0, depart is finite and 1 ≤ steps ≤ 10⁷.
double uniformInSpaceTime(const Vec2& start, const Vec2& target, double airspeed, double depart,
                          const std::function<Vec2(double)>& drift, double tMax, int steps);

} // namespace zermelo
