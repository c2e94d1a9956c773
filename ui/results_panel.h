/// The read-outs: minimum time, headings, extremals, baselines and the saving of the optimum.
#pragma once

#include "scenario_document.h"

#include <QString>
#include <QTimer>
#include <QWidget>

#include <utility>
#include <vector>

class QLabel;

namespace zermelo::ui {

/// The rows of the results, (name, value), plain text; shared by the panel and solutionSummary().
std::vector<std::pair<QString, QString>> resultRows(const ScenarioDocument& doc);

/// resultRows() as "name: value" lines.
QString resultSummary(const ScenarioDocument& doc);

class ResultsPanel : public QWidget {
    Q_OBJECT

public:
    explicit ResultsPanel(ScenarioDocument* document, QWidget* parent = nullptr);
    void setPresentationMode(bool on);
    QString text() const;
    /// Applies pending updates now (tests).
    void flush() { rebuild(); }

protected:
    void changeEvent(QEvent* event) override;

private:
    void rebuild();

    ScenarioDocument* m_doc;
    QLabel* m_label;
    QTimer m_pending;
    bool m_presentation = false;
};

} // namespace zermelo::ui
