// The window's clock for winds that change with time: the departure control (an undoable edit,
// kept in the file), the wind time slider and Play drawing the wind at their clock time, the
// overlays naming their clock, and the corridor, which assumes a steady wind, saying so.
#include "animation_controller.h"
#include "control_panel.h"
#include "core_text.h"
#include "language.h"
#include "main_window.h"
#include "plane_view.h"
#include "result_text.h"
#include "scenario_file.h"

#include "test_support.h"

#include <QDoubleSpinBox>
#include <QLabel>
#include <QSlider>
#include <QUndoStack>

#include <catch2/catch.hpp>

#include <cmath>

using namespace zermelo;
using namespace zermelo::model;
using namespace zermelo::ui;

namespace {

/// The double gyre, A and B inside its gyres, leaving at 1 h.
ScenarioState gyreState() { return ui::test::doubleGyreState(1.0); }

/// The arrows drawn are the field at `t` (checked against the field itself) and not the field at
/// `other` (somewhere by more than `apart` km/h).
void checkArrowsAt(const PlaneView& view, const WindField& field, double t, double other, double apart)
{
    const auto& arrows = view.drawnArrows();
    REQUIRE(arrows.size() > 20);
    double largest = 0.0;
    for (const QuiverPlot::Arrow& a : arrows) {
        const Vec2 w = field.velocity(a.at, t);
        CHECK((a.w - w).norm() <= 1e-12 * (1.0 + w.norm()));
        largest = std::max(largest, (a.w - field.velocity(a.at, other)).norm());
    }
    CHECK(largest > apart);
}

} // namespace

TEST_CASE("Clock: the departure box edits the state as one undo step, on the ten-minute grid", "[ui][clock]")
{
    ui::test::WindowFixture w;
    QDoubleSpinBox* depart = w.panel().departControl();
    REQUIRE(depart);
    CHECK(depart->isEnabled()); // for every wind: harmless in a steady one
    CHECK_FALSE(depart->accessibleName().isEmpty());
    CHECK_FALSE(depart->accessibleDescription().isEmpty());
    CHECK(w.doc().state().depart == 0.0);
    CHECK(depart->text() == QStringLiteral("0:00 h"));

    const int steps = w.doc().undoStack()->count();
    depart->stepBy(1);
    CHECK(w.doc().state().depart == Approx(10.0 / 60.0).epsilon(1e-8));
    CHECK(depart->text() == QStringLiteral("0:10 h"));
    CHECK(w.doc().undoStack()->count() == steps + 1);
    depart->stepBy(-2);
    CHECK(w.doc().state().depart == Approx(-10.0 / 60.0).epsilon(1e-8));
    CHECK(depart->text() == QStringLiteral("-0:10 h"));
    w.doc().undoStack()->undo();
    CHECK(w.doc().state().depart == Approx(10.0 / 60.0).epsilon(1e-8));
    w.doc().undoStack()->undo();
    CHECK(w.doc().state().depart == 0.0);
    CHECK(depart->value() == 0.0);

    // Typed as h:mm or as hours; a time off the grid steps to the grid's next line.
    CHECK(depart->valueFromText(QStringLiteral("1:30 h")) == Approx(1.5));
    CHECK(depart->valueFromText(QStringLiteral("2.25")) == Approx(2.25));
    depart->setValue(7.0 / 60.0);
    CHECK(w.doc().state().depart == Approx(7.0 / 60.0));
    CHECK(depart->text() == QStringLiteral("0:07 h"));
    depart->stepBy(1);
    CHECK(w.doc().state().depart == Approx(10.0 / 60.0).epsilon(1e-8));
    int pos = 0;
    QString bad = QStringLiteral("1:75");
    CHECK(depart->validate(bad, pos) != QValidator::Acceptable);
    QString letters = QStringLiteral("abc");
    CHECK(depart->validate(letters, pos) == QValidator::Invalid);
}

TEST_CASE("Clock: the departure is saved and loaded with the scenario, and a steady wind keeps it", "[ui][clock][files]")
{
    ui::test::WindowFixture w;
    w.panel().departControl()->setValue(1.5);
    REQUIRE(w.doc().state().depart == Approx(1.5));
    // A switch of wind does not lose the departure.
    w.doc().setFieldName("jet");
    w.doc().setFieldName("double-gyre");
    CHECK(w.doc().state().depart == Approx(1.5));
    const QString path = w.settings.path(QStringLiteral("clock.json"));
    REQUIRE(w.window.saveScenarioFile(path));
    w.window.resetToDefaultScenario();
    CHECK(w.doc().state().depart == 0.0);
    REQUIRE(w.window.openScenarioFile(path));
    CHECK(w.doc().state().depart == Approx(1.5));
    CHECK(w.doc().state().fieldName == "double-gyre");
    CHECK(w.panel().departControl()->value() == Approx(1.5));
    CHECK(w.panel().departControl()->text() == QStringLiteral("1:30 h"));
}

TEST_CASE("Clock: the wind slider draws the wind at its time; a steady wind has none", "[ui][clock][wind]")
{
    ui::test::WindowFixture w;
    // A steady wind: no slider, the wind at the departure.
    CHECK(w.panel().windTimeSlider()->isHidden());
    w.doc().loadState(gyreState(), QStringLiteral("gyre"));
    REQUIRE(w.doc().waitForIdle(120000));
    REQUIRE(w.doc().timeVarying());
    QSlider* slider = w.panel().windTimeSlider();
    CHECK_FALSE(slider->isHidden());
    CHECK_FALSE(slider->accessibleName().isEmpty());
    const WindField& field = *w.doc().field();
    const double t0 = w.doc().state().depart;

    w.view().replot();
    CHECK(w.view().windTime() == t0);
    checkArrowsAt(w.view(), field, t0, t0 + 2.5, 0.2);
    const QStringList atDeparture = w.view().legendNames();
    CHECK(atDeparture.contains(QStringLiteral("Wind w")));

    // Half way: the wind of half the span after the departure (the span: the flight, when solved).
    slider->setValue(ControlPanel::kWindSliderSteps / 2);
    const double span = w.doc().solution() ? w.doc().solution().travelTime : w.panel().windHorizon();
    CHECK(w.panel().windHorizon() == Approx(span));
    const double t = t0 + 0.5 * span;
    CHECK(w.view().windTime() == Approx(t).epsilon(1e-12));
    CHECK(w.panel().windTimeLabel()->text().contains(formatClock(t)));
    w.view().replot();
    checkArrowsAt(w.view(), field, w.view().windTime(), t0, 0.05);
    // The legend names the time of the wind drawn.
    const QString named = QStringLiteral("Wind w at %1 h").arg(formatTime(w.view().windTime()));
    CHECK(w.view().legendNames().contains(named));

    // A later departure: the wind drawn follows it, the slider's share of the flight stays.
    w.panel().departControl()->setValue(t0 + 3.0);
    REQUIRE(w.doc().waitForIdle(120000));
    const double span2 = w.doc().solution() ? w.doc().solution().travelTime : w.panel().windHorizon();
    CHECK(w.view().windTime() == Approx(t0 + 3.0 + 0.5 * span2).epsilon(1e-12));
    w.view().replot();
    checkArrowsAt(w.view(), field, w.view().windTime(), t, 0.05);

    // Back to a steady wind: the slider goes, the wind is drawn at the departure.
    w.doc().loadState(ScenarioState::defaults(), QStringLiteral("defaults"));
    CHECK(w.panel().windTimeSlider()->isHidden());
    CHECK(w.view().windTime() == w.doc().state().depart);
}

TEST_CASE("Clock: in Fly the wind drawn is the wind at the airship's clock time", "[ui][clock][animation]")
{
    ui::test::WindowFixture w;
    w.doc().loadState(gyreState(), QStringLiteral("gyre"));
    REQUIRE(w.doc().waitForIdle(120000));
    REQUIRE(w.doc().solution());
    const WindField& field = *w.doc().field();
    const double t0 = w.doc().state().depart, T = w.doc().solution().travelTime;
    AnimationController& play = *w.window.animation();
    for (const double f : {0.25, 0.75, 1.0}) {
        play.setTime(f * T);
        CHECK(w.view().windTime() == Approx(t0 + f * T).epsilon(1e-12));
        w.view().replot();
        checkArrowsAt(w.view(), field, t0 + f * T, t0, 0.02);
        CHECK(w.view().legendNames().contains(QStringLiteral("Wind w at %1 h").arg(formatTime(t0 + f * T))));
    }
    // Stopped: the wind of the slider again (at the departure).
    play.stop();
    CHECK(w.view().windTime() == t0);
    w.view().replot();
    checkArrowsAt(w.view(), field, t0, t0 + T, 0.02);
    CHECK(w.view().legendNames().contains(QStringLiteral("Wind w")));
}

TEST_CASE("Clock: the overlays are drawn with their clock, the corridor says it needs a steady wind", "[ui][clock][overlays]")
{
    ui::test::WindowFixture w;
    ScenarioState s = gyreState();
    Overlays& o = s.overlays;
    o.backwardFamily = o.forwardFan = o.wavefronts = o.timeToGo = o.caustic = o.cutLocus = o.corridor = o.baselines = true;
    w.doc().loadState(s, QStringLiteral("gyre"));
    REQUIRE(w.doc().waitForIdle(300000));
    QCoreApplication::processEvents();
    w.view().replot();
    CHECK_FALSE(w.doc().busy());
    CHECK_FALSE(w.doc().overlayError());
    CHECK_FALSE(w.view().messageShown());
    const Solution& sol = w.doc().solution();
    REQUIRE(sol);
    const QStringList legend = w.view().legendNames();
    INFO(legend.join(QStringLiteral(" | ")).toStdString());
    const QString leaving = formatClock(s.depart), arriving = formatClock(s.depart + sol.travelTime);
    CHECK(leaving == QStringLiteral("1:00"));
    CHECK(legend.contains(QStringLiteral("Extremals from A (leaving at %1)").arg(leaving)));
    CHECK(legend.contains(QStringLiteral("Wavefronts from A (leaving at %1)").arg(leaving)));
    CHECK(legend.contains(QStringLiteral("Extremals into B (arriving at %1)").arg(arriving)));
    CHECK(legend.contains(QStringLiteral("Isochrones of the time from A (leaving at %1)").arg(leaving)));
    CHECK(legend.contains(QStringLiteral("Pursuit (always point at B), leaving at %1").arg(leaving)));
    CHECK(legend.contains(
        QStringLiteral("Near-optimal corridor: not drawn for a wind that changes with time (the time to go to B depends on "
                       "when the airship is there)")));
    CHECK(w.view().timeScale()->visible());
    CHECK(w.view().timeScale()->axis()->label() == QStringLiteral("Time from A (h), leaving at %1").arg(leaving));
    // Computed, with the clock they are named for.
    CHECK_FALSE(w.doc().flights().fan.members.empty());
    CHECK_FALSE(w.doc().flights().fronts.empty());
    CHECK(w.doc().flights().depart == s.depart);
    REQUIRE(w.doc().flights().pursuit);
    CHECK(w.doc().flights().pursuit->path.size() > 1);
    CHECK_FALSE(w.doc().backwardFamily().members.empty());
    REQUIRE(w.doc().backwardResults().arrival);
    CHECK(*w.doc().backwardResults().arrival == Approx(s.depart + sol.travelTime).epsilon(1e-12));
    REQUIRE(w.doc().mapResults().map);
    CHECK(w.doc().mapResults().fromStart);
    CHECK_FALSE(w.doc().mapResults().isochrones.empty());
    CHECK(w.doc().theory().caustic);
    CHECK(w.doc().theory().cutLocus);
    CHECK(w.doc().theory().depart == s.depart);
    CHECK_FALSE(w.doc().corridor().corridor);

    // The results give the departure and the arrival on the wind's clock, the core's note, and
    // the baselines' times.
    const auto rows = resultRows(w.doc());
    const auto value = [&rows](const QString& name) {
        for (const auto& [n, v] : rows)
            if (n == name)
                return v;
        return QString();
    };
    CHECK(value(QStringLiteral("Departure")).contains(formatTime(s.depart)));
    CHECK(value(QStringLiteral("Departure")).contains(QStringLiteral("1:00")));
    CHECK(value(QStringLiteral("Arrival")).contains(formatTime(s.depart + sol.travelTime)));
    if (!sol.check.certified)
        CHECK(value(QStringLiteral("Global check")) == diagnosticText(sol.check.note()));
    CHECK_FALSE(value(QStringLiteral("Pursuit")).contains(QStringLiteral("changes with time")));
    CHECK_FALSE(value(QStringLiteral("Pursuit")).isEmpty());

    // A later departure: the overlays follow it.
    w.panel().departControl()->setValue(s.depart + 0.5);
    REQUIRE(w.doc().waitForIdle(300000));
    w.view().replot();
    CHECK(w.doc().flights().depart == Approx(s.depart + 0.5));
    CHECK(w.doc().mapResults().depart == Approx(s.depart + 0.5));
    CHECK(w.view().legendNames().contains(QStringLiteral("Wavefronts from A (leaving at %1)").arg(formatClock(s.depart + 0.5))));

    // Back to a steady wind: the steady names and the time to go to B.
    w.doc().setFieldName("vortex");
    REQUIRE(w.doc().waitForIdle(300000));
    w.view().replot();
    CHECK_FALSE(w.doc().timeVarying());
    CHECK(w.doc().flights().pursuit);
    CHECK_FALSE(w.doc().mapResults().fromStart);
    CHECK(w.view().legendNames().contains(QStringLiteral("Wavefronts from A")));
    CHECK(w.view().timeScale()->axis()->label() == QStringLiteral("Time to go (h)"));
    CHECK_FALSE(w.doc().backwardResults().arrival);
}

TEST_CASE("Clock: the clock's text, h:mm, and its reading", "[ui][clock][text]")
{
    CHECK(formatClock(0.0) == QStringLiteral("0:00"));
    CHECK(formatClock(1.5) == QStringLiteral("1:30"));
    CHECK(formatClock(-1.0 / 6.0) == QStringLiteral("-0:10"));
    CHECK(formatClock(26.0) == QStringLiteral("26:00"));
    CHECK(formatClock(7.38 / 60.0) == QStringLiteral("0:07.38"));
    CHECK(formatClock(59.9999 / 60.0) == QStringLiteral("1:00"));
    CHECK(parseClock(QStringLiteral("1:30")).value_or(kNaN) == Approx(1.5));
    CHECK(parseClock(QStringLiteral("-0:10")).value_or(kNaN) == Approx(-1.0 / 6.0));
    CHECK(parseClock(QStringLiteral("0:07.38")).value_or(kNaN) == Approx(7.38 / 60.0));
    CHECK(parseClock(QStringLiteral("2.25")).value_or(kNaN) == Approx(2.25));
    CHECK_FALSE(parseClock(QStringLiteral("0:60")));
    CHECK_FALSE(parseClock(QStringLiteral("1:-5")));
    CHECK_FALSE(parseClock(QStringLiteral("x")));
    CHECK_FALSE(parseClock(QStringLiteral("nan")));
    for (const double h : {0.0, 1.0 / 6.0, 2.5, -3.75, 100.0 + 1.0 / 3.0})
        CHECK(parseClock(formatClock(h)).value_or(kNaN) == Approx(h).margin(1e-4));
}
