/// The main window: plane view, controls, results, heading plot, animation, menus and exports.
#pragma once

#include "scenario_document.h"

#include <QElapsedTimer>
#include <QImage>
#include <QMainWindow>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <optional>

class QAction;
class QFrame;
class QLabel;
class QMenu;
class QScrollArea;
class QSlider;
class QToolBar;

namespace zermelo::ui {

class ControlPanel;
class PlaneView;
class ResultsPanel;
class TimePlot;

class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    /// Restores the last session (scenario, layout, presentation mode) or the default scenario.
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    model::ScenarioDocument* document() const { return m_doc; }
    /// The plane view as shown, rendered at that size (the window's drawing code).
    QImage renderView(const QSize& size);
    /// .png, .pdf or .svg by the extension; false with a message in *error.
    bool exportView(const QString& path, const QSize& size, QString* error);
    /// Plain text: field, V, A, B, status, T (h and min), β_A and β_B (degrees), extremals, baselines.
    QString solutionSummary() const;
    /// The default scenario, ignoring anything restored from the settings.
    void resetToDefaultScenario();

    /// Opens a scenario file (a path or ":/scenarios/NAME.json") as one undo step. A file that does
    /// not validate leaves the open scenario exactly as it was and shows the message (file, key,
    /// what is wrong) in the window's message bar; returns false then.
    bool openScenarioFile(const QString& path);
    /// Saves the scenario (with the visible view box) and makes it the current file.
    bool saveScenarioFile(const QString& path);
    /// The file the scenario was opened from or saved to; empty for a new or bundled scenario.
    const QString& currentFile() const { return m_currentFile; }
    /// The recent scenario files, most recent first, without the ones that no longer exist.
    QStringList recentFiles();
    /// The text of the message bar above the plane view, empty when it is hidden.
    QString messageText() const;
    /// Makes the view box the document's now (not after the debounce) and waits until no
    /// background job is left, so a render shows everything; again while what arrives changes the
    /// plane's layout (a colour scale joining it), so the overlays are computed for the box shown.
    /// False on timeout.
    bool waitUntilIdle(int timeoutMs);
    /// For rendering without showing the window: lays the plane view out at `size` now (an unshown
    /// widget would only do so when shown), so that the view box, and what the background jobs
    /// compute for it, is the one an export at that size shows.
    void setRenderSize(const QSize& size);

    PlaneView* planeView() const { return m_plane; }
    TimePlot* timePlot() const { return m_timePlot; }
    ControlPanel* controlPanel() const { return m_controls; }
    ResultsPanel* resultsPanel() const { return m_results; }
    void setPresentationMode(bool on);
    /// Writes the scenario and the layout to the settings (also done on close).
    void saveSession();

protected:
    void closeEvent(QCloseEvent* event) override;
    /// QEvent::LanguageChange: menus and the controls are rebuilt, the other texts retranslated.
    void changeEvent(QEvent* event) override;
    /// A .json file dropped onto the window is opened.
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void buildMenus();
    /// View → Language: System default, English, Čeština (applied at once and remembered).
    void buildLanguageMenu(QMenu* view);
    /// Dock and tool bar titles, the animation controls and the window title.
    void retranslateUi();
    void buildAnimationBar();
    void updateTitle();
    void onSolutionChanged();
    void setAnimationTime(std::optional<double> t);
    void togglePlay();
    void tick();
    void exportViewInteractive();
    void exportPathCsvInteractive();
    void exportFamiliesCsvInteractive();
    void copyView();
    QString askSavePath(const QString& title, const QString& filter, const QString& suggested);
    void showStatus(const QString& text, bool error);
    void showMessage(const QString& text);
    void openInteractive();
    void saveInteractive();
    void saveAsInteractive();
    void rebuildRecentMenu();
    void setCurrentFile(const QString& path);

    model::ScenarioDocument* m_doc;
    PlaneView* m_plane;
    TimePlot* m_timePlot;
    ControlPanel* m_controls;
    QScrollArea* m_controlsScroll;
    ResultsPanel* m_results;
    QLabel* m_cursorLabel;
    QLabel* m_busyLabel;
    QFrame* m_messageBar;
    QLabel* m_messageLabel;
    QMenu* m_recentMenu = nullptr;
    QString m_currentFile;

    QAction* m_playAction = nullptr;
    QAction* m_stopAction = nullptr;
    QToolBar* m_animationBar = nullptr;
    QAction* m_presentationAction = nullptr;
    QSlider* m_animSlider = nullptr;
    QLabel* m_animLabel = nullptr;
    QTimer m_animTimer;
    QElapsedTimer m_animClock;
    std::optional<double> m_animTime;
    double m_animSeconds = 8.0;
};

} // namespace zermelo::ui
