/// The read-outs of a document as text: field, V, A, B, status, T (h and min), β_A and β_B
/// (degrees), extremals, baselines and the saving of the optimum, in the current language.
#pragma once

#include "scenario_document.h"

#include <QCoreApplication>
#include <QString>

#include <utility>
#include <vector>

namespace zermelo::model {

/// The rows of the results, (name, value), plain text; shared by the results panel, the window's
/// summary and the headless start.
std::vector<std::pair<QString, QString>> resultRows(const ScenarioDocument& doc);

/// resultRows() as "name: value" lines.
QString resultSummary(const ScenarioDocument& doc);

/// The row names the panel sets in bold (T and the status), as resultRows writes them.
bool isKeyRow(const QString& name);

} // namespace zermelo::model
