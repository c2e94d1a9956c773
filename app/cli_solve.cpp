// --solve and --solve-batch: the request's scenario solved, written by cli_output. Model only.
#include "cli_solve.h"

#include "cli_output.h"

#include "csv_export.h"

#include <zermelo/value/time_to_go_map.hpp>

#include <zermelo/search/solver.hpp>

#include <QDir>
#include <QFile>

#include <cmath>
#include <optional>

namespace zermelo::cli {

namespace {

Scenario scenarioOf(const Request& r, const Vec2& start)
{
    return model::coreScenario(r.state, buildField(r), start);
}

} // namespace

int runSolve(const Request& r, std::FILE* out, std::FILE* err)
{
    const Scenario scenario = scenarioOf(r, r.state.start);
    const Solution s = solve(scenario);
    if (s.status == SolveStatus::InvalidInput)
        std::fprintf(err, "zermelo-navigator: invalid input: %s\n", s.message.c_str());
    if (r.json) {
        const QByteArray json = solutionJson(scenario, s);
        std::fwrite(json.constData(), 1, static_cast<std::size_t>(json.size()), out);
    } else {
        std::fputs(solutionText(scenario, s).c_str(), out);
    }
    if (s.status == SolveStatus::InvalidInput)
        return ExitBadInput;
    return s ? ExitOk : ExitNoPath;
}

int runBatch(const Request& r, std::FILE* out, std::FILE* err)
{
    QFile file(r.batchFile);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        std::fprintf(err, "zermelo-navigator: --solve-batch: cannot read '%s': %s\n", qPrintable(file.fileName()),
                     qPrintable(file.errorString()));
        return ExitBadInput;
    }
    return runBatch(r, file, file.fileName(), out, err);
}

int runBatch(const Request& r, QIODevice& input, const QString& name, std::FILE* out, std::FILE* err)
{
    Scenario scenario = scenarioOf(r, r.state.start);
    SolverOptions options;
    options.pathSamples = 0; // tables need no paths
    std::string buffer = batchHeader();
    for (int lineNo = 1; !input.atEnd(); ++lineNo) {
        const QString raw = QString::fromUtf8(input.readLine()).trimmed();
        if (raw.isEmpty())
            continue;
        const QStringList cells = raw.split(QLatin1Char(','));
        std::optional<double> x, y;
        if (cells.size() == 2) {
            x = parseNumber(cells[0]);
            y = parseNumber(cells[1]);
        }
        if (lineNo == 1 && (!x || !y) && cells.size() == 2 && !cells[0].isEmpty() && cells[0][0].isLetter())
            continue; // a header line
        if (!x || !y) {
            buffer += invalidBatchRow(raw);
            std::fprintf(err, "zermelo-navigator: %s line %d: expected x,y with finite numbers\n", qPrintable(name), lineNo);
            continue;
        }
        scenario.start = Vec2(*x, *y);
        const Solution solution = solve(scenario, options);
        buffer += batchRow(*x, *y, solution);
        // The row says invalid-input (e.g. a start inside a no-fly zone); standard error says why.
        if (solution.status == SolveStatus::InvalidInput)
            std::fprintf(err, "zermelo-navigator: %s line %d: %s\n", qPrintable(name), lineNo, solution.message.c_str());
        if (buffer.size() > (1u << 16)) {
            std::fwrite(buffer.data(), 1, buffer.size(), out);
            buffer.clear();
        }
    }
    std::fwrite(buffer.data(), 1, buffer.size(), out);
    return ExitOk;
}

int runMapExport(const Request& r, std::FILE* out, std::FILE* err)
{
    if (r.exports.map.isEmpty())
        return ExitOk;
    const Scenario scenario = scenarioOf(r, r.state.start);
    GridSpec grid;
    grid.box = r.exports.mapBox.value_or(r.state.view);
    grid.nx = grid.ny = r.exports.mapSize;
    TimeToGoMap map;
    try {
        MapOptions o;
        o.estimateError = true;
        map = timeToGoMap(scenario, grid, o);
    } catch (const std::invalid_argument& e) {
        std::fprintf(err, "zermelo-navigator: --export-map: %s\n", e.what());
        return ExitBadInput;
    }
    QString error;
    if (!model::writeTimeToGoMapCsv(map, r.exports.map, &error)) {
        std::fprintf(err, "zermelo-navigator: --export-map: %s\n", qPrintable(error));
        return ExitBadInput;
    }
    std::size_t reached = 0;
    for (const double v : map.values)
        reached += std::isfinite(v) ? 1 : 0;
    std::fprintf(out, "Wrote %s (%d x %d cells, B reachable from %zu)\n", qPrintable(QDir::toNativeSeparators(r.exports.map)),
                 grid.nx, grid.ny, reached);
    return ExitOk;
}

} // namespace zermelo::cli
