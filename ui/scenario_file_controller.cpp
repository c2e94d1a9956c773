#include "scenario_file_controller.h"

#include "scenario_file.h"
#include "settings.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMimeData>
#include <QUndoStack>
#include <QUrl>

namespace zermelo::ui {

ScenarioFileController::ScenarioFileController(model::ScenarioDocument* document, std::function<Box()> visibleBox,
                                               QWidget* dialogParent)
    : QObject(dialogParent)
    , m_doc(document)
    , m_visibleBox(std::move(visibleBox))
    , m_dialogParent(dialogParent)
{
}

bool ScenarioFileController::open(const QString& path)
{
    const model::ScenarioFileResult r = model::readScenarioFile(path);
    if (!r) {
        emit refused(r.error);
        return false;
    }
    const bool bundled = path.startsWith(QLatin1String(":/"));
    m_doc->loadState(*r.state, tr("Open %1").arg(QFileInfo(path).fileName()));
    m_doc->undoStack()->setClean();
    setCurrentFile(bundled ? QString() : path);
    if (!bundled)
        remember(path);
    // A bundled file says what it is in the current language (its file has the English words).
    const std::optional<model::LibraryEntry> entry = bundled ? model::libraryEntry(path) : std::nullopt;
    const QString description = entry ? entry->description : r.state->description;
    emit succeeded(description.isEmpty() ? tr("Opened %1").arg(model::displayName(path))
                                         : tr("Opened %1: %2").arg(model::displayName(path), description));
    return true;
}

bool ScenarioFileController::save(const QString& path, bool overwriteChanged)
{
    const QFileInfo before(path);
    const bool current = !m_currentFile.isEmpty() && QFileInfo(m_currentFile) == before;
    const bool deleted = current && !before.exists();
    if (current && !overwriteChanged && before.exists() && (before.lastModified() != m_fileTime || before.size() != m_fileSize)) {
        emit refused(tr("%1 was changed on disk since it was opened or saved, so it was not overwritten: save under "
                        "another name (Save as…) or open it again.")
                         .arg(model::displayName(path)));
        return false;
    }
    model::ScenarioState st = m_doc->state();
    st.view = m_visibleBox();
    QString error;
    if (!model::writeScenarioFile(st, path, &error)) {
        emit refused(error);
        return false;
    }
    m_doc->undoStack()->setClean();
    setCurrentFile(path);
    remember(path);
    emit succeeded(deleted ? tr("Saved %1 (it had been deleted from the disk and was written anew)").arg(model::displayName(path))
                           : tr("Saved %1").arg(model::displayName(path)));
    return true;
}

void ScenarioFileController::remember(const QString& path)
{
    model::Settings settings;
    settings.addRecentFile(QFileInfo(path).absoluteFilePath());
    settings.setScenarioDirectory(QFileInfo(path).absolutePath());
    rebuildRecentMenu();
}

void ScenarioFileController::setCurrentFile(const QString& path)
{
    m_currentFile = path;
    const QFileInfo info(path);
    m_fileTime = path.isEmpty() ? QDateTime() : info.lastModified();
    m_fileSize = path.isEmpty() ? -1 : info.size();
    emit currentFileChanged();
}

void ScenarioFileController::setRecentMenu(QMenu* menu)
{
    m_recentMenu = menu;
    connect(m_recentMenu, &QMenu::aboutToShow, this, &ScenarioFileController::rebuildRecentMenu);
    rebuildRecentMenu();
}

QStringList ScenarioFileController::recentFiles()
{
    model::Settings settings;
    const QStringList all = settings.recentFiles();
    QStringList existing;
    for (const QString& p : all)
        if (QFileInfo(p).isFile())
            existing << p;
    if (existing != all)
        settings.setRecentFiles(existing);
    return existing;
}

void ScenarioFileController::rebuildRecentMenu()
{
    if (!m_recentMenu)
        return;
    // Not clear(): this may run inside one of these actions' triggered().
    for (QAction* a : m_recentMenu->actions()) {
        m_recentMenu->removeAction(a);
        a->setObjectName(QString());
        a->deleteLater();
    }
    const QStringList paths = recentFiles();
    for (int i = 0; i < paths.size(); ++i) {
        const QString label = tr("&%1 %2").arg(i + 1).arg(QFileInfo(paths[i]).fileName());
        QAction* a = m_recentMenu->addAction(label, this, [this, path = paths[i]] { open(path); });
        a->setObjectName(QStringLiteral("recentFile_%1").arg(i));
        a->setToolTip(QDir::toNativeSeparators(paths[i]));
        a->setStatusTip(QDir::toNativeSeparators(paths[i]));
    }
    if (paths.isEmpty())
        m_recentMenu->addAction(tr("No recent files"))->setEnabled(false);
    m_recentMenu->addSeparator();
    QAction* clear = m_recentMenu->addAction(tr("&Clear the list"), this, [this] {
        model::Settings().setRecentFiles({});
        rebuildRecentMenu();
    });
    clear->setEnabled(!paths.isEmpty());
}

void ScenarioFileController::openInteractive()
{
    model::Settings settings;
    QString dir = settings.scenarioDirectory();
    if (dir.isEmpty() || !QDir(dir).exists())
        dir = QDir::homePath();
    const QString path
        = QFileDialog::getOpenFileName(m_dialogParent, tr("Open scenario"), dir, tr("Zermelo scenario (*.json);;All files (*)"));
    if (!path.isEmpty())
        open(path);
}

void ScenarioFileController::saveInteractive()
{
    if (m_currentFile.isEmpty())
        saveAsInteractive();
    else
        save(m_currentFile);
}

void ScenarioFileController::saveAsInteractive()
{
    model::Settings settings;
    QString dir = settings.scenarioDirectory();
    if (dir.isEmpty() || !QDir(dir).exists())
        dir = QDir::homePath();
    const QString suggested = m_currentFile.isEmpty() ? QStringLiteral("scenario.zermelo.json") : QFileInfo(m_currentFile).fileName();
    QString path = QFileDialog::getSaveFileName(m_dialogParent, tr("Save scenario"), QDir(dir).filePath(suggested),
                                                tr("Zermelo scenario (*.json)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".zermelo.json"); // the desktop knows the type by this suffix
    save(path, true); // the dialog asked before replacing a file
}

QString ScenarioFileController::droppedScenario(const QMimeData* mime)
{
    if (!mime || !mime->hasUrls() || mime->urls().size() != 1)
        return QString();
    const QUrl url = mime->urls().front();
    if (!url.isLocalFile() || QFileInfo(url.toLocalFile()).suffix().compare(QLatin1String("json"), Qt::CaseInsensitive) != 0)
        return QString();
    return url.toLocalFile();
}

} // namespace zermelo::ui
