// Diagnostics as data: every code has a stable name and English words, the arguments are written
// alike everywhere, and what the core returns carries the code its message was made from.
#include "zermelo/flights/baselines.hpp"
#include "zermelo/base/diagnostic.hpp"
#include "zermelo/fields/expression_field.hpp"
#include "zermelo/flights/families.hpp"
#include "zermelo/search/solver.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace zermelo;
using C = DiagnosticCode;

TEST_CASE("Diagnostic: every code has a unique stable name and English words", "[core][diagnostic]")
{
    std::set<std::string> ids;
    for (const DiagnosticCode code : allDiagnosticCodes()) {
        INFO(static_cast<int>(code) << " " << diagnosticId(code));
        CHECK(code != C::None);
        CHECK(ids.insert(diagnosticId(code)).second);
        CHECK_FALSE(std::string(englishFormat(code)).empty());
        CHECK(std::string(diagnosticId(code)) != "none");
    }
    CHECK(ids.size() == allDiagnosticCodes().size());
    CHECK(describe(Diagnostic()).empty());
    CHECK_FALSE(Diagnostic());
    CHECK(Diagnostic(C::Cancelled));
}

TEST_CASE("Diagnostic: arguments and notes are written in one way", "[core][diagnostic]")
{
    CHECK(formatArgument(0.05) == "0.05");
    CHECK(formatArgument(1e6) == "1e+06");
    CHECK(formatArgument(std::int64_t{100000}) == "100000");
    CHECK(formatArgument(std::string("r0")) == "r0");
    CHECK(formatArgument(Vec2(0.0, 1.5)) == "(0, 1.5)");
    CHECK(substituteArguments("%2 before %1, %3 stays", {1.0, std::string("b")}) == "b before 1, %3 stays");
    // An argument is not scanned again.
    CHECK(substituteArguments("[%1]", {std::string("%1")}) == "[%1]");

    // Numbers a person reads: four significant digits.
    CHECK(formatArgument(2.58488) == "2.585");
    CHECK(formatArgument(Vec2(-204.379, 1.43479)) == "(-204.4, 1.435)");

    Diagnostic d(C::NoExtremalWithin, {0.5});
    d.note(Diagnostic(C::GridFindsNoWay)).note(Diagnostic(C::IntegrationFailedFor, {std::int64_t{3}, std::int64_t{120}}));
    CHECK(describe(d)
          == "no extremal from A reaches B within T_max = 0.5 h, and a grid solution around A and B finds no way to B "
             "either; the integration failed for 3 of 120 headings");
    // A leading note is the plain clause written first, the rest in parentheses after it.
    CHECK(leadsDiagnostic(C::LeadWindAway));
    CHECK_FALSE(leadsDiagnostic(C::GridFindsNoWay));
    d.note(Diagnostic(C::LeadWindAway));
    CHECK(describe(d)
          == "the wind blows away from B faster than the airship flies (no extremal from A reaches B within T_max = 0.5 h, "
             "and a grid solution around A and B finds no way to B either; the integration failed for 3 of 120 headings)");
    const DiagnosticError e(d);
    CHECK(std::string(e.what()) == describe(d));
    CHECK(e.diagnostic() == d);
}

TEST_CASE("Diagnostic: what the core returns carries its code, and its message is made from it", "[core][diagnostic]")
{
    Scenario sc;
    sc.field = makeField("uniform", {{"u0", 15.0}, {"v0", 0.0}}, 10.0);
    sc.start = Vec2(1.5, 0.8);
    const Solution unreachable = solve(sc);
    CHECK(unreachable.diagnostic.code == C::UniformUnreachable);
    CHECK(unreachable.message == describe(unreachable.diagnostic));
    const BaselineResult pursuit = flyPursuit(sc);
    CHECK(pursuit.diagnostic.code == C::PursuitTimeout);
    CHECK(pursuit.message == describe(pursuit.diagnostic));

    sc.start = sc.target;
    CHECK(validateScenario(sc)->code == C::StartAtTarget);
    const Solution invalid = solve(sc);
    CHECK(invalid.status == SolveStatus::InvalidInput);
    CHECK(invalid.diagnostic.code == C::StartAtTarget);
    CHECK(invalid.message == "the start A is at the target B: there is nothing to fly");

    sc.start = Vec2(1.0, 1.0);
    sc.field = makeField("calm", {}, 10.0);
    const Solution ok = solve(sc);
    REQUIRE(ok);
    CHECK_FALSE(ok.diagnostic);
    CHECK(ok.message.empty());

    try {
        makeField("vortex", {{"r0", -1.0}}, 10.0);
        FAIL("no exception");
    } catch (const DiagnosticError& e) {
        CHECK(e.diagnostic().code == C::ParameterOutOfRange);
        CHECK(std::string(e.what()) == "parameter 'r0' of field 'vortex' is out of range (it must lie in [1e-06, 1e+04], got -1)");
    }
    FamilyOptions bad;
    bad.count = 0;
    try {
        backwardFamily(sc, bad);
        FAIL("no exception");
    } catch (const DiagnosticError& e) {
        CHECK(e.diagnostic().code == C::FamilyMembers);
    }
    const ExpressionFieldResult r = ExpressionField::create("1+foo", "0", {{"k", 1.0}});
    REQUIRE(r.error);
    CHECK(r.error->diagnostic.code == C::ExpressionUnknownName);
    REQUIRE(r.error->diagnostic.notes.size() == 1);
    CHECK(r.error->diagnostic.notes[0].code == C::KnownNamesOneParameter);
    CHECK(r.error->message == "unknown name 'foo' (the variables are x, y and t, the constants pi and e, the parameter k)");
}

TEST_CASE("Diagnostic: the solver's failures lead with a plain sentence", "[core][diagnostic][solver]")
{
    SearchBudget small;
    small.rays = 400;
    small.steps = 400000;
    SolverOptions quick;
    quick.budget = small;
    SECTION("a typed wind that blows away from B faster than V")
    {
        // u = -20 km/h, twice V, with B upwind of A (to its east): every path is carried away from B.
        Scenario sc;
        sc.field = makeExpressionField("-20", "0");
        sc.airspeed = 10.0;
        sc.start = Vec2(-2.0, 0.8);
        sc.target = Vec2(0.0, 0.0);
        const Solution s = solve(sc, quick);
        REQUIRE_FALSE(s);
        CHECK(s.diagnostic.code == C::NoExtremalWithin); // the machine-readable code is the same
        INFO(s.message);
        CHECK_THAT(s.message, Catch::Matchers::StartsWith("the wind blows away from B faster than the airship flies (no extremal from A reaches B within T_max = "));
        // The time bound to four significant digits, not six.
        const auto at = s.message.find("T_max = ") + 8;
        const std::string number = s.message.substr(at, s.message.find(' ', at) - at);
        CHECK(number.size() <= 5);
    }
    SECTION("a wind that is not finite on most paths says so first")
    {
        Scenario sc;
        sc.field = makeExpressionField("5/(x+1)", "0");
        sc.airspeed = 10.0;
        sc.start = Vec2(-2.0, 0.8);
        sc.target = Vec2(0.0, 0.0);
        const Solution s = solve(sc, quick);
        INFO(s.message);
        REQUIRE_FALSE(s);
        CHECK(s.diagnostic.code == C::NoExtremalWithin);
        CHECK_THAT(s.message, Catch::Matchers::StartsWith("the wind is not finite along most paths, e.g. near (-1, "));
        CHECK_THAT(s.message, Catch::Matchers::Contains("; the integration failed for "));
    }
}
