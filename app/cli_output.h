// The command line's output: the solution as text and as JSON, the batch table's rows, the
// messages with a caret under a refused expression, and the help's words.
#pragma once

#include <zermelo/fields/expression_field.hpp>
#include <zermelo/base/scenario.hpp>
#include <zermelo/base/solution.hpp>

#include <QByteArray>
#include <QString>

#include <string>

namespace zermelo::cli {

/// {"status", "message", "code", "depart", "time", "arrival", "heading_start", "heading_end", "method",
/// "obstacles": [...], "extremals": [...], "global_check": {...}}, angles in radians, times in hours ("time" the flight's
/// length, "depart" and "arrival" = depart + time on the wind's clock), null figures when there is
/// no path; "code" is the diagnostic's stable name. In a wind that changes with time
/// "global_check" has "time_varying": true and "note" saying why nothing is certified. "obstacles"
/// lists the no-fly zones as a scenario file does (model::obstaclesJson; [] without zones).
QByteArray solutionJson(const Scenario& scenario, const Solution& solution);

/// The solution in words: the scenario (each no-fly zone on a line of its own, "No-fly zone 1:
/// circle:1,0,0.3", as --obstacle spells it), the time, the headings in degrees and radians, every extremal.
std::string solutionText(const Scenario& scenario, const Solution& solution);

/// The header of --solve-batch's table.
std::string batchHeader();
/// A row of --solve-batch's table for start (x, y).
std::string batchRow(double x, double y, const Solution& solution);
/// The row of an input line that is not x,y: kept, quoted, so the output still lines up.
std::string invalidBatchRow(const QString& raw);

/// "--u "1+foo": unknown name 'foo' (…) at position 3" (counted from 1), then the text (a window of it when long)
/// with a caret under the offending character; a refused parameter: "--param: …".
std::string expressionMessage(const ExpressionError& e, const std::string& u, const std::string& v);

/// The bundled scenarios' names, "seed-h1-x-axis, …".
QString libraryNames();
/// The presets with their parameters and the custom wind's language, for --help.
QString fieldHelp();
/// The whole description of --help.
QString helpDescription();

} // namespace zermelo::cli
