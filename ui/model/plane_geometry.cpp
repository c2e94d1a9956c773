#include "plane_geometry.h"

#include "core_text.h"
#include "language.h"
#include "result_text.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace zermelo::model {

namespace {

/// The translation context of the texts the plane view shows from here.
struct PlaneText {
    Q_DECLARE_TR_FUNCTIONS(zermelo::model::PlaneGeometry)
};

QVector<QPointF> toPoints(const std::vector<PathSample>& path)
{
    QVector<QPointF> out;
    out.reserve(static_cast<qsizetype>(path.size()));
    for (const PathSample& s : path)
        out.push_back(QPointF(s.x, s.y));
    return out;
}

/// A diagnostic as a sentence of its own: its first letter a capital.
/// Each line as a polyline, the one at `labelled` (if any) carrying `label`, appended to `out`.
void appendLines(QVector<Polyline>& out, const std::vector<std::vector<Vec2>>& lines, std::size_t labelled, const QString& label)
{
    for (std::size_t k = 0; k < lines.size(); ++k) {
        Polyline line;
        line.points.reserve(static_cast<qsizetype>(lines[k].size()));
        for (const Vec2& p : lines[k])
            line.points.push_back(QPointF(p.x(), p.y()));
        if (k == labelled)
            line.label = label;
        out.push_back(std::move(line));
    }
}

/// The index of the line with the most points (0 for none).
std::size_t longestLine(const std::vector<std::vector<Vec2>>& lines)
{
    std::size_t longest = 0;
    for (std::size_t k = 0; k < lines.size(); ++k)
        if (lines[k].size() > lines[longest].size())
            longest = k;
    return longest;
}

QString sentence(QString text)
{
    if (!text.isEmpty())
        text[0] = text[0].toUpper();
    return text;
}

QString solveFailure(const Solution& sol)
{
    const QString why = diagnosticText(sol.diagnostic);
    switch (sol.status) {
    case SolveStatus::Unreachable: return PlaneText::tr("A cannot reach B: the wind is too strong.\n%1").arg(sentence(why));
    case SolveStatus::NotFound: return PlaneText::tr("No extremal from A reaches B.\n%1").arg(sentence(why));
    case SolveStatus::InvalidInput: return PlaneText::tr("Invalid scenario: %1").arg(why);
    case SolveStatus::IntegrationFailed: return PlaneText::tr("The integration failed: %1").arg(why);
    case SolveStatus::Cancelled:
    case SolveStatus::Converged: break;
    }
    return sentence(why);
}

/// An extremal other than the fastest: its time and what it is (extremalClassText; a
/// globally optimal one is a tie with the fastest, B on the cut locus of A). A comma joins them in
/// both languages.
QString otherLabel(const Extremal& e)
{
    if (e.kind == ExtremalClass::Unclassified)
        return hoursText(e.time);
    return QStringLiteral("%1, %2").arg(hoursText(e.time), extremalClassText(e));
}

/// Polylines of the branches of a caustic or a cut locus; the longest labelled.
template <class Branches>
QVector<Polyline> branchLines(const Branches& branches, const QString& label)
{
    QVector<Polyline> lines;
    std::size_t longest = branches.size();
    for (std::size_t k = 0; k < branches.size(); ++k) {
        if (branches[k].size() < 2)
            continue;
        if (longest == branches.size() || branches[k].size() > branches[longest].size())
            longest = k;
    }
    for (std::size_t k = 0; k < branches.size(); ++k) {
        if (branches[k].size() < 2)
            continue;
        Polyline line;
        line.points.reserve(static_cast<qsizetype>(branches[k].size()));
        for (const auto& p : branches[k])
            line.points.push_back(QPointF(p.position.x(), p.position.y()));
        if (k == longest)
            line.label = label;
        lines.push_back(std::move(line));
    }
    return lines;
}

} // namespace

QString hoursText(double t) { return PlaneText::tr("%1 h").arg(formatTime(t)); }

Polyline pathLine(const std::vector<PathSample>& path, const QString& label, bool headings)
{
    Polyline line;
    line.points = toPoints(path);
    if (headings)
        for (const PathSample& s : path)
            line.headings.push_back(s.beta);
    line.label = label;
    return line;
}

SolutionLines solutionLines(const ScenarioDocument& doc)
{
    SolutionLines out;
    const Solution& sol = doc.solution();
    if (sol && sol.best()) {
        out.optimal.push_back(pathLine(sol.best()->path, PlaneText::tr("T = %1").arg(hoursText(sol.travelTime)), true));
        for (std::size_t k = 1; k < sol.candidates.size(); ++k)
            out.others.push_back(pathLine(sol.candidates[k].path, otherLabel(sol.candidates[k]), false));
    }
    if (doc.solving() && !doc.stalePath().empty())
        out.ghost.push_back(pathLine(doc.stalePath(), QString(), false));
    const bool severalStarts = !doc.extraSolutions().empty();
    for (const StartSolution& e : doc.extraSolutions())
        if (e.solution && e.solution.best())
            out.extras.push_back(
                pathLine(e.solution.best()->path, severalStarts ? hoursText(e.solution.travelTime) : QString(), false));
    return out;
}

QVector<Polyline> baselineLines(const std::optional<BaselineResult>& r, const QString& name)
{
    QVector<Polyline> lines;
    if (r && r->path.size() >= 2) {
        const QString label = r->arrived ? PlaneText::tr("%1: %2").arg(name, hoursText(r->time))
                                         : PlaneText::tr("%1: never arrives").arg(name);
        lines.push_back(pathLine(r->path, label, false));
    }
    return lines;
}

QVector<Polyline> familyLines(const Family& family, std::size_t most)
{
    QVector<Polyline> lines;
    const auto& members = family.members;
    const std::size_t step = std::max<std::size_t>(1, members.size() / most);
    for (std::size_t k = 0; k < members.size(); k += step)
        lines.push_back(pathLine(members[k].path, QString(), false));
    // The fans round the zones, each thinned to about a sixth as many, dotted.
    for (const DiffractedFan& fan : family.diffracted) {
        const std::size_t every = std::max<std::size_t>(1, fan.members.size() / std::max<std::size_t>(1, most / 6));
        for (std::size_t k = 0; k < fan.members.size(); k += every) {
            lines.push_back(pathLine(fan.members[k].path, QString(), false));
            lines.back().diffracted = true;
        }
    }
    return lines;
}

QVector<Polyline> wavefrontLines(const std::vector<Wavefront>& fronts)
{
    QVector<Polyline> lines;
    for (const Wavefront& w : fronts) {
        appendLines(lines, w.segments, longestLine(w.segments), PlaneText::tr("t = %1").arg(hoursText(w.time)));
        const qsizetype first = lines.size();
        appendLines(lines, w.diffracted, w.diffracted.size(), QString());
        for (qsizetype k = first; k < lines.size(); ++k)
            lines[k].diffracted = true;
    }
    return lines;
}

QVector<Polyline> isochroneLines(const MapResults& mr)
{
    QVector<Polyline> lines;
    if (!mr.map)
        return lines;
    const Box& box = mr.map->grid.box;
    // Each level's label goes on its polyline that passes nearest the right-hand middle of the map.
    const Vec2 anchor(box.xMax - 0.3 * box.width(), box.yMin + 0.5 * box.height());
    for (const Isoline& l : mr.isochrones) {
        std::size_t labelAt = l.lines.size();
        double best = 1e300;
        for (std::size_t k = 0; k < l.lines.size(); ++k)
            for (const Vec2& p : l.lines[k]) {
                const double d = std::abs(p.y() - anchor.y()) + std::abs(p.x() - anchor.x());
                if (d < best) {
                    best = d;
                    labelAt = k;
                }
            }
        appendLines(lines, l.lines, labelAt, hoursText(l.level));
    }
    return lines;
}

QVector<QPointF> conjugatePoints(const Solution& sol)
{
    QVector<QPointF> out;
    for (std::size_t k = 1; k < sol.candidates.size(); ++k) {
        const Extremal& e = sol.candidates[k];
        if (!std::isfinite(e.conjugateTime) || e.path.size() < 2)
            continue;
        const auto next = std::lower_bound(e.path.begin(), e.path.end(), e.conjugateTime,
                                           [](const PathSample& s, double t) { return s.t < t; });
        if (next == e.path.end())
            continue;
        if (next == e.path.begin()) {
            out.push_back(QPointF(next->x, next->y));
            continue;
        }
        const PathSample& a = *(next - 1);
        const double f = next->t > a.t ? (e.conjugateTime - a.t) / (next->t - a.t) : 0.0;
        out.push_back(QPointF(a.x + f * (next->x - a.x), a.y + f * (next->y - a.y)));
    }
    return out;
}

QVector<Polyline> causticLines(const TheoryResults& theory)
{
    return theory.caustic ? branchLines(theory.caustic->branches, PlaneText::tr("caustic")) : QVector<Polyline>();
}

QVector<Polyline> cutLocusLines(const TheoryResults& theory)
{
    return theory.cutLocus ? branchLines(theory.cutLocus->branches, PlaneText::tr("cut locus")) : QVector<Polyline>();
}

QVector<Polyline> corridorLines(const CorridorResults& results)
{
    QVector<Polyline> lines;
    if (!results.corridor)
        return lines;
    for (const CorridorContour& c : results.corridor->contours)
        appendLines(lines, c.lines, longestLine(c.lines), PlaneText::tr("+%1 %").arg(QString::number(100.0 * c.fraction, 'g', 3)));
    return lines;
}

TimeRange timeRange(const TimeToGoMap& map)
{
    double lo = INFINITY, hi = -INFINITY;
    for (double v : map.values)
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    TimeRange r;
    r.finite = lo <= hi;
    if (!r.finite)
        return r;
    r.lo = lo;
    r.hi = hi > lo ? hi : lo + 1e-3 * std::max(1.0, std::abs(lo));
    return r;
}

QVector<Marker> markers(const ScenarioDocument& doc)
{
    const ScenarioState& st = doc.state();
    QVector<Marker> out;
    const auto& extras = doc.extraSolutions();
    for (std::size_t k = 0; k < st.extraStarts.size(); ++k) {
        const bool failed = k < extras.size() && !extras[k].solution;
        out.push_back({QPointF(st.extraStarts[k].x(), st.extraStarts[k].y()), QString(),
                       failed ? MarkerStyle::Failed : MarkerStyle::Extra});
    }
    out.push_back({QPointF(st.target.x(), st.target.y()), PlaneText::tr("B"), MarkerStyle::Target});
    out.push_back({QPointF(st.start.x(), st.start.y()), PlaneText::tr("A"), MarkerStyle::Start});
    return out;
}

std::optional<AirshipPose> airshipAt(const ScenarioDocument& doc, double t)
{
    const Solution& sol = doc.solution();
    if (!sol || !sol.best() || !doc.field())
        return std::nullopt;
    const auto& path = sol.best()->path;
    const double tt = std::clamp(t, 0.0, path.back().t);
    auto it = std::lower_bound(path.begin(), path.end(), tt, [](const PathSample& s, double v) { return s.t < v; });
    PathSample s = it == path.end() ? path.back() : *it;
    if (it != path.begin() && it != path.end()) {
        const PathSample& a = *(it - 1);
        const double f = (tt - a.t) / std::max(it->t - a.t, 1e-300);
        s.x = a.x + f * (it->x - a.x);
        s.y = a.y + f * (it->y - a.y);
        s.beta = a.beta + f * wrapAngleSigned(it->beta - a.beta); // the samples' β lie in [0, 2π)
    }
    s.t = tt; // the time shown, not the next sample's
    return AirshipPose{s, doc.field()->velocity(s.position(), doc.state().depart + tt)}; // the wind at its clock time
}

QString failureMessage(const ScenarioDocument& doc)
{
    QString text;
    if (!doc.field())
        text = PlaneText::tr("Invalid wind field: %1").arg(diagnosticText(doc.fieldError()));
    else if (!doc.solution() && !doc.solving())
        text = solveFailure(doc.solution());
    if (const Diagnostic& overlay = doc.overlayError()) {
        const QString line = PlaneText::tr("An overlay could not be computed: %1").arg(diagnosticText(overlay));
        text = text.isEmpty() ? line : text.trimmed() + QLatin1Char('\n') + line;
    }
    return text.trimmed();
}

} // namespace zermelo::model
