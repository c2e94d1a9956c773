// The command line's dispatch: --solve, --solve-batch, the exports, --help and --version, on a
// request that cli_options parsed and validated and cli_output writes.
#include "cli.h"

#include "cli_options.h"
#include "cli_render.h"
#include "cli_solve.h"

#include "scenario_file.h"

#include <cstring>

namespace zermelo::cli {

namespace {

bool isOneOf(const char* arg, std::initializer_list<const char*> names)
{
    for (const char* n : names) {
        const std::size_t len = std::strlen(n);
        if (std::strncmp(arg, n, len) == 0 && (arg[len] == '\0' || arg[len] == '='))
            return true;
    }
    return false;
}

void reportBadInput(const BadInput& e, std::FILE* err)
{
    std::fprintf(err, "zermelo-navigator: %s\nTry 'zermelo-navigator --help' for the options.\n", e.what());
}

} // namespace

Mode modeFor(int argc, char** argv)
{
    Mode mode = Mode::Window;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--") == 0)
            break;
        if (isOneOf(argv[i], {"--help", "-h", "--help-all", "--version", "-v"}))
            return Mode::Console;
        if (isOneOf(argv[i], {"--export-png", "--export-pdf", "--export-svg", "--export-csv", "--export-handout"}))
            mode = Mode::Render;
        else if (mode == Mode::Window && isOneOf(argv[i], {"--solve", "--solve-batch", "--export-map"}))
            mode = Mode::Console;
    }
    return mode;
}

int run(const QStringList& arguments, std::FILE* out, std::FILE* err)
{
    try {
        const Request r = parseRequest(arguments);
        switch (r.action) {
        case Action::Help: std::fputs(qPrintable(r.helpText), out); return ExitOk;
        case Action::Version: std::fprintf(out, "zermelo-navigator %s\n", ZERMELO_VERSION); return ExitOk;
        case Action::Solve: return runSolve(r, out, err);
        case Action::Batch: return runBatch(r, out, err);
        case Action::Export: {
            const int rendered = r.exports.rendered() ? runExports(r, out, err) : ExitOk;
            const int map = runMapExport(r, out, err);
            return rendered != ExitOk ? rendered : map;
        }
        case Action::Window: throw BadInput("nothing to do (use --solve, --solve-batch or an --export option)");
        }
    } catch (const BadInput& e) {
        reportBadInput(e, err);
    }
    return ExitBadInput;
}

WindowStart windowStart(const QStringList& arguments, bool headless, std::FILE* out, std::FILE* err)
{
    Request r;
    try {
        r = parseRequest(arguments);
        if (r.action != Action::Window)
            return {run(arguments, out, err), {}};
        if (headless && !r.openFile.isEmpty())
            throw BadInput("no display to open " + model::displayName(r.openFile).toStdString()
                           + " in (DISPLAY and WAYLAND_DISPLAY are unset); --solve and the exports work without one");
    } catch (const BadInput& e) {
        reportBadInput(e, err);
        return {ExitBadInput, {}};
    }
    if (headless)
        return {renderDefaultView(out, err), {}};
    return {std::nullopt, r.openFile};
}

} // namespace zermelo::cli
