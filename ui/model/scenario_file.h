/// Scenario files: a ScenarioState as a versioned JSON document on disk or in the bundled library
/// (resources/scenarios/*.json, compiled in under :/scenarios).
#pragma once

#include "scenario_state.h"

#include <QCoreApplication>
#include <QString>

#include <optional>
#include <vector>

namespace zermelo::model {

/// The outcome of reading a scenario file: the state, or a message naming the file, the key and
/// what is wrong ("vortex.json: key \"parameters.r0\": … must lie in [0.01, 1e+06], got -1").
struct ScenarioFileResult {
    std::optional<ScenarioState> state;
    QString error; ///< empty on success
    explicit operator bool() const { return state.has_value(); }
};

/// Reads and validates a scenario file (ScenarioState::fromJson). Malformed JSON is reported with
/// the offset, line and column of the parse error.
ScenarioFileResult readScenarioFile(const QString& path);

/// The same for a file's bytes already read; `name` is the file as messages show it, `baseDir` the
/// folder a relative "wind_file" is taken from.
ScenarioFileResult parseScenarioBytes(const QByteArray& bytes, const QString& name, const QString& baseDir = QString());

/// Writes the state as indented JSON; false with a message in *error.
bool writeScenarioFile(const ScenarioState& state, const QString& path, QString* error);

/// One file of the bundled library.
struct LibraryEntry {
    QString name;        ///< the file name without .json, e.g. "seed-h1-x-axis"
    QString path;        ///< ":/scenarios/seed-h1-x-axis.json"
    /// The title and the one-line description in the current language: the experiment's of the
    /// same name (experiments()), else the file's "title" and "description" as written.
    QString title;
    QString description;
};

/// The bundled scenarios, sorted by name (library order: the seed's experiments first).
std::vector<LibraryEntry> libraryScenarios();

/// The bundled file at `path` (":/scenarios/NAME.json") as libraryScenarios() lists it, or none
/// for a path outside the library.
std::optional<LibraryEntry> libraryEntry(const QString& path);

/// A path to an existing file as given, else the bundled scenario of that name
/// (":/scenarios/NAME.json"), else std::nullopt.
std::optional<QString> resolveScenario(const QString& pathOrName);

/// The file name a message shows: "seed-h1-x-axis.json" for a bundled file, the native path otherwise.
QString displayName(const QString& path);

} // namespace zermelo::model
