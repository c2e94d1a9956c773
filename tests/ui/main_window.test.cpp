#include "main_window.h"

#include "control_panel.h"
#include "csv_export.h"
#include "experiments.h"
#include "plane_view.h"
#include "results_panel.h"
#include "slider_spin.h"
#include "test_support.h"
#include "time_plot.h"

#include <zermelo/search/solver.hpp>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFontInfo>
#include <QImage>
#include <QScrollArea>
#include <QTest>
#include <QTextStream>
#include <QXmlStreamReader>

#include <catch2/catch.hpp>

#include <algorithm>

using namespace zermelo;
using namespace zermelo::model;
using namespace zermelo::ui;

namespace {

using Window = ui::test::WindowFixture;

std::vector<std::vector<double>> readCsv(const QString& path, QStringList* header)
{
    QFile f(path);
    REQUIRE(f.open(QIODevice::ReadOnly | QIODevice::Text));
    QTextStream in(&f);
    *header = in.readLine().split(',');
    std::vector<std::vector<double>> rows;
    while (!in.atEnd()) {
        const QStringList cells = in.readLine().split(',');
        std::vector<double> row;
        for (const QString& c : cells) {
            bool ok = false;
            row.push_back(c.toDouble(&ok));
            REQUIRE(ok);
        }
        REQUIRE(row.size() == static_cast<std::size_t>(header->size()));
        rows.push_back(row);
    }
    return rows;
}

} // namespace

TEST_CASE("MainWindow: dragging A with the mouse moves A, re-solves, and is one undo step", "[ui][window][drag]")
{
    Window w;
    const Vec2 a0 = w.doc().state().start;
    const double t0 = w.doc().solution().travelTime;
    const int steps0 = w.doc().undoStack()->count();
    const QPoint from = w.view().pixelOf(a0);
    REQUIRE(w.view().rect().contains(from));

    const QPoint to = from + QPoint(150, 90);
    QTest::mousePress(&w.view(), Qt::LeftButton, Qt::NoModifier, from);
    double lastT = t0;
    int changes = 0;
    for (int k = 1; k <= 12; ++k) {
        QTest::mouseMove(&w.view(), from + (to - from) * k / 12);
        // The solution follows during the drag, not only on release.
        const double t = w.doc().solution().travelTime;
        if (std::abs(t - lastT) > 1e-9)
            ++changes;
        lastT = t;
        CHECK(w.doc().solution().best()->path.front().x == Approx(w.doc().state().start.x()).margin(1e-9));
    }
    QTest::mouseRelease(&w.view(), Qt::LeftButton, Qt::NoModifier, to);
    CHECK(changes >= 10);

    const Vec2 expected = w.view().coordOf(QPointF(to));
    CHECK(w.doc().state().start.x() == Approx(expected.x()).margin(1e-9));
    CHECK(w.doc().state().start.y() == Approx(expected.y()).margin(1e-9));
    CHECK(w.doc().state().start.x() > a0.x() + 0.3);
    REQUIRE(w.doc().solution());
    CHECK(std::abs(w.doc().solution().travelTime - t0) > 1e-3);
    // The view's path is the new one.
    CHECK(w.view().optimalPathPoints() == static_cast<int>(w.doc().solution().best()->path.size()));
    // The numeric entry follows.
    CHECK(w.window.controlPanel()->startX()->value() == Approx(expected.x()).margin(1e-3));

    CHECK(w.doc().undoStack()->count() == steps0 + 1);
    w.doc().undoStack()->undo();
    CHECK(w.doc().state().start.x() == Approx(a0.x()));
    CHECK(w.doc().solution().travelTime == Approx(t0));
    w.doc().undoStack()->redo();
    CHECK(w.doc().state().start.x() == Approx(expected.x()).margin(1e-9));

    // Dragging the background pans instead and does not move A.
    const Vec2 a1 = w.doc().state().start;
    const QPoint empty = w.view().pixelOf(Vec2(-2.0, -2.0));
    QTest::mousePress(&w.view(), Qt::LeftButton, Qt::NoModifier, empty);
    QTest::mouseMove(&w.view(), empty + QPoint(40, 0));
    QTest::mouseRelease(&w.view(), Qt::LeftButton, Qt::NoModifier, empty + QPoint(40, 0));
    CHECK(w.doc().state().start.x() == Approx(a1.x()));
}

TEST_CASE("MainWindow: a drag in the double gyre's view redraws only the moving layer, at equal scales", "[ui][window][drag]")
{
    // The library's double gyre with the drag benchmark's flight and overlays: the fitted ranges
    // gave labels whose width changed the plane's rectangle, to which the next frame fitted the
    // ranges again, and back: every frame of a drag was a full redraw. The frames of the drag are
    // the moving layer's again (the first may be full: the previous path appears), and x and y
    // keep their scales within the labels' width.
    Window w;
    const auto all = experiments();
    const auto gyre = std::find_if(all.begin(), all.end(), [](const Experiment& e) { return e.state.fieldName == "double-gyre"; });
    REQUIRE(gyre != all.end());
    ScenarioState state = gyre->state;
    state.airspeed = 5.0; // the flight of the drag benchmark (and of the solver's)
    state.depart = 1.0;
    state.start = {0.3, 0.4};
    state.target = {1.7, 0.6};
    Overlays& o = state.overlays; // every overlay but the map, as the drag benchmark has them
    o.quiver = o.windSpeed = o.fastRegion = o.otherExtremals = o.backwardFamily = o.forwardFan = o.wavefronts = true;
    o.baselines = o.caustic = o.cutLocus = o.corridor = true;
    w.doc().loadState(state, gyre->title);
    REQUIRE(w.doc().waitForIdle(60000));
    PlaneView& view = w.view();
    view.setPlottingHint(QCP::phImmediateRefresh, true); // as the benchmark draws
    view.replot();
    QApplication::processEvents();
    const QPoint from = view.pixelOf(w.doc().state().start);
    REQUIRE(view.rect().contains(from));
    view.resetStages();
    int full = 0, layer = 0;
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, from);
    for (int k = 1; k <= 8; ++k) {
        QTest::mouseMove(&view, from + QPoint(6 * k, -3 * k));
        QApplication::processEvents();
        full += view.stages().fullRedraws;
        layer += view.stages().layerRedraws;
        view.resetStages();
    }
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, from + QPoint(48, -24));
    CHECK(full + layer >= 8);
    CHECK(full <= 1);
    const QRect r = view.axisRect()->rect();
    const double sx = view.xAxis->range().size() / r.width(), sy = view.yAxis->range().size() / r.height();
    CHECK(std::abs(sx - sy) <= 0.03 * std::max(sx, sy));
    REQUIRE(w.doc().waitForIdle(60000));
}

TEST_CASE("MainWindow: dragging B moves the target", "[ui][window][drag]")
{
    Window w;
    const QPoint from = w.view().pixelOf(w.doc().state().target);
    const QPoint to = from + QPoint(50, 0);
    QTest::mousePress(&w.view(), Qt::LeftButton, Qt::NoModifier, from);
    QTest::mouseMove(&w.view(), from + QPoint(25, 0));
    QTest::mouseMove(&w.view(), to);
    QTest::mouseRelease(&w.view(), Qt::LeftButton, Qt::NoModifier, to);
    CHECK(w.doc().state().target.x() > 0.1);
    CHECK(w.doc().state().target.y() == Approx(0.0).margin(1e-9));
    REQUIRE(w.doc().solution());
    const auto& path = w.doc().solution().best()->path;
    CHECK((path.back().position() - w.doc().state().target).norm() < 1e-6);
}

TEST_CASE("MainWindow: V and h through the widgets", "[ui][window][controls]")
{
    Window w;
    ControlPanel& panel = *w.window.controlPanel();
    const double t10 = w.doc().solution().travelTime;

    panel.airspeedControl()->spinBox()->setValue(25.0);
    CHECK(w.doc().state().airspeed == Approx(25.0));
    CHECK(w.doc().solution().travelTime == Approx(t10 * 10.0 / 25.0).epsilon(1e-7));

    // The slider sweeps V too, and a slider drag is one undo step.
    const int steps = w.doc().undoStack()->count();
    QSlider* slider = panel.airspeedControl()->slider();
    slider->setSliderDown(true);
    emit slider->sliderPressed();
    for (int pos : {100, 200, 300})
        slider->setValue(pos);
    slider->setSliderDown(false);
    emit slider->sliderReleased();
    CHECK(w.doc().undoStack()->count() == steps + 1);
    const double v = w.doc().state().airspeed;
    CHECK(v == Approx(panel.airspeedControl()->value()));
    CHECK(w.doc().solution().travelTime == Approx(t10 * 10.0 / v).epsilon(1e-7));

    // A very long shear length makes the wind negligible: T → |A − B| / V.
    SliderSpin* h = panel.parameterControl("h");
    REQUIRE(h);
    h->spinBox()->setValue(5000.0);
    CHECK(w.doc().state().parameters.at("h") == Approx(5000.0));
    CHECK(w.doc().solution().travelTime == Approx(w.doc().state().start.norm() / v).epsilon(1e-3));

    // Numeric entry of A.
    panel.startX()->setValue(-1.0);
    panel.startY()->setValue(0.0);
    CHECK(w.doc().state().start.x() == Approx(-1.0));
    CHECK(w.doc().solution().travelTime == Approx(1.0 / v).epsilon(1e-3));
}

TEST_CASE("MainWindow: an unreachable start shows a message and no path", "[ui][window][failure]")
{
    Window w;
    ControlPanel& panel = *w.window.controlPanel();
    REQUIRE(w.view().optimalPathPoints() > 0);
    REQUIRE_FALSE(w.view().messageShown());
    QComboBox* combo = panel.fieldCombo();
    combo->setCurrentIndex(combo->findData(QStringLiteral("uniform")));
    REQUIRE(w.doc().state().fieldName == "uniform");
    REQUIRE(panel.parameterControl("u0"));
    panel.parameterControl("u0")->spinBox()->setValue(15.0);
    panel.parameterControl("v0")->spinBox()->setValue(0.0);
    panel.airspeedControl()->spinBox()->setValue(10.0);
    panel.startX()->setValue(2.0);
    panel.startY()->setValue(0.5);
    REQUIRE(w.doc().waitForIdle());

    CHECK(w.doc().solution().status == SolveStatus::Unreachable);
    CHECK(w.view().messageShown());
    CHECK(w.view().messageText().contains(QStringLiteral("cannot reach")));
    CHECK(w.view().optimalPathPoints() == 0);
    CHECK(w.window.timePlot()->headingPoints() == 0);
    CHECK(w.window.solutionSummary().contains(QStringLiteral("unreachable")));
    QString error;
    CHECK_FALSE(writePathCsv(w.doc(), w.settings.path("none.csv"), &error));
    CHECK_FALSE(error.isEmpty());

    // Moving A upwind makes it reachable again and clears the message.
    panel.startX()->setValue(-2.0);
    CHECK(w.doc().solution());
    CHECK_FALSE(w.view().messageShown());
    CHECK(w.view().optimalPathPoints() > 0);
    CHECK(w.doc().solution().travelTime == Approx(uniformWindTime(Vec2(-2.0, 0.5), Vec2(0, 0), 10.0, Vec2(15, 0))).epsilon(1e-9));
}

TEST_CASE("MainWindow: exports", "[ui][window][export]")
{
    Window w;
    Overlays o = w.doc().state().overlays;
    o.backwardFamily = o.forwardFan = o.wavefronts = true;
    w.doc().setOverlays(o);
    REQUIRE(w.doc().waitForIdle(120000));

    SECTION("PNG decodes at the asked size")
    {
        const QString path = w.settings.path("view.png");
        QString error;
        REQUIRE(w.window.exportView(path, QSize(900, 640), &error));
        const QImage image(path);
        CHECK(image.size() == QSize(900, 640));
        // Not blank: the path colour and the background are both there.
        int blue = 0;
        for (int y = 0; y < image.height(); y += 2)
            for (int x = 0; x < image.width(); x += 2) {
                const QColor c = image.pixelColor(x, y);
                if (c.blue() > 150 && c.red() < 60 && c.green() < 130)
                    ++blue;
            }
        CHECK(blue > 50);
        CHECK(w.window.renderView(QSize(400, 300)).size() == QSize(400, 300));
    }
    SECTION("PDF and SVG are well formed")
    {
        QString error;
        const QString pdf = w.settings.path("view.pdf");
        REQUIRE(w.window.exportView(pdf, QSize(800, 600), &error));
        QFile f(pdf);
        REQUIRE(f.open(QIODevice::ReadOnly));
        CHECK(f.read(5) == QByteArray("%PDF-"));
        CHECK(f.size() > 2000);

        const QString svg = w.settings.path("view.svg");
        REQUIRE(w.window.exportView(svg, QSize(800, 600), &error));
        QFile s(svg);
        REQUIRE(s.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(&s);
        bool sawSvg = false;
        int paths = 0;
        while (!xml.atEnd()) {
            xml.readNext();
            if (xml.isStartElement() && xml.name() == QLatin1String("svg"))
                sawSvg = true;
            if (xml.isStartElement() && (xml.name() == QLatin1String("path") || xml.name() == QLatin1String("polyline")))
                ++paths;
        }
        CHECK_FALSE(xml.hasError());
        CHECK(sawSvg);
        CHECK(paths > 10);

        CHECK_FALSE(w.window.exportView(w.settings.path("view.bmpx"), QSize(800, 600), &error));
        CHECK(error.contains(QStringLiteral("bmpx")));
    }
    SECTION("optimal path CSV: starts at A, ends at B, H = 0")
    {
        const QString path = w.settings.path("path.csv");
        QString error;
        REQUIRE(writePathCsv(w.doc(), path, &error));
        QStringList header;
        const auto rows = readCsv(path, &header);
        CHECK(header.join(',') == QStringLiteral("t,x,y,beta,u,v,ground_speed,H,beta_deg,clock"));
        REQUIRE(rows.size() > 50);
        const Vec2 a = w.doc().state().start, b = w.doc().state().target;
        CHECK(rows.front()[1] == Approx(a.x()).margin(1e-9));
        CHECK(rows.front()[2] == Approx(a.y()).margin(1e-9));
        CHECK(rows.back()[0] == Approx(w.doc().solution().travelTime).epsilon(1e-9));
        CHECK(std::hypot(rows.back()[1] - b.x(), rows.back()[2] - b.y()) < 1e-6);
        // Headings in radians in [0, 2π), as the command line gives them.
        CHECK(rows.front()[3] == Approx(w.doc().solution().headingAtStart).margin(1e-9));
        CHECK(rows.back()[3] == Approx(w.doc().solution().headingAtTarget).margin(1e-9));
        for (const auto& r : rows) {
            CHECK(r[3] >= 0.0);
            CHECK(r[3] < 2.0 * M_PI);
            CHECK(std::abs(r[7]) < 1e-9);
            CHECK(r[4] == Approx(-10.0 * r[2]).margin(1e-9)); // u = −(V/h)·y
            CHECK(r[8] == Approx(r[3] * 180.0 / M_PI).margin(1e-9)); // the window's degrees
            CHECK(r[9] == r[0]); // the clock: a departure at 0
        }
    }
    SECTION("families CSV")
    {
        const QString path = w.settings.path("families.csv");
        QString error;
        REQUIRE(writeFamiliesCsv(w.doc(), path, &error));
        QFile f(path);
        REQUIRE(f.open(QIODevice::ReadOnly | QIODevice::Text));
        QTextStream in(&f);
        CHECK(in.readLine() == QStringLiteral("kind,member,heading,t,x,y,clock,stopped_by_zone,diffracted_at_zone"));
        QSet<QString> kinds;
        int lines = 0;
        const double depart = w.doc().state().depart;
        while (!in.atEnd()) {
            const QStringList cells = in.readLine().split(',');
            REQUIRE(cells.size() == 9);
            kinds.insert(cells[0]);
            // No zones here: a family's members stop at none and leave none; other rows leave both empty.
            const bool member = cells[0] == QStringLiteral("backward") || cells[0] == QStringLiteral("forward");
            CHECK(cells[7] == (member ? QStringLiteral("0") : QString()));
            CHECK(cells[8] == (member || cells[0] == QStringLiteral("wavefront") ? QStringLiteral("0") : QString()));
            bool ok = false;
            cells[4].toDouble(&ok);
            CHECK(ok);
            // The clock: the departure plus t from A; none for a steady wind's family into B.
            if (cells[0] == QStringLiteral("backward"))
                CHECK(cells[6].isEmpty());
            else
                CHECK(cells[6].toDouble() == Approx(depart + cells[3].toDouble()).margin(1e-9));
            ++lines;
        }
        CHECK(lines > 1000);
        CHECK(kinds.contains(QStringLiteral("optimal")));
        CHECK(kinds.contains(QStringLiteral("backward")));
        CHECK(kinds.contains(QStringLiteral("forward")));
        CHECK(kinds.contains(QStringLiteral("wavefront")));
    }
    SECTION("families CSV with a disk: the zone each member stops at and leaves")
    {
        const CircleZone disk{Vec2(-1.0, -0.1), 0.45};
        REQUIRE_FALSE(w.doc().setObstacles(Obstacles{{disk}}, QStringLiteral("zone")));
        REQUIRE(w.doc().waitForIdle(120000));
        const QString path = w.settings.path("families-zone.csv");
        QString error;
        REQUIRE(writeFamiliesCsv(w.doc(), path, &error));
        QFile f(path);
        REQUIRE(f.open(QIODevice::ReadOnly | QIODevice::Text));
        QTextStream in(&f);
        in.readLine();
        // kind → rows: stopped at the disk (the last row of a member on its boundary), leaving it
        // (the first row of a member on its boundary), a front round it.
        int stopped = 0, leaving = 0, fronts = 0;
        QString last;
        QStringList previous;
        const auto radius = [&](const QStringList& c) { return std::hypot(c[4].toDouble() + 1.0, c[5].toDouble() + 0.1); };
        while (!in.atEnd()) {
            const QStringList cells = in.readLine().split(',');
            REQUIRE(cells.size() == 9);
            const QString key = cells[0] + QLatin1Char(',') + cells[1];
            const bool member = cells[0] == QStringLiteral("forward") || cells[0] == QStringLiteral("backward");
            if (member) {
                CHECK(radius(cells) >= disk.radius - 1e-9); // outside the disk
                if (key != last && cells[8] == QStringLiteral("1")) {
                    CHECK(radius(cells) == Approx(disk.radius).margin(1e-9));
                    ++leaving;
                }
            }
            if (cells[0] == QStringLiteral("wavefront") && cells[8] == QStringLiteral("1"))
                ++fronts;
            if (key != last && !previous.isEmpty() && previous[7] == QStringLiteral("1")) {
                CHECK(radius(previous) == Approx(disk.radius).margin(1e-6));
                ++stopped;
            }
            last = key;
            previous = cells;
        }
        CHECK(stopped > 10);
        CHECK(leaving > 10);
        CHECK(fronts > 10);
    }
}

TEST_CASE("MainWindow: summary, experiments and the restored session", "[ui][window]")
{
    ui::test::IsolatedSettings settings;
    QString summary;
    {
        MainWindow w;
        w.resetToDefaultScenario();
        summary = w.solutionSummary();
        CHECK(summary.contains(QStringLiteral("T: ")));
        CHECK(summary.contains(QStringLiteral("min")));
        CHECK(summary.contains(QStringLiteral("β_A")));
        CHECK(summary.contains(QStringLiteral("Pursuit")));
        // An experiment with several starts, one click away.
        auto* action = w.findChild<QAction*>(QStringLiteral("experiment_shear-h1-quadrants"));
        REQUIRE(action);
        action->trigger();
        CHECK(w.document()->state().extraStarts.size() == 7);
        CHECK(w.document()->extraSolutions().size() == 7);
        CHECK(w.document()->state().parameters.at("h") == Approx(1.0));
        w.document()->setStart(Vec2(0.4, -0.3));
        w.saveSession();
    }
    MainWindow restored;
    CHECK(restored.document()->state().start.x() == Approx(0.4));
    CHECK(restored.document()->state().extraStarts.size() == 7);
    CHECK(restored.document()->undoStack()->count() == 0);
    restored.resetToDefaultScenario();
    CHECK(restored.document()->state().extraStarts.empty());
    CHECK(restored.document()->state().start.x() == Approx(ScenarioState::defaults().start.x()));
}

TEST_CASE("MainWindow: F5 goes full screen in presentation mode and back; the results scroll", "[ui][window][presentation]")
{
    ui::test::WindowFixture w;
    auto* f5 = w.window.findChild<QAction*>(QStringLiteral("presentationMode"));
    REQUIRE(f5);
    CHECK(f5->shortcut() == QKeySequence(QStringLiteral("F5")));
    CHECK_FALSE(w.window.isFullScreen());
    f5->trigger();
    QCoreApplication::processEvents();
    CHECK(w.window.planeView()->presentationMode());
    CHECK(w.window.windowState().testFlag(Qt::WindowFullScreen));
    f5->trigger();
    QCoreApplication::processEvents();
    CHECK_FALSE(w.window.planeView()->presentationMode());
    CHECK_FALSE(w.window.windowState().testFlag(Qt::WindowFullScreen));
    // The results panel scrolls where its rows outgrow the dock rather than being cut.
    auto* scroll = w.window.findChild<QScrollArea*>(QStringLiteral("resultsScroll"));
    REQUIRE(scroll);
    CHECK(scroll->widget() == static_cast<QWidget*>(w.window.resultsPanel()));
    CHECK(scroll->widgetResizable());
}

TEST_CASE("MainWindow: an export looks the same whether the window is in presentation mode or not", "[ui][window][presentation][export]")
{
    ui::test::WindowFixture w(QSize(1024, 768));
    REQUIRE(w.window.waitUntilIdle(120000));
    const QSize size(900, 640);
    const QImage normal = w.window.renderView(size);
    w.window.setPresentationMode(true);
    REQUIRE(w.window.waitUntilIdle(120000));
    const QImage shown = w.window.planeView()->grab().toImage();
    const QImage presenting = w.window.renderView(size);
    CHECK(presenting.size() == size);
    CHECK(presenting == normal); // the document's style, as the command line draws it
    // …and the window is still in presentation mode, its legend in the projector's type.
    CHECK(w.window.planeView()->presentationMode());
    w.window.planeView()->replot();
    for (int k = 0; k < w.window.planeView()->legend->itemCount(); ++k)
        CHECK(QFontInfo(w.window.planeView()->legend->item(k)->font()).pixelSize() >= 16);
    CHECK_FALSE(shown.isNull());
}
