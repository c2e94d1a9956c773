#include "results_panel.h"

#include "result_text.h"

#include <QEvent>
#include <QLabel>
#include <QStringList>
#include <QVBoxLayout>

#include <cmath>

namespace zermelo::ui {

ResultsPanel::ResultsPanel(model::ScenarioDocument* document, QWidget* parent)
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
    connect(m_doc, &model::ScenarioDocument::solutionChanged, this, schedule);
    connect(m_doc, &model::ScenarioDocument::overlaysChanged, this, schedule);
    connect(m_doc, &model::ScenarioDocument::scenarioChanged, this, schedule);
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

QString ResultsPanel::text() const { return model::resultSummary(*m_doc); }

void ResultsPanel::rebuild()
{
    QString html = QStringLiteral("<table cellspacing='2' style='font-size:%1pt'>").arg(m_presentation ? 16 : 10);
    for (const auto& [name, value] : model::resultRows(*m_doc)) {
        const bool key = model::isKeyRow(name);
        html += QStringLiteral("<tr><td style='padding-right:8px'><b>%1</b></td><td>%2%3%4</td></tr>")
                    .arg(name.toHtmlEscaped(), key ? QStringLiteral("<b>") : QString(), value.toHtmlEscaped(),
                         key ? QStringLiteral("</b>") : QString());
    }
    html += QStringLiteral("</table>");
    if (html != m_label->text())
        m_label->setText(html);
}

} // namespace zermelo::ui
