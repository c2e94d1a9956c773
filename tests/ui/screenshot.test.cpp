// Not a test: renders the window and the view to PNGs for a person to look at (and the README's
// screenshot). Run explicitly: ui_tests "[.screenshot]"; files go to $ZERMELO_SCREENSHOT_DIR or /tmp.
#include "main_window.h"

#include "language.h"
#include "plane_view.h"
#include "test_support.h"
#include "time_plot.h"

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QTest>

#include <catch2/catch.hpp>

using namespace zermelo;
using namespace zermelo::model;
using namespace zermelo::ui;

namespace {

QString outDir()
{
    const QByteArray env = qgetenv("ZERMELO_SCREENSHOT_DIR");
    return env.isEmpty() ? QStringLiteral("/tmp") : QString::fromLocal8Bit(env);
}

void save(MainWindow& w, const QString& name)
{
    w.document()->waitForIdle(120000);
    QTest::qWait(50);
    const QString path = QDir(outDir()).filePath(name);
    REQUIRE(w.grab().save(path));
    WARN("wrote " << path.toStdString());
}

} // namespace

TEST_CASE("Screenshots of the window", "[.screenshot]")
{
    ui::test::IsolatedSettings settings;
    MainWindow w;
    w.resize(1600, 1000);
    w.show();
    w.resetToDefaultScenario();
    save(w, QStringLiteral("zermelo-default.png"));

    Overlays o = w.document()->state().overlays;
    o.backwardFamily = true;
    o.wavefronts = true;
    w.document()->setOverlays(o);
    w.planeView()->setAnimationTime(0.55 * w.document()->solution().travelTime);
    save(w, QStringLiteral("zermelo-overlays.png"));
    w.planeView()->setAnimationTime(std::nullopt);

    o.backwardFamily = false;
    o.wavefronts = false;
    o.forwardFan = true;
    o.timeToGo = true;
    w.document()->setOverlays(o);
    save(w, QStringLiteral("zermelo-map.png"));

    for (const char* id : {"experiment_shear-h1-quadrants", "experiment_shear-h0.1-x-axis", "experiment_uniform-unreachable",
                           "experiment_vortex", "experiment_jet"}) {
        auto* a = w.findChild<QAction*>(QString::fromLatin1(id));
        REQUIRE(a);
        a->trigger();
        save(w, QStringLiteral("zermelo-%1.png").arg(QString::fromLatin1(id).mid(11)));
    }
    w.setPresentationMode(true);
    w.resetToDefaultScenario();
    save(w, QStringLiteral("zermelo-presentation.png"));
}

// For the projector: the window full screen in presentation mode (and in the plain mode) on the
// screen it runs on, in English and in Czech. Run under a screen of the size to look at, e.g.
//   xvfb-run -s "-screen 0 1024x768x24" env QT_QPA_PLATFORM=xcb ui_tests "[.screenshot-projector]"
// writes projector-<width>x<height>-<en|cs>-<presentation|plain>-<scenario>.png.
TEST_CASE("Screenshots for the projector", "[.screenshot-projector]")
{
    ui::test::IsolatedSettings settings;
    for (const Language language : {Language::English, Language::Czech}) {
        REQUIRE(applyLanguage(language));
        MainWindow w;
        w.show();
        for (const bool presentation : {true, false}) {
            auto* f5 = w.findChild<QAction*>(QStringLiteral("presentationMode"));
            REQUIRE(f5);
            if (f5->isChecked() != presentation)
                f5->trigger();
            // Without a window manager (xvfb) full screen and maximised are only asked for: the
            // window takes the whole screen itself.
            w.setGeometry(w.screen()->geometry());
            QTest::qWait(300);
            const QSize screen = w.size();
            const QString prefix = QStringLiteral("projector-%1x%2-%3-%4-")
                                       .arg(screen.width())
                                       .arg(screen.height())
                                       .arg(languageCode(language), QLatin1String(presentation ? "presentation" : "plain"));
            w.resetToDefaultScenario();
            save(w, prefix + QStringLiteral("default.png"));
            // The scenario's controls scrolled to their end: the overlays and the wavefront times.
            if (auto* scroll = w.findChild<QScrollArea*>(QStringLiteral("scenarioScroll"))) {
                scroll->verticalScrollBar()->setValue(scroll->verticalScrollBar()->maximum());
                save(w, prefix + QStringLiteral("default-scrolled.png"));
                scroll->verticalScrollBar()->setValue(0);
            }
            // In the narrow layout the other panels are tabs of the side bar: each one shown.
            for (const char* dock : {"resultsDock", "timePlotDock"}) {
                auto* d = w.findChild<QDockWidget*>(QLatin1String(dock));
                REQUIRE(d);
                d->raise();
                QTest::qWait(300);
                save(w, prefix + QStringLiteral("default-%1.png").arg(QLatin1String(dock)));
            }
            w.findChild<QDockWidget*>(QStringLiteral("scenarioDock"))->raise();
            for (const char* id : {"experiment_shear-h0.1-quadrants", "experiment_uniform-unreachable", "experiment_vortex-caustic",
                                   "experiment_double-gyre-later", "experiment_sea-breeze"}) {
                auto* a = w.findChild<QAction*>(QLatin1String(id));
                REQUIRE(a);
                a->trigger();
                save(w, prefix + QLatin1String(id).mid(11) + QStringLiteral(".png"));
            }
            REQUIRE(w.openScenarioFile(QStringLiteral(":/scenarios/jet.json")));
            save(w, prefix + QStringLiteral("jet.png"));
        }
    }
    applyLanguage(Language::English);
}

// Two no-fly zones (a disk and a non-convex polygon) on the default shear scenario, the polygon
// selected with its handles, in both themes; run like the projector's screenshots with
// "[.screenshot-zones]": writes zones-<width>x<height>-<presentation|plain>.png, the same with the
// fan from A and its wavefronts zones-<width>x<height>-fronts-<presentation|plain>.png and, from the
// plain theme, its exports zones-<width>x<height>-export.{png,svg,pdf}.
TEST_CASE("Screenshots of no-fly zones", "[.screenshot-zones]")
{
    ui::test::IsolatedSettings settings;
    MainWindow w;
    w.show();
    Obstacles zones;
    zones.shapes.push_back(CircleZone{Vec2(-1.0, -0.1), 0.45});
    zones.shapes.push_back(PolygonZone{{Vec2(0.5, 0.6), Vec2(1.9, 0.5), Vec2(2.0, 1.9), Vec2(1.4, 1.0), Vec2(0.6, 1.7)}});
    for (const bool presentation : {true, false}) {
        auto* f5 = w.findChild<QAction*>(QStringLiteral("presentationMode"));
        REQUIRE(f5);
        if (f5->isChecked() != presentation)
            f5->trigger();
        w.setGeometry(w.screen()->geometry());
        QTest::qWait(300);
        const QSize screen = w.size();
        const QString prefix = QStringLiteral("zones-%1x%2-").arg(screen.width()).arg(screen.height());
        w.resetToDefaultScenario();
        REQUIRE_FALSE(w.document()->setObstacles(zones, QStringLiteral("zones")));
        w.planeView()->selectZone(1);
        save(w, prefix + QLatin1String(presentation ? "presentation.png" : "plain.png"));
        {
            // The fan from A and its wavefronts, with the fans that go round the zones dotted.
            Overlays ov = w.document()->state().overlays;
            ov.forwardFan = ov.wavefronts = true;
            w.document()->setOverlays(ov);
            save(w, prefix + QLatin1String(presentation ? "fronts-presentation.png" : "fronts-plain.png"));
            ov.forwardFan = ov.wavefronts = false;
            w.document()->setOverlays(ov);
        }
        if (!presentation) {
            QString error;
            for (const char* format : {"png", "svg", "pdf"})
                REQUIRE(w.exportView(QDir(outDir()).filePath(prefix + QStringLiteral("export.") + QLatin1String(format)),
                                     QSize(900, 700), &error));
            // A polygon being drawn, the mouse at its next corner.
            PlaneView& view = *w.planeView();
            view.addPolygonZoneAction()->trigger();
            for (const Vec2& c : {Vec2(-2.2, -1.2), Vec2(-1.2, -1.9), Vec2(-0.6, -1.3)})
                QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, view.pixelOf(c));
            QTest::mouseMove(&view, view.pixelOf(Vec2(-1.3, -0.8)));
            save(w, prefix + QStringLiteral("drawing.png"));
            view.cancelPolygonZone();
            // A circle being drawn: pressed at its centre, the mouse held at its rim.
            view.drawCircleZoneAction()->trigger();
            const QPoint centre = view.pixelOf(Vec2(-1.6, -1.5));
            QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, centre);
            QTest::mouseMove(&view, centre + QPoint(40, -25));
            save(w, prefix + QStringLiteral("drawing-circle.png"));
            QTest::keyClick(&view, Qt::Key_Escape);
            QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, centre + QPoint(40, -25));
            // The disk over A: the scenario is refused as the core refuses it.
            Obstacles over = zones;
            over.shapes[0] = CircleZone{Vec2(-1.8, 0.7), 0.45};
            REQUIRE_FALSE(w.document()->setObstacles(over, QStringLiteral("zones")));
            save(w, prefix + QStringLiteral("start-inside.png"));
        }
    }
}

TEST_CASE("Screenshot of the heading plot in the side bar", "[.screenshot-plot]")
{
    ui::test::IsolatedSettings settings;
    MainWindow w;
    w.setPresentationMode(true);
    w.resize(1024, 768);
    w.show();
    w.resetToDefaultScenario();
    w.findChild<QDockWidget*>(QStringLiteral("timePlotDock"))->raise();
    QTest::qWait(300);
    w.document()->waitForIdle(120000);
    w.timePlot()->replot();
    REQUIRE(w.timePlot()->grab().save(QDir(outDir()).filePath(QStringLiteral("plot.png"))));
}

TEST_CASE("Screenshots of the overlays in a wind that changes with time", "[.screenshot-time]")
{
    ui::test::IsolatedSettings settings;
    MainWindow w;
    w.resize(1024, 768);
    w.show();
    w.resetToDefaultScenario();
    ScenarioState s = ui::test::doubleGyreState(5.0 / 3.0);
    s.overlays.forwardFan = s.overlays.wavefronts = s.overlays.baselines = true;
    w.document()->loadState(s, QStringLiteral("gyre"));
    save(w, QStringLiteral("zermelo-time-fan.png"));
    s.overlays = ScenarioState::defaults().overlays;
    s.overlays.backwardFamily = s.overlays.timeToGo = s.overlays.caustic = s.overlays.cutLocus = s.overlays.corridor = true;
    w.document()->loadState(s, QStringLiteral("gyre"));
    save(w, QStringLiteral("zermelo-time-map.png"));
}
