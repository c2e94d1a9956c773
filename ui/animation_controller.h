/// The animation of the optimal flight: Play (Space) flies the airship along the path in a set
/// number of seconds, Stop hides it, the slider scrubs; the plane view and the heading plot show
/// the time. Its tool bar belongs to the window that shows it.
#pragma once

#include "scenario_document.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <optional>

class QAction;
class QLabel;
class QMainWindow;
class QSlider;
class QToolBar;

namespace zermelo::ui {

class PlaneView;
class TimePlot;

class AnimationController : public QObject {
    Q_OBJECT

public:
    /// Builds the tool bar (a child of `window`, not yet added to it) over the document's solution.
    AnimationController(model::ScenarioDocument* document, PlaneView* plane, TimePlot* timePlot, QMainWindow* window);

    QToolBar* toolBar() const { return m_bar; }
    /// Wall-clock seconds the whole flight takes.
    double seconds() const { return m_seconds; }
    void setSeconds(double seconds) { m_seconds = seconds; }
    /// The time shown (h), none when the airship is hidden.
    std::optional<double> time() const { return m_time; }

    void togglePlay();
    void stop();
    /// Shows the airship at time t (h) of the optimal flight, or hides it (clamped to a solution).
    void setTime(std::optional<double> t);
    /// The tool bar's texts in the current language.
    void retranslateUi();

signals:
    /// A status line for the window (e.g. there is no path to fly).
    void status(const QString& text, bool error);

private:
    void tick();
    void onSolutionChanged();
    void showPlayIcon(bool playing);

    model::ScenarioDocument* m_doc;
    PlaneView* m_plane;
    TimePlot* m_timePlot;
    QToolBar* m_bar;
    QAction* m_play;
    QAction* m_stop;
    QSlider* m_slider;
    QLabel* m_label;
    QTimer m_timer;
    QElapsedTimer m_clock;
    std::optional<double> m_time;
    double m_seconds = 8.0;
    bool m_playing = false; ///< the play action shows the pause icon
};

} // namespace zermelo::ui
