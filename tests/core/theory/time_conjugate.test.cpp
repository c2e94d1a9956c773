// Jacobi fields, conjugate points, the caustic, the cut locus and the classification in a wind
// that changes with time (core/MATH.md § Fans and baselines in time), against
// what the code does not share: the closed form of a tide, finite differences of neighbouring rays
// flown by this file's own RK4, and the stationary answers for a stationary wind that only claims
// to change.
#include "zermelo/theory/caustic.hpp"
#include "zermelo/theory/conjugate.hpp"
#include "zermelo/search/solver.hpp"

#include "flights/time_test_support.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

using namespace zermelo;
using namespace zermelo::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

double crossZ(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Finite differences of neighbouring rays from (origin, β0 ± h) flown by the test's own RK4:
/// δx ≈ (x(β0 + h) − x(β0 − h)) / 2h at τ_k = k·duration/n, with ρ = δx·e⊥_β and J = ẋ × δx.
struct FiniteDifferences {
    std::vector<Ray> centre;
    std::vector<Vec2> variation;
    std::vector<double> rho, focus;
};

FiniteDifferences finiteDifferences(const WindField& f, double V, const Vec2& origin, double beta0, double clock, double duration,
                                    int n, int substeps, double direction = 1.0)
{
    const double h = 1e-5;
    FiniteDifferences out;
    out.centre = traceRay(f, V, origin, beta0, clock, duration, n, substeps, direction);
    const auto plus = traceRay(f, V, origin, beta0 + h, clock, duration, n, substeps, direction);
    const auto minus = traceRay(f, V, origin, beta0 - h, clock, duration, n, substeps, direction);
    for (int k = 0; k <= n; ++k) {
        const auto i = static_cast<std::size_t>(k);
        const Vec2 d((plus[i][0] - minus[i][0]) / (2 * h), (plus[i][1] - minus[i][1]) / (2 * h));
        const Ray& c = out.centre[i];
        const Vec2 p(c[0], c[1]);
        const Vec2 e(std::cos(c[2]), std::sin(c[2])), en(-e.y(), e.x());
        const Vec2 velocity = direction * (V * e + f.velocity(p, clock + direction * duration * k / n));
        out.variation.push_back(d);
        out.rho.push_back(d.dot(en));
        out.focus.push_back(crossZ(velocity, d));
    }
    return out;
}

/// The sign changes of values[k] (k ≥ 1) at τ_k = k·duration/n, each located on the cubic through
/// the four samples around it (by bisection): to O(Δτ⁴), where a chord is O(Δτ²) off.
std::vector<double> signChanges(const std::vector<double>& values, double duration, int n)
{
    std::vector<double> out;
    const double dt = duration / n;
    for (std::size_t k = 2; k < values.size(); ++k)
        if ((values[k] > 0.0) != (values[k - 1] > 0.0)) {
            const std::size_t first = std::clamp<std::size_t>(k - 2, 1, values.size() - 4);
            const auto cubic = [&](double t) {
                double sum = 0.0;
                for (std::size_t i = first; i < first + 4; ++i) {
                    double li = values[i];
                    for (std::size_t j = first; j < first + 4; ++j)
                        if (j != i)
                            li *= (t - static_cast<double>(j) * dt) / (static_cast<double>(i) - static_cast<double>(j)) / dt;
                    sum += li;
                }
                return sum;
            };
            double lo = static_cast<double>(k - 1) * dt, hi = static_cast<double>(k) * dt;
            const bool rising = values[k] > 0.0;
            for (int it = 0; it < 60; ++it) {
                const double mid = 0.5 * (lo + hi);
                ((cubic(mid) > 0.0) == rising ? hi : lo) = mid;
            }
            out.push_back(0.5 * (lo + hi));
        }
    return out;
}

} // namespace

TEST_CASE("Conjugate points in time: in a tide δx = Vτ e⊥ and J = Vτ m(τ), with no conjugate point", "[core][conjugate][time]")
{
    const double V = 3.0;
    Scenario sc;
    sc.start = {0.5, -1.0};
    sc.target = {4.0, 2.0};
    sc.airspeed = V;
    // Up to 1.3 V of tide: on some rays the margin m = V + w·e_β, and J with it, changes sign,
    // while the fan never focuses (ρ = Vτ > 0).
    sc.field = makeField("tidal", {{"u0", 0.4}, {"au", 3.5}, {"av", -1.2}, {"period", 2.0}, {"phase", 0.3}}, V);
    sc.depart = 0.7;
    JacobiFanOptions o;
    o.count = 36;
    o.samples = 61;
    o.duration = 1.5;
    o.tolerances = {1e-12, 1e-13, 100000};
    const JacobiFan fan = forwardJacobiFan(sc, o);
    REQUIRE(fan.rays.size() == 36);
    CHECK(fan.clock == sc.depart);
    CHECK_FALSE(fan.stationary);
    int focusTurns = 0;
    for (const JacobiField& r : fan.rays) {
        REQUIRE(r.completed);
        CHECK(r.conjugatePoints.empty());
        const Vec2 e(std::cos(r.heading), std::sin(r.heading)), en(-e.y(), e.x());
        for (std::size_t k = 1; k < r.path.size(); ++k) {
            const double tau = r.path[k].t;
            const double m = V + sc.field->velocity(Vec2::Zero(), sc.depart + tau).dot(e);
            CHECK((r.variation[k] - V * tau * en).norm() <= 1e-9);
            CHECK_THAT(r.focus[k], WithinAbs(V * tau * m, 1e-8));
            focusTurns += (r.focus[k] > 0.0) != (r.focus[k - 1] > 0.0) && k > 1;
        }
    }
    CHECK(focusTurns > 0); // J changed sign without a conjugate point
    CHECK(caustic(fan).branches.empty());
    CHECK(cutLocus(fan).branches.empty()); // circles do not cross themselves
}

TEST_CASE("Conjugate points in time: in a pulsing jet the Jacobi fields and their conjugate points match finite differences", "[core][conjugate][time]")
{
    const double V = 10.0;
    const auto jet = std::make_shared<PulsingJet>(7.0, 0.3, 4.0, 1.0);
    Scenario sc;
    sc.start = {0.0, 0.3};
    sc.target = {3.0, 0.0};
    sc.airspeed = V;
    sc.field = jet;
    sc.depart = 0.4;
    const double duration = 0.8;
    const int n = 400; // the finite differences' samples
    JacobiFanOptions o;
    o.count = 24;
    o.samples = n + 1;
    o.duration = duration;
    o.tolerances = {1e-12, 1e-13, 100000};
    const JacobiFan fan = forwardJacobiFan(sc, o);
    REQUIRE(fan.rays.size() == 24);
    int conjugate = 0;
    for (const JacobiField& r : fan.rays) {
        REQUIRE(r.completed);
        const FiniteDifferences fd = finiteDifferences(*jet, V, sc.start, r.heading, sc.depart, duration, n, 16);
        INFO("β0 " << r.heading);
        for (int k = 1; k <= n; k += 7) {
            const auto i = static_cast<std::size_t>(k);
            const double scale = 1.0 + fd.variation[i].norm();
            CHECK((r.path[i].position() - Vec2(fd.centre[i][0], fd.centre[i][1])).norm() <= 1e-9);
            CHECK((r.variation[i] - fd.variation[i]).norm() <= 1e-6 * scale);
            CHECK_THAT(r.focus[i], WithinAbs(fd.focus[i], 1e-5 * scale * (V + 10.0)));
            // The variation stays normal to the heading in time too (λ·δx = 0, λ ∥ e_β).
            CHECK(std::abs(r.variation[i].dot(Vec2(std::cos(r.path[i].beta), std::sin(r.path[i].beta)))) <= 1e-6 * scale);
        }
        // The conjugate points are where the differences' J changes sign (the margin stays
        // positive here, |w| < V: J and ρ change sign together).
        const std::vector<double> expected = signChanges(fd.focus, duration, n);
        REQUIRE(r.conjugatePoints.size() == expected.size());
        for (std::size_t c = 0; c < expected.size(); ++c) {
            CHECK_THAT(r.conjugatePoints[c].time, WithinAbs(expected[c], 1e-5));
            const auto near = static_cast<std::size_t>(std::lround(expected[c] / duration * n));
            CHECK((r.conjugatePoints[c].position - Vec2(fd.centre[near][0], fd.centre[near][1])).norm() <= 2.0 * (V + 10.0) * duration / n);
            CHECK(r.conjugatePoints[c].order == static_cast<int>(c) + 1);
        }
        conjugate += static_cast<int>(expected.size());
    }
    CHECK(conjugate >= 4); // the test has conjugate points to compare
    // The caustic joins them: every point of it is one of the rays' conjugate points.
    const Caustic cs = caustic(fan);
    REQUIRE_FALSE(cs.branches.empty());
    for (const auto& branch : cs.branches)
        for (const CausticPoint& p : branch) {
            bool found = false;
            for (const JacobiField& r : fan.rays)
                for (const ConjugatePoint& c : r.conjugatePoints)
                    found = found || (r.heading == p.heading && c.time == p.time);
            CHECK(found);
        }
}

TEST_CASE("Conjugate points in time: the family into B from its arrival time, against finite differences", "[core][conjugate][time]")
{
    const double V = 10.0;
    const auto jet = std::make_shared<PulsingJet>(7.0, 0.3, 4.0, 1.0);
    Scenario sc;
    sc.start = {-2.0, 0.0};
    sc.target = {0.0, 0.3};
    sc.airspeed = V;
    sc.field = jet;
    JacobiFanOptions o;
    o.count = 12;
    o.samples = 201;
    o.duration = 0.6;
    o.tolerances = {1e-12, 1e-13, 100000};
    o.arrival = 2.2;
    const JacobiFan fan = backwardJacobiFan(sc, o);
    CHECK(fan.backward);
    CHECK(fan.clock == 2.2);
    for (const JacobiField& r : fan.rays) {
        const FiniteDifferences fd = finiteDifferences(*jet, V, sc.target, r.heading, *o.arrival, o.duration, 200, 32, -1.0);
        for (std::size_t i = 5; i < r.path.size(); i += 13) {
            const double scale = 1.0 + fd.variation[i].norm();
            CHECK((r.path[i].position() - Vec2(fd.centre[i][0], fd.centre[i][1])).norm() <= 1e-9);
            // The variation's tolerance is held looser than the path's (steppers.hpp), as in
            // tests/core/theory/conjugate.test.cpp.
            CHECK((r.variation[i] - fd.variation[i]).norm() <= 1e-5 * scale);
        }
        const std::vector<double> expected = signChanges(fd.rho, o.duration, 200);
        REQUIRE(r.conjugatePoints.size() == expected.size());
        for (std::size_t c = 0; c < expected.size(); ++c)
            CHECK_THAT(r.conjugatePoints[c].time, WithinAbs(expected[c], 1e-5));
    }
    JacobiFanOptions none = o;
    none.arrival.reset();
    CHECK_THROWS_AS(backwardJacobiFan(sc, none), DiagnosticError);
}

TEST_CASE("Conjugate points in time: a stationary wind that claims to change gives the stationary fans, caustic and cut locus", "[core][conjugate][time]")
{
    const double V = 10.0;
    for (const char* name : {"jet", "vortex"}) {
        INFO(name);
        Scenario still;
        still.start = {1.0, 1.0};
        still.target = {0.0, 0.0};
        still.airspeed = V;
        still.field = makeField(name, {}, V);
        Scenario timed = still;
        timed.field = std::make_shared<ClaimsToChange>(still.field);
        timed.depart = -3.5;
        JacobiFanOptions o;
        o.count = 120;
        o.samples = 100;
        o.duration = 0.6;
        o.bounds = Box{-4.0, 4.0, -4.0, 4.0};
        JacobiFanOptions into = o;
        into.arrival = 7.0;
        const JacobiFan pairs[2][2] = {{forwardJacobiFan(still, o), forwardJacobiFan(timed, o)},
                                       {backwardJacobiFan(still, o), backwardJacobiFan(timed, into)}};
        int conjugate = 0;
        for (const auto& pair : pairs) {
            CHECK(pair[0].stationary);
            CHECK_FALSE(pair[1].stationary);
            REQUIRE(pair[0].rays.size() == pair[1].rays.size());
            for (std::size_t i = 0; i < pair[0].rays.size(); ++i) {
                const JacobiField &a = pair[0].rays[i], &b = pair[1].rays[i];
                REQUIRE(a.path.size() == b.path.size());
                for (std::size_t k = 0; k < a.path.size(); ++k) {
                    CHECK((a.path[k].position() - b.path[k].position()).norm() <= 1e-12);
                    CHECK((a.variation[k] - b.variation[k]).norm() <= 1e-12 * (1.0 + a.variation[k].norm()));
                    CHECK(std::abs(a.focus[k] - b.focus[k]) <= 1e-12 * (1.0 + std::abs(a.focus[k])));
                }
                REQUIRE(a.conjugatePoints.size() == b.conjugatePoints.size());
                for (std::size_t c = 0; c < a.conjugatePoints.size(); ++c)
                    CHECK(std::abs(a.conjugatePoints[c].time - b.conjugatePoints[c].time) <= 1e-12);
                conjugate += static_cast<int>(a.conjugatePoints.size());
            }
            const Caustic ca = caustic(pair[0]), cb = caustic(pair[1]);
            REQUIRE(ca.branches.size() == cb.branches.size());
            for (std::size_t j = 0; j < ca.branches.size(); ++j) {
                REQUIRE(ca.branches[j].size() == cb.branches[j].size());
                for (std::size_t k = 0; k < ca.branches[j].size(); ++k)
                    CHECK((ca.branches[j][k].position - cb.branches[j][k].position).norm() <= 1e-12);
            }
            const CutLocus la = cutLocus(pair[0]), lb = cutLocus(pair[1]);
            REQUIRE(la.branches.size() == lb.branches.size());
            for (std::size_t j = 0; j < la.branches.size(); ++j) {
                REQUIRE(la.branches[j].size() == lb.branches[j].size());
                for (std::size_t k = 0; k < la.branches[j].size(); ++k)
                    CHECK((la.branches[j][k].position - lb.branches[j][k].position).norm() <= 1e-12);
            }
        }
        CHECK(conjugate > 0);
    }
}

TEST_CASE("Conjugate points in time: the shooting solver's extremals are classified by their conjugate points and their margin at arrival", "[core][conjugate][time][classify]")
{
    const double V = 10.0;
    Scenario sc;
    sc.airspeed = V;
    struct Case {
        WindFieldPtr field;
        Vec2 a, b;
        double depart;
    };
    const std::vector<Case> cases{
        {std::make_shared<PulsingJet>(7.0, 0.3, 4.0, 1.0), {-1.5, 0.3}, {2.5, 0.4}, 0.2},
        {makeField("moving-vortex", {{"vx", 1.0}, {"vy", 0.0}, {"cx", 0.0}, {"cy", 0.3}}, V), {-1.5, 0.5}, {2.0, 0.5}, 0.0},
        // A tide of up to 1.6 V that at the departure blows against the heading harder than V:
        // the margin is negative at A and positive at B, and only the one at B decides.
        {makeField("tidal", {{"u0", 0.0}, {"au", -16.0}, {"av", 0.0}, {"period", 1.0}, {"phase", 1.2}}, V), {0.0, 0.0}, {3.0, 0.5}, 0.0},
    };
    SolverOptions options;
    options.threads = 1;
    int classified = 0, notLocal = 0, signsDiffer = 0;
    for (const Case& c : cases) {
        sc.field = c.field;
        sc.start = c.a;
        sc.target = c.b;
        sc.depart = c.depart;
        INFO(c.field->name());
        const Solution sol = solveShooting(sc, options);
        REQUIRE(sol);
        for (const Extremal& e : sol.candidates) {
            // Globally optimal only where the front from A certified the fastest (it does in time).
            const bool fastest = e.time <= sol.candidates.front().time * (1.0 + 1e-6);
            if (e.kind == ExtremalClass::GloballyOptimal)
                CHECK((fastest && sol.check.certified));
            else if (&e == &sol.candidates.front())
                CHECK_FALSE(sol.check.certified);
            REQUIRE(e.kind != ExtremalClass::Unclassified);
            const int n = 400;
            const FiniteDifferences fd = finiteDifferences(*c.field, V, c.a, e.headingStart, c.depart, e.time, n, 4);
            const std::vector<double> roots = signChanges(fd.rho, e.time, n);
            if (!roots.empty() && std::abs(roots.front() - e.time) < 1e-3 * e.time)
                continue; // a conjugate point at B itself: too close to call here
            const Vec2 end(fd.centre.back()[0], fd.centre.back()[1]);
            CHECK((end - c.b).norm() <= 1e-6);
            const Vec2 eB(std::cos(fd.centre.back()[2]), std::sin(fd.centre.back()[2]));
            const double margin = V + c.field->velocity(c.b, c.depart + e.time).dot(eB);
            const bool local = margin > 0.0 && roots.empty();
            const Vec2 eA(std::cos(e.headingStart), std::sin(e.headingStart));
            signsDiffer += (V + c.field->velocity(c.a, c.depart).dot(eA) > 0.0) != (margin > 0.0);
            if (e.kind != ExtremalClass::GloballyOptimal)
                CHECK(e.kind == (local ? ExtremalClass::LocallyOptimal : ExtremalClass::NotLocallyOptimal));
            else
                CHECK(local); // the certified optimum is a local one too
            if (!roots.empty()) {
                REQUIRE(std::isfinite(e.conjugateTime));
                CHECK_THAT(e.conjugateTime, WithinAbs(roots.front(), 1e-4 * e.time));
            } else {
                CHECK(std::isnan(e.conjugateTime));
            }
            ++classified;
            notLocal += !local;
        }
    }
    CHECK(classified >= 3);
    CHECK(signsDiffer > 0); // the margin at A would have told otherwise
    WARN("classified " << classified << ", not locally optimal " << notLocal << ", margin's sign changed " << signsDiffer);
}

TEST_CASE("Conjugate points in time: the cut locus of a drifting vortex's fan is reached by its two extremals at its time", "[core][conjugate][time]")
{
    const double V = 10.0;
    Scenario sc;
    sc.start = {1.0, 1.0};
    sc.target = {0.0, 0.0};
    sc.airspeed = V;
    sc.field = makeField("moving-vortex", {}, V);
    sc.depart = 0.3;
    JacobiFanOptions o;
    o.count = 360;
    o.samples = 121;
    o.duration = 0.6;
    o.bounds = Box{-4.0, 5.0, -4.0, 5.0};
    const JacobiFan fan = forwardJacobiFan(sc, o);
    const CutLocus cut = cutLocus(fan);
    REQUIRE_FALSE(cut.branches.empty());
    int checked = 0;
    for (const auto& branch : cut.branches)
        for (std::size_t k = 0; k < branch.size(); k += 5) {
            const CutPoint& p = branch[k];
            INFO("cut point at t = " << p.time << " (" << p.position.x() << ", " << p.position.y() << ")");
            REQUIRE(std::abs(angleDiff(p.headings[0], p.headings[1])) > 2.0 * kTwoPi / o.count); // two distinct extremals
            for (const double h : p.headings) {
                // The extremal of that heading, flown here from A at the departure, is there then.
                const Ray r = flyRay(*sc.field, V, sc.start, h, sc.depart, p.time, 2000);
                CHECK((Vec2(r[0], r[1]) - p.position).norm() <= 2.0 * p.error + 1e-6);
            }
            ++checked;
        }
    CHECK(checked >= 4);
}
