/// The typed facade over QSettings: every key of the application in one place.
#pragma once

#include "language.h"
#include "scenario_state.h"

#include <QByteArray>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QVariant>

#include <memory>
#include <optional>

class QSettings;

namespace zermelo::model {

class Settings {
public:
    /// The application's settings (QSettings with the organisation and application names), or the
    /// INI file given to useStorageFile().
    Settings();
    ~Settings();
    Settings(const Settings&) = delete;
    Settings& operator=(const Settings&) = delete;

    /// Redirects every Settings object created afterwards to an INI file (tests, portable use);
    /// an empty path restores the default store.
    static void useStorageFile(const QString& iniPath);

    std::optional<ScenarioState> lastScenario() const;
    void setLastScenario(const ScenarioState& state);

    QByteArray windowGeometry() const;
    void setWindowGeometry(const QByteArray& geometry);
    QByteArray windowState() const;
    void setWindowState(const QByteArray& state);

    bool presentationMode() const;
    void setPresentationMode(bool on);

    QString exportDirectory() const;
    void setExportDirectory(const QString& dir);
    QSize exportSize() const;
    void setExportSize(const QSize& size);

    /// Scenario files opened or saved, most recent first (at most kMaxRecentFiles).
    QStringList recentFiles() const;
    void setRecentFiles(const QStringList& paths);
    /// Moves (or adds) path to the front of recentFiles(), dropping the oldest beyond the limit.
    void addRecentFile(const QString& path);
    static constexpr int kMaxRecentFiles = 8;
    /// The folder of the last scenario file opened or saved.
    QString scenarioDirectory() const;
    void setScenarioDirectory(const QString& dir);

    /// Seconds of wall-clock time the animation takes to fly the whole optimal path.
    double animationSeconds() const;
    void setAnimationSeconds(double seconds);

    /// The language chosen in the menu; System (follow the locale) until one is chosen.
    Language language() const;
    void setLanguage(Language language);

    /// What is wrong with the store, for a message: it cannot be read (the defaults are used), is
    /// corrupt, or cannot be written (a read-only home: changes last until the program ends);
    /// empty when it is fine. A store that cannot be read or is corrupt is never written, so the
    /// user's file stays as it was.
    QString problem() const;
    /// The store's file (an INI file, or the platform's).
    QString fileName() const;

    void clear();
    /// Writes the changes; false (with problem() saying why) when they could not be saved.
    bool sync();

private:
    void set(const char* key, const QVariant& value);

    std::unique_ptr<QSettings> m_settings;
    bool m_readOnly = false; ///< unreadable or corrupt at construction: never written
};

} // namespace zermelo::model
