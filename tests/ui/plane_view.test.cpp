// The plane view's own layout: the colour scales of the maps, the labels of the paths, and where
// the failure message goes.
#include "plane_view.h"

#include "experiments.h"
#include "label_layout.h"
#include "main_window.h"
#include "plane_geometry.h"
#include "test_support.h"

#include <QAction>
#include <QFile>
#include <QTest>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace zermelo;
using namespace zermelo::model;
using namespace zermelo::ui;
using Catch::Matchers::WithinRel;

namespace {

struct Window : ui::test::WindowFixture {
    using WindowFixture::WindowFixture;
    /// Loads the state, waits for every background job and lays the view out.
    void load(const ScenarioState& state)
    {
        doc().loadState(state, QStringLiteral("test"));
        REQUIRE(doc().waitForIdle(120000));
        view().replot();
    }
    void setOverlays(const Overlays& o)
    {
        doc().setOverlays(o);
        REQUIRE(doc().waitForIdle(120000));
        view().replot();
    }
};

bool inLayout(QCustomPlot& plot, const QCPLayoutElement* element)
{
    for (int k = 0; k < plot.plotLayout()->elementCount(); ++k)
        if (plot.plotLayout()->elementAt(k) == element)
            return true;
    return false;
}

/// A uniform 15 km/h wind against V = 10 km/h: B is reachable only from the upwind cone, so the
/// time-to-go map has NaN cells (no extremal) beside finite ones.
ScenarioState uniformCone()
{
    ScenarioState st = ScenarioState::defaults();
    st.fieldName = "uniform";
    st.parameters = {{"u0", 15.0}, {"v0", 0.0}};
    st.start = Vec2(-1.5, 0.8);
    st.overlays.timeToGo = true;
    return st;
}

/// The pixels of a path under the view's current axes.
QVector<QPointF> pixels(const PlaneView& view, const std::vector<PathSample>& path)
{
    QVector<QPointF> out;
    for (const PathSample& s : path)
        out.push_back(QPointF(view.xAxis->coordToPixel(s.x), view.yAxis->coordToPixel(s.y)));
    return out;
}

double distance(const QPointF& p, const QPointF& a, const QPointF& b)
{
    const QPointF d = b - a;
    const double len2 = QPointF::dotProduct(d, d);
    const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(p - a, d) / len2, 0.0, 1.0) : 0.0;
    const QPointF q = a + t * d - p;
    return std::hypot(q.x(), q.y());
}

double distance(const QPointF& p, const QVector<QPointF>& line)
{
    double best = INFINITY;
    for (qsizetype k = 1; k < line.size(); ++k)
        best = std::min(best, distance(p, line[k - 1], line[k]));
    return best;
}

double distance(const QPointF& p, const QRectF& r)
{
    const double dx = std::max({r.left() - p.x(), 0.0, p.x() - r.right()});
    const double dy = std::max({r.top() - p.y(), 0.0, p.y() - r.bottom()});
    return std::hypot(dx, dy);
}

/// The labels of the optimal path and of the two baselines, each checked to name a point of its
/// own curve and to sit beside that point or be joined to it by a leader.
std::vector<PlacedLabel> flightLabels(Window& w)
{
    const PlaneView& view = w.view();
    const FlightResults& fl = w.doc().flights();
    REQUIRE(w.doc().solution());
    REQUIRE(fl.pursuit);
    REQUIRE(fl.straightTrack);
    REQUIRE(fl.pursuit->arrived);
    REQUIRE(fl.straightTrack->arrived);
    const std::pair<QString, QVector<QPointF>> curves[] = {
        {QStringLiteral("T = "), pixels(view, w.doc().solution().best()->path)},
        {QStringLiteral("pursuit: "), pixels(view, fl.pursuit->path)},
        {QStringLiteral("straight track: "), pixels(view, fl.straightTrack->path)}};
    std::vector<PlacedLabel> out;
    const QVector<PlacedLabel> all = view.pathLabels();
    for (const auto& [prefix, curve] : curves) {
        INFO(prefix.toStdString());
        const auto it = std::find_if(all.begin(), all.end(), [&](const PlacedLabel& l) { return l.text.startsWith(prefix); });
        REQUIRE(it != all.end());
        CHECK(distance(it->anchor, curve) < 1.5);
        CHECK(distance(it->anchor, it->rect) <= (it->leader ? 200.0 : 10.0));
        out.push_back(*it);
    }
    return out;
}

QString readAll(const QString& path)
{
    QFile f(path);
    REQUIRE(f.open(QIODevice::ReadOnly));
    return QString::fromUtf8(f.readAll());
}

} // namespace

TEST_CASE("PlaneView: the time-to-go map has a colour scale of its finite times", "[ui][plane][map]")
{
    Window w;
    PlaneView& view = w.view();
    const QCPColorScale* time = view.timeScale();
    const QCPColorScale* speed = view.speedScale();
    REQUIRE(time);
    REQUIRE(speed);
    CHECK_FALSE(time->visible());
    CHECK_FALSE(inLayout(view, time));

    // Switched on, the scale takes its place at once and is drawn when the map arrives; waiting
    // for the window to settle leaves the map computed for exactly the box shown beside its scale
    // (what an export at any size waits for).
    Overlays on = w.doc().state().overlays;
    on.timeToGo = true;
    w.doc().setOverlays(on);
    view.replot();
    REQUIRE_FALSE(w.doc().mapResults().map); // still computing
    CHECK(inLayout(view, time));
    CHECK_FALSE(time->visible());
    REQUIRE(w.window.waitUntilIdle(120000));
    REQUIRE(w.doc().mapResults().map);
    CHECK(time->visible());
    const Box shown = view.visibleBox(), mapped = w.doc().mapResults().map->grid.box;
    for (const auto& [a, b] : {std::pair{shown.xMin, mapped.xMin}, std::pair{shown.xMax, mapped.xMax},
                               std::pair{shown.yMin, mapped.yMin}, std::pair{shown.yMax, mapped.yMax}})
        CHECK(a == Approx(b).margin(1e-9));

    w.load(uniformCone());
    REQUIRE(w.doc().mapResults().map);
    const TimeToGoMap& map = *w.doc().mapResults().map;
    double lo = INFINITY, hi = -INFINITY;
    int nan = 0;
    for (double v : map.values) {
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        } else {
            ++nan;
        }
    }
    REQUIRE(nan > 100);   // the cone leaves cells without an extremal
    REQUIRE(hi > lo);

    CHECK(time->visible());
    CHECK(inLayout(view, time));
    CHECK(time->axis()->label() == QStringLiteral("Time to go (h)"));
    CHECK_THAT(time->dataRange().lower, WithinRel(lo, 1e-12));
    CHECK_THAT(time->dataRange().upper, WithinRel(hi, 1e-12));
    // The map it belongs to draws the NaN cells (B cannot be reached) in grey, and
    // shares the range.
    const QCPColorMap* timeMap = nullptr;
    for (int k = 0; k < view.plottableCount(); ++k)
        if (auto* m = qobject_cast<QCPColorMap*>(view.plottable(k)); m && m->colorScale() == time)
            timeMap = m;
    REQUIRE(timeMap);
    CHECK(timeMap->visible());
    CHECK(timeMap->gradient().nanHandling() == QCPColorGradient::nhNanColor);
    CHECK(timeMap->gradient().nanColor() == Palette::unreachable);
    CHECK(timeMap->dataRange() == time->dataRange());
    // Beside the plane, as tall as it.
    const QRect plane = view.axisRect()->rect();
    CHECK(time->outerRect().left() >= view.axisRect()->outerRect().right());
    CHECK(std::abs(time->rect().top() - plane.top()) <= 1);
    CHECK(std::abs(time->rect().bottom() - plane.bottom()) <= 1);
    CHECK_FALSE(speed->visible());

    SECTION("beside the wind-speed scale, never over it, also in presentation mode")
    {
        for (bool presentation : {false, true}) {
            w.window.setPresentationMode(presentation);
            Overlays o = w.doc().state().overlays;
            o.windSpeed = true;
            w.setOverlays(o);
            // The speed scale narrows the plane, and the map follows the box shown (after the
            // view's debounce, which a loaded machine may or may not reach here): settle it.
            REQUIRE(w.window.waitUntilIdle(120000));
            INFO("presentation " << presentation);
            double mapHi = -INFINITY;
            for (double v : w.doc().mapResults().map->values)
                if (std::isfinite(v))
                    mapHi = std::max(mapHi, v);
            REQUIRE(speed->visible());
            REQUIRE(time->visible());
            CHECK(inLayout(view, speed));
            CHECK(inLayout(view, time));
            CHECK_FALSE(speed->outerRect().intersects(time->outerRect()));
            CHECK_FALSE(speed->outerRect().intersects(view.axisRect()->outerRect()));
            CHECK_FALSE(time->outerRect().intersects(view.axisRect()->outerRect()));
            CHECK(time->outerRect().right() <= view.viewport().right() + 1);
            CHECK_THAT(time->dataRange().upper, WithinRel(mapHi, 1e-12));
        }
        // Presentation mode: the scale's texts grow with the plane's.
        CHECK(time->axis()->tickLabelFont().pointSizeF() >= view.xAxis->tickLabelFont().pointSizeF());
        CHECK(time->axis()->labelFont().pointSizeF() == view.xAxis->labelFont().pointSizeF());
        const double presentationTick = time->axis()->tickLabelFont().pointSizeF();
        w.window.setPresentationMode(false);
        CHECK(time->axis()->tickLabelFont().pointSizeF() * 1.5 <= presentationTick);
    }
    SECTION("gone with the map, and with it from the exports")
    {
        const QString on = w.settings.path("on.svg"), off = w.settings.path("off.svg");
        QString error;
        REQUIRE(w.window.exportView(on, QSize(1000, 700), &error));
        CHECK(readAll(on).contains(QStringLiteral("Time to go (h)")));

        Overlays o = w.doc().state().overlays;
        o.timeToGo = false;
        w.setOverlays(o);
        CHECK_FALSE(timeMap->visible());
        CHECK_FALSE(time->visible());
        CHECK_FALSE(inLayout(view, time));
        CHECK(view.plotLayout()->columnCount() == 1);
        REQUIRE(w.window.exportView(off, QSize(1000, 700), &error));
        CHECK_FALSE(readAll(off).contains(QStringLiteral("Time to go (h)")));
    }
}

TEST_CASE("PlaneView: the time labels of a short flight and of its baselines do not overlap", "[ui][plane][labels]")
{
    const bool presentation = GENERATE(false, true);
    const Vec2 start = GENERATE(Vec2(-0.35, 0.12), Vec2(-0.15, 0.05), Vec2(0.2, -0.25));
    INFO("presentation " << presentation << ", A = (" << start.x() << ", " << start.y() << ")");
    Window w;
    w.window.setPresentationMode(presentation);
    ScenarioState st = ScenarioState::defaults();
    st.start = start;
    REQUIRE(st.overlays.baselines);
    w.load(st);
    PlaneView& view = w.view();
    // Short: the three curves run within a few dozen pixels of one another.
    const QPoint a = view.pixelOf(st.start), b = view.pixelOf(st.target);
    REQUIRE((a - b).manhattanLength() < 120);

    const std::vector<PlacedLabel> mine = flightLabels(w);
    const QVector<PlacedLabel> all = view.pathLabels();
    const QRectF plane = view.axisRect()->rect();
    const QRectF legend = view.legend->visible() ? QRectF(view.legend->outerRect()) : QRectF();
    const double r = presentation ? 14.0 : 7.0; // the markers' radius
    for (const PlacedLabel& l : all) {
        INFO(l.text.toStdString());
        CHECK(plane.contains(l.rect));
        CHECK_FALSE(l.rect.intersects(legend));
        for (const QPoint& p : {a, b})
            CHECK_FALSE(l.rect.intersects(QRectF(p - QPointF(r, r), QSizeF(2 * r, 2 * r))));
        for (const PlacedLabel& other : all)
            if (&other != &l) {
                INFO("and " << other.text.toStdString());
                CHECK_FALSE(l.rect.intersects(other.rect));
            }
    }
    CHECK(mine.size() == 3);
}

TEST_CASE("PlaneView: the labels of a long flight sit on their curves", "[ui][plane][labels]")
{
    // Room enough beside each curve: no label is moved off it.
    Window w;
    w.load(ScenarioState::defaults());
    for (const PlacedLabel& l : flightLabels(w)) {
        INFO(l.text.toStdString());
        CHECK_FALSE(l.leader);
    }
}

TEST_CASE("PlaneView: the isochrones' labels keep clear of the legend and the wind key", "[ui][plane][labels][map]")
{
    const bool presentation = GENERATE(false, true);
    ScenarioDocument doc;
    PlaneView view(&doc);
    view.resize(1280, 800);
    view.show();
    view.setPresentationMode(presentation);
    ScenarioState st = ScenarioState::defaults();
    st.overlays.timeToGo = true;
    st.overlays.windSpeed = true; // two colour scales: the lowest isochrone's label comes near the key
    doc.loadState(st, QStringLiteral("test"));
    REQUIRE(doc.waitForIdle(120000));
    view.replot();
    const QVector<QRectF> labels = view.isochroneLabels();
    CHECK(labels.size() >= 4);
    const QRectF key = view.windKeyRect();
    REQUIRE_FALSE(key.isEmpty());
    REQUIRE(view.legend->visible());
    for (const QRectF& r : labels) {
        CHECK_FALSE(r.intersects(key));
        CHECK_FALSE(r.intersects(view.legend->outerRect()));
        for (const PlacedLabel& l : view.pathLabels())
            CHECK_FALSE(r.intersects(l.rect));
    }
}

namespace {

/// The failure message of `doc`'s solution in a view of this size and mode: wrapped, inside the
/// plane, clear of the legend, the markers and the labels.
void checkFailureMessage(ScenarioDocument& doc, const ScenarioState& st, const QString& phrase, QSize size, bool presentation)
{
    INFO(phrase.toStdString() << ", " << size.width() << " x " << size.height() << ", presentation " << presentation);
    PlaneView view(&doc);
    view.resize(size);
    view.show();
    view.setPresentationMode(presentation);
    view.replot();

    REQUIRE(view.messageShown());
    CHECK(view.messageText().contains(phrase));
    QCPItemText* message = nullptr;
    for (int k = 0; k < view.itemCount(); ++k)
        if (auto* t = qobject_cast<QCPItemText*>(view.item(k)); t && t->visible() && t->text().startsWith(view.messageText().left(10)))
            message = t;
    REQUIRE(message);
    const QRectF plane = view.axisRect()->rect();
    const QRectF rect = view.messageRect();
    // Unwrapped, its longest line would not fit across the plane (but for the widest view);
    // wrapped, the whole box fits in it. In the smallest view in presentation mode only the first
    // line has room.
    const QFontMetricsF fm(message->font());
    double longest = 0.0;
    for (const QString& line : view.messageText().split(QLatin1Char('\n')))
        longest = std::max(longest, fm.horizontalAdvance(line));
    if (size.width() < 1920)
        REQUIRE(longest > plane.width());
    const auto words = [](QString t) { return t.replace(QLatin1Char('\n'), QLatin1Char(' ')).simplified(); };
    const bool whole = words(message->text()) == words(view.messageText());
    CHECK((whole || (size.width() == 700 && presentation)));
    if (whole && longest > plane.width())
        CHECK(message->text().count(QLatin1Char('\n')) > view.messageText().count(QLatin1Char('\n')));
    if (!whole) // the first line
        CHECK(words(message->text()) == words(view.messageText().section(QLatin1Char('\n'), 0, 0)));
    CHECK(plane.contains(rect));
    CHECK(rect.height() <= 0.45 * plane.height());
    // Clear of the legend, of A and B, and of the labels of the baselines.
    REQUIRE(view.legend->visible());
    CHECK_FALSE(rect.intersects(view.legend->outerRect()));
    // Clear of the corner of the "computing…" tag, which shows whenever a background job runs.
    CHECK(plane.contains(view.busyRect()));
    CHECK_FALSE(rect.intersects(view.busyRect()));
    for (const Vec2& p : {st.start, st.target})
        CHECK_FALSE(rect.contains(QPointF(view.pixelOf(p))));
    for (const PlacedLabel& l : view.pathLabels()) {
        INFO(l.text.toStdString());
        CHECK_FALSE(l.rect.intersects(rect));
    }
}

} // namespace

TEST_CASE("PlaneView: a long failure message wraps and keeps clear of the legend and the markers", "[ui][plane][message]")
{
    ScenarioState st = ScenarioState::defaults();
    QString phrase;
    if (GENERATE(false, true)) { // an unreachable start
        st.fieldName = "uniform";
        st.parameters = {{"u0", 15.0}, {"v0", 0.0}};
        st.start = Vec2(2.0, 0.5);
        phrase = QStringLiteral("cannot reach");
    } else { // B reachable, but the paths from A too sensitive to resolve an extremal
        st.fieldName = "jet";
        st.parameters = {{"U", 8.0}, {"L", 1.0}};
        st.start = Vec2(15.0, 3.0);
        st.view = Box{-1.0, 16.0, -3.0, 6.0};
        phrase = QStringLiteral("too sensitively");
    }
    // Solved once, then shown in every size and mode by a view of its own. The jet's failure spends
    // the search's whole work budget: a small one reaches the same answer sooner.
    ScenarioDocument doc;
    SearchBudget small;
    small.steps = 150000;
    small.stepsAfterOptimum = 20000;
    doc.setSearchBudget(small);
    doc.loadState(st, QStringLiteral("test"));
    REQUIRE(doc.waitForIdle(120000));
    for (const QSize size : {QSize(700, 500), QSize(1280, 800), QSize(1920, 1080)})
        for (const bool presentation : {false, true})
            checkFailureMessage(doc, st, phrase, size, presentation);
}

TEST_CASE("PlaneView: in Play the airship's arrow labels keep off the paths' labels and the legend", "[ui][plane][animation]")
{
    for (const bool presentation : {false, true}) {
        Window w(QSize(1024, 768));
        INFO((presentation ? "presentation" : "normal"));
        w.window.setPresentationMode(presentation);
        w.load(ScenarioState::defaults());
        PlaneView& view = w.view();
        const double T = w.doc().solution().travelTime;
        int drawn = 0;
        for (int i = 1; i < 20; ++i) {
            view.setAnimationTime(T * i / 20.0);
            view.replot();
            const QVector<QRectF> airship = view.airshipLabels();
            drawn += static_cast<int>(airship.size());
            const QRect legend = view.legend->visible() ? view.legend->outerRect() : QRect();
            for (const QRectF& a : airship) {
                for (const PlacedLabel& l : view.pathLabels()) {
                    INFO("t = " << i << "/20 T: the airship's label at " << a.x() << ", " << a.y() << " on \"" << l.text.toStdString() << "\"");
                    CHECK_FALSE(a.intersects(l.rect));
                }
            }
            // The legend sits where the optimal path is not, so the airship never flies under it.
            if (!legend.isNull()) {
                const Solution& sol = w.doc().solution();
                const Vec2 at = sol.best()->path[sol.best()->path.size() * static_cast<std::size_t>(i) / 20].position();
                CHECK_FALSE(QRectF(legend).contains(QPointF(view.pixelOf(at))));
            }
        }
        CHECK(drawn > 0);
        view.setAnimationTime(std::nullopt);
    }
}

TEST_CASE("PlaneView: the animated airship turns smoothly through heading 0", "[ui][plane][animation]")
{
    // The paths' headings are stored in [0, 2π): where the heading crosses east, consecutive
    // samples jump by almost 2π, and interpolating them naively points the airship west for a
    // frame. Find an optimal jet path that crosses east, then scrub through it finely.
    Window w;
    ScenarioState st = ScenarioState::defaults();
    st.fieldName = "jet";
    st.parameters = {{"U", 8.0}, {"L", 1.0}};
    bool crosses = false;
    for (const Vec2& a : {Vec2(-1.5, -0.3), Vec2(-1.5, 0.3), Vec2(-2.0, -0.8), Vec2(-1.0, 0.9), Vec2(-2.0, 0.5)}) {
        st.start = a;
        w.load(st);
        const Solution& sol = w.doc().solution();
        if (!sol || sol.best()->path.size() < 2)
            continue;
        const auto& path = sol.best()->path;
        for (std::size_t k = 1; k < path.size() && !crosses; ++k)
            crosses = std::abs(path[k].beta - path[k - 1].beta) > kPi;
        if (crosses)
            break;
    }
    REQUIRE(crosses);
    const double T = w.doc().solution().travelTime;
    double previous = kNaN;
    double largestTurn = 0.0;
    for (int i = 0; i <= 4000; ++i) {
        w.view().setAnimationTime(T * i / 4000.0);
        const auto beta = w.view().airshipHeading();
        REQUIRE(beta);
        if (std::isfinite(previous))
            largestTurn = std::max(largestTurn, std::abs(wrapAngleSigned(*beta - previous)));
        previous = *beta;
    }
    INFO("A = (" << st.start.x() << ", " << st.start.y() << ")");
    CHECK(largestTurn < 0.05); // rad per 1/4000 of the flight
}

TEST_CASE("PlaneView: the caustic, the cut locus, the corridor and the conjugate points", "[ui][plane][theory]")
{
    Window w;
    const std::vector<Experiment> all = experiments();
    const auto story = std::find_if(all.begin(), all.end(), [](const Experiment& e) { return e.id == "vortex-caustic"; });
    REQUIRE(story != all.end());
    w.load(story->state);
    PlaneView& view = w.view();
    const Solution& s = w.doc().solution();
    REQUIRE(s);
    // The vortex's slower extremals: each with a conjugate point before B gets its × and says so.
    int conjugate = 0;
    for (const Extremal& e : s.candidates)
        conjugate += std::isfinite(e.conjugateTime) ? 1 : 0;
    REQUIRE(conjugate >= 1);
    CHECK(view.conjugateMarks().size() == conjugate);
    bool said = false;
    for (const PlacedLabel& l : view.pathLabels())
        said = said || l.text.contains(QStringLiteral("conjugate point at t = "));
    CHECK(said);
    const QStringList legend = view.legendNames();
    const auto has = [&legend](const char* start) {
        return std::any_of(legend.begin(), legend.end(), [start](const QString& n) { return n.startsWith(QLatin1String(start)); });
    };
    CHECK(has("Caustic"));
    CHECK(has("Cut locus"));
    CHECK(has("Conjugate point"));
    CHECK_FALSE(has("Near-optimal corridor"));
    Overlays o = w.doc().state().overlays;
    o.corridor = true;
    w.setOverlays(o);
    CHECK(view.legendNames().filter(QStringLiteral("Near-optimal corridor")).size() == 1);
    // Off again, everything of theirs leaves the legend.
    o.caustic = o.cutLocus = o.corridor = o.otherExtremals = false;
    w.setOverlays(o);
    CHECK(view.legendNames().filter(QStringLiteral("Caustic")).isEmpty());
    CHECK(view.legendNames().filter(QStringLiteral("Conjugate")).isEmpty());
    CHECK(view.conjugateMarks().isEmpty());
}

namespace {

/// Whether every point of every line of `set` lies in `box`.
bool allInside(const QVector<Polyline>& lines, const Box& box)
{
    for (const Polyline& line : lines)
        for (const QPointF& p : line.points)
            if (!box.contains(Vec2(p.x(), p.y())))
                return false;
    return true;
}

} // namespace

TEST_CASE("PlaneView: the experiments open framed, and Fit to paths frames every shown curve", "[ui][plane][fit]")
{
    Window w;
    PlaneView& view = w.view();
    for (const Experiment& e : experiments()) {
        INFO(e.name.toStdString());
        w.load(e.state);
        const SolutionLines lines = solutionLines(w.doc());
        REQUIRE_FALSE(lines.optimal.isEmpty());
        CHECK(allInside(lines.optimal, view.visibleBox()));
        CHECK(allInside(lines.extras, view.visibleBox()));
    }
    // h = 0.1 km, the quadrants: the paths swing out along x (they left the seed's ±2.6 km view).
    const std::vector<Experiment> all = experiments();
    const auto quadrants =
        std::find_if(all.begin(), all.end(), [](const Experiment& e) { return e.name == QLatin1String("seed-h0.1-quadrants"); });
    REQUIRE(quadrants != all.end());
    CHECK(quadrants->state.view.width() > 5.2 + 0.5);

    // Panned and zoomed away, Fit to paths (the View menu's action) brings every shown curve back.
    w.load(quadrants->state);
    Overlays on = w.doc().state().overlays;
    REQUIRE_FALSE((on.backwardFamily || on.forwardFan || on.wavefronts));
    on.baselines = true;
    on.otherExtremals = true;
    w.setOverlays(on);
    view.zoomBy(0.2);
    view.panBy(3.0, 2.0);
    view.replot();
    const SolutionLines before = solutionLines(w.doc());
    REQUIRE_FALSE(allInside(before.optimal, view.visibleBox()));
    QAction* fit = w.window.findChild<QAction*>(QStringLiteral("fitToPaths"));
    REQUIRE(fit);
    CHECK_FALSE(fit->shortcut().isEmpty());
    fit->trigger();
    view.replot();
    const Box shown = view.visibleBox();
    const SolutionLines after = solutionLines(w.doc());
    CHECK(allInside(after.optimal, shown));
    CHECK(allInside(after.extras, shown));
    CHECK(allInside(after.others, shown));
    // The baselines that arrive (one that never does is not framed: it would shrink the rest).
    for (const auto* baseline : {&w.doc().flights().pursuit, &w.doc().flights().straightTrack})
        if (*baseline && (*baseline)->arrived)
            CHECK(allInside(baselineLines(*baseline, QStringLiteral("b")), shown));
    for (const Vec2& p : {w.doc().state().start, w.doc().state().target})
        CHECK(shown.contains(p));
    // Framed, not lost in empty space: the curves span most of the box one way or the other.
    std::vector<Vec2> points{w.doc().state().start, w.doc().state().target};
    const auto arrived = [](const std::optional<BaselineResult>& r) { return r && r->arrived ? r : std::nullopt; };
    const QVector<Polyline> pursuit = baselineLines(arrived(w.doc().flights().pursuit), QStringLiteral("p")),
                            straight = baselineLines(arrived(w.doc().flights().straightTrack), QStringLiteral("s"));
    for (const QVector<Polyline>* set : {&after.optimal, &after.others, &after.extras, &pursuit, &straight})
        for (const Polyline& line : *set)
            for (const QPointF& p : line.points)
                points.emplace_back(p.x(), p.y());
    const Box extent = framingBox(points, 0.0, 0.0);
    CHECK(std::min(shown.width() / extent.width(), shown.height() / extent.height()) < 1.4);
}

TEST_CASE("PlaneView: edits keep A, B and the optimal path in view unless the user framed the view", "[ui][plane][fit]")
{
    Window w(QSize(1024, 768));
    PlaneView& view = w.view();
    w.load(ScenarioState::defaults());
    const auto optimalInView = [&] {
        view.replot();
        const Box shown = view.visibleBox();
        return allInside(solutionLines(w.doc()).optimal, shown) && shown.contains(w.doc().state().start)
            && shown.contains(w.doc().state().target);
    };
    REQUIRE(optimalInView());
    // h = 0.3 km (and A far out): the optimum swings out of the default view; the view follows.
    for (const double h : {0.3, 0.1}) {
        INFO("h = " << h);
        w.doc().setParameter("h", h);
        REQUIRE(w.doc().waitForIdle(120000));
        CHECK(optimalInView());
    }
    w.doc().setStart(Vec2(-7.0, 3.0));
    REQUIRE(w.doc().waitForIdle(120000));
    CHECK(optimalInView());

    // Once the user zooms, the view is theirs: an edit no longer moves it.
    view.zoomBy(0.5);
    view.replot();
    const Box mine = view.visibleBox();
    w.doc().setParameter("h", 1.0);
    w.doc().setStart(Vec2(-9.0, -2.0));
    REQUIRE(w.doc().waitForIdle(120000));
    view.replot();
    CHECK(view.visibleBox().xMin == Approx(mine.xMin));
    CHECK(view.visibleBox().xMax == Approx(mine.xMax));
    // Until the view is set again (here Fit to paths): then edits are followed again.
    view.fitToPaths();
    w.doc().setStart(Vec2(12.0, 1.0));
    REQUIRE(w.doc().waitForIdle(120000));
    CHECK(optimalInView());
}

TEST_CASE("PlaneView: Fit to paths frames what arrives, not a baseline that never does", "[ui][plane][fit]")
{
    Window w(QSize(1024, 768));
    PlaneView& view = w.view();
    ScenarioState st = uniformCone();
    st.overlays.timeToGo = false;
    st.overlays.baselines = true;
    w.load(st);
    const auto& pursuit = w.doc().flights().pursuit;
    REQUIRE(pursuit);
    REQUIRE_FALSE(pursuit->arrived); // blown downwind, far away
    view.fitToPaths();
    view.replot();
    const Box shown = view.visibleBox();
    CHECK(allInside(solutionLines(w.doc()).optimal, shown));
    CHECK(shown.contains(w.doc().state().start));
    CHECK(shown.contains(w.doc().state().target));
    CHECK_FALSE(shown.contains(pursuit->path.back().position()));
    // The optimum is not a dot: it spans a good part of the view.
    const Vec2 ab = w.doc().state().target - w.doc().state().start;
    CHECK(std::max(std::abs(ab.x()) / shown.width(), std::abs(ab.y()) / shown.height()) > 0.3);
}

TEST_CASE("PlaneView: the wind-speed colour scale cannot be dragged or zoomed", "[ui][plane]")
{
    Window w;
    Overlays on = w.doc().state().overlays;
    on.windSpeed = true;
    w.setOverlays(on);
    const QCPColorScale* speed = w.view().speedScale();
    REQUIRE(speed->visible());
    CHECK_FALSE(speed->rangeDrag());
    CHECK_FALSE(speed->rangeZoom());
    CHECK_FALSE(w.view().timeScale()->rangeDrag());
    // A drag across the scale leaves its range as the wind made it.
    const QCPRange before = speed->dataRange();
    const QPoint c = speed->rect().center();
    QTest::mousePress(&w.view(), Qt::LeftButton, {}, c);
    QTest::mouseMove(&w.view(), c + QPoint(0, 80));
    QTest::mouseRelease(&w.view(), Qt::LeftButton, {}, c + QPoint(0, 80));
    w.view().replot();
    CHECK(speed->dataRange().lower == Approx(before.lower));
    CHECK(speed->dataRange().upper == Approx(before.upper));
}

TEST_CASE("PlaneView: an export's wind-speed image covers the export's own range, and no more", "[ui][plane][export]")
{
    // A uniform wind: the wind-speed map is one colour (the scale's top) over the whole plane.
    Window w;
    ScenarioState st = ScenarioState::defaults();
    st.fieldName = "uniform";
    st.parameters = {{"u0", 4.0}, {"v0", 0.0}};
    st.overlays = Overlays{};
    st.overlays.quiver = false;
    st.overlays.fastRegion = false;
    st.overlays.otherExtremals = false;
    st.overlays.baselines = false;
    st.overlays.windSpeed = true;
    w.load(st);
    const auto top = [](QRgb c) { return std::abs(qRed(c) - 245) < 12 && std::abs(qGreen(c) - 205) < 12 && std::abs(qBlue(c) - 160) < 12; };
    // Much wider than the window: the export shows more of x than the window does.
    QString error;
    const QString png = w.settings.path("wide.png");
    REQUIRE(w.window.exportView(png, QSize(2400, 600), &error));
    const QImage image(png);
    REQUIRE(image.size() == QSize(2400, 600));
    // The plane's columns near its left and right edges are covered by the map (they lie outside
    // the window's range, for which the image used to be computed).
    for (const double fx : {0.07, 0.93}) {
        int covered = 0;
        const int x = static_cast<int>(fx * image.width());
        for (int y = 0; y < image.height(); ++y)
            covered += top(image.pixel(x, y)) ? 1 : 0;
        INFO("column " << x);
        CHECK(covered > image.height() / 2);
    }
    // Nothing of the image outside the plane: its cells' centres lie half a cell inside the axes'
    // ranges, so that the cells' edges are the plane's (the image used to spill half a cell out).
    w.view().replot();
    const QCPColorMap* map = nullptr;
    for (int k = 0; k < w.view().plottableCount(); ++k)
        if (auto* m = qobject_cast<QCPColorMap*>(w.view().plottable(k)); m && m->visible())
            map = m;
    REQUIRE(map);
    const QCPColorMapData& d = *map->data();
    const QCPRange xr = w.view().xAxis->range(), yr = w.view().yAxis->range();
    const double hx = 0.5 * (d.keyRange().size()) / (d.keySize() - 1), hy = 0.5 * (d.valueRange().size()) / (d.valueSize() - 1);
    CHECK(d.keyRange().lower - hx == Approx(xr.lower).margin(1e-9 * xr.size()));
    CHECK(d.keyRange().upper + hx == Approx(xr.upper).margin(1e-9 * xr.size()));
    CHECK(d.valueRange().lower - hy == Approx(yr.lower).margin(1e-9 * yr.size()));
    CHECK(d.valueRange().upper + hy == Approx(yr.upper).margin(1e-9 * yr.size()));
}

TEST_CASE("PlaneView: the jet's wind arrows never all vanish, at any zoom", "[ui][plane][quiver]")
{
    // u = U·sin(π y/L) is zero on every whole multiple of L: a grid of whole steps sat on them.
    Window w;
    ScenarioState st = ScenarioState::defaults();
    st.fieldName = "jet";
    st.parameters = {{"U", 8.0}, {"L", 1.0}};
    st.start = Vec2(1.5, 0.5);
    w.load(st);
    REQUIRE(w.doc().state().overlays.quiver);
    for (int k = 0; k < 14; ++k) {
        INFO("zoom step " << k << ", visible width " << w.view().visibleBox().width() << " km");
        w.view().replot();
        CHECK_FALSE(w.view().windKeyRect().isEmpty()); // the key is drawn only for arrows of some length
        w.view().zoomBy(1.3);
    }
}

TEST_CASE("PlaneView: the optimal path's label keeps off the path", "[ui][plane][labels]")
{
    const bool presentation = GENERATE(false, true);
    const Vec2 start = GENERATE(Vec2(1.5, 1.0), Vec2(-1.5, 1.0), Vec2(0.7, -0.5), Vec2(2.0, 0.0), Vec2(0.0, 2.0));
    INFO("presentation " << presentation << ", A = (" << start.x() << ", " << start.y() << ")");
    Window w;
    w.window.setPresentationMode(presentation);
    ScenarioState st = ScenarioState::defaults();
    st.start = start;
    w.load(st);
    PlaneView& view = w.view();
    view.replot();
    const QVector<QPointF> path = pixels(view, w.doc().solution().best()->path);
    const QVector<PlacedLabel> labels = view.pathLabels();
    const auto it = std::find_if(labels.begin(), labels.end(), [](const PlacedLabel& l) { return l.text.startsWith(QLatin1String("T = ")); });
    REQUIRE(it != labels.end());
    CHECK_FALSE(crosses(path, it->rect));
}
