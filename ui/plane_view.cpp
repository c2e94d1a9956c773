#include "plane_view.h"

#include "core_text.h"
#include "label_layout.h"
#include "language.h"
#include "plane_geometry.h"
#include "plane_style.h"
#include "zone_edit.h"

#include <zermelo/fields/gridded_field.hpp>

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>

#include <algorithm>
#include <cmath>
#include <limits>

namespace zermelo::ui {

namespace {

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

/// Adds the nanoseconds elapsed in its scope to a counter.
class StageTimer {
public:
    explicit StageTimer(qint64& total) : m_total(total) { m_clock.start(); }
    ~StageTimer() { m_total += m_clock.nsecsElapsed(); }
    StageTimer(const StageTimer&) = delete;
    StageTimer& operator=(const StageTimer&) = delete;

private:
    qint64& m_total;
    QElapsedTimer m_clock;
};

QCPColorGradient gradient(const QColor& low, const QColor& mid, const QColor& high)
{
    QCPColorGradient g;
    g.setColorStopAt(0.0, low);
    g.setColorStopAt(0.5, mid);
    g.setColorStopAt(1.0, high);
    return g;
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
    createColorMaps();
    createCurves();
    createItems();
    createZoneActions();
    legend->setVisible(true);
    axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
    legend->setBrush(QColor(255, 255, 255, 215));
    legend->setBorderPen(QPen(QColor(170, 170, 170)));
    connectDocument();

    retranslateUi();
    applyStyle();
    m_box = m_doc->state().view;
    fitBox(m_box);
    onScenarioChanged();
    onSolutionChanged();
    onOverlaysChanged();
}

void PlaneView::createColorMaps()
{
    // Bottom to top: the maps first.
    m_speedMap = new QCPColorMap(xAxis, yAxis);
    m_speedMap->setInterpolate(true);
    QCPColorGradient speedGradient = gradient(QColor(250, 250, 255), QColor(190, 215, 240), QColor(245, 205, 160));
    // A wind file's wind is NaN outside its data: nothing is painted there.
    speedGradient.setNanHandling(QCPColorGradient::nhTransparent);
    m_speedMap->setGradient(speedGradient);
    m_speedScale = new QCPColorScale(this);
    m_speedScale->setType(QCPAxis::atRight);
    m_speedScale->setGradient(speedGradient);
    // Its range is the wind's in view, not the user's: no dragging or wheel on it.
    m_speedScale->setRangeDrag(false);
    m_speedScale->setRangeZoom(false);
    m_speedMap->setColorScale(m_speedScale); // the scale joins the layout while the map is shown
    m_speedScale->setVisible(false);

    m_timeMap = new QCPColorMap(xAxis, yAxis);
    m_timeMap->setInterpolate(true);
    QCPColorGradient timeGradient = gradient(QColor(255, 250, 215), QColor(200, 230, 200), QColor(175, 195, 235));
    // Grey where B cannot be reached (no extremal): the unreachable region is drawn, not left out.
    timeGradient.setNanHandling(QCPColorGradient::nhNanColor);
    timeGradient.setNanColor(Palette::unreachable);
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
}

void PlaneView::createCurves()
{
    m_region = new FastRegion(xAxis, yAxis);
    m_quiver = new QuiverPlot(xAxis, yAxis);
    m_dataExtent = new PolylineSet(xAxis, yAxis);
    m_dataExtent->setLabelsDrawn(false);
    m_isochrones = new PolylineSet(xAxis, yAxis);
    // The no-fly zones over the maps and the wind, under the paths.
    m_zones = new NoFlyZones(xAxis, yAxis);
    m_backward = new PolylineSet(xAxis, yAxis);
    m_corridor = new PolylineSet(xAxis, yAxis);
    m_fan = new PolylineSet(xAxis, yAxis);
    m_fronts = new PolylineSet(xAxis, yAxis);
    m_caustic = new PolylineSet(xAxis, yAxis);
    m_cutLocus = new PolylineSet(xAxis, yAxis);
    m_pursuit = new PolylineSet(xAxis, yAxis);
    m_straight = new PolylineSet(xAxis, yAxis);
    m_others = new PolylineSet(xAxis, yAxis);
    m_extras = new PolylineSet(xAxis, yAxis);
    m_ghost = new PolylineSet(xAxis, yAxis);
    m_conjugate = new CrossMarks(xAxis, yAxis);
    m_optimal = new PolylineSet(xAxis, yAxis);
    m_draftItem = new ZoneDraft(xAxis, yAxis);
    m_labels = new PathLabels(xAxis, yAxis);
    // The optimal path's time first, then the baselines': they get the best places.
    m_labels->setSources({m_optimal, m_pursuit, m_straight, m_extras, m_others, m_cutLocus, m_caustic, m_fronts, m_corridor});
    m_markers = new MarkerSet(xAxis, yAxis);
    m_airship = new AirshipItem(xAxis, yAxis);
    m_airship->setVisible(false);
    m_failedKey = new LegendKey(xAxis, yAxis, LegendKey::Symbol::Cross);
    m_unreachableKey = new LegendKey(xAxis, yAxis, LegendKey::Symbol::Region);

    // Everything that moves while A is dragged lives on its own buffered layer, so a drag redraws
    // only that layer; the wind, the region, the maps and the backward family stay cached below.
    addLayer(QStringLiteral("dynamic"), layer(QStringLiteral("main")), QCustomPlot::limAbove);
    m_dynamicLayer = layer(QStringLiteral("dynamic"));
    m_dynamicLayer->setMode(QCPLayer::lmBuffered);
    for (QCPLayerable* l : std::initializer_list<QCPLayerable*>{m_corridor, m_fan, m_fronts, m_caustic, m_cutLocus, m_pursuit,
                                                               m_straight, m_others, m_extras, m_ghost, m_conjugate,
                                                               m_optimal, m_draftItem, m_labels, m_markers, m_airship})
        l->setLayer(m_dynamicLayer);
}

void PlaneView::createItems()
{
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
        if (m_conjugate->visible())
            out += m_conjugate->occupied();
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
    // The airship's arrow labels keep clear of the paths' labels (the optimal time among them)
    // and of the markers.
    m_airship->setLabelObstacles([this] {
        QVector<QRectF> out = m_markers->occupied();
        for (const PlacedLabel& l : m_labels->placed())
            out.push_back(l.rect);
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
}

void PlaneView::connectDocument()
{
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
    connect(m_doc, &model::ScenarioDocument::interactionChanged, this, [this](bool interacting) {
        if (!interacting)
            keepPathsInView(); // a drag of A or B, or of a slider, has ended
    });
    connect(m_doc, &model::ScenarioDocument::busyChanged, this, [this](bool busy) {
        m_busy->setVisible(busy);
        refresh(false);
    });
}

void PlaneView::retranslateUi()
{
    setLocale(model::interfaceLocale()); // the axes' numbers: QCustomPlot fixes its locale when built
    setToolTip(tr("Drag A (green) or B (red) to move them. Drag the background to pan, turn the wheel to zoom.\n"
                  "Keys: arrows pan, + and − zoom, Home resets the view.")
               + QLatin1Char('\n')
               + tr("No-fly zones: drag one to move it, its white handles to resize or reshape it; right-click for its menu."));
    setAccessibleName(tr("Plane"));
    xAxis->setLabel(tr("x (km)"));
    yAxis->setLabel(tr("y (km)"));
    m_speedMap->setName(tr("Wind speed |w| (km/h)"));
    m_speedScale->axis()->setLabel(tr("|w| (km/h)"));
    m_timeScale->axis()->setLabel(tr("Time to go (h)"));
    m_timeMap->setName(tr("Time-to-go map"));
    m_region->setName(tr("|w| > V: the wind is faster than the airship"));
    m_windName = tr("Wind w");
    m_windBrief = tr("Wind w");
    m_quiver->setName(m_windName);
    m_isochrones->setName(tr("Isochrones of the time to go"));
    m_dataExtent->setName(tr("Wind data (extent)"));
    m_zones->setName(tr("No-fly zones"));
    retranslateZoneActions();
    updateAccessibleDescription();
    m_backward->setName(tr("Extremals into B"));
    m_fan->setName(tr("Extremals from A"));
    m_fronts->setName(tr("Wavefronts from A"));
    m_caustic->setName(tr("Caustic: where the extremals from A focus"));
    m_cutLocus->setName(tr("Cut locus: two optimal paths from A meet"));
    m_corridor->setName(tr("Near-optimal corridor: extra time of a path through each point"));
    m_conjugate->setName(tr("Conjugate point: the extremal stops being optimal"));
    m_pursuit->setName(tr("Pursuit (always point at B)"));
    m_straight->setName(tr("Straight ground track"));
    m_others->setName(tr("Other extremals through A and B"));
    m_extras->setName(tr("Optimal paths from the other starts"));
    m_ghost->setName(tr("Previous path (updating)"));
    m_optimal->setName(tr("Optimal path, arrows = heading β"));
    m_markers->setName(tr("Start A, target B"));
    m_airship->setName(tr("Airship"));
    m_failedKey->setName(tr("×: a start from which B cannot be reached"));
    m_unreachableKey->setName(tr("Grey: B cannot be reached from there"));
    m_busy->setText(tr("computing…"));
    // The legend's short names, for a legend that would cover too much of the plane otherwise.
    m_briefNames = {{m_optimal, tr("Optimal path")},
                    {m_extras, tr("Other starts' optima")},
                    {m_others, tr("Other extremals")},
                    {m_ghost, tr("Previous path")},
                    {m_pursuit, tr("Pursuit")},
                    {m_straight, tr("Straight track")},
                    {m_conjugate, tr("Conjugate points")},
                    {m_caustic, tr("Caustic")},
                    {m_cutLocus, tr("Cut locus")},
                    {m_corridor, tr("Near-optimal corridor")},
                    {m_fan, tr("Extremals from A")},
                    {m_fronts, tr("Wavefronts")},
                    {m_backward, tr("Extremals into B")},
                    {m_isochrones, tr("Isochrones")},
                    {m_quiver, tr("Wind w")},
                    {m_dataExtent, tr("Wind data")},
                    {m_zones, tr("No-fly zones")},
                    {m_region, tr("|w| > V")},
                    {m_airship, tr("Airship")},
                    {m_failedKey, tr("× cannot reach B")},
                    {m_unreachableKey, tr("Grey: B unreachable")}};
    m_fullNames.clear();
    for (const auto& [p, brief] : m_briefNames)
        m_fullNames.insert(p, p->name());
    m_drawnLegend.clear(); // the notes' texts are words too
    m_windTimeDrawn = std::numeric_limits<double>::quiet_NaN(); // the wind's name says its time anew
}

void PlaneView::changeEvent(QEvent* event)
{
    QCustomPlot::changeEvent(event);
    if (event->type() != QEvent::LanguageChange)
        return;
    retranslateUi();
    m_drawn = {}; // the curves' labels are words too: rebuild them all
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
    StageTimer timer(m_stages.redraw);
    const qint64 labelsBefore = m_labels->layoutNanoseconds();
    // While A or B is dragged the faint families are drawn without antialiasing and without their
    // sub-pixel segments (the costliest part of a frame); the frame after the release is drawn in
    // full quality again.
    const bool smooth = !m_doc->interacting();
    for (PolylineSet* p : {m_fan, m_fronts, m_pursuit, m_straight, m_others, m_extras, m_caustic, m_cutLocus, m_corridor}) {
        p->setAntialiased(smooth);
        p->setSparse(!smooth);
    }
    m_optimal->setSparse(!smooth); // antialiased still
    m_ghost->setSparse(!smooth);
    if (m_fullRefresh) {
        fitLegend();
        m_fullRefresh = false;
        ++m_fullCount;
        ++m_stages.fullRedraws;
        replot(QCustomPlot::rpRefreshHint);
    } else {
        ++m_layerCount;
        ++m_stages.layerRedraws;
        m_dynamicLayer->replot();
    }
    m_stages.labels += m_labels->layoutNanoseconds() - labelsBefore;
}

void PlaneView::applyStyle()
{
    const PlaneStyle st = planeStyle(m_presentation, font());
    m_s = st.scale;
    for (QCPAxis* a : {xAxis, yAxis, xAxis2, yAxis2}) {
        a->setTickLabelFont(st.tickFont);
        a->setLabelFont(st.axisLabelFont);
        a->setBasePen(st.axisPen);
        a->setTickPen(st.tickPen);
        a->setSubTickPen(st.subTickPen);
        a->grid()->setPen(st.gridPen);
        a->grid()->setZeroLinePen(st.zeroLinePen);
    }
    for (QCPColorScale* scale : {m_speedScale, m_timeScale}) {
        scale->axis()->setTickLabelFont(st.tickFont);
        scale->axis()->setLabelFont(st.axisLabelFont);
        scale->axis()->setBasePen(st.axisPen);
        scale->axis()->setTickPen(st.tickPen);
        scale->axis()->setSubTickPen(st.subTickPen);
        scale->setBarWidth(st.colorBarWidth);
    }
    m_legendFont = st.smallFont;
    m_legendIconSize = st.legendIconSize;
    legend->setFont(st.smallFont);
    legend->setIconSize(st.legendIconSize);
    m_quiver->setPen(st.quiverPen);
    m_quiver->setSpacing(st.quiverSpacing);
    m_quiver->setKeyFont(st.smallFont);
    m_region->setBrush(Palette::fast);
    m_isochrones->setPen(st.isochrones);
    QPen extentPen(QColor(70, 70, 70), std::max(1.2, 1.5 * st.scale), Qt::DashLine);
    extentPen.setCosmetic(true);
    m_dataExtent->setPen(extentPen);
    m_zones->setSizeScale(st.scale);
    m_draftItem->setSizeScale(st.scale);
    m_isochrones->setLabelFont(st.smallFont);
    const std::pair<PolylineSet*, const CurveStyle*> curves[] = {
        {m_backward, &st.backward}, {m_fan, &st.fan},       {m_fronts, &st.fronts}, {m_pursuit, &st.pursuit},
        {m_straight, &st.straight}, {m_others, &st.others}, {m_extras, &st.extras}, {m_ghost, &st.ghost},
        {m_optimal, &st.optimal},   {m_caustic, &st.caustic}, {m_cutLocus, &st.cutLocus}, {m_corridor, &st.corridor}};
    for (const auto& [set, style] : curves) {
        set->setPen(style->pen);
        set->setLabelFont(style->labelFont);
        set->setLabelPosition(style->labelPosition);
    }
    m_optimal->setHeadingArrows(true, st.headingArrowSpacing, st.headingArrowLength);
    m_markers->setSizeScale(st.scale);
    m_conjugate->setPen(st.conjugateMark);
    m_conjugate->setSizeScale(st.scale);
    m_markers->setLabelFont(st.markerFont);
    m_airship->setSizeScale(st.airshipScale);
    m_airship->setLabelFont(st.smallFont);
    m_message->setFont(st.messageFont);
    m_message->setPadding(st.messagePadding);
    m_busy->setFont(st.smallFont);
    m_busy->setPadding(st.busyPadding);
}

void PlaneView::setPresentationMode(bool on)
{
    if (on == m_presentation)
        return;
    m_presentation = on;
    applyStyle();
    refresh(true); // the legend's size is fitted anew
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
    const bool fieldChanged = m_doc->revisions().field != m_drawn.field;
    if (fieldChanged) {
        m_quiver->setField(m_doc->field(), st.airspeed);
        m_region->setField(m_doc->field(), st.airspeed);
        m_speedDirty = true;
        m_windTimeDrawn = std::numeric_limits<double>::quiet_NaN();
        QVector<Polyline> extent;
        if (const auto* grid = dynamic_cast<const GriddedWindField*>(m_doc->field().get())) {
            const Box b = grid->extent();
            Polyline rect;
            rect.points = {{b.xMin, b.yMin}, {b.xMax, b.yMin}, {b.xMax, b.yMax}, {b.xMin, b.yMax}, {b.xMin, b.yMin}};
            extent.push_back(std::move(rect));
        }
        m_dataExtent->setLines(std::move(extent));
    }
    updateWindTime();
    const bool zonesChanged = !(st.obstacles == m_zones->zones());
    if (zonesChanged) {
        m_zones->setZones(st.obstacles);
        if (m_zones->selected() >= static_cast<int>(st.obstacles.size()))
            m_zones->setSelected(-1); // an undo took it away (a drag of it then changes nothing: dragZone)
        updateZoneActions();
        updateAccessibleDescription();
    }
    m_quiver->setVisible(ov.quiver && m_doc->field());
    m_region->setVisible(ov.fastRegion && m_doc->field());
    m_speedMap->setVisible(ov.windSpeed && m_doc->field());
    m_timeMap->setVisible(ov.timeToGo && m_doc->mapResults().map);
    updateColorScales();
    m_isochrones->setVisible(ov.timeToGo);
    m_backward->setVisible(ov.backwardFamily);
    m_fan->setVisible(ov.forwardFan);
    m_fronts->setVisible(ov.wavefronts);
    m_pursuit->setVisible(ov.baselines);
    m_straight->setVisible(ov.baselines);
    m_others->setVisible(ov.otherExtremals);
    m_conjugate->setVisible(ov.otherExtremals);
    m_caustic->setVisible(ov.caustic);
    m_cutLocus->setVisible(ov.cutLocus);
    m_corridor->setVisible(ov.corridor);
    updateMarkers();
    updateMessage();
    updateLegend();
    const bool staticChanged = fieldChanged || zonesChanged || !(ov == m_drawnOverlays);
    m_drawn.field = m_doc->revisions().field;
    m_drawnOverlays = ov;
    refresh(staticChanged);
}

void PlaneView::updateMarkers() { m_markers->setMarkers(model::markers(*m_doc)); }

double PlaneView::windTime() const
{
    const double depart = m_doc->state().depart;
    return depart + (m_airshipTime ? *m_airshipTime : m_windOffset);
}

void PlaneView::setWindOffset(double hours)
{
    if (!std::isfinite(hours) || hours == m_windOffset)
        return;
    m_windOffset = hours;
    updateWindTime();
    updateLegend();
}

void PlaneView::updateWindTime()
{
    const double t = windTime();
    const bool varying = m_doc->timeVarying();
    // The legend names the clock time of the wind drawn where it is not the departure's.
    const bool away = varying && std::abs(t - m_doc->state().depart) > 1e-12;
    const QString full = away ? tr("Wind w at %1 h").arg(model::formatTime(t)) : m_windName;
    const QString brief = away ? tr("Wind at %1 h").arg(model::formatTime(t)) : m_windBrief;
    setNames(m_quiver, full, brief);
    m_quiver->setTime(t);
    m_region->setTime(t);
    // A stationary wind is the same at every time: nothing to draw again.
    if (varying && !(t == m_windTimeDrawn)) {
        m_windTimeDrawn = t;
        m_speedDirty = true;
        refresh(true);
    }
}

void PlaneView::onSolutionChanged()
{
    if (m_doc->revisions().solution != m_drawn.solution) {
        StageTimer timer(m_stages.geometry);
        model::SolutionLines lines = model::solutionLines(*m_doc);
        m_optimal->setLines(std::move(lines.optimal));
        m_others->setLines(std::move(lines.others));
        m_extras->setLines(std::move(lines.extras));
        m_ghost->setLines(std::move(lines.ghost));
        m_conjugate->setPoints(model::conjugatePoints(m_doc->solution()));
        m_drawn.solution = m_doc->revisions().solution;
        keepPathsInView();
    }
    if (!m_doc->solution()) {
        m_airship->setVisible(false);
        if (m_airshipTime) {
            m_airshipTime.reset();
            updateWindTime();
        }
    }
    updateMarkers();
    updateMessage();
    updateLegend();
    refresh(false);
}

void PlaneView::onOverlaysChanged()
{
    const model::Revisions& now = m_doc->revisions();
    const bool backwardChanged = now.backward != m_drawn.backward, mapChanged = now.map != m_drawn.map;
    {
        StageTimer timer(m_stages.geometry);
        if (now.flights != m_drawn.flights)
            updateFlightCurves();
        if (now.theory != m_drawn.theory) {
            m_caustic->setLines(model::causticLines(m_doc->theory()));
            m_cutLocus->setLines(model::cutLocusLines(m_doc->theory()));
        }
        if (now.corridor != m_drawn.corridor)
            m_corridor->setLines(model::corridorLines(m_doc->corridor()));
        if (backwardChanged)
            updateBackwardCurves();
        if (mapChanged)
            updateTimeMap();
    }
    m_drawn.flights = now.flights;
    m_drawn.backward = now.backward;
    m_drawn.map = now.map;
    m_drawn.theory = now.theory;
    m_drawn.corridor = now.corridor;
    m_timeMap->setVisible(m_doc->mapResults().map && m_doc->state().overlays.timeToGo);
    updateColorScales();
    updateMessage();
    updateLegend();
    refresh(backwardChanged || mapChanged);
}

void PlaneView::updateFlightCurves()
{
    const model::FlightResults& fl = m_doc->flights();
    m_pursuit->setLines(model::baselineLines(fl.pursuit, tr("pursuit")));
    m_straight->setLines(model::baselineLines(fl.straightTrack, tr("straight track")));
    m_fan->setLines(model::familyLines(fl.fan, m_doc->overlayTuning().drawnMembers));
    m_fronts->setLines(model::wavefrontLines(fl.fronts));
}

void PlaneView::updateBackwardCurves()
{
    m_backward->setLines(model::familyLines(m_doc->backwardFamily(), m_doc->overlayTuning().drawnMembers));
}

void PlaneView::updateTimeMap()
{
    const model::MapResults& mr = m_doc->mapResults();
    m_isochrones->setLines(model::isochroneLines(mr));
    m_timeMapUnreachable = false;
    if (!mr.map)
        return;
    const TimeToGoMap& map = *mr.map;
    const GridSpec& g = map.grid;
    m_timeMap->data()->setSize(g.nx, g.ny);
    const double dx = g.box.width() / g.nx, dy = g.box.height() / g.ny;
    m_timeMap->data()->setRange(QCPRange(g.box.xMin + 0.5 * dx, g.box.xMax - 0.5 * dx),
                                QCPRange(g.box.yMin + 0.5 * dy, g.box.yMax - 0.5 * dy));
    // The colours (and the scale) span the finite times; NaN cells (no extremal) stay transparent.
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            const double t = map.at(i, j);
            m_timeMap->data()->setCell(i, j, t);
            m_timeMapUnreachable = m_timeMapUnreachable || !std::isfinite(t);
        }
    const model::TimeRange range = model::timeRange(map);
    m_timeMapFinite = range.finite;
    m_timeMap->setDataRange(QCPRange(range.lo, range.hi));
}

void PlaneView::updateMessage()
{
    m_messageText = model::failureMessage(*m_doc);
    m_message->setText(m_messageText); // wrapped by layoutMessage
    m_message->setVisible(!m_messageText.isEmpty());
    layoutMessage();
}

QRectF PlaneView::busyRect() const
{
    const QRectF plane = axisRect()->rect();
    const QFontMetricsF fm(m_busy->font());
    const QMargins pad = m_busy->padding();
    const double w = fm.horizontalAdvance(m_busy->text()) + pad.left() + pad.right() + 2.0;
    const double h = fm.height() + pad.top() + pad.bottom() + 2.0;
    // Where position (0.99, 0.01) of the axis rect, aligned top right, puts it.
    return QRectF(plane.left() + 0.99 * plane.width() - w, plane.top() + 0.01 * plane.height(), w, h);
}

void PlaneView::layoutMessage()
{
    if (!m_message->visible())
        return;
    // The message is wrapped to a band's width and centred in it, and goes into the first band
    // where it covers neither the legend nor a marker (A, B, the extra starts, their labels) nor
    // much of the plane; where no band has room, only its first line is shown (the results panel
    // has the rest), and failing that too, it goes where it covers the least (label_layout).
    const QRectF plane = axisRect()->rect();
    const QRectF legendBox = legend->visible() ? QRectF(legend->outerRect()) : QRectF();
    const QVector<model::MessageBand> bands =
        model::messageBands(plane, legendBox, m_quiver->visible() ? m_quiver->keyRect() : QRectF(),
                     QFontMetricsF(m_message->font()).averageCharWidth());
    QStringList texts{m_messageText};
    if (const QString headline = m_messageText.section(QLatin1Char('\n'), 0, 0); headline != m_messageText)
        texts << headline;
    const QVector<QRectF> markerBoxes = m_markers->occupied();
    const QVector<QRectF> keepClear{busyRect()}; // the tag comes and goes with the background jobs: its corner stays free
    const QMargins pad = m_message->padding();
    // Places the message in a band and measures where QCustomPlot puts it.
    const auto place = [&](std::size_t candidate) {
        const model::MessageBand& b = bands[static_cast<qsizetype>(candidate % static_cast<std::size_t>(bands.size()))];
        const QString& text = texts[static_cast<qsizetype>(candidate / static_cast<std::size_t>(bands.size()))];
        const double width = std::max(b.right - b.left, 1.0);
        const double textWidth = width - pad.left() - pad.right() - 2 * m_message->pen().widthF();
        m_message->setText(wrapped(text, m_message->font(), std::max(textWidth, 1.0)));
        m_message->setPositionAlignment((b.top ? Qt::AlignTop : Qt::AlignBottom) | Qt::AlignHCenter);
        m_message->position->setCoords(0.5 * (b.left + b.right), b.y);
        return model::messageCost(messageRect(), plane, legendBox, markerBoxes, keepClear);
    };
    place(model::cheapest(static_cast<std::size_t>(texts.size() * bands.size()), place));
}

void PlaneView::setLegendBrief(bool brief)
{
    m_legendBrief = brief;
    for (const auto& [p, name] : m_briefNames)
        p->setName(brief ? name : m_fullNames.value(p, p->name()));
    for (int k = 0; k < legend->itemCount(); ++k)
        if (auto* note = dynamic_cast<NoteLegendItem*>(legend->item(k)))
            note->setBrief(brief);
}

void PlaneView::fitLegend()
{
    // At most a fifth of the plane: the style's size with the full names, smaller to a readable
    // least (16 px on a projector, 10 px otherwise), then the short names likewise; then into the
    // corner where it covers the least of what is drawn.
    const QRect plane = axisRect()->rect();
    if (!legend->visible() || plane.width() < 100 || plane.height() < 100 || m_legendFont.pointSizeF() <= 0)
        return;
    const double room = kLegendShare * plane.width() * plane.height();
    const int leastPixels = m_presentation ? 16 : 10;
    const auto fits = [&] {
        const QSize need = legend->minimumOuterSizeHint();
        return double(need.width()) * need.height() <= room && need.width() <= 0.7 * plane.width()
            && need.height() <= 0.8 * plane.height();
    };
    const auto scaled = [this](double scale) {
        QFont font = m_legendFont;
        font.setPointSizeF(m_legendFont.pointSizeF() * scale);
        return font;
    };
    const auto apply = [&](double scale) {
        const QFont font = scaled(scale);
        legend->setFont(font);
        // Icons no taller than the text: the rows are as tall as the type needs.
        const int textHeight = QFontMetrics(font).height();
        legend->setIconSize(QSize(static_cast<int>(m_legendIconSize.width() * scale),
                                  std::min(static_cast<int>(m_legendIconSize.height() * scale), textHeight)));
    };
    const auto readable = [&](double scale) { return QFontInfo(scaled(scale)).pixelSize() >= leastPixels; };
    bool done = false;
    for (const bool brief : {false, true}) {
        setLegendBrief(brief);
        for (double scale = 1.0; !done && (scale == 1.0 || readable(scale)); scale -= 0.05) {
            apply(scale);
            done = fits();
        }
        if (done)
            break;
    }
    if (!done) { // the least readable size with the short names: View → Show legend hides it
        double scale = 1.0;
        while (scale > 0.3 && readable(scale - 0.05))
            scale -= 0.05;
        apply(scale);
    }
    placeLegend();
    m_legendFittedFor = plane.size();
}

void PlaneView::placeLegend()
{
    // The corner where the legend covers the least: the optimal path (the airship flies along it
    // in Play) most, the markers and the wind key as much, the other curves a little.
    const QRect plane = axisRect()->rect();
    const QSize need = legend->minimumOuterSizeHint();
    const int margin = 6; // the inset layout's own distance from the axis rect's edges
    const Qt::Alignment corners[] = {Qt::AlignTop | Qt::AlignLeft, Qt::AlignTop | Qt::AlignRight,
                                     Qt::AlignBottom | Qt::AlignLeft, Qt::AlignBottom | Qt::AlignRight};
    const auto boxAt = [&](Qt::Alignment a) {
        const int x = a & Qt::AlignLeft ? plane.left() + margin : plane.right() - margin - need.width();
        const int y = a & Qt::AlignTop ? plane.top() + margin : plane.bottom() - margin - need.height();
        return QRectF(x, y, need.width(), need.height());
    };
    const auto pointsCost = [this](const PolylineSet* set, const QRectF& box, double weight) {
        double cost = 0.0;
        if (!set->visible())
            return cost;
        for (const Polyline& line : set->lines()) {
            const qsizetype step = std::max<qsizetype>(1, line.points.size() / 200);
            for (qsizetype k = 0; k < line.points.size(); k += step)
                if (box.contains(xAxis->coordToPixel(line.points[k].x()), yAxis->coordToPixel(line.points[k].y())))
                    cost += weight;
        }
        return cost;
    };
    const auto overlap = [](const QRectF& a, const QRectF& b) {
        const QRectF i = a.intersected(b);
        return i.isEmpty() ? 0.0 : i.width() * i.height();
    };
    const QVector<model::Marker>& markers = m_markers->markers();
    Qt::Alignment best = corners[0];
    double bestCost = std::numeric_limits<double>::infinity();
    for (const Qt::Alignment a : corners) {
        const QRectF box = boxAt(a);
        double cost = pointsCost(m_optimal, box, 50.0) + pointsCost(m_extras, box, 10.0);
        for (const PolylineSet* set : {m_others, m_pursuit, m_straight, m_caustic, m_cutLocus, m_fronts})
            cost += pointsCost(set, box, 3.0);
        for (const QRectF& r : m_markers->occupied())
            cost += 5.0 * overlap(box, r);
        // A point hidden is worse than a stretch of a curve: A, B and the other starts most, the
        // × of a start that cannot reach B less (the legend explains it).
        for (const model::Marker& m : markers) {
            const QRectF near = box.adjusted(-8 * m_s, -8 * m_s, 8 * m_s, 8 * m_s);
            if (near.contains(xAxis->coordToPixel(m.position.x()), yAxis->coordToPixel(m.position.y())))
                cost += m.style == model::MarkerStyle::Failed ? 4000.0 : 20000.0;
        }
        if (m_quiver->visible())
            cost += 2.0 * overlap(box, m_quiver->keyRect());
        cost += overlap(box, busyRect());
        if (cost < bestCost - 1e-9) {
            bestCost = cost;
            best = a;
        }
    }
    axisRect()->insetLayout()->setInsetAlignment(0, best);
}

void PlaneView::setNames(PlainPlottable* p, const QString& full, const QString& brief)
{
    m_fullNames.insert(p, full);
    for (auto& [q, name] : m_briefNames)
        if (q == p)
            name = brief;
    p->setName(m_legendBrief ? brief : full); // as fitLegend chose
}

void PlaneView::updateClockNames()
{
    const bool varying = m_doc->timeVarying();
    const model::FlightResults& fl = m_doc->flights();
    const model::MapResults& mr = m_doc->mapResults();
    const std::optional<double> arrival = m_doc->backwardResults().arrival;
    const QString leaving = model::formatClock(fl.depart), theoryLeaving = model::formatClock(m_doc->theory().depart);
    if (varying) {
        setNames(m_fan, tr("Extremals from A (leaving at %1)").arg(leaving), tr("Extremals from A (%1)").arg(leaving));
        setNames(m_fronts, tr("Wavefronts from A (leaving at %1)").arg(leaving), tr("Wavefronts (%1)").arg(leaving));
        setNames(m_pursuit, tr("Pursuit (always point at B), leaving at %1").arg(leaving), tr("Pursuit (%1)").arg(leaving));
        setNames(m_straight, tr("Straight ground track, leaving at %1").arg(leaving), tr("Straight track (%1)").arg(leaving));
        setNames(m_caustic, tr("Caustic: where the extremals from A leaving at %1 focus").arg(theoryLeaving),
                 tr("Caustic (%1)").arg(theoryLeaving));
        setNames(m_cutLocus, tr("Cut locus: two optimal paths from A leaving at %1 meet").arg(theoryLeaving),
                 tr("Cut locus (%1)").arg(theoryLeaving));
    } else {
        setNames(m_fan, tr("Extremals from A"), tr("Extremals from A"));
        setNames(m_fronts, tr("Wavefronts from A"), tr("Wavefronts"));
        setNames(m_pursuit, tr("Pursuit (always point at B)"), tr("Pursuit"));
        setNames(m_straight, tr("Straight ground track"), tr("Straight track"));
        setNames(m_caustic, tr("Caustic: where the extremals from A focus"), tr("Caustic"));
        setNames(m_cutLocus, tr("Cut locus: two optimal paths from A meet"), tr("Cut locus"));
    }
    if (varying && arrival) {
        const QString at = model::formatClock(*arrival);
        setNames(m_backward, tr("Extremals into B (arriving at %1)").arg(at), tr("Extremals into B (%1)").arg(at));
    } else {
        setNames(m_backward, tr("Extremals into B"), tr("Extremals into B"));
    }
    QString scaleTitle;
    if (mr.fromStart) {
        const QString at = model::formatClock(mr.depart);
        setNames(m_isochrones, tr("Isochrones of the time from A (leaving at %1)").arg(at), tr("Isochrones from A (%1)").arg(at));
        m_timeMap->setName(tr("Time from A (leaving at %1)").arg(at));
        scaleTitle = tr("Time from A (h), leaving at %1").arg(at);
    } else {
        setNames(m_isochrones, tr("Isochrones of the time to go"), tr("Isochrones"));
        m_timeMap->setName(tr("Time-to-go map"));
        scaleTitle = tr("Time to go (h)");
    }
    if (m_timeScale->axis()->label() != scaleTitle) {
        m_timeScale->axis()->setLabel(scaleTitle);
        m_fullRefresh = true;
    }
}

void PlaneView::updateLegend()
{
    updateClockNames();
    const auto hasLines = [](const PolylineSet* s) { return s->visible() && !s->lines().isEmpty(); };
    const model::ScenarioState& st = m_doc->state();
    const model::Overlays& ov = st.overlays;
    const Box view = visibleBox();
    const auto inView = [&view](const PolylineSet* s) {
        for (const Polyline& line : s->lines())
            for (const QPointF& p : line.points)
                if (p.x() >= view.xMin && p.x() <= view.xMax && p.y() >= view.yMin && p.y() <= view.yMax)
                    return true;
        return false;
    };
    // Overlays that are on but draw nothing say why, in grey (once their results are in).
    QHash<const PlainPlottable*, std::pair<QString, QString>> notes; // full and brief
    const model::TheoryResults& theory = m_doc->theory();
    if (ov.caustic && !m_doc->busy() && !inView(m_caustic))
        notes.insert(m_caustic, {theory.error ? tr("No caustic: %1").arg(model::diagnosticText(theory.error))
                                              : tr("No caustic in view: the extremals from A do not focus here"),
                                 tr("No caustic in view")});
    if (ov.cutLocus && !m_doc->busy() && !inView(m_cutLocus))
        notes.insert(m_cutLocus, {theory.error ? tr("No cut locus: %1").arg(model::diagnosticText(theory.error))
                                               : tr("No cut locus in view: one optimal path from A reaches each point"),
                                  tr("No cut locus in view")});
    if (m_doc->timeVarying()) {
        // The corridor needs the time to go to B of every place, which has no meaning without a
        // fixed arrival in a wind that changes with time: it says so, instead of an error or nothing.
        if (ov.corridor)
            notes.insert(m_corridor, {tr("Near-optimal corridor: not drawn for a wind that changes with time "
                                         "(the time to go to B depends on when the airship is there)"),
                                      tr("Corridor: steady winds only")});
        // The family into B arrives when the optimal path does: without one it has no arrival time.
        if (ov.backwardFamily && m_doc->backwardResults().noArrival)
            notes.insert(m_backward, {tr("Extremals into B: not drawn without an optimal path, whose arrival they share"),
                                      tr("Extremals into B: no arrival time")});
    }
    if (ov.otherExtremals && m_doc->solution() && m_doc->solution().best() && !hasLines(m_others))
        notes.insert(m_others, {tr("No other extremal through A and B"), tr("No other extremal")});
    if (ov.fastRegion && m_region->visible() && !fastInView())
        notes.insert(m_region, {tr("|w| > V nowhere in view"), tr("No |w| > V in view")});
    const QVector<model::Marker>& shownMarkers = m_markers->markers();
    const bool failedStart = std::any_of(shownMarkers.begin(), shownMarkers.end(),
                                         [](const model::Marker& m) { return m.style == model::MarkerStyle::Failed; });
    const bool unreachableCells = m_timeMap->visible() && m_timeMapUnreachable;
    const std::pair<PlainPlottable*, bool> entries[] = {
        {m_optimal, hasLines(m_optimal)},   {m_extras, hasLines(m_extras)},       {m_others, hasLines(m_others)},
        {m_ghost, hasLines(m_ghost)},       {m_pursuit, hasLines(m_pursuit)},     {m_straight, hasLines(m_straight)},
        {m_conjugate, m_conjugate->visible() && !m_conjugate->points().isEmpty()},
        {m_caustic, hasLines(m_caustic)},   {m_cutLocus, hasLines(m_cutLocus)},   {m_corridor, hasLines(m_corridor)},
        {m_fan, hasLines(m_fan)},           {m_fronts, hasLines(m_fronts)},       {m_backward, hasLines(m_backward)},
        {m_isochrones, hasLines(m_isochrones)}, {m_unreachableKey, unreachableCells}, {m_failedKey, failedStart},
        {m_zones, !m_zones->zones().empty()},
        {m_quiver, m_quiver->visible()},    {m_dataExtent, hasLines(m_dataExtent)},
        {m_region, m_region->visible()},    {m_airship, m_airship->visible()}};
    QStringList names;
    if (m_legendShown)
        for (const auto& [p, wanted] : entries) {
            if (const auto note = notes.constFind(p); note != notes.constEnd())
                names << note->first;
            else if (wanted)
                names << m_fullNames.value(p, p->name());
        }
    // Legend items are layerables: recreating them invalidates the cached layers, so the legend
    // is rebuilt only when its entries change.
    if (names == m_drawnLegend && legend->itemCount() == names.size())
        return;
    m_drawnLegend = names;
    m_fullRefresh = true;
    legend->clearItems();
    if (m_legendShown)
        for (const auto& [p, wanted] : entries) {
            if (const auto note = notes.constFind(p); note != notes.constEnd())
                legend->addItem(new NoteLegendItem(legend, p, note->first, note->second));
            else if (wanted)
                p->addToLegend();
        }
    legend->setVisible(m_legendShown && legend->itemCount() > 0);
}

std::optional<Box> PlaneView::dataExtentDrawn() const
{
    if (!m_dataExtent->visible() || m_dataExtent->lines().isEmpty() || m_dataExtent->lines().front().points.size() < 3)
        return std::nullopt;
    const QVector<QPointF>& p = m_dataExtent->lines().front().points;
    return Box{p[0].x(), p[2].x(), p[0].y(), p[2].y()};
}

bool PlaneView::fastInView() const
{
    const WindFieldPtr& field = m_doc->field();
    if (!field)
        return false;
    const Box view = visibleBox();
    const double v = m_doc->state().airspeed;
    const double t = windTime();
    constexpr int n = 32;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const Vec2 p(view.xMin + view.width() * i / n, view.yMin + view.height() * j / n);
            if (field->velocity(p, t).norm() > v)
                return true;
        }
    return false;
}

void PlaneView::updateColorScales()
{
    // Right of the plane, the wind speed's first: the scale of each map that is switched on. The
    // time scale keeps its place while its map is being computed (it is drawn once the map is),
    // so that the plane, and the box the map is computed for, do not change when the map arrives.
    const model::Overlays& ov = m_doc->state().overlays;
    const bool timeWanted = ov.timeToGo && m_doc->field(); // in a wind that changes with time, the time from A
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
    // Cell centres half a cell inside: the image covers the plane exactly and spills nowhere (an
    // SVG export does not clip it), as the time-to-go map's.
    const double dx = xr.size() / nx, dy = yr.size() / ny;
    m_speedMap->data()->setRange(QCPRange(xr.lower + 0.5 * dx, xr.upper - 0.5 * dx),
                                 QCPRange(yr.lower + 0.5 * dy, yr.upper - 0.5 * dy));
    double maxSpeed = 0.0;
    const double t = windTime();
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) {
            double x = 0, y = 0;
            m_speedMap->data()->cellToCoord(i, j, &x, &y);
            const double s = m_doc->field()->velocity(Vec2(x, y), t).norm();
            m_speedMap->data()->setCell(i, j, s);
            if (std::isfinite(s))
                maxSpeed = std::max(maxSpeed, s);
        }
    m_speedMap->setDataRange(QCPRange(0.0, maxSpeed > 0 ? maxSpeed : 1.0));
}

void PlaneView::setAnimationTime(std::optional<double> t)
{
    m_animationTime = t;
    const std::optional<model::AirshipPose> pose = t ? model::airshipAt(*m_doc, *t) : std::nullopt;
    if (pose) {
        const PathSample& s = pose->sample;
        m_airship->setState(QPointF(s.x, s.y), s.beta, QPointF(pose->wind.x(), pose->wind.y()), m_doc->state().airspeed);
    }
    // The wind drawn is the wind the airship feels: at its clock time while it flies.
    m_airshipTime = pose ? std::optional<double>(pose->sample.t) : std::nullopt;
    const QString windName = m_quiver->name();
    updateWindTime();
    if (pose.has_value() != m_airship->visible() || m_quiver->name() != windName) {
        m_airship->setVisible(pose.has_value());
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
    // The ranges fitted to one rectangle can give labels (the axes', the colour scales') of
    // another width, and so another rectangle, to which the next fit is made, whose labels give
    // the first again: the fits alternate and every frame is a full redraw (the drag benchmark's
    // double gyre: 782 and 770 px wide). In a plane of the same size, a box already fitted to this rectangle the fit before
    // last is left as it is: its scales then differ by no more than the labels' change of width.
    const bool sameFit = m_fittedFor == size() && m_box.xMin == m_fittedBox.xMin && m_box.xMax == m_fittedBox.xMax
                      && m_box.yMin == m_fittedBox.yMin && m_box.yMax == m_fittedBox.yMax;
    if (sameFit && r.size() == m_fittedRects[1])
        return false;
    m_fittedRects = {r.size(), sameFit ? m_fittedRects[0] : QSize()};
    m_fittedBox = m_box;
    m_fittedFor = size();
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
    // A plane of a new size (the window's layout, an export) fits and places its legend anew.
    if (legend->visible() && axisRect()->rect().size() != m_legendFittedFor) {
        fitLegend();
        QCustomPlot::updateLayout();
    }
    layoutMessage(); // for this size and legend (an export's too)
    updateSpeedMap(); // an export's ranges are its own: so is its wind-speed image
}

void PlaneView::onRangeChanged()
{
    updateLegend(); // what is in view ("|w| > V nowhere in view", the caustic)
    m_speedDirty = true;
    m_fullRefresh = true;
    if (!m_fitting) {
        m_box = visibleBox();
        m_userFramed = true; // a pan or a zoom: the user frames the view from now on
    }
    m_viewTimer.start();
}

void PlaneView::onDocumentViewChanged()
{
    m_box = m_doc->state().view;
    m_userFramed = false;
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
    m_userFramed = false;
    refresh();
}

void PlaneView::appendPoints(std::vector<Vec2>& points, const PolylineSet& set)
{
    for (const Polyline& line : set.lines())
        for (const QPointF& p : line.points)
            points.emplace_back(p.x(), p.y());
}

void PlaneView::fitToPaths()
{
    const model::ScenarioState& st = m_doc->state();
    std::vector<Vec2> points{st.start, st.target};
    points.insert(points.end(), st.extraStarts.begin(), st.extraStarts.end());
    if (const Box zones = st.obstacles.bounds(); zones.valid())
        points.insert(points.end(), {Vec2(zones.xMin, zones.yMin), Vec2(zones.xMax, zones.yMax)});
    for (const PolylineSet* set : {m_optimal, m_others, m_extras, m_backward, m_fan, m_fronts})
        if (set->visible())
            appendPoints(points, *set);
    // The baselines that arrive: a pursuit blown away would shrink the optimum to a dot.
    const model::FlightResults& fl = m_doc->flights();
    if (m_doc->state().overlays.baselines)
        for (const auto* r : {&fl.pursuit, &fl.straightTrack})
            if (*r && (*r)->arrived)
                for (const auto& s : (*r)->path)
                    points.push_back(s.position());
    m_box = model::framingBox(points);
    fitBox(m_box);
    m_box = visibleBox();
    m_userFramed = false;
    refresh();
}

void PlaneView::keepPathsInView()
{
    // After an edit (V, h, A, B, an experiment) A, B and the optimal paths stay in view: the view
    // grows to take them in, unless the user has panned or zoomed since the view was last set.
    if (m_userFramed || m_doc->interacting())
        return;
    const model::ScenarioState& st = m_doc->state();
    std::vector<Vec2> points{st.start, st.target};
    for (const PolylineSet* set : {m_optimal, m_extras})
        appendPoints(points, *set);
    const Box view = visibleBox();
    const double margin = 0.02 * std::max(view.width(), view.height());
    const bool outside = std::any_of(points.begin(), points.end(), [&](const Vec2& p) {
        return std::isfinite(p.x()) && std::isfinite(p.y())
            && (p.x() < view.xMin + margin || p.x() > view.xMax - margin || p.y() < view.yMin + margin || p.y() > view.yMax - margin);
    });
    if (!outside)
        return;
    // The view and the points together, with a margin.
    points.insert(points.end(), {Vec2(view.xMin, view.yMin), Vec2(view.xMax, view.yMax)});
    m_box = model::framingBox(points, 0.08, 0.0);
    fitBox(m_box);
    m_box = visibleBox();
    m_viewTimer.start(); // the document's view follows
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

PlaneView::Hit PlaneView::hit(const QPointF& pixel) const
{
    const double radius = 14.0 * m_s;
    const auto near = [&](const Vec2& p) {
        const QPointF d = pixel - QPointF(xAxis->coordToPixel(p.x()), yAxis->coordToPixel(p.y()));
        return std::hypot(d.x(), d.y()) <= radius;
    };
    if (near(m_doc->state().start))
        return {Drag::Start};
    if (near(m_doc->state().target))
        return {Drag::Target};
    // The selected zone first, then the others from the top of the drawing down.
    const Obstacles& zones = m_zones->zones();
    const int count = static_cast<int>(zones.size());
    std::vector<int> order;
    if (m_zones->selected() >= 0 && m_zones->selected() < count)
        order.push_back(m_zones->selected());
    for (int k = count - 1; k >= 0; --k)
        if (k != m_zones->selected())
            order.push_back(k);
    const double grab = m_zones->handleRadius() + 3.0 * m_s;
    const Vec2 km = coordOf(pixel);
    for (const int k : order) {
        const ObstacleShape& shape = zones.shapes[static_cast<std::size_t>(k)];
        const QVector<QPointF> handles = m_zones->handles(k);
        if (const auto* c = std::get_if<CircleZone>(&shape)) {
            // The rim's handle, or anywhere near the rim (a band no wider than a third of the radius).
            const QPointF centre(xAxis->coordToPixel(c->center.x()), yAxis->coordToPixel(c->center.y()));
            const double r = std::abs(xAxis->coordToPixel(c->center.x() + c->radius) - centre.x());
            const double fromCentre = std::hypot(pixel.x() - centre.x(), pixel.y() - centre.y());
            const QPointF toHandle = pixel - handles.front();
            if (std::hypot(toHandle.x(), toHandle.y()) <= grab || std::abs(fromCentre - r) <= std::min(grab, r / 3.0))
                return {Drag::ZoneRim, k};
        } else {
            int best = -1;
            double bestDistance = grab;
            for (int v = 0; v < handles.size(); ++v) {
                const QPointF d = pixel - handles[v];
                if (const double dist = std::hypot(d.x(), d.y()); dist <= bestDistance) {
                    bestDistance = dist;
                    best = v;
                }
            }
            if (best >= 0)
                return {Drag::ZoneCorner, k, best};
        }
        if (shapeClearance(shape, km) < 0.0)
            return {Drag::Zone, k};
    }
    return {};
}

void PlaneView::mousePressEvent(QMouseEvent* event)
{
    if (m_drawingCircle) {
        if (event->button() == Qt::LeftButton) {
            const Vec2 p = coordOf(event->position());
            m_circleDraft = CircleZone{p, 0.0};
            m_draftCursor = p;
            updateDraft();
        }
        event->accept();
        return;
    }
    if (m_drawingPolygon) {
        if (event->button() == Qt::LeftButton) {
            // A corner at each click; one within a few pixels of the last adds nothing.
            const Vec2 p = coordOf(event->position());
            const bool repeated = !m_draft.empty() && [&] {
                const QPointF d = event->position() - QPointF(pixelOf(m_draft.back()));
                return std::hypot(d.x(), d.y()) < 4.0;
            }();
            if (!repeated)
                m_draft.push_back(p);
            updateDraft();
        }
        event->accept();
        return;
    }
    if (event->button() == Qt::LeftButton) {
        const Hit h = hit(event->position());
        m_drag = h.drag;
        if (h.zone >= 0) {
            selectZone(h.zone);
            m_dragZone = h.zone;
            m_dragCorner = h.corner;
            m_dragFrom = coordOf(event->position());
            m_dragShape = m_doc->state().obstacles.shapes[static_cast<std::size_t>(h.zone)];
            m_dragNote.clear();
        } else if (m_drag == Drag::None) {
            selectZone(-1); // a press beside every zone lets the selection go, and pans
        }
        if (m_drag != Drag::None) {
            m_doc->beginInteraction();
            setCursor(Qt::ClosedHandCursor);
            event->accept();
            return;
        }
    }
    QCustomPlot::mousePressEvent(event);
}

void PlaneView::dragZone(const Vec2& p)
{
    Obstacles zones = m_doc->state().obstacles;
    if (m_dragZone < 0 || m_dragZone >= static_cast<int>(zones.size()))
        return;
    ObstacleShape shape = m_dragShape;
    QString text, note;
    if (m_drag == Drag::Zone) {
        shape = model::translatedShape(m_dragShape, p - m_dragFrom);
        text = tr("Move no-fly zone");
    } else if (m_drag == Drag::ZoneRim) {
        const auto* grabbed = std::get_if<CircleZone>(&m_dragShape);
        if (!grabbed)
            return;
        CircleZone c = *grabbed;
        // No smaller than 4 pixels: a radius of zero (or less) is no zone.
        const double least = leastRadius();
        c.radius = (p - c.center).norm();
        if (!(c.radius >= least)) {
            c.radius = least;
            note = tr("A no-fly zone's radius must be more than zero: kept at %1 km").arg(model::formatReadable(least));
        }
        shape = c;
        text = tr("Resize no-fly zone");
    } else {
        const auto* grabbed = std::get_if<PolygonZone>(&m_dragShape);
        if (!grabbed)
            return;
        PolygonZone poly = *grabbed;
        if (m_dragCorner < 0 || m_dragCorner >= static_cast<int>(poly.vertices.size()))
            return;
        poly.vertices[static_cast<std::size_t>(m_dragCorner)] = p;
        shape = poly;
        text = tr("Move a corner of a no-fly zone");
    }
    zones.shapes[static_cast<std::size_t>(m_dragZone)] = shape;
    if (const auto refused = m_doc->setObstacles(zones, text))
        note = tr("Not changed: %1").arg(model::diagnosticText(*refused));
    // Said once while it holds, not at every move.
    if (note != m_dragNote) {
        m_dragNote = note;
        if (!note.isEmpty())
            emit status(note, true);
    }
}

void PlaneView::mouseMoveEvent(QMouseEvent* event)
{
    const Vec2 p = coordOf(event->position());
    emit cursorMoved(QPointF(p.x(), p.y()));
    if (m_drawingCircle) {
        if (m_circleDraft && (event->buttons() & Qt::LeftButton)) {
            m_circleDraft->radius = (p - m_circleDraft->center).norm();
            m_draftCursor = p;
            updateDraft();
            emit status(tr("Radius %1 km; release to add the no-fly zone, Esc to cancel")
                            .arg(model::formatReadable(m_circleDraft->radius)),
                        false);
        }
        setCursor(Qt::CrossCursor);
        event->accept();
        return;
    }
    if (m_drawingPolygon) {
        m_draftCursor = p;
        updateDraft();
        setCursor(Qt::CrossCursor);
        event->accept();
        return;
    }
    if (m_drag != Drag::None) {
        if (m_drag == Drag::Start)
            m_doc->setStart(p);
        else if (m_drag == Drag::Target)
            m_doc->setTarget(p);
        else
            dragZone(p);
        event->accept();
        return;
    }
    if (!(event->buttons() & Qt::LeftButton)) {
        switch (hit(event->position()).drag) {
        case Drag::None: setCursor(Qt::CrossCursor); break;
        case Drag::ZoneRim:
        case Drag::ZoneCorner: setCursor(Qt::SizeAllCursor); break;
        default: setCursor(Qt::OpenHandCursor); break;
        }
    }
    QCustomPlot::mouseMoveEvent(event);
}

void PlaneView::mouseReleaseEvent(QMouseEvent* event)
{
    if (m_swallowRelease && event->button() == Qt::LeftButton) {
        m_swallowRelease = false; // the press began a circle that Esc cancelled
        event->accept();
        return;
    }
    if (m_drawingCircle) {
        if (event->button() == Qt::LeftButton && m_circleDraft)
            finishCircleZone(coordOf(event->position()));
        event->accept();
        return;
    }
    if (m_drawingPolygon) {
        event->accept();
        return;
    }
    if (m_drag != Drag::None && event->button() == Qt::LeftButton) {
        const Vec2 p = coordOf(event->position());
        if (m_drag == Drag::Start)
            m_doc->setStart(p);
        else if (m_drag == Drag::Target)
            m_doc->setTarget(p);
        else
            dragZone(p);
        m_doc->endInteraction();
        m_drag = Drag::None;
        m_dragZone = -1;
        refresh(false); // once more with antialiasing
        setCursor(Qt::OpenHandCursor);
        event->accept();
        return;
    }
    QCustomPlot::mouseReleaseEvent(event);
}

void PlaneView::mouseDoubleClickEvent(QMouseEvent* event)
{
    // The double-click's first click has added its corner already.
    if (m_drawingPolygon && event->button() == Qt::LeftButton) {
        finishPolygonZone();
        event->accept();
        return;
    }
    if (m_drawingCircle) {
        // The second press of a double-click starts a circle again, as a press does.
        mousePressEvent(event);
        return;
    }
    QCustomPlot::mouseDoubleClickEvent(event);
}

void PlaneView::contextMenuEvent(QContextMenuEvent* event)
{
    if (m_drawingPolygon || m_drawingCircle || m_drag != Drag::None) {
        event->accept();
        return;
    }
    const Hit h = hit(event->pos());
    if (h.zone >= 0)
        selectZone(h.zone);
    QMenu menu(this);
    if (h.zone >= 0) {
        menu.addAction(m_deleteZone);
    } else {
        menu.addAction(m_addCircle);
        menu.addAction(m_drawCircle);
        menu.addAction(m_addPolygon);
    }
    menu.addAction(m_clearZones);
    menu.exec(event->globalPos());
    event->accept();
}

void PlaneView::leaveEvent(QEvent* event)
{
    emit cursorMoved(QPointF(qQNaN(), qQNaN()));
    if (m_drawingPolygon && m_draftCursor) {
        m_draftCursor.reset();
        updateDraft();
    }
    QCustomPlot::leaveEvent(event);
}

void PlaneView::keyPressEvent(QKeyEvent* event)
{
    if (m_drawingCircle && event->key() == Qt::Key_Escape) {
        m_swallowRelease = m_circleDraft.has_value(); // the button is down from the press to the release
        cancelCircleZone();
        event->accept();
        return;
    }
    if (m_drawingPolygon) {
        switch (event->key()) {
        case Qt::Key_Return:
        case Qt::Key_Enter: finishPolygonZone(); event->accept(); return;
        case Qt::Key_Escape: cancelPolygonZone(); event->accept(); return;
        case Qt::Key_Backspace:
            if (!m_draft.empty())
                m_draft.pop_back();
            updateDraft();
            event->accept();
            return;
        default: break;
        }
    }
    switch (event->key()) {
    case Qt::Key_Left: panBy(-0.1, 0); break;
    case Qt::Key_Right: panBy(0.1, 0); break;
    case Qt::Key_Up: panBy(0, 0.1); break;
    case Qt::Key_Down: panBy(0, -0.1); break;
    case Qt::Key_Plus:
    case Qt::Key_Equal: zoomBy(0.8); break;
    case Qt::Key_Minus: zoomBy(1.25); break;
    case Qt::Key_Home: resetView(); break;
    case Qt::Key_Delete:
        // The delete action's shortcut, where no shortcut took the key.
        if (m_zones->selected() < 0) {
            QCustomPlot::keyPressEvent(event);
            return;
        }
        deleteSelectedZone();
        break;
    case Qt::Key_Escape:
        if (m_zones->selected() < 0) {
            QCustomPlot::keyPressEvent(event);
            return;
        }
        selectZone(-1);
        break;
    default: QCustomPlot::keyPressEvent(event); return;
    }
    event->accept();
}

// --- no-fly zones ---------------------------------------------------------------------------

void PlaneView::createZoneActions()
{
    m_addCircle = new QAction(this);
    m_addCircle->setObjectName(QStringLiteral("addCircleZone"));
    connect(m_addCircle, &QAction::triggered, this, &PlaneView::addCircleZone);
    m_addPolygon = new QAction(this);
    m_addPolygon->setObjectName(QStringLiteral("addPolygonZone"));
    connect(m_addPolygon, &QAction::triggered, this, &PlaneView::beginPolygonZone);
    m_drawCircle = new QAction(this);
    m_drawCircle->setObjectName(QStringLiteral("drawCircleZone"));
    connect(m_drawCircle, &QAction::triggered, this, &PlaneView::beginCircleZone);
    m_deleteZone = new QAction(this);
    m_deleteZone->setObjectName(QStringLiteral("deleteZone"));
    m_deleteZone->setShortcut(QKeySequence::Delete);
    // Delete deletes a zone only while the plane has the focus: in a box it deletes text.
    m_deleteZone->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    addAction(m_deleteZone);
    connect(m_deleteZone, &QAction::triggered, this, &PlaneView::deleteSelectedZone);
    m_clearZones = new QAction(this);
    m_clearZones->setObjectName(QStringLiteral("clearZones"));
    connect(m_clearZones, &QAction::triggered, this, &PlaneView::clearZones);
    retranslateZoneActions();
    updateZoneActions();
}

void PlaneView::retranslateZoneActions()
{
    if (!m_addCircle)
        return;
    const auto describe = [](QAction* a, const QString& text, const QString& tip) {
        a->setText(text);
        a->setToolTip(tip);
        a->setStatusTip(tip);
        a->setWhatsThis(tip);
    };
    describe(m_addCircle, tr("Add &circular no-fly zone"),
             tr("Adds a circular no-fly zone in the middle of the view, or the free spot nearest to it; drag its rim to resize it"));
    describe(m_drawCircle, tr("Dra&w circular no-fly zone"),
             tr("Draws a circular no-fly zone: press at its centre and drag to its radius, release to add it, Esc to cancel"));
    describe(m_addPolygon, tr("Add &polygon no-fly zone"),
             tr("Draws a polygon no-fly zone: click its corners, double-click or press Enter to finish, Esc to cancel"));
    describe(m_deleteZone, tr("&Delete no-fly zone"), tr("Deletes the selected no-fly zone (click a zone to select it)"));
    describe(m_clearZones, tr("Clea&r no-fly zones"), tr("Deletes every no-fly zone"));
}

void PlaneView::updateZoneActions()
{
    const int count = static_cast<int>(m_doc->state().obstacles.size());
    m_deleteZone->setEnabled(m_zones->selected() >= 0 && m_zones->selected() < count);
    m_clearZones->setEnabled(count > 0);
    m_addCircle->setEnabled(count < kMaxObstacles);
    m_addPolygon->setEnabled(count < kMaxObstacles);
    m_drawCircle->setEnabled(count < kMaxObstacles);
}

void PlaneView::selectZone(int index)
{
    if (index >= static_cast<int>(m_doc->state().obstacles.size()))
        index = -1;
    if (index < 0)
        index = -1;
    if (index == m_zones->selected())
        return;
    m_zones->setSelected(index);
    updateZoneActions();
    updateAccessibleDescription();
    if (index >= 0)
        emit status(model::zoneDescription(m_doc->state().obstacles.shapes[static_cast<std::size_t>(index)], index), false);
    refresh(true);
}

void PlaneView::addCircleZone()
{
    cancelPolygonZone();
    cancelCircleZone();
    Obstacles zones = m_doc->state().obstacles;
    zones.shapes.push_back(model::newCircleZone(m_doc->state(), visibleBox()));
    if (const auto refused = m_doc->setObstacles(zones, tr("Add circular no-fly zone"))) {
        emit status(tr("No zone added: %1").arg(model::diagnosticText(*refused)), true);
        return;
    }
    selectZone(static_cast<int>(zones.size()) - 1);
}

void PlaneView::beginPolygonZone()
{
    if (static_cast<int>(m_doc->state().obstacles.size()) >= kMaxObstacles) {
        emit status(tr("No zone added: %1").arg(model::diagnosticText(Diagnostic(DiagnosticCode::TooManyObstacles,
                                                                                  {static_cast<std::int64_t>(kMaxObstacles)}))),
                    true);
        return;
    }
    cancelCircleZone();
    selectZone(-1);
    m_drawingPolygon = true;
    m_draft.clear();
    m_draftCursor.reset();
    setFocus();
    updateDraft();
    emit status(tr("Click the corners of the no-fly zone; double-click or press Enter to finish, Esc to cancel"), false);
}

bool PlaneView::finishPolygonZone()
{
    if (!m_drawingPolygon)
        return false;
    Obstacles zones = m_doc->state().obstacles;
    zones.shapes.push_back(PolygonZone{m_draft});
    if (const auto refused = m_doc->setObstacles(zones, tr("Add polygon no-fly zone"))) {
        emit status(tr("No zone added: %1").arg(model::diagnosticText(*refused)), true);
        return false;
    }
    m_drawingPolygon = false;
    m_draft.clear();
    m_draftCursor.reset();
    updateDraft();
    selectZone(static_cast<int>(zones.size()) - 1);
    return true;
}

void PlaneView::cancelPolygonZone()
{
    if (!m_drawingPolygon)
        return;
    m_drawingPolygon = false;
    m_draft.clear();
    m_draftCursor.reset();
    updateDraft();
    emit status(QString(), false); // the drawing's hint goes
}

void PlaneView::beginCircleZone()
{
    if (static_cast<int>(m_doc->state().obstacles.size()) >= kMaxObstacles) {
        emit status(tr("No zone added: %1").arg(model::diagnosticText(Diagnostic(DiagnosticCode::TooManyObstacles,
                                                                                  {static_cast<std::int64_t>(kMaxObstacles)}))),
                    true);
        return;
    }
    cancelPolygonZone();
    selectZone(-1);
    m_drawingCircle = true;
    m_circleDraft.reset();
    m_draftCursor.reset();
    setFocus();
    setCursor(Qt::CrossCursor);
    updateDraft();
    emit status(tr("Press at the centre of the no-fly zone and drag to its radius; Esc to cancel"), false);
}

double PlaneView::leastRadius() const
{
    return 4.0 * m_s * xAxis->range().size() / std::max(1, axisRect()->width());
}

bool PlaneView::finishCircleZone(const Vec2& p)
{
    if (!m_drawingCircle || !m_circleDraft)
        return false;
    CircleZone circle = *m_circleDraft;
    circle.radius = (p - circle.center).norm();
    m_circleDraft.reset();
    m_draftCursor.reset();
    if (!(circle.radius >= leastRadius())) {
        updateDraft();
        emit status(tr("No zone added: drag from the centre outwards to give the zone its radius"), true);
        return false;
    }
    Obstacles zones = m_doc->state().obstacles;
    zones.shapes.push_back(circle);
    if (const auto refused = m_doc->setObstacles(zones, tr("Draw circular no-fly zone"))) {
        updateDraft();
        emit status(tr("No zone added: %1").arg(model::diagnosticText(*refused)), true);
        return false;
    }
    m_drawingCircle = false;
    updateDraft();
    selectZone(static_cast<int>(zones.size()) - 1);
    return true;
}

void PlaneView::cancelCircleZone()
{
    if (!m_drawingCircle)
        return;
    m_drawingCircle = false;
    m_circleDraft.reset();
    m_draftCursor.reset();
    updateDraft();
    emit status(QString(), false); // the drawing's hint goes
}

void PlaneView::deleteSelectedZone()
{
    const int index = m_zones->selected();
    Obstacles zones = m_doc->state().obstacles;
    if (index < 0 || index >= static_cast<int>(zones.size()))
        return;
    zones.shapes.erase(zones.shapes.begin() + index);
    selectZone(-1);
    m_doc->setObstacles(zones, tr("Delete no-fly zone"));
}

void PlaneView::clearZones()
{
    cancelPolygonZone();
    cancelCircleZone();
    if (m_doc->state().obstacles.empty())
        return;
    selectZone(-1);
    m_doc->setObstacles(Obstacles{}, tr("Clear no-fly zones"));
}

void PlaneView::updateDraft()
{
    if (m_drawingPolygon)
        m_draftItem->setCorners(m_draft, m_draftCursor);
    else
        m_draftItem->setCorners({}, m_drawingCircle ? m_draftCursor : std::nullopt);
    m_draftItem->setCircle(m_drawingCircle ? m_circleDraft : std::nullopt);
    updateAccessibleDescription();
    refresh(false);
}

void PlaneView::updateAccessibleDescription()
{
    if (!m_zones || !m_addCircle)
        return;
    QString text;
    const int index = m_zones->selected();
    const Obstacles& zones = m_doc->state().obstacles;
    if (m_drawingCircle && m_circleDraft) {
        text = tr("Drawing a circular no-fly zone: centre (%1, %2) km, radius %3 km. Release to add it, Esc to cancel.")
                   .arg(model::formatReadable(m_circleDraft->center.x()), model::formatReadable(m_circleDraft->center.y()),
                        model::formatReadable(m_circleDraft->radius));
    } else if (m_drawingCircle) {
        text = tr("Drawing a circular no-fly zone: press at its centre and drag to its radius, Esc to cancel.");
    } else if (m_drawingPolygon) {
        text = tr("Drawing a polygon no-fly zone, corners so far: %1. Click to add a corner, double-click or press Enter "
                  "to finish, Backspace to take the last corner back, Esc to cancel.")
                   .arg(m_draft.size());
    } else if (index >= 0 && index < static_cast<int>(zones.size())) {
        const ObstacleShape& shape = zones.shapes[static_cast<std::size_t>(index)];
        text = std::holds_alternative<CircleZone>(shape)
                   ? tr("%1 selected. Drag inside it to move it, drag the white handle on its rim to resize it; "
                        "Delete deletes it.")
                   : tr("%1 selected. Drag inside it to move it, drag the white handle at a corner to move that "
                        "corner; Delete deletes it.");
        text = text.arg(model::zoneDescription(shape, index));
    } else {
        text = tr("The plane: the wind, the start A, the target B and the paths; no-fly zones: %1.").arg(zones.size());
    }
    setAccessibleDescription(text);
}

// --- queries -------------------------------------------------------------------------------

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
QVector<QPointF> PlaneView::conjugateMarks() const { return m_conjugate->visible() ? m_conjugate->points() : QVector<QPointF>(); }

QVector<QRectF> PlaneView::isochroneLabels() const { return m_isochrones->visible() ? m_isochrones->drawnLabels() : QVector<QRectF>(); }
QRectF PlaneView::windKeyRect() const { return m_quiver->visible() ? m_quiver->keyRect() : QRectF(); }

int PlaneView::optimalPathPoints() const
{
    int n = 0;
    for (const Polyline& l : m_optimal->lines())
        n += static_cast<int>(l.points.size());
    return n;
}

PlaneView::ExportScope::ExportScope(PlaneView& view)
    : m_view(view), m_keep(view.m_box), m_wasFitting(view.m_fitting), m_wasPresentation(view.m_presentation)
    , m_selectedZone(view.m_zones->selected())
{
    m_view.m_zones->setSelected(-1); // an export shows the zones, not the editing's handles
    m_view.m_draftItem->setVisible(false);
    m_view.m_fitting = true; // the export's ranges must not become the requested box
    m_view.m_box = m_view.visibleBox();
    // An export is drawn in the document's style whatever the window shows (presentation mode
    // is for the projector), as the command line draws it.
    if (m_wasPresentation) {
        m_view.m_presentation = false;
        m_view.applyStyle();
    }
    m_view.m_legendFittedFor = QSize(); // fitted for the export's size and style
}

PlaneView::ExportScope::~ExportScope()
{
    if (m_wasPresentation) {
        m_view.m_presentation = true;
        m_view.applyStyle();
    }
    m_view.m_legendFittedFor = QSize();
    m_view.m_zones->setSelected(m_selectedZone);
    m_view.m_draftItem->setVisible(true);
    m_view.m_box = m_keep;
    m_view.m_fitting = m_wasFitting;
    m_view.fitBox(m_view.m_box);
    m_view.replot(QCustomPlot::rpQueuedReplot);
}

} // namespace zermelo::ui
