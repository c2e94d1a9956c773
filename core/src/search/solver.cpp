// The dispatcher and the helpers shared by the solvers.
#include "zermelo/search/solver.hpp"

#include "zermelo/closed_form/closed_form.hpp"
#include "zermelo/fields/gridded_field.hpp"

#include "search/solver_detail.hpp"
#include "search/zone_certificate.hpp"
#include "search/zone_search.hpp"
#include "zermelo/value/grid_solver.hpp"

#include <algorithm>
#include <limits>
#include <optional>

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

/// The answer with no-fly zones (core/MATH.md § No-fly zones). The zones only take paths away, so
/// the optimum of the wind without them is a proven lower bound, and where its path stays clear of
/// every zone it is the optimum with them too, certified as it was. Otherwise the search round the
/// zones finds the fastest path made of free extremals, boundary arcs and corners, and the grid,
/// which respects the zones, checks it.
Solution solveWithZones(const Scenario& scenario, const SolverOptions& options)
{
    Scenario open = scenario;
    open.obstacles = {};
    SolverOptions openOptions = options;
    openOptions.pathSamples = std::max(options.pathSamples, 400);
    Solution free = solve(open, openOptions);
    if (!free)
        return free; // no path without the zones: none with them (or cancelled, or invalid)
    const Obstacles& zones = scenario.obstacles;
    const double tol = obstacleTolerance(zones, scenario.start, scenario.target);
    std::vector<Extremal> clear;
    bool bestClear = false;
    for (std::size_t i = 0; i < free.candidates.size(); ++i)
        if (detail::pathClearance(zones, free.candidates[i].path) >= -10.0 * tol) {
            clear.push_back(free.candidates[i]);
            bestClear = bestClear || i == 0;
        }
    const auto trimPaths = [&](Solution& s) {
        if (options.pathSamples == 0)
            for (Extremal& e : s.candidates)
                e.path.clear();
    };
    if (free && bestClear) {
        free.candidates = std::move(clear);
        trimPaths(free);
        return free;
    }
    const double proven = free.check.certified ? free.travelTime : free.check.lowerBound;
    // The grid first: its route is a flyable path round the zones, so its time bounds the
    // optimum from above and is the search's horizon (with a margin for its quadrature); where
    // the search finds nothing within it, it searches again up to the automatic bound.
    // On 128 cells a side, as the shooting solver's check in time: a wider stated resolution for
    // 40 % of the work of 200 cells.
    GridRouteOptions go;
    go.cells = 128;
    go.solver.cancel = options.cancel;
    for (const PathSample& p : free.candidates.front().path)
        go.include.push_back(p.position());
    GridRoute route;
    bool gridRan = false;
    try {
        route = gridRoute(scenario, go);
        gridRan = true;
    } catch (const std::exception&) {
    }
    if (detail::cancelled(options))
        return detail::failure(SolveStatus::Cancelled, SolveMethod::Shooting, Diagnostic(DiagnosticCode::Cancelled));
    const double bound = options.maxTime > 0.0 ? options.maxTime : 3.0 * automaticMaxTime(scenario);
    const int samples = std::max(options.pathSamples, 1);
    double horizon = bound;
    if (gridRan && route.found && route.time * (1.0 + 1e-6) < bound)
        horizon = route.time * (1.0 + 1e-6);
    detail::ZoneSearchResult found = detail::searchAroundZones(scenario, horizon, samples, {}, options.cancel);
    if (found.paths.empty() && !found.cancelled && horizon < bound) {
        const int rays = found.rays;
        const std::int64_t steps = found.steps;
        horizon = bound;
        found = detail::searchAroundZones(scenario, horizon, samples, {}, options.cancel);
        found.rays += rays;
        found.steps += steps;
    }
    // The certificate: the front's cell argument over every fan the search scanned
    // (core/MATH.md § The certificate round the zones). An event it finds that the search did not
    // have is handed back to the search, which runs again with them all (at most three times).
    std::optional<detail::ZoneCertificate> proof;
    double clearBest = std::numeric_limits<double>::infinity();
    for (const Extremal& e : clear)
        clearBest = std::min(clearBest, e.time);
    std::vector<detail::ZoneSeed> seeds;
    int rounds = 0;
    double slack = 0.0;
    while (!found.cancelled && !detail::cancelled(options)) {
        const double best = std::min(found.paths.empty() ? clearBest : found.paths.front().time, clearBest);
        if (!std::isfinite(best))
            break;
        std::vector<detail::ZoneSource> checked;
        if (proof) {
            checked = std::move(proof->checked);
            slack += proof->slack; // the lateness in the fans not checked again
        }
        proof = detail::certifyAroundZones(scenario, found, best, {}, checked, options.cancel);
        if (proof->certified || proof->seeds.empty() || ++rounds > 3)
            break;
        seeds.insert(seeds.end(), proof->seeds.begin(), proof->seeds.end());
        detail::ZoneSearchResult again = detail::searchAroundZones(scenario, horizon, samples, {}, options.cancel, seeds);
        again.rays += found.rays + proof->rays;
        again.steps += found.steps + proof->steps;
        found = std::move(again);
    }
    if (found.cancelled || detail::cancelled(options))
        return detail::failure(SolveStatus::Cancelled, SolveMethod::Shooting, Diagnostic(DiagnosticCode::Cancelled));
    Solution sol;
    sol.method = SolveMethod::Shooting;
    sol.candidates = found.paths;
    for (Extremal& e : clear)
        sol.candidates.push_back(std::move(e));
    detail::finishSolution(sol);
    GlobalCheck& c = sol.check;
    c.aroundZones = true;
    c.method = CheckMethod::Grid;
    c.certified = false;
    c.lowerBound = proven;
    c.rays = found.rays;
    c.steps = found.steps;
    c.searchCut = found.budgetCut;
    c.timeVarying = !scenario.field->stationary();
    c.gridRan = gridRan;
    if (proof) {
        c.rays += proof->rays;
        c.steps += proof->steps;
        if (proof->certified && sol && sol.travelTime <= proof->best * (1.0 + 1e-9)) {
            c.certified = true;
            c.method = CheckMethod::Front;
            c.lowerBound = proof->best - slack - proof->slack;
            c.certifiedUpTo = proof->best;
        }
    }
    if (gridRan && route.found) {
        c.gridTime = route.time;
        c.gridResolution = route.resolution;
        if (sol) {
            c.gridGap = (sol.travelTime - route.time) / route.time;
            c.gridAgrees = route.complete && detail::gridConfirms(sol.travelTime, route.time, route.resolution);
        }
    }
    if (!sol) {
        Diagnostic why(DiagnosticCode::ZoneSearchNoPath, {horizon});
        why.note(Diagnostic(DiagnosticCode::LeadNoPath));
        if (gridRan && !route.found && route.reason)
            why = *route.reason; // the zones wall B (or A) in
        const GlobalCheck check = sol.check;
        sol = detail::failure(SolveStatus::NotFound, SolveMethod::Shooting, why);
        sol.check = check;
        return sol;
    }
    for (Extremal& e : sol.candidates)
        if (!e.legs.empty())
            e.kind = ExtremalClass::Unclassified;
    trimPaths(sol);
    return sol;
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
    if (!scenario.obstacles.empty())
        return solveWithZones(scenario, options);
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
