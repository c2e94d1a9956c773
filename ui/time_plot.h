/// The second plot: the optimal heading β(t) (degrees) and the ground speed (km/h) against time (h).
#pragma once

#include "scenario_document.h"

#include <qcustomplot.h>

#include <optional>

namespace zermelo::ui {

class TimePlot : public QCustomPlot {
    Q_OBJECT

public:
    explicit TimePlot(model::ScenarioDocument* document, QWidget* parent = nullptr);
    void setPresentationMode(bool on);
    /// The animation's current time (h), drawn as a vertical cursor, or none.
    void setCursorTime(std::optional<double> t);
    int headingPoints() const;

protected:
    void changeEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void rebuild();
    /// "No optimal path" (or "Solving…") centred on the plot, broken into lines where it is wider
    /// than the plot, never cut off.
    void updateEmptyText();
    /// The legend where the plot is wide enough for it beside the curves (else the coloured axis
    /// labels name them), and the axis labels' fonts small enough for the plot's height.
    void fitToSize();
    /// Axis labels, legend names and the tool tip in the current language.
    void retranslateUi();

    model::ScenarioDocument* m_doc;
    QCPGraph* m_heading = nullptr;
    QCPGraph* m_speed = nullptr;
    QCPItemStraightLine* m_cursor = nullptr;
    QCPItemText* m_empty = nullptr;
    bool m_presentation = false;
};

} // namespace zermelo::ui
