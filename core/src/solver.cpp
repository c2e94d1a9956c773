// The dispatcher and the helpers shared by the solvers.
#include "zermelo/solver.hpp"

#include "solver_detail.hpp"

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
    const WindField* field = scenario.field.get();
    const bool straight = dynamic_cast<const CalmField*>(field) || dynamic_cast<const UniformField*>(field);
    const bool shear = dynamic_cast<const LinearShearField*>(field)
        && std::abs(scenario.target.y()) <= 1e-12 * (1.0 + scenario.target.norm());
    switch (options.method) {
    case MethodChoice::Shooting:
        return solveShooting(scenario, options);
    case MethodChoice::ClosedForm:
        if (straight)
            return solveUniformWind(scenario, options);
        if (shear)
            return solveLinearShear(scenario, options);
        return detail::failure(SolveStatus::InvalidInput, SolveMethod::ClosedForm,
                               "there is no closed form for the field '" + field->name()
                                   + "' with this target (only calm, uniform, and linear shear with B on y = 0)");
    case MethodChoice::Automatic:
        break;
    }
    if (straight)
        return solveUniformWind(scenario, options);
    if (shear)
        return solveLinearShear(scenario, options);
    return solveShooting(scenario, options);
}

} // namespace zermelo
