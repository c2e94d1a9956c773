/// The plane view: wind, A and B, the optimal path and every overlay, with mouse dragging of A
/// and B, pan and zoom. It draws what the model's plane_geometry computes from the document
/// (rebuilding only the parts whose revision changed), styled by plane_style, its labels laid out
/// by the model's label_layout; plane_export renders and exports it.
#pragma once

#include "plot_items.h"
#include "scenario_document.h"

#include <qcustomplot.h>

#include <QAction>
#include <QElapsedTimer>
#include <QHash>
#include <QTimer>

#include <array>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace zermelo::ui {

class PlaneView : public QCustomPlot {
    Q_OBJECT

public:
    explicit PlaneView(model::ScenarioDocument* document, QWidget* parent = nullptr);

    /// Large fonts, thick lines, big markers (classroom projector).
    void setPresentationMode(bool on);
    bool presentationMode() const { return m_presentation; }
    void setLegendShown(bool on);
    bool legendShown() const { return m_legendShown; }

    /// Shows the airship at time t (h) of the optimal flight, or hides it. In a wind that changes
    /// with time the wind drawn is then the wind at the airship's clock time, depart + t.
    void setAnimationTime(std::optional<double> t);
    /// The wind (arrows, |w| map, |w| > V region) drawn at `hours` after the departure, while the
    /// airship is not shown (the window's wind time slider); 0 draws it at the departure.
    void setWindOffset(double hours);
    double windOffset() const { return m_windOffset; }
    /// The clock time (h) of the wind drawn: the departure plus the airship's time, or plus the
    /// wind offset.
    double windTime() const;
    /// The arrows of the wind as last drawn (grid point in km, wind in km/h).
    const std::vector<QuiverPlot::Arrow>& drawnArrows() const { return m_quiver->drawnArrows(); }

    void resetView();               ///< the scenario's default box
    /// Frames A, B, the extra starts, the no-fly zones and every curve shown (paths, extremals,
    /// baselines, families, wavefronts; not the isochrones, which fill the view), with a margin.
    void fitToPaths();
    void zoomBy(double factor);     ///< < 1 zooms in, about the centre
    void panBy(double fx, double fy); ///< by fractions of the visible width and height

    /// While alive, the view's ranges may change (an export at another size) without becoming the
    /// box it was asked to show, and the view draws in the document's style (not the projector's
    /// presentation style, which the window may be in); afterwards both are as they were.
    class ExportScope {
    public:
        explicit ExportScope(PlaneView& view);
        ~ExportScope();
        ExportScope(const ExportScope&) = delete;
        ExportScope& operator=(const ExportScope&) = delete;

    private:
        PlaneView& m_view;
        Box m_keep;
        bool m_wasFitting;
        bool m_wasPresentation;
        int m_selectedZone;
    };

    /// Time spent by stage (nanoseconds) since resetStages(): building the curves from the
    /// document's results, laying out the path labels, and the redraws (labels included); the
    /// number of redraws of each kind.
    struct Stages {
        qint64 geometry = 0, labels = 0, redraw = 0;
        int fullRedraws = 0, layerRedraws = 0;
    };
    const Stages& stages() const { return m_stages; }
    void resetStages() { m_stages = {}; }

    // No-fly zones, every edit one step of the document's undo stack.
    /// The actions of the Edit menu and of the plane's context menu: add a circular zone, add a
    /// polygon zone, delete the selected zone (Delete while the plane has the focus), clear all.
    QAction* addCircleZoneAction() const { return m_addCircle; }
    QAction* addPolygonZoneAction() const { return m_addPolygon; }
    QAction* drawCircleZoneAction() const { return m_drawCircle; }
    QAction* deleteZoneAction() const { return m_deleteZone; }
    QAction* clearZonesAction() const { return m_clearZones; }
    /// Adds a circle a tenth of the view's shorter side across at the view's centre, or at the
    /// free spot nearest to it (model::newCircleZone), and selects it.
    void addCircleZone();
    /// Starts drawing a polygon: each click adds a corner, a double-click or Enter finishes it,
    /// Backspace takes the last corner back, Esc cancels.
    void beginPolygonZone();
    /// Adds the polygon drawn so far and selects it; a polygon the core refuses (fewer than 3
    /// corners, crossing itself) is not added, the status says why and the drawing goes on.
    bool finishPolygonZone();
    void cancelPolygonZone();
    bool drawingPolygon() const { return m_drawingPolygon; }
    /// Starts drawing a circle by mouse: a press on the plane sets its centre, the drag its radius
    /// (drawn as it goes), the release adds it as one undo step and selects it; Esc cancels, before
    /// the press or during the drag. A release within a few pixels of the centre adds nothing, the
    /// status says to drag, and the drawing goes on.
    void beginCircleZone();
    void cancelCircleZone();
    bool drawingCircle() const { return m_drawingCircle; }
    /// The circle being drawn, from the press to the release (none before the press).
    const std::optional<CircleZone>& circleDraft() const { return m_circleDraft; }
    const std::vector<Vec2>& polygonDraft() const { return m_draft; }
    void deleteSelectedZone();
    void clearZones();
    /// The zone drawn with its handles (−1: none); a press inside a zone selects it.
    void selectZone(int index);
    int selectedZone() const { return m_zones->selected(); }
    /// The handles of the selected zone in pixels: a circle's on its rim, a polygon's corners.
    QVector<QPointF> zoneHandles() const { return m_zones->handles(m_zones->selected()); }
    /// The zones as last given to the drawing (the document's).
    const Obstacles& drawnZones() const { return m_zones->zones(); }

    // For tests and the status bar.
    /// The message of a failed solve as written, before it is wrapped to the view.
    QString messageText() const;
    bool messageShown() const;
    /// The animated airship's heading β (rad) as drawn, when it is shown.
    std::optional<double> airshipHeading() const;
    /// The message's box in pixels (empty when hidden).
    QRectF messageRect() const;
    /// The box of the "computing…" tag in pixels, shown or not: the message keeps clear of it.
    QRectF busyRect() const;
    /// The labels of the optimal path, the baselines, the other extremals and paths and the
    /// wavefronts as last drawn (pixels); no two overlap.
    QVector<PlacedLabel> pathLabels() const;
    /// The boxes of the animated airship's arrow labels (w, V, ground) as last drawn (pixels).
    QVector<QRectF> airshipLabels() const { return m_airship->visible() ? m_airship->drawnLabels() : QVector<QRectF>(); }
    /// The names in the legend, in its order (empty while it is hidden).
    QStringList legendNames() const { return m_drawnLegend; }
    /// The conjugate points marked (×) on the other extremals, km.
    QVector<QPointF> conjugateMarks() const;
    /// The boxes of the isochrones' labels and of the wind key as last drawn (pixels).
    QVector<QRectF> isochroneLabels() const;
    QRectF windKeyRect() const;
    int optimalPathPoints() const;
    QPoint pixelOf(const Vec2& p) const;
    Vec2 coordOf(const QPointF& pixel) const;
    Box visibleBox() const;
    /// The dashed rectangle of a wind file's data drawn (its corners, km), or none.
    std::optional<Box> dataExtentDrawn() const;
    /// The colour scales of the wind-speed and the time-to-go maps (visible while their map is;
    /// the time scale keeps its place beside the plane while its map is computed).
    const QCPColorScale* speedScale() const { return m_speedScale; }
    const QCPColorScale* timeScale() const { return m_timeScale; }
    /// Redraws so far: of everything, and of the dynamic layer alone.
    int fullRedraws() const { return m_fullCount; }
    int layerRedraws() const { return m_layerCount; }

signals:
    void cursorMoved(const QPointF& km);
    /// A line for the status bar: what an edit of a zone did, or why it was refused (`error`).
    void status(const QString& text, bool error);

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void changeEvent(QEvent* event) override;
    void updateLayout() override;

private:
    enum class Drag { None, Start, Target, Zone, ZoneRim, ZoneCorner };
    /// What a press at a pixel grabs: A, B, a zone's interior, a circle's rim, a polygon's corner.
    struct Hit {
        Drag drag = Drag::None;
        int zone = -1;
        int corner = -1;
    };

    // Building the plot (the constructor's parts).
    void createColorMaps();
    void createCurves();
    void createItems();
    void connectDocument();

    void onScenarioChanged();
    void onSolutionChanged();
    void onOverlaysChanged();
    void updateFlightCurves();
    void updateBackwardCurves();
    void updateTimeMap();
    void onDocumentViewChanged();
    void onRangeChanged();
    void applyStyle();
    /// The legend names, axis labels and tool tip in the current language.
    void retranslateUi();
    void updateMarkers();
    /// The wind's clock time drawn follows the departure, the airship and the offset; the wind
    /// key's legend name says the time where it is not the departure.
    void updateWindTime();
    void updateMessage();
    /// Places the message clear of the legend and wraps it to the room there.
    void layoutMessage();
    void updateLegend();
    /// In a wind that changes with time the overlays' legend names (and the time scale's title)
    /// say their clock: the departure the fan, its fronts, caustic and cut locus, the baselines
    /// and the map from A left at, the arrival of the family into B; the steady names otherwise.
    void updateClockNames();
    /// The full and the brief legend name of `p`.
    void setNames(PlainPlottable* p, const QString& full, const QString& brief);
    /// Shrinks the legend's font where the legend would cover most of the plane.
    void fitLegend();
    /// The legend's corner: where it covers the least of the optimal path, the markers, the key.
    void placeLegend();
    void keepPathsInView();
    /// The points (km) of every line of `set`.
    static void appendPoints(std::vector<Vec2>& points, const PolylineSet& set);
    void setLegendBrief(bool brief);
    /// Somewhere in view |w| > V (sampled on a 33 × 33 grid).
    bool fastInView() const;
    void updateSpeedMap();
    /// The colour scales of the maps switched on join the layout (wind speed, then time to go);
    /// the others leave it. The time scale is drawn once its map is there.
    void updateColorScales();
    void fitBox(const Box& box);
    /// Restores 1 km = 1 km on both axes; true when it had to change the ranges.
    bool enforceAspect();
    Hit hit(const QPointF& pixel) const;
    /// The zone being dragged follows the mouse at `p` (km): moved, resized or reshaped from the
    /// shape it had at the press, refused or clamped with a status line when it would be invalid.
    void dragZone(const Vec2& p);
    /// The zones' actions in the current language, enabled as the selection and the zones allow.
    void createZoneActions();
    void retranslateZoneActions();
    void updateZoneActions();
    /// The polygon being drawn, with the segment to the mouse, on the moving layer.
    void updateDraft();
    /// Adds the circle drawn, ending at the mouse at `p` (km); false when nothing was added.
    bool finishCircleZone(const Vec2& p);
    /// The least radius of a zone drawn or resized by mouse: 4 pixels of the style (km).
    double leastRadius() const;
    /// The plane's accessible description: the selected zone and how to edit it, or the drawing.
    void updateAccessibleDescription();
    /// Schedules a redraw: of the dynamic layer only (paths, markers: what moves during a drag of
    /// A) unless something static (wind, region, maps, backward family, axes) changed too.
    void refresh(bool full = true);
    void doRefresh();

    model::ScenarioDocument* m_doc;
    bool m_presentation = false;
    bool m_legendShown = true;
    double m_s = 1.0; ///< style scale

    QCPColorMap* m_speedMap = nullptr;
    QCPColorScale* m_speedScale = nullptr;
    QCPColorMap* m_timeMap = nullptr;
    QCPColorScale* m_timeScale = nullptr;
    QCPMarginGroup* m_scaleMargins = nullptr;
    FastRegion* m_region = nullptr;
    PolylineSet* m_dataExtent = nullptr; ///< the dashed extent of a wind file's data
    NoFlyZones* m_zones = nullptr;
    ZoneDraft* m_draftItem = nullptr; ///< the polygon zone being drawn
    QuiverPlot* m_quiver = nullptr;
    PolylineSet* m_backward = nullptr;
    PolylineSet* m_fan = nullptr;
    PolylineSet* m_fronts = nullptr;
    PolylineSet* m_isochrones = nullptr;
    PolylineSet* m_corridor = nullptr; ///< the near-optimal corridor's contours
    PolylineSet* m_caustic = nullptr;
    PolylineSet* m_cutLocus = nullptr;
    CrossMarks* m_conjugate = nullptr; ///< × on the other extremals' conjugate points
    PolylineSet* m_pursuit = nullptr;
    PolylineSet* m_straight = nullptr;
    PolylineSet* m_others = nullptr;
    PolylineSet* m_extras = nullptr;
    PolylineSet* m_ghost = nullptr;
    PolylineSet* m_optimal = nullptr;
    PathLabels* m_labels = nullptr;
    MarkerSet* m_markers = nullptr;
    AirshipItem* m_airship = nullptr;
    QCPItemText* m_message = nullptr;
    QString m_messageText; ///< unwrapped
    QCPItemText* m_busy = nullptr;
    QCPLayer* m_dynamicLayer = nullptr;

    Box m_box;               ///< the requested box; the visible one contains it with equal scales
    bool m_fitting = false;
    /// The axis rectangles m_box was last fitted to (the latest first), in a plane of size
    /// m_fittedFor: a fit whose labels give the rectangle another width is made for that one next,
    /// and the two can alternate (enforceAspect).
    std::array<QSize, 2> m_fittedRects{};
    Box m_fittedBox{0.0, 0.0, 0.0, 0.0};
    QSize m_fittedFor;
    bool m_speedDirty = true;
    bool m_timeMapFinite = false; ///< the time-to-go map has a finite cell (else it has no scale)
    Drag m_drag = Drag::None;
    int m_dragZone = -1, m_dragCorner = -1;
    Vec2 m_dragFrom{0.0, 0.0};       ///< km, where the zone's drag began
    ObstacleShape m_dragShape;       ///< the zone as it was then
    QString m_dragNote;              ///< the last refusal or clamp said during the drag
    bool m_drawingPolygon = false;
    std::vector<Vec2> m_draft;       ///< the corners of the polygon being drawn (km)
    std::optional<Vec2> m_draftCursor;
    bool m_drawingCircle = false;
    std::optional<CircleZone> m_circleDraft; ///< the circle being drawn, from the press on
    bool m_swallowRelease = false;           ///< the drawing of a circle was cancelled with the button down
    QAction* m_addCircle = nullptr;
    QAction* m_addPolygon = nullptr;
    QAction* m_drawCircle = nullptr;
    QAction* m_deleteZone = nullptr;
    QAction* m_clearZones = nullptr;
    std::optional<double> m_animationTime;
    std::optional<double> m_airshipTime; ///< the time of the flight the airship is shown at (h), clamped to the path
    double m_windOffset = 0.0;
    double m_windTimeDrawn = std::numeric_limits<double>::quiet_NaN();
    QString m_windName, m_windBrief; ///< the wind's legend names at the departure
    QTimer m_viewTimer;
    QTimer m_refreshTimer;
    bool m_fullRefresh = true;
    int m_fullCount = 0, m_layerCount = 0;
    Stages m_stages;
    // What is drawn was built from these revisions of the document (and these overlays).
    model::Revisions m_drawn;
    model::Overlays m_drawnOverlays;
    QStringList m_drawnLegend;
    /// The legend covers at most this share of the plane.
    static constexpr double kLegendShare = 0.2;
    QSize m_legendFittedFor;
    /// The user panned or zoomed since the view was last set (a file, an experiment, a fit, a
    /// reset): keepPathsInView leaves the view alone then.
    bool m_userFramed = false; ///< the plane's size fitLegend last ran for
    std::vector<std::pair<PlainPlottable*, QString>> m_briefNames;
    QHash<const PlainPlottable*, QString> m_fullNames;
    bool m_legendBrief = false; ///< the legend shows the brief names (fitLegend's choice)
    LegendKey* m_failedKey = nullptr;
    LegendKey* m_unreachableKey = nullptr;
    bool m_timeMapUnreachable = false; ///< the map drawn has cells from which B cannot be reached
    QFont m_legendFont;    ///< the style's, before fitLegend shrinks it
    QSize m_legendIconSize;
};

} // namespace zermelo::ui
