// ui_drag_bench: replays 200 mouse moves dragging A across a 1280 × 800 window on the offscreen
// platform with every overlay but the time-to-go map on, and prints the per-event time and where
// it is spent: the synchronous solve, the plane's overlay geometry, its label layout, its redraw,
// and the rest (the panels, the event itself). Background jobs (the solve where the wind has no
// closed form, fan, wavefronts, baselines) keep running meanwhile, as they would for a user.
// Besides the default scenario (the linear shear's closed form), --wind double-gyre, --wind
// moving-vortex (winds that change with time) and --wind jet --map (the time-to-go map on) drag A
// in other winds, and --all runs the four one after the other. --drag-b drags B instead (the
// time-to-go map, when on, is then computed again in the background for every move: a coarser fan
// during the drag, the full one on release); it also counts the maps that arrived during the drag.
#include "zermelo/base/allocator.hpp"
#include <sys/resource.h>
#include "main_window.h"
#include "plane_view.h"
#include "settings.h"

#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <vector>

namespace {

using namespace zermelo;
using namespace zermelo::model;
using namespace zermelo::ui;

struct Stats {
    double mean = 0, median = 0, p95 = 0, max = 0;
};

Stats stats(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const auto at = [&v](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))]; };
    return {std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()), at(0.5), at(0.95), v.back()};
}

/// One scenario to drag A in: its wind and flight, and whether the time-to-go map is on.
struct DragScenario {
    const char* name;
    const char* description;
    ScenarioState state;
};

DragScenario dragScenario(const QString& wind, bool map)
{
    ScenarioState s = ScenarioState::defaults();
    DragScenario d{"default", "linear shear h = 1, V = 10 (closed form, solved on the GUI thread)", s};
    if (wind == QStringLiteral("double-gyre")) {
        // The flight of the solver benchmark's BM_ShootingDoubleGyre.
        s.fieldName = "double-gyre";
        s.parameters = {{"A", 1.0}, {"eps", 0.25}, {"omega", 0.2 * kPi}, {"L", 1.0}};
        s.airspeed = 5.0;
        s.depart = 1.0;
        s.start = {0.3, 0.4};
        s.target = {1.7, 0.6};
        s.view = {-0.1, 2.1, -0.3, 1.3}; // the library's double gyre's
        d = {"double-gyre", "double gyre A = 1, eps = 0.25, omega = 0.2 pi, V = 5, departing at 1 h (in time: solved in the background)", s};
    } else if (wind == QStringLiteral("moving-vortex")) {
        s.fieldName = "moving-vortex";
        s.parameters = {{"k", 20.0}, {"r0", 1.0}, {"cx", 0.5}, {"cy", 0.5}, {"vx", -2.0}, {"vy", 0.0}};
        s.airspeed = 10.0;
        s.start = {1.8, 1.2};
        s.target = {0.0, 0.0};
        d = {"moving-vortex", "drifting vortex k = 20, r0 = 1, drift (-2, 0), V = 10 (in time: solved in the background)", s};
    } else if (wind == QStringLiteral("jet")) {
        s.fieldName = "jet";
        s.parameters = {{"U", 8.0}, {"L", 1.0}};
        s.airspeed = 10.0;
        s.start = {-2.0, 1.2};
        s.target = {0.0, 0.0};
        d = {"jet", "jet U = 8, L = 1, V = 10 (stationary: solved in the background)", s};
    }
    if (map) {
        d.name = wind == QStringLiteral("jet") ? "jet-map" : "map";
        d.description = wind == QStringLiteral("jet") ? "jet U = 8, L = 1, V = 10 with the time-to-go map on" : "with the time-to-go map on";
    }
    return d;
}

/// The solutions that arrived (not the "solving" ones) while it lives.
class AnswerCounter {
public:
    explicit AnswerCounter(ScenarioDocument& doc)
    {
        m_connection = QObject::connect(&doc, &ScenarioDocument::solutionChanged, [this, &doc] { m_answers += !doc.solving(); });
    }
    ~AnswerCounter() { QObject::disconnect(m_connection); }
    int answers() const { return m_answers; }

private:
    QMetaObject::Connection m_connection;
    int m_answers = 0;
};

/// Waits (without spinning) until the document has its solution; the milliseconds waited.
double waitForSolution(ScenarioDocument& doc)
{
    QElapsedTimer clock;
    clock.start();
    if (doc.solving()) {
        QEventLoop loop;
        QObject::connect(&doc, &ScenarioDocument::solutionChanged, &loop, [&] {
            if (!doc.solving())
                loop.quit();
        });
        QTimer::singleShot(120000, &loop, &QEventLoop::quit);
        loop.exec();
    }
    return clock.nsecsElapsed() * 1e-6;
}

/// Drags A once round its loop in the scenario and prints what it measured; true when the goal
/// (median ≤ 16 ms per event) is met and the drag is one undo step.
bool runDrag(MainWindow& w, const DragScenario& sc, Overlays o, int events, const char* overlaysText)
{
    ScenarioDocument& doc = *w.document();
    o.timeToGo = sc.state.overlays.timeToGo;
    ScenarioState state = sc.state;
    state.overlays = o;
    doc.loadState(state, QStringLiteral("benchmark"));
    doc.waitForIdle(120000);
    PlaneView& view = *w.planeView();
    view.setPlottingHint(QCP::phImmediateRefresh, true);
    view.replot();
    QApplication::processEvents();

    const bool dragB = QCoreApplication::arguments().contains(QStringLiteral("--drag-b"));
    const QPoint a = view.pixelOf(dragB ? doc.state().target : doc.state().start);
    // The maps that arrived while the drag went on (a drag of B computes one per move, cancelled
    // by the next unless it is done first).
    int mapsDuring = 0;
    bool counting = true;
    quint64 lastMap = doc.revisions().map;
    const QMetaObject::Connection mapCount = QObject::connect(&doc, &ScenarioDocument::overlaysChanged, [&] {
        if (counting && doc.revisions().map != lastMap && doc.mapResults().map)
            ++mapsDuring;
        lastMap = doc.revisions().map;
    });
    std::vector<double> total, solveOnly, geometry, labels, redraw, rest, redrawOnly;
    QElapsedTimer clock;
    const int undoBefore = doc.undoStack()->count();
    view.resetStages();
    PlaneView::Stages stagesDuring;
    AnswerCounter counter(doc);
    const auto threadCpuMs = [] {
        rusage u{};
        getrusage(RUSAGE_THREAD, &u);
        return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
    };
    const double cpu0 = threadCpuMs();
    QElapsedTimer wall;
    wall.start();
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
    const double guiCpu = threadCpuMs() - cpu0, guiWall = wall.nsecsElapsed() * 1e-6;
    const int answersDuring = counter.answers();
    counting = false;
    QObject::disconnect(mapCount);
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, a);
    const double answerAfter = waitForSolution(doc);
    QElapsedTimer idle;
    idle.start();
    doc.waitForIdle(120000);
    const double idleAfter = idle.nsecsElapsed() * 1e-6;
    const int undoSteps = doc.undoStack()->count() - undoBefore;
    for (int k = 0; k < 50; ++k) {
        clock.start();
        view.replot(QCustomPlot::rpImmediateRefresh);
        redrawOnly.push_back(clock.nsecsElapsed() * 1e-6);
    }
    doc.waitForIdle(120000);

    const Stats t = stats(total), r = stats(redrawOnly);
    std::printf("ui_drag_bench: %d mouse moves dragging %s, window 1280x800, offscreen, overlays: %s%s\n", events, dragB ? "B" : "A", overlaysText,
                QCoreApplication::arguments().contains(QStringLiteral("--plane-only")) ? ", docks hidden" : "");
    std::printf("  scenario %s: %s\n", sc.name, sc.description);
    std::printf("  per event: mean %.2f ms, median %.2f ms, p95 %.2f ms, max %.2f ms\n", t.mean, t.median, t.p95, t.max);
    std::printf("  the GUI thread's own processor time: %.2f ms per event (%.0f %% of the drag's wall time)\n", guiCpu / events,
                100.0 * guiCpu / guiWall);
    const std::pair<const char*, std::vector<double>*> stages[] = {{"solve on the GUI thread (closed forms)", &solveOnly},
                                                                   {"overlay geometry", &geometry},
                                                                   {"label layout (within the redraw)", &labels},
                                                                   {"redraw of the plane", &redraw},
                                                                   {"the rest (panels, heading plot, event)", &rest}};
    for (const auto& [name, values] : stages) {
        const Stats s = stats(*values);
        std::printf("    %-40s mean %6.3f ms, median %6.3f ms, p95 %6.3f ms\n", name, s.mean, s.median, s.p95);
    }
    std::printf("  a full redraw alone: median %.2f ms, p95 %.2f ms\n", r.median, r.p95);
    std::printf("  redraws during the drag: %d of the moving layer only, %d full\n", stagesDuring.layerRedraws,
                stagesDuring.fullRedraws);
    std::printf("  solutions that arrived during the drag: %d of %d moves; after the release the solution took %.1f ms more\n",
                answersDuring, events, answerAfter);
    if (o.timeToGo)
        std::printf("  time-to-go maps that arrived during the drag: %d; after the release every overlay was done %.1f ms later\n",
                    mapsDuring, answerAfter + idleAfter);
    std::printf("  undo steps after the drag: %d (expected 1)\n", undoSteps);
    // The goal of a drag with the caustic, the cut locus and the corridor on (README, Benchmarks).
    constexpr double kGoalMs = 16.0;
    std::printf("  goal: median <= %.0f ms: %s\n", kGoalMs, t.median <= kGoalMs ? "met" : "NOT met");
    return t.median <= kGoalMs && undoSteps == 1;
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

    MainWindow w;
    w.resize(1280, 800);
    w.show();
    w.resetToDefaultScenario();
    ScenarioDocument& doc = *w.document();
    const QStringList args = QCoreApplication::arguments();
    Overlays o;
    o.quiver = o.windSpeed = o.fastRegion = o.otherExtremals = true;
    o.backwardFamily = o.forwardFan = o.wavefronts = o.baselines = true;
    o.caustic = o.cutLocus = o.corridor = true; // their jobs run in the background while A moves
    o.timeToGo = false;
    // --light: only the optimal path, to tell the overlays' share.
    const bool light = args.contains(QStringLiteral("--light"));
    if (light)
        o = Overlays{};
    doc.setOverlays(o);
    doc.waitForIdle(120000);
    // --plane-only hides the docks, to tell the plane view's share from the panels'.
    if (args.contains(QStringLiteral("--plane-only")))
        for (QDockWidget* dock : w.findChildren<QDockWidget*>())
            dock->hide();
    // --hide NAME hides one dock (scenarioDock, resultsDock, timePlotDock), to tell its share.
    for (qsizetype i = args.indexOf(QStringLiteral("--hide")); i > 0 && i + 1 < args.size(); i = args.indexOf(QStringLiteral("--hide"), i + 1))
        if (auto* dock = w.findChild<QDockWidget*>(args[i + 1]))
            dock->hide();

    int events = 200;
    if (const int at = static_cast<int>(args.indexOf(QStringLiteral("--events"))); at > 0)
        events = std::max(10, args.value(at + 1).toInt());
    // --wind NAME (double-gyre, moving-vortex, jet) drags in that wind; --map turns the time-to-go
    // map on; --all runs the default, the double gyre, the drifting vortex and the jet with the map.
    std::vector<DragScenario> scenarios;
    if (args.contains(QStringLiteral("--all"))) {
        scenarios = {dragScenario(QString(), false), dragScenario(QStringLiteral("double-gyre"), false),
                     dragScenario(QStringLiteral("moving-vortex"), false), dragScenario(QStringLiteral("jet"), true)};
    } else {
        const qsizetype at = args.indexOf(QStringLiteral("--wind"));
        const QString wind = at > 0 ? args.value(at + 1) : QString();
        if (!wind.isEmpty() && wind != QStringLiteral("double-gyre") && wind != QStringLiteral("moving-vortex") && wind != QStringLiteral("jet")) {
            std::fprintf(stderr, "ui_drag_bench: --wind takes double-gyre, moving-vortex or jet, not \"%s\"\n", qPrintable(wind));
            return 2;
        }
        scenarios = {dragScenario(wind, args.contains(QStringLiteral("--map")))};
    }
    for (DragScenario& sc : scenarios)
        sc.state.overlays.timeToGo = args.contains(QStringLiteral("--map")) || QByteArray(sc.name).endsWith("map");
    bool ok = true;
    for (const DragScenario& sc : scenarios) {
        const char* text = light ? "the optimal path only" : sc.state.overlays.timeToGo ? "all, the map included" : "all but the map";
        ok = runDrag(w, sc, o, events, text) && ok;
    }
    return ok ? 0 : 1;
}
