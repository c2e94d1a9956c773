#include "settings.h"

#include <QJsonDocument>
#include <QSettings>

namespace zermelo::model {

namespace {

namespace Key {
constexpr auto scenario = "session/scenario";
constexpr auto geometry = "window/geometry";
constexpr auto state = "window/state";
constexpr auto presentation = "view/presentationMode";
constexpr auto exportDir = "export/directory";
constexpr auto exportSize = "export/size";
constexpr auto animationSeconds = "animation/seconds";
constexpr auto language = "ui/language";
constexpr auto recentFiles = "files/recent";
constexpr auto scenarioDir = "files/directory";
} // namespace Key

QString& storageFile()
{
    static QString path;
    return path;
}

} // namespace

Settings::Settings()
    : m_settings(storageFile().isEmpty() ? std::make_unique<QSettings>()
                                         : std::make_unique<QSettings>(storageFile(), QSettings::IniFormat))
{
}

Settings::~Settings() = default;

void Settings::useStorageFile(const QString& iniPath) { storageFile() = iniPath; }

std::optional<ScenarioState> Settings::lastScenario() const
{
    const QByteArray json = m_settings->value(Key::scenario).toByteArray();
    if (json.isEmpty())
        return std::nullopt;
    const QJsonDocument doc = QJsonDocument::fromJson(json);
    if (!doc.isObject())
        return std::nullopt;
    return ScenarioState::fromJson(doc.object(), nullptr);
}

void Settings::setLastScenario(const ScenarioState& state)
{
    m_settings->setValue(Key::scenario, QJsonDocument(state.toJson()).toJson(QJsonDocument::Compact));
}

QByteArray Settings::windowGeometry() const { return m_settings->value(Key::geometry).toByteArray(); }
void Settings::setWindowGeometry(const QByteArray& geometry) { m_settings->setValue(Key::geometry, geometry); }
QByteArray Settings::windowState() const { return m_settings->value(Key::state).toByteArray(); }
void Settings::setWindowState(const QByteArray& state) { m_settings->setValue(Key::state, state); }

bool Settings::presentationMode() const { return m_settings->value(Key::presentation, false).toBool(); }
void Settings::setPresentationMode(bool on) { m_settings->setValue(Key::presentation, on); }

QString Settings::exportDirectory() const { return m_settings->value(Key::exportDir).toString(); }
void Settings::setExportDirectory(const QString& dir) { m_settings->setValue(Key::exportDir, dir); }

QSize Settings::exportSize() const
{
    const QSize s = m_settings->value(Key::exportSize, QSize(1600, 1000)).toSize();
    return s.isValid() && s.width() >= 16 && s.height() >= 16 ? s : QSize(1600, 1000);
}
void Settings::setExportSize(const QSize& size) { m_settings->setValue(Key::exportSize, size); }

double Settings::animationSeconds() const
{
    const double s = m_settings->value(Key::animationSeconds, 8.0).toDouble();
    return s >= 1.0 && s <= 120.0 ? s : 8.0;
}
void Settings::setAnimationSeconds(double seconds) { m_settings->setValue(Key::animationSeconds, seconds); }

QStringList Settings::recentFiles() const
{
    QStringList paths = m_settings->value(Key::recentFiles).toStringList();
    paths.removeAll(QString());
    paths.removeDuplicates();
    return paths.mid(0, kMaxRecentFiles);
}
void Settings::setRecentFiles(const QStringList& paths) { m_settings->setValue(Key::recentFiles, paths.mid(0, kMaxRecentFiles)); }
void Settings::addRecentFile(const QString& path)
{
    QStringList paths = recentFiles();
    paths.removeAll(path);
    paths.prepend(path);
    setRecentFiles(paths);
}

QString Settings::scenarioDirectory() const { return m_settings->value(Key::scenarioDir).toString(); }
void Settings::setScenarioDirectory(const QString& dir) { m_settings->setValue(Key::scenarioDir, dir); }

Language Settings::language() const
{
    return languageFromCode(m_settings->value(Key::language, QStringLiteral("system")).toString());
}
void Settings::setLanguage(Language language) { m_settings->setValue(Key::language, languageCode(language)); }

void Settings::clear() { m_settings->clear(); }
void Settings::sync() { m_settings->sync(); }

} // namespace zermelo::model
