// The command line of zermelo-navigator: --solve, --solve-batch, --scenario, the exports, --help, --version.
#pragma once

#include "cli_options.h"

#include <QStringList>

#include <cstdio>

namespace zermelo::cli {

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

/// The start without a display: the default view rendered to default-view.png beside the
/// executable with the window's own drawing code (a headless plane view, every background job
/// waited for), its path and the solution printed. Needs a QApplication; 0, or 1 when the file
/// cannot be written.
int renderDefaultView(std::FILE* out, std::FILE* err);

} // namespace zermelo::cli
