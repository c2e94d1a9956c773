// The dispatcher and the helpers shared by the solvers.
#include "zermelo/search/solver.hpp"

#include "zermelo/closed_form/closed_form.hpp"
#include "zermelo/fields/gridded_field.hpp"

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

namespace {

/// The first sample of a path outside the data, or nullptr.
const PathSample* leavesData(const Extremal& e, const GriddedWindField& data, double depart)
{
    for (const PathSample& p : e.path)
        if (!data.covers(p.position(), depart + p.t))
            return &p;
    return nullptr;
}

/// The solution of the data's continued wind restricted to the routes that stay within the data
/// (core/MATH.md § Winds from data): every path within the data is a path of the continued wind,
/// so its certificate and its lower bound hold for them too; an answer that leaves the data is
/// set aside, and the fastest route that stays within them is then uncertified.
void restrictToData(Solution& sol, const GriddedWindField& data, double depart)
{
    if (!sol)
        return;
    std::vector<Extremal> inside;
    const PathSample* firstOut = nullptr;
    for (const Extremal& e : sol.candidates) {
        const PathSample* out = leavesData(e, data, depart);
        if (!out)
            inside.push_back(e);
        else if (inside.empty() && !firstOut)
            firstOut = out;
    }
    if (!firstOut)
        return;
    sol.check.leavesDataAt = firstOut->position();
    sol.check.leavesDataTime = depart + firstOut->t;
    sol.check.lowerBound = sol.check.certified ? sol.travelTime : sol.check.lowerBound;
    sol.check.certified = false;
    const Diagnostic why(DiagnosticCode::WindRouteLeavesData, {sol.check.leavesDataAt, sol.check.leavesDataTime});
    if (inside.empty()) {
        const GlobalCheck check = sol.check;
        sol = detail::failure(SolveStatus::NotFound, sol.method, why);
        sol.check = check;
        return;
    }
    for (Extremal& e : inside)
        if (e.kind == ExtremalClass::GloballyOptimal)
            e.kind = ExtremalClass::LocallyOptimal;
    sol.candidates = std::move(inside);
    sol.travelTime = sol.candidates.front().time;
    sol.headingAtStart = sol.candidates.front().headingStart;
    sol.headingAtTarget = sol.candidates.front().headingEnd;
}

} // namespace

Solution solve(const Scenario& scenario, const SolverOptions& options)
{
    if (const auto* data = dynamic_cast<const GriddedWindField*>(scenario.field.get()); data && !data->isExtension()) {
        if (auto err = validateScenario(scenario))
            return detail::failure(SolveStatus::InvalidInput, SolveMethod::Shooting, *err);
        Scenario continued = scenario;
        continued.field = data->extended();
        Solution sol = solve(continued, options);
        restrictToData(sol, *data, scenario.depart);
        return sol;
    }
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
