// The rounds of the front search (core/src/search/front_search.hpp, .cpp): the headings at rest
// against a brute-force sign scan; whole searches against closed forms, and a search cut short by
// its budget against a complete one; in a wind that changes with time, the work past the optimum capped.
#include "search/front_search.hpp"

#include "numerics/task_pool.hpp"

#include "zermelo/search/solver.hpp"
#include "zermelo/fields/wind_field.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace zermelo;
using namespace zermelo::detail;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

/// The benchmark's jet (U = 8, L = 1) from A = (1.5, 1) to B = 0: three extremals.
Scenario jetScenario()
{
    Scenario sc;
    sc.field = makeField("jet", {{"U", 8.0}, {"L", 1.0}}, 10.0);
    sc.airspeed = 10.0;
    sc.start = {1.5, 1.0};
    sc.target = {0.0, 0.0};
    return sc;
}

/// A search of the whole circle over the solver's automatic horizon, without paths.
FrontRequest wholeRequest(const Scenario& sc)
{
    FrontRequest r;
    r.horizon = automaticMaxTime(sc);
    r.initialRays = 64;
    r.pathSamples = 0;
    return r;
}

} // namespace

TEST_CASE("Front search: the headings at rest of Zermelo's equation", "[core][front][rest]")
{
    const auto rate = [](const Mat2& j, double b) {
        const double s = std::sin(b), c = std::cos(b);
        return j(1, 0) * s * s + (j(0, 0) - j(1, 1)) * s * c - j(0, 1) * c * c;
    };
    SECTION("a wind u(y), v = 0: exactly ±π/2")
    {
        Mat2 j;
        j << 0.0, 7.5, 0.0, 0.0;
        const auto h = headingsAtRest(j);
        REQUIRE(h.size() == 2);
        CHECK(h[0] == 0.5 * kPi);
        CHECK(h[1] == 1.5 * kPi);
    }
    SECTION("no gradient: every heading is at rest, none is singled out")
    {
        CHECK(headingsAtRest(Mat2::Zero()).empty());
    }
    SECTION("random Jacobians: the roots of the rate, as many as its sign changes")
    {
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(-10.0, 10.0);
        for (int trial = 0; trial < 300; ++trial) {
            Mat2 j;
            j << u(rng), u(rng), u(rng), u(rng);
            const auto h = headingsAtRest(j);
            const double scale = j.cwiseAbs().sum();
            for (const double b : h) {
                CHECK(b >= 0.0);
                CHECK(b < kTwoPi);
                CHECK(std::abs(rate(j, b)) <= 1e-12 * scale);
            }
            int changes = 0;
            const int n = 20000;
            for (int k = 0; k < n; ++k)
                changes += (rate(j, kTwoPi * k / n) > 0.0) != (rate(j, kTwoPi * (k + 1) / n) > 0.0);
            CHECK(static_cast<int>(h.size()) == changes);
        }
    }
}

TEST_CASE("Front search: a uniform wind faster than V, its extremals found and the horizon certified", "[core][front][rounds]")
{
    // Through a wind faster than the airship B is reached by two straight flights, the roots T of
    // |B − A − w T| = V T, with V e_β = (B − A)/T − w. A time-optimal extremal has the margin
    // V + w·e_β > 0; the other one maximises the Hamiltonian and is rejected. With the horizon past
    // both, the whole horizon is certified.
    const double V = 10.0;
    const Vec2 w(-15.0, -4.0);
    Scenario sc;
    sc.field = makeField("uniform", {{"u0", w.x()}, {"v0", w.y()}}, V);
    sc.airspeed = V;
    sc.start = {1.0, 0.5};
    sc.target = {0.0, 0.0};
    const Vec2 d = sc.target - sc.start;
    const double qa = w.squaredNorm() - V * V, qb = -2.0 * d.dot(w), qc = d.squaredNorm();
    const double disc = std::sqrt(qb * qb - 4.0 * qa * qc);
    const double t1 = (-qb - disc) / (2.0 * qa), t2 = (-qb + disc) / (2.0 * qa);
    REQUIRE(0.0 < t1);
    REQUIRE(t1 < t2);
    std::vector<double> optimal;
    int maximising = 0;
    for (const double T : {t1, t2}) {
        const Vec2 air = d / T - w; // V e_β
        if (V + w.dot(air) / V > 0.0)
            optimal.push_back(T);
        else
            ++maximising;
    }
    REQUIRE(optimal.size() == 1); // this wind has one of each
    for (const bool backward : {false, true}) {
        INFO("backward " << backward);
        FrontRequest r;
        r.backward = backward;
        r.horizon = 1.5 * t2;
        r.initialRays = 64;
        const FrontResult f = searchFront(sc, r, TaskPool::ofThisThread());
        CHECK(!f.cut);
        CHECK(f.failedRays == 0);
        CHECK(f.certifiedUpTo == r.horizon);
        CHECK(f.rays >= 64);
        CHECK(f.rejectedMargin == maximising);
        REQUIRE(f.found.size() == optimal.size());
        for (std::size_t i = 0; i < optimal.size(); ++i) {
            const Extremal& e = f.found[i];
            CHECK_THAT(e.time, WithinRel(optimal[i], 1e-9));
            // A straight flight: the heading of V e_β = d/T − w, the same at both ends, and the
            // path from A (also for the backward search) to B.
            const Vec2 air = d / e.time - w;
            CHECK_THAT(std::remainder(e.headingStart - std::atan2(air.y(), air.x()), kTwoPi), WithinAbs(0.0, 1e-8));
            CHECK_THAT(std::remainder(e.headingEnd - e.headingStart, kTwoPi), WithinAbs(0.0, 1e-8));
            REQUIRE(e.path.size() == 400);
            CHECK((e.path.front().position() - sc.start).norm() <= 1e-12);
            CHECK((e.path.back().position() - sc.target).norm() <= 1e-6);
        }
    }
}

TEST_CASE("Front search: cut short by its ray budget, it misses nothing before certifiedUpTo", "[core][front][rounds]")
{
    // The certificate's meaning, checked against the complete search: every extremal the complete
    // search finds before the cut search's certifiedUpTo is among the cut search's.
    const Scenario sc = jetScenario();
    const FrontRequest r = wholeRequest(sc);
    const FrontResult full = searchFront(sc, r, TaskPool::ofThisThread());
    REQUIRE(!full.cut);
    REQUIRE(full.certifiedUpTo == r.horizon);
    REQUIRE(full.found.size() >= 3);
    int compared = 0;
    for (const int budget : {70, 90, 110}) {
        INFO("rays " << budget);
        FrontRequest cutReq = r;
        cutReq.tuning.budget.rays = budget;
        const FrontResult cut = searchFront(sc, cutReq, TaskPool::ofThisThread());
        CHECK(cut.cut);
        CHECK(cut.rays <= budget);
        CHECK(cut.certifiedUpTo < r.horizon);
        for (const Extremal& e : full.found) {
            if (!(e.time < cut.certifiedUpTo))
                continue;
            ++compared;
            const bool present = std::any_of(cut.found.begin(), cut.found.end(), [&](const Extremal& c) {
                return std::abs(c.time - e.time) < 1e-9 && std::abs(std::remainder(c.headingStart - e.headingStart, kTwoPi)) < 1e-7;
            });
            CHECK(present);
        }
    }
    CHECK(compared > 0);
}

TEST_CASE("Front search: a window of headings finds the extremals that start in it", "[core][front][rounds]")
{
    const Scenario sc = jetScenario();
    const FrontRequest r = wholeRequest(sc);
    const FrontResult full = searchFront(sc, r, TaskPool::ofThisThread());
    REQUIRE(!full.found.empty());
    const Extremal& target = full.found.front();
    FrontRequest windowed = r;
    windowed.windowCentre = target.headingStart + 0.1;
    windowed.windowWidth = 0.5;
    const FrontResult part = searchFront(sc, windowed, TaskPool::ofThisThread());
    REQUIRE(!part.found.empty());
    for (const Extremal& e : part.found)
        CHECK(std::abs(std::remainder(e.headingStart - windowed.windowCentre, kTwoPi)) <= 0.25 + 1e-9);
    CHECK(std::any_of(part.found.begin(), part.found.end(), [&](const Extremal& e) {
        return std::abs(e.time - target.time) < 1e-9;
    }));
    CHECK(part.rays < full.rays);
}

TEST_CASE("Front search: in a wind that changes with time the work past the optimum is capped, the optimum unchanged",
          "[core][front][rounds][time]")
{
    // The double gyre of the solver's benchmark, whose fan folds more and more with the time flown.
    // With FrontTuning::stepsAfterOptimumInTime at its default and at twelve times that, the same
    // optimum, certified by both; the capped search within a few times the cap in all (the optimum
    // is resolved after about 1,600 steps, and a round taken is finished), the longer one more than
    // twice its work; and every extremal the longer search finds before the capped one's
    // certifiedUpTo among the capped one's (the certificate's meaning).
    Scenario sc;
    sc.field = makeField("double-gyre", {{"A", 1.0}, {"eps", 0.25}, {"omega", 0.2 * kPi}, {"L", 1.0}}, 5.0);
    sc.airspeed = 5.0;
    sc.start = {0.3, 0.4};
    sc.target = {1.7, 0.6};
    sc.depart = 1.0;
    FrontRequest r = wholeRequest(sc);
    const FrontResult capped = searchFront(sc, r, TaskPool::ofThisThread());
    r.tuning.stepsAfterOptimumInTime *= 12;
    const FrontResult longer = searchFront(sc, r, TaskPool::ofThisThread());
    const auto fastest = [](const FrontResult& f) {
        return *std::min_element(f.found.begin(), f.found.end(), [](const Extremal& a, const Extremal& b) { return a.time < b.time; });
    };
    REQUIRE(!capped.found.empty());
    REQUIRE(!longer.found.empty());
    const Extremal a = fastest(capped), b = fastest(longer);
    CHECK_THAT(a.time, WithinRel(b.time, 1e-10));
    CHECK(std::abs(std::remainder(a.headingStart - b.headingStart, kTwoPi)) < 1e-8);
    CHECK(capped.certifiedUpTo >= a.time);
    CHECK(longer.certifiedUpTo >= capped.certifiedUpTo);
    CHECK(longer.steps > 2 * capped.steps);
    CHECK(capped.steps <= 4 * FrontTuning{}.stepsAfterOptimumInTime);
    int compared = 0;
    for (const Extremal& e : longer.found) {
        if (!(e.time < capped.certifiedUpTo))
            continue;
        ++compared;
        const bool present = std::any_of(capped.found.begin(), capped.found.end(), [&](const Extremal& c) {
            return std::abs(c.time - e.time) < 1e-9 && std::abs(std::remainder(c.headingStart - e.headingStart, kTwoPi)) < 1e-7;
        });
        CHECK(present);
    }
    CHECK(compared >= 1);
}
