// The no-fly zones in the window: added through the actions, drawn by mouse (a circle by press and
// drag, a polygon by its corners), moved, resized and reshaped by the
// mouse, deleted, each gesture one undo step that undo and redo restore exactly; edits that would
// make a zone invalid are refused with the state unchanged; the legend and the exports show them.
#include "core_text.h"
#include "test_support.h"

#include <zermelo/base/obstacles.hpp>

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <catch2/catch.hpp>

#include <cmath>

using namespace zermelo;
using namespace zermelo::model;
using namespace zermelo::ui;
using Window = ui::test::WindowFixture;

namespace {

/// A drag with the left button from `from` to `to` in `steps` moves.
void drag(PlaneView& view, const QPoint& from, const QPoint& to, int steps = 8)
{
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, from);
    for (int k = 1; k <= steps; ++k)
        QTest::mouseMove(&view, from + (to - from) * k / steps);
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, to);
}

const CircleZone& circleAt(const ScenarioDocument& doc, int k)
{
    return std::get<CircleZone>(doc.state().obstacles.shapes.at(static_cast<std::size_t>(k)));
}

const PolygonZone& polygonAt(const ScenarioDocument& doc, int k)
{
    return std::get<PolygonZone>(doc.state().obstacles.shapes.at(static_cast<std::size_t>(k)));
}

/// Two zones clear of A (−2, 0.8) and B (0, 0) on the default view: a disk and a square.
Obstacles twoZones()
{
    Obstacles z;
    z.shapes.push_back(CircleZone{Vec2(-1.0, -1.2), 0.5});
    z.shapes.push_back(PolygonZone{{Vec2(0.6, 0.6), Vec2(1.6, 0.6), Vec2(1.6, 1.6), Vec2(0.6, 1.6)}});
    return z;
}

} // namespace

TEST_CASE("No-fly zones: the actions add a circle and a polygon, each one undo step, undo and redo restore exactly",
          "[ui][zones]")
{
    Window w;
    PlaneView& view = w.view();
    QUndoStack& undo = *w.doc().undoStack();
    const int steps0 = undo.count();
    CHECK_FALSE(view.legendNames().contains(QStringLiteral("No-fly zones")));
    CHECK_FALSE(view.clearZonesAction()->isEnabled());
    CHECK_FALSE(view.deleteZoneAction()->isEnabled());

    view.addCircleZoneAction()->trigger();
    REQUIRE(w.doc().state().obstacles.size() == 1);
    const CircleZone circle = circleAt(w.doc(), 0);
    const Box box = view.visibleBox();
    CHECK(circle.radius == Approx(0.1 * std::min(box.width(), box.height())));
    // A free spot: B is at the view's centre, so the circle is not there; A and B are well clear.
    CHECK((circle.center - w.doc().state().target).norm() >= 1.3 * circle.radius);
    CHECK((circle.center - w.doc().state().start).norm() >= 1.3 * circle.radius);
    CHECK(box.contains(circle.center));
    CHECK(undo.count() == steps0 + 1);
    CHECK(view.selectedZone() == 0);
    CHECK(view.deleteZoneAction()->isEnabled());
    CHECK(view.clearZonesAction()->isEnabled());
    CHECK(view.accessibleDescription().contains(QStringLiteral("No-fly zone 1")));
    w.doc().waitForIdle(120000);
    CHECK(view.legendNames().contains(QStringLiteral("No-fly zones")));
    const Obstacles afterCircle = w.doc().state().obstacles;

    // A non-convex polygon: five corners clicked, Enter finishes.
    view.addPolygonZoneAction()->trigger();
    REQUIRE(view.drawingPolygon());
    const std::vector<Vec2> corners{Vec2(0.8, -2.0), Vec2(2.0, -2.0), Vec2(2.0, -0.8), Vec2(1.5, -1.5), Vec2(0.8, -0.8)};
    std::vector<Vec2> clicked;
    for (const Vec2& c : corners) {
        const QPoint px = view.pixelOf(c);
        QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, px);
        clicked.push_back(view.coordOf(QPointF(px)));
    }
    CHECK(view.polygonDraft().size() == corners.size());
    CHECK(undo.count() == steps0 + 1); // nothing pushed while drawing
    QTest::keyClick(&view, Qt::Key_Return);
    CHECK_FALSE(view.drawingPolygon());
    REQUIRE(w.doc().state().obstacles.size() == 2);
    const PolygonZone& polygon = polygonAt(w.doc(), 1);
    REQUIRE(polygon.vertices.size() == clicked.size());
    for (std::size_t k = 0; k < clicked.size(); ++k) {
        CHECK(polygon.vertices[k].x() == Approx(clicked[k].x()).margin(1e-12));
        CHECK(polygon.vertices[k].y() == Approx(clicked[k].y()).margin(1e-12));
        // Within a pixel of the corner asked for.
        CHECK((polygon.vertices[k] - corners[k]).norm() < 1.5 * box.width() / view.axisRect()->width());
    }
    CHECK(undo.count() == steps0 + 2);
    CHECK(view.selectedZone() == 1);
    const Obstacles afterPolygon = w.doc().state().obstacles;

    undo.undo();
    CHECK(w.doc().state().obstacles == afterCircle);
    CHECK(view.drawnZones() == afterCircle);
    undo.undo();
    CHECK(w.doc().state().obstacles.empty());
    CHECK(view.selectedZone() == -1);
    w.doc().waitForIdle(120000);
    CHECK_FALSE(view.legendNames().contains(QStringLiteral("No-fly zones")));
    undo.redo();
    undo.redo();
    CHECK(w.doc().state().obstacles == afterPolygon);

    SECTION("a double-click finishes a polygon; Esc cancels one; fewer than three corners are refused")
    {
        view.addPolygonZoneAction()->trigger();
        QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, view.pixelOf(Vec2(-2.2, -2.2)));
        QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, view.pixelOf(Vec2(-1.6, -2.2)));
        QSignalSpy status(&view, &PlaneView::status);
        QTest::keyClick(&view, Qt::Key_Return);
        CHECK(view.drawingPolygon()); // two corners: refused, the drawing goes on
        REQUIRE(status.count() >= 1);
        CHECK(status.last().at(1).toBool());
        CHECK(status.last().at(0).toString().contains(QStringLiteral("at least 3 corners")));
        CHECK(w.doc().state().obstacles == afterPolygon);
        const QPoint third = view.pixelOf(Vec2(-1.9, -1.7));
        QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, third);
        QTest::mouseDClick(&view, Qt::LeftButton, Qt::NoModifier, third);
        CHECK_FALSE(view.drawingPolygon());
        REQUIRE(w.doc().state().obstacles.size() == 3);
        CHECK(polygonAt(w.doc(), 2).vertices.size() == 3);

        view.addPolygonZoneAction()->trigger();
        QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, view.pixelOf(Vec2(-2.2, 2.0)));
        QTest::keyClick(&view, Qt::Key_Escape);
        CHECK_FALSE(view.drawingPolygon());
        CHECK(w.doc().state().obstacles.size() == 3);
    }
    SECTION("clear takes every zone away in one step")
    {
        const int before = undo.count();
        view.clearZonesAction()->trigger();
        CHECK(w.doc().state().obstacles.empty());
        CHECK(undo.count() == before + 1);
        undo.undo();
        CHECK(w.doc().state().obstacles == afterPolygon);
    }
}

TEST_CASE("No-fly zones: dragging a zone moves it by the mouse's plot delta, in one undo step", "[ui][zones][drag]")
{
    Window w;
    PlaneView& view = w.view();
    REQUIRE_FALSE(w.doc().setObstacles(twoZones(), QStringLiteral("zones")));
    const Obstacles before = w.doc().state().obstacles;
    const int steps0 = w.doc().undoStack()->count();

    SECTION("a circle")
    {
        // Inside, off the centre and off the rim.
        const QPoint from = view.pixelOf(Vec2(-1.1, -1.1));
        const QPoint to = from + QPoint(70, -45);
        drag(view, from, to);
        const Vec2 delta = view.coordOf(QPointF(to)) - view.coordOf(QPointF(from));
        const CircleZone& c = circleAt(w.doc(), 0);
        CHECK(c.center.x() == Approx(-1.0 + delta.x()).margin(1e-12));
        CHECK(c.center.y() == Approx(-1.2 + delta.y()).margin(1e-12));
        CHECK(c.radius == 0.5);
        CHECK(delta.norm() > 0.3);
        CHECK(w.doc().state().obstacles.shapes[1] == before.shapes[1]);
        CHECK(view.selectedZone() == 0);
    }
    SECTION("a polygon")
    {
        const QPoint from = view.pixelOf(Vec2(1.0, 1.1));
        const QPoint to = from + QPoint(-60, -80);
        drag(view, from, to, 10);
        const Vec2 delta = view.coordOf(QPointF(to)) - view.coordOf(QPointF(from));
        const auto& moved = polygonAt(w.doc(), 1).vertices;
        const auto& original = std::get<PolygonZone>(before.shapes[1]).vertices;
        REQUIRE(moved.size() == original.size());
        for (std::size_t k = 0; k < moved.size(); ++k) {
            CHECK(moved[k].x() == Approx(original[k].x() + delta.x()).margin(1e-12));
            CHECK(moved[k].y() == Approx(original[k].y() + delta.y()).margin(1e-12));
        }
        CHECK(view.selectedZone() == 1);
    }
    CHECK(w.doc().undoStack()->count() == steps0 + 1);
    const Obstacles moved = w.doc().state().obstacles;
    w.doc().undoStack()->undo();
    CHECK(w.doc().state().obstacles == before);
    w.doc().undoStack()->redo();
    CHECK(w.doc().state().obstacles == moved);
}

TEST_CASE("No-fly zones: a circle's rim handle resizes it; a radius of zero is clamped with a message", "[ui][zones][drag]")
{
    Window w;
    PlaneView& view = w.view();
    REQUIRE_FALSE(w.doc().setObstacles(twoZones(), QStringLiteral("zones")));
    // Select the circle: its handle is on the rim, due east of the centre.
    QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, view.pixelOf(Vec2(-1.0, -1.3)));
    REQUIRE(view.selectedZone() == 0);
    const QVector<QPointF> handles = view.zoneHandles();
    REQUIRE(handles.size() == 1);
    CHECK(handles[0].x() == Approx(view.xAxis->coordToPixel(-0.5)).margin(1e-9));
    CHECK(handles[0].y() == Approx(view.yAxis->coordToPixel(-1.2)).margin(1e-9));
    const int steps0 = w.doc().undoStack()->count();

    const QPoint from = handles[0].toPoint();
    const QPoint to = from + QPoint(40, 30);
    drag(view, from, to);
    const Vec2 released = view.coordOf(QPointF(to));
    CHECK(circleAt(w.doc(), 0).radius == Approx((released - Vec2(-1.0, -1.2)).norm()).epsilon(1e-12));
    CHECK(circleAt(w.doc(), 0).center == Vec2(-1.0, -1.2));
    CHECK(w.doc().undoStack()->count() == steps0 + 1);

    // Dragged onto the centre: the radius stays positive, and the status says why.
    QSignalSpy status(&view, &PlaneView::status);
    const QPoint rim = view.zoneHandles()[0].toPoint();
    drag(view, rim, view.pixelOf(Vec2(-1.0, -1.2)));
    const double radius = circleAt(w.doc(), 0).radius;
    CHECK(radius > 0.0);
    CHECK(radius < 0.05);
    bool said = false;
    for (const QList<QVariant>& s : status)
        said = said || (s.at(1).toBool() && s.at(0).toString().contains(QStringLiteral("radius")));
    CHECK(said);
    CHECK_FALSE(validateObstacles(w.doc().state().obstacles));
    CHECK(w.doc().undoStack()->count() == steps0 + 2);
    w.doc().undoStack()->undo();
    CHECK(circleAt(w.doc(), 0).radius == Approx((released - Vec2(-1.0, -1.2)).norm()).epsilon(1e-12));
}

TEST_CASE("No-fly zones: a corner's handle moves it; a corner dragged so that the polygon would cross itself is refused",
          "[ui][zones][drag]")
{
    Window w;
    PlaneView& view = w.view();
    REQUIRE_FALSE(w.doc().setObstacles(twoZones(), QStringLiteral("zones")));
    QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, view.pixelOf(Vec2(1.1, 1.1)));
    REQUIRE(view.selectedZone() == 1);
    REQUIRE(view.zoneHandles().size() == 4);
    const Obstacles before = w.doc().state().obstacles;
    const int steps0 = w.doc().undoStack()->count();

    // The second corner (1.6, 0.6) to (0.3, 1.2): the edge from it to the third would cross the
    // closing edge x = 0.6 (at y ≈ 1.29).
    QSignalSpy status(&view, &PlaneView::status);
    drag(view, view.pixelOf(Vec2(1.6, 0.6)), view.pixelOf(Vec2(0.3, 1.2)), 1);
    CHECK(w.doc().state().obstacles == before);
    CHECK(w.doc().undoStack()->count() == steps0);
    REQUIRE(status.count() >= 1);
    CHECK(status.last().at(1).toBool());
    CHECK(status.last().at(0).toString().contains(QStringLiteral("crosses itself")));

    // A corner moved where the polygon stays simple (and becomes non-convex).
    const QPoint to = view.pixelOf(Vec2(1.2, 1.2));
    drag(view, view.pixelOf(Vec2(1.6, 1.6)), to);
    const Vec2 released = view.coordOf(QPointF(to));
    const auto& v = polygonAt(w.doc(), 1).vertices;
    CHECK(v[2].x() == Approx(released.x()).margin(1e-12));
    CHECK(v[2].y() == Approx(released.y()).margin(1e-12));
    CHECK(v[0] == Vec2(0.6, 0.6));
    CHECK(v[1] == Vec2(1.6, 0.6));
    CHECK(w.doc().undoStack()->count() == steps0 + 1);
    w.doc().undoStack()->undo();
    CHECK(w.doc().state().obstacles == before);
}

TEST_CASE("No-fly zones: Delete and the delete action remove the selected zone, undo brings it back", "[ui][zones]")
{
    Window w;
    PlaneView& view = w.view();
    REQUIRE_FALSE(w.doc().setObstacles(twoZones(), QStringLiteral("zones")));
    const Obstacles before = w.doc().state().obstacles;
    QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, view.pixelOf(Vec2(-1.0, -1.3)));
    REQUIRE(view.selectedZone() == 0);
    CHECK(w.doc().state().obstacles == before); // a click selects; it moves nothing

    SECTION("the Delete key, the plane having the focus")
    {
        view.setFocus();
        QTest::keyClick(&view, Qt::Key_Delete);
    }
    SECTION("the action")
    {
        view.deleteZoneAction()->trigger();
    }
    REQUIRE(w.doc().state().obstacles.size() == 1);
    CHECK(w.doc().state().obstacles.shapes[0] == before.shapes[1]);
    CHECK(view.selectedZone() == -1);
    w.doc().undoStack()->undo();
    CHECK(w.doc().state().obstacles == before);
    w.doc().undoStack()->redo();
    CHECK(w.doc().state().obstacles.size() == 1);
}

TEST_CASE("No-fly zones: a zone dragged over A makes the scenario invalid, said as the core says it, and undoable",
          "[ui][zones][drag]")
{
    Window w;
    PlaneView& view = w.view();
    REQUIRE_FALSE(w.doc().setObstacles(twoZones(), QStringLiteral("zones")));
    REQUIRE(w.doc().waitForIdle(120000));
    const Vec2 a = w.doc().state().start;
    // The circle's centre onto A.
    drag(view, view.pixelOf(Vec2(-1.0, -1.2)), view.pixelOf(a) + QPoint(3, 3));
    REQUIRE(w.doc().waitForIdle(120000));
    REQUIRE(w.doc().state().obstacles.inside(a));
    CHECK(w.doc().solution().status == SolveStatus::InvalidInput);
    CHECK(w.doc().solution().diagnostic.code == DiagnosticCode::StartInObstacle);
    CHECK(view.messageText().contains(QStringLiteral("the start A lies inside no-fly zone 1")));
    w.doc().undoStack()->undo();
    REQUIRE(w.doc().waitForIdle(120000));
    CHECK_FALSE(view.messageText().contains(QStringLiteral("no-fly zone")));
}

TEST_CASE("No-fly zones: the actions and the plane describe themselves to assistive technology", "[ui][zones]")
{
    Window w;
    PlaneView& view = w.view();
    for (QAction* a : {view.addCircleZoneAction(), view.drawCircleZoneAction(), view.addPolygonZoneAction(), view.deleteZoneAction(),
                       view.clearZonesAction()}) {
        CHECK_FALSE(a->text().isEmpty());
        CHECK_FALSE(a->toolTip().isEmpty());
        CHECK_FALSE(a->statusTip().isEmpty());
        CHECK_FALSE(a->objectName().isEmpty());
        CHECK(w.window.findChild<QAction*>(a->objectName()) == a);
    }
    CHECK_FALSE(view.accessibleName().isEmpty());
    REQUIRE_FALSE(w.doc().setObstacles(twoZones(), QStringLiteral("zones")));
    view.selectZone(0);
    CHECK(view.accessibleDescription().contains(QStringLiteral("No-fly zone 1 (circle")));
    CHECK(view.accessibleDescription().contains(QStringLiteral("rim")));
    view.selectZone(1);
    CHECK(view.accessibleDescription().contains(QStringLiteral("No-fly zone 2 (polygon, 4 corners)")));
    CHECK(view.accessibleDescription().contains(QStringLiteral("corner")));
}

TEST_CASE("No-fly zones: the export draws them", "[ui][zones][export]")
{
    Window w;
    PlaneView& view = w.view();
    Overlays o = w.doc().state().overlays;
    o.quiver = false; // nothing else in the zones' interior
    o.fastRegion = false;
    w.doc().setOverlays(o);
    REQUIRE(w.doc().waitForIdle(120000));
    const QSize size(800, 600);
    const QImage without = w.window.renderView(size);
    REQUIRE_FALSE(w.doc().setObstacles(twoZones(), QStringLiteral("zones")));
    view.selectZone(0);
    REQUIRE(w.doc().waitForIdle(120000));
    const QImage with = w.window.renderView(size);
    REQUIRE(with.size() == size);
    // Darker inside the zones than without them, the same far from them.
    const auto brightness = [](const QImage& image, const QPointF& p) {
        const QColor c = image.pixelColor(p.toPoint());
        return c.red() + c.green() + c.blue();
    };
    long darker = 0, same = 0, samples = 0;
    for (int y = 0; y < size.height(); y += 3)
        for (int x = 0; x < size.width(); x += 3) {
            const int a = brightness(without, QPointF(x, y)), b = brightness(with, QPointF(x, y));
            if (b < a - 60)
                ++darker;
            else if (a == b)
                ++same;
            ++samples;
        }
    CHECK(darker > 300);
    CHECK(same > samples / 2);
    // The selection's handles stay on the screen: the window shows them still.
    CHECK(view.selectedZone() == 0);

    // The vector formats draw the boundaries in their colour, and the hatching.
    QString error;
    const QString svg = w.settings.path("zones.svg");
    REQUIRE(w.window.exportView(svg, size, &error));
    QFile file(svg);
    REQUIRE(file.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(file.readAll());
    CHECK(text.contains(NoFlyZones::outlineColor().name()));
    CHECK(text.contains(QColor(NoFlyZones::hatchColor().rgb()).name()));
    const QString pdf = w.settings.path("zones.pdf");
    REQUIRE(w.window.exportView(pdf, size, &error));
    CHECK(QFileInfo(pdf).size() > 2000);
}

TEST_CASE("No-fly zones: the hatching lies inside the union of the zones, overlaps counted once", "[ui][zones]")
{
    const double spacing = 7.0;
    const auto length = [](const QVector<QLineF>& lines) {
        double sum = 0.0;
        for (const QLineF& l : lines)
            sum += l.length();
        return sum;
    };
    const QPolygonF a(QVector<QPointF>{{0, 0}, {100, 0}, {100, 100}, {0, 100}});
    const QPolygonF b(QVector<QPointF>{{50, 0}, {150, 0}, {150, 100}, {50, 100}});
    const QPolygonF both(QVector<QPointF>{{0, 0}, {150, 0}, {150, 100}, {0, 100}});
    const QRectF box(-10, -10, 300, 300);
    const QVector<QLineF> union2 = hatchInside({a, b}, box, spacing);
    const QVector<QLineF> whole = hatchInside({both}, box, spacing);
    REQUIRE_FALSE(whole.isEmpty());
    // The lines x − y = c cross the 150 × 100 rectangle in segments of √2 times the height of
    // the band they span: the total is that of the union drawn as one rectangle.
    CHECK(length(union2) == Approx(length(whole)).epsilon(1e-9));
    CHECK(length(hatchInside({a}, box, spacing)) + length(hatchInside({b}, box, spacing)) > 1.2 * length(whole));
    for (const QLineF& l : union2) {
        const QPointF m = l.center();
        CHECK((a.containsPoint(m, Qt::OddEvenFill) || b.containsPoint(m, Qt::OddEvenFill)));
        CHECK(l.dx() == Approx(l.dy()).margin(1e-9)); // along x − y = c
    }
    // Cut to the box as well.
    for (const QLineF& l : hatchInside({both}, QRectF(20, 20, 40, 40), spacing)) {
        CHECK(l.p1().x() >= 20 - 1e-9);
        CHECK(l.p2().x() <= 60 + 1e-9);
        CHECK(l.p1().y() >= 20 - 1e-9);
        CHECK(l.p2().y() <= 60 + 1e-9);
    }
    // A non-convex polygon (a U): no hatching in its notch.
    const QPolygonF u(QVector<QPointF>{{0, 0}, {90, 0}, {90, 90}, {60, 90}, {60, 30}, {30, 30}, {30, 90}, {0, 90}});
    for (const QLineF& l : hatchInside({u}, box, 3.0))
        CHECK_FALSE(QRectF(30.5, 30.5, 29, 59).contains(l.center()));
}

TEST_CASE("No-fly zones: Ctrl+Z and Ctrl+Shift+Z on the plane undo and redo a zone's edit", "[ui][zones][undo]")
{
    Window w;
    QApplication::setActiveWindow(&w.window);
    PlaneView& view = w.view();
    view.setFocus();
    QTRY_VERIFY(view.hasFocus());
    view.addCircleZoneAction()->trigger();
    const Obstacles added = w.doc().state().obstacles;
    REQUIRE(added.size() == 1);
    // The Delete key, then undo it and the add, then redo both.
    QTest::keyClick(&view, Qt::Key_Delete);
    REQUIRE(w.doc().state().obstacles.empty());
    QTest::keyClick(&view, Qt::Key_Z, Qt::ControlModifier);
    CHECK(w.doc().state().obstacles == added);
    QTest::keyClick(&view, Qt::Key_Z, Qt::ControlModifier);
    CHECK(w.doc().state().obstacles.empty());
    QTest::keyClick(&view, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    CHECK(w.doc().state().obstacles == added);
    QTest::keyClick(&view, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    CHECK(w.doc().state().obstacles.empty());
}

TEST_CASE("No-fly zones: a circle drawn by mouse, centre at the press and radius to the release, one undo step",
          "[ui][zones][draw]")
{
    Window w;
    PlaneView& view = w.view();
    QUndoStack& undo = *w.doc().undoStack();
    REQUIRE_FALSE(w.doc().setObstacles(twoZones(), QStringLiteral("zones")));
    const Obstacles before = w.doc().state().obstacles;
    const int steps0 = undo.count();
    QAction* draw = view.drawCircleZoneAction();
    REQUIRE(draw);
    CHECK(w.window.findChild<QAction*>(QStringLiteral("drawCircleZone")) == draw);
    REQUIRE(draw->isEnabled());
    draw->trigger();
    REQUIRE(view.drawingCircle());
    CHECK_FALSE(view.circleDraft());
    CHECK(view.accessibleDescription().contains(QStringLiteral("circular no-fly zone")));

    // Pressed over the square zone: while drawing, a press is the new circle's centre, not a grab.
    const QPoint centre = view.pixelOf(Vec2(1.1, 1.1));
    const Vec2 centreKm = view.coordOf(QPointF(centre));
    const QPoint to = centre + QPoint(48, -36); // 60 px from the centre
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, centre);
    REQUIRE(view.circleDraft());
    CHECK(view.circleDraft()->center == centreKm);
    // The radius follows the mouse, and nothing is pushed before the release.
    constexpr int steps = 6;
    for (int k = 1; k <= steps; ++k) {
        const QPoint at = centre + (to - centre) * k / steps;
        QTest::mouseMove(&view, at);
        REQUIRE(view.circleDraft());
        CHECK(view.circleDraft()->radius == Approx((view.coordOf(QPointF(at)) - centreKm).norm()).epsilon(1e-12));
        CHECK(w.doc().state().obstacles == before);
        CHECK(undo.count() == steps0);
    }
    CHECK(view.accessibleDescription().contains(QStringLiteral("radius")));

    SECTION("the release adds it, selected, in one undo step")
    {
        QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, to);
        CHECK_FALSE(view.drawingCircle());
        REQUIRE(w.doc().state().obstacles.size() == 3);
        CHECK(w.doc().state().obstacles.shapes[0] == before.shapes[0]);
        CHECK(w.doc().state().obstacles.shapes[1] == before.shapes[1]);
        const CircleZone drawn = circleAt(w.doc(), 2);
        CHECK(drawn.center == centreKm);
        CHECK(drawn.radius == Approx((view.coordOf(QPointF(to)) - centreKm).norm()).epsilon(1e-12));
        // 60 pixels at the axis' scale (1 km = 1 km on both axes).
        const double kmPerPixel = view.xAxis->range().size() / view.axisRect()->width();
        CHECK(drawn.radius == Approx(60.0 * kmPerPixel).epsilon(0.03));
        CHECK(view.selectedZone() == 2);
        CHECK(undo.count() == steps0 + 1);
        CHECK(undo.text(undo.count() - 1) == QStringLiteral("Draw circular no-fly zone"));
        const Obstacles after = w.doc().state().obstacles;
        undo.undo();
        CHECK(w.doc().state().obstacles == before);
        undo.redo();
        CHECK(w.doc().state().obstacles == after);
    }
    SECTION("Esc during the drag cancels it: nothing added, and the release does nothing")
    {
        const Box box = view.visibleBox();
        QTest::keyClick(&view, Qt::Key_Escape);
        CHECK_FALSE(view.drawingCircle());
        CHECK_FALSE(view.circleDraft());
        QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, to);
        CHECK(w.doc().state().obstacles == before);
        CHECK(undo.count() == steps0);
        CHECK(view.visibleBox().xMin == box.xMin); // the release did not pan
        CHECK(view.visibleBox().yMin == box.yMin);
    }
    SECTION("a click without a drag adds nothing and says why; Esc before a press cancels")
    {
        QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, to);
        const int steps1 = undo.count();
        REQUIRE(w.doc().state().obstacles.size() == 3);
        draw->trigger();
        QSignalSpy status(&view, &PlaneView::status);
        QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, view.pixelOf(Vec2(-2.0, -2.0)));
        CHECK(view.drawingCircle());
        CHECK(w.doc().state().obstacles.size() == 3);
        CHECK(undo.count() == steps1);
        REQUIRE(status.count() >= 1);
        CHECK(status.last().at(1).toBool());
        CHECK(status.last().at(0).toString().contains(QStringLiteral("radius")));
        QTest::keyClick(&view, Qt::Key_Escape);
        CHECK_FALSE(view.drawingCircle());
        CHECK(undo.count() == steps1);
    }
}

TEST_CASE("No-fly zones: a polygon drawn crossing itself is refused with the core's reason, and the drawing goes on",
          "[ui][zones][draw]")
{
    Window w;
    PlaneView& view = w.view();
    QUndoStack& undo = *w.doc().undoStack();
    const int steps0 = undo.count();
    view.addPolygonZoneAction()->trigger();
    // A bow tie: its second and fourth edges cross.
    for (const Vec2& c : {Vec2(0.6, -1.8), Vec2(1.8, -0.6), Vec2(1.8, -1.8), Vec2(0.6, -0.6)})
        QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, view.pixelOf(c));
    REQUIRE(view.polygonDraft().size() == 4);
    Obstacles bowTie;
    bowTie.shapes.push_back(PolygonZone{view.polygonDraft()});
    const auto refusal = validateObstacles(bowTie);
    REQUIRE(refusal);
    QSignalSpy status(&view, &PlaneView::status);
    QTest::keyClick(&view, Qt::Key_Return);
    CHECK(view.drawingPolygon());
    CHECK(w.doc().state().obstacles.empty());
    CHECK(undo.count() == steps0);
    REQUIRE(status.count() >= 1);
    CHECK(status.last().at(1).toBool());
    CHECK(status.last().at(0).toString().contains(diagnosticText(*refusal)));
    // All but the first corner taken back and the square's others given round it: a simple quadrilateral.
    for (int k = 0; k < 3; ++k)
        QTest::keyClick(&view, Qt::Key_Backspace);
    REQUIRE(view.polygonDraft().size() == 1);
    for (const Vec2& c : {Vec2(1.8, -1.8), Vec2(1.8, -0.6), Vec2(0.6, -0.6)})
        QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, view.pixelOf(c));
    QTest::keyClick(&view, Qt::Key_Enter);
    CHECK_FALSE(view.drawingPolygon());
    REQUIRE(w.doc().state().obstacles.size() == 1);
    CHECK(polygonAt(w.doc(), 0).vertices.size() == 4);
    CHECK(undo.count() == steps0 + 1);
}

TEST_CASE("No-fly zones: a zone's drag asks for the time-to-go map on the coarse grid only, the full grid on release",
          "[ui][zones][drag][map]")
{
    Window w;
    PlaneView& view = w.view();
    ScenarioDocument& doc = w.doc();
    REQUIRE_FALSE(doc.setObstacles(twoZones(), QStringLiteral("zones")));
    Overlays o = doc.state().overlays;
    o.timeToGo = true;
    doc.setOverlays(o);
    REQUIRE(doc.waitForIdle(120000));
    const OverlayTuning& tuning = doc.overlayTuning();
    REQUIRE(tuning.mapCoarsening > 1);
    REQUIRE(doc.mapResults().map);
    const GridSpec full = doc.mapResults().map->grid;
    CHECK(std::max(full.nx, full.ny) == tuning.mapCells);
    const ScenarioDocument::MapWork before = doc.mapWork();
    CHECK(before.requestedFull >= 1);
    CHECK(before.computedFull >= 1);

    // The circle dragged by its inside: every move edits the zones (and so the map's input).
    const QPoint from = view.pixelOf(Vec2(-1.1, -1.1));
    const QPoint to = from + QPoint(60, -40);
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, from);
    constexpr int moves = 6;
    for (int k = 1; k <= moves; ++k) {
        QTest::mouseMove(&view, from + (to - from) * k / moves);
        const ScenarioDocument::MapWork now = doc.mapWork();
        INFO("move " << k);
        // Each move's handler asked for a coarse map and returned: no full map was asked for or
        // computed since the press, and none at all on the window's thread.
        CHECK(now.requestedCoarse == before.requestedCoarse + k);
        CHECK(now.requestedFull == before.requestedFull);
        CHECK(now.computedFull == before.computedFull);
        CHECK(now.computedOnOwnThread == 0);
    }
    const CircleZone moved = circleAt(doc, 0);
    CHECK(moved.center != Vec2(-1.0, -1.2));
    // Still held: what the drag shows is the coarse map, a grid of mapCoarsening times fewer cells a side.
    REQUIRE(doc.waitForIdle(120000));
    REQUIRE(doc.mapResults().map);
    const GridSpec coarse = doc.mapResults().map->grid;
    CHECK(std::max(coarse.nx, coarse.ny) == tuning.mapCells / tuning.mapCoarsening);
    CHECK(doc.mapWork().computedFull == before.computedFull);
    CHECK(doc.mapWork().computedCoarse > before.computedCoarse);

    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, to);
    CHECK(doc.mapWork().requestedFull >= before.requestedFull + 1);
    REQUIRE(doc.waitForIdle(120000));
    REQUIRE(doc.mapResults().map);
    // The full grid again (its box may follow the view, which a loaded machine may lay out late:
    // the long side, not the exact shape, and at least one full map, not exactly one).
    CHECK(std::max(doc.mapResults().map->grid.nx, doc.mapResults().map->grid.ny) == std::max(full.nx, full.ny));
    CHECK(doc.mapWork().computedFull >= before.computedFull + 1);
    CHECK(doc.mapWork().computedOnOwnThread == 0);
    // The full map is the one of the zone where it was released: NaN inside it, finite just outside.
    const CircleZone released = circleAt(doc, 0);
    const TimeToGoMap& map = *doc.mapResults().map;
    int inside = 0, insideNaN = 0;
    for (int j = 0; j < map.grid.ny; ++j)
        for (int i = 0; i < map.grid.nx; ++i)
            if ((map.grid.cellCentre(i, j) - released.center).norm() < 0.8 * released.radius) {
                ++inside;
                insideNaN += std::isnan(map.at(i, j)) ? 1 : 0;
            }
    CHECK(inside > 10);
    CHECK(insideNaN == inside);
}
