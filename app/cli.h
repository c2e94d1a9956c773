// The command line of zermelo-navigator: --solve, --solve-batch, --scenario, the exports, --help, --version.
#pragma once

#include "cli_options.h"

#include <QStringList>

#include <cstdio>
#include <optional>

namespace zermelo::cli {

/// What main() has to construct for a command line.
enum class Mode {
    Window,  ///< no command-line action: the window (a QApplication; then windowStart)
    Console, ///< --solve, --solve-batch, --help, --version (and mistakes): a QCoreApplication, no display
    Render   ///< --export-png/-pdf/-svg/-csv/-handout: a QApplication, on the offscreen platform unless one is chosen
};

/// The mode argv asks for; --help and --version win over everything else.
Mode modeFor(int argc, char** argv);

/// Runs the command line on already-constructed application arguments. The exports need a
/// QApplication (Mode::Render); everything else runs under a QCoreApplication.
int run(const QStringList& arguments, std::FILE* out, std::FILE* err);

/// What the window's start does: exit with `exitCode` (a refusal reported on `err`, or the
/// default view rendered without a display), or open the window on `file` (empty: the last session's).
struct WindowStart {
    std::optional<int> exitCode;
    QString file;
};

/// The window's command line, read after QApplication took Qt's options: an unknown option, a
/// stray argument or a positional FILE that is not a file exits 2 with the reason; without a
/// display the default view is rendered (renderDefaultView), and a file asked for is refused.
WindowStart windowStart(const QStringList& arguments, bool headless, std::FILE* out, std::FILE* err);

/// The start without a display: the default view rendered to default-view.png beside the
/// executable with the window's own drawing code (a headless plane view, every background job
/// waited for), its path and the solution printed. Needs a QApplication; 0, or 1 when the file
/// cannot be written.
int renderDefaultView(std::FILE* out, std::FILE* err);

} // namespace zermelo::cli
