#include "time_plot.h"

#include "heading_curve.h"
#include "language.h"

#include <zermelo/numerics/dynamics.hpp>

#include <algorithm>
#include <cmath>

namespace zermelo::ui {

TimePlot::TimePlot(model::ScenarioDocument* document, QWidget* parent)
    : QCustomPlot(parent)
    , m_doc(document)
{
    setObjectName(QStringLiteral("timePlot"));
    setMinimumHeight(160);
    yAxis2->setVisible(true);
    m_heading = addGraph(xAxis, yAxis);
    m_speed = addGraph(xAxis, yAxis2);
    m_cursor = new QCPItemStraightLine(this);
    m_cursor->setPen(QPen(QColor(0, 0, 0, 120), 1, Qt::DashLine));
    m_cursor->setVisible(false);
    m_empty = new QCPItemText(this);
    m_empty->position->setType(QCPItemPosition::ptViewportRatio);
    m_empty->position->setCoords(0.5, 0.5);
    m_empty->setClipToAxisRect(false); // the whole plot is its room, not the axis rect
    m_empty->setTextAlignment(Qt::AlignCenter);
    m_empty->setColor(QColor(120, 120, 120));
    legend->setVisible(true);
    legend->setBrush(QColor(255, 255, 255, 210));
    axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
    retranslateUi();
    setPresentationMode(false);
    connect(m_doc, &model::ScenarioDocument::solutionChanged, this, &TimePlot::rebuild);
    // During a drag the curves are drawn without antialiasing; the frame after it in full.
    connect(m_doc, &model::ScenarioDocument::interactionChanged, this, [this](bool interacting) {
        m_heading->setAntialiased(!interacting);
        m_speed->setAntialiased(!interacting);
        replot(rpQueuedReplot);
    });
    rebuild();
}

void TimePlot::retranslateUi()
{
    setLocale(model::interfaceLocale()); // the axes' numbers: QCustomPlot fixes its locale when built
    setToolTip(tr("The heading β of the optimal path (left axis) and the ground speed (right axis) "
                  "against the time since A."));
    xAxis->setLabel(tr("t (h)"));
    yAxis->setLabel(tr("β (°)"));
    yAxis2->setLabel(tr("ground speed (km/h)"));
    m_heading->setName(tr("heading β"));
    m_speed->setName(tr("ground speed"));
    updateEmptyText();
}

void TimePlot::changeEvent(QEvent* event)
{
    QCustomPlot::changeEvent(event);
    if (event->type() != QEvent::LanguageChange)
        return;
    retranslateUi();
    rebuild();
}

void TimePlot::setPresentationMode(bool on)
{
    m_presentation = on;
    const double s = on ? 2.0 : 1.0;
    QFont tick = font(), label = font(), small = font();
    tick.setPointSizeF(on ? 15 : 9);
    label.setPointSizeF(on ? 17 : 10);
    small.setPointSizeF(on ? 14 : 8.5);
    for (QCPAxis* a : {xAxis, yAxis, yAxis2}) {
        a->setTickLabelFont(tick);
        a->setLabelFont(label);
        // Ticks outside the axis rect: the legend in its corner then covers none of them.
        a->setTickLength(0, static_cast<int>(5 * s));
        a->setSubTickLength(0, static_cast<int>(3 * s));
    }
    yAxis->setLabelColor(QColor(0, 90, 200));
    yAxis->setTickLabelColor(QColor(0, 90, 200));
    yAxis2->setLabelColor(QColor(200, 100, 0));
    yAxis2->setTickLabelColor(QColor(200, 100, 0));
    legend->setFont(small);
    m_heading->setPen(QPen(QColor(0, 90, 200), 2.2 * s));
    m_speed->setPen(QPen(QColor(200, 100, 0), 2.2 * s, Qt::DashLine));
    m_empty->setFont(label);
    updateEmptyText();
    for (QCPAxis* a : {xAxis, yAxis, yAxis2})
        a->ticker()->setTickStepStrategy(QCPAxisTicker::tssMeetTickCount); // the count is a limit, not a hint
    fitToSize();
    replot(rpQueuedReplot);
}

void TimePlot::rebuild()
{
    const Solution& sol = m_doc->solution();
    QVector<double> t, beta, speed;
    if (sol && sol.best() && m_doc->field()) {
        const auto& path = sol.best()->path;
        const std::vector<double> degrees = model::headingCurveDegrees(path); // in the results' range
        for (std::size_t k = 0; k < path.size(); ++k) {
            t.push_back(path[k].t);
            beta.push_back(degrees[k]);
            speed.push_back(groundVelocity(*m_doc->field(), m_doc->state().airspeed, path[k].position(), path[k].beta,
                                            m_doc->state().depart + path[k].t) // the wind at the clock time
                                .norm());
        }
    }
    m_heading->setData(t, beta, true);
    m_speed->setData(t, speed, true);
    m_empty->setVisible(t.isEmpty());
    updateEmptyText();
    if (!t.isEmpty()) {
        xAxis->setRange(0.0, t.back() > 0 ? t.back() : 1.0);
        bool found = false;
        QCPRange br = m_heading->getValueRange(found);
        if (br.size() < 2.0)
            br = QCPRange(br.center() - 1.0, br.center() + 1.0);
        yAxis->setRange(br.lower - 0.06 * br.size(), br.upper + 0.06 * br.size());
        QCPRange sr = m_speed->getValueRange(found);
        const double lo = std::min(0.0, sr.lower);
        yAxis2->setRange(lo, sr.upper > lo ? sr.upper * 1.08 : lo + 1.0);
    }
    replot(rpQueuedReplot);
}

void TimePlot::updateEmptyText()
{
    const QString text = m_doc->solving() ? tr("Solving…") : tr("No optimal path");
    const QFontMetricsF fm(m_empty->font());
    const double room = 0.92 * width();
    QStringList lines;
    for (const QString& word : text.split(QLatin1Char(' '))) {
        if (!lines.isEmpty() && fm.horizontalAdvance(lines.back() + QLatin1Char(' ') + word) <= room)
            lines.back() += QLatin1Char(' ') + word;
        else
            lines << word;
    }
    m_empty->setText(lines.join(QLatin1Char('\n')));
}

void TimePlot::resizeEvent(QResizeEvent* event)
{
    QCustomPlot::resizeEvent(event); // replots at the new size with the old ticks and fonts…
    updateEmptyText();
    fitToSize();
    replot(rpQueuedReplot); // …so once more with the ones fitted to it
}

void TimePlot::fitToSize()
{
    legend->setVisible(width() >= (m_presentation ? 640 : 360));
    // As many ticks as their labels have room for, with a label's width of space between two
    // (fewer ticks before smaller text): "0.05", "0.125" or "-160" side by side never touch.
    const QFontMetricsF tickMetrics(xAxis->tickLabelFont());
    const double label = tickMetrics.horizontalAdvance(QStringLiteral("0.000"));
    const double across = axisRect()->width() > 0 ? axisRect()->width() : 0.7 * width();
    const double up = axisRect()->height() > 0 ? axisRect()->height() : 0.7 * height();
    xAxis->ticker()->setTickCount(std::clamp(static_cast<int>(across / (2.0 * label)), 1, 6));
    for (QCPAxis* a : {yAxis, yAxis2})
        a->ticker()->setTickCount(std::clamp(static_cast<int>(up / (2.5 * tickMetrics.height())), 1, 6));
    const double room = 0.8 * (height() - 60); // the axis rect's height: the plot less the x axis
    for (QCPAxis* a : {xAxis, yAxis, yAxis2}) {
        QFont f = a->labelFont();
        f.setPointSizeF(m_presentation ? 17 : 10);
        const double along = a == xAxis ? 0.85 * width() : room;
        while (f.pointSizeF() > 7 && QFontMetricsF(f).horizontalAdvance(a->label()) > along)
            f.setPointSizeF(f.pointSizeF() - 1);
        a->setLabelFont(f);
    }
}

void TimePlot::setCursorTime(std::optional<double> t)
{
    m_cursor->setVisible(t.has_value() && !m_heading->data()->isEmpty());
    if (t) {
        m_cursor->point1->setCoords(*t, 0.0);
        m_cursor->point2->setCoords(*t, 1.0);
    }
    replot(rpQueuedReplot);
}

int TimePlot::headingPoints() const { return m_heading->dataCount(); }

} // namespace zermelo::ui
