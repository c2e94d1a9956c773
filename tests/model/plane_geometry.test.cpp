// What the plane view draws, computed without a widget: curves, labels, markers, the map's colour
// range, the airship's pose and the failure message, straight from a document.
#include "plane_geometry.h"

#include "test_support.h"

#include <zermelo/base/scenario.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace zermelo;
using namespace zermelo::model;

TEST_CASE("Plane geometry: the solution's curves and their labels", "[model][plane][geometry]")
{
    model::test::IsolatedSettings settings;
    ScenarioDocument doc;
    REQUIRE(doc.solution());
    const SolutionLines lines = solutionLines(doc);
    REQUIRE(lines.optimal.size() == 1);
    const auto& path = doc.solution().best()->path;
    CHECK(lines.optimal[0].points.size() == static_cast<qsizetype>(path.size()));
    CHECK(lines.optimal[0].headings.size() == lines.optimal[0].points.size());
    CHECK(lines.optimal[0].label == QStringLiteral("T = %1").arg(hoursText(doc.solution().travelTime)));
    CHECK(lines.optimal[0].points.front() == QPointF(path.front().x, path.front().y));
    CHECK(lines.others.size() == static_cast<qsizetype>(doc.solution().candidates.size()) - 1);
    for (const Polyline& o : lines.others) {
        CHECK(o.headings.isEmpty());
        CHECK(o.label.endsWith(QStringLiteral(" h")));
    }
    CHECK(lines.ghost.isEmpty());
    CHECK(lines.extras.isEmpty());
    // Times have four decimals, as in the results: 0.1 h beside 0.2 h alike.
    CHECK(hoursText(0.05) == QStringLiteral("0.0500 h"));
    CHECK(hoursText(0.171234) == QStringLiteral("0.1712 h"));
    CHECK(hoursText(0.0999999) == QStringLiteral("0.1000 h"));
    CHECK(hoursText(0.2) == QStringLiteral("0.2000 h"));

    SECTION("the previous path is a ghost while a field without closed form is solved")
    {
        const std::size_t before = path.size();
        doc.setFieldName("jet");
        REQUIRE(doc.solving());
        const SolutionLines solving = solutionLines(doc);
        REQUIRE(solving.ghost.size() == 1);
        CHECK(solving.ghost[0].points.size() == static_cast<qsizetype>(before));
        CHECK(solving.ghost[0].label.isEmpty());
        CHECK(solving.optimal.isEmpty());
        REQUIRE(doc.waitForIdle(60000));
        CHECK(solutionLines(doc).ghost.isEmpty());
    }
}

TEST_CASE("Plane geometry: families, fronts and isochrones", "[model][plane][geometry]")
{
    Family family;
    family.members.resize(200);
    for (std::size_t k = 0; k < family.members.size(); ++k)
        family.members[k].path = {{0.0, 0.0, 0.0, 0.0}, {1.0, static_cast<double>(k), 1.0, 0.0}};
    const QVector<Polyline> some = familyLines(family);
    CHECK(some.size() == 100); // every second of 200 for at most about 72
    CHECK(some[1].points[1].x() == 2.0);
    family.members.resize(50);
    CHECK(familyLines(family).size() == 50);
    // A fan round a zone of 30 members: about 72/6 = 12 of them (every second), after the
    // family's own and dotted.
    DiffractedFan fan;
    fan.zone = 1;
    fan.members.resize(30);
    for (std::size_t k = 0; k < fan.members.size(); ++k)
        fan.members[k].path = {{0.5, 3.0, 0.0, 0.0}, {1.0, 3.0, static_cast<double>(k), 0.0}};
    family.diffracted.push_back(fan);
    const QVector<Polyline> withFan = familyLines(family);
    REQUIRE(withFan.size() == 50 + 15);
    CHECK_FALSE(withFan[49].diffracted);
    for (qsizetype k = 50; k < withFan.size(); ++k)
        CHECK(withFan[k].diffracted);
    CHECK(withFan[51].points[1].y() == 2.0);

    Wavefront front;
    front.time = 0.25;
    front.segments = {{Vec2(0, 0), Vec2(1, 0)}, {Vec2(0, 1), Vec2(1, 1), Vec2(2, 1)}, {Vec2(5, 5)}};
    const QVector<Polyline> fronts = wavefrontLines({front});
    REQUIRE(fronts.size() == 3);
    CHECK(fronts[0].label.isEmpty());
    CHECK(fronts[1].label == QStringLiteral("t = %1").arg(hoursText(0.25)));
    CHECK(fronts[2].label.isEmpty());
    for (const Polyline& l : fronts)
        CHECK_FALSE(l.diffracted);
    front.diffracted = {{Vec2(3, 0), Vec2(3, 1)}};
    front.diffractedZones = {1};
    const QVector<Polyline> round = wavefrontLines({front});
    REQUIRE(round.size() == 4);
    CHECK(round[3].diffracted);
    CHECK(round[3].label.isEmpty());
    CHECK(round[1].label == QStringLiteral("t = %1").arg(hoursText(0.25)));

    MapResults mr;
    mr.map = TimeToGoMap{};
    mr.map->grid.box = Box{0.0, 2.0, 0.0, 2.0};
    Isoline a, b;
    a.level = 0.1;
    a.lines = {{Vec2(0.1, 1.0), Vec2(0.2, 1.0)}, {Vec2(1.5, 1.0), Vec2(1.6, 1.0), Vec2(1.7, 1.1)}};
    b.level = 0.2;
    b.lines = {{Vec2(0.5, 0.2), Vec2(0.5, 0.3)}};
    mr.isochrones = {a, b};
    const QVector<Polyline> iso = isochroneLines(mr);
    REQUIRE(iso.size() == 3);
    CHECK(iso[0].label.isEmpty());
    CHECK(iso[1].label == hoursText(0.1)); // the line nearest the centre right (1.4, 1)
    CHECK(iso[1].points.size() == 3);
    CHECK(iso[2].label == hoursText(0.2));
    CHECK(isochroneLines(MapResults{}).isEmpty());
}

TEST_CASE("Plane geometry: the map's colour range", "[model][plane][geometry][map]")
{
    TimeToGoMap map;
    map.values = {kNaN, 0.5, 2.0, kNaN};
    TimeRange r = timeRange(map);
    CHECK(r.finite);
    CHECK(r.lo == 0.5);
    CHECK(r.hi == 2.0);
    map.values = {kNaN, kNaN};
    r = timeRange(map);
    CHECK_FALSE(r.finite);
    CHECK(r.lo == 0.0);
    CHECK(r.hi == 1.0);
    map.values = {3.0, 3.0};
    r = timeRange(map);
    CHECK(r.finite);
    CHECK(r.hi == Approx(3.003)); // a flat map still spans a range
}

TEST_CASE("Plane geometry: markers, the airship and the failure message", "[model][plane][geometry]")
{
    model::test::IsolatedSettings settings;
    ScenarioDocument doc;
    ScenarioState s = ScenarioState::defaults();
    s.fieldName = "uniform";
    s.parameters = {{"u0", 15.0}, {"v0", 0.0}};
    s.start = Vec2(-1.5, 0.8);
    s.extraStarts = {{-1.5, -0.8}, {1.5, 1.0}};
    doc.loadState(s, QStringLiteral("test"));
    REQUIRE(doc.waitForIdle(60000));
    const QVector<Marker> m = markers(doc);
    REQUIRE(m.size() == 4);
    CHECK(m[0].style == MarkerStyle::Extra);  // upwind: reachable
    CHECK(m[1].style == MarkerStyle::Failed); // downwind of B: not
    CHECK(m[2].style == MarkerStyle::Target);
    CHECK(m[3].style == MarkerStyle::Start);
    CHECK(m[3].position == QPointF(-1.5, 0.8));
    CHECK(failureMessage(doc).isEmpty());

    const std::optional<AirshipPose> start = airshipAt(doc, 0.0);
    REQUIRE(start);
    CHECK(start->sample.position().isApprox(Vec2(-1.5, 0.8)));
    CHECK(start->wind.isApprox(Vec2(15.0, 0.0)));
    const auto end = airshipAt(doc, 1e9); // clamped to the arrival
    REQUIRE(end);
    CHECK((end->sample.position() - s.target).norm() < 1e-9);

    SECTION("no path: the reason; an overlay that failed: its reason too")
    {
        doc.setStart(Vec2(1.5, 0.8)); // downwind of B
        CHECK(failureMessage(doc).contains(QStringLiteral("A cannot reach B")));
        // Each line a sentence: the core's reason on the second line starts with a capital too.
        const QStringList lines = failureMessage(doc).split(QLatin1Char('\n'));
        REQUIRE(lines.size() >= 2);
        for (const QString& line : lines)
            CHECK((!line.isEmpty() && line.at(0).isUpper()));
        CHECK_FALSE(airshipAt(doc, 0.0));
        doc.setStart(s.target);
        model::Overlays o = doc.state().overlays;
        o.timeToGo = true;
        doc.setOverlays(o);
        REQUIRE(doc.waitForIdle(60000));
        // The map of a scenario with A at B is refused by the core; the view says so.
        CHECK(doc.mapResults().error.code == DiagnosticCode::StartAtTarget);
        CHECK(doc.overlayError() == doc.mapResults().error);
        const QString message = failureMessage(doc);
        CHECK(message.startsWith(QStringLiteral("Invalid scenario")));
        CHECK(message.contains(QStringLiteral("An overlay could not be computed: the start A is at the target B")));
    }
}
