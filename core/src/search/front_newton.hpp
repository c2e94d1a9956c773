// The Newton stage of the front search: a root of x(β, t) = goal from a candidate cell, with the
// exact Jacobian [∂x/∂β, ẋ] of each shot (not part of the public API).
#pragma once

#include "search/front_interval.hpp"
#include "search/front_rays.hpp"
#include "numerics/steppers.hpp"

#include "zermelo/fields/wind_field.hpp"
#include "zermelo/numerics/dynamics.hpp"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <type_traits>

namespace zermelo::detail {

/// The Newton stage: from a start (β, t) inside a candidate cell, Newton's method on
/// F(β, t) = x(β, t) − goal, each iterate a single shot of the extremal with its Jacobi field.
/// Field is WindField or one of its final classes.
template <class Field>
class FrontNewton {
public:
    /// One shot: the extremal with initial heading β flown for time t.
    struct Shot {
        bool ok = false;
        Vec2 x, dx, v;         ///< x, ∂x/∂β and ẋ at t
        double betaEnd = 0.0;  ///< the heading at t (rad)
        std::size_t steps = 0; ///< the integrator's tries, rejected ones included (the work done)
    };

    FrontNewton(const Field& field, const FrontFrame& frame) : m_field(field), m_frame(frame) {}

    /// The presets that withConcreteField inlines have exact second derivatives; any other field
    /// may take them by finite differences (WindField's default).
    static constexpr bool kExactCurvature = !std::is_same_v<Field, WindField>;

    /// x, ∂x/∂β and ẋ at time t of the extremal with initial heading beta: Bulirsch–Stoer where
    /// the wind's second derivatives are exact, else Dormand–Prince (steppers.hpp).
    Shot shoot(double beta, double t, double relTol) const
    {
        const double absTol = relTol * 0.1 * std::max(m_frame.goalDistance, 1e-3);
        if constexpr (kExactCurvature)
            return shootWith(JacobiShooter(absTol, relTol), beta, t);
        else
            return shootWith(JacobiDopri5(JacobiErrorChecker(absTol, relTol)), beta, t);
    }

    /// The root from the start, or nothing when Newton does not come within the frame's acceptMiss
    /// of the goal. Shots at 1e-9 until within 1e-6 |goal − origin|, then at the fine tolerance;
    /// each step is that of the exact linearisation, [∂x/∂β, ẋ]·(Δβ, Δt) = −F, shortened to at most
    /// two of the start's cells in each direction.
    /// With `work`, the integration steps of every shot are added to it (the search's budget).
    std::optional<Root> solve(const NewtonStart& start, std::int64_t* work = nullptr) const
    {
        const FrontFrame& f = m_frame;
        double beta = start.beta, t = start.time;
        Root best;
        double relTol = 1e-9; // until close, then the fine tolerance
        for (int it = 0; it < f.tuning.newtonIterations; ++it) {
            const Shot s = shoot(beta, t, relTol);
            if (work)
                *work += static_cast<std::int64_t>(s.steps);
            if (!s.ok)
                break;
            const Vec2 miss = s.x - f.goal;
            const double missNorm = miss.norm();
            if (relTol <= f.fineRelTol && missNorm < best.miss)
                best = {beta, t, missNorm, s.betaEnd, s.dx, s.v};
            if (missNorm <= f.tightMiss && relTol <= f.fineRelTol)
                break;
            if (missNorm < 1e-6 * f.goalDistance && relTol > f.fineRelTol) {
                relTol = f.fineRelTol;
                continue; // the same point once more at the fine tolerance
            }
            const double det = cross(s.dx, s.v);
            if (!(std::abs(det) > 1e-14 * s.dx.norm() * s.v.norm()))
                break; // a fold: the linearisation is singular
            Vec2 step = -solve2(s.dx, s.v, miss, det);
            const double scale = std::max({1.0, std::abs(step.x()) / (2.0 * start.dBeta), std::abs(step.y()) / (2.0 * start.dTime)});
            step /= scale;
            beta += step.x();
            t += step.y();
            if (!(t > 0.0) || t > 1.05 * f.horizon)
                break;
        }
        if (!(best.miss <= f.acceptMiss))
            return std::nullopt;
        best.beta = wrapAngle(best.beta);
        return best;
    }

private:
    template <class Stepper>
    Shot shootWith(Stepper stepper, double beta, double t) const
    {
        namespace odeint = boost::numeric::odeint;
        const FrontFrame& f = m_frame;
        Shot out;
        const JacobiRhs<Field> rhs{&m_field, f.airspeed, f.direction, f.clock};
        JacobiState s{f.origin.x(), f.origin.y(), std::cos(beta), std::sin(beta), 0.0, 0.0, 1.0};
        double now = 0.0, dt = std::min(t, 0.05 * f.goalDistance / (f.airspeed + f.originWind));
        std::size_t& steps = out.steps;
        while (now < t) {
            if (++steps > f.maxSteps)
                return out;
            dt = std::min(dt, t - now);
            int rejected = 0;
            while (stepper.try_step(rhs, s, now, dt) == odeint::fail) {
                ++steps;
                if (++rejected > 500 || !(dt > 0.0))
                    return out;
            }
            if (!std::all_of(s.begin(), s.end(), [](double v) { return std::isfinite(v); }))
                return out;
            if (t - now <= 1e-15 * t)
                now = t;
        }
        JacobiState ds{};
        rhs(s, ds, t);
        out.ok = true;
        out.x = Vec2(s[0], s[1]);
        out.dx = Vec2(s[4], s[5]);
        out.v = Vec2(ds[0], ds[1]); // ∂x/∂t, t the time along the direction of integration
        out.betaEnd = std::atan2(s[3], s[2]);
        return out;
    }

    const Field& m_field;
    const FrontFrame& m_frame;
};

} // namespace zermelo::detail
