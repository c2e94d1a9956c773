#include "results_panel.h"

#include "core_text.h"

#include <QEvent>
#include <QLabel>
#include <QStringList>
#include <QVBoxLayout>

#include <cmath>

namespace zermelo::ui {

namespace {

QString number(double v, int decimals = 3) { return QString::number(v, 'f', decimals); }
QString degrees(double rad) { return ResultsPanel::tr("%1°").arg(number(wrapAngleSigned(rad) * 180.0 / kPi, 2)); }
QString point(const Vec2& p) { return ResultsPanel::tr("(%1, %2) km").arg(number(p.x()), number(p.y())); }
QString duration(double h) { return ResultsPanel::tr("%1 h = %2 min").arg(number(h, 4), number(h * 60.0, 2)); }

QString fieldText(const ScenarioState& st)
{
    const FieldPreset* preset = findPreset(st.fieldName);
    QStringList params;
    for (const auto& [key, value] : st.parameters)
        params << QStringLiteral("%1 = %2").arg(QString::fromStdString(key), QString::number(value, 'g', 6));
    QString text = preset ? presetTitle(*preset)
        : st.isExpression() ? ResultsPanel::tr("Custom wind")
                            : QString::fromStdString(st.fieldName);
    if (!params.isEmpty())
        text += QStringLiteral(" (%1)").arg(params.join(QStringLiteral(", ")));
    return text;
}

QString statusText(const ScenarioDocument& doc)
{
    if (doc.solving())
        return ResultsPanel::tr("solving…");
    const Solution& s = doc.solution();
    switch (s.status) {
    case SolveStatus::Converged: return ResultsPanel::tr("optimal path found (%1)").arg(methodText(s.method));
    case SolveStatus::Unreachable: return ResultsPanel::tr("unreachable");
    case SolveStatus::NotFound: return ResultsPanel::tr("no extremal found");
    case SolveStatus::IntegrationFailed: return ResultsPanel::tr("integration failed");
    case SolveStatus::InvalidInput: return ResultsPanel::tr("invalid input");
    case SolveStatus::Cancelled: return ResultsPanel::tr("cancelled");
    }
    return {};
}

QString baselineText(const ScenarioDocument& doc, const std::optional<BaselineResult>& r)
{
    if (!doc.flightsCurrent() && !r)
        return ResultsPanel::tr("computing…");
    if (!r)
        return ResultsPanel::tr("not flown");
    if (!r->arrived)
        return ResultsPanel::tr("never arrives: %1").arg(diagnosticText(r->diagnostic));
    QString text = duration(r->time);
    const Solution& s = doc.solution();
    if (s && r->time > 0.0) {
        double saving = 100.0 * (r->time - s.travelTime) / r->time;
        if (std::abs(saving) < 0.05)
            saving = 0.0; // no "-0.0 %" where the baseline is itself optimal
        text += ResultsPanel::tr("; the optimum saves %1 %").arg(number(saving, 1));
    }
    return text;
}

} // namespace

std::vector<std::pair<QString, QString>> resultRows(const ScenarioDocument& doc)
{
    const ScenarioState& st = doc.state();
    const Solution& s = doc.solution();
    std::vector<std::pair<QString, QString>> rows;
    rows.emplace_back(ResultsPanel::tr("Field"), fieldText(st));
    rows.emplace_back(ResultsPanel::tr("V"), ResultsPanel::tr("%1 km/h").arg(number(st.airspeed, 3)));
    rows.emplace_back(ResultsPanel::tr("A"), point(st.start));
    rows.emplace_back(ResultsPanel::tr("B"), point(st.target));
    rows.emplace_back(ResultsPanel::tr("Status"), statusText(doc));
    if (s) {
        rows.emplace_back(ResultsPanel::tr("T"), duration(s.travelTime));
        rows.emplace_back(ResultsPanel::tr("β_A"), degrees(s.headingAtStart));
        rows.emplace_back(ResultsPanel::tr("β_B"), degrees(s.headingAtTarget));
    } else if (!doc.solving()) {
        rows.emplace_back(ResultsPanel::tr("Why"), diagnosticText(s.diagnostic));
    }
    rows.emplace_back(ResultsPanel::tr("Extremals"), doc.solving() ? ResultsPanel::tr("…") : QString::number(s.candidates.size()));
    rows.emplace_back(ResultsPanel::tr("Pursuit"), baselineText(doc, doc.flights().pursuit));
    rows.emplace_back(ResultsPanel::tr("Straight track"), baselineText(doc, doc.flights().straightTrack));
    if (!doc.extraSolutions().empty()) {
        int solved = 0;
        for (const StartSolution& e : doc.extraSolutions())
            solved += e.solution ? 1 : 0;
        rows.emplace_back(ResultsPanel::tr("Other starts"), ResultsPanel::tr("%1 of %2 solved").arg(solved).arg(doc.extraSolutions().size()));
    }
    return rows;
}

QString resultSummary(const ScenarioDocument& doc)
{
    QStringList lines;
    for (const auto& [name, value] : resultRows(doc))
        lines << QStringLiteral("%1: %2").arg(name, value);
    return lines.join(QLatin1Char('\n'));
}

ResultsPanel::ResultsPanel(ScenarioDocument* document, QWidget* parent)
    : QWidget(parent)
    , m_doc(document)
    , m_label(new QLabel(this))
{
    setObjectName(QStringLiteral("resultsPanel"));
    auto* layout = new QVBoxLayout(this);
    m_label->setObjectName(QStringLiteral("resultsLabel"));
    m_label->setTextFormat(Qt::RichText);
    m_label->setWordWrap(true);
    m_label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_label->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    layout->addWidget(m_label);
    layout->addStretch(1);
    // Several document signals per edit collapse into one rebuild per pass of the event loop.
    m_pending.setSingleShot(true);
    m_pending.setInterval(0);
    connect(&m_pending, &QTimer::timeout, this, &ResultsPanel::rebuild);
    const auto schedule = [this] { m_pending.start(); };
    connect(m_doc, &ScenarioDocument::solutionChanged, this, schedule);
    connect(m_doc, &ScenarioDocument::overlaysChanged, this, schedule);
    connect(m_doc, &ScenarioDocument::scenarioChanged, this, schedule);
    rebuild();
}

void ResultsPanel::setPresentationMode(bool on)
{
    m_presentation = on;
    rebuild();
}

void ResultsPanel::changeEvent(QEvent* event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::LanguageChange)
        rebuild();
}

QString ResultsPanel::text() const { return resultSummary(*m_doc); }

void ResultsPanel::rebuild()
{
    QString html = QStringLiteral("<table cellspacing='2' style='font-size:%1pt'>").arg(m_presentation ? 16 : 10);
    for (const auto& [name, value] : resultRows(*m_doc)) {
        const bool key = name == ResultsPanel::tr("T") || name == ResultsPanel::tr("Status");
        html += QStringLiteral("<tr><td style='padding-right:8px'><b>%1</b></td><td>%2%3%4</td></tr>")
                    .arg(name.toHtmlEscaped(), key ? QStringLiteral("<b>") : QString(), value.toHtmlEscaped(),
                         key ? QStringLiteral("</b>") : QString());
    }
    html += QStringLiteral("</table>");
    if (html != m_label->text())
        m_label->setText(html);
}

} // namespace zermelo::ui
