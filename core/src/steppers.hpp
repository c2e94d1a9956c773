// The Dormand–Prince stepper with dense output that the integrators use, built from odeint's parts.
#pragma once

#include "zermelo/dynamics.hpp"

#include <boost/numeric/odeint.hpp>

#include <cmath>

namespace zermelo::detail {

namespace odeint = boost::numeric::odeint;

/// odeint's default step-size rule, unchanged (the same step sizes), except that the bound 5^−order
/// on the error of an accepted step is computed once instead of with a call of pow per step.
class StepAdjuster {
public:
    double decrease_step(double dt, double error, int errorOrder) const
    {
        return dt * std::max(0.9 * std::pow(error, -1.0 / (errorOrder - 1)), 0.2);
    }
    double increase_step(double dt, double error, int stepperOrder)
    {
        if (error < 0.5) {
            if (stepperOrder != m_order) {
                m_order = stepperOrder;
                m_smallest = std::pow(5.0, -stepperOrder); // the step grows at most fivefold
            }
            dt *= 0.9 * std::pow(std::max(m_smallest, error), -1.0 / stepperOrder);
        }
        return dt;
    }
    bool check_step_size_limit(double) const { return true; } // no largest step
    double get_max_dt() const { return 0.0; }

private:
    int m_order = 0;
    double m_smallest = 0.0;
};

using DenseDopri5 = odeint::dense_output_runge_kutta<odeint::controlled_runge_kutta<
    odeint::runge_kutta_dopri5<HeadingVectorState>,
    odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>, StepAdjuster,
    odeint::initially_resizer, odeint::explicit_error_stepper_fsal_tag>>;

/// Dormand–Prince 5(4) with step control to absTol + relTol·(|x| + dt·|dx/dt|) and dense output.
inline DenseDopri5 denseDopri5(double absTol, double relTol)
{
    using Controlled = DenseDopri5::controlled_stepper_type;
    return DenseDopri5(Controlled(Controlled::error_checker_type(absTol, relTol)));
}

} // namespace zermelo::detail
