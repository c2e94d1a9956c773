// The dispatcher and the helpers shared by the solvers.
#include "zermelo/search/solver.hpp"

#include "zermelo/closed_form/closed_form.hpp"

#include "search/solver_detail.hpp"

#include <algorithm>

namespace zermelo {

void detail::finishSolution(Solution& sol)
{
    std::sort(sol.candidates.begin(), sol.candidates.end(),
              [](const Extremal& a, const Extremal& b) { return a.time < b.time; });
    // Merge duplicates: one extremal bracketed twice, or reached from two branches.
    std::vector<Extremal> unique;
    for (auto& c : sol.candidates) {
        // An extremal is fixed by A and β_A, so two candidates this close are one.
        const bool dup = std::any_of(unique.begin(), unique.end(), [&](const Extremal& u) {
            return std::abs(u.time - c.time) <= 1e-8 * c.time
                && std::abs(wrapAngleSigned(u.headingStart - c.headingStart)) < 1e-5;
        });
        if (!dup)
            unique.push_back(std::move(c));
    }
    sol.candidates = std::move(unique);
    if (sol.candidates.empty())
        return;
    sol.status = SolveStatus::Converged;
    sol.diagnostic = {};
    sol.message.clear();
    sol.travelTime = sol.candidates.front().time;
    sol.headingAtStart = sol.candidates.front().headingStart;
    sol.headingAtTarget = sol.candidates.front().headingEnd;
}

Solution solve(const Scenario& scenario, const SolverOptions& options)
{
    if (auto err = validateScenario(scenario))
        return detail::failure(SolveStatus::InvalidInput,
                               options.method == MethodChoice::Shooting ? SolveMethod::Shooting : SolveMethod::ClosedForm,
                               *err);
    const ClosedForm closed = closedFormFor(*scenario.field, scenario.target);
    switch (options.method) {
    case MethodChoice::Shooting:
        return solveShooting(scenario, options);
    case MethodChoice::ClosedForm:
        if (closed == ClosedForm::None)
            return detail::failure(SolveStatus::InvalidInput, SolveMethod::ClosedForm,
                                   Diagnostic(DiagnosticCode::NoClosedForm, {scenario.field->name()}));
        break;
    case MethodChoice::Automatic:
        break;
    }
    if (closed == ClosedForm::StraightLine)
        return solveUniformWind(scenario, options);
    if (closed == ClosedForm::LinearShear)
        return solveLinearShear(scenario, options);
    if (closed == ClosedForm::UniformInSpace)
        return solveUniformInSpace(scenario, options);
    return solveShooting(scenario, options);
}

} // namespace zermelo
