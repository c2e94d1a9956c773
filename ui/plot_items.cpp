#include "plot_items.h"

#include "label_layout.h"
#include "language.h"
#include "zone_edit.h"

#include <QElapsedTimer>
#include <QPainterPath>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace zermelo::ui {

namespace {

double niceStep(double raw)
{
    if (!(raw > 0.0) || !std::isfinite(raw))
        return 1.0;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 2.5, 5.0})
        if (m * mag >= raw)
            return m * mag;
    return 10.0 * mag;
}

/// Text with a translucent white box behind it, so it stays readable over lines and colour.
void drawLabel(QCPPainter* painter, const QRectF& rect, const QString& text, const QColor& color)
{
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 210));
    painter->drawRoundedRect(model::labelBox(rect), 3, 3);
    painter->setPen(color);
    painter->drawText(rect, Qt::AlignCenter, text);
}

/// The polyline without the points closer than half a pixel to the last one kept (the first and
/// the last always kept): the same stroke to the eye, with fewer segments for the stroker.
void thinned(const QVector<QPointF>& px, QVector<QPointF>& out)
{
    out.clear();
    out.push_back(px.front());
    for (qsizetype k = 1; k + 1 < px.size(); ++k) {
        const QPointF d = px[k] - out.back();
        if (d.x() * d.x() + d.y() * d.y() >= 0.25)
            out.push_back(px[k]);
    }
    out.push_back(px.back());
}

/// The points of a line tried for its label, those inside the view; failing those, the middle of
/// its visible part (none when it is not in view).
QVector<QPointF> labelAnchors(const Polyline& line, double preferred, const QRectF& clip,
                              const std::function<QPointF(qsizetype)>& pixel)
{
    QVector<QPointF> anchors;
    for (qsizetype k : model::labelPoints(preferred, line.points.size()))
        if (const QPointF p = pixel(k); clip.contains(p))
            anchors.push_back(p);
    if (!anchors.isEmpty())
        return anchors;
    QVector<QPointF> inside;
    for (qsizetype k = 0; k < line.points.size(); ++k)
        if (const QPointF p = pixel(k); clip.contains(p))
            inside.push_back(p);
    if (!inside.isEmpty())
        anchors.push_back(inside[inside.size() / 2]);
    return anchors;
}

} // namespace

QCPRange PlainPlottable::getKeyRange(bool& foundRange, QCP::SignDomain) const
{
    foundRange = false;
    return {};
}

QCPRange PlainPlottable::getValueRange(bool& foundRange, QCP::SignDomain, const QCPRange&) const
{
    foundRange = false;
    return {};
}

QPointF PlainPlottable::pixelDirection(double beta) const
{
    const QCPAxis* x = keyAxis();
    const QCPAxis* y = valueAxis();
    const double sx = x->coordToPixel(1.0) - x->coordToPixel(0.0);
    const double sy = y->coordToPixel(1.0) - y->coordToPixel(0.0);
    QPointF d(std::cos(beta) * sx, std::sin(beta) * sy);
    const double n = std::hypot(d.x(), d.y());
    return n > 0.0 ? d / n : QPointF(1.0, 0.0);
}

void PlainPlottable::drawCross(QCPPainter* painter, const QPointF& centre, double half)
{
    painter->drawLine(centre + QPointF(-half, -half), centre + QPointF(half, half));
    painter->drawLine(centre + QPointF(-half, half), centre + QPointF(half, -half));
}

void PlainPlottable::drawArrow(QCPPainter* painter, const QPointF& from, const QPointF& to, double head)
{
    const QPointF d = to - from;
    const double len = std::hypot(d.x(), d.y());
    if (len < 1e-9)
        return;
    const QPointF u = d / len, n(-u.y(), u.x());
    const double h = std::min(head, 0.6 * len);
    const QPointF base = to - u * h;
    painter->drawLine(from, base + u * 0.3 * h);
    QPolygonF tip;
    tip << to << base + n * 0.45 * h << base - n * 0.45 * h;
    const QBrush old = painter->brush();
    painter->setBrush(painter->pen().color());
    QPen outline = painter->pen();
    outline.setWidthF(1.0);
    outline.setStyle(Qt::SolidLine);
    const QPen keep = painter->pen();
    painter->setPen(outline);
    painter->drawPolygon(tip);
    painter->setPen(keep);
    painter->setBrush(old);
}

// ---------------------------------------------------------------------------------------------

PolylineSet::PolylineSet(QCPAxis* keyAxis, QCPAxis* valueAxis)
    : PlainPlottable(keyAxis, valueAxis)
{
}

void PolylineSet::setHeadingArrows(bool on, double spacing, double length)
{
    m_arrows = on;
    m_arrowSpacing = spacing;
    m_arrowLength = length;
}

void PolylineSet::draw(QCPPainter* painter)
{
    const QCPAxis* x = keyAxis();
    const QCPAxis* y = valueAxis();
    const QRectF clip = clipRect();
    m_drawnLabels.clear();
    model::LabelLayout layout(clip, m_labelsDrawn && m_labelObstacles ? m_labelObstacles() : QVector<QRectF>(), 0.0, false);
    painter->setFont(m_labelFont);
    const QFontMetricsF fm(m_labelFont);
    QVector<QPointF> px, stroke;
    for (const Polyline& line : m_lines) {
        if (line.points.size() < 2)
            continue;
        px.resize(line.points.size());
        for (qsizetype k = 0; k < line.points.size(); ++k)
            px[k] = QPointF(x->coordToPixel(line.points[k].x()), y->coordToPixel(line.points[k].y()));
        QPen pen = mPen;
        if (line.color.isValid()) {
            QColor c = line.color;
            c.setAlpha(mPen.color().alpha());
            pen.setColor(c);
        }
        if (line.diffracted)
            pen.setStyle(Qt::DotLine);
        painter->setPen(pen);
        painter->setBrush(Qt::NoBrush);
        if (m_sparse) {
            thinned(px, stroke);
            painter->drawPolyline(stroke.constData(), static_cast<int>(stroke.size()));
        } else {
            painter->drawPolyline(px.constData(), static_cast<int>(px.size()));
        }

        if (m_arrows && line.headings.size() == line.points.size()) {
            QPen arrowPen = pen;
            arrowPen.setWidthF(std::max(1.5, 0.7 * pen.widthF()));
            arrowPen.setStyle(Qt::SolidLine);
            painter->setPen(arrowPen);
            double travelled = 0.5 * m_arrowSpacing;
            for (qsizetype k = 1; k < px.size(); ++k) {
                const QPointF d = px[k] - px[k - 1];
                travelled += std::hypot(d.x(), d.y());
                if (travelled < m_arrowSpacing || k + 1 == px.size())
                    continue;
                travelled = 0.0;
                if (!clip.contains(px[k]))
                    continue;
                const QPointF dir = pixelDirection(line.headings[k]);
                drawArrow(painter, px[k], px[k] + dir * m_arrowLength, 0.45 * m_arrowLength);
            }
        }

        if (m_labelsDrawn && !line.label.isEmpty()) {
            // Above right of one of the tried points; where none is free, another corner of one.
            QVector<QPointF> points;
            for (qsizetype k : model::labelPoints(m_labelFraction, px.size()))
                points.push_back(px[k]);
            if (const auto slot = layout.beside(points, model::labelSize(fm, line.label), model::LabelLayout::Order::SlotFirst)) {
                layout.take(slot->text);
                m_drawnLabels.push_back(model::labelBox(slot->text));
                drawLabel(painter, slot->text, line.label, labelColor(line));
            }
        }
    }
}

QColor PolylineSet::labelColor(const Polyline& line) const
{
    QColor c = line.color.isValid() ? line.color : mPen.color();
    c.setAlpha(255);
    return c.darker(130);
}

void PolylineSet::drawLegendIcon(QCPPainter* painter, const QRectF& rect) const
{
    painter->setPen(mPen);
    painter->drawLine(QLineF(rect.left(), rect.center().y(), rect.right(), rect.center().y()));
    if (m_arrows) {
        QPen p = mPen;
        p.setWidthF(1.5);
        painter->setPen(p);
        drawArrow(painter, rect.center(), rect.center() + QPointF(0, -rect.height() * 0.5), 5);
    }
}

// ---------------------------------------------------------------------------------------------

PathLabels::PathLabels(QCPAxis* keyAxis, QCPAxis* valueAxis)
    : PlainPlottable(keyAxis, valueAxis)
{
}

void PathLabels::setSources(const QVector<PolylineSet*>& sources)
{
    for (PolylineSet* s : m_sources)
        s->setLabelsDrawn(true);
    m_sources = sources;
    for (PolylineSet* s : m_sources)
        s->setLabelsDrawn(false);
}

void PathLabels::draw(QCPPainter* painter)
{
    QElapsedTimer clock;
    clock.start();
    m_placed.clear();
    const QCPAxis* x = keyAxis();
    const QCPAxis* y = valueAxis();
    // A free slot: inside the view, at least a pixel clear of every label and obstacle so far.
    model::LabelLayout layout(clipRect(), m_obstacles ? m_obstacles() : QVector<QRectF>(), 1.0, true);
    struct Pending {
        QRectF rect; ///< of the text
        QColor color;
        QFont font;
        double leaderWidth;
    };
    QVector<Pending> pending;
    for (const PolylineSet* set : m_sources) {
        if (!set->visible())
            continue;
        const QFontMetricsF fm(set->labelFont());
        for (const Polyline& line : set->lines()) {
            if (line.label.isEmpty() || line.points.size() < 2)
                continue;
            const auto pixel = [&](qsizetype k) {
                return QPointF(x->coordToPixel(line.points[k].x()), y->coordToPixel(line.points[k].y()));
            };
            // Clear of its own curve (the curve must not run through its label) where there is
            // room, else anywhere free.
            QVector<QPointF> curve;
            curve.reserve(line.points.size());
            for (qsizetype k = 0; k < line.points.size(); ++k)
                if (const QPointF p = pixel(k); curve.isEmpty() || std::abs(p.x() - curve.back().x()) + std::abs(p.y() - curve.back().y()) >= 2.0)
                    curve.push_back(p);
            const QVector<QPointF> anchors = labelAnchors(line, set->labelPosition(), layout.clip(), pixel);
            const QSizeF size = model::labelSize(fm, line.label);
            layout.setCurve(std::move(curve));
            std::optional<model::LabelSlot> slot = layout.place(anchors, size);
            layout.setCurve({});
            if (!slot)
                slot = layout.place(anchors, size);
            if (!slot)
                continue; // no room anywhere: left out rather than drawn over another
            m_placed.push_back({line.label, model::labelBox(slot->text), slot->anchor, slot->leader, set});
            pending.push_back({slot->text, set->labelColor(line), set->labelFont(), std::max(1.0, 0.5 * set->pen().widthF())});
        }
    }
    m_layoutNs += clock.nsecsElapsed();
    // Leaders first, so that they pass under the labels.
    for (qsizetype i = 0; i < m_placed.size(); ++i) {
        if (!m_placed[i].leader)
            continue;
        const QRectF& b = m_placed[i].rect;
        const QPointF a = m_placed[i].anchor;
        const QPointF end(std::clamp(a.x(), b.left(), b.right()), std::clamp(a.y(), b.top(), b.bottom()));
        QColor c = pending[i].color;
        c.setAlpha(200);
        const double w = pending[i].leaderWidth;
        painter->setPen(QPen(c, w, Qt::SolidLine, Qt::RoundCap));
        painter->drawLine(a, end);
        painter->setBrush(c);
        painter->drawEllipse(a, 1.5 * w, 1.5 * w);
    }
    for (qsizetype i = 0; i < m_placed.size(); ++i) {
        painter->setFont(pending[i].font);
        drawLabel(painter, pending[i].rect, m_placed[i].text, pending[i].color);
    }
}

// ---------------------------------------------------------------------------------------------

QuiverPlot::QuiverPlot(QCPAxis* keyAxis, QCPAxis* valueAxis)
    : PlainPlottable(keyAxis, valueAxis)
{
}

void QuiverPlot::setField(WindFieldPtr field, double airspeed)
{
    m_field = std::move(field);
    m_airspeed = airspeed;
}

void QuiverPlot::draw(QCPPainter* painter)
{
    m_scale = 0.0;
    m_keyRect = QRectF();
    m_drawn.clear();
    if (!m_field)
        return;
    const QCPAxis* x = keyAxis();
    const QCPAxis* y = valueAxis();
    const QRectF rect = clipRect();
    const double pxPerKm = std::abs(x->coordToPixel(1.0) - x->coordToPixel(0.0));
    if (!(pxPerKm > 0.0))
        return;
    const double step = niceStep(m_spacing / pxPerKm);
    // The grid is offset by a fraction of a step far from 0 and 1/2: on whole (or half) steps it
    // would sit on the zeros of a field such as the jet's U·sin(π y/L) and every arrow vanish.
    constexpr double offset = 0.381966; // (3 − √5)/2
    const QCPRange xr = x->range(), yr = y->range();
    const double i0 = std::ceil(xr.lower / step - offset), i1 = std::floor(xr.upper / step - offset);
    const double j0 = std::ceil(yr.lower / step - offset), j1 = std::floor(yr.upper / step - offset);
    if ((i1 - i0 + 1) * (j1 - j0 + 1) > 40000)
        return;
    struct Sample {
        QPointF at;
        Vec2 w;
    };
    std::vector<Sample> samples;
    double maxSpeed = 0.0;
    for (double i = i0; i <= i1; ++i)
        for (double j = j0; j <= j1; ++j) {
            const Vec2 p((i + offset) * step, (j + offset) * step);
            const Vec2 w = m_field->velocity(p, m_time);
            if (!isFinite(w))
                continue;
            maxSpeed = std::max(maxSpeed, w.norm());
            samples.push_back({QPointF(x->coordToPixel(p.x()), y->coordToPixel(p.y())), w});
            m_drawn.push_back({p, w});
        }
    const double spacingPx = step * pxPerKm;
    const double head = std::clamp(0.28 * spacingPx, 5.0, 11.0);
    const double lineWidth = mPen.widthF() > 0 ? mPen.widthF() : 1.2;
    if (maxSpeed <= 1e-12) {
        m_scale = 0.0;
    } else {
        m_scale = 0.9 * spacingPx / maxSpeed;
        const QColor slow = mPen.color();
        QColor fast = Palette::fast.darker(115);
        fast.setAlpha(slow.alpha());
        for (const Sample& s : samples) {
            const double speed = s.w.norm();
            QPen pen(speed > m_airspeed ? fast : slow, lineWidth);
            pen.setCapStyle(Qt::RoundCap);
            painter->setPen(pen);
            painter->setBrush(pen.color());
            const QPointF d(s.w.x() * m_scale * (x->coordToPixel(1.0) > x->coordToPixel(0.0) ? 1 : -1),
                            -s.w.y() * m_scale * (y->coordToPixel(1.0) < y->coordToPixel(0.0) ? 1 : -1));
            const double len = std::hypot(d.x(), d.y());
            if (len < 2.5) {
                painter->drawEllipse(s.at, 1.2, 1.2);
                continue;
            }
            // Centred on the grid point, like a weather map.
            drawArrow(painter, s.at - 0.5 * d, s.at + 0.5 * d, std::min(head, 0.45 * len));
        }
    }

    // Scale key: an arrow of V km/h (or of the fastest wind in view) at the bottom right.
    const double keySpeed = m_scale > 0.0 ? std::min(m_airspeed, maxSpeed > 0 ? maxSpeed * 1.0 : m_airspeed) : 0.0;
    if (keySpeed > 0.0)
        drawKey(painter, keySpeed, rect, head, lineWidth);
}

void QuiverPlot::drawKey(QCPPainter* painter, double keySpeed, const QRectF& rect, double head, double lineWidth)
{
    const QString text = QObject::tr("%1 km/h").arg(model::formatNumber(keySpeed, 3, 'g'));
    painter->setFont(m_keyFont);
    const QFontMetricsF fm(m_keyFont);
    const double len = keySpeed * m_scale;
    const double w = len + fm.horizontalAdvance(text) + 28, h = fm.height() + 12;
    const QRectF box(rect.right() - w - 10, rect.bottom() - h - 10, w, h);
    m_keyRect = box;
    painter->setPen(QPen(QColor(150, 150, 150), 1));
    painter->setBrush(QColor(255, 255, 255, 225));
    painter->drawRoundedRect(box, 4, 4);
    QPen pen(mPen.color(), lineWidth);
    painter->setPen(pen);
    const QPointF a(box.left() + 10, box.center().y());
    drawArrow(painter, a, a + QPointF(len, 0), head);
    painter->setPen(Qt::black);
    painter->drawText(QRectF(a.x() + len + 8, box.top(), fm.horizontalAdvance(text) + 8, box.height()),
                      Qt::AlignVCenter | Qt::AlignLeft, text);
}

void QuiverPlot::drawLegendIcon(QCPPainter* painter, const QRectF& rect) const
{
    QPen pen = mPen;
    pen.setWidthF(1.5);
    painter->setPen(pen);
    drawArrow(painter, QPointF(rect.left() + 2, rect.center().y()), QPointF(rect.right() - 2, rect.center().y()), 7);
}

// ---------------------------------------------------------------------------------------------

FastRegion::FastRegion(QCPAxis* keyAxis, QCPAxis* valueAxis)
    : PlainPlottable(keyAxis, valueAxis)
{
}

void FastRegion::setField(WindFieldPtr field, double airspeed)
{
    m_field = std::move(field);
    m_airspeed = airspeed;
    m_cacheKey.clear();
}

void FastRegion::setTime(double t)
{
    if (t == m_time)
        return;
    m_time = t;
    m_cacheKey.clear();
}

void FastRegion::draw(QCPPainter* painter)
{
    if (!m_field)
        return;
    const QCPAxis* x = keyAxis();
    const QCPAxis* y = valueAxis();
    const QRect rect = clipRect();
    if (rect.width() < 2 || rect.height() < 2)
        return;
    const QString key = QStringLiteral("%1 %2 %3 %4 %5 %6")
                            .arg(rect.width())
                            .arg(rect.height())
                            .arg(x->range().lower, 0, 'g', 12)
                            .arg(x->range().upper, 0, 'g', 12)
                            .arg(y->range().lower, 0, 'g', 12)
                            .arg(y->range().upper, 0, 'g', 12);
    if (key != m_cacheKey) {
        m_cacheKey = key;
        // The mask on 3-pixel cells, then tint plus diagonal hatching at full resolution.
        constexpr int cell = 3;
        const int cw = (rect.width() + cell - 1) / cell, ch = (rect.height() + cell - 1) / cell;
        std::vector<unsigned char> mask(static_cast<std::size_t>(cw) * ch);
        for (int j = 0; j < ch; ++j)
            for (int i = 0; i < cw; ++i) {
                const Vec2 p(x->pixelToCoord(rect.left() + (i + 0.5) * cell),
                             y->pixelToCoord(rect.top() + (j + 0.5) * cell));
                const Vec2 w = m_field->velocity(p, m_time);
                mask[static_cast<std::size_t>(j) * cw + i] = isFinite(w) && w.norm() > m_airspeed;
            }
        m_cache = QImage(rect.size(), QImage::Format_ARGB32_Premultiplied);
        m_cache.fill(Qt::transparent);
        const QColor base = mBrush.color().isValid() ? mBrush.color() : Palette::fast;
        const auto premul = [](const QColor& c, int alpha) {
            return qRgba(c.red() * alpha / 255, c.green() * alpha / 255, c.blue() * alpha / 255, alpha);
        };
        const QRgb tint = premul(base, 34), hatch = premul(base, 110);
        for (int py = 0; py < rect.height(); ++py) {
            auto* line = reinterpret_cast<QRgb*>(m_cache.scanLine(py));
            const unsigned char* row = &mask[static_cast<std::size_t>(py / cell) * cw];
            for (int pxi = 0; pxi < rect.width(); ++pxi)
                if (row[pxi / cell])
                    line[pxi] = ((pxi + py) % 12 < 2) ? hatch : tint;
        }
    }
    painter->drawImage(rect.topLeft(), m_cache);
}

void FastRegion::drawLegendIcon(QCPPainter* painter, const QRectF& rect) const
{
    QColor c = Palette::fast;
    c.setAlpha(60);
    painter->setPen(Qt::NoPen);
    painter->setBrush(c);
    painter->drawRect(rect);
    c.setAlpha(150);
    painter->setBrush(QBrush(c, Qt::BDiagPattern));
    painter->drawRect(rect);
}

// ---------------------------------------------------------------------------------------------

MarkerSet::MarkerSet(QCPAxis* keyAxis, QCPAxis* valueAxis)
    : PlainPlottable(keyAxis, valueAxis)
{
}

MarkerSet::Geometry MarkerSet::geometry(const Marker& m) const
{
    const QPointF p(keyAxis()->coordToPixel(m.position.x()), valueAxis()->coordToPixel(m.position.y()));
    const double r = 7.0 * m_sizeScale;
    QRectF label;
    if (!m.label.isEmpty()) {
        const QSizeF size = model::labelSize(QFontMetricsF(m_font), m.label);
        label = QRectF(p + QPointF(r + 3, -r - size.height()), size);
    }
    return {p, r, label};
}

QVector<QRectF> MarkerSet::occupied() const
{
    QVector<QRectF> out;
    for (const Marker& m : m_markers) {
        const Geometry g = geometry(m);
        // The outer edge of what draw() paints, pen included.
        const double extent = m.style == Style::Target ? g.radius * 1.15 + 1.25 * m_sizeScale
            : m.style == Style::Start                  ? g.radius + m_sizeScale
                                                       : g.radius * 0.7 + m_sizeScale;
        out.push_back(QRectF(g.centre - QPointF(extent, extent), QSizeF(2 * extent, 2 * extent)));
        if (!g.label.isNull())
            out.push_back(model::labelBox(g.label));
    }
    return out;
}

void MarkerSet::draw(QCPPainter* painter)
{
    painter->setFont(m_font);
    for (const Marker& m : m_markers) {
        const Geometry g = geometry(m);
        const QPointF p = g.centre;
        const double r = g.radius;
        switch (m.style) {
        case Style::Start:
            painter->setPen(QPen(Qt::white, 2.0 * m_sizeScale));
            painter->setBrush(Palette::start);
            painter->drawEllipse(p, r, r);
            break;
        case Style::Target:
            painter->setPen(QPen(Palette::target, 2.5 * m_sizeScale));
            painter->setBrush(Qt::white);
            painter->drawEllipse(p, r * 1.15, r * 1.15);
            painter->setBrush(Palette::target);
            painter->setPen(Qt::NoPen);
            painter->drawEllipse(p, r * 0.45, r * 0.45);
            break;
        case Style::Extra:
            painter->setPen(QPen(Qt::white, 1.5 * m_sizeScale));
            painter->setBrush(Palette::start.darker(120));
            painter->drawEllipse(p, r * 0.7, r * 0.7);
            break;
        case Style::Failed: {
            painter->setPen(QPen(Palette::target, 2.0 * m_sizeScale));
            drawCross(painter, p, r * 0.7);
            break;
        }
        }
        if (!g.label.isNull())
            drawLabel(painter, g.label, m.label, m.style == Style::Target ? Palette::target : QColor(20, 90, 40));
    }
}

void MarkerSet::drawLegendIcon(QCPPainter* painter, const QRectF& rect) const
{
    painter->setPen(QPen(Qt::white, 1.5));
    painter->setBrush(Palette::start);
    painter->drawEllipse(rect.center(), 5, 5);
}

// ---------------------------------------------------------------------------------------------

CrossMarks::CrossMarks(QCPAxis* keyAxis, QCPAxis* valueAxis)
    : PlainPlottable(keyAxis, valueAxis)
{
}

QVector<QRectF> CrossMarks::occupied() const
{
    QVector<QRectF> out;
    const double r = halfSize() + pen().widthF();
    for (const QPointF& p : m_points) {
        const QPointF c(keyAxis()->coordToPixel(p.x()), valueAxis()->coordToPixel(p.y()));
        out.push_back(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r));
    }
    return out;
}

void CrossMarks::draw(QCPPainter* painter)
{
    const double r = halfSize();
    for (const QPointF& p : m_points) {
        const QPointF c(keyAxis()->coordToPixel(p.x()), valueAxis()->coordToPixel(p.y()));
        if (!std::isfinite(c.x()) || !std::isfinite(c.y()))
            continue;
        // A white halo first, so the cross reads on the curve it marks and on any map below.
        for (const QPen& pen : {QPen(Qt::white, pen().widthF() + 2.0 * m_sizeScale, Qt::SolidLine, Qt::RoundCap), pen()}) {
            painter->setPen(pen);
            drawCross(painter, c, r);
        }
    }
}

void CrossMarks::drawLegendIcon(QCPPainter* painter, const QRectF& rect) const
{
    const QPointF c = rect.center();
    painter->setPen(pen());
    drawCross(painter, c, std::min(5.0, 0.4 * rect.height()));
}

AirshipItem::AirshipItem(QCPAxis* keyAxis, QCPAxis* valueAxis)
    : PlainPlottable(keyAxis, valueAxis)
{
}

void AirshipItem::setState(const QPointF& position, double beta, const QPointF& wind, double airspeed)
{
    m_pos = position;
    m_beta = beta;
    m_wind = wind;
    m_airspeed = airspeed;
}

void AirshipItem::draw(QCPPainter* painter)
{
    const QCPAxis* x = keyAxis();
    const QCPAxis* y = valueAxis();
    const QPointF p(x->coordToPixel(m_pos.x()), y->coordToPixel(m_pos.y()));
    const double s = m_sizeScale;
    const double perSpeed = 70.0 * s / std::max(m_airspeed, 1e-9); // pixels per km/h
    const QPointF e = pixelDirection(m_beta);
    const double windBeta = std::atan2(m_wind.y(), m_wind.x());
    const double windLen = std::hypot(m_wind.x(), m_wind.y());
    const QPointF we = windLen > 0 ? pixelDirection(windBeta) * windLen : QPointF();
    const QPointF vHead = e * m_airspeed * perSpeed, vWind = we * perSpeed, vGround = vHead + vWind;

    painter->setFont(m_font);
    QVector<QRectF> keepClear = m_labelObstacles ? m_labelObstacles() : QVector<QRectF>();
    m_drawnLabels.clear();
    const QFontMetricsF fm(m_font);
    const auto arrow = [&](const QPointF& v, const QColor& c, double width, const QString& label) {
        if (std::hypot(v.x(), v.y()) < 1.0)
            return;
        painter->setPen(QPen(c, width * s, Qt::SolidLine, Qt::RoundCap));
        drawArrow(painter, p, p + v, 11 * s);
        // The label beyond the arrow's tip, else round the tip (then farther out), wherever it
        // covers no path label, marker or other arrow label (the optimal time stays readable in Play).
        const double along = std::atan2(v.y(), v.x());
        const QSizeF box(fm.horizontalAdvance(label) + 6 * s, fm.height() + 2 * s);
        const double reach = 0.5 * std::max(box.width(), box.height()) + 4 * s;
        QRectF chosen;
        bool free = false;
        for (const double radius : {reach, 1.8 * reach, 2.6 * reach}) {
            for (const double turn : {0.0, 0.25, -0.25, 0.5, -0.5, 0.75, -0.75}) {
                const double a = along + turn * kPi;
                const QPointF at = p + v + QPointF(std::cos(a), std::sin(a)) * radius;
                const QRectF r(at - QPointF(0.5 * box.width(), 0.5 * box.height()), box);
                if (chosen.isNull())
                    chosen = r; // the first place, when every place is taken
                if (std::none_of(keepClear.begin(), keepClear.end(), [&r](const QRectF& o) { return o.intersects(r); })) {
                    chosen = r;
                    free = true;
                    break;
                }
            }
            if (free)
                break;
        }
        keepClear.push_back(chosen);
        m_drawnLabels.push_back(chosen);
        painter->setPen(c);
        painter->drawText(chosen, Qt::AlignCenter, label);
    };
    arrow(vWind, Palette::wind, 2.5, QObject::tr("w"));
    arrow(vHead, Palette::heading, 2.5, QObject::tr("V"));
    arrow(vGround, Palette::ground, 3.0, QObject::tr("ground"));

    // The hull: an ellipse along the heading with fins.
    painter->save();
    painter->translate(p);
    painter->rotate(std::atan2(e.y(), e.x()) * 180.0 / kPi);
    painter->setPen(QPen(QColor(60, 60, 60), 1.2 * s));
    painter->setBrush(QColor(235, 235, 240));
    painter->drawEllipse(QPointF(0, 0), 17 * s, 6.5 * s);
    painter->setBrush(QColor(120, 120, 130));
    QPolygonF fin;
    fin << QPointF(-12 * s, 0) << QPointF(-19 * s, -8 * s) << QPointF(-17 * s, 0) << QPointF(-19 * s, 8 * s);
    painter->drawPolygon(fin);
    painter->drawRect(QRectF(-3 * s, 5 * s, 7 * s, 3 * s));
    painter->restore();
}

void AirshipItem::drawLegendIcon(QCPPainter* painter, const QRectF& rect) const
{
    painter->setPen(QPen(QColor(60, 60, 60), 1.2));
    painter->setBrush(QColor(235, 235, 240));
    painter->drawEllipse(rect.center(), rect.width() * 0.4, rect.height() * 0.3);
}

// ---------------------------------------------------------------------------------------------

NoFlyZones::NoFlyZones(QCPAxis* keyAxis, QCPAxis* valueAxis)
    : PlainPlottable(keyAxis, valueAxis)
{
}

QPolygonF NoFlyZones::outline(int index) const
{
    QPolygonF out;
    if (index < 0 || index >= static_cast<int>(m_zones.size()))
        return out;
    const QCPAxis* x = keyAxis();
    const QCPAxis* y = valueAxis();
    const auto pixel = [x, y](const Vec2& p) { return QPointF(x->coordToPixel(p.x()), y->coordToPixel(p.y())); };
    const ObstacleShape& shape = m_zones.shapes[static_cast<std::size_t>(index)];
    if (const auto* c = std::get_if<CircleZone>(&shape)) {
        const double radiusPixels = std::abs(x->coordToPixel(c->center.x() + c->radius) - x->coordToPixel(c->center.x()));
        for (const Vec2& p : model::circleOutline(*c, model::circleSegments(radiusPixels)))
            out << pixel(p);
    } else {
        for (const Vec2& p : std::get<PolygonZone>(shape).vertices)
            out << pixel(p);
    }
    return out;
}

QVector<QPointF> NoFlyZones::handles(int index) const
{
    QVector<QPointF> out;
    if (index < 0 || index >= static_cast<int>(m_zones.size()))
        return out;
    const QCPAxis* x = keyAxis();
    const QCPAxis* y = valueAxis();
    const ObstacleShape& shape = m_zones.shapes[static_cast<std::size_t>(index)];
    if (const auto* c = std::get_if<CircleZone>(&shape)) {
        out << QPointF(x->coordToPixel(c->center.x() + c->radius), y->coordToPixel(c->center.y()));
    } else {
        for (const Vec2& p : std::get<PolygonZone>(shape).vertices)
            out << QPointF(x->coordToPixel(p.x()), y->coordToPixel(p.y()));
    }
    return out;
}

ZoneDraft::ZoneDraft(QCPAxis* keyAxis, QCPAxis* valueAxis)
    : PlainPlottable(keyAxis, valueAxis)
{
}

void ZoneDraft::draw(QCPPainter* painter)
{
    const QCPAxis* x = keyAxis();
    const QCPAxis* y = valueAxis();
    const double s = m_sizeScale;
    if (m_circle) {
        // The circle, its centre's handle and the radius from it to the mouse (due east of it
        // when the radius is all there is).
        const QPointF c(x->coordToPixel(m_circle->center.x()), y->coordToPixel(m_circle->center.y()));
        const double rx = std::abs(x->coordToPixel(m_circle->center.x() + m_circle->radius) - c.x());
        const double ry = std::abs(y->coordToPixel(m_circle->center.y() + m_circle->radius) - c.y());
        QColor tint = NoFlyZones::fillColor();
        tint.setAlpha(tint.alpha() / 2);
        painter->setPen(QPen(NoFlyZones::outlineColor(), 2.0 * s, Qt::DashLine));
        painter->setBrush(tint);
        painter->drawEllipse(c, rx, ry);
        const QPointF rim = m_cursor ? QPointF(x->coordToPixel(m_cursor->x()), y->coordToPixel(m_cursor->y()))
                                     : QPointF(c.x() + rx, c.y());
        painter->setPen(QPen(NoFlyZones::outlineColor(), 1.5 * s));
        painter->drawLine(c, rim);
        painter->setBrush(Qt::white);
        const double h = 4.0 * s;
        painter->drawRect(QRectF(c.x() - h, c.y() - h, 2 * h, 2 * h));
        return;
    }
    if (m_corners.empty())
        return;
    QPolygonF line;
    for (const Vec2& p : m_corners)
        line << QPointF(x->coordToPixel(p.x()), y->coordToPixel(p.y()));
    const qsizetype corners = line.size();
    if (m_cursor)
        line << QPointF(x->coordToPixel(m_cursor->x()), y->coordToPixel(m_cursor->y()));
    if (line.size() >= 3) {
        QColor tint = NoFlyZones::fillColor();
        tint.setAlpha(tint.alpha() / 2);
        painter->setPen(Qt::NoPen);
        painter->setBrush(tint);
        painter->drawPolygon(line);
        line << line.front(); // the closing edge the zone will have
    }
    painter->setBrush(Qt::NoBrush);
    painter->setPen(QPen(NoFlyZones::outlineColor(), 2.0 * s, Qt::DashLine));
    painter->drawPolyline(line);
    painter->setPen(QPen(NoFlyZones::outlineColor(), 1.5 * s));
    painter->setBrush(Qt::white);
    const double h = 4.0 * s;
    for (qsizetype k = 0; k < corners; ++k)
        painter->drawRect(QRectF(line[k].x() - h, line[k].y() - h, 2 * h, 2 * h));
}

QVector<QLineF> hatchInside(const QVector<QPolygonF>& polygons, const QRectF& box, double spacing)
{
    QVector<QLineF> out;
    if (polygons.isEmpty() || !(spacing > 0.0) || box.isEmpty())
        return out;
    // Lines x − y = c, pointing along d = (1, 1); a point p of one is p = (c, 0) + s d.
    const double cMin = std::floor((box.left() - box.bottom()) / spacing) * spacing;
    const double cMax = box.right() - box.top();
    struct Crossing {
        double s;
        int sign;
    };
    std::vector<Crossing> crossings;
    for (double c = cMin; c <= cMax; c += spacing) {
        crossings.clear();
        for (const QPolygonF& poly : polygons)
            for (qsizetype k = 0; k < poly.size(); ++k) {
                const QPointF a = poly[k], b = poly[(k + 1) % poly.size()];
                const double fa = a.x() - a.y() - c, fb = b.x() - b.y() - c;
                // Half-open, so that a corner on the line counts once.
                if ((fa < 0.0) == (fb < 0.0))
                    continue;
                const double t = fa / (fa - fb);
                const QPointF q = a + t * (b - a);
                crossings.push_back({q.y(), fa < 0.0 ? 1 : -1}); // along d, s is the point's y
            }
        std::sort(crossings.begin(), crossings.end(), [](const Crossing& l, const Crossing& r) { return l.s < r.s; });
        int winding = 0;
        for (std::size_t k = 0; k + 1 < crossings.size(); ++k) {
            winding += crossings[k].sign;
            if (winding != 0) {
                const double s0 = std::max({crossings[k].s, box.top(), box.left() - c});
                const double s1 = std::min({crossings[k + 1].s, box.bottom(), box.right() - c});
                if (s1 > s0)
                    out.push_back(QLineF(c + s0, s0, c + s1, s1));
            }
        }
    }
    return out;
}

void NoFlyZones::draw(QCPPainter* painter)
{
    if (m_zones.empty())
        return;
    const int count = static_cast<int>(m_zones.size());
    QVector<QPolygonF> outlines;
    QPainterPath area;
    area.setFillRule(Qt::WindingFill);
    for (int k = 0; k < count; ++k) {
        QPolygonF poly = outline(k);
        // One orientation for all: the non-zero rule then fills their union.
        double twiceArea = 0.0;
        for (qsizetype i = 0; i < poly.size(); ++i) {
            const QPointF a = poly[i], b = poly[(i + 1) % poly.size()];
            twiceArea += a.x() * b.y() - b.x() * a.y();
        }
        if (twiceArea < 0.0)
            std::reverse(poly.begin(), poly.end());
        area.addPolygon(poly);
        area.closeSubpath();
        outlines << poly;
    }
    const double s = m_sizeScale;
    painter->setPen(Qt::NoPen);
    painter->setBrush(fillColor());
    painter->drawPath(area);
    const QRectF box = QRectF(clipRect()).intersected(area.boundingRect());
    painter->setPen(QPen(hatchColor(), 1.1 * s));
    const QVector<QLineF> hatch = hatchInside(outlines, box, 9.0 * s);
    if (!hatch.isEmpty())
        painter->drawLines(hatch);
    painter->setBrush(Qt::NoBrush);
    for (int k = 0; k < count; ++k) {
        const bool selected = k == m_selected;
        painter->setPen(QPen(outlineColor(), (selected ? 3.2 : 1.8) * s, selected ? Qt::DashLine : Qt::SolidLine,
                             Qt::SquareCap, Qt::RoundJoin));
        painter->drawPolygon(outlines[k]);
    }
    if (m_selected >= 0 && m_selected < count) {
        painter->setPen(QPen(outlineColor(), 1.5 * s));
        painter->setBrush(Qt::white);
        const double h = handleRadius();
        for (const QPointF& p : handles(m_selected))
            painter->drawRect(QRectF(p.x() - h, p.y() - h, 2 * h, 2 * h));
    }
}

void NoFlyZones::drawLegendIcon(QCPPainter* painter, const QRectF& rect) const
{
    const QRectF r = rect.adjusted(1, 1, -1, -1);
    painter->setPen(Qt::NoPen);
    painter->setBrush(fillColor());
    painter->drawRect(r);
    painter->setPen(QPen(hatchColor(), 1.0));
    const QVector<QLineF> hatch = hatchInside({QPolygonF(r)}, r, std::max(4.0, r.height() / 2.5));
    if (!hatch.isEmpty())
        painter->drawLines(hatch);
    painter->setPen(QPen(outlineColor(), 1.5));
    painter->setBrush(Qt::NoBrush);
    painter->drawRect(r);
}

// ---------------------------------------------------------------------------------------------

LegendKey::LegendKey(QCPAxis* keyAxis, QCPAxis* valueAxis, Symbol symbol)
    : PlainPlottable(keyAxis, valueAxis)
    , m_symbol(symbol)
{
}

void LegendKey::drawLegendIcon(QCPPainter* painter, const QRectF& rect) const
{
    const QPointF c = rect.center();
    const double a = 0.35 * std::min(rect.width(), rect.height()) + 1.0;
    switch (m_symbol) {
    case Symbol::Cross:
        // As MarkerSet draws a start from which B cannot be reached.
        painter->setPen(QPen(Palette::target, std::max(1.5, 0.15 * a)));
        drawCross(painter, c, a);
        break;
    case Symbol::Region:
        painter->setPen(QPen(Palette::unreachable.darker(150), 1.0));
        painter->setBrush(Palette::unreachable);
        painter->drawRect(rect.adjusted(1, 1, -1, -1));
        break;
    }
}

NoteLegendItem::NoteLegendItem(QCPLegend* legend, const PlainPlottable* plottable, QString text, QString brief)
    : QCPAbstractLegendItem(legend)
    , m_plottable(plottable)
    , m_text(std::move(text))
    , m_briefText(std::move(brief))
{
    setTextColor(QColor(110, 110, 110));
}

QFont NoteLegendItem::noteFont() const
{
    QFont font = mFont;
    font.setItalic(true);
    return font;
}

void NoteLegendItem::draw(QCPPainter* painter)
{
    const QSize icon = mParentLegend->iconSize();
    const QFont font = noteFont();
    painter->setFont(font);
    painter->setPen(mTextColor);
    const QFontMetrics fm(font);
    const int textHeight = std::max(fm.height(), icon.height());
    painter->drawText(QRect(mRect.x() + icon.width() + mParentLegend->iconTextPadding(), mRect.y(),
                            fm.horizontalAdvance(text()) + 2, textHeight),
                      Qt::AlignLeft | Qt::AlignVCenter, text());
    const QRect iconRect(QPoint(mRect.x(), mRect.y() + (textHeight - icon.height()) / 2), icon);
    painter->save();
    painter->setClipRect(iconRect, Qt::IntersectClip);
    painter->setOpacity(0.3); // the overlay is on, but nothing of it is drawn
    m_plottable->drawIcon(painter, iconRect);
    painter->restore();
}

QSize NoteLegendItem::minimumOuterSizeHint() const
{
    const QFontMetrics fm(noteFont());
    const QSize icon = mParentLegend->iconSize();
    return QSize(icon.width() + mParentLegend->iconTextPadding() + fm.horizontalAdvance(text()) + 2 + mMargins.left() + mMargins.right(),
                 std::max(fm.height(), icon.height()) + mMargins.top() + mMargins.bottom());
}

} // namespace zermelo::ui
