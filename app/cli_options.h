// The command line parsed into one request: the scenario (a file or the defaults, the flags on
// top), what to do with it and where to write, validated once.
#pragma once

#include "export_limits.h"

#include "scenario_state.h"

#include <zermelo/base/scenario.hpp>

#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>
#include <stdexcept>

namespace zermelo::cli {

/// Exit codes of the command line.
enum ExitCode : int {
    ExitOk = 0,        ///< a path was found (--solve), every row processed (--solve-batch)
    ExitNoPath = 1,    ///< --solve: no path exists or none was found; --export-csv: no optimal path to write
    ExitBadInput = 2   ///< bad arguments or input; the reason is on standard error
};

/// A mistake on the command line; what() is the reason for standard error (exit code 2).
struct BadInput : std::runtime_error {
    using std::runtime_error::runtime_error;
};

using model::kIdleTimeoutMs;
using model::kMaxExportSide;
using model::kMinExportSide;
/// --size's default (the window's export starts at model::kDefaultExportSize).
inline const QSize kDefaultExportSize(1280, 800);
inline constexpr int kDefaultMapSize = 256;  ///< cells a side of --export-map
inline constexpr int kMaxMapSize = 2048;     ///< cells a side

/// Window: no action flag, so the window opens (on `Request::openFile` when one is named).
enum class Action { Help, Version, Solve, Batch, Export, Window };

/// The files the exports write (empty: not asked for) and the size of the images.
struct Exports {
    QString png, pdf, svg, csv;
    QSize size = kDefaultExportSize;
    QString handout;             ///< --export-handout: the one-page PDF handout (its own layout, not --size)
    QString map;                 ///< --export-map: the grid solution's time-to-go map as CSV
    std::optional<Box> mapBox;   ///< --map-box; without it the scenario's view
    int mapSize = kDefaultMapSize; ///< --map-size: cells a side
    bool images() const { return !png.isEmpty() || !pdf.isEmpty() || !svg.isEmpty(); }
    /// Anything the headless renderer makes (the images, the path's CSV, the handout); the map needs none.
    bool rendered() const { return images() || !csv.isEmpty() || !handout.isEmpty(); }
};

struct Request {
    Action action = Action::Help;
    QString helpText;           ///< for Help
    model::ScenarioState state; ///< a scenario file or the defaults, with the flags on top
    QString source;             ///< the scenario file's name as messages show it; empty without --scenario
    /// A custom wind's finite-difference scale (km): without a scenario file, the size of the
    /// problem given by the flags; with one (and for the exports), the view's larger side.
    std::optional<double> jacobianScale;
    bool json = false;          ///< --solve --json
    QString batchFile;          ///< --solve-batch FILE
    Exports exports;
    /// Window: the scenario file to open, as given (--scenario FILE|NAME resolved, or the one
    /// positional FILE, as the desktop passes it); not read or validated here, the window does
    /// that and shows its refusal. Empty: the window opens on the last session's scenario.
    QString openFile;
};

/// Parses the arguments (as QCoreApplication::arguments() gives them) and validates the scenario
/// once (model::validateState); throws BadInput with the reason, naming the flag or, with a
/// scenario file, the file and the key. Unknown options and stray arguments are refused; Qt's
/// own options (-platform, -style, -qwindowgeometry, -reverse, …; see isQtOption) are passed over,
/// as QApplication takes them and QCoreApplication leaves them.
Request parseRequest(const QStringList& arguments);

/// Whether `argument` is one of Qt's own command-line options (QGuiApplication's and
/// QApplication's, with one dash or two); *takesValue tells whether the next argument is its value.
bool isQtOption(const QString& argument, bool* takesValue);

/// A strictly parsed finite double ("1e3", "-0.5"; not "", "abc", "nan", "1,5").
std::optional<double> parseNumber(const QString& text);

/// The wind of the request's state (with its Jacobian scale); throws BadInput.
WindFieldPtr buildField(const Request& request);

} // namespace zermelo::cli
