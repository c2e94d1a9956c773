#include "wind_files.h"

#include <zermelo/fields/wind_file.hpp>

#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QMutex>
#include <QTemporaryFile>

#include <map>
#include <sstream>

namespace zermelo::model {

namespace {

struct Entry {
    qint64 size = -1;
    QDateTime modified;
    std::shared_ptr<const GriddedWindField> field;
};

QMutex g_mutex;
std::map<QString, Entry> g_cache;

/// A resource's bytes through the core's readers: CSV from memory, the binary formats (whose
/// libraries read files) through a temporary copy.
std::shared_ptr<const GriddedWindField> loadResource(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw DiagnosticError(Diagnostic(DiagnosticCode::WindFileUnreadable, {path.toStdString()}));
    const QByteArray bytes = file.readAll();
    const std::string_view head(bytes.constData(), static_cast<std::size_t>(std::min<qsizetype>(bytes.size(), 4096)));
    if (detectWindFileFormat(head) == WindFileFormat::Csv) {
        std::istringstream in(bytes.toStdString());
        return std::make_shared<const GriddedWindField>(readWindCsv(in, path.toStdString()));
    }
    QTemporaryFile copy;
    if (!copy.open() || copy.write(bytes) != bytes.size() || !copy.flush())
        throw DiagnosticError(Diagnostic(DiagnosticCode::WindFileUnreadable, {path.toStdString()}));
    WindGrid grid = readWindFile(copy.fileName().toStdString());
    grid.source = path.toStdString();
    return std::make_shared<const GriddedWindField>(std::move(grid));
}

} // namespace

std::shared_ptr<const GriddedWindField> loadWindField(const QString& path, bool* changed)
{
    if (changed)
        *changed = false;
    const QFileInfo info(path);
    const bool resource = path.startsWith(QLatin1String(":/"));
    if (!resource && !info.isFile())
        throw DiagnosticError(Diagnostic(DiagnosticCode::WindFileUnreadable, {path.toStdString()}));
    const QString key = resource ? path : info.absoluteFilePath();
    const qint64 size = info.size();
    const QDateTime modified = resource ? QDateTime() : info.lastModified();
    QMutexLocker lock(&g_mutex);
    const auto it = g_cache.find(key);
    if (it != g_cache.end() && it->second.size == size && it->second.modified == modified)
        return it->second.field;
    if (changed && it != g_cache.end())
        *changed = true;
    lock.unlock(); // reading takes long: other winds may be looked up meanwhile
    std::shared_ptr<const GriddedWindField> field = resource ? loadResource(path) : loadWindFile(key.toStdString());
    lock.relock();
    g_cache[key] = Entry{size, modified, field};
    return field;
}

void clearWindFieldCache()
{
    QMutexLocker lock(&g_mutex);
    g_cache.clear();
}

} // namespace zermelo::model
