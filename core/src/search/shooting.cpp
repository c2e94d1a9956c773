// Shooting for any field: the complete front search from A (and from B where that is better
// conditioned, in a stationary wind), checked against the grid value function (in time, for a
// wind that changes with time) when it cannot certify itself.
#include "zermelo/search/solver.hpp"

#include "flights/straight_track.hpp"
#include "search/front_search.hpp"
#include "search/solver_detail.hpp"
#include "numerics/task_pool.hpp"

#include "zermelo/fields/expression_field.hpp"
#include "zermelo/value/grid_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>

namespace zermelo {

using detail::failure;

namespace {

using Clock = std::chrono::steady_clock;

/// Time of the straight-ground-track flight A → B (an upper bound of the optimal time), or NaN
/// where the wind does not allow it or slows it below V/20 somewhere (a bound that long would only
/// waste the search's work): on eight pieces, which give it to a few digits.
double straightTrackEstimate(const Scenario& sc)
{
    const detail::TrackTimes track = detail::straightTrackTimes(*sc.field, sc.airspeed, sc.start, sc.target, 8, 0.05 * sc.airspeed);
    return track.arrived() ? track.time.back() : kNaN;
}

/// The searches of one solve and what they found, merged.
class Search {
public:
    Search(const Scenario& scenario, const SolverOptions& options, double horizon)
        : m_sc(scenario), m_options(options), m_horizon(horizon),
          m_deadline(Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.timeLimit))),
          m_pool(detail::TaskPool::ofThisThread(options.threads))
    {
    }

    /// The front from A, and from B too where A's fan is ill-conditioned (the wind at A above
    /// 2V); where they do not certify the optimum, the grid (quick, and searching again around its
    /// heading where it beats every extremal), and then the front from B if it has not run yet.
    Solution run()
    {
        if (!m_sc.field->stationary())
            return runTimeVarying();
        const bool strongAtA = m_sc.field->velocity(m_sc.start, kStationaryTime).norm() > 2.0 * m_sc.airspeed;
        if (!front(false, m_horizon))
            return cancelledSolution();
        if (strongAtA && !front(true, m_horizon))
            return cancelledSolution();
        if (certified())
            return solution();
        gridCheck();
        if (!certified() && !strongAtA && !front(true, m_horizon))
            return cancelledSolution();
        return solution();
    }

private:
    /// A wind that changes with time: the fan from A departing at t0 (the backward fan would need
    /// the arrival time), which certifies its optimum as for a stationary wind when its front is
    /// resolved up to the optimum's time (core/MATH.md § Winds that change with time). Otherwise
    /// the grid in time checks it, and where the grid beats every extremal the front is searched
    /// again around the grid's heading, as for a stationary wind.
    Solution runTimeVarying()
    {
        if (!front(false, m_horizon))
            return cancelledSolution();
        if (!certified()) {
            gridCheck();
            if (m_cancelled || (m_options.cancel && m_options.cancel->load(std::memory_order_relaxed)))
                return cancelledSolution();
        }
        Solution sol = solution();
        sol.check.timeVarying = true;
        return sol;
    }

    /// Each search is bounded by its work (options.budget: rays, Newton solves and steps), so that
    /// the answer is the same on every machine; the solve's deadline is only the last guard.
    detail::FrontRequest request(bool backward, double horizon) const
    {
        detail::FrontRequest r;
        r.backward = backward;
        r.horizon = horizon;
        r.initialRays = m_options.headingSamples;
        r.fine = m_options.tolerances;
        r.pathSamples = m_options.pathSamples;
        r.cancel = m_options.cancel;
        r.deadline = m_deadline;
        r.tuning.budget = m_options.budget;
        return r;
    }

    /// One front search, merged into the findings; false when cancelled.
    bool front(bool backward, double horizon) { return front(request(backward, horizon)); }

    bool front(const detail::FrontRequest& r)
    {
        detail::FrontResult f = detail::searchFront(m_sc, r, m_pool);
        if (f.cancelled) {
            m_cancelled = true;
            return false;
        }
        for (auto& e : f.found)
            m_found.push_back(std::move(e));
        m_rejected += f.rejectedMargin;
        m_rays += f.rays;
        m_failedRays += f.failedRays;
        m_cut = m_cut || f.cut;
        m_timedOut = m_timedOut || f.timedOut;
        m_steps += f.steps;
        // A search that covered the whole circle certifies up to its own time; the best bound of
        // all searches is what is known.
        if (r.windowWidth >= kTwoPi && f.certifiedUpTo > m_certifiedUpTo) {
            m_certifiedUpTo = f.certifiedUpTo;
            m_resolution = f.resolution;
        }
        m_searchedHorizon = std::max(m_searchedHorizon, r.horizon);
        return true;
    }

    double bestTime() const
    {
        double best = kNaN;
        for (const Extremal& e : m_found)
            if (!(e.time >= best))
                best = e.time;
        return best;
    }

    bool certified() const
    {
        const double best = bestTime();
        return std::isfinite(best) ? m_certifiedUpTo >= best : false;
    }

    /// The grid's route A → B, an upper bound of the optimum: where it is clearly faster than the
    /// best extremal (or there is none) the front is searched again around its initial heading,
    /// over a horizon that takes in the grid's time.
    void gridCheck()
    {
        GridRouteOptions go;
        if (!m_sc.field->stationary())
            go.cells = 128; // each edge in time takes Runge–Kutta steps of its own: a coarser grid, a wider stated resolution
        go.solver.cancel = m_options.cancel;
        go.solver.deadline = m_deadline;
        if (const Extremal* best = bestExtremal())
            for (const PathSample& p : best->path)
                go.include.push_back(p.position());
        GridRoute route;
        try {
            route = gridRoute(m_sc, go);
        } catch (const std::exception&) {
            return; // an invalid scenario was refused before; nothing to check against
        }
        m_gridRan = true;
        m_gridCut = !route.complete; // the grid is bounded by its size (in time, its work): else the deadline or a cancel cut it
        m_timedOut = m_timedOut || (m_gridCut && !route.workCut);
        if (!route.found)
            return;
        m_gridTime = route.time;
        m_gridResolution = route.resolution;
        const double best = bestTime();
        if (std::isfinite(best) && best <= route.time * (1.0 + 1e-9))
            return;
        // The grid beats every extremal found: search densely around its heading, then over the
        // whole circle again with the horizon the grid's time asks for (unless the caller set
        // the bound: then within it).
        const bool automaticBound = !(m_options.maxTime > 0.0);
        if (!automaticBound && route.time > m_horizon)
            return;
        const double horizon = automaticBound ? std::max(m_horizon, 1.5 * route.time) : m_horizon;
        detail::FrontRequest r = request(false, horizon);
        r.windowCentre = route.initialHeading;
        r.windowWidth = 0.5;
        r.initialRays = 64;
        if (!front(r))
            return;
        if (!(bestTime() <= route.time * (1.0 + 1e-9)) && horizon > m_searchedHorizon - 1e-12)
            front(false, horizon);
    }

    /// The grid ran to its end and its route is no faster than the best extremal, and within its
    /// resolution of it: the independent check agrees (a discretisation's estimate, not a proof).
    bool gridAgrees() const
    {
        return m_gridRan && !m_gridCut && detail::gridConfirms(bestTime(), m_gridTime, m_gridResolution);
    }

    const Extremal* bestExtremal() const
    {
        const Extremal* best = nullptr;
        for (const Extremal& e : m_found)
            if (!best || e.time < best->time)
                best = &e;
        return best;
    }

    Solution cancelledSolution() const
    {
        return failure(SolveStatus::Cancelled, SolveMethod::Shooting, Diagnostic(DiagnosticCode::Cancelled));
    }

    Solution solution()
    {
        const bool agrees = gridAgrees();
        Solution sol;
        sol.method = SolveMethod::Shooting;
        sol.candidates = std::move(m_found);
        detail::finishSolution(sol);
        GlobalCheck& c = sol.check;
        c.rays = m_rays;
        c.certifiedUpTo = m_certifiedUpTo;
        c.frontResolution = m_resolution;
        c.steps = m_steps;
        c.searchCut = m_cut || m_gridCut;
        c.timedOut = m_timedOut;
        c.gridRan = m_gridRan;
        c.gridTime = m_gridTime;
        c.gridResolution = m_gridResolution;
        c.gridAgrees = agrees;
        if (sol && std::isfinite(m_gridTime))
            c.gridGap = (sol.travelTime - m_gridTime) / m_gridTime;
        // Certified only by the proof: the front complete up to the optimum's time. Otherwise
        // the front's certified stretch is still a proven lower bound of the optimum.
        if (sol && m_certifiedUpTo >= sol.travelTime) {
            c.method = CheckMethod::Front;
            c.certified = true;
            c.lowerBound = sol.travelTime;
        } else {
            if (m_gridRan)
                c.method = CheckMethod::Grid;
            if (m_certifiedUpTo > 0.0) // also where no path was found: none arrives before it
                c.lowerBound = m_certifiedUpTo;
        }
        detail::classifyExtremals(sol, m_sc, m_options); // with the clock in a wind that changes with time
        if (!sol)
            describeFailure(sol);
        return sol;
    }

    void describeFailure(Solution& sol) const
    {
        using C = DiagnosticCode;
        const std::optional<Diagnostic> singular = singularLead();
        if (m_failedRays == m_rays && m_rays > 0) {
            sol.status = SolveStatus::IntegrationFailed;
            Diagnostic why(C::IntegrationFailedEverywhere);
            if (singular)
                why.note(*singular);
            detail::setDiagnostic(sol, std::move(why));
            return;
        }
        sol.status = SolveStatus::NotFound;
        Diagnostic why, lead;
        if (std::isfinite(m_gridTime) && m_gridTime > m_searchedHorizon) {
            lead = Diagnostic(C::LeadBeyondBound);
            why = Diagnostic(C::NoExtremalWithin, {m_searchedHorizon});
            why.note(Diagnostic(C::GridBeyondTimeBound, {m_gridTime}));
        } else if (std::isfinite(m_gridTime)) {
            lead = Diagnostic(C::LeadNoExactPath);
            why = Diagnostic(C::GridOnly, {m_gridTime});
        } else {
            lead = Diagnostic(!m_gridRan ? C::LeadNoPath : windBlowsAway() ? C::LeadWindAway : C::LeadUnreachable);
            why = Diagnostic(C::NoExtremalWithin, {m_searchedHorizon});
            if (m_gridRan)
                why.note(Diagnostic(C::GridFindsNoWay));
        }
        // The plain reason first: a wind that is not finite on most paths explains the rest.
        why.note(singular ? *singular : lead);
        if (m_timedOut)
            why.note(Diagnostic(C::SearchCut, {m_options.timeLimit}));
        else if (m_cut)
            why.note(Diagnostic(C::SearchBudget, {std::int64_t{m_rays}, m_steps}));
        if (m_rejected > 0)
            why.note(Diagnostic(C::MinimumPrincipleRejected, {std::int64_t{m_rejected}}));
        if (m_failedRays > 0)
            why.note(Diagnostic(C::IntegrationFailedFor, {std::int64_t{m_failedRays}, std::int64_t{m_rays}}));
        detail::setDiagnostic(sol, std::move(why));
    }

    /// The best the airship can do at A is to fly straight at B: its ground speed towards B is then
    /// V + w(A)·e_AB, the largest over every heading. Where that is negative the wind at A carries
    /// it away from B whatever it does.
    bool windBlowsAway() const
    {
        const Vec2 d = m_sc.target - m_sc.start;
        const Vec2 w = m_sc.field->velocity(m_sc.start, m_sc.depart);
        return d.norm() > 0.0 && isFinite(w) && m_sc.airspeed + w.dot(d / d.norm()) < 0.0;
    }

    /// LeadWindSingular where most rays failed and the wind is not finite somewhere around A and B
    /// (the box of A and B widened by |AB| on every side, where the rays that failed were flown).
    std::optional<Diagnostic> singularLead() const
    {
        if (m_rays == 0 || 2 * m_failedRays <= m_rays)
            return std::nullopt;
        const double r = (m_sc.target - m_sc.start).norm();
        const Box box{std::min(m_sc.start.x(), m_sc.target.x()) - r, std::max(m_sc.start.x(), m_sc.target.x()) + r,
                      std::min(m_sc.start.y(), m_sc.target.y()) - r, std::max(m_sc.start.y(), m_sc.target.y()) + r};
        if (!box.valid())
            return std::nullopt;
        if (const std::optional<WindSingularity> s = findSingularity(*m_sc.field, box, 65, m_sc.depart))
            return Diagnostic(DiagnosticCode::LeadWindSingular, {s->point});
        return std::nullopt;
    }

    const Scenario& m_sc;
    const SolverOptions& m_options;
    double m_horizon;
    Clock::time_point m_deadline;
    detail::TaskPool& m_pool;
    std::vector<Extremal> m_found;
    int m_rejected = 0, m_rays = 0, m_failedRays = 0;
    std::int64_t m_steps = 0;
    bool m_timedOut = false;
    bool m_cut = false, m_gridCut = false, m_gridRan = false, m_cancelled = false;
    double m_certifiedUpTo = 0.0, m_resolution = kNaN, m_searchedHorizon = 0.0;
    double m_gridTime = kNaN, m_gridResolution = kNaN;
};

} // namespace

double automaticMaxTime(const Scenario& scenario)
{
    // Four times the calm-air flight time, stretched when the wind near A or B is strong, so the
    // long detours strong winds force (e.g. the linear shear far from y = 0) stay inside; and at
    // least twice the straight-track time where that strategy works, since the optimum is never
    // slower than it (head winds close to V).
    const double d0 = (scenario.target - scenario.start).norm();
    const double V = scenario.airspeed;
    if (!scenario.field || !(d0 > 0.0) || !(V > 0.0))
        return 4.0 * d0 / V;
    const double t0 = scenario.depart;
    double wind = std::max(scenario.field->velocity(scenario.start, t0).norm(), scenario.field->velocity(scenario.target, t0).norm());
    if (!std::isfinite(wind))
        wind = 0.0;
    const double heuristic = 4.0 * d0 / V * (1.0 + wind / V);
    if (!scenario.field->stationary()) // the straight track's times are those of a stationary wind
        return heuristic;
    const double track = straightTrackEstimate(scenario);
    return std::isfinite(track) ? std::max(heuristic, 2.0 * track) : heuristic;
}

Solution solveShooting(const Scenario& scenario, const SolverOptions& options)
{
    if (auto err = validateScenario(scenario))
        return failure(SolveStatus::InvalidInput, SolveMethod::Shooting, *err);
    if (options.headingSamples < kMinHeadingSamples || options.headingSamples > kMaxHeadingSamples)
        return failure(SolveStatus::InvalidInput, SolveMethod::Shooting,
                       Diagnostic(DiagnosticCode::HeadingSamplesOutOfRange,
                                  {std::int64_t{kMinHeadingSamples}, std::int64_t{kMaxHeadingSamples}}));
    if (!(options.timeLimit > 0.0) || !std::isfinite(options.timeLimit))
        return failure(SolveStatus::InvalidInput, SolveMethod::Shooting, Diagnostic(DiagnosticCode::TimeLimitInvalid));
    const SearchBudget& b = options.budget;
    if (b.rays < 2 || b.newtonSolves < 1 || b.steps < 1 || b.stepsAfterOptimum < 0)
        return failure(SolveStatus::InvalidInput, SolveMethod::Shooting, Diagnostic(DiagnosticCode::SearchBudgetInvalid));
    const double tMax = options.maxTime > 0.0 ? options.maxTime : automaticMaxTime(scenario);
    if (!std::isfinite(tMax) || !(tMax > 0.0))
        return failure(SolveStatus::InvalidInput, SolveMethod::Shooting, Diagnostic(DiagnosticCode::TimeBoundInvalid));
    return Search(scenario, options, tMax).run();
}

} // namespace zermelo
