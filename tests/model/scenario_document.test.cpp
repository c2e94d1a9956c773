#include "scenario_document.h"

#include "test_support.h"

#include <zermelo/search/solver.hpp>

#include <catch2/catch.hpp>

using namespace zermelo;
using namespace zermelo::model;

TEST_CASE("ScenarioDocument: the default scenario has a curved optimal path", "[model][document]")
{
    ScenarioDocument doc;
    REQUIRE(doc.solution());
    const Extremal& best = *doc.solution().best();
    CHECK(best.path.front().x == Approx(doc.state().start.x()).margin(1e-9));
    CHECK(best.path.back().x == Approx(0.0).margin(1e-6));
    CHECK(best.path.back().y == Approx(0.0).margin(1e-6));
    // Curved: the heading turns by more than 20° along the way.
    CHECK(std::abs(best.path.back().beta - best.path.front().beta) > 20.0 * kPi / 180.0);
    // The wind matters: the time differs from the straight flight through calm air.
    CHECK(std::abs(doc.solution().travelTime - doc.state().start.norm() / 10.0) > 1e-3);
}

TEST_CASE("ScenarioDocument: edits in one interaction merge into one undo step", "[model][document][undo]")
{
    ScenarioDocument doc;
    const Vec2 a0 = doc.state().start;
    const double t0 = doc.solution().travelTime;
    const int before = doc.undoStack()->count();

    doc.beginInteraction();
    for (int k = 1; k <= 20; ++k)
        doc.setStart(a0 + Vec2(0.02 * k, -0.01 * k));
    doc.endInteraction();
    CHECK(doc.undoStack()->count() == before + 1);
    CHECK(doc.state().start.x() == Approx(a0.x() + 0.4));
    const double t1 = doc.solution().travelTime;
    CHECK(std::abs(t1 - t0) > 1e-4);

    // A second drag is a second step.
    doc.beginInteraction();
    doc.setStart(Vec2(-1.0, 0.5));
    doc.setStart(Vec2(-1.1, 0.5));
    doc.endInteraction();
    CHECK(doc.undoStack()->count() == before + 2);

    doc.undoStack()->undo();
    CHECK(doc.state().start.x() == Approx(a0.x() + 0.4));
    CHECK(doc.solution().travelTime == Approx(t1));
    doc.undoStack()->undo();
    CHECK(doc.state().start.x() == Approx(a0.x()));
    CHECK(doc.solution().travelTime == Approx(t0));
    doc.undoStack()->redo();
    CHECK(doc.state().start.y() == Approx(a0.y() - 0.2));
    CHECK(doc.solution().travelTime == Approx(t1));

    // Outside an interaction every edit is its own step (the redo of the second drag is dropped).
    doc.setAirspeed(12.0);
    doc.setAirspeed(14.0);
    CHECK(doc.undoStack()->count() == before + 3);
    CHECK(doc.undoStack()->index() == before + 3);
}

TEST_CASE("ScenarioDocument: T scales as 1/V in the linear shear at fixed h", "[model][document]")
{
    ScenarioDocument doc;
    const double t10 = doc.solution().travelTime;
    const double v = GENERATE(5.0, 20.0, 37.0);
    doc.setAirspeed(v);
    REQUIRE(doc.solution());
    CHECK(doc.solution().travelTime == Approx(t10 * 10.0 / v).epsilon(1e-7));
}

TEST_CASE("ScenarioDocument: background solves deliver only the latest request", "[model][document][async]")
{
    ScenarioDocument doc;
    ScenarioState s = doc.state();
    s.fieldName = "vortex";
    s.parameters = {{"k", 10.0}, {"r0", 1.0}, {"cx", 0.5}, {"cy", 0.5}};
    s.start = Vec2(1.5, 1.2);
    doc.loadState(s, QStringLiteral("vortex"));
    CHECK(doc.solving());
    CHECK_FALSE(doc.solution());
    // A burst of moves while the first solve runs: only the last one may land.
    doc.beginInteraction();
    for (int k = 0; k < 10; ++k)
        doc.setStart(Vec2(1.5 - 0.1 * k, 1.2));
    doc.endInteraction();
    REQUIRE(doc.waitForIdle(60000));
    REQUIRE(doc.solution());
    CHECK_FALSE(doc.solving());
    const auto& path = doc.solution().best()->path;
    CHECK(path.front().x == Approx(0.6).margin(1e-9));
    CHECK(path.front().y == Approx(1.2).margin(1e-9));
    CHECK(path.back().position().norm() < 1e-3);
    CHECK(doc.stalePath().empty());
}

TEST_CASE("ScenarioDocument: invalid parameters and unreachable starts leave no path", "[model][document]")
{
    ScenarioDocument doc;
    SECTION("h = 0 is refused by the field")
    {
        doc.setParameter("h", 0.0);
        CHECK_FALSE(doc.field());
        CHECK_FALSE(describe(doc.fieldError()).empty());
        CHECK(doc.solution().status == SolveStatus::InvalidInput);
        CHECK(doc.solution().candidates.empty());
        doc.undoStack()->undo();
        CHECK(doc.field());
        CHECK(doc.solution());
    }
    SECTION("uniform wind faster than V, A downwind")
    {
        doc.setFieldName("uniform");
        doc.setParameter("u0", 15.0);
        doc.setStart(Vec2(2.0, 0.3));
        CHECK(doc.solution().status == SolveStatus::Unreachable);
        CHECK(doc.solution().candidates.empty());
        REQUIRE(doc.waitForIdle());
        REQUIRE(doc.flights().pursuit);
        CHECK_FALSE(doc.flights().pursuit->arrived);
    }
}

TEST_CASE("ScenarioDocument: overlays are computed in the background", "[model][document][async]")
{
    ScenarioDocument doc;
    Overlays o = doc.state().overlays;
    o.backwardFamily = o.forwardFan = o.wavefronts = o.timeToGo = true;
    doc.setOverlays(o);
    REQUIRE(doc.waitForIdle(120000));
    CHECK(doc.backwardFamily().members.size() >= 36);
    CHECK(doc.flights().fan.members.size() >= 36);
    CHECK(doc.flights().fronts.size() == 4);
    REQUIRE(doc.mapResults().map);
    CHECK_FALSE(doc.mapResults().isochrones.empty());
    REQUIRE(doc.flights().pursuit);
    // The map agrees with the solver at A to within a cell's worth of time.
    const TimeToGoMap& map = *doc.mapResults().map;
    const Vec2 a = doc.state().start;
    const int i = static_cast<int>((a.x() - map.grid.box.xMin) / map.grid.box.width() * map.grid.nx);
    const int j = static_cast<int>((a.y() - map.grid.box.yMin) / map.grid.box.height() * map.grid.ny);
    CHECK(map.at(i, j) == Approx(doc.solution().travelTime).epsilon(0.05));
    // Switching an overlay off drops its result.
    o.timeToGo = false;
    doc.setOverlays(o);
    CHECK_FALSE(doc.mapResults().map);
}

TEST_CASE("ScenarioDocument: the caustic, the cut locus and the corridor in the background", "[model][document][theory]")
{
    ScenarioDocument doc;
    ScenarioState st = ScenarioState::defaults();
    st.fieldName = "vortex";
    st.parameters = {{"k", 20.0}, {"r0", 1.0}, {"cx", 0.5}, {"cy", 0.5}};
    st.start = Vec2(1.8, 1.2);
    st.overlays.caustic = st.overlays.cutLocus = st.overlays.corridor = true;
    doc.loadState(st, QStringLiteral("vortex"));
    REQUIRE(doc.waitForIdle(120000));
    REQUIRE(doc.solution());
    const TheoryResults& th = doc.theory();
    CHECK_FALSE(th.error);
    REQUIRE(th.caustic);
    REQUIRE(th.cutLocus);
    CHECK_FALSE(th.caustic->branches.empty());
    // Every conjugate point the classification found along an extremal through A and B (its own
    // Jacobi field) lies on the caustic that the fan of 360 neighbouring extremals traces.
    int checked = 0;
    for (const Extremal& e : doc.solution().candidates) {
        if (!std::isfinite(e.conjugateTime))
            continue;
        const auto next = std::lower_bound(e.path.begin(), e.path.end(), e.conjugateTime,
                                           [](const PathSample& s, double t) { return s.t < t; });
        REQUIRE(next != e.path.end());
        REQUIRE(next != e.path.begin());
        const PathSample& prev = *(next - 1);
        const double f = (e.conjugateTime - prev.t) / (next->t - prev.t);
        const Vec2 point = prev.position() + f * (next->position() - prev.position());
        // The nearest point of the caustic, between its points (the chords between the rays).
        double nearest = 1e300;
        for (const auto& branch : th.caustic->branches)
            for (std::size_t k = 0; k < branch.size(); ++k) {
                nearest = std::min(nearest, (branch[k].position - point).norm());
                if (k + 1 < branch.size()) {
                    const Vec2 a = branch[k].position, d = branch[k + 1].position - a;
                    const double u = std::clamp((point - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
                    nearest = std::min(nearest, (a + u * d - point).norm());
                }
            }
        INFO("conjugate time " << e.conjugateTime << " h at (" << point.x() << ", " << point.y() << ")");
        // km, in a 5 km view: the chords of the fan's 1° spacing (1e-4 km seen on four of the five,
        // 0.04 km on the one whose conjugate point lies 0.2 km from B).
        CHECK(nearest < 0.05);
        ++checked;
    }
    CHECK(checked >= 1);
    REQUIRE(doc.corridor().corridor);
    const Corridor& c = *doc.corridor().corridor;
    CHECK(c.contours.size() == 3);
    // Nowhere below the optimum by more than the grid's resolution; about zero at A itself.
    double lowest = 1e300;
    for (const double v : c.extra)
        if (std::isfinite(v))
            lowest = std::min(lowest, v);
    CHECK(lowest >= -0.02 * doc.solution().travelTime);
    // Switched off, they are dropped.
    Overlays o = doc.state().overlays;
    o.caustic = o.cutLocus = o.corridor = false;
    doc.setOverlays(o);
    CHECK_FALSE(doc.theory().caustic);
    CHECK_FALSE(doc.corridor().corridor);
}

TEST_CASE("ScenarioDocument: a view that answers an undo with an edit cannot cut off the redo steps", "[model][document][undo]")
{
    ScenarioDocument doc;
    doc.setAirspeed(11.0);
    doc.setAirspeed(12.0);
    doc.setAirspeed(13.0);
    // A control that shows V rounded to whole km/h and writes back what it shows whenever the
    // state changes (as a careless widget would, without blocking its signals).
    QObject::connect(&doc, &ScenarioDocument::scenarioChanged, &doc,
                     [&doc] { doc.setAirspeed(std::round(doc.state().airspeed) + 0.25); });
    QUndoStack& undo = *doc.undoStack();
    const int steps = undo.index();
    while (undo.canUndo())
        undo.undo();
    CHECK(doc.state().airspeed == ScenarioState::defaults().airspeed);
    CHECK(undo.count() == steps);
    while (undo.canRedo())
        undo.redo();
    CHECK(undo.index() == steps);
    CHECK(doc.state().airspeed == 13.0);
}

TEST_CASE("ScenarioDocument: in a wind that changes with time the family into B arrives with the optimal path",
          "[model][document][time]")
{
    ScenarioDocument doc;
    ScenarioState s = ScenarioState::defaults();
    s.fieldName = "tidal"; // uniform in space: solved in closed form, on the calling thread
    s.parameters.clear();
    s.depart = 2.5;
    s.overlays.backwardFamily = s.overlays.timeToGo = true;
    s.start = s.target; // nothing to fly: no optimal path, so no arrival time
    doc.loadState(s, QStringLiteral("tide"));
    REQUIRE(doc.waitForIdle(120000));
    REQUIRE(doc.timeVarying());
    REQUIRE_FALSE(doc.solution());
    CHECK(doc.backwardResults().noArrival);
    CHECK(doc.backwardFamily().members.empty());
    CHECK(doc.backwardError().code == DiagnosticCode::None); // the legend says why, it is no failure
    CHECK(doc.overlayError().code != DiagnosticCode::FamilyArrival);

    doc.setStart(s.target + Vec2(-3.0, 1.0));
    REQUIRE(doc.waitForIdle(120000));
    REQUIRE(doc.solution());
    const double arrival = s.depart + doc.solution().travelTime;
    CHECK_FALSE(doc.backwardResults().noArrival);
    REQUIRE(doc.backwardResults().arrival);
    CHECK(*doc.backwardResults().arrival == Approx(arrival).epsilon(1e-12));
    REQUIRE_FALSE(doc.backwardFamily().members.empty());
    // In a tide the extremals are straight at a constant heading: the member traced back for τ
    // from B is at B − V e_β τ − (W(arrival) − W(arrival − τ)), the drift by the test's own Simpson rule.
    const WindField& tide = *doc.field();
    const double V = s.airspeed;
    double worst = 0.0;
    for (std::size_t m = 0; m < doc.backwardFamily().members.size(); m += 17) {
        const FamilyMember& member = doc.backwardFamily().members[m];
        const PathSample& p = member.path[member.path.size() / 2];
        const int n = 400;
        const double h = p.t / n;
        Vec2 drift = tide.velocity(Vec2::Zero(), arrival - p.t) + tide.velocity(Vec2::Zero(), arrival);
        for (int i = 1; i < n; ++i)
            drift += (i % 2 == 1 ? 4.0 : 2.0) * tide.velocity(Vec2::Zero(), arrival - p.t + i * h);
        drift *= h / 3.0;
        const Vec2 expected = s.target - V * p.t * Vec2(std::cos(member.heading), std::sin(member.heading)) - drift;
        worst = std::max(worst, (p.position() - expected).norm());
    }
    INFO("farthest from the closed form " << worst << " km");
    CHECK(worst < 1e-6);
    // The map is the time from A leaving at the departure, and it follows A.
    REQUIRE(doc.mapResults().map);
    CHECK(doc.mapResults().fromStart);
    CHECK(doc.mapResults().depart == s.depart);
}
