// Jacobi fields and conjugate points (zermelo/conjugate.hpp) against what does not use them:
// finite differences of neighbouring extremals flown by integrateExtremal, the closed forms of
// calm and uniform wind, of the linear shear and of solid-body rotation (derived below and in
// core/src/theory/classify.cpp), the symmetry of conjugacy, and the classification of the solvers'
// extremals over random scenarios.
#include "zermelo/theory/conjugate.hpp"
#include "zermelo/numerics/dynamics.hpp"
#include "zermelo/fields/expression_field.hpp"
#include "zermelo/numerics/integrate.hpp"
#include "zermelo/search/solver.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace zermelo;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

double crossZ(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// ∂x/∂β0 at the samples by central differences of two extremals flown on their own.
std::vector<Vec2> finiteDifferenceVariation(const WindField& field, double V, const Vec2& origin, double beta, double direction,
                                            double duration, int samples)
{
    IntegrationOptions io;
    io.duration = duration;
    io.tolerances.relTol = 1e-13;
    io.tolerances.absTol = 1e-14;
    io.samples = samples;
    const double eps = 1e-6;
    const auto plus = integrateExtremal(field, V, origin, beta + eps, direction, io);
    const auto minus = integrateExtremal(field, V, origin, beta - eps, direction, io);
    std::vector<Vec2> out;
    if (!plus.completed || !minus.completed)
        return out;
    for (int k = 0; k < samples; ++k)
        out.push_back((plus.path[static_cast<std::size_t>(k)].position() - minus.path[static_cast<std::size_t>(k)].position())
                      / (2.0 * eps));
    return out;
}

/// J of the differences: the velocity along the integration at the sample, crossed with them.
double finiteDifferenceFocus(const WindField& field, double V, double direction, const PathSample& p, const Vec2& variation)
{
    return crossZ(direction * groundVelocity(field, V, p.position(), p.beta, kStationaryTime), variation);
}

JacobiOptions options(double duration, int samples, double direction = 1.0)
{
    JacobiOptions o;
    o.duration = duration;
    o.samples = samples;
    o.direction = direction;
    o.tolerances.relTol = 1e-11;
    o.tolerances.absTol = 1e-13;
    return o;
}

Vec2 rotate(const Vec2& p, double angle) { return {std::cos(angle) * p.x() - std::sin(angle) * p.y(), std::sin(angle) * p.x() + std::cos(angle) * p.y()}; }

/// The first change of sign of J along the extremal by finite differences, sampled `samples`
/// times over [0, duration] and interpolated linearly; NaN for none.
double finiteDifferenceConjugateTime(const WindField& field, double V, const Vec2& origin, double beta, double duration, int samples)
{
    IntegrationOptions io;
    io.duration = duration;
    io.tolerances.relTol = 1e-13;
    io.tolerances.absTol = 1e-14;
    io.samples = samples;
    const auto mid = integrateExtremal(field, V, origin, beta, 1.0, io);
    const auto dx = finiteDifferenceVariation(field, V, origin, beta, 1.0, duration, samples);
    if (!mid.completed || dx.empty())
        return kNaN;
    double previous = finiteDifferenceFocus(field, V, 1.0, mid.path[1], dx[1]);
    for (int k = 2; k < samples; ++k) {
        const double J = finiteDifferenceFocus(field, V, 1.0, mid.path[static_cast<std::size_t>(k)], dx[static_cast<std::size_t>(k)]);
        if ((J > 0.0) != (previous > 0.0)) {
            const double t0 = mid.path[static_cast<std::size_t>(k) - 1].t, t1 = mid.path[static_cast<std::size_t>(k)].t;
            return t0 + (t1 - t0) * previous / (previous - J);
        }
        previous = J;
    }
    return kNaN;
}

} // namespace

TEST_CASE("Conjugate: Jacobi fields match finite differences of neighbouring extremals", "[core][conjugate][jacobi]")
{
    struct Case {
        WindFieldPtr field;
        Vec2 origin;
        double beta, duration;
    };
    std::vector<Case> cases;
    for (const char* name : {"calm", "uniform", "linear-shear", "rotation", "vortex", "jet"})
        cases.push_back({makeField(name, {}, 10.0), {1.2, 0.7}, 2.6, 0.4});
    cases.push_back({makeField("vortex", {{"k", 20.0}, {"r0", 1.0}}, 10.0), {1.0, 0.2}, 3.6, 0.8});
    cases.push_back({makeExpressionField("6*sin(2*y) + x*y", "-3*cos(x)"), {0.5, -0.4}, 4.0, 0.3});
    for (const Case& c : cases) {
        for (const double direction : {1.0, -1.0}) {
            INFO(c.field->name() << ", direction " << direction);
            const int samples = 41;
            const JacobiField jf = jacobiField(*c.field, 10.0, c.origin, c.beta, options(c.duration, samples, direction));
            REQUIRE(jf.completed);
            REQUIRE(jf.path.size() == static_cast<std::size_t>(samples));
            const auto fd = finiteDifferenceVariation(*c.field, 10.0, c.origin, c.beta, direction, c.duration, samples);
            REQUIRE(fd.size() == static_cast<std::size_t>(samples));
            for (int k = 0; k < samples; ++k) {
                const auto u = static_cast<std::size_t>(k);
                const double scale = 1.0 + fd[u].norm();
                CHECK((jf.variation[u] - fd[u]).norm() <= 1e-5 * scale);
                const double J = finiteDifferenceFocus(*c.field, 10.0, direction, jf.path[u], fd[u]);
                CHECK_THAT(jf.focus[u], WithinAbs(J, 1e-4 * (1.0 + std::abs(J))));
                // The variation stays normal to the heading: λ·δx is conserved (d/dt (λ·δx) =
                // λ'·δx + λ·δẋ = −λᵀ∇w δx + λ·(V δe_β + ∇w δx) = V λ·δe_β = 0, as δe_β ⊥ e_β ∥ λ),
                // and it is 0 at the origin. So J = 0 only where δx = 0: a cusp of the wavefront.
                CHECK(std::abs(jf.variation[u].dot(headingVector(jf.path[u].beta))) <= 1e-6 * scale);
            }
        }
    }
}

TEST_CASE("Conjugate: calm and uniform wind have none, J = V t (V + w·e_β)", "[core][conjugate][closed-form]")
{
    const double V = 10.0;
    // Straight extremals x = A + (V e + w) t: ∂x/∂β0 = V t e⊥, so J = (V e + w) × V t e⊥ = V t (V + w·e).
    for (const auto& [name, params] : {std::pair<const char*, ParameterMap>{"calm", {}},
                                       std::pair<const char*, ParameterMap>{"uniform", {{"u0", 6.0}, {"v0", -3.0}}},
                                       std::pair<const char*, ParameterMap>{"uniform", {{"u0", -14.0}, {"v0", 5.0}}}}) {
        const WindFieldPtr field = makeField(name, params, V);
        const Vec2 w = field->velocity(Vec2::Zero(), kStationaryTime);
        for (const double beta : {0.0, 1.0, 2.5, 4.0, 5.9}) {
            INFO(name << " w = (" << w.x() << ", " << w.y() << "), beta " << beta);
            const JacobiField jf = jacobiField(*field, V, {0.3, -0.2}, beta, options(3.0, 61));
            REQUIRE(jf.completed);
            CHECK(jf.conjugatePoints.empty());
            const Vec2 e(std::cos(beta), std::sin(beta));
            for (std::size_t k = 0; k < jf.path.size(); ++k) {
                const double t = jf.path[k].t;
                CHECK_THAT(jf.focus[k], WithinAbs(V * t * (V + w.dot(e)), 1e-8 * (1.0 + V * V * t)));
                if (w.norm() == 0.0)
                    CHECK_THAT(jf.focus[k], WithinAbs(V * V * t, 1e-8 * (1.0 + V * V * t)));
            }
        }
    }
}

TEST_CASE("Conjugate: the linear shear against its closed form", "[core][conjugate][closed-form]")
{
    // Derived in core/src/theory/classify.cpp from the closed form (shear_extremal.hpp): with k = V/h and
    // tan β(t) = tan β0 + k t on the branch of β0,
    //   ∂x/∂β0 = h (sin β − sin β0) / cos²β0 · (−tan β, 1),
    //   J = V (sin β − sin β0) (h sec β0 − y0) / cos²β0,
    // which never vanishes for t > 0 and has the sign of h sec β0 − y0 = (V + u(A) cos β0)/(k cos β0).
    const double V = 10.0, h = 1.0, k = V / h;
    const WindFieldPtr field = makeField("linear-shear", {{"h", h}}, V);
    int negative = 0;
    for (const Vec2& origin : {Vec2(1.5, 1.0), Vec2(-0.5, 0.0), Vec2(0.3, -2.5), Vec2(2.0, 3.0)}) {
        for (const double beta0 : {0.2, 1.3, -1.1, 2.0, 3.5, 4.5}) {
            INFO("origin (" << origin.x() << ", " << origin.y() << "), beta0 " << beta0);
            const JacobiField jf = jacobiField(*field, V, origin, beta0, options(0.6, 31));
            REQUIRE(jf.completed);
            CHECK(jf.conjugatePoints.empty());
            const double c0 = std::cos(beta0), s0 = std::sin(beta0), sigma = c0 > 0.0 ? 1.0 : -1.0;
            const double constant = h / c0 - origin.y();
            for (std::size_t i = 1; i < jf.path.size(); ++i) {
                const double t = jf.path[i].t;
                const double tb = s0 / c0 + k * t;
                const double beta = std::atan(tb) + (sigma < 0.0 ? kPi : 0.0);
                const double sb = std::sin(beta);
                const Vec2 expected = h * (sb - s0) / (c0 * c0) * Vec2(-std::tan(beta), 1.0);
                CHECK((jf.variation[i] - expected).norm() <= 1e-7 * (1.0 + expected.norm()));
                const double J = V * (sb - s0) * constant / (c0 * c0);
                CHECK_THAT(jf.focus[i], WithinAbs(J, 1e-7 * (1.0 + std::abs(J))));
                CHECK((jf.focus[i] > 0.0) == (constant * c0 > 0.0));
            }
            negative += constant * c0 < 0.0;
        }
    }
    CHECK(negative > 0); // the table has extremals that violate the minimum principle too
}

TEST_CASE("Conjugate: solid-body rotation against the co-rotating frame", "[core][conjugate][closed-form]")
{
    // In the frame turning at ω about c the air is still: X(t) = X0 + V t e_β0 with X = R(−ωt)(x − c),
    // and the frames agree at t = 0, so x(t) = c + R(ωt) X(t). Hence
    //   ∂x/∂β0 = R(ωt) V t e⊥,      ẋ = R(ωt) (ω ẑ × X + V e),
    // and, R preserving cross products and (ẑ × X)·e = X × e = X0 × e (X − X0 ∥ e),
    //   J = (ω ẑ × X + V e) × V t e⊥ = V t (V + ω X0 × e) = V t (V + w(A)·e_β0).
    // The fan never focuses in the co-rotating frame, so in the ground frame J is linear in t and
    // keeps the sign of the margin at A: solid-body rotation has no conjugate points.
    const double V = 10.0;
    for (const double omega : {3.0, -5.0, 12.0}) {
        const Vec2 c(0.4, -0.3);
        const WindFieldPtr field = makeField("rotation", {{"omega", omega}, {"cx", c.x()}, {"cy", c.y()}}, V);
        for (const double beta0 : {0.4, 2.2, 3.9, 5.5}) {
            const Vec2 origin(1.1, 0.8);
            INFO("omega " << omega << ", beta0 " << beta0);
            const JacobiField jf = jacobiField(*field, V, origin, beta0, options(1.5, 61));
            REQUIRE(jf.completed);
            CHECK(jf.conjugatePoints.empty());
            const Vec2 e(std::cos(beta0), std::sin(beta0)), ePerp(-std::sin(beta0), std::cos(beta0));
            const double margin = V + field->velocity(origin, kStationaryTime).dot(e);
            for (std::size_t i = 0; i < jf.path.size(); ++i) {
                const double t = jf.path[i].t;
                const Vec2 expected = rotate(V * t * ePerp, omega * t);
                CHECK((jf.variation[i] - expected).norm() <= 1e-7 * (1.0 + expected.norm()));
                CHECK_THAT(jf.focus[i], WithinAbs(V * t * margin, 1e-7 * (1.0 + V * V * t)));
            }
        }
    }
}

TEST_CASE("Conjugate: conjugate times of the vortex and the jet against finite differences", "[core][conjugate][fd]")
{
    struct Case {
        const char* name;
        ParameterMap params;
        Vec2 start;
    };
    const std::vector<Case> cases{{"vortex", {}, {1.5, 1.0}}, {"vortex", {}, {2.0, 0.3}}, {"jet", {}, {1.5, 1.0}},
                                  {"vortex", {{"k", -25.0}, {"r0", 0.8}, {"cx", 0.3}}, {-1.2, 0.9}}};
    int withConjugate = 0;
    for (const Case& c : cases) {
        Scenario s;
        s.airspeed = 10.0;
        s.start = c.start;
        s.field = makeField(c.name, c.params, s.airspeed);
        const Solution sol = solve(s);
        REQUIRE(sol);
        for (const Extremal& e : sol.candidates) {
            INFO(c.name << " from (" << c.start.x() << ", " << c.start.y() << "): T = " << e.time << ", beta_A = " << e.headingStart);
            const int samples = 4001;
            const double fdTime = finiteDifferenceConjugateTime(*s.field, s.airspeed, s.start, e.headingStart, e.time, samples);
            // Sampled every T/4000: the two agree to a sample spacing (and the interpolation within it).
            const double tol = 2.0 * e.time / (samples - 1);
            if (std::isfinite(e.conjugateTime)) {
                ++withConjugate;
                CHECK_THAT(fdTime, WithinAbs(e.conjugateTime, tol));
                CHECK(e.kind == ExtremalClass::NotLocallyOptimal);
            } else if (std::isfinite(fdTime)) {
                CHECK(fdTime > e.time - tol); // none before B but within a sample of it
            }
        }
    }
    CHECK(withConjugate >= 4);
}

TEST_CASE("Conjugate: conjugacy is symmetric", "[core][conjugate][symmetry]")
{
    // If x(t_c) is conjugate to A along an extremal, A is conjugate to x(t_c) along the same
    // extremal flown back: the backward Jacobi field from x(t_c) (over the heading there) vanishes
    // after a time-to-go t_c.
    const double V = 10.0;
    for (const auto& [name, origin, beta] : {std::tuple{"vortex", Vec2(1.5, 1.0), 4.6258}, std::tuple{"jet", Vec2(1.5, 1.0), 2.4865},
                                             std::tuple{"vortex", Vec2(2.0, 0.3), 4.8064}}) {
        const WindFieldPtr field = makeField(name, {}, V);
        const JacobiField forward = jacobiField(*field, V, origin, beta, options(1.5, 101));
        REQUIRE_FALSE(forward.failed);
        REQUIRE_FALSE(forward.conjugatePoints.empty());
        const ConjugatePoint& p = forward.conjugatePoints.front();
        INFO(name << ": conjugate at t = " << p.time);
        CHECK(p.order == 1);
        const JacobiField back = jacobiField(*field, V, p.position, p.heading, options(1.2 * p.time, 101, -1.0));
        REQUIRE(back.completed);
        REQUIRE_FALSE(back.conjugatePoints.empty());
        CHECK_THAT(back.conjugatePoints.front().time, WithinRel(p.time, 1e-5));
        CHECK((back.conjugatePoints.front().position - origin).norm() <= 1e-5);
    }
}

TEST_CASE("Conjugate: fans from A and into B", "[core][conjugate][fan]")
{
    Scenario s;
    s.airspeed = 10.0;
    s.start = {1.5, 1.0};
    s.field = makeField("vortex", {}, s.airspeed);
    JacobiFanOptions o;
    o.count = 72;
    o.samples = 50;
    o.duration = 0.6;
    o.bounds = Box{-4.0, 4.0, -4.0, 4.0};
    for (const bool backward : {false, true}) {
        const JacobiFan fan = backward ? backwardJacobiFan(s, o) : forwardJacobiFan(s, o);
        REQUIRE(fan.complete);
        REQUIRE(fan.rays.size() == 72);
        CHECK(fan.backward == backward);
        int focused = 0;
        for (std::size_t i = 0; i < fan.rays.size(); ++i) {
            const JacobiField& r = fan.rays[i];
            CHECK_THAT(r.heading, WithinAbs(kTwoPi * static_cast<double>(i) / 72.0, 1e-15));
            CHECK((r.path.front().position() - (backward ? s.target : s.start)).norm() == 0.0);
            CHECK(r.variation.size() == r.path.size());
            // The single ray from the same origin, integrated on its own, is the same ray.
            JacobiOptions jo;
            jo.duration = o.duration;
            jo.samples = o.samples;
            jo.bounds = o.bounds;
            jo.tolerances.relTol = o.tolerances.relTol;
            jo.tolerances.absTol = o.tolerances.absTol;
            jo.direction = backward ? -1.0 : 1.0;
            const JacobiField alone = jacobiField(*s.field, s.airspeed, fan.origin, r.heading, jo);
            CHECK(alone.conjugatePoints.size() == r.conjugatePoints.size());
            focused += !r.conjugatePoints.empty();
            for (std::size_t k = 1; k < r.conjugatePoints.size(); ++k)
                CHECK(r.conjugatePoints[k].time > r.conjugatePoints[k - 1].time);
        }
        CHECK(focused > 0);
    }
    CHECK_THROWS_AS(forwardJacobiFan(s, [] { JacobiFanOptions b; b.count = 2; return b; }()), std::invalid_argument);
    CHECK_THROWS_AS(jacobiField(*s.field, 10.0, s.start, 0.0, options(-1.0, 10)), std::invalid_argument);
}

namespace {

/// Random scenarios as in tests/core/global_check.test.cpp (jets with U up to 2V, vortices of
/// both signs, rotations both ways, starts 0.2 to 5 km from B, B not always at the origin), drawn
/// from their own seed.
std::vector<std::pair<std::string, Scenario>> randomScenarios(int count, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    std::vector<std::pair<std::string, Scenario>> out;
    for (int i = 0; i < count; ++i) {
        Scenario s;
        s.airspeed = uniform(5.0, 15.0);
        const double V = s.airspeed;
        char label[200];
        if (i % 4 < 2) {
            const double U = uniform(0.1, 2.0) * V * (uniform(0, 1) < 0.5 ? -1.0 : 1.0), L = uniform(0.5, 3.0);
            s.field = makeField("jet", {{"U", U}, {"L", L}}, V);
            std::snprintf(label, sizeof label, "jet U=%.4g L=%.4g", U, L);
        } else if (i % 4 == 2) {
            const double k = uniform(-30.0, 30.0), r0 = uniform(0.4, 2.0), cx = uniform(-1.5, 1.5), cy = uniform(-1.5, 1.5);
            s.field = makeField("vortex", {{"k", k}, {"r0", r0}, {"cx", cx}, {"cy", cy}}, V);
            std::snprintf(label, sizeof label, "vortex k=%.4g r0=%.4g c=(%.3g,%.3g)", k, r0, cx, cy);
        } else {
            const double omega = uniform(-6.0, 6.0), cx = uniform(-1.0, 1.0), cy = uniform(-1.0, 1.0);
            s.field = makeField("rotation", {{"omega", omega}, {"cx", cx}, {"cy", cy}}, V);
            std::snprintf(label, sizeof label, "rotation omega=%.4g c=(%.3g,%.3g)", omega, cx, cy);
        }
        const double r = std::exp(uniform(std::log(0.2), std::log(5.0))), phi = uniform(0.0, kTwoPi);
        s.target = uniform(0, 1) < 0.3 ? Vec2(uniform(-1.0, 1.0), uniform(-1.0, 1.0)) : Vec2(0.0, 0.0);
        s.start = s.target + r * Vec2(std::cos(phi), std::sin(phi));
        char where[120];
        std::snprintf(where, sizeof where, ", V=%.4g, A=(%.4f,%.4f), B=(%.4f,%.4f)", V, s.start.x(), s.start.y(), s.target.x(),
                      s.target.y());
        out.emplace_back(std::string(label) + where, std::move(s));
    }
    return out;
}

} // namespace

TEST_CASE("Classification: the optimum never has a conjugate point before B", "[core][conjugate][classification]")
{
    int extremals = 0, notLocal = 0, checkedByDifferences = 0, solved = 0;
    for (const auto& [label, s] : randomScenarios(48, 977)) {
        INFO(label);
        const Solution sol = solve(s);
        if (!sol)
            continue;
        ++solved;
        const Extremal& best = *sol.best();
        CHECK_FALSE(std::isfinite(best.conjugateTime));
        CHECK(startMargin(s, best) > 0.0);
        CHECK(best.kind == (sol.check.certified ? ExtremalClass::GloballyOptimal : ExtremalClass::LocallyOptimal));
        const bool rotation = s.field->name() == "rotation";
        for (const Extremal& e : sol.candidates) {
            ++extremals;
            INFO("T = " << e.time << ", beta_A = " << e.headingStart << ", conjugate " << e.conjugateTime << ", "
                        << extremalClassName(e.kind));
            CHECK(e.kind != ExtremalClass::Unclassified);
            if (std::isfinite(e.conjugateTime)) {
                CHECK(e.conjugateTime > 0.0);
                CHECK(e.conjugateTime < e.time);
                CHECK(e.kind == ExtremalClass::NotLocallyOptimal);
            }
            if (rotation) // J = V t (V + w(A)·e_β): never zero (derived above)
                CHECK_FALSE(std::isfinite(e.conjugateTime));
            if (e.kind == ExtremalClass::GloballyOptimal)
                CHECK(e.time <= sol.travelTime * (1.0 + 1e-9));
            notLocal += e.kind == ExtremalClass::NotLocallyOptimal;
            // The first few conjugate times against finite differences of neighbouring extremals.
            if (std::isfinite(e.conjugateTime) && checkedByDifferences < 8 && e.time < 2.0) {
                ++checkedByDifferences;
                const int samples = 2001;
                const double fd = finiteDifferenceConjugateTime(*s.field, s.airspeed, s.start, e.headingStart, e.time, samples);
                CHECK_THAT(fd, WithinAbs(e.conjugateTime, 2.0 * e.time / (samples - 1)));
            }
        }
    }
    CHECK(solved >= 40);
    CHECK(notLocal > 0);
    WARN("classification: " << solved << " scenarios solved, " << extremals << " extremals, " << notLocal
                            << " not locally optimal, " << checkedByDifferences << " conjugate times checked by differences");
}

TEST_CASE("Classification: the closed forms", "[core][conjugate][classification]")
{
    const double V = 10.0;
    SECTION("uniform wind faster than V: the slower extremal maximises the Hamiltonian")
    {
        // With u = 1/T, |D − w T| = V T is |D|² u² − 2 (D·w) u + |w|² − V² = 0, and at a root
        // V² − |w|² + (D·w) u = |D|² u (u − u_other)/2: the margin V + w·e is positive on the
        // faster flight (larger u) and negative on the slower one.
        Scenario s;
        s.airspeed = V;
        s.start = {-1.0, 0.3};
        s.field = makeField("uniform", {{"u0", 14.0}, {"v0", 0.0}}, V);
        const Solution sol = solve(s);
        REQUIRE(sol);
        REQUIRE(sol.candidates.size() == 2);
        CHECK(sol.candidates[0].kind == ExtremalClass::GloballyOptimal);
        CHECK(sol.candidates[1].kind == ExtremalClass::NotLocallyOptimal);
        CHECK(startMargin(s, sol.candidates[1]) < 0.0);
        for (const Extremal& e : sol.candidates)
            CHECK_FALSE(std::isfinite(e.conjugateTime));
    }
    SECTION("linear shear: never a conjugate point, classified by the margin")
    {
        // B on y = 0: one extremal from each of these starts, the fastest on its branch.
        int kinds[4] = {0, 0, 0, 0};
        for (const Vec2& start : {Vec2(1.5, 1.0), Vec2(-3.0, 2.5), Vec2(4.0, -3.0), Vec2(0.5, 0.125), Vec2(-6.0, -1.5)}) {
            Scenario s;
            s.airspeed = V;
            s.start = start;
            s.field = makeField("linear-shear", {{"h", 1.0}}, V);
            const Solution sol = solve(s);
            REQUIRE(sol);
            for (const Extremal& e : sol.candidates) {
                INFO("A = (" << start.x() << ", " << start.y() << "), T = " << e.time);
                CHECK_FALSE(std::isfinite(e.conjugateTime));
                // The same extremal integrated with its Jacobi field: no change of sign either.
                CHECK(jacobiField(s, e).conjugatePoints.empty());
                const bool local = startMargin(s, e) > 0.0;
                CHECK(local == (e.kind != ExtremalClass::NotLocallyOptimal));
                if (&e == sol.best())
                    CHECK(e.kind == ExtremalClass::GloballyOptimal);
                else
                    CHECK(e.kind == (local ? ExtremalClass::LocallyOptimal : ExtremalClass::NotLocallyOptimal));
                ++kinds[static_cast<int>(e.kind)];
            }
        }
        WARN("linear shear: " << kinds[1] << " globally, " << kinds[2] << " locally, " << kinds[3] << " not locally optimal");
    }
}
