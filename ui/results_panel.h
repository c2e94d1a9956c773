/// The read-outs: minimum time, headings, extremals, baselines and the saving of the optimum.
#pragma once

#include "scenario_document.h"

#include <QString>
#include <QVector>
#include <QTimer>
#include <QWidget>

#include <utility>
#include <vector>

class QAction;
class QGridLayout;
class QAction;
class QGridLayout;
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
    /// The (name, value) rows as shown, and whether a row's value is in bold (T and the status).
    QVector<std::pair<QString, QString>> shownRows() const;
    bool rowBold(int row) const;

protected:
    void changeEvent(QEvent* event) override;

private:
    void rebuild();
    void retranslateUi();

    struct Row {
        QLabel* name = nullptr;
        QLabel* value = nullptr;
    };
    model::ScenarioDocument* m_doc;
    QGridLayout* m_grid;
    QVector<Row> m_rows;
    QAction* m_copy = nullptr;
    QTimer m_pending;
    bool m_presentation = false;
};

} // namespace zermelo::ui
