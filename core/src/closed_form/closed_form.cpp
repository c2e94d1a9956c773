// Closed-form solutions: the seed's linear shear (core/MATH.md § The linear shear) and uniform
// wind (core/MATH.md § Uniform wind).
#include "zermelo/closed_form/closed_form.hpp"
#include "zermelo/fields/time_fields.hpp"
#include "zermelo/search/solver.hpp"

#include "closed_form/shear_extremal.hpp"
#include "search/solver_detail.hpp"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace zermelo {

using detail::cancelled;
using detail::failure;
using detail::finishSolution;

namespace {

// --- Linear shear u = −k·y, k = V/h > 0, B at the origin -------------------------------------
//
// Along an extremal dβ/dt = k cos²β, so tan β − tan β_B = k (t − t_B) and β stays on one branch,
// σ = sign(cos β) = +1 for (−π/2, π/2) and −1 for (π/2, 3π/2). With p = tan β_A, q = tan β_B and
// sec β = σ√(1 + tan²β), artanh(sin β) = σ asinh(tan β):
//   y_A = σ h (√(1+p²) − √(1+q²))
//   x_A = σ (h/2) [asinh p − asinh q − q√(1+q²) + 2p√(1+q²) − p√(1+p²)]
//   k T = q − p =: s > 0.
// For a given s the y-equation has exactly one solution: with η = σ y_A / h and the midpoint
// m = (p + q)/2, squaring a − b = η, a + b = −2ms/η (a, b the square roots) gives
//   m = −sign(η) (|η|/2) √((4 + s² − η²) / (s² − η²)),   s > |η|,
// so every extremal is a root of the one-dimensional residual F(s) = x_A(s) − x_A on a branch.

struct ShearPair {
    double p, q;
};

ShearPair shearHeadings(double s, double eta)
{
    double m = 0.0;
    if (eta != 0.0) {
        const double e2 = eta * eta;
        m = -std::copysign(0.5 * std::abs(eta), eta) * std::sqrt((4.0 + s * s - e2) / ((s - std::abs(eta)) * (s + std::abs(eta))));
    }
    return {m - 0.5 * s, m + 0.5 * s};
}

/// The extremal of branch σ that arrives at B (the origin) with tan β_B = q; its point where
/// tan β = p is the start A of that flight (detail::ShearExtremal, shared with the families).
detail::ShearExtremal arrivingAtB(double q, double sigma, double k, double V)
{
    return detail::ShearExtremal(Vec2::Zero(), q, sigma, k, V);
}

double branchHeading(double tanBeta, double sigma)
{
    return wrapAngle(std::atan(tanBeta) + (sigma < 0.0 ? kPi : 0.0));
}

struct ShearRoot {
    double s;      // k·T
    double sigma;  // branch; 0 for the singular vertical extremal
};

/// Every root of F on both branches, for h > 0, start (X, Y) relative to B.
std::vector<ShearRoot> shearRoots(double X, double Y, double h, double sMax)
{
    std::vector<ShearRoot> roots;
    const auto tol = boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits - 1);
    for (const double sigma : {1.0, -1.0}) {
        const double eta = sigma * Y / h;
        const double s0 = std::abs(eta);
        const auto F = [&](double s) {
            const auto [p, q] = shearHeadings(s, eta);
            // As arrivingAtB(q, …).at(p − q, 0).x, without its angles and with one logarithm.
            using detail::ShearExtremal;
            const double secQ = sigma * std::sqrt(1.0 + q * q);
            return ShearExtremal::displacement(q, secQ, sigma, h, p - q, ShearExtremal::asinhDifference(p, q), 0.0).x() - X;
        };
        // Far out x_A ~ −σ h s²/4, so F takes the sign −σ for large s; look for the first s
        // beyond which it surely keeps that sign, then scan geometrically in s − s0.
        double sHi = s0 + 2.0 + 4.0 * std::sqrt(std::abs(X) / h);
        for (int i = 0; i < 60 && F(sHi) * -sigma <= 0.0; ++i)
            sHi = s0 + 2.0 * (sHi - s0);
        sHi = std::min(sHi, sMax);
        if (!(sHi > s0))
            continue;
        const double dLo = 1e-13 * (1.0 + s0), dHi = sHi - s0;
        if (dHi <= dLo)
            continue;
        constexpr int kScan = 40;
        const double ratio = std::pow(dHi / dLo, 1.0 / kScan);
        double sPrev = s0 + dLo, fPrev = F(sPrev);
        double d = dLo;
        for (int i = 1; i <= kScan; ++i) {
            d = i == kScan ? dHi : d * ratio;
            const double s = s0 + d, f = F(s);
            if (f == 0.0) {
                roots.push_back({s, sigma});
            } else if (fPrev != 0.0 && (f > 0.0) != (fPrev > 0.0)) {
                std::uintmax_t iters = 200;
                const auto [lo, hi] = boost::math::tools::toms748_solve(F, sPrev, s, fPrev, f, tol, iters);
                roots.push_back({0.5 * (lo + hi), sigma});
            }
            sPrev = s;
            fPrev = f;
        }
    }
    return roots;
}

std::vector<PathSample> shearPath(const ShearRoot& r, double X, double Y, double h, double k, int samples)
{
    std::vector<PathSample> path;
    if (samples < 2)
        return path;
    path.reserve(static_cast<std::size_t>(samples));
    const double T = r.s / k;
    if (r.sigma == 0.0) { // vertical flight, β ≡ ∓π/2 (dβ/dt = k cos²β = 0)
        const double dir = Y > 0.0 ? -1.0 : 1.0, V = k * h;
        for (int i = 0; i < samples; ++i) {
            const double t = i == samples - 1 ? T : T * i / (samples - 1);
            const double y = Y + dir * V * t;
            const double x = X - k * (Y * t + dir * 0.5 * V * t * t);
            path.push_back({t, x, y, wrapAngle(dir * 0.5 * kPi)});
        }
        return path;
    }
    const auto [p, q] = shearHeadings(r.s, r.sigma * Y / h);
    const detail::ShearExtremal extremal = arrivingAtB(q, r.sigma, k, k * h);
    for (int i = 0; i < samples; ++i) {
        const double t = i == samples - 1 ? T : T * i / (samples - 1);
        const double tb = i == samples - 1 ? q : p + k * t; // tan β(t), eq. 4.6
        PathSample sample = extremal.at(tb - q, t);
        sample.beta = branchHeading(tb, r.sigma);
        path.push_back(sample);
    }
    // The closed form is exact at both ends; pin them to A and B against round-off.
    path.front().x = X;
    path.front().y = Y;
    path.back().x = 0.0;
    path.back().y = 0.0;
    return path;
}

} // namespace

bool onShearAxis(const Vec2& target) { return std::abs(target.y()) <= 1e-12 * (1.0 + target.norm()); }

ClosedForm closedFormFor(const WindField& field, const Vec2& target)
{
    if (dynamic_cast<const CalmField*>(&field) || dynamic_cast<const UniformField*>(&field))
        return ClosedForm::StraightLine;
    if (dynamic_cast<const LinearShearField*>(&field) && onShearAxis(target))
        return ClosedForm::LinearShear;
    if (dynamic_cast<const TidalField*>(&field))
        return ClosedForm::UniformInSpace;
    return ClosedForm::None;
}

Solution solveLinearShear(const Scenario& scenario, const SolverOptions& options)
{
    if (auto err = validateScenario(scenario))
        return failure(SolveStatus::InvalidInput, SolveMethod::ClosedForm, *err);
    const auto* shear = dynamic_cast<const LinearShearField*>(scenario.field.get());
    if (!shear)
        return failure(SolveStatus::InvalidInput, SolveMethod::ClosedForm,
                       Diagnostic(DiagnosticCode::ClosedFormShearOnly));
    const Vec2& B = scenario.target;
    if (!onShearAxis(B))
        return failure(SolveStatus::InvalidInput, SolveMethod::ClosedForm,
                       Diagnostic(DiagnosticCode::ClosedFormTargetOffAxis));
    if (std::abs(shear->airspeed() - scenario.airspeed) > 1e-12 * scenario.airspeed)
        return failure(SolveStatus::InvalidInput, SolveMethod::ClosedForm,
                       Diagnostic(DiagnosticCode::ClosedFormAirspeedMismatch));
    if (cancelled(options))
        return failure(SolveStatus::Cancelled, SolveMethod::ClosedForm, Diagnostic(DiagnosticCode::Cancelled));

    // h < 0 is the mirror image y → −y, β → −β of the case |h|.
    const double mirror = shear->h() < 0.0 ? -1.0 : 1.0;
    const double h = std::abs(shear->h());
    const double V = scenario.airspeed, k = V / h;
    const double X = scenario.start.x() - B.x(), Y = mirror * scenario.start.y();
    const double tMax = options.maxTime > 0.0 ? options.maxTime : std::numeric_limits<double>::infinity();

    std::vector<ShearRoot> roots = shearRoots(X, Y, h, k * tMax);
    // The singular extremal β ≡ ∓π/2 between the branches: straight vertical flight, which
    // reaches B exactly when X = sign(Y)·Y²/(2h).
    if (Y != 0.0 && std::abs(X - std::copysign(Y * Y / (2.0 * h), Y)) <= 1e-12 * (std::abs(X) + std::abs(Y) + h)
        && std::abs(Y) / V <= tMax)
        roots.push_back({k * std::abs(Y) / V, 0.0});

    Solution sol;
    sol.method = SolveMethod::ClosedForm;
    for (const auto& r : roots) {
        Extremal e;
        e.time = r.s / k;
        if (r.sigma == 0.0) {
            e.headingStart = e.headingEnd = wrapAngle((Y > 0.0 ? -0.5 : 0.5) * kPi);
        } else {
            const auto [p, q] = shearHeadings(r.s, r.sigma * Y / h);
            e.headingStart = branchHeading(p, r.sigma);
            e.headingEnd = branchHeading(q, r.sigma);
            const Vec2 a = arrivingAtB(q, r.sigma, k, V).at(p - q, 0.0).position();
            e.miss = (a - Vec2(X, Y)).norm(); // the residual at A, carried to B by the flow
        }
        e.path = shearPath(r, X, Y, h, k, options.pathSamples);
        if (mirror < 0.0) {
            e.headingStart = wrapAngle(-e.headingStart);
            e.headingEnd = wrapAngle(-e.headingEnd);
        }
        for (auto& sample : e.path) {
            sample.x += B.x();
            sample.y *= mirror;
            if (mirror < 0.0)
                sample.beta = wrapAngle(-sample.beta);
        }
        sol.candidates.push_back(std::move(e));
    }
    finishSolution(sol);
    sol.check.method = CheckMethod::ClosedForm;
    sol.check.certified = static_cast<bool>(sol);
    if (sol)
        sol.check.lowerBound = sol.travelTime;
    detail::classifyExtremals(sol, scenario, options);
    if (!sol) {
        // Every start is reachable in the linear shear (one can always fly towards y = 0, where the
        // wind vanishes), so only the time bound can leave us without an extremal.
        sol.status = SolveStatus::NotFound;
        detail::setDiagnostic(sol, Diagnostic(DiagnosticCode::ShearTimeBound, {tMax}));
    }
    return sol;
}

// --- Uniform wind (and calm) ---------------------------------------------------------------
// With constant w the heading is constant and the ground track straight: B − A = (V e_β + w) T.
// Squaring |D − w T| = V T gives (|w|² − V²) T² − 2 (D·w) T + |D|² = 0.

namespace {

std::vector<double> uniformWindTimes(const Vec2& start, const Vec2& target, double V, const Vec2& w)
{
    const Vec2 D = target - start;
    const double a = w.squaredNorm() - V * V, b = -2.0 * D.dot(w), c = D.squaredNorm();
    std::vector<double> roots;
    if (std::abs(a) <= 1e-14 * V * V) {
        if (b < 0.0)
            roots.push_back(-c / b);
    } else {
        const double disc = b * b - 4.0 * a * c;
        if (disc >= 0.0) {
            const double qq = -0.5 * (b + std::copysign(std::sqrt(disc), b));
            for (const double r : {qq / a, qq != 0.0 ? c / qq : kNaN})
                if (std::isfinite(r) && r > 0.0)
                    roots.push_back(r);
        }
    }
    std::sort(roots.begin(), roots.end());
    return roots;
}

} // namespace

double uniformWindTime(const Vec2& start, const Vec2& target, double airspeed, const Vec2& wind)
{
    const auto roots = uniformWindTimes(start, target, airspeed, wind);
    return roots.empty() ? kNaN : roots.front();
}

Solution solveUniformWind(const Scenario& scenario, const SolverOptions& options)
{
    if (auto err = validateScenario(scenario))
        return failure(SolveStatus::InvalidInput, SolveMethod::ClosedForm, *err);
    Vec2 w = Vec2::Zero();
    if (const auto* uniform = dynamic_cast<const UniformField*>(scenario.field.get()))
        w = uniform->wind();
    else if (!dynamic_cast<const CalmField*>(scenario.field.get()))
        return failure(SolveStatus::InvalidInput, SolveMethod::ClosedForm,
                       Diagnostic(DiagnosticCode::ClosedFormStraightOnly));
    if (cancelled(options))
        return failure(SolveStatus::Cancelled, SolveMethod::ClosedForm, Diagnostic(DiagnosticCode::Cancelled));
    Solution sol;
    sol.method = SolveMethod::ClosedForm;
    const double V = scenario.airspeed;
    const double tMax = options.maxTime > 0.0 ? options.maxTime : std::numeric_limits<double>::infinity();
    const Vec2 D = scenario.target - scenario.start;
    for (const double T : uniformWindTimes(scenario.start, scenario.target, V, w)) {
        if (T > tMax)
            continue;
        Extremal e;
        e.time = T;
        const Vec2 air = D / T - w;
        e.headingStart = e.headingEnd = wrapAngle(std::atan2(air.y(), air.x()));
        for (int i = 0; i < options.pathSamples && options.pathSamples >= 2; ++i) {
            const double t = i == options.pathSamples - 1 ? T : T * i / (options.pathSamples - 1);
            const Vec2 p = i == options.pathSamples - 1 ? scenario.target : Vec2(scenario.start + D * (t / T));
            e.path.push_back({t, p.x(), p.y(), e.headingStart});
        }
        sol.candidates.push_back(std::move(e));
    }
    finishSolution(sol);
    sol.check.method = CheckMethod::ClosedForm;
    sol.check.certified = static_cast<bool>(sol);
    if (sol)
        sol.check.lowerBound = sol.travelTime;
    detail::classifyExtremals(sol, scenario, options);
    if (!sol) {
        if (w.norm() >= V) {
            sol.status = SolveStatus::Unreachable;
            detail::setDiagnostic(sol, Diagnostic(DiagnosticCode::UniformUnreachable, {w.norm(), V}));
        } else {
            sol.status = SolveStatus::NotFound;
            detail::setDiagnostic(sol, Diagnostic(DiagnosticCode::UniformTimeBound, {tMax}));
        }
    }
    return sol;
}

double uniformInSpaceTime(const Vec2& start, const Vec2& target, double airspeed, double depart,
                          const std::function<Vec2(double)>& drift, double tMax, int steps)
{
    if (!(airspeed > 0.0) || !std::isfinite(airspeed) || !(tMax > 0.0) || !std::isfinite(tMax) || !std::isfinite(depart)
        || steps < 1 || steps > 10'000'000)
        throw std::invalid_argument("uniformInSpaceTime: V > 0, 0 < tMax finite, depart finite and 1 <= steps <= 1e7");
    // g(T) = |D(T)| − V T with D(T) = B − A − (W(t0 + T) − W(t0)); g(0) = |B − A| ≥ 0.
    const Vec2 d = target - start, w0 = drift(depart);
    const auto g = [&](double T) { return (d - (drift(depart + T) - w0)).norm() - airspeed * T; };
    double lo = 0.0;
    if (!(d.norm() > 0.0))
        return 0.0;
    for (int k = 1; k <= steps; ++k) {
        double hi = k == steps ? tMax : tMax * k / steps;
        const double ghi = g(hi);
        if (!std::isfinite(ghi))
            return kNaN;
        if (ghi <= 0.0) {
            // The first sign change: bisect [lo, hi] (g(lo) > 0 ≥ g(hi)) to round-off.
            for (int i = 0; i < 200 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * hi; ++i) {
                const double mid = 0.5 * (lo + hi);
                if (g(mid) > 0.0)
                    lo = mid;
                else
                    hi = mid;
            }
            return hi;
        }
        lo = hi;
    }
    return kNaN;
}

Solution solveUniformInSpace(const Scenario& scenario, const SolverOptions& options)
{
    if (auto err = validateScenario(scenario))
        return failure(SolveStatus::InvalidInput, SolveMethod::ClosedForm, *err);
    const auto* tide = dynamic_cast<const TidalField*>(scenario.field.get());
    if (!tide)
        return failure(SolveStatus::InvalidInput, SolveMethod::ClosedForm,
                       Diagnostic(DiagnosticCode::NoClosedForm, {scenario.field->name()}));
    if (cancelled(options))
        return failure(SolveStatus::Cancelled, SolveMethod::ClosedForm, Diagnostic(DiagnosticCode::Cancelled));
    const double V = scenario.airspeed, t0 = scenario.depart;
    const ParameterMap p = tide->parameters();
    const double wMax = std::hypot(std::abs(p.at("u0")) + std::abs(p.at("au")), std::abs(p.at("v0")) + std::abs(p.at("av")));
    const double tMax = options.maxTime > 0.0 ? options.maxTime : 10.0 * automaticMaxTime(scenario);
    const Vec2 D = scenario.target - scenario.start;
    const double step = std::min(p.at("period") / 32.0, D.norm() / (V + wMax) / 8.0);
    const int steps = static_cast<int>(std::clamp(std::ceil(tMax / step), 1.0, 1e6));
    const auto drift = [tide](double t) { return tide->drift(t); };
    const double T = uniformInSpaceTime(scenario.start, scenario.target, V, t0, drift, tMax, steps);
    Solution sol;
    sol.method = SolveMethod::ClosedForm;
    if (std::isfinite(T) && T > 0.0) {
        Extremal e;
        e.time = T;
        const Vec2 air = D - (tide->drift(t0 + T) - tide->drift(t0)); // = V T e_β
        e.headingStart = e.headingEnd = wrapAngle(std::atan2(air.y(), air.x()));
        const Vec2 eb = headingVector(e.headingStart);
        for (int i = 0; i < options.pathSamples && options.pathSamples >= 2; ++i) {
            const double t = i == options.pathSamples - 1 ? T : T * i / (options.pathSamples - 1);
            const Vec2 q = i == options.pathSamples - 1 ? scenario.target
                                                        : Vec2(scenario.start + V * t * eb + tide->drift(t0 + t) - tide->drift(t0));
            e.path.push_back({t, q.x(), q.y(), e.headingStart});
        }
        sol.candidates.push_back(std::move(e));
    }
    finishSolution(sol);
    sol.check.method = CheckMethod::ClosedForm;
    sol.check.certified = static_cast<bool>(sol);
    if (sol) {
        sol.check.lowerBound = sol.travelTime;
    } else {
        sol.status = SolveStatus::NotFound;
        detail::setDiagnostic(sol, Diagnostic(DiagnosticCode::UniformTimeBound, {tMax}));
    }
    return sol;
}

} // namespace zermelo
