// The shooting solver in a wind that changes with time
// (core/MATH.md § Winds that change with time): against the closed form of a wind uniform in
// space, against the stationary solver for a stationary wind that only claims to change, certified
// by the front from A where it is resolved up to the optimum's time; and the stationary-only
// computations refuse such a wind.
#include "zermelo/search/solver.hpp"
#include "zermelo/fields/time_fields.hpp"
#include "zermelo/flights/families.hpp"
#include "zermelo/theory/conjugate.hpp"
#include "zermelo/value/grid_solver.hpp"
#include "zermelo/value/time_to_go_map.hpp"

#include "flights/time_test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using namespace zermelo;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

using test::ClaimsToChange; // a stationary wind that says it changes: the time-varying road

/// Certified exactly where the front from A at the departure proves it (resolved up to the
/// optimum's time, as in a stationary wind); otherwise not, with the lower bound it proves and the
/// note that says why.
void checkClaims(const Solution& s)
{
    CHECK(s.method == SolveMethod::Shooting);
    CHECK(s.check.timeVarying);
    if (s.check.certified) {
        CHECK(s.check.method == CheckMethod::Front);
        CHECK(s.check.certifiedUpTo >= s.travelTime);
        CHECK(s.check.lowerBound == s.travelTime);
        CHECK(s.check.note().code == DiagnosticCode::None);
    } else {
        CHECK(s.check.method != CheckMethod::Front);
        CHECK(!(s.check.certifiedUpTo >= s.travelTime));
        CHECK(s.check.note().code == DiagnosticCode::NotCertifiedTimeVarying);
        CHECK(describe(s.check.note()).find("the optimality of this path is not certified") != std::string::npos);
    }
}

} // namespace

TEST_CASE("Time shooting: in a tide the shooting solver finds the closed form's flight", "[core][shooting][time][tidal]")
{
    const double V = 3.0;
    Scenario sc;
    sc.start = {0.0, 0.0};
    sc.airspeed = V;
    sc.field = makeField("tidal", {{"u0", 0.5}, {"au", 2.5}, {"av", -1.0}, {"period", 2.0}, {"phase", 0.3}}, V);
    SolverOptions options;
    options.threads = 1;
    for (const Vec2& b : {Vec2(4.0, 2.0), Vec2(-3.0, 1.0)})
        for (const double t0 : {0.0, 0.8, -3.1}) {
            sc.target = b;
            sc.depart = t0;
            INFO("B = (" << b.x() << ", " << b.y() << "), depart " << t0);
            const Solution closed = solveUniformInSpace(sc, options);
            REQUIRE(closed);
            const Solution shot = solveShooting(sc, options);
            REQUIRE(shot);
            checkClaims(shot);
            CHECK(shot.check.certified); // the front's proof holds in time, as the closed form confirms
            CHECK_THAT(shot.travelTime, WithinRel(closed.travelTime, 1e-8));
            CHECK_THAT(std::remainder(shot.headingAtStart - closed.headingAtStart, kTwoPi), WithinAbs(0.0, 1e-7));
            // The heading stays constant along the shot path (no gradient: dβ/dt = 0).
            CHECK_THAT(std::remainder(shot.headingAtTarget - shot.headingAtStart, kTwoPi), WithinAbs(0.0, 1e-9));
            CHECK((shot.best()->path.back().position() - b).norm() <= 1e-8);
        }
}

TEST_CASE("Time shooting: a stationary wind taken as changing gives the stationary solver's answers", "[core][shooting][time]")
{
    const double V = 10.0;
    SolverOptions options;
    options.threads = 1;
    struct Case {
        const char* name;
        Vec2 a, b;
    };
    for (const Case& c : {Case{"jet", {1.0, 1.0}, {0.0, 0.0}}, Case{"vortex", {-1.0, 0.3}, {1.5, 0.8}},
                          Case{"linear-shear", {2.0, 0.5}, {0.0, 0.3}}}) {
        INFO(c.name);
        Scenario sc;
        sc.start = c.a;
        sc.target = c.b;
        sc.airspeed = V;
        sc.field = makeField(c.name, {}, V);
        const Solution still = solveShooting(sc, options);
        REQUIRE(still);
        sc.field = std::make_shared<ClaimsToChange>(sc.field);
        sc.depart = 5.5; // any departure: the wind is the same at every time
        const Solution timed = solveShooting(sc, options);
        REQUIRE(timed);
        checkClaims(timed);
        // The same forward front: certified as the stationary solver's fan from A is.
        CHECK(timed.check.certified == still.check.certified);
        CHECK_THAT(timed.travelTime, WithinRel(still.travelTime, 1e-9));
        // Every extremal the forward fan finds is one of the stationary solver's, the fastest
        // included (the headings of the two are compared there: from (1, 1) the jet has two
        // optimal extremals of the same time, and either may come first).
        for (const Extremal& e : timed.candidates) {
            bool known = false;
            for (const Extremal& f : still.candidates)
                known = known || (std::abs(e.time - f.time) <= 1e-7 * f.time
                                  && std::abs(std::remainder(e.headingStart - f.headingStart, kTwoPi)) < 1e-5);
            CHECK(known);
        }
    }
}

TEST_CASE("Time shooting: a drifting vortex changes the answer with the departure time", "[core][shooting][time]")
{
    const double V = 10.0;
    Scenario sc;
    sc.start = {-1.5, 0.5};
    sc.target = {2.0, 0.5};
    sc.airspeed = V;
    sc.field = makeField("moving-vortex", {{"vx", 1.0}, {"vy", 0.0}, {"cx", 0.0}, {"cy", 0.3}}, V);
    SolverOptions options;
    options.threads = 1;
    sc.depart = 0.0;
    const Solution early = solveShooting(sc, options);
    sc.depart = 3.0; // the vortex has drifted 3 km to the east, out of the way
    const Solution late = solveShooting(sc, options);
    REQUIRE(early);
    REQUIRE(late);
    checkClaims(early);
    checkClaims(late);
    CHECK(std::abs(early.travelTime - late.travelTime) > 1e-3);
    // Each answer is a flight through B: its path, integrated with the clock, ends there.
    for (const Solution* s : {&early, &late})
        CHECK((s->best()->path.back().position() - sc.target).norm() <= 1e-8);
}

TEST_CASE("Time shooting: the stationary-only computations refuse a wind that changes with time", "[core][time][refuse]")
{
    const double V = 10.0;
    Scenario sc;
    sc.start = {1.0, 1.0};
    sc.target = {0.0, 0.0};
    sc.airspeed = V;
    sc.field = makeField("double-gyre", {}, V);
    // The fans from A depart at the scenario's departure and are computed in time; the family
    // into B needs its arrival time (tests/core/flights/time_families.test.cpp).
    FamilyOptions fo;
    fo.count = 8;
    fo.samples = 5;
    CHECK_NOTHROW(forwardFan(sc, fo));
    JacobiFanOptions jo;
    jo.count = 8;
    jo.samples = 5;
    CHECK_NOTHROW(forwardJacobiFan(sc, jo));
    try {
        backwardFamily(sc, fo);
        FAIL("the family into B was drawn without an arrival time");
    } catch (const DiagnosticError& e) {
        CHECK(e.diagnostic().code == DiagnosticCode::FamilyArrival);
    }
    CHECK(test::refusedAsNotStationary([&] { gridTimeToGoMap(sc, {{-1.0, 2.0, -1.0, 2.0}, 16, 16}); })); // the time to go to B
    GridSpec grid;
    grid.box = {-1.0, 2.0, -1.0, 2.0};
    grid.nx = grid.ny = 16;
    CHECK(test::refusedAsNotStationary([&] { timeToGoMap(sc, grid); }));
    // validateScenario takes the departure time; validateStationaryScenario names the wind.
    CHECK_FALSE(validateScenario(sc));
    REQUIRE(validateStationaryScenario(sc));
    CHECK(validateStationaryScenario(sc)->code == DiagnosticCode::WindNotStationary);
    sc.depart = kNaN;
    REQUIRE(validateScenario(sc));
    CHECK(validateScenario(sc)->code == DiagnosticCode::DepartNotFinite);
    sc.depart = 2.0 * kMaxDepart;
    REQUIRE(validateScenario(sc));
    CHECK(validateScenario(sc)->code == DiagnosticCode::DepartTooLarge);
}
