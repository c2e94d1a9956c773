/// What the plane view draws, computed from the document's results by pure functions: the
/// polylines (km) with their labels, the markers, the time-to-go map's colour range, the airship's
/// pose and the failure message. No widget is needed to call them; the view only draws.
#pragma once

#include "overlay_tuning.h"
#include "plane_shapes.h"
#include "scenario_document.h"

#include <zermelo/base/solution.hpp>

#include <QString>
#include <QVector>

#include <optional>
#include <vector>

namespace zermelo::model {

/// "0.171 h": a time as the plane view writes it (4 decimals below 0.1 h, else 3).
QString hoursText(double t);

/// A sampled path as a polyline in km, with its headings when asked for.
Polyline pathLine(const std::vector<PathSample>& path, const QString& label, bool headings);

/// The curves of the solutions: the optimal path (labelled "T = …", with headings), the other
/// extremals through A and B (labelled with their times and classes: "0.443 h, locally optimal",
/// "0.447 h, not locally optimal: conjugate point at t = 0.4228 h"), the optimal paths of the extra starts
/// (labelled when there are any) and the previous path while a new one is solved.
struct SolutionLines {
    QVector<Polyline> optimal, others, extras, ghost;
};
SolutionLines solutionLines(const ScenarioDocument& doc);

/// A baseline flight labelled "name: 0.259 h" or "name: never arrives"; none without a path.
QVector<Polyline> baselineLines(const std::optional<BaselineResult>& result, const QString& name);

/// The members of a family, at most about `most` of them (every k-th), unlabelled; then the
/// members of its fans round the no-fly zones, about most/6 a fan, marked diffracted (dotted).
QVector<Polyline> familyLines(const Family& family, std::size_t most = OverlayTuning{}.drawnMembers);

/// The wavefronts' segments; the longest segment of each front is labelled "t = … h". The fronts
/// of the fans round the zones follow each front's own, unlabelled and marked diffracted.
QVector<Polyline> wavefrontLines(const std::vector<Wavefront>& fronts);

/// The isochrones' segments; one label per level, on the segment nearest the view's centre right.
QVector<Polyline> isochroneLines(const MapResults& results);

/// The conjugate points of the other extremals through A and B (km): where the fan from A
/// focuses on one before it reaches B; each marked with a small × on its extremal.
QVector<QPointF> conjugatePoints(const Solution& solution);

/// The caustic's branches (the locus of first conjugate points of the fan from A), unlabelled
/// but the longest, "caustic".
QVector<Polyline> causticLines(const TheoryResults& theory);

/// The cut locus's branches, the longest labelled "cut locus".
QVector<Polyline> cutLocusLines(const TheoryResults& theory);

/// The corridor's contours, each level labelled "+1 %" (of the optimal time) once.
QVector<Polyline> corridorLines(const CorridorResults& corridor);

/// The colours of the time-to-go map span its finite times [lo, hi]; without any, finite is false
/// (no colour scale, every cell transparent) and the range is [0, 1].
struct TimeRange {
    double lo = 0.0, hi = 1.0;
    bool finite = false;
};
TimeRange timeRange(const TimeToGoMap& map);

/// The markers: the extra starts (failed ones crossed), then B, then A (drawn last, on top).
QVector<Marker> markers(const ScenarioDocument& doc);

/// The animated airship at time t of the optimal flight: position and heading interpolated
/// between the samples (the heading the short way round), and the wind there. None without a
/// path or a field.
struct AirshipPose {
    PathSample sample;
    Vec2 wind;
};
std::optional<AirshipPose> airshipAt(const ScenarioDocument& doc, double t);

/// The message over the plane when there is no path (why, in the current language), or when an
/// overlay that is switched on could not be computed; empty otherwise and while solving.
QString failureMessage(const ScenarioDocument& doc);

} // namespace zermelo::model
