/// Winds read from files for the window and the command line: loaded once and kept while the
/// file is unchanged (core/include/zermelo/fields/wind_file.hpp reads them).
#pragma once

#include <zermelo/fields/gridded_field.hpp>

#include <QString>

#include <memory>

namespace zermelo::model {

/// The wind of the file at `path` (a file, or a resource ":/…" of the bundled library). A file
/// read before and unchanged since (same size and modification time) is not read again; a file
/// that changed is read afresh, and *changed (when given) says so. Throws DiagnosticError naming
/// the file: missing, unreadable, or refused by its reader. Thread-safe.
std::shared_ptr<const GriddedWindField> loadWindField(const QString& path, bool* changed = nullptr);

/// Forgets every wind read (the tests).
void clearWindFieldCache();

} // namespace zermelo::model
