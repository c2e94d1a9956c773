// The front search (front_search.hpp), its rounds: rays of extremals with their Jacobi fields
// sampled at common times (front_rays.hpp), the cells between neighbouring rays judged against the
// target (front_interval.hpp), bent intervals halved, Newton in (β, t) from the cells that may hold
// an arrival (front_newton.hpp), the horizon doubled once everything up to it is resolved.
#include "search/front_search.hpp"

#include "search/front_interval.hpp"
#include "search/front_newton.hpp"
#include "search/front_rays.hpp"
#include "fields/field_dispatch.hpp"

#include "zermelo/numerics/dynamics.hpp"
#include "zermelo/numerics/integrate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <type_traits>

namespace zermelo::detail {

std::vector<double> headingsAtRest(const Mat2& j)
{
    // a sin²β + b sin β cos β + c cos²β = 0 with a = v_x, b = u_x − v_y, c = −u_y. With cos β ≠ 0
    // it is a t² + b t + c = 0 in t = tan β; cos β = 0 is a root when a = 0.
    const double a = j(1, 0), b = j(0, 0) - j(1, 1), c = -j(0, 1);
    const double scale = std::abs(a) + std::abs(b) + std::abs(c);
    std::vector<double> out;
    if (!(scale > 0.0) || !std::isfinite(scale))
        return out;
    const double eps = 1e-12 * scale;
    std::vector<double> tangents;
    if (std::abs(a) <= eps) {
        out.push_back(0.5 * kPi);
        out.push_back(1.5 * kPi);
        if (std::abs(b) > eps)
            tangents.push_back(-c / b);
    } else {
        const double disc = b * b - 4.0 * a * c;
        if (disc >= 0.0) {
            const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
            tangents.push_back(q / a);
            if (q != 0.0)
                tangents.push_back(c / q);
        }
    }
    for (const double t : tangents) {
        const double beta = std::atan(t);
        out.push_back(wrapAngle(beta));
        out.push_back(wrapAngle(beta + kPi));
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end(), [](double x, double y) { return std::abs(x - y) < 1e-14; }), out.end());
    return out;
}

namespace {

/// |w(p, t)|, or 0 where the wind is not finite.
template <class Field>
double windAt(const Field& field, const Vec2& p, double t)
{
    const double s = field.velocity(p, t).norm();
    return std::isfinite(s) ? s : 0.0;
}

/// w(p, t) and ∂w/∂t(p, t), at once where the field computes both from the same terms.
template <class Field>
void velocityAndRate(const Field& field, const Vec2& p, double t, Vec2& w, Vec2& wt)
{
    if constexpr (requires { field.velocityAndTimeDerivative(p, t, w, wt); }) {
        field.velocityAndTimeDerivative(p, t, w, wt);
    } else {
        w = field.velocity(p, t);
        wt = field.timeDerivative(p, t);
    }
}

/// The largest |w(p, t)| sampled at the origin's clock time and, for a wind that changes with
/// time, over the clock times of the horizon: at kWindTimes + 1 times t_k evenly spread over it
/// (t_0 the origin's), each |w(p, t_k)| grown by |∂w/∂t(p, t_k)|·Δ/2 (Δ the spacing), to first
/// order the most the wind can grow before the time nearest another sample
/// (core/MATH.md § Winds that change with time).
template <class Field>
double windAt(const Field& field, const Vec2& p, const FrontFrame& f)
{
    if (field.stationary())
        return windAt(field, p, f.clock);
    constexpr int kWindTimes = 16;
    const double spacing = f.horizon / kWindTimes;
    double w = 0.0;
    for (int k = 0; k <= kWindTimes; ++k) {
        const double t = f.clock + f.direction * spacing * k;
        Vec2 v, vt;
        velocityAndRate(field, p, t, v, vt);
        const double speed = v.norm(), change = 0.5 * spacing * vt.norm();
        w = std::max(w, (std::isfinite(speed) ? speed : 0.0) + (std::isfinite(change) ? change : 0.0));
    }
    return w;
}

/// W: the largest wind sampled on a lattice over the square where the airship could be within
/// the horizon (and over the horizon's clock times, windAt), times windSafety; the pruning radius
/// (V + W)(T − t) rests on it.
template <class Field>
double windBound(const Field& field, const FrontFrame& f)
{
    double w = std::max(windAt(field, f.origin, f), windAt(field, f.goal, f));
    for (int pass = 0; pass < 2; ++pass) {
        const double reach = std::min(f.goalDistance + (f.airspeed + w) * f.horizon, 100.0 * f.goalDistance + 1.0);
        const Vec2 centre = 0.5 * (f.origin + f.goal);
        constexpr int kLattice = 24;
        for (int i = 0; i <= kLattice; ++i)
            for (int j = 0; j <= kLattice; ++j)
                w = std::max(w, windAt(field, centre + reach * Vec2(2.0 * i / kLattice - 1.0, 2.0 * j / kLattice - 1.0), f));
    }
    return f.tuning.windSafety * w;
}

/// The frame of a search: its points, the wind bound, the common times (enough that the goal lies
/// at least eight steps away at the speeds possible near the origin, at least minTimeSteps, at
/// most maxTimeSteps) and the first horizon (the calm-air time, or an eighth of the whole).
template <class Field>
FrontFrame frontFrame(const Field& field, const Scenario& scenario, const FrontRequest& request)
{
    FrontFrame f;
    f.origin = request.backward ? scenario.target : scenario.start;
    f.goal = request.backward ? scenario.start : scenario.target;
    f.direction = request.backward ? -1.0 : 1.0;
    f.clock = scenario.depart;
    f.airspeed = scenario.airspeed;
    f.goalDistance = (f.goal - f.origin).norm();
    f.horizon = request.horizon;
    f.originWind = windAt(field, f.origin, f.clock);
    f.maxSteps = request.fine.maxSteps;
    f.fineRelTol = request.fine.relTol;
    f.tuning = request.tuning;
    f.windBound = windBound(field, f);
    double nearWind = 0.0;
    for (int i = -4; i <= 4; ++i)
        for (int j = -4; j <= 4; ++j)
            nearWind = std::max(nearWind, windAt(field, f.origin + 0.25 * f.goalDistance * Vec2(i, j), f));
    const double crossing = f.goalDistance / (f.airspeed + f.tuning.windSafety * nearWind);
    f.steps = std::clamp(static_cast<int>(std::ceil(8.0 * f.horizon / crossing)), f.tuning.minTimeSteps, f.tuning.maxTimeSteps);
    f.dt = f.horizon / f.steps;
    const double first = std::clamp(f.goalDistance / f.airspeed, 0.125 * f.horizon, f.horizon);
    f.setCurrentHorizon(static_cast<int>(std::ceil(first / f.dt)));
    f.acceptMiss = f.tuning.acceptMiss * f.goalDistance + 1e-13;
    f.tightMiss = f.tuning.tightMiss * f.goalDistance + 1e-14;
    return f;
}

/// The rounds stage, the search's driver: the first rays, then rounds in which every pending
/// interval is judged (IntervalJudge) and does what it asks (a new ray that halves it, Newton
/// solves, rays to go on), until no interval is pending; then the horizon doubles (iterative
/// deepening) until the whole horizon is resolved, a budget (rays, Newton solves) or the deadline
/// stops it, or it is cancelled; and the result.
template <class Field>
class FrontSearch {
public:
    FrontSearch(const Field& field, const Scenario& scenario, const FrontRequest& request, TaskPool& pool)
        : m_field(field), m_scenario(scenario), m_request(request), m_pool(pool),
          m_frame(frontFrame(field, scenario, request)), m_tracer(field, m_frame), m_newton(field, m_frame)
    {
    }

    FrontResult run()
    {
        FrontResult out;
        std::vector<double> headings = initialHeadings();
        std::vector<Interval> pending;
        if (!traceNew(headings)) {
            out.cancelled = cancelled();
            out.cut = !out.cancelled;
            return finish(out);
        }
        for (std::size_t i = 0; i < m_rays.size(); ++i) {
            const std::size_t j = (i + 1) % m_rays.size();
            if (!isWindowEdge(static_cast<int>(i)))
                pending.push_back({static_cast<int>(i), static_cast<int>(j)});
        }
        // Iterative deepening: the cells up to a horizon H are resolved before the rays go on to
        // 2H, so that the earliest arrivals (the optimum among them) are found and certified first
        // and a bound that stops the search leaves the longest certified stretch.
        for (;;) {
            while (!pending.empty()) {
                if (cancelled()) {
                    out.cancelled = true;
                    return finish(out);
                }
                if (pastDeadline() || overBudget())
                    return cutShort(out, pending);
                pending = round(pending);
            }
            if (m_cancelled) {
                out.cancelled = true;
                return finish(out);
            }
            if (m_frame.currentHorizonSample >= m_frame.steps)
                break;
            const double reached = m_frame.currentHorizon;
            if (!m_optimumResolved && optimumResolved()) {
                // The earliest arrival is found and nothing before it was missed: the slower
                // extremals beyond get a smaller budget of their own.
                m_optimumResolved = true;
                m_stepBudget = std::min(m_stepBudget, steps() + stepsAfterOptimum());
            }
            if (overBudget() || !deepeningFits() || !deepen()) {
                m_unresolvedFrom = std::min(m_unresolvedFrom, reached);
                if (m_cancelled) {
                    out.cancelled = true;
                    return finish(out);
                }
                return cutShort(out, pending);
            }
            pending = std::move(m_resolvedIntervals);
            m_resolvedIntervals.clear();
        }
        return finish(out);
    }

private:
    // --- The first rays ----------------------------------------------------------------------

    bool inWindow(double beta) const
    {
        return m_request.windowWidth >= kTwoPi
            || std::abs(wrapAngleSigned(beta - m_request.windowCentre)) <= 0.5 * m_request.windowWidth;
    }

    /// Uniform headings, the headings at rest at the origin, and the extra ones, in the window:
    /// in [0, 2π) for the whole circle, else increasing from the window's start (not wrapped, so
    /// that neighbours in heading are neighbours in the list).
    std::vector<double> initialHeadings() const
    {
        std::vector<double> h;
        const bool whole = m_request.windowWidth >= kTwoPi;
        const double first = whole ? 0.0 : m_request.windowCentre - 0.5 * m_request.windowWidth;
        const double span = whole ? kTwoPi : m_request.windowWidth;
        const int n = m_request.initialRays;
        for (int i = 0; i < (whole ? n : n + 1); ++i)
            h.push_back(first + span * i / n);
        const auto place = [&](double b) { return first + wrapAngle(b - first); };
        Vec2 w;
        Mat2 j;
        m_field.velocityAndJacobian(m_frame.origin, m_frame.clock, w, j);
        for (const double b : headingsAtRest(j))
            if (inWindow(b))
                h.push_back(place(b));
        for (const double b : m_request.extraHeadings)
            if (std::isfinite(b) && inWindow(b))
                h.push_back(place(b));
        std::sort(h.begin(), h.end());
        h.erase(std::unique(h.begin(), h.end(), [](double x, double y) { return std::abs(x - y) < 1e-12; }), h.end());
        if (whole && h.size() > 1 && h.back() - h.front() > kTwoPi - 1e-12)
            h.pop_back();
        return h;
    }

    /// In a window, the last ray has no right neighbour.
    bool isWindowEdge(int i) const { return m_request.windowWidth < kTwoPi && i + 1 == static_cast<int>(m_rays.size()); }

    /// Traces new rays on the pool and appends them; false when cancelled or past the deadline.
    bool traceNew(const std::vector<double>& headings)
    {
        // Neighbours in heading share a home: a block of headings per thread, so that an interval's
        // two rays are mostly in one core's cache.
        std::vector<Ray> fresh(headings.size());
        for (std::size_t i = 0; i < headings.size(); ++i) {
            fresh[i].beta = headings[i];
            fresh[i].home = static_cast<int>(i * static_cast<std::size_t>(m_pool.threads()) / headings.size());
        }
        const auto done = m_pool.run(static_cast<int>(fresh.size()), [&](int i) { m_tracer.trace(fresh[static_cast<std::size_t>(i)], true); },
                                     m_request.cancel, [&](int i) { return fresh[static_cast<std::size_t>(i)].home; });
        m_rays.reserve(m_rays.size() + fresh.size());
        for (auto& r : fresh)
            m_rays.push_back(std::move(r));
        return TaskPool::allRan(done);
    }

    Ray& ray(int i) { return m_rays[static_cast<std::size_t>(i)]; }
    const Ray& ray(int i) const { return m_rays[static_cast<std::size_t>(i)]; }

    // --- Deepening ---------------------------------------------------------------------------

    /// Doubles the horizon and traces every ray on to it; false when cancelled or past the deadline.
    bool deepen()
    {
        m_frame.setCurrentHorizon(2 * m_frame.currentHorizonSample);
        const auto done = m_pool.run(static_cast<int>(m_rays.size()), [&](int i) {
            Ray& r = ray(i);
            if (r.end != Ray::End::Failed && r.stepper)
                m_tracer.trace(r, true);
        }, m_request.cancel, [&](int i) { return ray(i).home; });
        if (!TaskPool::allRan(done)) {
            m_cancelled = cancelled();
            return false;
        }
        return !pastDeadline();
    }

    // --- Bounds --------------------------------------------------------------------------------

    /// The integration steps of every ray traced so far and of every Newton solve taken (sums,
    /// so the same on any number of threads).
    std::int64_t steps() const { return raySteps() + m_newtonSteps; }

    std::int64_t raySteps() const
    {
        std::int64_t n = 0;
        for (const Ray& r : m_rays)
            n += static_cast<std::int64_t>(r.steps);
        return n;
    }

    /// The steps the slower extremals get once the optimum is resolved: the budget's, and in a wind
    /// that changes with time at most FrontTuning::stepsAfterOptimumInTime.
    std::int64_t stepsAfterOptimum() const
    {
        const std::int64_t b = m_frame.tuning.budget.stepsAfterOptimum;
        return m_field.stationary() ? b : std::min(b, m_frame.tuning.stepsAfterOptimumInTime);
    }

    /// Past the optimum, the next horizon is taken only when the budget left covers tracing the
    /// rays on to it, estimated as the steps they took so far (the horizon doubles): a deepening
    /// the budget would cut right after is work dropped, as no cell past the current horizon is
    /// resolved by it.
    bool deepeningFits() const { return !m_optimumResolved || steps() + raySteps() <= m_stepBudget; }

    /// The work budget of the integration steps is spent: the search stops where it is, the same
    /// on every machine (the budgets of rays and Newton solves are kept where the work is taken,
    /// take()).
    bool overBudget() const { return steps() > m_stepBudget; }

    /// A root arrives no later than the horizon resolved so far: the optimum is among the roots
    /// (unless the minimum principle rejects it when its path is built).
    bool optimumResolved() const
    {
        const double resolved = std::min(m_frame.currentHorizon, m_unresolvedFrom);
        return std::any_of(m_roots.begin(), m_roots.end(), [&](const Root& r) { return r.time <= resolved; });
    }

    /// The last guard, a wall-clock deadline: set only so that nothing runs for ever.
    bool pastDeadline()
    {
        if (std::chrono::steady_clock::now() > m_request.deadline)
            m_timedOut = true;
        return m_timedOut;
    }

    // --- Rounds --------------------------------------------------------------------------------

    IntervalJudge judge() const { return IntervalJudge(m_frame, m_rays, m_roots); }

    void addRoot(const Root& r)
    {
        for (const Root& q : m_roots)
            if (std::abs(wrapAngleSigned(q.beta - r.beta)) < 1e-8 && std::abs(q.time - r.time) < 1e-8 * (1.0 + r.time))
                return;
        m_roots.push_back(r);
    }

    /// What one interval's job of a round produced: its report and, as it asked, the ray that
    /// halves it or its Newton solves.
    struct Outcome {
        IntervalReport report;
        Ray fresh;
        std::vector<std::optional<Root>> roots;
        std::int64_t newtonSteps = 0; ///< the integration steps of its Newton solves
    };

    /// One interval judged and what it asks for that touches no other interval done at once: the
    /// ray that halves it traced, its Newton solves run. (Rays to go on are shared with the
    /// neighbours being judged at the same time: they wait for the round's second batch.)
    Outcome judgeAndWork(Interval& iv) const
    {
        Outcome out;
        const IntervalJudge j = judge();
        out.report = j.evaluate(iv);
        if (out.report.kind == IntervalReport::Kind::Split) {
            out.fresh.beta = ray(iv.a).beta + out.report.splitAt * j.dBeta(iv);
            out.fresh.home = ray(iv.a).home;
            m_tracer.trace(out.fresh, true);
        } else if (out.report.kind == IntervalReport::Kind::Work) {
            for (const NewtonStart& s : out.report.newton)
                out.roots.push_back(m_newton.solve(s, &out.newtonSteps));
        }
        return out;
    }

    std::vector<Interval> round(std::vector<Interval>& pending)
    {
        // Each interval's job touches only itself, its new ray and its solves: one batch on the
        // pool, then the outcomes are taken in order (so the budgets, the roots and the new rays
        // come out the same on any number of threads), then the rays to go on, a second batch.
        // Work past a budget is done and dropped: at most one round's.
        std::vector<Outcome> outcomes(pending.size());
        const auto done = m_pool.run(static_cast<int>(pending.size()), [&](int i) {
            outcomes[static_cast<std::size_t>(i)] = judgeAndWork(pending[static_cast<std::size_t>(i)]);
        }, m_request.cancel, [&](int i) { return ray(pending[static_cast<std::size_t>(i)].a).home; });
        if (!TaskPool::allRan(done)) {
            m_cancelled = true;
            return {};
        }
        std::vector<Interval> next;
        std::vector<int> extend;
        for (std::size_t p = 0; p < pending.size(); ++p)
            take(pending[p], outcomes[p], next, extend);
        const auto extended = m_pool.run(static_cast<int>(extend.size()), [&](int i) {
            m_tracer.trace(ray(extend[static_cast<std::size_t>(i)]), false);
        }, m_request.cancel, [&](int i) { return ray(extend[static_cast<std::size_t>(i)]).home; });
        if (!TaskPool::allRan(extended)) {
            m_cancelled = true;
            return {};
        }
        return next;
    }

    /// One interval's outcome taken into the search, within the budgets: resolved up to the
    /// current horizon, halved by its new ray, or kept for the next round with its roots added and
    /// its rays to go on collected in `extend`.
    void take(Interval& iv, Outcome& o, std::vector<Interval>& next, std::vector<int>& extend)
    {
        const IntervalReport& rep = o.report;
        m_newtonSteps += o.newtonSteps;
        m_resolution = std::max(m_resolution, rep.resolution);
        m_unresolvedFrom = std::min(m_unresolvedFrom, rep.unresolvedFrom);
        switch (rep.kind) {
        case IntervalReport::Kind::Done:
            m_resolvedIntervals.push_back(std::move(iv));
            break;
        case IntervalReport::Kind::Split:
            if (static_cast<int>(m_rays.size()) < m_frame.tuning.budget.rays) {
                const int id = static_cast<int>(m_rays.size());
                m_rays.push_back(std::move(o.fresh));
                next.push_back(halfOf(iv, iv.a, id, m_rays));
                next.push_back(halfOf(iv, id, iv.b, m_rays));
            } else {
                m_cut = true;
                m_unresolvedFrom = std::min(m_unresolvedFrom, rep.firstOpen);
            }
            break;
        case IntervalReport::Kind::Work:
            for (const auto& r : o.roots) {
                if (m_newtonSolves < m_frame.tuning.budget.newtonSolves) {
                    ++m_newtonSolves;
                    if (r)
                        addRoot(*r);
                } else {
                    m_cut = true;
                    m_unresolvedFrom = std::min(m_unresolvedFrom, rep.firstOpen);
                }
            }
            for (const int r : rep.extend)
                if (std::find(extend.begin(), extend.end(), r) == extend.end())
                    extend.push_back(r);
            next.push_back(std::move(iv));
            break;
        }
    }

    FrontResult& cutShort(FrontResult& out, std::vector<Interval>& pending)
    {
        m_cut = true;
        const IntervalJudge j = judge();
        for (Interval& iv : pending) {
            const IntervalReport rep = j.evaluate(iv);
            m_unresolvedFrom = std::min({m_unresolvedFrom, rep.firstOpen, rep.unresolvedFrom});
        }
        return finish(out);
    }

    bool cancelled() const { return m_request.cancel && m_request.cancel->load(std::memory_order_relaxed); }

    // --- The result ----------------------------------------------------------------------------

    FrontResult& finish(FrontResult& out)
    {
        out.rays = static_cast<int>(m_rays.size());
        out.failedRays = static_cast<int>(std::count_if(m_rays.begin(), m_rays.end(), [](const Ray& r) { return r.end == Ray::End::Failed; }));
        out.newtonSolves = m_newtonSolves;
        out.steps = steps();
        out.cut = out.cut || m_cut;
        out.timedOut = m_timedOut;
        out.certifiedUpTo = std::min(m_frame.currentHorizon, m_unresolvedFrom);
        out.resolution = m_resolution;
        if (out.cancelled)
            return out;
        std::sort(m_roots.begin(), m_roots.end(), [](const Root& x, const Root& y) { return x.beta < y.beta; });
        std::vector<std::optional<Extremal>> built(m_roots.size());
        std::vector<char> rejected(m_roots.size(), 0);
        m_pool.run(static_cast<int>(m_roots.size()), [&](int i) {
            built[static_cast<std::size_t>(i)] = extremal(m_roots[static_cast<std::size_t>(i)], rejected[static_cast<std::size_t>(i)]);
        });
        for (std::size_t i = 0; i < built.size(); ++i) {
            out.rejectedMargin += rejected[i];
            if (built[i])
                out.found.push_back(std::move(*built[i]));
        }
        return out;
    }

    /// The extremal of a root, flown from A (reversed for a backward search), or nothing when it
    /// breaks the minimum principle (`rejected` is then set) or its path cannot be integrated.
    std::optional<Extremal> extremal(const Root& r, char& rejected) const
    {
        Extremal e;
        e.time = r.time;
        e.headingStart = wrapAngle(m_request.backward ? r.betaEnd : r.beta);
        e.headingEnd = wrapAngle(m_request.backward ? r.beta : r.betaEnd);
        e.miss = r.miss;
        // Time-optimal extremals need V + w·e_β > 0 all along (the minimum principle); where it
        // fails the extremal maximises the Hamiltonian instead. Checked on the path's samples (at
        // least 64 of them, also when no path is asked for). In a wind that changes with time the
        // margin at arrival decides, where H = 0 (core/MATH.md § Winds that change with time).
        IntegrationOptions io;
        io.clock = m_frame.clock;
        io.duration = r.time;
        io.tolerances = m_request.fine;
        io.tolerances.absTol *= std::max(m_frame.goalDistance, 1e-3);
        io.samples = std::max(m_request.pathSamples, 64);
        IntegratedPath ip = integrateExtremal(m_field, m_frame.airspeed, m_frame.origin, r.beta, m_frame.direction, io);
        if (!ip.completed)
            return std::nullopt;
        const auto positive = [&](const PathSample& p) {
            return headingSpeedMargin(m_field, m_frame.airspeed, p.position(), p.beta, m_frame.clock + m_frame.direction * p.t) > 0.0;
        };
        const bool margin = m_field.stationary() ? std::all_of(ip.path.begin(), ip.path.end(), positive) : positive(ip.path.back());
        if (!margin) {
            rejected = 1;
            return std::nullopt;
        }
        if (m_request.pathSamples < 2)
            return e;
        if (m_request.backward) {
            // Flown from B back to A: reversed into a flight from A, with t from A, its start
            // pinned onto A (it is within `miss` of it) so that path.front() = A holds.
            std::reverse(ip.path.begin(), ip.path.end());
            for (auto& p : ip.path)
                p.t = r.time - p.t;
            ip.path.front() = {0.0, m_scenario.start.x(), m_scenario.start.y(), ip.path.front().beta};
        }
        for (auto& p : ip.path)
            p.beta = wrapAngle(p.beta);
        e.path = std::move(ip.path);
        return e;
    }

    const Field& m_field;
    const Scenario& m_scenario;
    const FrontRequest& m_request;
    TaskPool& m_pool;
    FrontFrame m_frame;                       ///< the common times and the current horizon (deepen doubles it)
    RayTracer<Field> m_tracer;                ///< the rays stage, on m_frame
    FrontNewton<Field> m_newton;              ///< the Newton stage, on m_frame
    std::vector<Ray> m_rays;                  ///< every ray traced, in the order traced (not by heading)
    std::vector<Root> m_roots;                ///< the distinct roots found
    std::vector<Interval> m_resolvedIntervals;///< intervals resolved up to the current horizon, to go on with when it doubles
    int m_newtonSolves = 0;                   ///< solves counted against the budget
    std::int64_t m_newtonSteps = 0;           ///< their integration steps, the work taken in
    std::int64_t m_stepBudget = m_frame.tuning.budget.steps; ///< of rays and solves; smaller once the optimum is resolved
    bool m_optimumResolved = false;           ///< a root arrives within the horizon resolved
    double m_unresolvedFrom = std::numeric_limits<double>::infinity(); ///< the earliest time a cell was left unresolved (h)
    double m_resolution = 0.0;                ///< the largest error bound of a cell explained by a root (km)
    bool m_cut = false;                       ///< a budget or the deadline left work undone
    bool m_timedOut = false;                  ///< the deadline did
    bool m_cancelled = false;
};

} // namespace

FrontResult searchFront(const Scenario& scenario, const FrontRequest& request, TaskPool& pool)
{
    if (request.backward && !scenario.field->stationary())
        throw std::logic_error("a backward front needs the arrival time: stationary winds only");
    return withConcreteField(*scenario.field, [&](const auto& field) {
        using Field = std::decay_t<decltype(field)>;
        return FrontSearch<Field>(field, scenario, request, pool).run();
    });
}

} // namespace zermelo::detail
