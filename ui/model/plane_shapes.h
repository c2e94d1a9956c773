/// The shapes the plane view draws, as plain data in plot coordinates (km): polylines with their
/// headings and labels, and point markers. No QCustomPlot: the geometry (plane_geometry.h)
/// computes them in the model, the widgets' plottables (ui/plot_items.h) draw them.
#pragma once

#include <QColor>
#include <QPointF>
#include <QString>
#include <QVector>

namespace zermelo::model {

/// A polyline in plot coordinates (km), optionally with a heading (rad) per point and a label.
struct Polyline {
    QVector<QPointF> points;
    QVector<double> headings; ///< empty, or one per point
    QString label;
    QColor color;             ///< invalid → the set's pen colour
    bool diffracted = false;  ///< a member or front of a fan round a no-fly zone: drawn dotted
};

/// What a point marker marks: the start A, the target B, an extra start of an experiment, or an
/// extra start with no path to B (crossed).
enum class MarkerStyle { Start, Target, Extra, Failed };

/// A point marker (km) with its label.
struct Marker {
    QPointF position;
    QString label;
    MarkerStyle style = MarkerStyle::Extra;
};

} // namespace zermelo::model
