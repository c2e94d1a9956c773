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

class ResultsPanel : public QWidget {
    Q_OBJECT

public:
    explicit ResultsPanel(model::ScenarioDocument* document, QWidget* parent = nullptr);
    void setPresentationMode(bool on);
    QString text() const;
    /// Applies pending updates now (tests).
    void flush() { rebuild(); }

protected:
    void changeEvent(QEvent* event) override;

private:
    void rebuild();

    model::ScenarioDocument* m_doc;
    QLabel* m_label;
    QTimer m_pending;
    bool m_presentation = false;
};

} // namespace zermelo::ui
