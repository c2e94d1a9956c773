// The results as text (ui/model/result_text.h): the one wording of the global check and of an
// extremal's class, each branch from a solution built by hand, in English and in Czech.
#include "language.h"
#include "result_text.h"

#include <catch2/catch.hpp>

using namespace zermelo;
using namespace zermelo::model;

namespace {

/// A converged solution of time T with the check's figures set by the caller.
Solution solved(double T)
{
    Solution s;
    s.status = SolveStatus::Converged;
    s.travelTime = T;
    return s;
}

/// The jet's answer from (1.5, 1): certified by a front of 117 rays up to 0.8575 h.
Solution certifiedByFront()
{
    Solution s = solved(0.235);
    s.check.method = CheckMethod::Front;
    s.check.certified = true;
    s.check.rays = 117;
    s.check.certifiedUpTo = 0.8575;
    return s;
}

} // namespace

TEST_CASE("Result text: the global check, one sentence for each way the optimum is known", "[model][result-text]")
{
    applyLanguage(Language::English);
    SECTION("the closed form")
    {
        Solution s = solved(0.2626);
        s.check.method = CheckMethod::ClosedForm;
        s.check.certified = true;
        CHECK(globalCheckText(s).startsWith(QLatin1String("Exact: ")));
    }
    SECTION("a complete front, with its rays and the time it is complete to")
    {
        const Solution s = certifiedByFront();
        const QString text = globalCheckText(s);
        CHECK(text.startsWith(QLatin1String("Certified: ")));
        CHECK(text.contains(QLatin1String("117")));
        CHECK(text.contains(QLatin1String("0.8575 h")));
    }
    SECTION("round no-fly zones, certified: the fans round the zones, not A's front alone")
    {
        Solution s = certifiedByFront();
        s.check.aroundZones = true;
        const QString text = globalCheckText(s);
        CHECK(text.startsWith(QLatin1String("Certified: no faster path round the zones")));
        CHECK(text.contains(QLatin1String("117")));
        CHECK(text.contains(QLatin1String("0.8575 h")));
        CHECK_FALSE(text.contains(QLatin1String("the front of")));
    }
    SECTION("the grid alone never certifies: an independent check with its gap")
    {
        Solution s = solved(0.8);
        s.check.method = CheckMethod::Grid;
        s.check.gridRan = true;
        s.check.gridTime = 0.82;
        s.check.gridAgrees = true;
        CHECK(globalCheckText(s) == QLatin1String("Not certified; a grid solution agrees: 0.8200 h, 2.5 % above"));
        s.check.gridAgrees = false;
        CHECK(globalCheckText(s) == QLatin1String("Not certified; a grid solution takes 0.8200 h, 2.5 % above"));
        s.check.certified = true; // set by mistake: the grid's check is still not worded as a proof
        CHECK(globalCheckText(s).startsWith(QLatin1String("Not certified")));
    }
    SECTION("what the front proved: a lower bound, as a share of the time")
    {
        Solution s = solved(0.2399);
        s.check.method = CheckMethod::Grid;
        s.check.certifiedUpTo = 0.2371;
        s.check.lowerBound = 0.2371;
        s.check.gridRan = true;
        s.check.gridTime = 0.25;
        s.check.gridAgrees = true;
        // (0.2399 − 0.2371) / 0.2399 = 1.17 %
        const QString text = globalCheckText(s);
        CHECK(text.startsWith(QLatin1String("Optimal within 1.2 % (no path arrives before 0.2371 h)")));
        CHECK(text.contains(QLatin1String("a grid solution agrees: 0.2500 h")));
    }
    SECTION("not certified, and why")
    {
        Solution s = solved(0.8);
        s.check.method = CheckMethod::Front; // the front alone, incomplete
        CHECK(globalCheckText(s) == QLatin1String("Not certified"));
        s.check.searchCut = true;
        CHECK(globalCheckText(s) == QLatin1String("Not certified (the search reached its work budget)"));
        s.check.timedOut = true;
        CHECK(globalCheckText(s) == QLatin1String("Not certified (the search reached its time limit)"));
        s.check.method = CheckMethod::Grid;
        s.check.gridRan = true;
        s.check.timedOut = false;
        s.check.searchCut = false;
        CHECK(globalCheckText(s) == QLatin1String("Not certified; the grid solution finds no way to B"));
        s.check.method = CheckMethod::None;
        s.check.gridRan = false;
        CHECK(globalCheckText(s) == QLatin1String("Not certified"));
    }
    SECTION("nothing checked and nothing found: no sentence")
    {
        Solution s;
        s.status = SolveStatus::InvalidInput;
        CHECK(globalCheckText(s).isEmpty());
    }
    SECTION("in Czech, through the same sentence")
    {
        const Solution s = certifiedByFront();
        const QString english = globalCheckText(s);
        REQUIRE(applyLanguage(Language::Czech));
        const QString czech = globalCheckText(s);
        applyLanguage(Language::English);
        CHECK(czech != english);
        CHECK(czech.contains(QLatin1String("117")));
        CHECK(czech.contains(QLatin1String("0,8575")));
    }
}

TEST_CASE("Result text: an extremal's class in words", "[model][result-text]")
{
    applyLanguage(Language::English);
    Extremal e;
    e.kind = ExtremalClass::GloballyOptimal;
    CHECK(extremalClassText(e) == QLatin1String("globally optimal"));
    e.kind = ExtremalClass::LocallyOptimal;
    CHECK(extremalClassText(e) == QLatin1String("locally optimal"));
    e.kind = ExtremalClass::NotLocallyOptimal;
    CHECK(extremalClassText(e) == QLatin1String("not locally optimal"));
    e.conjugateTime = 0.42281;
    CHECK(extremalClassText(e) == QLatin1String("not locally optimal: conjugate point at t = 0.4228 h"));
    e.kind = ExtremalClass::Unclassified;
    CHECK(extremalClassText(e) == QLatin1String("not classified"));
    REQUIRE(applyLanguage(Language::Czech));
    e.kind = ExtremalClass::NotLocallyOptimal;
    const QString czech = extremalClassText(e);
    applyLanguage(Language::English);
    CHECK(czech.contains(QLatin1String("0,4228")));
    CHECK(czech != extremalClassText(e));
}
