#include "scenario_file.h"

#include "experiments.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSaveFile>

#include <algorithm>

namespace zermelo::model {

namespace {

/// The translation context of the file messages.
struct ScenarioFileText {
    Q_DECLARE_TR_FUNCTIONS(zermelo::model::ScenarioFile)
};

const QString kLibraryPrefix = QStringLiteral(":/scenarios/");

/// The 1-based line and column of a byte offset in UTF-8 text.
std::pair<int, int> lineColumn(const QByteArray& bytes, qsizetype offset)
{
    int line = 1, column = 1;
    for (qsizetype i = 0; i < std::min(offset, bytes.size()); ++i) {
        if (bytes[i] == '\n') {
            ++line;
            column = 1;
        } else if ((static_cast<unsigned char>(bytes[i]) & 0xC0) != 0x80) {
            ++column;
        }
    }
    return {line, column};
}

} // namespace

QString displayName(const QString& path)
{
    return path.startsWith(kLibraryPrefix) ? QFileInfo(path).fileName() : QDir::toNativeSeparators(path);
}

ScenarioFileResult readScenarioFile(const QString& path)
{
    ScenarioFileResult r;
    const QString name = displayName(path);
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        r.error = ScenarioFileText::tr("%1: cannot read the file: %2").arg(name, file.errorString());
        return r;
    }
    // A scenario is a few kilobytes; anything far larger is not one (and is not read into memory).
    constexpr qint64 kMaxBytes = 16 << 20;
    if (file.size() > kMaxBytes) {
        r.error = ScenarioFileText::tr("%1: the file is too large to be a scenario (%2 bytes)").arg(name).arg(file.size());
        return r;
    }
    return parseScenarioBytes(file.readAll(), name, QFileInfo(path).absolutePath());
}

ScenarioFileResult parseScenarioBytes(const QByteArray& bytes, const QString& name, const QString& baseDir)
{
    ScenarioFileResult r;
    QJsonParseError parseError{};
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        const auto [line, column] = lineColumn(bytes, parseError.offset);
        r.error = ScenarioFileText::tr("%1: not valid JSON at offset %2 (line %3, column %4): %5")
                      .arg(name)
                      .arg(parseError.offset)
                      .arg(line)
                      .arg(column)
                      .arg(parseError.errorString());
        return r;
    }
    if (!doc.isObject()) {
        r.error = ScenarioFileText::tr("%1: expected a JSON object {\"version\": 1, \"field\": …}, got %2")
                      .arg(name, doc.isArray() ? ScenarioFileText::tr("a list") : ScenarioFileText::tr("a single value"));
        return r;
    }
    QString error;
    r.state = ScenarioState::fromJson(doc.object(), &error, baseDir);
    if (!r.state)
        r.error = ScenarioFileText::tr("%1: %2").arg(name, error);
    return r;
}

bool writeScenarioFile(const ScenarioState& state, const QString& path, QString* error)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error)
            *error = ScenarioFileText::tr("%1: cannot write the file: %2").arg(displayName(path), file.errorString());
        return false;
    }
    // A short write (a full disk) is an error, never a committed half file.
    const QByteArray bytes = QJsonDocument(state.toJson(QFileInfo(path).absolutePath())).toJson(QJsonDocument::Indented);
    if (file.write(bytes) != bytes.size() || !file.commit()) {
        file.cancelWriting();
        if (error)
            *error = ScenarioFileText::tr("%1: cannot write the file: %2").arg(displayName(path), file.errorString());
        return false;
    }
    return true;
}

namespace {

/// The library's file `info` with its words in the current language (LibraryEntry).
LibraryEntry readEntry(const QFileInfo& info, const std::vector<Experiment>& known)
{
    LibraryEntry e;
    e.name = info.completeBaseName();
    e.path = kLibraryPrefix + info.fileName();
    const auto experiment = std::find_if(known.begin(), known.end(), [&e](const Experiment& x) { return x.name == e.name; });
    if (experiment != known.end()) {
        e.title = experiment->state.title;
        e.description = experiment->description;
        return e;
    }
    QFile file(e.path);
    if (file.open(QIODevice::ReadOnly)) {
        const QJsonObject o = QJsonDocument::fromJson(file.readAll()).object();
        e.title = o.value(QStringLiteral("title")).toString();
        e.description = o.value(QStringLiteral("description")).toString();
    }
    if (e.title.isEmpty())
        e.title = e.name;
    return e;
}

} // namespace

std::optional<LibraryEntry> libraryEntry(const QString& path)
{
    const QFileInfo info(path);
    if (!path.startsWith(kLibraryPrefix) || !info.isFile())
        return std::nullopt;
    return readEntry(info, experiments());
}

std::vector<LibraryEntry> libraryScenarios()
{
    std::vector<LibraryEntry> out;
    const std::vector<Experiment> all = experiments();
    const QDir dir(kLibraryPrefix);
    for (const QFileInfo& info : dir.entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
        out.push_back(readEntry(info, all));
    // The experiments' order (the seed's first), then anything else by name.
    const auto rank = [&all](const LibraryEntry& e) {
        const auto it = std::find_if(all.begin(), all.end(), [&](const Experiment& x) { return x.name == e.name; });
        return static_cast<std::size_t>(it - all.begin());
    };
    std::stable_sort(out.begin(), out.end(), [&](const LibraryEntry& a, const LibraryEntry& b) { return rank(a) < rank(b); });
    return out;
}

std::optional<QString> resolveScenario(const QString& pathOrName)
{
    if (pathOrName.isEmpty())
        return std::nullopt;
    if (QFileInfo(pathOrName).isFile())
        return pathOrName;
    static const QRegularExpression plainName(QStringLiteral("^[A-Za-z0-9._-]+$"));
    QString name = pathOrName;
    if (name.endsWith(QLatin1String(".json")))
        name.chop(5);
    if (plainName.match(name).hasMatch() && QFileInfo(kLibraryPrefix + name + QStringLiteral(".json")).isFile())
        return kLibraryPrefix + name + QStringLiteral(".json");
    return std::nullopt;
}

} // namespace zermelo::model
