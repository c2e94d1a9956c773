/// The texts of the handout (File → Export handout…, --export-handout): its title and date, the
/// scenario, the results and a few lines on what the figure shows, in the current language, as
/// HTML for a QTextDocument. The rows are the results panel's own (result_text), so the handout
/// and the panel say the same in the same words.
#pragma once

#include "scenario_document.h"

#include <QCoreApplication>
#include <QDate>
#include <QString>
#include <QStringList>

namespace zermelo::model {

/// One handout's texts. The HTML uses h3, p and table only; its look (fonts, sizes) is the
/// drawing's (ui/handout.cpp), through the document's default style sheet.
struct HandoutTexts {
    QString title;        ///< plain: the scenario's title, or the field's name where it has none
    QString date;         ///< plain, in the interface's language
    QString scenarioHtml; ///< the heading "Scenario" and a table: field, its formula, V, A, B
    QString resultsHtml;  ///< the heading "Results": why there is no path (when there is none) and the table
    QString figureHtml;   ///< the heading "What the figure shows" and figureNotes() as paragraphs
    QString plotHeading;  ///< plain: the heading plot's caption
    bool hasPath = false; ///< an optimal path was found (else the handout draws no heading plot)
};

/// The handout of the document as it stands (the caller waits for its background work first),
/// dated `date`. No figure in it is NaN or infinite: where there is no path, it says so in words.
HandoutTexts handoutText(const ScenarioDocument& doc, const QDate& date);

/// The sentences on what the plane figure shows: the axes and the marks A and B, then one for
/// each kind of curve or colour drawn (the optimal path, the other extremals and their conjugate
/// points, the baselines, the wind arrows, where |w| > V, the maps, families, wavefronts,
/// caustic, cut locus, corridor) that is switched on and has something to show.
QStringList figureNotes(const ScenarioDocument& doc);

/// Where there is no optimal path: "No path from A to B was found: …" with the reason, in plain
/// words; empty when there is one.
QString noPathText(const ScenarioDocument& doc);

/// The wind's formula: the preset's ("u = −(V/h)·y, v = 0") or a custom wind's two expressions
/// ("u(x, y) = …, v(x, y) = …"); empty for an unknown field.
QString fieldFormula(const ScenarioState& state);

/// The handout's title: the scenario's title, or the field's name where it has none.
QString handoutTitle(const ScenarioState& state);

/// `text` as plain text (tags dropped, the entities of toHtmlEscaped() and &nbsp; read back), for
/// tests and the PDF's metadata.
QString htmlToPlain(const QString& html);

} // namespace zermelo::model
