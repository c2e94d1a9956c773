#include "result_text.h"

#include "core_text.h"
#include "language.h"

#include <QFileInfo>
#include <QRegularExpression>
#include <QStringList>

#include <cmath>

namespace zermelo::model {

namespace {

/// The translation context of the results.
struct ResultText {
    Q_DECLARE_TR_FUNCTIONS(zermelo::model::ResultText)
};

QString number(double v, int decimals = 3) { return formatNumber(v, decimals); }
QString degrees(double rad, int decimals = 2)
{
    return ResultText::tr("%1°").arg(number(wrapAngleSigned(rad) * 180.0 / kPi, decimals));
}

/// The decimals of each heading in a list: 2, or more for headings that would print alike at 2
/// (two extremals a few hundredths of a degree apart), as few as tell every one of them apart
/// (at most 6; headings alike even then are written alike).
std::vector<int> headingDecimals(const std::vector<double>& headings)
{
    std::vector<int> out(headings.size(), 2);
    for (std::size_t i = 0; i < headings.size(); ++i) {
        std::vector<std::size_t> alike;
        for (std::size_t j = 0; j < headings.size(); ++j)
            if (degrees(headings[j]) == degrees(headings[i]))
                alike.push_back(j);
        if (alike.size() < 2)
            continue;
        int d = 2;
        const auto distinct = [&](int decimals) {
            QStringList texts;
            for (std::size_t j : alike)
                texts << degrees(headings[j], decimals);
            texts.removeDuplicates();
            return texts.size() == static_cast<qsizetype>(alike.size());
        };
        while (d < 6 && !distinct(d))
            ++d;
        out[i] = d;
    }
    return out;
}
QString point(const Vec2& p) { return ResultText::tr("(%1, %2) km").arg(number(p.x()), number(p.y())); }
QString hours(double h) { return formatTime(h); }
QString duration(double h) { return ResultText::tr("%1 h = %2 min").arg(hours(h), number(h * 60.0, 2)); }
/// A time on the wind's clock: hours, and hours and minutes.
QString clockText(double h) { return ResultText::tr("%1 h (%2)").arg(hours(h), formatClock(h)); }

/// Whether `name` occurs in an expression as a name of its own (not inside a longer name, nor as
/// the exponent of a number such as 2e3).
bool usesName(const std::string& expression, const std::string& name)
{
    const QRegularExpression word(QStringLiteral("(?<![A-Za-z0-9_.])%1(?![A-Za-z0-9_])")
                                      .arg(QRegularExpression::escape(QString::fromStdString(name))));
    return word.match(QString::fromStdString(expression)).hasMatch();
}

QString fieldText(const ScenarioState& st)
{
    const FieldPreset* preset = findPreset(st.fieldName);
    QStringList params;
    for (const auto& [key, value] : st.parameters)
        if (!st.isExpression() || usesName(st.uExpression, key) || usesName(st.vExpression, key))
            params << QStringLiteral("%1 = %2").arg(QString::fromStdString(key), formatNumber(value, 6, 'g'));
    QString text = preset   ? presetTitle(*preset)
        : st.isExpression() ? ResultText::tr("Custom wind")
        : st.isWindFile()   ? ResultText::tr("Wind from file: %1").arg(QFileInfo(st.windFile).fileName())
                            : QString::fromStdString(st.fieldName);
    if (!params.isEmpty())
        text += QStringLiteral(" (%1)").arg(params.join(QStringLiteral(", ")));
    return text;
}

QString statusText(const ScenarioDocument& doc)
{
    if (doc.solving())
        return ResultText::tr("solving…");
    const Solution& s = doc.solution();
    switch (s.status) {
    case SolveStatus::Converged: return ResultText::tr("optimal path found (%1)").arg(methodText(s.method));
    case SolveStatus::Unreachable: return ResultText::tr("unreachable");
    case SolveStatus::NotFound: return ResultText::tr("no extremal found");
    case SolveStatus::IntegrationFailed: return ResultText::tr("integration failed");
    case SolveStatus::InvalidInput: return ResultText::tr("invalid input");
    case SolveStatus::Cancelled: return ResultText::tr("cancelled");
    }
    return {};
}

QString baselineText(const ScenarioDocument& doc, const std::optional<BaselineResult>& r)
{
    if (!doc.flightsCurrent() && !r)
        return ResultText::tr("computing…");
    if (!r)
        return ResultText::tr("not flown");
    if (!r->arrived)
        return ResultText::tr("never arrives: %1").arg(diagnosticText(r->diagnostic));
    QString text = duration(r->time);
    const Solution& s = doc.solution();
    if (s && r->time > 0.0) {
        double saving = 100.0 * (r->time - s.travelTime) / r->time;
        if (std::abs(saving) < 0.05)
            saving = 0.0; // no "-0.0 %" where the baseline is itself optimal
        text += ResultText::tr("; the optimum saves %1 %").arg(number(saving, 1));
    }
    return text;
}

} // namespace

QString extremalClassText(const Extremal& e)
{
    switch (e.kind) {
    case ExtremalClass::GloballyOptimal: return ResultText::tr("globally optimal");
    case ExtremalClass::LocallyOptimal: return ResultText::tr("locally optimal");
    case ExtremalClass::NotLocallyOptimal:
        return std::isfinite(e.conjugateTime)
            ? ResultText::tr("not locally optimal: conjugate point at t = %1 h").arg(hours(e.conjugateTime))
            : ResultText::tr("not locally optimal");
    case ExtremalClass::Unclassified: break;
    }
    return ResultText::tr("not classified");
}

QString globalCheckText(const Solution& s)
{
    const GlobalCheck& c = s.check;
    const bool bothTimes = s && std::isfinite(c.gridTime) && s.travelTime > 0.0;
    const QString above = bothTimes ? number(std::max(0.0, 100.0 * (c.gridTime - s.travelTime) / s.travelTime), 1) : QString();
    // The wind changes with time and nothing is certified: the core's reason, in a reader's words.
    if (c.timeVarying && !c.certified)
        return diagnosticText(c.note());
    if (c.method == CheckMethod::ClosedForm && c.certified)
        return ResultText::tr("Exact: every extremal is known in closed form");
    if (c.method == CheckMethod::Front && c.certified && c.aroundZones)
        return ResultText::tr("Certified: no faster path round the zones (the fans of %1 extremals from A, the corners "
                              "and the boundaries are complete up to %2 h)")
            .arg(c.rays)
            .arg(hours(c.certifiedUpTo));
    if (c.method == CheckMethod::Front && c.certified)
        return ResultText::tr("Certified: no faster path (the front of %1 extremals from A is complete up to %2 h)")
            .arg(c.rays)
            .arg(hours(c.certifiedUpTo));
    if (!s)
        return c.method == CheckMethod::None ? QString()
            : c.gridRan && !std::isfinite(c.gridTime) ? ResultText::tr("Not certified: the grid solution finds no way to B either")
                                                      : QString();
    // Not proved: what is proved (a lower bound from the front), then the independent check.
    QString text;
    if (std::isfinite(c.lowerBound) && c.lowerBound > 0.0 && s.travelTime > 0.0)
        text = ResultText::tr("Optimal within %1 % (no path arrives before %2 h)")
                   .arg(number(std::max(0.0, 100.0 * (s.travelTime - c.lowerBound) / s.travelTime), 1), hours(c.lowerBound));
    else
        text = ResultText::tr("Not certified");
    if (bothTimes)
        text += c.gridAgrees ? ResultText::tr("; a grid solution agrees: %1 h, %2 % above").arg(hours(c.gridTime), above)
                             : ResultText::tr("; a grid solution takes %1 h, %2 % above").arg(hours(c.gridTime), above);
    else if (c.gridRan && !std::isfinite(c.gridTime))
        text += ResultText::tr("; the grid solution finds no way to B");
    if (c.timedOut)
        text += ResultText::tr(" (the search reached its time limit)");
    else if (c.searchCut)
        text += ResultText::tr(" (the search reached its work budget)");
    return text;
}

std::vector<std::pair<QString, QString>> scenarioRows(const ScenarioDocument& doc)
{
    const ScenarioState& st = doc.state();
    std::vector<std::pair<QString, QString>> rows;
    rows.emplace_back(ResultText::tr("Field"), fieldText(st));
    rows.emplace_back(ResultText::tr("V"), ResultText::tr("%1 km/h").arg(number(st.airspeed, 3)));
    if (doc.timeVarying() || st.depart != 0.0)
        rows.emplace_back(ResultText::tr("Departure"), ResultText::tr("t = %1 on the wind's clock").arg(clockText(st.depart)));
    rows.emplace_back(ResultText::tr("A"), point(st.start));
    rows.emplace_back(ResultText::tr("B"), point(st.target));
    return rows;
}

std::vector<std::pair<QString, QString>> solutionRows(const ScenarioDocument& doc)
{
    const Solution& s = doc.solution();
    std::vector<std::pair<QString, QString>> rows;
    rows.emplace_back(ResultText::tr("Status"), statusText(doc));
    if (s) {
        rows.emplace_back(ResultText::tr("T"), duration(s.travelTime));
        if (doc.timeVarying() || doc.state().depart != 0.0)
            rows.emplace_back(ResultText::tr("Arrival"),
                              ResultText::tr("t = %1 on the wind's clock").arg(clockText(doc.state().depart + s.travelTime)));
        rows.emplace_back(ResultText::tr("β_A"), degrees(s.headingAtStart));
        rows.emplace_back(ResultText::tr("β_B"), degrees(s.headingAtTarget));
    } else if (!doc.solving()) {
        rows.emplace_back(ResultText::tr("Why"), diagnosticText(s.diagnostic));
    }
    if (!doc.solving()) {
        if (const QString check = globalCheckText(s); !check.isEmpty())
            rows.emplace_back(ResultText::tr("Global check"), check);
        const Vec2 left = s.check.leavesDataAt;
        if (s && std::isfinite(left.x()) && std::isfinite(left.y()))
            rows.emplace_back(ResultText::tr("Wind data"), ResultText::tr("A faster route leaves the wind data at (%1, %2) km: "
                                                                          "this one stays inside")
                                                               .arg(number(left.x()), number(left.y())));
    }
    rows.emplace_back(ResultText::tr("Extremals"), doc.solving() ? ResultText::tr("…") : QString::number(s.candidates.size()));
    if (!doc.solving()) {
        std::vector<double> headings;
        for (const Extremal& e : s.candidates)
            headings.push_back(e.headingStart);
        const std::vector<int> decimals = headingDecimals(headings);
        for (std::size_t k = 0; k < s.candidates.size(); ++k) {
            const Extremal& e = s.candidates[k];
            rows.emplace_back(ResultText::tr("  %1.").arg(k + 1), ResultText::tr("%1 h, β_A = %2, %3")
                                                                   .arg(hours(e.time), degrees(e.headingStart, decimals[k]),
                                                                        extremalClassText(e)));
        }
    }
    rows.emplace_back(ResultText::tr("Pursuit"), baselineText(doc, doc.flights().pursuit));
    rows.emplace_back(ResultText::tr("Straight track"), baselineText(doc, doc.flights().straightTrack));
    if (!doc.extraSolutions().empty()) {
        int solved = 0;
        for (const StartSolution& e : doc.extraSolutions())
            solved += e.solution ? 1 : 0;
        rows.emplace_back(ResultText::tr("Other starts"), ResultText::tr("%1 of %2 solved").arg(solved).arg(doc.extraSolutions().size()));
    }
    return rows;
}

std::vector<std::pair<QString, QString>> resultRows(const ScenarioDocument& doc)
{
    std::vector<std::pair<QString, QString>> rows = scenarioRows(doc);
    for (auto& row : solutionRows(doc))
        rows.push_back(std::move(row));
    return rows;
}

bool isKeyRow(const QString& name) { return name == ResultText::tr("T") || name == ResultText::tr("Status"); }

QString resultSummary(const ScenarioDocument& doc)
{
    QStringList lines;
    for (const auto& [name, value] : resultRows(doc))
        lines << QStringLiteral("%1: %2").arg(name, value);
    return lines.join(QLatin1Char('\n'));
}

} // namespace zermelo::model
