/// The main window: plane view under a message bar, the controls, results and heading plot in
/// docks, the animation (AnimationController), the scenario files (ScenarioFileController), the
/// menus and the exports. It wires its parts; they do the work.
#pragma once

#include "scenario_document.h"

#include <QHash>
#include <QImage>
#include <QMainWindow>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <optional>
#include <utility>
#include <vector>

class QDockWidget;
class QFrame;
class QLabel;
class QMenu;
class QScrollArea;

namespace zermelo::ui {

class AnimationController;
class ControlPanel;
class PlaneView;
class ResultsPanel;
class ScenarioFileController;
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
    /// File → Open wind…'s work once a file is chosen: the scenario's wind becomes the file's as
    /// one undo step (ScenarioDocument::openWindFile), the status saying what was moved into the
    /// data. A file that cannot be read changes nothing and shows the reader's message in the
    /// message bar; returns false then.
    bool openWindFile(const QString& path);
    /// Saves the scenario (with the visible view box) and makes it the current file.
    bool saveScenarioFile(const QString& path);
    /// The file the scenario was opened from or saved to; empty for a new or bundled scenario.
    const QString& currentFile() const;
    /// The recent scenario files, most recent first, without the ones that no longer exist.
    QStringList recentFiles();
    /// The text of the message bar above the plane view, empty when it is hidden.
    QString messageText() const;
    /// settle(): the view box the document's now, every background job waited for (a render
    /// then shows everything). False on timeout.
    bool waitUntilIdle(int timeoutMs);
    /// layOutAt(): the plane view laid out at `size` now, for rendering without showing the window.
    void setRenderSize(const QSize& size);

    PlaneView* planeView() const { return m_plane; }
    TimePlot* timePlot() const { return m_timePlot; }
    ControlPanel* controlPanel() const { return m_controls; }
    ResultsPanel* resultsPanel() const { return m_results; }
    AnimationController* animation() const { return m_animation; }
    void setPresentationMode(bool on);
    /// Below this width (px) the panels are tabs of one side bar about 27 % of the width wide, so
    /// that the plane keeps more than 70 % (a projector's 1024 × 768); from it on, the scenario on
    /// the left and the results over the heading plot on the right.
    static constexpr int kCompactBelowWidth = 1400;
    bool compactLayout() const { return m_compact.value_or(false); }
    /// F9: hides the side panels (the plane takes the window) or shows them again.
    void togglePanels();
    /// Writes the scenario and the layout to the settings (also done on close).
    void saveSession();

protected:
    void closeEvent(QCloseEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;
    /// QEvent::LanguageChange: menus and the controls are rebuilt, the other texts retranslated.
    void changeEvent(QEvent* event) override;
    /// A .json file dropped onto the window is opened.
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    // The constructor's parts.
    void buildCentral();
    void buildDocks();
    void buildStatusBar();
    void restoreSession();
    /// The docks as the width asks (see kCompactBelowWidth): rearranged when the mode changes or
    /// when `force`d; in the narrow layout the side bar's width follows the window's.
    void applyLayout(bool force);
    QList<QDockWidget*> panelDocks() const;
    void fitScenarioWidth();

    void buildMenus();
    void buildFileMenu();
    void buildEditMenu();
    void buildViewMenu();
    /// View → Language: System default, English, Čeština (applied at once and remembered).
    void buildLanguageMenu(QMenu* view);
    void buildExperimentsMenu();
    void buildHelpMenu();
    /// Dock titles, the animation's texts and the window title.
    void retranslateUi();
    void updateTitle();
    void openWindFileInteractive();
    void exportViewInteractive();
    void exportPathCsvInteractive();
    void exportFamiliesCsvInteractive();
    void copyView();
    QString askSavePath(const QString& title, const QString& filter, const QString& suggested);
    void showStatus(const QString& text, bool error);
    void showMessage(const QString& text);

    model::ScenarioDocument* m_doc;
    PlaneView* m_plane = nullptr;
    TimePlot* m_timePlot = nullptr;
    ControlPanel* m_controls = nullptr;
    QScrollArea* m_controlsScroll = nullptr;
    ResultsPanel* m_results = nullptr;
    AnimationController* m_animation = nullptr;
    ScenarioFileController* m_files = nullptr;
    QLabel* m_cursorLabel = nullptr;
    QLabel* m_busyLabel = nullptr;
    QFrame* m_messageBar = nullptr;
    QLabel* m_messageLabel = nullptr;
    QAction* m_presentationAction = nullptr;
    std::optional<bool> m_compact; ///< the layout applied: narrow (one side bar) or wide
    QTimer m_layoutTimer;          ///< applies the layout after a resize
    /// The experiments' ids and titles in the language of the menus.
    std::vector<std::pair<QString, QString>> m_experimentTitles;
    /// A title in an earlier language → the same title in the current one (the window title).
    QHash<QString, QString> m_shownTitles;
};

} // namespace zermelo::ui
