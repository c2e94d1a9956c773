#include "handout_text.h"

#include "core_text.h"
#include "language.h"
#include "result_text.h"

#include <QRegularExpression>

#include <algorithm>
#include <cmath>

namespace zermelo::model {

namespace {

/// The translation context of the handout's texts.
struct HandoutText {
    Q_DECLARE_TR_FUNCTIONS(zermelo::model::HandoutText)
};

using Rows = std::vector<std::pair<QString, QString>>;

QString escaped(const QString& text) { return text.toHtmlEscaped(); }

/// A heading and a two-column table of (name, value) rows; the key rows' values in bold.
QString table(const Rows& rows)
{
    QString html = QStringLiteral("<table cellspacing=\"0\" cellpadding=\"1\">");
    for (const auto& [name, value] : rows) {
        const QString shown = isKeyRow(name) ? QStringLiteral("<b>%1</b>").arg(escaped(value)) : escaped(value);
        html += QStringLiteral("<tr><td class=\"name\">%1</td><td>%2</td></tr>").arg(escaped(name.trimmed()), shown);
    }
    return html + QStringLiteral("</table>");
}

QString heading(const QString& text) { return QStringLiteral("<h3>%1</h3>").arg(escaped(text)); }

/// Some sample of the view has a wind faster than the airship (the shaded region is not empty).
bool fasterSomewhere(const ScenarioDocument& doc)
{
    const WindFieldPtr& field = doc.field();
    const Box& box = doc.state().view;
    if (!field || !box.valid())
        return false;
    constexpr int n = 41;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const Vec2 p(box.xMin + box.width() * i / (n - 1), box.yMin + box.height() * j / (n - 1));
            const Vec2 w = field->velocity(p, doc.state().depart); // the wind at the departure
            if (isFinite(w) && w.norm() > doc.state().airspeed)
                return true;
        }
    return false;
}

bool hasPath(const std::optional<BaselineResult>& baseline) { return baseline && baseline->path.size() > 1; }

/// "0.0657, 0.131 and 0.263": finite times in the interface's numbers.
QString timeList(const std::vector<double>& times)
{
    QStringList parts;
    for (double t : times)
        if (std::isfinite(t))
            parts << formatNumber(t, 3, 'g');
    if (parts.size() < 2)
        return parts.join(QString());
    const QString last = parts.takeLast();
    return HandoutText::tr("%1 and %2").arg(parts.join(QStringLiteral(", ")), last);
}

/// The notes on the paths through A and B: the optimal one, the others, the other starts, the baselines.
void pathNotes(const ScenarioDocument& doc, QStringList& notes)
{
    const Solution& s = doc.solution();
    const Overlays& ov = doc.state().overlays;
    if (s && s.best())
        notes << HandoutText::tr("The thick line is the optimal path, T = %1 h; its arrows show the heading β.")
                     .arg(formatNumber(s.travelTime, 4));
    else
        notes << HandoutText::tr("No optimal path is drawn: none was found (see the results).");
    if (ov.otherExtremals && s.candidates.size() > 1) {
        notes << HandoutText::tr("The dashed lines, labelled with their times, are the other extremals through A and B.");
        const bool conjugate = std::any_of(s.candidates.begin(), s.candidates.end(),
                                           [](const Extremal& e) { return std::isfinite(e.conjugateTime); });
        if (conjugate)
            notes << HandoutText::tr("A × marks a conjugate point: past it an extremal is no longer even locally optimal.");
    }
    const auto& extras = doc.extraSolutions();
    if (std::any_of(extras.begin(), extras.end(), [](const StartSolution& e) { return static_cast<bool>(e.solution); }))
        notes << HandoutText::tr("The thinner lines are the optimal paths from the other starts.");
    if (std::any_of(extras.begin(), extras.end(), [](const StartSolution& e) { return !e.solution; }))
        notes << HandoutText::tr("A red × marks another start from which no path to B was found.");
    const bool pursuit = ov.baselines && hasPath(doc.flights().pursuit),
               straight = ov.baselines && hasPath(doc.flights().straightTrack);
    if (pursuit && straight)
        notes << HandoutText::tr("For comparison, the baselines: pursuit (always heading for B) and the straight ground track.");
    else if (pursuit)
        notes << HandoutText::tr("For comparison, the baseline pursuit (always heading for B).");
    else if (straight)
        notes << HandoutText::tr("For comparison, the baseline straight ground track.");
}

/// The notes on the wind and the overlays of the view.
void overlayNotes(const ScenarioDocument& doc, QStringList& notes)
{
    const Overlays& ov = doc.state().overlays;
    if (ov.quiver && doc.field())
        notes << HandoutText::tr("The small arrows show the wind w(x, y); the key gives their scale.");
    if (ov.fastRegion && fasterSomewhere(doc))
        notes << HandoutText::tr("The hatched area is where the wind is faster than the airship (|w| > V): there it "
                                 "cannot hold its place.");
    if (ov.windSpeed && doc.field())
        notes << HandoutText::tr("The colours show the wind speed |w| in km/h, on the scale beside the plane.");
    // In a wind that changes with time each overlay says its clock: the departure from A, the arrival at B.
    const bool varying = doc.timeVarying();
    const QString leaving = formatClock(doc.flights().depart);
    if (ov.timeToGo && doc.mapResults().map) {
        if (doc.mapResults().fromStart)
            notes << HandoutText::tr("The colours show the least time from A in h, leaving A at %1, on the scale beside the "
                                     "plane; the isochrones join the points the airship can reach at the same time.")
                         .arg(formatClock(doc.mapResults().depart));
        else
            notes << HandoutText::tr("The colours show the least time to go to B in h, on the scale beside the plane; the "
                                     "isochrones join the points of equal time to go.");
    }
    if (ov.backwardFamily && !doc.backwardFamily().members.empty()) {
        if (varying && doc.backwardResults().arrival)
            notes << HandoutText::tr("The thin lines into B are the extremals that arrive at B from every direction at %1, "
                                     "when the optimal path does.")
                         .arg(formatClock(*doc.backwardResults().arrival));
        else
            notes << HandoutText::tr("The thin lines into B are the extremals that arrive at B from every direction.");
    }
    if (ov.forwardFan && !doc.flights().fan.members.empty()) {
        if (varying)
            notes << HandoutText::tr("The thin lines from A are the fan of extremals leaving A in every direction at %1.")
                         .arg(leaving);
        else
            notes << HandoutText::tr("The thin lines from A are the fan of extremals leaving A in every direction.");
    }
    if (ov.wavefronts && !doc.flights().fronts.empty()) {
        std::vector<double> times;
        for (const Wavefront& f : doc.flights().fronts)
            times.push_back(f.time);
        if (varying)
            notes << HandoutText::tr("The wavefronts show how far the airship gets from A in %1 h, leaving at %2.")
                         .arg(timeList(times), leaving);
        else
            notes << HandoutText::tr("The wavefronts show how far the airship gets from A in %1 h.").arg(timeList(times));
    }
    const auto& fronts = doc.flights().fronts;
    const bool fans = (ov.backwardFamily && !doc.backwardFamily().diffracted.empty())
        || (ov.forwardFan && !doc.flights().fan.diffracted.empty())
        || (ov.wavefronts && std::any_of(fronts.begin(), fronts.end(), [](const Wavefront& f) { return !f.diffracted.empty(); }));
    if (fans)
        notes << HandoutText::tr("The dotted extremals and fronts go round the no-fly zones: they leave a zone's boundary "
                                 "where an extremal grazes it, flying along it first.");
    if (ov.caustic && doc.theory().caustic && !doc.theory().caustic->branches.empty())
        notes << HandoutText::tr("The caustic is where neighbouring extremals from A focus (their conjugate points).");
    if (ov.cutLocus && doc.theory().cutLocus && !doc.theory().cutLocus->branches.empty())
        notes << HandoutText::tr("The cut locus is where two optimal paths from A arrive at the same time.");
    if (ov.corridor && doc.corridor().corridor && !doc.corridor().corridor->contours.empty()) {
        QStringList percent;
        for (const CorridorContour& c : doc.corridor().corridor->contours)
            percent << formatNumber(100.0 * c.fraction, 0);
        notes << HandoutText::tr("The corridor's contours: a path made to pass through them takes %1 % longer than the "
                                 "optimum.")
                     .arg(percent.join(QStringLiteral(" / ")));
    }
}

} // namespace

QString fieldFormula(const ScenarioState& state)
{
    if (state.isExpression())
        return HandoutText::tr("u(x, y) = %1, v(x, y) = %2 (km/h)")
            .arg(QString::fromStdString(state.uExpression), QString::fromStdString(state.vExpression));
    const FieldPreset* preset = findPreset(state.fieldName);
    return preset ? presetFormula(*preset) : QString();
}

QString handoutTitle(const ScenarioState& state)
{
    if (!state.title.trimmed().isEmpty())
        return state.title.trimmed();
    if (const FieldPreset* preset = findPreset(state.fieldName))
        return presetTitle(*preset);
    return state.isExpression() ? HandoutText::tr("Custom wind") : QString::fromStdString(state.fieldName);
}

QString noPathText(const ScenarioDocument& doc)
{
    const Solution& s = doc.solution();
    if (s)
        return {};
    if (s.diagnostic.code == DiagnosticCode::StartAtTarget)
        return HandoutText::tr("The start A is at the target B: there is nothing to fly, so there is no path, time or heading.");
    const QString why = diagnosticText(s.diagnostic);
    switch (s.status) {
    case SolveStatus::Unreachable:
        return why.isEmpty() ? HandoutText::tr("B cannot be reached from A: no flight of the airship gets there.")
                             : HandoutText::tr("B cannot be reached from A: %1.").arg(why);
    case SolveStatus::InvalidInput:
        return why.isEmpty() ? HandoutText::tr("This scenario cannot be solved.")
                             : HandoutText::tr("This scenario cannot be solved: %1.").arg(why);
    default: break;
    }
    return why.isEmpty() ? HandoutText::tr("No path from A to B was found.")
                         : HandoutText::tr("No path from A to B was found: %1.").arg(why);
}

QStringList figureNotes(const ScenarioDocument& doc)
{
    QStringList notes{HandoutText::tr("Positions in km, to one scale on both axes; A is the start, B the target.")};
    pathNotes(doc, notes);
    overlayNotes(doc, notes);
    return notes;
}

HandoutTexts handoutText(const ScenarioDocument& doc, const QDate& date)
{
    HandoutTexts h;
    const ScenarioState& st = doc.state();
    h.title = handoutTitle(st);
    h.date = interfaceLocale().toString(date, HandoutText::tr("d MMMM yyyy"));
    h.hasPath = static_cast<bool>(doc.solution()) && doc.solution().best();

    Rows scenario = scenarioRows(doc);
    if (const QString formula = fieldFormula(st); !formula.isEmpty())
        scenario.insert(scenario.begin() + 1, {HandoutText::tr("Wind"), formula});
    h.scenarioHtml = heading(HandoutText::tr("Scenario")) + table(scenario);

    h.resultsHtml = heading(HandoutText::tr("Results"));
    if (const QString none = noPathText(doc); !none.isEmpty())
        h.resultsHtml += QStringLiteral("<p><b>%1</b></p>").arg(escaped(none));
    Rows results = solutionRows(doc);
    if (!h.hasPath) {
        // The paragraph above gives the reason: not again as the row "Why".
        const QString why = diagnosticText(doc.solution().diagnostic);
        std::erase_if(results, [&why](const auto& row) { return !why.isEmpty() && row.second == why; });
    }
    h.resultsHtml += table(results);

    h.figureHtml = heading(HandoutText::tr("What the figure shows"));
    for (const QString& note : figureNotes(doc))
        h.figureHtml += QStringLiteral("<p>%1</p>").arg(escaped(note));
    h.plotHeading = HandoutText::tr("Heading β and ground speed along the optimal path");
    return h;
}

QString htmlToPlain(const QString& html)
{
    static const QRegularExpression tag(QStringLiteral("<[^>]*>"));
    QString text = html;
    text.replace(QLatin1String("</p>"), QLatin1String("\n"))
        .replace(QLatin1String("</tr>"), QLatin1String("\n"))
        .replace(QLatin1String("</h3>"), QLatin1String("\n"))
        .replace(QLatin1String("</td>"), QLatin1String(" "));
    text.remove(tag);
    return text.replace(QLatin1String("&nbsp;"), QLatin1String(" "))
        .replace(QLatin1String("&lt;"), QLatin1String("<"))
        .replace(QLatin1String("&gt;"), QLatin1String(">"))
        .replace(QLatin1String("&quot;"), QLatin1String("\""))
        .replace(QLatin1String("&amp;"), QLatin1String("&"));
}

} // namespace zermelo::model
