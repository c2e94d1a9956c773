#include "plane_view.h"

#include "core_text.h"

#include <zermelo/dynamics.hpp>

#include <QFileInfo>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QSvgGenerator>

#include <algorithm>
#include <cmath>

namespace zermelo::ui {

namespace {

QVector<QPointF> toPoints(const std::vector<PathSample>& path)
{
    QVector<QPointF> out;
    out.reserve(static_cast<qsizetype>(path.size()));
    for (const PathSample& s : path)
        out.push_back(QPointF(s.x, s.y));
    return out;
}

Polyline pathLine(const std::vector<PathSample>& path, const QString& label, bool headings)
{
    Polyline line;
    line.points = toPoints(path);
    if (headings)
        for (const PathSample& s : path)
            line.headings.push_back(s.beta);
    line.label = label;
    return line;
}

QString hours(double t) { return PlaneView::tr("%1 h").arg(QString::number(t, 'f', t < 0.1 ? 4 : 3)); }

QColor withAlpha(QColor c, int alpha)
{
    c.setAlpha(alpha);
    return c;
}

/// `text` broken at spaces into lines no wider than `width` pixels in `font` (a longer word keeps
/// a line of its own); its own line breaks stay.
QString wrapped(const QString& text, const QFont& font, double width)
{
    const QFontMetricsF fm(font);
    QStringList lines;
    for (const QString& paragraph : text.split(QLatin1Char('\n'))) {
        QString line;
        for (const QString& word : paragraph.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
            const QString longer = line.isEmpty() ? word : line + QLatin1Char(' ') + word;
            if (!line.isEmpty() && fm.horizontalAdvance(longer) > width) {
                lines << line;
                line = word;
            } else {
                line = longer;
            }
        }
        lines << line;
    }
    return lines.join(QLatin1Char('\n'));
}

} // namespace

PlaneView::PlaneView(model::ScenarioDocument* document, QWidget* parent)
    : QCustomPlot(parent)
    , m_doc(document)
{
    setObjectName(QStringLiteral("planeView"));
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(320, 240);
    setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    setNoAntialiasingOnDrag(false);
    xAxis2->setVisible(true);
    yAxis2->setVisible(true);
    xAxis2->setTickLabels(false);
    yAxis2->setTickLabels(false);
    connect(xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), xAxis2, qOverload<const QCPRange&>(&QCPAxis::setRange));
    connect(yAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), yAxis2, qOverload<const QCPRange&>(&QCPAxis::setRange));

    // Bottom to top.
    m_speedMap = new QCPColorMap(xAxis, yAxis);
    m_speedMap->setInterpolate(true);
    QCPColorGradient speedGradient;
    speedGradient.setColorStopAt(0.0, QColor(250, 250, 255));
    speedGradient.setColorStopAt(0.5, QColor(190, 215, 240));
    speedGradient.setColorStopAt(1.0, QColor(245, 205, 160));
    m_speedMap->setGradient(speedGradient);
    m_speedScale = new QCPColorScale(this);
    m_speedScale->setType(QCPAxis::atRight);
    m_speedScale->setGradient(speedGradient);
    m_speedMap->setColorScale(m_speedScale); // the scale joins the layout while the map is shown
    m_speedScale->setVisible(false);

    m_timeMap = new QCPColorMap(xAxis, yAxis);
    m_timeMap->setInterpolate(true);
    QCPColorGradient timeGradient;
    timeGradient.setColorStopAt(0.0, QColor(255, 250, 215));
    timeGradient.setColorStopAt(0.5, QColor(200, 230, 200));
    timeGradient.setColorStopAt(1.0, QColor(175, 195, 235));
    timeGradient.setNanHandling(QCPColorGradient::nhTransparent);
    m_timeScale = new QCPColorScale(this);
    m_timeScale->setType(QCPAxis::atRight);
    m_timeScale->setGradient(timeGradient);
    // Its range is the map's, not the user's: no dragging or wheel on it.
    m_timeScale->setRangeDrag(false);
    m_timeScale->setRangeZoom(false);
    m_timeMap->setColorScale(m_timeScale); // takes the scale's gradient; the scale joins the layout while the map is shown
    m_timeScale->setVisible(false);
    // The scales span exactly the height of the plane.
    m_scaleMargins = new QCPMarginGroup(this);
    axisRect()->setMarginGroup(QCP::msTop | QCP::msBottom, m_scaleMargins);

    m_region = new FastRegion(xAxis, yAxis);
    m_quiver = new QuiverPlot(xAxis, yAxis);
    m_isochrones = new PolylineSet(xAxis, yAxis);
    m_backward = new PolylineSet(xAxis, yAxis);
    m_fan = new PolylineSet(xAxis, yAxis);
    m_fronts = new PolylineSet(xAxis, yAxis);
    m_pursuit = new PolylineSet(xAxis, yAxis);
    m_straight = new PolylineSet(xAxis, yAxis);
    m_others = new PolylineSet(xAxis, yAxis);
    m_extras = new PolylineSet(xAxis, yAxis);
    m_ghost = new PolylineSet(xAxis, yAxis);
    m_optimal = new PolylineSet(xAxis, yAxis);
    m_labels = new PathLabels(xAxis, yAxis);
    // The optimal path's time first, then the baselines': they get the best places.
    m_labels->setSources({m_optimal, m_pursuit, m_straight, m_extras, m_others, m_fronts});
    m_markers = new MarkerSet(xAxis, yAxis);
    m_airship = new AirshipItem(xAxis, yAxis);
    m_airship->setVisible(false);

    // Everything that moves while A is dragged lives on its own buffered layer, so a drag redraws
    // only that layer; the wind, the region, the maps and the backward family stay cached below.
    addLayer(QStringLiteral("dynamic"), layer(QStringLiteral("main")), QCustomPlot::limAbove);
    m_dynamicLayer = layer(QStringLiteral("dynamic"));
    m_dynamicLayer->setMode(QCPLayer::lmBuffered);
    for (QCPLayerable* l : std::initializer_list<QCPLayerable*>{m_fan, m_fronts, m_pursuit, m_straight, m_others, m_extras,
                                                               m_ghost, m_optimal, m_labels, m_markers, m_airship})
        l->setLayer(m_dynamicLayer);

    m_message = new QCPItemText(this);
    m_message->setLayer(m_dynamicLayer);
    m_message->setClipToAxisRect(true);
    m_message->position->setType(QCPItemPosition::ptAbsolute); // placed by layoutMessage
    m_message->setPositionAlignment(Qt::AlignTop | Qt::AlignHCenter);
    m_message->setTextAlignment(Qt::AlignLeft | Qt::AlignTop);
    m_message->setBrush(QColor(255, 240, 235, 235));
    m_message->setPen(QPen(Palette::target, 1.5));
    m_message->setColor(QColor(140, 0, 0));
    m_message->setVisible(false);

    m_busy = new QCPItemText(this);
    m_busy->setLayer(m_dynamicLayer);
    m_busy->setClipToAxisRect(true);
    m_busy->position->setType(QCPItemPosition::ptAxisRectRatio);
    m_busy->position->setCoords(0.99, 0.01);
    m_busy->setPositionAlignment(Qt::AlignTop | Qt::AlignRight);
    m_busy->setBrush(QColor(255, 255, 255, 200));
    m_busy->setColor(QColor(90, 90, 90));
    m_busy->setVisible(false);

    // The labels of the paths keep clear of the markers, the legend, the wind key, the isochrones'
    // labels and the message.
    m_labels->setObstacles([this] {
        QVector<QRectF> out = m_markers->occupied();
        if (legend->visible())
            out.push_back(legend->outerRect());
        if (m_quiver->visible())
            out.push_back(m_quiver->keyRect());
        if (m_isochrones->visible())
            out += m_isochrones->drawnLabels();
        if (m_message->visible())
            out.push_back(messageRect());
        return out;
    });

    // The isochrones' labels (drawn with the map, below the paths) keep clear of the legend and
    // the wind key.
    m_isochrones->setLabelObstacles([this] {
        QVector<QRectF> out;
        if (legend->visible())
            out.push_back(legend->outerRect());
        if (m_quiver->visible())
            out.push_back(m_quiver->keyRect());
        return out;
    });

    legend->setVisible(true);
    axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
    legend->setBrush(QColor(255, 255, 255, 215));
    legend->setBorderPen(QPen(QColor(170, 170, 170)));

    m_refreshTimer.setSingleShot(true);
    m_refreshTimer.setInterval(0);
    connect(&m_refreshTimer, &QTimer::timeout, this, &PlaneView::doRefresh);
    m_viewTimer.setSingleShot(true);
    m_viewTimer.setInterval(250);
    connect(&m_viewTimer, &QTimer::timeout, this, [this] { m_doc->setView(visibleBox()); });
    connect(xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, &PlaneView::onRangeChanged);
    connect(yAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, &PlaneView::onRangeChanged);
    connect(this, &QCustomPlot::beforeReplot, this, &PlaneView::updateSpeedMap);

    connect(m_doc, &model::ScenarioDocument::scenarioChanged, this, &PlaneView::onScenarioChanged);
    connect(m_doc, &model::ScenarioDocument::solutionChanged, this, &PlaneView::onSolutionChanged);
    connect(m_doc, &model::ScenarioDocument::overlaysChanged, this, &PlaneView::onOverlaysChanged);
    connect(m_doc, &model::ScenarioDocument::viewChanged, this, &PlaneView::onDocumentViewChanged);
    connect(m_doc, &model::ScenarioDocument::busyChanged, this, [this](bool busy) {
        m_busy->setVisible(busy);
        refresh(false);
    });

    retranslateUi();
    applyStyle();
    m_box = m_doc->state().view;
    fitBox(m_box);
    onScenarioChanged();
    onSolutionChanged();
    onOverlaysChanged();
}

void PlaneView::retranslateUi()
{
    setToolTip(tr("Drag A (green) or B (red) to move them. Drag the background to pan, turn the wheel to zoom.\n"
                  "Keys: arrows pan, + and − zoom, Home resets the view."));
    xAxis->setLabel(tr("x (km)"));
    yAxis->setLabel(tr("y (km)"));
    m_speedMap->setName(tr("Wind speed |w| (km/h)"));
    m_speedScale->axis()->setLabel(tr("|w| (km/h)"));
    m_timeScale->axis()->setLabel(tr("Time to go (h)"));
    m_timeMap->setName(tr("Time-to-go map"));
    m_region->setName(tr("|w| > V: the wind is faster than the airship"));
    m_quiver->setName(tr("Wind w"));
    m_isochrones->setName(tr("Isochrones of the time to go"));
    m_backward->setName(tr("Extremals into B"));
    m_fan->setName(tr("Extremals from A"));
    m_fronts->setName(tr("Wavefronts from A"));
    m_pursuit->setName(tr("Pursuit (always point at B)"));
    m_straight->setName(tr("Straight ground track"));
    m_others->setName(tr("Other extremals through A and B"));
    m_extras->setName(tr("Optimal paths from the other starts"));
    m_ghost->setName(tr("Previous path (updating)"));
    m_optimal->setName(tr("Optimal path, arrows = heading β"));
    m_markers->setName(tr("Start A, target B"));
    m_airship->setName(tr("Airship"));
    m_busy->setText(tr("computing…"));
}

void PlaneView::changeEvent(QEvent* event)
{
    QCustomPlot::changeEvent(event);
    if (event->type() != QEvent::LanguageChange)
        return;
    retranslateUi();
    onScenarioChanged();
    onSolutionChanged();
    onOverlaysChanged();
    refresh(true);
}

void PlaneView::refresh(bool full)
{
    m_fullRefresh = m_fullRefresh || full;
    m_refreshTimer.start();
}

void PlaneView::doRefresh()
{
    if (m_fullRefresh) {
        m_fullRefresh = false;
        ++m_fullCount;
        replot(QCustomPlot::rpRefreshHint);
    } else {
        ++m_layerCount;
        // While A or B is dragged the faint families are drawn without antialiasing (the costliest
        // part of a frame); the frame after the release is drawn in full quality again.
        const bool smooth = !m_doc->interacting();
        for (PolylineSet* p : {m_fan, m_fronts, m_pursuit, m_straight, m_others, m_extras})
            p->setAntialiased(smooth);
        m_dynamicLayer->replot();
    }
}

void PlaneView::applyStyle()
{
    m_s = m_presentation ? 2.0 : 1.0;
    const double s = m_s;
    QFont base = font();
    const auto sized = [&base](double pt, bool bold = false) {
        QFont f = base;
        f.setPointSizeF(pt);
        f.setBold(bold);
        return f;
    };
    const QFont tickFont = sized(m_presentation ? 17 : 9.5);
    const QFont labelFont = sized(m_presentation ? 20 : 11);
    const QFont smallFont = sized(m_presentation ? 15 : 8.5);
    const QFont markerFont = sized(m_presentation ? 19 : 10, true);
    for (QCPAxis* a : {xAxis, yAxis, xAxis2, yAxis2}) {
        a->setTickLabelFont(tickFont);
        a->setLabelFont(labelFont);
        a->setBasePen(QPen(Qt::black, s));
        a->setTickPen(QPen(Qt::black, s));
        a->setSubTickPen(QPen(Qt::black, 0.7 * s));
        a->grid()->setPen(QPen(QColor(0, 0, 0, 30), 1, Qt::SolidLine));
        a->grid()->setZeroLinePen(QPen(QColor(0, 0, 0, 80), 1));
    }
    for (QCPColorScale* scale : {m_speedScale, m_timeScale}) {
        scale->axis()->setTickLabelFont(tickFont);
        scale->axis()->setLabelFont(labelFont);
        scale->axis()->setBasePen(QPen(Qt::black, s));
        scale->axis()->setTickPen(QPen(Qt::black, s));
        scale->axis()->setSubTickPen(QPen(Qt::black, 0.7 * s));
        scale->setBarWidth(static_cast<int>(std::lround(20 * s))); // QCP's 20 px, doubled on a projector
    }
    legend->setFont(smallFont);
    legend->setIconSize(QSize(static_cast<int>(26 * s), static_cast<int>(12 * s)));

    m_quiver->setPen(QPen(QColor(70, 70, 85, 200), 1.1 * s));
    m_quiver->setSpacing(m_presentation ? 70 : 46);
    m_quiver->setKeyFont(smallFont);
    m_region->setBrush(Palette::fast);
    m_isochrones->setPen(QPen(withAlpha(Palette::isochrone, 200), 1.0 * s));
    m_isochrones->setLabelFont(smallFont);
    m_backward->setPen(QPen(withAlpha(Palette::backward, 120), 0.9 * s));
    m_fan->setPen(QPen(withAlpha(Palette::fan, 120), 0.9 * s));
    m_fronts->setPen(QPen(withAlpha(Palette::front, 230), 1.8 * s, Qt::DashLine));
    m_fronts->setLabelFont(smallFont);
    m_fronts->setLabelPosition(0.5);
    m_pursuit->setPen(QPen(withAlpha(Palette::pursuit, 230), 2.0 * s, Qt::DashLine));
    m_pursuit->setLabelFont(smallFont);
    m_pursuit->setLabelPosition(0.6);
    m_straight->setPen(QPen(withAlpha(Palette::straight, 230), 2.0 * s, Qt::DashDotLine));
    m_straight->setLabelFont(smallFont);
    m_straight->setLabelPosition(0.4);
    m_others->setPen(QPen(withAlpha(Palette::other, 170), 1.6 * s, Qt::DashLine));
    m_others->setLabelFont(smallFont);
    m_others->setLabelPosition(0.55);
    m_extras->setPen(QPen(withAlpha(Palette::optimal, 210), 2.0 * s));
    m_extras->setLabelFont(smallFont);
    m_extras->setLabelPosition(0.15);
    m_extras->setHeadingArrows(false);
    m_ghost->setPen(QPen(QColor(120, 120, 120, 130), 2.0 * s, Qt::DotLine));
    m_optimal->setPen(QPen(Palette::optimal, 3.0 * s, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    m_optimal->setHeadingArrows(true, 75 * s, 20 * s);
    m_optimal->setLabelFont(sized(m_presentation ? 17 : 10, true));
    m_optimal->setLabelPosition(0.45);
    m_markers->setSizeScale(s);
    m_markers->setLabelFont(markerFont);
    m_airship->setSizeScale(m_presentation ? 1.6 : 1.0);
    m_airship->setLabelFont(smallFont);
    m_message->setFont(sized(m_presentation ? 20 : 11, true));
    m_message->setPadding(QMargins(10, 6, 10, 6));
    m_busy->setFont(smallFont);
    m_busy->setPadding(QMargins(6, 3, 6, 3));
}

void PlaneView::setPresentationMode(bool on)
{
    if (on == m_presentation)
        return;
    m_presentation = on;
    applyStyle();
    refresh();
}

void PlaneView::setLegendShown(bool on)
{
    m_legendShown = on;
    updateLegend();
    refresh();
}

void PlaneView::onScenarioChanged()
{
    const model::ScenarioState& st = m_doc->state();
    const model::Overlays& ov = st.overlays;
    m_quiver->setField(m_doc->field(), st.airspeed);
    m_quiver->setVisible(ov.quiver && m_doc->field());
    m_region->setField(m_doc->field(), st.airspeed);
    m_region->setVisible(ov.fastRegion && m_doc->field());
    m_speedMap->setVisible(ov.windSpeed && m_doc->field());
    m_speedDirty = true;
    m_timeMap->setVisible(ov.timeToGo && m_doc->mapResults().map);
    updateColorScales();
    m_isochrones->setVisible(ov.timeToGo);
    m_backward->setVisible(ov.backwardFamily);
    m_fan->setVisible(ov.forwardFan);
    m_fronts->setVisible(ov.wavefronts);
    m_pursuit->setVisible(ov.baselines);
    m_straight->setVisible(ov.baselines);
    m_others->setVisible(ov.otherExtremals);
    updateMarkers();
    updateMessage();
    updateLegend();
    const bool staticChanged = m_doc->field().get() != m_drawnField || st.airspeed != m_drawnAirspeed || !(ov == m_drawnOverlays);
    m_drawnField = m_doc->field().get();
    m_drawnAirspeed = st.airspeed;
    m_drawnOverlays = ov;
    refresh(staticChanged);
}

void PlaneView::updateMarkers()
{
    const model::ScenarioState& st = m_doc->state();
    QVector<MarkerSet::Marker> markers;
    const auto& extras = m_doc->extraSolutions();
    for (std::size_t k = 0; k < st.extraStarts.size(); ++k) {
        const bool failed = k < extras.size() && !extras[k].solution;
        markers.push_back({QPointF(st.extraStarts[k].x(), st.extraStarts[k].y()), QString(),
                           failed ? MarkerSet::Style::Failed : MarkerSet::Style::Extra});
    }
    markers.push_back({QPointF(st.target.x(), st.target.y()), tr("B"), MarkerSet::Style::Target});
    markers.push_back({QPointF(st.start.x(), st.start.y()), tr("A"), MarkerSet::Style::Start});
    m_markers->setMarkers(markers);
}

void PlaneView::onSolutionChanged()
{
    const Solution& sol = m_doc->solution();
    QVector<Polyline> optimal, others, extras, ghost;
    if (sol && sol.best()) {
        optimal.push_back(pathLine(sol.best()->path, tr("T = %1").arg(hours(sol.travelTime)), true));
        for (std::size_t k = 1; k < sol.candidates.size(); ++k)
            others.push_back(pathLine(sol.candidates[k].path, hours(sol.candidates[k].time), false));
    }
    if (m_doc->solving() && !m_doc->stalePath().empty())
        ghost.push_back(pathLine(m_doc->stalePath(), QString(), false));
    const bool severalStarts = m_doc->extraSolutions().size() > 0;
    for (const model::StartSolution& e : m_doc->extraSolutions())
        if (e.solution && e.solution.best())
            extras.push_back(pathLine(e.solution.best()->path, severalStarts ? hours(e.solution.travelTime) : QString(), false));
    m_optimal->setLines(optimal);
    m_others->setLines(others);
    m_extras->setLines(extras);
    m_ghost->setLines(ghost);
    if (!sol)
        m_airship->setVisible(false);
    updateMarkers();
    updateMessage();
    updateLegend();
    refresh(false);
}

void PlaneView::onOverlaysChanged()
{
    const model::FlightResults& fl = m_doc->flights();
    const auto baseline = [](const std::optional<BaselineResult>& r, const QString& name) {
        QVector<Polyline> lines;
        if (r && r->path.size() >= 2) {
            const QString label = r->arrived ? tr("%1: %2").arg(name, hours(r->time)) : tr("%1: never arrives").arg(name);
            lines.push_back(pathLine(r->path, label, false));
        }
        return lines;
    };
    m_pursuit->setLines(baseline(fl.pursuit, tr("pursuit")));
    m_straight->setLines(baseline(fl.straightTrack, tr("straight track")));

    QVector<Polyline> fan;
    const auto& members = fl.fan.members;
    const std::size_t fanStep = std::max<std::size_t>(1, members.size() / 72);
    for (std::size_t k = 0; k < members.size(); k += fanStep)
        fan.push_back(pathLine(members[k].path, QString(), false));
    m_fan->setLines(fan);

    QVector<Polyline> fronts;
    for (const Wavefront& w : fl.fronts) {
        std::size_t longest = 0;
        for (std::size_t k = 0; k < w.segments.size(); ++k)
            if (w.segments[k].size() > w.segments[longest].size())
                longest = k;
        for (std::size_t k = 0; k < w.segments.size(); ++k) {
            Polyline line;
            for (const Vec2& p : w.segments[k])
                line.points.push_back(QPointF(p.x(), p.y()));
            if (k == longest)
                line.label = tr("t = %1").arg(hours(w.time));
            fronts.push_back(line);
        }
    }
    m_fronts->setLines(fronts);

    QVector<Polyline> backward;
    const auto& bm = m_doc->backwardFamily().members;
    const std::size_t backStep = std::max<std::size_t>(1, bm.size() / 72);
    for (std::size_t k = 0; k < bm.size(); k += backStep)
        backward.push_back(pathLine(bm[k].path, QString(), false));
    m_backward->setLines(backward);

    const model::MapResults& mr = m_doc->mapResults();
    QVector<Polyline> iso;
    if (mr.map) {
        const TimeToGoMap& map = *mr.map;
        const GridSpec& g = map.grid;
        m_timeMap->data()->setSize(g.nx, g.ny);
        const double dx = g.box.width() / g.nx, dy = g.box.height() / g.ny;
        m_timeMap->data()->setRange(QCPRange(g.box.xMin + 0.5 * dx, g.box.xMax - 0.5 * dx),
                                    QCPRange(g.box.yMin + 0.5 * dy, g.box.yMax - 0.5 * dy));
        // The colours (and the scale) span the finite times; NaN cells (no extremal) stay transparent.
        double lo = INFINITY, hi = -INFINITY;
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i) {
                const double v = map.at(i, j);
                m_timeMap->data()->setCell(i, j, v);
                if (std::isfinite(v)) {
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
            }
        m_timeMapFinite = lo <= hi;
        if (!m_timeMapFinite) { // all transparent, and no scale
            lo = 0.0;
            hi = 1.0;
        } else if (!(hi > lo)) {
            hi = lo + 1e-3 * std::max(1.0, std::abs(lo));
        }
        m_timeMap->setDataRange(QCPRange(lo, hi));
        for (const Isoline& l : mr.isochrones) {
            // One label per level, on the segment nearest the view's centre-right.
            std::size_t labelAt = l.segments.size();
            double best = 1e300;
            for (std::size_t k = 0; k < l.segments.size(); ++k) {
                const Vec2 m = 0.5 * (l.segments[k][0] + l.segments[k][1]);
                const double d = std::abs(m.y() - g.box.yMin - 0.5 * g.box.height()) + std::abs(m.x() - g.box.xMax + 0.3 * g.box.width());
                if (d < best) {
                    best = d;
                    labelAt = k;
                }
            }
            for (std::size_t k = 0; k < l.segments.size(); ++k) {
                Polyline line;
                line.points = {QPointF(l.segments[k][0].x(), l.segments[k][0].y()),
                               QPointF(l.segments[k][1].x(), l.segments[k][1].y())};
                if (k == labelAt)
                    line.label = hours(l.level);
                iso.push_back(line);
            }
        }
    }
    m_timeMap->setVisible(mr.map && m_doc->state().overlays.timeToGo);
    updateColorScales();
    m_isochrones->setLines(iso);
    updateLegend();
    const void* backwardData = bm.empty() ? nullptr : bm.data();
    const bool staticChanged = backwardData != m_drawnBackward || bm.size() != m_drawnBackwardSize || mr.map.has_value() || m_drawnMap;
    m_drawnBackward = backwardData;
    m_drawnBackwardSize = bm.size();
    m_drawnMap = mr.map.has_value();
    refresh(staticChanged);
}

void PlaneView::updateMessage()
{
    const Solution& sol = m_doc->solution();
    QString text;
    if (!m_doc->field()) {
        text = tr("Invalid wind field: %1").arg(model::diagnosticText(m_doc->fieldError()));
    } else if (!sol && !m_doc->solving()) {
        const QString why = model::diagnosticText(sol.diagnostic);
        switch (sol.status) {
        case SolveStatus::Unreachable:
            text = tr("A cannot reach B: the wind is too strong.\n%1").arg(why);
            break;
        case SolveStatus::NotFound:
            text = tr("No extremal from A reaches B.\n%1").arg(why);
            break;
        case SolveStatus::InvalidInput:
            text = tr("Invalid scenario: %1").arg(why);
            break;
        case SolveStatus::IntegrationFailed:
            text = tr("The integration failed: %1").arg(why);
            break;
        case SolveStatus::Cancelled:
        case SolveStatus::Converged:
            text = why;
            break;
        }
    }
    m_messageText = text.trimmed();
    m_message->setText(m_messageText); // wrapped by layoutMessage
    m_message->setVisible(!m_messageText.isEmpty());
    layoutMessage();
}

void PlaneView::layoutMessage()
{
    if (!m_message->visible())
        return;
    // Bands of the plane the message may take, best first: the top right of the legend (if that
    // leaves room for lines of some 30 characters), the top below the legend, the bottom left of
    // the wind key. It is wrapped to the band's width and centred in it, and goes into the first
    // band where it covers neither the legend nor a marker (A, B, the extra starts, their labels)
    // nor much of the plane; where no band has room, only its first line is shown (the results
    // panel has the rest), and failing that too, it goes where it covers the least.
    const QRectF plane = axisRect()->rect();
    const double gap = 8.0;
    const QRectF legendBox = legend->visible() ? QRectF(legend->outerRect()) : QRectF();
    const double charWidth = QFontMetricsF(m_message->font()).averageCharWidth();
    struct Band {
        double left, right, y;
        bool top;
    };
    QVector<Band> bands;
    const double below = legendBox.isNull() ? plane.top() + gap : legendBox.bottom() + gap;
    if (!legendBox.isNull() && plane.right() - legendBox.right() - 2 * gap >= 30 * charWidth)
        bands.push_back({legendBox.right() + gap, plane.right() - gap, plane.top() + gap, true});
    bands.push_back({plane.left() + gap, plane.right() - gap, below, true});
    const QRectF key = m_quiver->visible() ? m_quiver->keyRect() : QRectF();
    bands.push_back({plane.left() + gap, plane.right() - gap - (key.isNull() ? 0.0 : key.width() + 10.0), plane.bottom() - gap, false});
    QStringList texts{m_messageText};
    if (const QString headline = m_messageText.section(QLatin1Char('\n'), 0, 0); headline != m_messageText)
        texts << headline;

    const QVector<QRectF> markers = m_markers->occupied();
    const QMargins pad = m_message->padding();
    const auto place = [&](const Band& b, const QString& text) {
        const double width = std::max(b.right - b.left, 1.0);
        const double textWidth = width - pad.left() - pad.right() - 2 * m_message->pen().widthF();
        m_message->setText(wrapped(text, m_message->font(), std::max(textWidth, 1.0)));
        m_message->setPositionAlignment((b.top ? Qt::AlignTop : Qt::AlignBottom) | Qt::AlignHCenter);
        m_message->position->setCoords(0.5 * (b.left + b.right), b.y);
        const QRectF r = messageRect();
        double cost = r.intersects(legendBox) ? 1e12 : 0.0;
        if (r.top() < plane.top() || r.bottom() > plane.bottom())
            cost += 1e6; // cut off
        if (r.height() > 0.45 * plane.height())
            cost += 1e4; // hides the plot
        for (const QRectF& m : markers)
            if (const QRectF i = r.intersected(m); !i.isEmpty())
                cost += i.width() * i.height();
        return cost;
    };
    std::pair<qsizetype, qsizetype> best{0, 0};
    double least = INFINITY;
    for (qsizetype t = 0; t < texts.size(); ++t)
        for (qsizetype k = 0; k < bands.size(); ++k) {
            const double cost = place(bands[k], texts[t]);
            if (cost <= 0.0)
                return;
            if (cost < least) {
                least = cost;
                best = {t, k};
            }
        }
    place(bands[best.second], texts[best.first]);
}

void PlaneView::updateLegend()
{
    const auto hasLines = [](const PolylineSet* s) { return s->visible() && !s->lines().isEmpty(); };
    const std::pair<QCPAbstractPlottable*, bool> entries[] = {
        {m_optimal, hasLines(m_optimal)},   {m_extras, hasLines(m_extras)},       {m_others, hasLines(m_others)},
        {m_ghost, hasLines(m_ghost)},       {m_pursuit, hasLines(m_pursuit)},     {m_straight, hasLines(m_straight)},
        {m_fan, hasLines(m_fan)},           {m_fronts, hasLines(m_fronts)},       {m_backward, hasLines(m_backward)},
        {m_isochrones, hasLines(m_isochrones)}, {m_quiver, m_quiver->visible()}, {m_region, m_region->visible()},
        {m_airship, m_airship->visible()}};
    QStringList names;
    if (m_legendShown)
        for (const auto& [p, wanted] : entries)
            if (wanted)
                names << p->name();
    // Legend items are layerables: recreating them invalidates the cached layers, so the legend
    // is rebuilt only when its entries change.
    if (names == m_drawnLegend && legend->itemCount() == names.size())
        return;
    m_drawnLegend = names;
    m_fullRefresh = true;
    legend->clearItems();
    if (m_legendShown)
        for (const auto& [p, wanted] : entries)
            if (wanted)
                p->addToLegend();
    legend->setVisible(m_legendShown && legend->itemCount() > 0);
}

void PlaneView::updateColorScales()
{
    // Right of the plane, the wind speed's first: the scale of each map that is switched on. The
    // time scale keeps its place while its map is being computed (it is drawn once the map is),
    // so that the plane, and the box the map is computed for, do not change when the map arrives.
    const model::Overlays& ov = m_doc->state().overlays;
    const bool timeWanted = ov.timeToGo && m_doc->field();
    const bool timeShown = timeWanted && m_timeMap->visible() && m_timeMapFinite;
    QList<QCPColorScale*> wanted;
    if (m_speedMap->visible())
        wanted << m_speedScale;
    if (timeWanted)
        wanted << m_timeScale;
    QList<QCPColorScale*> present;
    for (int col = 1; col < plotLayout()->columnCount(); ++col)
        if (auto* scale = plotLayout()->hasElement(0, col) ? qobject_cast<QCPColorScale*>(plotLayout()->element(0, col)) : nullptr)
            present << scale;
    if (m_timeScale->visible() != timeShown) {
        m_timeScale->setVisible(timeShown);
        m_fullRefresh = true;
    }
    if (present == wanted)
        return;
    for (QCPColorScale* scale : present) {
        plotLayout()->take(scale);
        scale->setMarginGroup(QCP::msTop | QCP::msBottom, nullptr);
    }
    plotLayout()->simplify();
    for (int k = 0; k < wanted.size(); ++k) {
        plotLayout()->addElement(0, k + 1, wanted[k]);
        wanted[k]->setMarginGroup(QCP::msTop | QCP::msBottom, m_scaleMargins);
    }
    m_speedScale->setVisible(m_speedMap->visible());
    m_fullRefresh = true;
}

void PlaneView::updateSpeedMap()
{
    if (!m_speedMap->visible() || !m_doc->field() || !m_speedDirty)
        return;
    m_speedDirty = false;
    const QCPRange xr = xAxis->range(), yr = yAxis->range();
    const int nx = 160, ny = std::clamp(static_cast<int>(160 * yr.size() / xr.size()), 16, 400);
    m_speedMap->data()->setSize(nx, ny);
    m_speedMap->data()->setRange(xr, yr);
    double maxSpeed = 0.0;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) {
            double x = 0, y = 0;
            m_speedMap->data()->cellToCoord(i, j, &x, &y);
            const double s = m_doc->field()->velocity(Vec2(x, y)).norm();
            m_speedMap->data()->setCell(i, j, s);
            if (std::isfinite(s))
                maxSpeed = std::max(maxSpeed, s);
        }
    m_speedMap->setDataRange(QCPRange(0.0, maxSpeed > 0 ? maxSpeed : 1.0));
}

void PlaneView::setAnimationTime(std::optional<double> t)
{
    m_animationTime = t;
    const Solution& sol = m_doc->solution();
    const bool show = t && sol && sol.best() && m_doc->field();
    if (show) {
        const auto& path = sol.best()->path;
        const double tt = std::clamp(*t, 0.0, path.back().t);
        auto it = std::lower_bound(path.begin(), path.end(), tt, [](const PathSample& s, double v) { return s.t < v; });
        PathSample s = it == path.end() ? path.back() : *it;
        if (it != path.begin() && it != path.end()) {
            const PathSample& a = *(it - 1);
            const double f = (tt - a.t) / std::max(it->t - a.t, 1e-300);
            s.x = a.x + f * (it->x - a.x);
            s.y = a.y + f * (it->y - a.y);
            s.beta = a.beta + f * wrapAngleSigned(it->beta - a.beta); // the samples' β lie in [0, 2π)
        }
        const Vec2 w = m_doc->field()->velocity(s.position());
        m_airship->setState(QPointF(s.x, s.y), s.beta, QPointF(w.x(), w.y()), m_doc->state().airspeed);
    }
    if (show != m_airship->visible()) {
        m_airship->setVisible(show);
        updateLegend();
    }
    refresh(false);
}

// --- view box -------------------------------------------------------------------------------

Box PlaneView::visibleBox() const
{
    return Box{xAxis->range().lower, xAxis->range().upper, yAxis->range().lower, yAxis->range().upper};
}

void PlaneView::fitBox(const Box& box)
{
    if (!box.valid())
        return;
    const QRect r = axisRect()->rect();
    const double w = std::max(r.width(), 10), h = std::max(r.height(), 10);
    const double kmPerPx = std::max(box.width() / w, box.height() / h);
    const double cx = 0.5 * (box.xMin + box.xMax), cy = 0.5 * (box.yMin + box.yMax);
    const bool wasFitting = std::exchange(m_fitting, true);
    xAxis->setRange(cx - 0.5 * w * kmPerPx, cx + 0.5 * w * kmPerPx);
    yAxis->setRange(cy - 0.5 * h * kmPerPx, cy + 0.5 * h * kmPerPx);
    m_fitting = wasFitting;
}

bool PlaneView::enforceAspect()
{
    const QRect r = axisRect()->rect();
    if (r.width() < 10 || r.height() < 10)
        return false;
    const double sx = xAxis->range().size() / r.width(), sy = yAxis->range().size() / r.height();
    if (std::abs(sx - sy) <= 1e-4 * std::max(sx, sy))
        return false;
    fitBox(m_box);
    return true;
}

void PlaneView::updateLayout()
{
    QCustomPlot::updateLayout();
    // The layout pass set up the tick vectors for the old ranges; lay out again for the new ones,
    // or the ticks (and their labels) would cover only the part of the axes seen before.
    if (enforceAspect())
        QCustomPlot::updateLayout();
    layoutMessage(); // for this size and legend (an export's too)
}

void PlaneView::onRangeChanged()
{
    m_speedDirty = true;
    m_fullRefresh = true;
    if (!m_fitting)
        m_box = visibleBox();
    m_viewTimer.start();
}

void PlaneView::onDocumentViewChanged()
{
    m_box = m_doc->state().view;
    fitBox(m_box);
    refresh();
}

void PlaneView::resetView()
{
    m_box = model::ScenarioState::defaults().view;
    const model::ScenarioState& st = m_doc->state();
    if (!st.extraStarts.empty() || !st.title.isEmpty())
        m_box = st.view;
    // Make sure A and B are inside.
    for (const Vec2& p : {st.start, st.target}) {
        const double m = 0.15 * std::max(m_box.width(), m_box.height());
        m_box.xMin = std::min(m_box.xMin, p.x() - m);
        m_box.xMax = std::max(m_box.xMax, p.x() + m);
        m_box.yMin = std::min(m_box.yMin, p.y() - m);
        m_box.yMax = std::max(m_box.yMax, p.y() + m);
    }
    fitBox(m_box);
    m_box = visibleBox();
    refresh();
}

void PlaneView::zoomBy(double factor)
{
    xAxis->scaleRange(factor, xAxis->range().center());
    yAxis->scaleRange(factor, yAxis->range().center());
    refresh();
}

void PlaneView::panBy(double fx, double fy)
{
    xAxis->moveRange(fx * xAxis->range().size());
    yAxis->moveRange(fy * yAxis->range().size());
    refresh();
}

// --- mouse and keys -------------------------------------------------------------------------

QPoint PlaneView::pixelOf(const Vec2& p) const
{
    return QPoint(static_cast<int>(std::lround(xAxis->coordToPixel(p.x()))),
                  static_cast<int>(std::lround(yAxis->coordToPixel(p.y()))));
}

Vec2 PlaneView::coordOf(const QPointF& pixel) const
{
    return Vec2(xAxis->pixelToCoord(pixel.x()), yAxis->pixelToCoord(pixel.y()));
}

PlaneView::Drag PlaneView::hit(const QPointF& pixel) const
{
    const double radius = 14.0 * m_s;
    const auto near = [&](const Vec2& p) {
        const QPointF d = pixel - QPointF(xAxis->coordToPixel(p.x()), yAxis->coordToPixel(p.y()));
        return std::hypot(d.x(), d.y()) <= radius;
    };
    if (near(m_doc->state().start))
        return Drag::Start;
    if (near(m_doc->state().target))
        return Drag::Target;
    return Drag::None;
}

void PlaneView::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton) {
        m_drag = hit(event->position());
        if (m_drag != Drag::None) {
            m_doc->beginInteraction();
            setCursor(Qt::ClosedHandCursor);
            event->accept();
            return;
        }
    }
    QCustomPlot::mousePressEvent(event);
}

void PlaneView::mouseMoveEvent(QMouseEvent* event)
{
    const Vec2 p = coordOf(event->position());
    emit cursorMoved(QPointF(p.x(), p.y()));
    if (m_drag != Drag::None) {
        if (m_drag == Drag::Start)
            m_doc->setStart(p);
        else
            m_doc->setTarget(p);
        event->accept();
        return;
    }
    if (!(event->buttons() & Qt::LeftButton))
        setCursor(hit(event->position()) != Drag::None ? Qt::OpenHandCursor : Qt::CrossCursor);
    QCustomPlot::mouseMoveEvent(event);
}

void PlaneView::mouseReleaseEvent(QMouseEvent* event)
{
    if (m_drag != Drag::None && event->button() == Qt::LeftButton) {
        const Vec2 p = coordOf(event->position());
        if (m_drag == Drag::Start)
            m_doc->setStart(p);
        else
            m_doc->setTarget(p);
        m_doc->endInteraction();
        m_drag = Drag::None;
        refresh(false); // once more with antialiasing
        setCursor(Qt::OpenHandCursor);
        event->accept();
        return;
    }
    QCustomPlot::mouseReleaseEvent(event);
}

void PlaneView::leaveEvent(QEvent* event)
{
    emit cursorMoved(QPointF(qQNaN(), qQNaN()));
    QCustomPlot::leaveEvent(event);
}

void PlaneView::keyPressEvent(QKeyEvent* event)
{
    switch (event->key()) {
    case Qt::Key_Left: panBy(-0.1, 0); break;
    case Qt::Key_Right: panBy(0.1, 0); break;
    case Qt::Key_Up: panBy(0, 0.1); break;
    case Qt::Key_Down: panBy(0, -0.1); break;
    case Qt::Key_Plus:
    case Qt::Key_Equal: zoomBy(0.8); break;
    case Qt::Key_Minus: zoomBy(1.25); break;
    case Qt::Key_Home: resetView(); break;
    default: QCustomPlot::keyPressEvent(event); return;
    }
    event->accept();
}

// --- queries and export ---------------------------------------------------------------------

QString PlaneView::messageText() const { return m_message->visible() ? m_messageText : QString(); }
bool PlaneView::messageShown() const { return m_message->visible(); }
std::optional<double> PlaneView::airshipHeading() const
{
    return m_airship->visible() ? std::optional<double>(m_airship->heading()) : std::nullopt;
}
QRectF PlaneView::messageRect() const
{
    return m_message->visible() ? QRectF(m_message->topLeft->pixelPosition(), m_message->bottomRight->pixelPosition()) : QRectF();
}
QVector<PlacedLabel> PlaneView::pathLabels() const { return m_labels->placed(); }
QVector<QRectF> PlaneView::isochroneLabels() const { return m_isochrones->visible() ? m_isochrones->drawnLabels() : QVector<QRectF>(); }
QRectF PlaneView::windKeyRect() const { return m_quiver->visible() ? m_quiver->keyRect() : QRectF(); }

int PlaneView::optimalPathPoints() const
{
    int n = 0;
    for (const Polyline& l : m_optimal->lines())
        n += static_cast<int>(l.points.size());
    return n;
}

QImage PlaneView::render(const QSize& size)
{
    const QSize s = size.isValid() ? size : this->size();
    const Box keep = m_box;
    const bool wasFitting = m_fitting;
    m_fitting = true; // the export's ranges must not become the requested box
    m_box = visibleBox();
    QImage image = toPixmap(s.width(), s.height()).toImage();
    m_box = keep;
    m_fitting = wasFitting;
    fitBox(m_box);
    replot(QCustomPlot::rpQueuedReplot);
    return image.convertToFormat(QImage::Format_RGB32);
}

bool PlaneView::exportTo(const QString& path, const QSize& size, QString* error)
{
    const auto fail = [error](const QString& m) {
        if (error)
            *error = m;
        return false;
    };
    if (size.width() < 16 || size.height() < 16 || size.width() > 20000 || size.height() > 20000)
        return fail(tr("The size %1 × %2 is out of range (16 to 20000 pixels).").arg(size.width()).arg(size.height()));
    const QString ext = QFileInfo(path).suffix().toLower();
    const Box keep = m_box;
    m_box = visibleBox();
    bool ok = false;
    if (ext == QLatin1String("png")) {
        ok = render(size).save(path, "PNG");
    } else if (ext == QLatin1String("pdf")) {
        m_fitting = true;
        ok = savePdf(path, size.width(), size.height(), QCP::epNoCosmetic, tr("Zermelo Navigator"),
                     tr("Zermelo navigation: plane view"));
        m_fitting = false;
    } else if (ext == QLatin1String("svg")) {
        QSvgGenerator gen;
        gen.setFileName(path);
        gen.setSize(size);
        gen.setViewBox(QRect(QPoint(0, 0), size));
        gen.setTitle(tr("Zermelo navigation: plane view"));
        gen.setDescription(tr("Exported by Zermelo Navigator"));
        QCPPainter painter;
        if (painter.begin(&gen)) {
            m_fitting = true;
            toPainter(&painter, size.width(), size.height());
            m_fitting = false;
            painter.end();
            ok = QFileInfo(path).size() > 0;
        }
    } else {
        m_box = keep;
        return fail(tr("Unknown export format \"%1\": use .png, .pdf or .svg.").arg(ext));
    }
    m_box = keep;
    fitBox(m_box);
    replot(QCustomPlot::rpQueuedReplot);
    if (!ok)
        return fail(tr("Could not write %1.").arg(QDir::toNativeSeparators(path)));
    return true;
}

} // namespace zermelo::ui
