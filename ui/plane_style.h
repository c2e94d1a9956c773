/// The look of the plane view, in one place: fonts, pens and sizes, for the screen and for the
/// presentation mode (large fonts, thick lines, for a projector).
#pragma once

#include <QFont>
#include <QMargins>
#include <QPen>
#include <QSize>

namespace zermelo::ui {

/// How one set of curves is drawn: its pen, and its labels' font and preferred place along it
/// (a fraction of its points).
struct CurveStyle {
    QPen pen;
    QFont labelFont;
    double labelPosition = 0.5;
};

struct PlaneStyle {
    double scale = 1.0; ///< 2 in presentation mode: line widths and marker sizes
    QFont tickFont, axisLabelFont, smallFont, markerFont, messageFont;
    QPen axisPen, tickPen, subTickPen, gridPen, zeroLinePen;
    int colorBarWidth = 20;
    QSize legendIconSize;
    QPen quiverPen;
    int quiverSpacing = 46; ///< pixels between the wind arrows
    QPen isochrones;
    CurveStyle backward, fan, fronts, pursuit, straight, others, extras, ghost, optimal;
    CurveStyle caustic, cutLocus, corridor;
    QPen conjugateMark; ///< the × on a conjugate point
    double headingArrowSpacing = 75.0, headingArrowLength = 20.0; ///< pixels, along the optimal path
    double airshipScale = 1.0;
    QMargins messagePadding{10, 6, 10, 6};
    QMargins busyPadding{6, 3, 6, 3};
};

/// The plane's style on the screen or in presentation mode, with `base` the widget's font.
PlaneStyle planeStyle(bool presentation, const QFont& base);

} // namespace zermelo::ui
