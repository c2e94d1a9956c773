#include "plane_style.h"

#include "plot_items.h"

namespace zermelo::ui {

namespace {

QColor withAlpha(QColor c, int alpha)
{
    c.setAlpha(alpha);
    return c;
}

QFont sized(const QFont& base, double pt, bool bold = false)
{
    QFont f = base;
    f.setPointSizeF(pt);
    f.setBold(bold);
    return f;
}

} // namespace

PlaneStyle planeStyle(bool presentation, const QFont& base)
{
    PlaneStyle st;
    const double s = st.scale = presentation ? 2.0 : 1.0;
    st.tickFont = sized(base, presentation ? 17 : 9.5);
    st.axisLabelFont = sized(base, presentation ? 20 : 11);
    st.smallFont = sized(base, presentation ? 15 : 8.5);
    st.markerFont = sized(base, presentation ? 19 : 10, true);
    st.messageFont = sized(base, presentation ? 20 : 11, true);
    st.axisPen = st.tickPen = QPen(Qt::black, s);
    st.subTickPen = QPen(Qt::black, 0.7 * s);
    st.gridPen = QPen(QColor(0, 0, 0, 30), 1, Qt::SolidLine);
    st.zeroLinePen = QPen(QColor(0, 0, 0, 80), 1);
    st.colorBarWidth = static_cast<int>(std::lround(20 * s)); // QCP's 20 px, doubled on a projector
    st.legendIconSize = QSize(static_cast<int>(26 * s), static_cast<int>(12 * s));
    st.quiverPen = QPen(QColor(70, 70, 85, 200), 1.1 * s);
    st.quiverSpacing = presentation ? 70 : 46;
    st.isochrones = QPen(withAlpha(Palette::isochrone, 200), 1.0 * s);
    const auto curve = [&st](QPen pen, double labelPosition) { return CurveStyle{pen, st.smallFont, labelPosition}; };
    st.backward = curve(QPen(withAlpha(Palette::backward, 120), 0.9 * s), 0.5);
    st.fan = curve(QPen(withAlpha(Palette::fan, 120), 0.9 * s), 0.5);
    st.fronts = curve(QPen(withAlpha(Palette::front, 230), 1.8 * s, Qt::DashLine), 0.5);
    st.pursuit = curve(QPen(withAlpha(Palette::pursuit, 230), 2.0 * s, Qt::DashLine), 0.6);
    st.straight = curve(QPen(withAlpha(Palette::straight, 230), 2.0 * s, Qt::DashDotLine), 0.4);
    st.others = curve(QPen(withAlpha(Palette::other, 170), 1.6 * s, Qt::DashLine), 0.55);
    st.extras = curve(QPen(withAlpha(Palette::optimal, 210), 2.0 * s), 0.15);
    st.ghost = curve(QPen(QColor(120, 120, 120, 130), 2.0 * s, Qt::DotLine), 0.5);
    st.optimal = CurveStyle{QPen(Palette::optimal, 3.0 * s, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin),
                            sized(base, presentation ? 17 : 10, true), 0.45};
    st.caustic = curve(QPen(withAlpha(Palette::caustic, 220), 2.2 * s, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin), 0.5);
    st.cutLocus = curve(QPen(withAlpha(Palette::cutLocus, 220), 2.6 * s, Qt::DashDotDotLine, Qt::RoundCap), 0.6);
    st.corridor = curve(QPen(withAlpha(Palette::corridor, 200), 1.4 * s, Qt::DotLine), 0.3);
    st.conjugateMark = QPen(Palette::conjugate, 2.0 * s, Qt::SolidLine, Qt::RoundCap);
    st.headingArrowSpacing = 75 * s;
    st.headingArrowLength = 20 * s;
    st.airshipScale = presentation ? 1.6 : 1.0;
    return st;
}

} // namespace zermelo::ui
