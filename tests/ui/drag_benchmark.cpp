// ui_drag_bench: replays 200 mouse moves dragging A across a 1280 × 800 window on the offscreen
// platform with every overlay but the time-to-go map on, and prints the per-event time and where
// it is spent: the synchronous solve, the plane's overlay geometry, its label layout, its redraw,
// and the rest (the panels, the event itself). Background jobs (fan, wavefronts, baselines) keep
// running meanwhile, as they would for a user.
#include "zermelo/base/allocator.hpp"
#include "main_window.h"
#include "plane_view.h"
#include "settings.h"

#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

struct Stats {
    double median = 0, p95 = 0, max = 0;
};

Stats stats(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const auto at = [&v](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))]; };
    return {at(0.5), at(0.95), v.back()};
}

} // namespace

int main(int argc, char* argv[])
{
    zermelo::retainFreedMemory(); // as the app does
    if (!std::getenv("QT_QPA_PLATFORM"))
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("ZermeloNavigatorBench"));
    QTemporaryDir dir;
    zermelo::model::Settings::useStorageFile(dir.filePath(QStringLiteral("settings.ini")));

    using namespace zermelo;
    using namespace zermelo::model;
    using namespace zermelo::ui;
    MainWindow w;
    w.resize(1280, 800);
    w.show();
    w.resetToDefaultScenario();
    ScenarioDocument& doc = *w.document();
    Overlays o;
    o.quiver = o.windSpeed = o.fastRegion = o.otherExtremals = true;
    o.backwardFamily = o.forwardFan = o.wavefronts = o.baselines = true;
    o.caustic = o.cutLocus = o.corridor = true; // their jobs run in the background while A moves
    o.timeToGo = false;
    // --light: only the optimal path, to tell the overlays' share.
    if (QCoreApplication::arguments().contains(QStringLiteral("--light")))
        o = Overlays{};
    // --gyre: the double gyre, a wind that changes with time, leaving at 1:40, with the map (the
    // time from A) on too: every overlay computed with the clock (with --light, none; with
    // --no-map, all but the map, as for the steady winds).
    const bool gyre = QCoreApplication::arguments().contains(QStringLiteral("--gyre"));
    if (gyre) {
        ScenarioState s = ScenarioState::defaults();
        s.fieldName = "double-gyre";
        s.parameters = {{"A", 1.0}, {"eps", 0.25}, {"omega", 0.2 * kPi}, {"L", 1.0}};
        s.airspeed = 4.0;
        s.depart = 5.0 / 3.0;
        s.start = Vec2(0.3, 0.5);
        s.target = Vec2(1.7, 0.5);
        s.view = Box{-0.2, 2.2, -0.5, 1.5};
        o.timeToGo = !QCoreApplication::arguments().contains(QStringLiteral("--light"))
                   && !QCoreApplication::arguments().contains(QStringLiteral("--no-map"));
        s.overlays = o;
        doc.loadState(s, QStringLiteral("gyre"));
    }
    doc.setOverlays(o);
    // --field NAME: another preset (its parameters at their defaults), e.g. a steady wind whose
    // extremals are integrated, to compare with the double gyre.
    if (const qsizetype at = QCoreApplication::arguments().indexOf(QStringLiteral("--field")); at > 0)
        doc.setFieldName(QCoreApplication::arguments().value(at + 1).toStdString());
    doc.waitForIdle(120000);
    PlaneView& view = *w.planeView();
    // --plane-only hides the docks, to tell the plane view's share from the panels'.
    if (QCoreApplication::arguments().contains(QStringLiteral("--plane-only")))
        for (QDockWidget* dock : w.findChildren<QDockWidget*>())
            dock->hide();
    // --hide NAME hides one dock (scenarioDock, resultsDock, timePlotDock), to tell its share.
    const QStringList args = QCoreApplication::arguments();
    for (qsizetype i = args.indexOf(QStringLiteral("--hide")); i > 0 && i + 1 < args.size();
         i = args.indexOf(QStringLiteral("--hide"), i + 1))
        if (auto* dock = w.findChild<QDockWidget*>(args[i + 1]))
            dock->hide();
    view.setPlottingHint(QCP::phImmediateRefresh, true);
    view.replot();
    QApplication::processEvents();

    int events = 200;
    if (const int at = static_cast<int>(QCoreApplication::arguments().indexOf(QStringLiteral("--events"))); at > 0)
        events = std::max(10, QCoreApplication::arguments().value(at + 1).toInt());
    const QPoint a = view.pixelOf(doc.state().start);
    std::vector<double> total, solveOnly, geometry, labels, redraw, rest, redrawOnly;
    QElapsedTimer clock;
    const int undoBefore = doc.undoStack()->count();
    view.resetStages();
    PlaneView::Stages stagesDuring;
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, a);
    for (int k = 1; k <= events; ++k) {
        // A loop of radius 150 px through A and back, 200 events.
        const double phi = 2.0 * kPi * k / events;
        const QPoint p = a + QPoint(static_cast<int>(std::lround(150.0 * std::sin(phi))),
                                    static_cast<int>(std::lround(-150.0 * (1.0 - std::cos(phi)) * 0.5)));
        const qint64 solve0 = doc.solveNanoseconds();
        view.resetStages();
        clock.start();
        QTest::mouseMove(&view, p);
        QApplication::processEvents();
        const double ms = clock.nsecsElapsed() * 1e-6;
        const PlaneView::Stages& st = view.stages();
        const double solveMs = (doc.solveNanoseconds() - solve0) * 1e-6;
        total.push_back(ms);
        solveOnly.push_back(solveMs);
        geometry.push_back(st.geometry * 1e-6);
        labels.push_back(st.labels * 1e-6);
        redraw.push_back(st.redraw * 1e-6);
        rest.push_back(ms - solveMs - (st.geometry + st.redraw) * 1e-6);
        stagesDuring.fullRedraws += st.fullRedraws;
        stagesDuring.layerRedraws += st.layerRedraws;
    }
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, a);
    QElapsedTimer idle;
    idle.start();
    const int undoSteps = doc.undoStack()->count() - undoBefore;
    for (int k = 0; k < 50; ++k) {
        clock.start();
        view.replot(QCustomPlot::rpImmediateRefresh);
        redrawOnly.push_back(clock.nsecsElapsed() * 1e-6);
    }
    const bool settled = doc.waitForIdle(120000);
    const double idleMs = idle.nsecsElapsed() * 1e-6;

    const Stats t = stats(total), r = stats(redrawOnly);
    std::printf("ui_drag_bench: %d mouse moves dragging A, window 1280x800, offscreen, overlays: %s%s\n", events,
                QCoreApplication::arguments().contains(QStringLiteral("--light")) ? "the optimal path only"
                : gyre                                                            ? "all, in the double gyre (a wind in time)"
                                                                                  : "all but the map",
                QCoreApplication::arguments().contains(QStringLiteral("--plane-only")) ? ", docks hidden" : "");
    std::printf("  per event: median %.2f ms, p95 %.2f ms, max %.2f ms\n", t.median, t.p95, t.max);
    const std::pair<const char*, std::vector<double>*> stages[] = {{"solve (closed form, on the GUI thread)", &solveOnly},
                                                                   {"overlay geometry", &geometry},
                                                                   {"label layout (within the redraw)", &labels},
                                                                   {"redraw of the plane", &redraw},
                                                                   {"the rest (panels, heading plot, event)", &rest}};
    for (const auto& [name, values] : stages) {
        const Stats s = stats(*values);
        std::printf("    %-40s median %6.3f ms, p95 %6.3f ms\n", name, s.median, s.p95);
    }
    std::printf("  a full redraw alone: median %.2f ms, p95 %.2f ms\n", r.median, r.p95);
    std::printf("  redraws during the drag: %d of the moving layer only, %d full\n", stagesDuring.layerRedraws,
                stagesDuring.fullRedraws);
    std::printf("  undo steps after the drag: %d (expected 1)\n", undoSteps);
    std::printf("  from the release to the background jobs' end (the 50 redraws above included): %.0f ms%s\n", idleMs,
                settled ? "" : " (not idle after 120 s)");
    // The goal of a drag with the caustic, the cut locus and the corridor on (README, Benchmarks).
    constexpr double kGoalMs = 16.0;
    std::printf("  goal: median <= %.0f ms: %s\n", kGoalMs, t.median <= kGoalMs ? "met" : "NOT met");
    return t.median <= kGoalMs && undoSteps == 1 ? 0 : 1;
}
