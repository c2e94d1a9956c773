// The command line of zermelo-navigator: --solve, --solve-batch, --help, --version.
#pragma once

#include <QStringList>

#include <cstdio>

namespace zermelo::cli {

/// Exit codes of the command line.
enum ExitCode : int {
    ExitOk = 0,        ///< a path was found (--solve), every row processed (--solve-batch)
    ExitNoPath = 1,    ///< --solve: no path exists or none was found
    ExitBadInput = 2   ///< bad arguments or input; the reason is on standard error
};

/// True when argv asks for the command line rather than the window (--solve, --solve-batch,
/// --help, --version), so main() can start a QCoreApplication without a display.
bool wantsCommandLine(int argc, char** argv);

/// Runs the command line on already-constructed Q(Core)Application arguments.
int run(const QStringList& arguments, std::FILE* out, std::FILE* err);

} // namespace zermelo::cli
