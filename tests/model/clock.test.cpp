// The clock of winds that change with time in the model: the path CSV's clock column, and the
// double-gyre experiment, whose route changes when the airship leaves ten minutes later.
#include "csv_export.h"
#include "experiments.h"
#include "scenario_document.h"

#include "test_support.h"

#include <QFile>
#include <QStringList>

#include <catch2/catch.hpp>

#include <cmath>

using namespace zermelo;
using namespace zermelo::model;

TEST_CASE("Path CSV: the clock column is the departure plus t, and the wind is the one at that clock time", "[model][csv][clock]")
{
    test::IsolatedSettings settings;
    ScenarioDocument doc;
    ScenarioState s = doc.state();
    s.fieldName = "tidal";
    const double au = 4.0, period = 12.42, t0 = 3.0;
    s.parameters = {{"u0", 0.0}, {"v0", 0.0}, {"au", au}, {"av", 0.0}, {"period", period}, {"phase", 0.0}};
    s.depart = t0;
    doc.loadState(s, QStringLiteral("tide"));
    REQUIRE(doc.waitForIdle(60000));
    REQUIRE(doc.solution());
    const QString path = settings.path(QStringLiteral("path.csv"));
    QString error;
    REQUIRE(writePathCsv(doc, path, &error));
    QFile f(path);
    REQUIRE(f.open(QIODevice::ReadOnly | QIODevice::Text));
    const QStringList lines = QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    REQUIRE(lines.size() > 2);
    // The older columns where they were, the clock last.
    CHECK(lines.front() == QStringLiteral("t,x,y,beta,u,v,ground_speed,H,beta_deg,clock"));
    double lastT = -1.0;
    for (qsizetype k = 1; k < lines.size(); ++k) {
        const QStringList c = lines[k].split(QLatin1Char(','));
        REQUIRE(c.size() == 10);
        const double t = c[0].toDouble(), u = c[4].toDouble(), v = c[5].toDouble(), clock = c[9].toDouble();
        CHECK(t >= lastT);
        lastT = t;
        CHECK(clock == Approx(t0 + t).margin(1e-9));
        // The tide in closed form at the clock time (not at t, not at 0).
        CHECK(u == Approx(au * std::sin(2.0 * kPi * clock / period)).margin(1e-9));
        CHECK(v == Approx(0.0).margin(1e-12));
    }
    CHECK(lastT == Approx(doc.solution().travelTime).margin(1e-9));
}

TEST_CASE("Experiments: in the double gyre, leaving ten minutes later changes the route", "[model][experiments][clock]")
{
    const std::vector<Experiment> all = experiments();
    const auto it = std::find_if(all.begin(), all.end(), [](const Experiment& e) { return e.id == QStringLiteral("double-gyre-later"); });
    REQUIRE(it != all.end());
    const ScenarioState& s = it->state;
    CHECK(s.fieldName == "double-gyre");
    CHECK_FALSE(it->description.isEmpty());
    const WindFieldPtr field = buildField(s);
    REQUIRE_FALSE(field->stationary());

    const Solution early = solveSafely(coreScenario(s, field, s.start), nullptr);
    ScenarioState later = s;
    later.depart = s.depart + 10.0 / 60.0;
    const Solution late = solveSafely(coreScenario(later, field, later.start), nullptr);
    REQUIRE(early);
    REQUIRE(late);
    // Both are flights from A to B in the wind at their own clock (the core integrates them so).
    for (const Solution* sol : {&early, &late})
        CHECK((sol->best()->path.back().position() - s.target).norm() < 1e-6);
    // The initial headings differ by far more than the wind's own change in ten minutes would
    // turn a heading: the optimum goes round the other side.
    const double turn = std::abs(wrapAngleSigned(late.headingAtStart - early.headingAtStart));
    INFO("β_A at t0 " << early.headingAtStart * 180.0 / kPi << "°, ten minutes later " << late.headingAtStart * 180.0 / kPi << "°");
    CHECK(turn > 30.0 * kPi / 180.0);
    // And the routes lie apart: somewhere the later path is far from every point of the earlier one.
    double apart = 0.0;
    for (const PathSample& p : late.best()->path) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const PathSample& q : early.best()->path)
            nearest = std::min(nearest, (p.position() - q.position()).norm());
        apart = std::max(apart, nearest);
    }
    CHECK(apart > 0.2 * (s.target - s.start).norm());
}
