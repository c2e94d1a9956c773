// Shooting for any field: a one-dimensional search over the initial heading β_A (MATH.md).
#include "zermelo/solver.hpp"

#include "solver_detail.hpp"
#include "field_dispatch.hpp"
#include "steppers.hpp"
#include "task_pool.hpp"
#include "zermelo/integrate.hpp"

#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <exception>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <utility>
#include <sstream>

namespace zermelo {

namespace odeint = boost::numeric::odeint;
using detail::failure;

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Closest approach of one forward extremal to B over [0, tMax].
struct Approach {
    bool failed = false;
    double distance = kNaN;
    double signedMiss = kNaN; ///< ±distance, the sign of (f × (x − B)): which side B is passed on
    double time = kNaN;
    double betaEnd = kNaN;
    Vec2 point{kNaN, kNaN}; ///< the closest point
};

/// A state and its derivative, as the right-hand side last saw them.
struct Evaluation {
    HeadingVectorState x{}, dx{};
};

/// The extremal equations, keeping their last evaluation in *last.
template <class Field>
struct RecordingRhs {
    HeadingVectorRhs<Field> rhs;
    Evaluation* last;
    void operator()(const HeadingVectorState& x, HeadingVectorState& dx, double t) const
    {
        rhs(x, dx, t);
        last->x = x;
        last->dx = dx;
    }
};

/// Steps of Runge–Kutta–Fehlberg 7(8) with the interface of a dense-output stepper, as trace()
/// uses it. A state inside the last step is not interpolated but computed by one 7(8) step from
/// the step's start, which is at least as accurate as the step itself.
template <class Rhs>
class Fehlberg78Steps {
public:
// odeint's controller copies a fresh 7(8) stepper whose scratch state is not yet written; GCC 12
// warns about copying those indeterminate doubles, which are overwritten before any use.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
    Fehlberg78Steps(double absTol, double relTol)
        : m_stepper(odeint::make_controlled(absTol, relTol, odeint::runge_kutta_fehlberg78<HeadingVectorState>()))
    {
    }
#pragma GCC diagnostic pop
    void initialize(const HeadingVectorState& x, double t, double dt)
    {
        m_x = m_x0 = x;
        m_t = m_t0 = t;
        m_dt = dt;
    }
    std::pair<double, double> do_step(const Rhs& rhs)
    {
        m_rhs = rhs;
        m_x0 = m_x;
        m_t0 = m_t;
        for (int rejected = 0; m_stepper.try_step(rhs, m_x, m_t, m_dt) == odeint::fail; ++rejected)
            if (rejected > 500 || !(m_dt > 0.0))
                throw std::runtime_error("the step size cannot be adjusted"); // a failed shot
        return {m_t0, m_t};
    }
    void calc_state(double t, HeadingVectorState& out)
    {
        out = m_x0;
        if (t != m_t0)
            m_stepper.stepper().do_step(*m_rhs, out, m_t0, t - m_t0);
    }
    const HeadingVectorState& current_state() const { return m_x; }
    double current_time() const { return m_t; }

private:
    using Controlled = decltype(odeint::make_controlled(1.0, 1.0, odeint::runge_kutta_fehlberg78<HeadingVectorState>()));
    Controlled m_stepper;
    std::optional<Rhs> m_rhs;
    HeadingVectorState m_x{}, m_x0{};
    double m_t = 0.0, m_t0 = 0.0, m_dt = 0.0;
};

/// Extremals from `A` (forward in time, direction +1) or from the target backward in time
/// (direction −1, with `A` then the target and `B` the start), and their closest approach to `B`.
template <class Field>
struct Shot {
    const Field& field;
    double V;
    double direction;
    Vec2 A, B;
    double tMax;
    double escapeRadius; ///< a path this far from B is taken as gone
    std::size_t maxSteps;

    /// Integrates from A with heading beta0 and returns the global minimum of |x(t) − B| over the
    /// local minima (where g = (x − B)·f crosses zero upwards) and the two ends.
    Approach operator()(double beta0, double relTol, double absTol) const { return shoot(beta0, relTol, absTol, tMax); }

    Approach shoot(double beta0, double relTol, double absTol, double tMax) const
    {
        return follow(detail::denseDopri5(absTol, relTol), beta0, tMax);
    }

    /// The same with Runge–Kutta–Fehlberg 7(8), which at tight tolerances needs a fraction of the
    /// work of Dormand–Prince (and of Bulirsch–Stoer with dense output).
    Approach shootFine(double beta0, double relTol, double absTol, double tMax) const
    {
        return follow(Fehlberg78Steps<RecordingRhs<Field>>(absTol, relTol), beta0, tMax);
    }

    /// A shot that cannot be integrated (a singular or absurd wind: the step size collapses, or
    /// odeint gives up adjusting it and throws) is a failed shot, not an error of the whole search.
    template <class Stepper>
    Approach follow(Stepper stepper, double beta0, double tMax) const
    {
        try {
            return trace(stepper, beta0, tMax);
        } catch (const std::exception&) {
            Approach failed;
            failed.failed = true;
            return failed;
        }
    }

    template <class Stepper>
    Approach trace(Stepper& stepper, double beta0, double tMax) const
    {
        // The right-hand side's last evaluation is kept: Dormand–Prince evaluates it last at the
        // new state, so g there costs no evaluation of the wind.
        Evaluation last;
        const RecordingRhs<Field> rhs{{&field, V, direction}, &last};
        HeadingVectorState s{A.x(), A.y(), std::cos(beta0), std::sin(beta0)};
        const double d0 = (A - B).norm();
        stepper.initialize(s, 0.0, std::min(tMax / 50.0, 0.05 * d0 / (V + field.velocity(A).norm())));

        // Ground velocity along the direction of integration, the heading normalised as in the
        // right-hand side.
        const auto velocity = [&](const Vec2& x, const HeadingVectorState& st) {
            const Vec2 e = (1.5 - 0.5 * (st[2] * st[2] + st[3] * st[3])) * Vec2(st[2], st[3]);
            return Vec2(direction * (V * e + field.velocity(x)));
        };
        Approach best;
        const auto consider = [&](double t, const HeadingVectorState& st) {
            const Vec2 x(st[0], st[1]);
            const double d = (x - B).norm();
            if (!(d < best.distance) && std::isfinite(best.distance))
                return;
            best.distance = d;
            best.signedMiss = std::copysign(d, cross(velocity(x, st), x - B));
            best.time = t;
            best.betaEnd = std::atan2(st[3], st[2]);
            best.point = x;
        };
        const auto g = [&](const HeadingVectorState& st) {
            const Vec2 x(st[0], st[1]);
            return (x - B).dot(velocity(x, st));
        };

        double gPrev = g(s);
        if (gPrev >= 0.0)
            consider(0.0, s); // moving away from B at once: the start is the closest point so far
        std::size_t steps = 0;
        HeadingVectorState tmp{};
        const auto tol = boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits - 3);
        while (stepper.current_time() < tMax) {
            if (++steps > maxSteps) {
                best.failed = true;
                return best;
            }
            const auto [t0, t1] = stepper.do_step(rhs);
            const HeadingVectorState& cur = stepper.current_state();
            if (!std::isfinite(cur[0]) || !std::isfinite(cur[1]) || !std::isfinite(cur[2]) || !std::isfinite(cur[3])
                || !(t1 > t0)) {
                best.failed = true; // diverged, or the step size fell below the resolution of t
                return best;
            }
            const double tEnd = std::min(t1, tMax);
            double gCur;
            if (t1 > tMax) {
                stepper.calc_state(tMax, tmp);
                gCur = g(tmp);
            } else if (last.x == cur) {
                gCur = (Vec2(cur[0], cur[1]) - B).dot(Vec2(last.dx[0], last.dx[1]));
            } else {
                gCur = g(cur);
            }
            if (gPrev < 0.0 && gCur >= 0.0) {
                // A local minimum of the distance inside [t0, tEnd]: locate g = 0 on the dense output.
                const auto gt = [&](double t) {
                    stepper.calc_state(t, tmp);
                    return g(tmp);
                };
                std::uintmax_t iters = 100;
                const auto [lo, hi] = boost::math::tools::toms748_solve(gt, t0, tEnd, gPrev, gCur, tol, iters);
                const double tStar = 0.5 * (lo + hi);
                stepper.calc_state(tStar, tmp);
                consider(tStar, tmp);
            }
            gPrev = gCur;
            if (gCur > 0.0 && (Vec2(cur[0], cur[1]) - B).norm() > escapeRadius)
                break; // receding and far away: the closest approach is behind
            if (t1 >= tMax && gCur < 0.0) {
                stepper.calc_state(tMax, tmp);
                consider(tMax, tmp); // still approaching when time runs out
            }
        }
        return best;
    }
};

} // namespace

namespace {

/// Time of the straight-ground-track flight A → B (an upper bound of the optimal time), or NaN
/// where the wind does not allow it: midpoint rule for ∫ dℓ / s with s = w∥ + √(V² − w⊥²).
double straightTrackEstimate(const Scenario& sc)
{
    const Vec2 D = sc.target - sc.start;
    const double L = D.norm();
    const Vec2 e = D / L, n(-e.y(), e.x());
    constexpr int kPieces = 64;
    double T = 0.0;
    for (int k = 0; k < kPieces; ++k) {
        const Vec2 w = sc.field->velocity(sc.start + (k + 0.5) / kPieces * D);
        const double across = w.dot(n), along = w.dot(e);
        if (!(std::abs(across) < sc.airspeed))
            return kNaN;
        const double speed = along + std::sqrt(sc.airspeed * sc.airspeed - across * across);
        if (!(speed > 0.05 * sc.airspeed))
            return kNaN;
        T += L / kPieces / speed;
    }
    return T;
}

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
    double wind = std::max(scenario.field->velocity(scenario.start).norm(), scenario.field->velocity(scenario.target).norm());
    if (!std::isfinite(wind))
        wind = 0.0;
    const double heuristic = 4.0 * d0 / V * (1.0 + wind / V);
    const double track = straightTrackEstimate(scenario);
    return std::isfinite(track) ? std::max(heuristic, 2.0 * track) : heuristic;
}

namespace {

/// What one search direction found.
struct Search {
    std::vector<Extremal> found;
    int scanned = 0;
    int failed = 0;
    int rejectedMargin = 0;
    bool cancelled = false;
};

/// A sign change of the signed miss between two headings.
struct Bracket {
    double lo, hi;
    double mLo, mHi;
};

/// The outcome of refining one bracket.
struct Refined {
    std::optional<Extremal> extremal;
    bool rejectedMargin = false;
};

/// The one-dimensional search over the heading at one end: forward from A over β_A, or backward
/// from B over β_B (which is better conditioned where the wind at A is strong and at B weak).
/// The shots of each stage are independent and run on the pool; the result does not depend on
/// how many threads it has.
template <class Field>
Search searchFrom(const Field& field, const Scenario& scenario, const SolverOptions& options, double tMax, bool backward,
                  detail::TaskPool& pool)
{
    Search out;
    const Vec2 origin = backward ? scenario.target : scenario.start;
    const Vec2 goal = backward ? scenario.start : scenario.target;
    const double direction = backward ? -1.0 : 1.0;
    const double d0 = (goal - origin).norm();
    // Paths are followed until they recede beyond a radius that grows with the wind at A and B
    // (strong winds force long detours, e.g. the linear shear far from y = 0).
    const double windAB = std::max(scenario.field->velocity(origin).norm(), scenario.field->velocity(goal).norm());
    const double escape = d0 * (3.0 + 2.0 * windAB / scenario.airspeed);
    const Shot<Field> shot{field, scenario.airspeed, direction, origin, goal, tMax, escape, options.maxSteps};
    // The scan and the first refinement use loose tolerances, the last refinement the fine ones.
    // At 2e-6 the scan keeps every extremal of the test suite and of 125 random scenarios; at 3e-6
    // it loses slow ones in the jet and the vortex, whose paths depend steeply on the heading.
    const double coarseRel = 2e-6, coarseAbs = 2e-9 * std::max(d0, 1e-3);
    const double fineRel = options.relTol, fineAbs = options.absTol * std::max(d0, 1e-3);
    const auto coarse = [&](double b) { return shot(b, coarseRel, coarseAbs); };

    // Where the wind at the far end is much faster than V, the paths through the goal can start
    // in a sliver of headings far narrower than the scan step, and between two samples whose
    // closest approach is the same early local minimum the late approach stays hidden (the
    // splitting below never sees it): scan more densely in proportion to |w|/V.
    const int density = std::clamp(static_cast<int>(std::ceil(windAB / (4.0 * scenario.airspeed))), 1, 16);
    const int n = std::min(100000, options.headingSamples * density);
    out.scanned = n;
    const double dBeta = kTwoPi / n;
    std::vector<Approach> scan(static_cast<std::size_t>(n));
    if (!detail::TaskPool::allRan(pool.run(n, [&](int i) { scan[static_cast<std::size_t>(i)] = coarse(i * dBeta); }, options.cancel))) {
        out.cancelled = true;
        return out;
    }
    out.failed = static_cast<int>(std::count_if(scan.begin(), scan.end(), [](const Approach& a) { return a.failed; }));
    if (out.failed == n)
        return out;

    // Brackets of sign changes of the signed miss. The closest approach can jump between local
    // minima, and in strong winds every path through the goal may start inside a sliver of
    // headings far narrower than the scan step, so an interval is split until the fan of paths
    // is resolved near the goal: its two closest points must lie within a fraction of their
    // distance from it. The splitting goes in rounds, every unresolved interval halved at once.
    struct Interval {
        double b0, b1;
        Approach a0, a1;
        double parentSpread = std::numeric_limits<double>::infinity(); ///< |Δ closest point| of the interval halved
    };
    std::vector<Interval> open;
    open.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        open.push_back({i * dBeta, (i + 1) * dBeta, scan[static_cast<std::size_t>(i)], scan[static_cast<std::size_t>((i + 1) % n)]});

    const double acceptMiss = 1e-7 * d0 + 1e-12;
    const auto refine = [&](const Bracket& br) {
        Refined result;
        auto betaTol = boost::math::tools::eps_tolerance<double>(30);
        auto fullTol = boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits - 4);
        // Stage 1: loose tolerance to ~1e-9 in β.
        // It may stop as soon as the miss is down at the loose integration's noise.
        double coarseBest = std::min(std::abs(br.mLo), std::abs(br.mHi));
        double tNear = kNaN; // closest-approach time of the best coarse shot
        // The last two evaluations (at first the bracket's ends) give the slope of the miss.
        double bOld = br.lo, mOld = br.mLo, bNew = br.hi, mNew = br.mHi;
        const auto mCoarse = [&](double b) {
            const Approach a = coarse(b);
            if (std::abs(a.signedMiss) < coarseBest || !std::isfinite(tNear))
                tNear = a.time;
            coarseBest = std::min(coarseBest, std::abs(a.signedMiss));
            bOld = bNew;
            mOld = mNew;
            bNew = b;
            mNew = a.signedMiss;
            return a.signedMiss;
        };
        const auto coarseDone = [&](double x, double y) { return coarseBest < 1e-6 * d0 || betaTol(x, y); };
        std::uintmax_t iters = 60;
        auto [lo, hi] = boost::math::tools::toms748_solve(mCoarse, br.lo, br.hi, br.mLo, br.mHi, coarseDone, iters);
        // Stage 2: fine tolerance. The path through the goal meets it near the coarse
        // closest-approach time, so the fine shots need not fly much longer than that.
        const double fineHorizon = std::isfinite(tNear) && tNear > 0.0 ? std::min(tMax, 1.25 * tNear + 1e-3 * tMax) : tMax;
        Approach hit;
        double hitBeta = kNaN;
        const auto fineShot = [&](double b) {
            const Approach a = shot.shootFine(b, fineRel, fineAbs, fineHorizon);
            if (!a.failed && (!std::isfinite(hit.distance) || a.distance < hit.distance)) {
                hit = a;
                hitBeta = b;
            }
            return a;
        };
        // Done once a fine shot passes B a thousand times closer than acceptance.
        const auto hitGoal = [&] { return hit.distance < 1e-3 * acceptMiss; };
        // Secant steps from the coarse root with stage 1's slope: the coarse root is off by the
        // coarse integration's error only, so two or three fine shots usually suffice.
        const double mid = 0.5 * (lo + hi);
        {
            double x = mid, f = fineShot(mid).signedMiss;
            double slope = (mNew - mOld) / (bNew - bOld);
            for (int k = 0; k < 4 && !hitGoal() && std::isfinite(f) && std::isfinite(slope) && slope != 0.0; ++k) {
                const double next = x - f / slope;
                if (!(next > br.lo && next < br.hi))
                    break;
                const double fNext = fineShot(next).signedMiss;
                if (!std::isfinite(fNext) || next == x)
                    break;
                slope = (fNext - f) / (next - x);
                x = next;
                f = fNext;
            }
        }
        // Otherwise: a bracket around the coarse root, widened until it holds a sign change (it
        // does not when the coarse "root" was a jump), refined by TOMS 748.
        double width = std::max(1e-8, hi - lo);
        double a = kNaN, b = kNaN, fa = kNaN, fb = kNaN;
        for (int attempt = 0; attempt < 4 && !hitGoal() && !std::isfinite(a); ++attempt, width *= 30.0) {
            a = std::max(br.lo, mid - width);
            b = std::min(br.hi, mid + width);
            fa = fineShot(a).signedMiss;
            fb = fineShot(b).signedMiss;
            if (!(std::isfinite(fa) && std::isfinite(fb) && (fa > 0.0) != (fb > 0.0)))
                a = kNaN;
        }
        // When no sign change turns up but a fine shot already hit the goal, the bracket ends on
        // the root itself (a scan heading straight through it, whose miss has the sign of
        // round-off); otherwise the coarse "root" was a jump of the closest approach.
        if (std::isfinite(a) && !hitGoal()) {
            iters = 40;
            const auto fineDone = [&](double x, double y) { return hitGoal() || fullTol(x, y); };
            boost::math::tools::toms748_solve([&](double x) { return fineShot(x).signedMiss; }, a, b, fa, fb, fineDone, iters);
        }
        if (hit.failed || !(hit.distance <= acceptMiss) || !(hit.time > 0.0))
            return result;

        Extremal e;
        e.time = hit.time;
        e.headingStart = wrapAngle(backward ? hit.betaEnd : hitBeta);
        e.headingEnd = wrapAngle(backward ? hitBeta : hit.betaEnd);
        e.miss = hit.distance;
        if (options.pathSamples >= 2) {
            IntegrationOptions io;
            io.duration = hit.time;
            io.relTol = fineRel;
            io.absTol = fineAbs;
            io.maxSteps = options.maxSteps;
            io.samples = options.pathSamples;
            IntegratedPath ip = integrateExtremal(*scenario.field, scenario.airspeed, origin, hitBeta, direction, io);
            if (!ip.completed)
                return result;
            if (backward) {
                // Flown from B back to A: reverse it into a flight from A, with t from A.
                std::reverse(ip.path.begin(), ip.path.end());
                for (auto& p : ip.path)
                    p.t = hit.time - p.t;
                // The residual of a backward shot lies at A; pin the start onto A (it is within
                // `miss` of it) so the invariant path.front() = A holds for every extremal.
                ip.path.front() = {0.0, scenario.start.x(), scenario.start.y(), ip.path.front().beta};
            }
            for (auto& p : ip.path)
                p.beta = wrapAngle(p.beta);
            e.path = std::move(ip.path);
            // Time-optimal extremals need V + w·e_β > 0 all along (the minimum principle); where it
            // fails the extremal maximises the Hamiltonian instead.
            const bool margin = std::all_of(e.path.begin(), e.path.end(), [&](const PathSample& p) {
                return headingSpeedMargin(*scenario.field, scenario.airspeed, p.position(), p.beta) > 0.0;
            });
            if (!margin) {
                result.rejectedMargin = true;
                return result;
            }
        }
        result.extremal = std::move(e);
        return result;
    };
    // Brackets are refined as they turn up, in the same batch as the next round of halving, so that
    // both threads stay busy while the last rounds have few intervals to halve; the longer
    // refinements go first. The order of the results does not depend on that.
    std::vector<Bracket> brackets;
    std::vector<Refined> refined;
    std::size_t handedOut = 0; // brackets[0, handedOut) are refined or being refined
    constexpr double kMinWidth = 1e-10; // rad
    constexpr int kSplitBudget = 4000;  // extra shots, bounding the work in pathological fields
    int budget = kSplitBudget;
    while (!open.empty() || handedOut < brackets.size()) {
        std::vector<Interval> split;
        for (const Interval& iv : open) {
            const bool usable = !iv.a0.failed && !iv.a1.failed && std::isfinite(iv.a0.signedMiss) && std::isfinite(iv.a1.signedMiss);
            const bool signChange = usable && (iv.a0.signedMiss > 0.0) != (iv.a1.signedMiss > 0.0);
            const double near = std::min(iv.a0.distance, iv.a1.distance);
            // The closest distance D(β) is continuous even where its point jumps from one local
            // minimum to another; equal distances across a narrow interval mark such a jump, which
            // hides no root unless D dips in between, so it counts as resolved.
            // A jump shows itself sooner when halving leaves the closest points as far apart as before
            // while their times differ: the half without the jump was resolved at once.
            const double spread = (iv.a0.point - iv.a1.point).norm();
            const bool tied = std::abs(iv.a0.distance - iv.a1.distance) < 0.02 * near;
            const bool jumpInTime = std::abs(iv.a0.time - iv.a1.time) > 0.1 * std::max(iv.a0.time, iv.a1.time);
            const bool tie = tied && (iv.b1 - iv.b0 < dBeta / 64.0 || (jumpInTime && spread > 0.9 * iv.parentSpread));
            const bool unresolved = usable && !tie && spread > 0.25 * near + 0.02 * d0;
            if (unresolved && iv.b1 - iv.b0 > kMinWidth && budget > 0) {
                --budget;
                split.push_back(iv);
                continue;
            }
            // Where both closest points are the origin itself (the paths move away from the goal
            // at once) the sign flips with the heading through the direction away from the goal;
            // |miss| = d0 there: no root.
            const bool atOrigin = usable && iv.a0.time == 0.0 && iv.a1.time == 0.0;
            if (signChange && !atOrigin)
                brackets.push_back({iv.b0, iv.b1, iv.a0.signedMiss, iv.a1.signedMiss});
        }
        std::vector<Approach> mid(split.size());
        const std::size_t first = handedOut, fresh = brackets.size() - handedOut;
        refined.resize(brackets.size());
        handedOut = brackets.size();
        const auto ran = pool.run(static_cast<int>(fresh + split.size()), [&](int job) {
            const auto k = static_cast<std::size_t>(job);
            if (k < fresh) {
                refined[first + k] = refine(brackets[first + k]);
                return;
            }
            const Interval& iv = split[k - fresh];
            mid[k - fresh] = coarse(0.5 * (iv.b0 + iv.b1));
        }, options.cancel);
        if (!detail::TaskPool::allRan(ran)) {
            out.cancelled = true;
            return out;
        }
        open.clear();
        for (std::size_t k = 0; k < split.size(); ++k) {
            const Interval& iv = split[k];
            const double bm = 0.5 * (iv.b0 + iv.b1);
            const double spread = (iv.a0.point - iv.a1.point).norm();
            open.push_back({iv.b0, bm, iv.a0, mid[k], spread});
            open.push_back({bm, iv.b1, mid[k], iv.a1, spread});
        }
    }
    // In heading order, as the brackets lie.
    std::vector<std::size_t> order(brackets.size());
    for (std::size_t k = 0; k < order.size(); ++k)
        order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return brackets[x].lo < brackets[y].lo; });
    for (const std::size_t k : order) {
        Refined& r = refined[k];
        out.rejectedMargin += r.rejectedMargin ? 1 : 0;
        if (r.extremal)
            out.found.push_back(std::move(*r.extremal));
    }
    return out;
}

} // namespace

Solution solveShooting(const Scenario& scenario, const SolverOptions& options)
{
    if (auto err = validateScenario(scenario))
        return failure(SolveStatus::InvalidInput, SolveMethod::Shooting, *err);
    if (options.headingSamples < 8 || options.headingSamples > 100000)
        return failure(SolveStatus::InvalidInput, SolveMethod::Shooting, Diagnostic(DiagnosticCode::HeadingSamplesOutOfRange));
    const double tMax = options.maxTime > 0.0 ? options.maxTime : automaticMaxTime(scenario);
    if (!std::isfinite(tMax) || !(tMax > 0.0))
        return failure(SolveStatus::InvalidInput, SolveMethod::Shooting, Diagnostic(DiagnosticCode::TimeBoundInvalid));

    // Forward from A always; backward from B too where the wind at A is above 2V (there the
    // paths through B leave A within a sliver of headings) or when the forward search found none.
    detail::TaskPool& pool = detail::TaskPool::ofThisThread(options.threads);
    const auto search = [&](bool backward) {
        return detail::withConcreteField(*scenario.field, [&](const auto& field) {
            return searchFrom(field, scenario, options, tMax, backward, pool);
        });
    };
    Search forward = search(false);
    if (forward.cancelled)
        return failure(SolveStatus::Cancelled, SolveMethod::Shooting, Diagnostic(DiagnosticCode::Cancelled));
    const double windA = scenario.field->velocity(scenario.start).norm();
    Search backward;
    const bool tryBackward = forward.found.empty() || windA > 2.0 * scenario.airspeed;
    if (tryBackward) {
        backward = search(true);
        if (backward.cancelled)
            return failure(SolveStatus::Cancelled, SolveMethod::Shooting, Diagnostic(DiagnosticCode::Cancelled));
    }
    if (forward.failed == forward.scanned && (!tryBackward || backward.failed == backward.scanned))
        return failure(SolveStatus::IntegrationFailed, SolveMethod::Shooting,
                       Diagnostic(DiagnosticCode::IntegrationFailedEverywhere));

    Solution sol;
    sol.method = SolveMethod::Shooting;
    sol.candidates = std::move(forward.found);
    for (auto& e : backward.found)
        sol.candidates.push_back(std::move(e));
    detail::finishSolution(sol);
    if (!sol) {
        using C = DiagnosticCode;
        Diagnostic why(tryBackward ? C::NoExtremalFromAAndB : C::NoExtremalFromA,
                       {tMax, static_cast<std::int64_t>(forward.scanned)});
        // When flying the straight track works, B is reachable, and the search failed because the
        // paths depend too sensitively on the heading (strong shear over a long flight).
        if (const double track = straightTrackEstimate(scenario); std::isfinite(track))
            why.note(Diagnostic(C::ReachableButTooSensitive, {track}));
        else
            why.note(Diagnostic(C::MaybeUnreachable));
        const int rejected = forward.rejectedMargin + backward.rejectedMargin;
        if (rejected > 0)
            why.note(Diagnostic(C::MinimumPrincipleRejected, {std::int64_t{rejected}}));
        const int failed = forward.failed + backward.failed;
        if (failed > 0)
            why.note(Diagnostic(C::IntegrationFailedFor, {std::int64_t{failed}}));
        sol.status = SolveStatus::NotFound;
        detail::setDiagnostic(sol, std::move(why));
    }
    return sol;
}

} // namespace zermelo
