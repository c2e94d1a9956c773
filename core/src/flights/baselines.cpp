#include "zermelo/flights/baselines.hpp"

#include "flights/family_member.hpp"
#include "flights/straight_track.hpp"

#include "zermelo/numerics/dynamics.hpp"
#include "zermelo/search/solver.hpp"

#include <boost/math/quadrature/gauss.hpp>
#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace zermelo {

namespace {

namespace odeint = boost::numeric::odeint;

constexpr int kMaxBaselineSamples = 1000000;
constexpr std::size_t kMaxPursuitSteps = 1000000;

using C = DiagnosticCode;

// Common checks; None when the scenario and options can be flown.
Diagnostic problem(const Scenario& scenario, const BaselineOptions& options)
{
    if (auto refused = validateScenario(scenario))
        return std::move(*refused);
    if (options.samples < 2 || options.samples > kMaxBaselineSamples)
        return Diagnostic(C::BaselineSamples, {std::int64_t{kMaxBaselineSamples}});
    if (!(options.maxTime >= 0.0) || !std::isfinite(options.maxTime))
        return Diagnostic(C::BaselineMaxTime);
    return {};
}

/// Why the flight does not arrive, with its English message.
void fail(BaselineResult& out, Diagnostic why)
{
    out.message = describe(why);
    out.diagnostic = std::move(why);
}

// A node of a flown path with the ground velocity there, for cubic Hermite resampling.
struct Node {
    double t;
    Vec2 p, v;
};

// Resamples nodes (increasing t) uniformly in time over [t0, tEnd] by cubic Hermite interpolation,
// which keeps the drawn path as smooth as the integrator's own steps.
std::vector<Vec2> resample(const std::vector<Node>& nodes, int samples, std::vector<double>& times)
{
    std::vector<Vec2> out;
    times.clear();
    if (nodes.empty())
        return out;
    const double t0 = nodes.front().t, t1 = nodes.back().t;
    if (nodes.size() == 1 || !(t1 > t0)) {
        out.push_back(nodes.front().p);
        times.push_back(t0);
        return out;
    }
    out.reserve(static_cast<std::size_t>(samples));
    std::size_t seg = 0;
    for (int k = 0; k < samples; ++k) {
        const double t = k == samples - 1 ? t1 : t0 + (t1 - t0) * k / (samples - 1);
        while (seg + 2 < nodes.size() && nodes[seg + 1].t < t)
            ++seg;
        const Node& a = nodes[seg];
        const Node& b = nodes[seg + 1];
        const double h = b.t - a.t;
        const double s = h > 0.0 ? std::clamp((t - a.t) / h, 0.0, 1.0) : 0.0;
        const double s2 = s * s, s3 = s2 * s;
        const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
        out.push_back(h00 * a.p + h10 * h * a.v + h01 * b.p + h11 * h * b.v);
        times.push_back(t);
    }
    return out;
}

Diagnostic entersZone(int zone, const Vec2& p)
{
    return Diagnostic(C::TrackEntersObstacle, {static_cast<std::int64_t>(zone + 1), p});
}

double headingTowards(const Vec2& from, const Vec2& to, double fallback)
{
    const Vec2 d = to - from;
    return d.squaredNorm() > 0.0 ? wrapAngle(std::atan2(d.y(), d.x())) : fallback;
}

} // namespace

namespace {

using State = std::array<double, 2>;

/// Pursuit: the heading always points at B, so dx/dt = V (B − x)/|B − x| + w(x, t0 + t), t the
/// time since the departure at the clock time t0.
struct PursuitRhs {
    const WindField& field;
    double v;
    Vec2 b;
    double clock = 0.0;
    void operator()(const State& s, State& ds, double t) const
    {
        const Vec2 p(s[0], s[1]);
        const Vec2 d = b - p;
        const double r = d.norm();
        const Vec2 w = field.velocity(p, clock + t);
        const Vec2 e = r > 0.0 ? Vec2(d / r) : Vec2::Zero();
        ds[0] = v * e.x() + w.x();
        ds[1] = v * e.y() + w.y();
    }
    Vec2 velocity(const Vec2& p, double t) const
    {
        State ds{};
        (*this)(State{p.x(), p.y()}, ds, t);
        return Vec2(ds[0], ds[1]);
    }
    Vec2 wind(const Vec2& p, double t) const { return field.velocity(p, clock + t); }
};

/// Why the pursuit ends at p, time t and distance r from B without arriving (None: it goes on).
Diagnostic pursuitStops(const PursuitRhs& rhs, const Vec2& p, double t, double r, double farAway, double maxTime,
                        std::size_t steps)
{
    if (r > farAway)
        return Diagnostic(C::PursuitBlownAway, {t, p});
    if (t >= maxTime && rhs.velocity(p, t).norm() <= 1e-6 * rhs.v)
        return Diagnostic(C::PursuitStalls, {p}); // an equilibrium: the wind there is exactly opposite to the heading at B
    if (t >= maxTime)
        return Diagnostic(C::PursuitTimeout, {maxTime, p, r});
    if (steps > kMaxPursuitSteps)
        return Diagnostic(C::PursuitStepLimit, {static_cast<std::int64_t>(kMaxPursuitSteps), p});
    return {};
}

/// The flown nodes resampled uniformly in time, the heading pointing at B (kept where at B).
std::vector<PathSample> pursuitPath(const std::vector<Node>& nodes, int samples, const Vec2& a, const Vec2& b, bool arrived)
{
    std::vector<double> times;
    const auto points = resample(nodes, samples, times);
    std::vector<PathSample> path;
    path.reserve(points.size());
    double beta = headingTowards(a, b, 0.0);
    for (std::size_t k = 0; k < points.size(); ++k) {
        beta = headingTowards(points[k], b, beta);
        path.push_back({times[k], points[k].x(), points[k].y(), beta});
    }
    if (arrived && !path.empty()) {
        path.back().x = b.x();
        path.back().y = b.y();
    }
    return path;
}

} // namespace

BaselineResult flyPursuit(const Scenario& scenario, const BaselineOptions& options)
{
    BaselineResult out;
    out.kind = BaselineKind::Pursuit;
    if (Diagnostic refused = problem(scenario, options)) {
        fail(out, std::move(refused));
        return out;
    }
    const WindField& field = *scenario.field;
    const double v = scenario.airspeed;
    const Vec2 a = scenario.start, b = scenario.target;
    const double length = (b - a).norm();
    double maxTime = options.maxTime > 0.0 ? options.maxTime : automaticMaxTime(scenario);
    if (!(maxTime > 0.0) || !std::isfinite(maxTime))
        maxTime = 100.0 * length / v; // a fallback that still bounds the flight

    // The direction field is singular at B; the flight stops within a radius ε of B and the last
    // stretch is flown at the closing speed V + w·e there, e the unit vector towards B.
    const double radius = 1e-9 * length + 1e-12;
    const PursuitRhs rhs{field, v, b, scenario.depart};
    const Obstacles& zones = scenario.obstacles;
    const double tol = obstacleTolerance(zones, a, b);
    auto stepper = odeint::make_controlled(1e-12, 1e-10, odeint::runge_kutta_dopri5<State>());
    State s{a.x(), a.y()};
    double t = 0.0;
    double dt = std::min(maxTime, length / (v + rhs.wind(a, 0.0).norm())) * 1e-2;
    std::vector<Node> nodes{{0.0, a, rhs.velocity(a, 0.0)}};
    for (std::size_t steps = 1;; ++steps) {
        const Vec2 p(s[0], s[1]);
        const double r = (b - p).norm();
        if (r <= radius) {
            const Vec2 e = r > 0.0 ? Vec2((b - p) / r) : Vec2::Zero();
            const double closing = v + rhs.wind(p, t).dot(e);
            out.arrived = true;
            out.time = t + (closing > 0.0 ? r / closing : 0.0);
            nodes.push_back({out.time, b, rhs.velocity(p, t)});
            break;
        }
        if (Diagnostic stop = pursuitStops(rhs, p, t, r, 100.0 * length, maxTime, steps)) {
            fail(out, std::move(stop));
            break;
        }
        // No step may carry the airship farther than half the remaining distance: it cannot then
        // jump across B, where the heading reverses.
        dt = std::min({dt, 0.5 * r / (v + rhs.wind(p, t).norm()), maxTime - t});
        const State before = s;
        const double tBefore = t;
        int rejected = 0;
        while (stepper.try_step(rhs, s, t, dt) == odeint::fail)
            if (++rejected > 500 || !(dt > 0.0))
                break;
        if (rejected > 500 || !std::isfinite(s[0]) || !std::isfinite(s[1]) || !(t > tBefore)) {
            s = before;
            fail(out, Diagnostic(C::PursuitIntegrationFailed, {Vec2(before[0], before[1])}));
            break;
        }
        const Vec2 p0(before[0], before[1]);
        if (!zones.empty() && zones.firstEntry(p0, Vec2(s[0], s[1]), tol)) {
            // The step's chord enters a zone: the entry located by bisection on the length h of
            // one Dormand–Prince step from the step's start, the chord to x(h) clear below it.
            double lo = 0.0, hi = t - tBefore;
            State atLo = before, atHi = s;
            for (int k = 0; k < 80 && hi - lo > 1e-15 * std::max(1.0, t); ++k) {
                const double mid = 0.5 * (lo + hi);
                State x = before;
                odeint::runge_kutta_dopri5<State> single; // afresh: it keeps the last step's derivative (FSAL)
                single.do_step(rhs, x, tBefore, mid);
                if (zones.firstEntry(p0, Vec2(x[0], x[1]), tol)) {
                    hi = mid;
                    atHi = x;
                } else {
                    lo = mid;
                    atLo = x;
                }
            }
            double at = 0.0;
            const int zone = detail::enteredZone(zones, p0, Vec2(atHi[0], atHi[1]), tol, &at);
            const Vec2 entry(atLo[0], atLo[1]);
            if (lo > 0.0)
                nodes.push_back({tBefore + lo, entry, rhs.velocity(entry, tBefore + lo)});
            fail(out, entersZone(std::max(zone, 0), entry));
            break;
        }
        nodes.push_back({t, Vec2(s[0], s[1]), rhs.velocity(Vec2(s[0], s[1]), t)});
    }
    out.path = pursuitPath(nodes, options.samples, a, b, out.arrived);
    return out;
}

namespace {

/// The straight track's path, uniform in time: ℓ(t) by linear interpolation of the cumulative
/// table (ell, time), the heading the one that keeps the ground velocity on the track (B pinned
/// at the end when arrived).
std::vector<PathSample> trackPath(const WindField& field, const Scenario& scenario, const std::vector<double>& ell,
                                  const std::vector<double>& time, int requested, bool arrived)
{
    const double v = scenario.airspeed;
    const Vec2 a = scenario.start, b = scenario.target;
    const Vec2 e = (b - a) / (b - a).norm();
    const Vec2 n(-e.y(), e.x());
    // Samples uniform in time: ℓ(t) by linear interpolation of the cumulative table.
    const double tEnd = time.back();
    const int samples = tEnd > 0.0 ? requested : 1;
    std::vector<PathSample> path;
    path.reserve(static_cast<std::size_t>(samples));
    std::size_t seg = 0;
    for (int k = 0; k < samples; ++k) {
        const double t = samples == 1 ? 0.0 : (k == samples - 1 ? tEnd : tEnd * k / (samples - 1));
        while (seg + 2 < time.size() && time[seg + 1] < t)
            ++seg;
        double l = 0.0;
        if (time.size() >= 2) {
            const double u = time[seg + 1] > time[seg] ? (t - time[seg]) / (time[seg + 1] - time[seg]) : 0.0;
            l = ell[seg] + std::clamp(u, 0.0, 1.0) * (ell[seg + 1] - ell[seg]);
        }
        const Vec2 p = (arrived && k == samples - 1) ? b : Vec2(a + l * e);
        const Vec2 w = field.velocity(a + l * e, scenario.depart + t);
        const Vec2 air = trackAirVelocity(v, w.dot(n), e, n);
        path.push_back({t, p.x(), p.y(), wrapAngle(std::atan2(air.y(), air.x()))});
    }
    return path;
}

} // namespace

BaselineResult flyStraightTrack(const Scenario& scenario, const BaselineOptions& options)
{
    BaselineResult out;
    out.kind = BaselineKind::StraightTrack;
    if (Diagnostic refused = problem(scenario, options)) {
        fail(out, std::move(refused));
        return out;
    }
    const double v = scenario.airspeed;
    const Vec2 a = scenario.start, b = scenario.target;
    // The track is the segment A → B: where it enters a zone it is flown up to the entry only.
    double at = 1.0;
    const Obstacles& zones = scenario.obstacles;
    const int zone = zones.empty() ? -1 : detail::enteredZone(zones, a, b, obstacleTolerance(zones, a, b), &at);
    const Vec2 end = zone >= 0 ? Vec2(a + at * (b - a)) : b;
    const int pieces = std::max(2 * options.samples, 512);
    detail::TrackTimes track;
    if (zone >= 0 && !((end - a).norm() > 0.0))
        track = detail::TrackTimes{{0.0}, {0.0}, Diagnostic()}; // A on the zone's boundary, the track pointing in
    else
        track = detail::straightTrackTimes(*scenario.field, v, a, end, pieces, 1e-9 * v, scenario.depart);
    if (!track.arrived())
        fail(out, std::move(track.failure));
    else if (zone >= 0)
        fail(out, entersZone(zone, end));
    else {
        out.arrived = true;
        out.time = track.time.back();
    }
    out.path = trackPath(*scenario.field, scenario, track.ell, track.time, options.samples, out.arrived);
    return out;
}

} // namespace zermelo

namespace zermelo::detail {

namespace {

/// The straight track in a wind that changes with time: the point at ℓ is reached at T(ℓ), and
/// dT/dℓ = 1 / s(ℓ, clock + T), integrated by Dormand–Prince (tolerances 1e-13 h absolute, 1e-12
/// relative) over each of the equal pieces in turn. Where the track cannot be flown is checked at
/// every point the integrator evaluates and at the piece ends; groundSpeedAt(ℓ, t) returns NaN
/// there, having set out.failure.
template <class GroundSpeed>
void timedTrack(double length, int pieces, double clock, const GroundSpeed& groundSpeedAt, TrackTimes& out)
{
    using Time = std::array<double, 1>;
    bool bad = false;
    const auto rhs = [&](const Time& T, Time& dT, double ell) {
        const double s = bad ? kNaN : groundSpeedAt(ell, clock + T[0]);
        if (std::isnan(s)) {
            bad = true;
            dT[0] = 0.0;
            return;
        }
        dT[0] = 1.0 / s;
    };
    const double dl = length / pieces;
    out.ell = {0.0};
    out.time = {0.0};
    out.ell.reserve(static_cast<std::size_t>(pieces) + 1);
    out.time.reserve(static_cast<std::size_t>(pieces) + 1);
    if (std::isnan(groundSpeedAt(0.0, clock)))
        return;
    auto stepper = odeint::make_controlled(1e-13, 1e-12, odeint::runge_kutta_dopri5<Time>());
    Time T{0.0};
    for (int k = 0; k < pieces; ++k) {
        const double l0 = k * dl, l1 = k + 1 == pieces ? length : (k + 1) * dl;
        odeint::integrate_adaptive(stepper, rhs, T, l0, l1, 0.25 * (l1 - l0));
        if (bad || !std::isfinite(T[0]) || std::isnan(groundSpeedAt(l1, clock + T[0])))
            break;
        out.ell.push_back(l1);
        out.time.push_back(T[0]);
    }
}

} // namespace

TrackTimes straightTrackTimes(const WindField& field, double airspeed, const Vec2& a, const Vec2& b, int pieces,
                              double minSpeed, double clock)
{
    const double v = airspeed;
    const double length = (b - a).norm();
    const Vec2 e = (b - a) / length;  // along the track
    const Vec2 n(-e.y(), e.x());      // across it

    // At a point of the segment decompose w = w∥ e + w⊥ n. The heading that keeps the ground velocity
    // on the track has V e_β = √(V² − w⊥²) e − w⊥ n, which needs |w⊥| ≤ V; the ground speed is then
    // s = w∥ + √(V² − w⊥²), which must stay positive. The flight time is T = ∫₀ᴸ dℓ / s(ℓ).
    TrackTimes out;
    Diagnostic& failure = out.failure;
    const auto groundSpeedAt = [&](double ell, double t) {
        const Vec2 p = a + ell * e;
        const Vec2 w = field.velocity(p, t);
        const double along = w.dot(e), across = w.dot(n);
        if (!std::isfinite(along) || !std::isfinite(across)) {
            failure = Diagnostic(C::WindNotFiniteAt, {p});
            return kNaN;
        }
        if (std::abs(across) > v) {
            failure = Diagnostic(C::CrossWindTooStrong, {p});
            return kNaN;
        }
        const double s = trackGroundSpeed(v, along, across);
        if (!(s > minSpeed)) {
            failure = Diagnostic(C::HeadWindTooStrong, {p});
            return kNaN;
        }
        return s;
    };
    if (!field.stationary()) {
        timedTrack(length, pieces, clock, groundSpeedAt, out);
        return out;
    }
    const auto groundSpeed = [&](double ell) { return groundSpeedAt(ell, kStationaryTime); };

    // Cumulative time over the equal pieces of the segment, each by 10-point Gauss–Legendre; the
    // piece ends and the Gauss nodes also serve as the scan for points where the track is impossible.
    const double dl = length / pieces;
    out.ell = {0.0};
    out.time = {0.0};
    out.ell.reserve(static_cast<std::size_t>(pieces) + 1);
    out.time.reserve(static_cast<std::size_t>(pieces) + 1);
    groundSpeed(0.0);
    for (int k = 0; k < pieces && !failure; ++k) {
        const double l0 = k * dl, l1 = k + 1 == pieces ? length : (k + 1) * dl;
        bool bad = false;
        const double piece = boost::math::quadrature::gauss<double, 10>::integrate(
            [&](double l) {
                const double s = groundSpeed(l);
                if (std::isnan(s)) {
                    bad = true;
                    return 0.0;
                }
                return 1.0 / s;
            },
            l0, l1);
        if (bad || std::isnan(groundSpeed(l1)))
            break;
        out.ell.push_back(l1);
        out.time.push_back(out.time.back() + piece);
    }
    return out;
}

} // namespace zermelo::detail
