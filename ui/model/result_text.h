/// The read-outs of a document as text: field, V, A, B, status, T (h and min), β_A and β_B
/// (degrees), the global check, every extremal with its class, baselines and the saving of the
/// optimum, in the current language.
#pragma once

#include "scenario_document.h"

#include <QCoreApplication>
#include <QString>

#include <utility>
#include <vector>

namespace zermelo::model {

/// The rows of the results, (name, value), plain text; shared by the results panel, the window's
/// summary, the headless start and the handout: scenarioRows() then solutionRows().
std::vector<std::pair<QString, QString>> resultRows(const ScenarioDocument& doc);

/// The scenario's rows of resultRows(): the field with its parameters, V, A and B.
std::vector<std::pair<QString, QString>> scenarioRows(const ScenarioDocument& doc);

/// The rest of resultRows(): the status, T, β_A and β_B (or why there is no path), the global
/// check, the extremals with their classes, the baselines with the savings, the other starts.
std::vector<std::pair<QString, QString>> solutionRows(const ScenarioDocument& doc);

/// resultRows() as "name: value" lines.
QString resultSummary(const ScenarioDocument& doc);

/// What an extremal through A and B is, in words: "globally optimal", "locally optimal", "not
/// locally optimal: conjugate point at t = 0.4228 h", "not locally optimal", "not classified".
/// The one wording of the class: the results panel, the plane's labels and the command line's
/// text use it.
QString extremalClassText(const Extremal& extremal);

/// How the optimum is known to be the global one, in a line a student reads: "Certified: …",
/// "Checked against a grid solution: 0.0883 h, 0.2 % above", "Exact: …", or "Not certified: …";
/// empty where nothing was checked and nothing found (invalid input, cancelled). The one wording
/// of the check: the results panel, the headless start and the command line's text use it.
QString globalCheckText(const Solution& solution);

/// The row names the panel sets in bold (T and the status), as resultRows writes them.
bool isKeyRow(const QString& name);

} // namespace zermelo::model
