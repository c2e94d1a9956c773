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
    /// Whether each value is shown under its name (a narrow panel) rather than beside it.
    bool stacked() const { return m_stacked; }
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
    void resizeEvent(QResizeEvent* event) override;

private:
    void rebuild();
    void retranslateUi();
    /// The rows into the grid: side by side, or each value under its name where the panel is narrow.
    void placeRows();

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
    bool m_stacked = false;
    int m_placed = -1; ///< rows placed in the grid for the current m_stacked; -1: place them anew
};

} // namespace zermelo::ui
