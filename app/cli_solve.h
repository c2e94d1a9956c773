// --solve and --solve-batch on a parsed request.
#pragma once

#include "cli_options.h"

#include <QIODevice>
#include <QString>

#include <cstdio>

namespace zermelo::cli {

/// Solves the request's start; prints the solution as text or JSON. ExitOk, ExitNoPath, or
/// ExitBadInput when the core refuses the scenario.
int runSolve(const Request& request, std::FILE* out, std::FILE* err);

/// Solves every x,y row of the request's batch file and prints the table; ExitOk once the file is
/// read, whatever each row's status; ExitBadInput when it cannot be read.
int runBatch(const Request& request, std::FILE* out, std::FILE* err);

/// The same for rows read from `input` (open for reading); `name` is the file as messages show it.
int runBatch(const Request& request, QIODevice& input, const QString& name, std::FILE* out, std::FILE* err);

/// --export-map: the grid solution's time-to-go map of the request's scenario (its view or
/// --map-box, --map-size cells a side) written as CSV; ExitOk, or ExitBadInput when it cannot be
/// written. Does nothing (ExitOk) without --export-map.
int runMapExport(const Request& request, std::FILE* out, std::FILE* err);

} // namespace zermelo::cli
