#include "results_panel.h"

#include "result_text.h"

#include <QEvent>
#include <QAction>
#include <QClipboard>
#include <QGridLayout>
#include <QGuiApplication>
#include <QLabel>
#include <QResizeEvent>
#include <QStringList>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace zermelo::ui {

ResultsPanel::ResultsPanel(model::ScenarioDocument* document, QWidget* parent)
    : QWidget(parent)
    , m_doc(document)
    , m_grid(new QGridLayout())
{
    setObjectName(QStringLiteral("resultsPanel"));
    m_copy = new QAction(this);
    m_copy->setObjectName(QStringLiteral("copyResults"));
    connect(m_copy, &QAction::triggered, this, [this] { QGuiApplication::clipboard()->setText(text()); });
    addAction(m_copy);
    setContextMenuPolicy(Qt::ActionsContextMenu);
    retranslateUi();
    auto* layout = new QVBoxLayout(this);
    m_grid->setHorizontalSpacing(8);
    m_grid->setVerticalSpacing(2);
    m_grid->setColumnStretch(1, 1);
    layout->addLayout(m_grid);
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
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        rebuild();
    }
}

void ResultsPanel::retranslateUi()
{
    m_copy->setText(tr("&Copy the results"));
    m_copy->setToolTip(tr("Copy the results as text to the clipboard"));
}

QString ResultsPanel::text() const { return model::resultSummary(*m_doc); }

QVector<std::pair<QString, QString>> ResultsPanel::shownRows() const
{
    QVector<std::pair<QString, QString>> out;
    for (const Row& r : m_rows)
        out.push_back({r.name->text(), r.value->text()});
    return out;
}

bool ResultsPanel::rowBold(int row) const { return m_rows.value(row).value && m_rows[row].value->font().bold(); }

void ResultsPanel::rebuild()
{
    // Plain labels in a grid, each text set only when it changed: during a drag only the figures
    // that moved are laid out and drawn again (a rich-text table was laid out whole every time).
    const auto rows = model::resultRows(*m_doc);
    while (m_rows.size() < static_cast<qsizetype>(rows.size())) {
        const int r = static_cast<int>(m_rows.size());
        Row row{new QLabel(this), new QLabel(this)};
        row.name->setObjectName(QStringLiteral("resultName_%1").arg(r));
        row.value->setObjectName(QStringLiteral("resultValue_%1").arg(r));
        row.value->setWordWrap(true);
        for (QLabel* l : {row.name, row.value}) {
            // Not selectable: a selectable label lays out a text document on every change. The
            // context menu copies the results instead.
            l->setTextFormat(Qt::PlainText);
            l->setAlignment(Qt::AlignTop | Qt::AlignLeft);
        }
        m_rows.push_back(row);
        m_placed = -1; // the new row takes its place below
    }
    QFont base = font();
    base.setPointSizeF(m_presentation ? 16 : 10);
    QFont bold = base;
    bold.setBold(true);
    for (qsizetype k = 0; k < m_rows.size(); ++k) {
        const Row& row = m_rows[k];
        const bool shown = k < static_cast<qsizetype>(rows.size());
        row.name->setVisible(shown);
        row.value->setVisible(shown);
        if (!shown)
            continue;
        const auto& [name, value] = rows[static_cast<std::size_t>(k)];
        const bool key = model::isKeyRow(name);
        if (row.name->font() != bold)
            row.name->setFont(bold);
        if (row.value->font() != (key ? bold : base))
            row.value->setFont(key ? bold : base);
        if (row.name->text() != name)
            row.name->setText(name);
        if (row.value->text() != value)
            row.value->setText(value);
    }
    placeRows();
}

void ResultsPanel::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    placeRows();
}

void ResultsPanel::placeRows()
{
    // Name beside value while the names take at most 40 % of the width; in a narrow side bar (a
    // projector's) each value goes under its name instead of wrapping a word per line.
    int names = 0;
    for (const Row& r : m_rows)
        if (r.name->isVisibleTo(this))
            names = std::max(names, r.name->sizeHint().width());
    const bool stacked = names > 0.4 * width();
    if (stacked == m_stacked && m_placed == m_rows.size())
        return;
    m_stacked = stacked;
    m_placed = static_cast<int>(m_rows.size());
    for (qsizetype k = 0; k < m_rows.size(); ++k) {
        const Row& row = m_rows[k];
        const int r = static_cast<int>(k);
        m_grid->removeWidget(row.name);
        m_grid->removeWidget(row.value);
        if (stacked) {
            m_grid->addWidget(row.name, 2 * r, 0, 1, 2);
            m_grid->addWidget(row.value, 2 * r + 1, 0, 1, 2);
        } else {
            m_grid->addWidget(row.name, r, 0);
            m_grid->addWidget(row.value, r, 1);
        }
        row.value->setIndent(stacked ? row.name->fontMetrics().averageCharWidth() * 2 : -1);
    }
}

} // namespace zermelo::ui
