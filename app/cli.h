// The command line of zermelo-navigator: --solve, --solve-batch, --scenario, the exports, --help, --version.
#pragma once

#include <QStringList>

#include <cstdio>

namespace zermelo::cli {

/// Exit codes of the command line.
enum ExitCode : int {
    ExitOk = 0,        ///< a path was found (--solve), every row processed (--solve-batch)
    ExitNoPath = 1,    ///< --solve: no path exists or none was found; --export-csv: no optimal path to write
    ExitBadInput = 2   ///< bad arguments or input; the reason is on standard error
};

/// What main() has to construct for a command line.
enum class Mode {
    Window,  ///< no command-line action: the window
    Console, ///< --solve, --solve-batch, --help, --version (and mistakes): a QCoreApplication, no display
    Render   ///< --export-png/-pdf/-svg/-csv: a QApplication, on the offscreen platform unless one is chosen
};

/// The mode argv asks for; --help and --version win over everything else.
Mode modeFor(int argc, char** argv);

/// Runs the command line on already-constructed application arguments. The exports need a
/// QApplication (Mode::Render); everything else runs under a QCoreApplication.
int run(const QStringList& arguments, std::FILE* out, std::FILE* err);

} // namespace zermelo::cli
