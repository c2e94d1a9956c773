/// Custom QCustomPlot plottables of the plane view: polylines with heading arrows and labels,
/// the wind quiver, the |w| > V region, the A/B markers and the animated airship.
#pragma once

#include <zermelo/wind_field.hpp>

#include <qcustomplot.h>

#include <QColor>
#include <QFont>
#include <QImage>
#include <QPointF>
#include <QString>
#include <QVector>

namespace zermelo::ui {

/// A polyline in plot coordinates (km), optionally with a heading (rad) per point and a label.
struct Polyline {
    QVector<QPointF> points;
    QVector<double> headings; ///< empty, or one per point
    QString label;
    QColor color;             ///< invalid → the set's pen colour
};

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
};

/// Many polylines with one pen; heading arrows along them (optional) and non-overlapping labels.
class PolylineSet : public PlainPlottable {
public:
    PolylineSet(QCPAxis* keyAxis, QCPAxis* valueAxis);
    void setLines(QVector<Polyline> lines) { m_lines = std::move(lines); }
    const QVector<Polyline>& lines() const { return m_lines; }
    void clear() { m_lines.clear(); }
    /// Heading arrows every `spacing` pixels of path length, `length` pixels long.
    void setHeadingArrows(bool on, double spacing = 70.0, double length = 22.0);
    void setLabelFont(const QFont& font) { m_labelFont = font; }
    /// Where along each line its label goes first (fraction of the points).
    void setLabelPosition(double fraction) { m_labelFraction = fraction; }

protected:
    void draw(QCPPainter* painter) override;
    void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override;

private:
    QVector<Polyline> m_lines;
    bool m_arrows = false;
    double m_arrowSpacing = 70.0, m_arrowLength = 22.0;
    double m_labelFraction = 0.5;
    QFont m_labelFont;
};

/// The wind as arrows on a grid aligned to round coordinates, about `spacing` pixels apart; all
/// arrows share one scale (the fastest in view spans 90 % of the spacing). Arrows where |w| > V
/// are drawn in a warning colour. A key in the corner gives the scale.
class QuiverPlot : public PlainPlottable {
public:
    QuiverPlot(QCPAxis* keyAxis, QCPAxis* valueAxis);
    void setField(WindFieldPtr field, double airspeed);
    void setSpacing(double pixels) { m_spacing = pixels; }
    void setKeyFont(const QFont& font) { m_keyFont = font; }
    /// Pixels per km/h used in the last drawing (0 before the first).
    double scale() const { return m_scale; }

protected:
    void draw(QCPPainter* painter) override;
    void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override;

private:
    WindFieldPtr m_field;
    double m_airspeed = 1.0;
    double m_spacing = 46.0;
    double m_scale = 0.0;
    QFont m_keyFont;
};

/// Tints and hatches the region where the wind is faster than the airship, |w| > V.
class FastRegion : public PlainPlottable {
public:
    FastRegion(QCPAxis* keyAxis, QCPAxis* valueAxis);
    void setField(WindFieldPtr field, double airspeed);

protected:
    void draw(QCPPainter* painter) override;
    void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override;

private:
    WindFieldPtr m_field;
    double m_airspeed = 1.0;
    QImage m_cache;
    QString m_cacheKey;
};

/// Point markers: the start A, the target B, the extra starts of an experiment.
class MarkerSet : public PlainPlottable {
public:
    enum class Style { Start, Target, Extra, Failed };
    struct Marker {
        QPointF position;
        QString label;
        Style style = Style::Extra;
    };
    MarkerSet(QCPAxis* keyAxis, QCPAxis* valueAxis);
    void setMarkers(QVector<Marker> markers) { m_markers = std::move(markers); }
    void setSizeScale(double s) { m_sizeScale = s; }
    void setLabelFont(const QFont& font) { m_font = font; }

protected:
    void draw(QCPPainter* painter) override;
    void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override;

private:
    QVector<Marker> m_markers;
    double m_sizeScale = 1.0;
    QFont m_font;
};

/// The airship at one instant of the optimal flight: hull along the heading, and the heading
/// velocity V·e_β, the wind w and the ground velocity V·e_β + w as arrows (one common scale).
class AirshipItem : public PlainPlottable {
public:
    AirshipItem(QCPAxis* keyAxis, QCPAxis* valueAxis);
    void setState(const QPointF& position, double beta, const QPointF& wind, double airspeed);
    void setSizeScale(double s) { m_sizeScale = s; }
    void setLabelFont(const QFont& font) { m_font = font; }

protected:
    void draw(QCPPainter* painter) override;
    void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override;

private:
    QPointF m_pos, m_wind;
    double m_beta = 0.0, m_airspeed = 1.0, m_sizeScale = 1.0;
    QFont m_font;
};

/// Colours shared by the views (colour-blind safe where it matters).
namespace Palette {
inline const QColor optimal{0, 90, 200};
inline const QColor other{90, 90, 90};
inline const QColor backward{0, 140, 120};
inline const QColor fan{200, 120, 0};
inline const QColor front{150, 40, 160};
inline const QColor pursuit{200, 30, 30};
inline const QColor straight{110, 70, 20};
inline const QColor isochrone{40, 40, 40};
inline const QColor start{20, 150, 60};
inline const QColor target{200, 20, 20};
inline const QColor fast{220, 60, 40};
inline const QColor heading{0, 90, 200};
inline const QColor wind{20, 150, 60};
inline const QColor ground{20, 20, 20};
} // namespace Palette

} // namespace zermelo::ui
