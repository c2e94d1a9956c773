/// The window's scenario files: open (a path, the dialog, a recent file, a bundled one, a file
/// dropped onto the window), save and save as, the recent files menu, and the current file. A
/// refused file leaves the open scenario exactly as it was and is reported, never in a modal box.
#pragma once

#include "scenario_document.h"

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>

class QMenu;
class QMimeData;
class QWidget;

namespace zermelo::ui {

class ScenarioFileController : public QObject {
    Q_OBJECT

public:
    /// `visibleBox` gives the view box a saved file keeps; dialogs open over `dialogParent`.
    ScenarioFileController(model::ScenarioDocument* document, std::function<Box()> visibleBox, QWidget* dialogParent);

    /// Opens a scenario file (a path or ":/scenarios/NAME.json") as one undo step; false (with
    /// refused() emitted) when it does not validate.
    bool open(const QString& path);
    /// Saves the scenario with the visible view box (atomically: the old file or the whole new
    /// one) and makes it the current file. The current file changed on disk by someone else since
    /// it was opened or saved is not overwritten unless `overwriteChanged` (Save as…): refused()
    /// says so and the scenario stays open as it is; one deleted meanwhile is written anew.
    bool save(const QString& path, bool overwriteChanged = false);
    void openInteractive();
    void saveInteractive(); ///< to the current file, or as a new one
    void saveAsInteractive();

    /// The file the scenario was opened from or saved to; empty for a new or bundled scenario.
    const QString& currentFile() const { return m_currentFile; }
    void setCurrentFile(const QString& path);
    /// The recent scenario files, most recent first, without the ones that no longer exist.
    QStringList recentFiles();
    /// The menu this controller keeps listing the recent files (rebuilt when they change).
    void setRecentMenu(QMenu* menu);
    void rebuildRecentMenu();

    /// The single local .json file of a drag, or an empty string.
    static QString droppedScenario(const QMimeData* mime);

signals:
    void currentFileChanged();
    /// A file was refused (it did not read or validate): the message names the file and the key.
    void refused(const QString& message);
    /// A file was opened or saved (any earlier refusal is answered).
    void succeeded(const QString& status);

private:
    void remember(const QString& path);

    model::ScenarioDocument* m_doc;
    std::function<Box()> m_visibleBox;
    QWidget* m_dialogParent;
    QMenu* m_recentMenu = nullptr;
    QString m_currentFile;
    /// The current file's modification time and size when it was opened or saved.
    QDateTime m_fileTime;
    qint64 m_fileSize = -1;
};

} // namespace zermelo::ui
