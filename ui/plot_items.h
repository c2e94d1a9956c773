/// Custom QCustomPlot plottables of the plane view: polylines with heading arrows and labels,
/// the wind quiver, the |w| > V region, the A/B markers and the animated airship.
#pragma once

#include "plane_shapes.h"

#include <zermelo/base/obstacles.hpp>
#include <zermelo/fields/wind_field.hpp>

#include <qcustomplot.h>

#include <QColor>
#include <QFont>
#include <QImage>
#include <QPointF>
#include <QString>
#include <QVector>

#include <functional>
#include <optional>
#include <vector>

namespace zermelo::ui {

/// The shapes drawn are the model's plain data (plane_shapes.h).
using model::Polyline;

/// Base with the plumbing QCustomPlot requires; not selectable.
class PlainPlottable : public QCPAbstractPlottable {
public:
    using QCPAbstractPlottable::QCPAbstractPlottable;
    double selectTest(const QPointF&, bool, QVariant* = nullptr) const override { return -1.0; }
    QCPRange getKeyRange(bool& foundRange, QCP::SignDomain = QCP::sdBoth) const override;
    QCPRange getValueRange(bool& foundRange, QCP::SignDomain = QCP::sdBoth, const QCPRange& = QCPRange()) const override;
    /// Pixel direction of a plane heading β under the current axes.
    QPointF pixelDirection(double beta) const;
    /// Draws an arrow from `from` to `to` (pixels) with a filled head of `head` pixels.
    static void drawArrow(QCPPainter* painter, const QPointF& from, const QPointF& to, double head);
    /// Draws a × centred at `centre` (pixels), `half` pixels from the centre to each arm's end,
    /// with the painter's pen.
    static void drawCross(QCPPainter* painter, const QPointF& centre, double half);
    /// The legend's icon in `rect`, for legend items of our own (NoteLegendItem).
    void drawIcon(QCPPainter* painter, const QRectF& rect) const { drawLegendIcon(painter, rect); }
};

/// Many polylines with one pen; heading arrows along them (optional) and labels that do not
/// overlap one another (or, handed to a PathLabels, none of its other sets' labels either).
class PolylineSet : public PlainPlottable {
public:
    PolylineSet(QCPAxis* keyAxis, QCPAxis* valueAxis);
    void setLines(QVector<Polyline> lines) { m_lines = std::move(lines); }
    const QVector<Polyline>& lines() const { return m_lines; }
    void clear() { m_lines.clear(); }
    /// Heading arrows every `spacing` pixels of path length, `length` pixels long.
    void setHeadingArrows(bool on, double spacing = 70.0, double length = 22.0);
    /// Strokes the lines without the points that lie within half a pixel of the previous one
    /// drawn (the arrows and labels still use every point); for the frames of a drag.
    void setSparse(bool on) { m_sparse = on; }
    void setLabelFont(const QFont& font) { m_labelFont = font; }
    const QFont& labelFont() const { return m_labelFont; }
    /// Where along each line its label goes first (fraction of the points).
    void setLabelPosition(double fraction) { m_labelFraction = fraction; }
    double labelPosition() const { return m_labelFraction; }
    /// false: draw() leaves the labels to a PathLabels.
    void setLabelsDrawn(bool on) { m_labelsDrawn = on; }
    /// Boxes (pixels) the labels this set draws itself must keep clear of, asked for at every drawing.
    void setLabelObstacles(std::function<QVector<QRectF>()> obstacles) { m_labelObstacles = std::move(obstacles); }
    /// The boxes (pixels) of the labels this set drew itself in its last drawing.
    const QVector<QRectF>& drawnLabels() const { return m_drawnLabels; }
    /// The colour of a line's label: its pen's, opaque and darker.
    QColor labelColor(const Polyline& line) const;

protected:
    void draw(QCPPainter* painter) override;
    void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override;

private:
    QVector<Polyline> m_lines;
    bool m_arrows = false;
    bool m_sparse = false;
    double m_arrowSpacing = 70.0, m_arrowLength = 22.0;
    double m_labelFraction = 0.5;
    QFont m_labelFont;
    bool m_labelsDrawn = true;
    std::function<QVector<QRectF>()> m_labelObstacles;
    QVector<QRectF> m_drawnLabels;
};

/// A label as PathLabels drew it: its box (pixels), the point of its curve it names, and whether
/// a leader line joins the two because the label had to move off the curve to find room.
struct PlacedLabel {
    QString text;
    QRectF rect;
    QPointF anchor;
    bool leader = false;
    const PolylineSet* source = nullptr;
};

/// The labels of several PolylineSets laid out together, so that no two overlap and none covers
/// an obstacle (markers, legend, keys, messages): each goes beside a point of its own curve where
/// there is room, else into the nearest free slot of a column above or below that point, joined to
/// it by a leader line in the curve's colour; a label with no room at all is left out rather than
/// drawn over another. The sets are served in the order given, so the first gets the best places.
/// Drawn above the sets (its own plottable on the same layer).
class PathLabels : public PlainPlottable {
public:
    PathLabels(QCPAxis* keyAxis, QCPAxis* valueAxis);
    /// The sets whose labels this lays out; they stop drawing their labels themselves.
    void setSources(const QVector<PolylineSet*>& sources);
    /// Boxes (pixels) the labels must keep clear of, asked for at every drawing.
    void setObstacles(std::function<QVector<QRectF>()> obstacles) { m_obstacles = std::move(obstacles); }
    /// The labels of the last drawing.
    const QVector<PlacedLabel>& placed() const { return m_placed; }
    /// Nanoseconds spent laying labels out, over all drawings so far (the drawing itself excluded).
    qint64 layoutNanoseconds() const { return m_layoutNs; }

protected:
    void draw(QCPPainter* painter) override;
    void drawLegendIcon(QCPPainter*, const QRectF&) const override {}

private:
    QVector<PolylineSet*> m_sources;
    std::function<QVector<QRectF>()> m_obstacles;
    QVector<PlacedLabel> m_placed;
    qint64 m_layoutNs = 0;
};

/// The wind as arrows on a grid aligned to round coordinates, about `spacing` pixels apart; all
/// arrows share one scale (the fastest in view spans 90 % of the spacing). Arrows where |w| > V
/// are drawn in a warning colour. A key in the corner gives the scale.
class QuiverPlot : public PlainPlottable {
public:
    QuiverPlot(QCPAxis* keyAxis, QCPAxis* valueAxis);
    void setField(WindFieldPtr field, double airspeed);
    /// The clock time (h) at which the wind is drawn (a wind that changes with time).
    void setTime(double t) { m_time = t; }
    double time() const { return m_time; }
    /// One arrow of the last drawing: its grid point (km) and the wind drawn there (km/h).
    struct Arrow {
        Vec2 at;
        Vec2 w;
    };
    const std::vector<Arrow>& drawnArrows() const { return m_drawn; }
    void setSpacing(double pixels) { m_spacing = pixels; }
    void setKeyFont(const QFont& font) { m_keyFont = font; }
    /// Pixels per km/h used in the last drawing (0 before the first).
    double scale() const { return m_scale; }
    /// The box of the scale key in the last drawing (empty when there was none).
    QRectF keyRect() const { return m_keyRect; }

protected:
    void draw(QCPPainter* painter) override;
    void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override;

private:
    /// The key at the bottom right of `rect`: an arrow of keySpeed km/h at the current scale.
    void drawKey(QCPPainter* painter, double keySpeed, const QRectF& rect, double head, double lineWidth);

    WindFieldPtr m_field;
    double m_airspeed = 1.0;
    double m_time = kStationaryTime;
    std::vector<Arrow> m_drawn;
    double m_spacing = 46.0;
    double m_scale = 0.0;
    QRectF m_keyRect;
    QFont m_keyFont;
};

/// Tints and hatches the region where the wind is faster than the airship, |w| > V.
class FastRegion : public PlainPlottable {
public:
    FastRegion(QCPAxis* keyAxis, QCPAxis* valueAxis);
    void setField(WindFieldPtr field, double airspeed);
    /// The clock time (h) of the wind compared with V.
    void setTime(double t);

protected:
    void draw(QCPPainter* painter) override;
    void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override;

private:
    WindFieldPtr m_field;
    double m_airspeed = 1.0;
    double m_time = kStationaryTime;
    QImage m_cache;
    QString m_cacheKey;
};

/// Point markers: the start A, the target B, the extra starts of an experiment.
class MarkerSet : public PlainPlottable {
public:
    using Style = model::MarkerStyle;
    using Marker = model::Marker;
    MarkerSet(QCPAxis* keyAxis, QCPAxis* valueAxis);
    void setMarkers(QVector<Marker> markers) { m_markers = std::move(markers); }
    void setSizeScale(double s) { m_sizeScale = s; }
    void setLabelFont(const QFont& font) { m_font = font; }
    /// The boxes (pixels) the markers and their labels cover under the current axes.
    QVector<QRectF> occupied() const;
    const QVector<Marker>& markers() const { return m_markers; }

protected:
    void draw(QCPPainter* painter) override;
    void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override;

private:
    /// Centre, radius and label box of a marker in pixels.
    struct Geometry {
        QPointF centre;
        double radius;
        QRectF label;
    };
    Geometry geometry(const Marker& m) const;
    QVector<Marker> m_markers;
    double m_sizeScale = 1.0;
    QFont m_font;
};

/// Small crosses (×) at points (km), a fixed size in pixels: the conjugate points on the other
/// extremals through A and B.
class CrossMarks : public PlainPlottable {
public:
    CrossMarks(QCPAxis* keyAxis, QCPAxis* valueAxis);
    void setPoints(QVector<QPointF> points) { m_points = std::move(points); }
    const QVector<QPointF>& points() const { return m_points; }
    void setSizeScale(double s) { m_sizeScale = s; }
    /// The boxes (pixels) the crosses cover under the current axes (labels keep clear of them).
    QVector<QRectF> occupied() const;

protected:
    void draw(QCPPainter* painter) override;
    void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override;

private:
    double halfSize() const { return 5.0 * m_sizeScale; }
    QVector<QPointF> m_points;
    double m_sizeScale = 1.0;
};

/// The airship at one instant of the optimal flight: hull along the heading, and the heading
/// velocity V·e_β, the wind w and the ground velocity V·e_β + w as arrows (one common scale).
class AirshipItem : public PlainPlottable {
public:
    AirshipItem(QCPAxis* keyAxis, QCPAxis* valueAxis);
    void setState(const QPointF& position, double beta, const QPointF& wind, double airspeed);
    double heading() const { return m_beta; }
    void setSizeScale(double s) { m_sizeScale = s; }
    void setLabelFont(const QFont& font) { m_font = font; }
    /// Boxes (pixels) the arrows' labels keep clear of where they can (the paths' labels, the
    /// markers), asked for at every drawing.
    void setLabelObstacles(std::function<QVector<QRectF>()> obstacles) { m_labelObstacles = std::move(obstacles); }
    /// The boxes of the arrows' labels as last drawn (pixels).
    const QVector<QRectF>& drawnLabels() const { return m_drawnLabels; }

protected:
    void draw(QCPPainter* painter) override;
    void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override;

private:
    std::function<QVector<QRectF>()> m_labelObstacles;
    QVector<QRectF> m_drawnLabels;
    QPointF m_pos, m_wind;
    double m_beta = 0.0, m_airspeed = 1.0, m_sizeScale = 1.0;
    QFont m_font;
};

/// The no-fly zones: their union filled with a translucent dark grey and hatched, each zone's
/// boundary a solid dark line; circles as polygons whose chords stray at most a quarter of a pixel
/// (model::circleSegments). The selected zone is outlined more heavily, with its handles: the
/// rim's (a circle's radius) and each corner's (a polygon's). The hatching is drawn as lines
/// cut to the union, not as a brush pattern or a clip, so that every export draws it alike.
class NoFlyZones : public PlainPlottable {
public:
    NoFlyZones(QCPAxis* keyAxis, QCPAxis* valueAxis);
    void setZones(Obstacles zones) { m_zones = std::move(zones); }
    const Obstacles& zones() const { return m_zones; }
    /// The zone drawn with its handles (−1: none).
    void setSelected(int index) { m_selected = index; }
    int selected() const { return m_selected; }
    void setSizeScale(double s) { m_sizeScale = s; }
    /// The boundary of zone `index` in pixels under the current axes (not closed).
    QPolygonF outline(int index) const;
    /// The handles of zone `index` in pixels: a circle's one on its rim, due east of the centre;
    /// a polygon's at its corners, in their order.
    QVector<QPointF> handles(int index) const;
    /// Half the side of a handle's square (pixels); a press within about this of a handle grabs it.
    double handleRadius() const { return 5.0 * m_sizeScale; }
    /// Colours of the fill, the hatching and the boundary.
    static QColor fillColor() { return QColor(40, 40, 50, 80); }
    static QColor hatchColor() { return QColor(35, 35, 45, 170); }
    static QColor outlineColor() { return QColor(25, 25, 30); }

protected:
    void draw(QCPPainter* painter) override;
    void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override;

private:
    Obstacles m_zones;
    int m_selected = -1;
    double m_sizeScale = 1.0;
};

/// The polygon zone being drawn: its corners (km) joined by a dashed line, on to the mouse and
/// back to the first corner, the area it will have tinted, each corner a small square.
class ZoneDraft : public PlainPlottable {
public:
    ZoneDraft(QCPAxis* keyAxis, QCPAxis* valueAxis);
    void setCorners(std::vector<Vec2> corners, std::optional<Vec2> cursor)
    {
        m_corners = std::move(corners);
        m_cursor = cursor;
    }
    /// A circle being drawn instead of a polygon (none: the corners are drawn).
    void setCircle(std::optional<CircleZone> circle) { m_circle = circle; }
    void setSizeScale(double s) { m_sizeScale = s; }

protected:
    void draw(QCPPainter* painter) override;
    void drawLegendIcon(QCPPainter*, const QRectF&) const override {}

private:
    std::vector<Vec2> m_corners;
    std::optional<Vec2> m_cursor;
    std::optional<CircleZone> m_circle;
    double m_sizeScale = 1.0;
};

/// The pieces of the lines x − y = c (pixels; spacing `spacing`, over `box`) that lie inside the
/// union of `polygons` (each of one orientation): the hatching of NoFlyZones, by the non-zero
/// winding rule along each line.
QVector<QLineF> hatchInside(const QVector<QPolygonF>& polygons, const QRectF& box, double spacing);

/// A legend entry that draws nothing on the plane: a symbol (the unreachable starts' ×, the grey
/// of the unreachable region) explained in the legend.
class LegendKey : public PlainPlottable {
public:
    enum class Symbol { Cross, Region };
    LegendKey(QCPAxis* keyAxis, QCPAxis* valueAxis, Symbol symbol);

protected:
    void draw(QCPPainter*) override {}
    void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override;

private:
    Symbol m_symbol;
};

/// A legend entry for an overlay that is switched on but has nothing to draw: its icon faded and
/// the reason in grey ("No caustic in view: …"), so that an empty overlay does not look broken.
class NoteLegendItem : public QCPAbstractLegendItem {
public:
    /// `brief`: the text for a legend short of room (setBrief).
    NoteLegendItem(QCPLegend* legend, const PlainPlottable* plottable, QString text, QString brief);
    const QString& text() const { return m_brief ? m_briefText : m_text; }
    void setBrief(bool on) { m_brief = on; }

protected:
    void draw(QCPPainter* painter) override;
    QSize minimumOuterSizeHint() const override;

private:
    QFont noteFont() const; ///< the legend's font, in italics
    const PlainPlottable* m_plottable;
    QString m_text, m_briefText;
    bool m_brief = false;
};

/// Colours shared by the views (colour-blind safe where it matters).
namespace Palette {
inline const QColor optimal{0, 90, 200};
inline const QColor other{90, 90, 90};
inline const QColor backward{0, 140, 120};
inline const QColor fan{165, 85, 0}; // dark enough to read on the |w| > V hatching
inline const QColor front{150, 40, 160};
inline const QColor pursuit{200, 30, 30};
inline const QColor straight{110, 70, 20};
inline const QColor isochrone{40, 40, 40};
inline const QColor caustic{215, 0, 110};
inline const QColor cutLocus{0, 0, 0};
inline const QColor corridor{0, 120, 190};
inline const QColor conjugate{215, 0, 110};
inline const QColor start{20, 150, 60};
inline const QColor target{200, 20, 20};
inline const QColor fast{220, 60, 40};
inline const QColor heading{0, 90, 200};
inline const QColor wind{20, 150, 60};
inline const QColor ground{20, 20, 20};
/// Where B cannot be reached from (the time-to-go map's NaN cells). Opaque: the map is drawn as
/// a premultiplied image, and the wind and the hatching are drawn over it.
inline const QColor unreachable{196, 196, 204};
} // namespace Palette

} // namespace zermelo::ui
