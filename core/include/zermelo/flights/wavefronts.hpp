/// Wavefronts (isochrones) of a family of extremals: where its members are at given times.
#pragma once

#include "zermelo/flights/families.hpp"

#include <vector>

namespace zermelo {

/// The points of a family at one time, in heading order. The front is broken into several
/// polylines where members stop early (at the end of their duration, the family's bounds or a
/// no-fly zone they run into: FamilyMember::stoppedByZone), where neighbours separate by more than
/// maxGap (km), and where the segment between two neighbours would enter one of Family::obstacles.
/// `diffracted` are the fronts of the family's fans round the zones (Family::diffracted), each
/// broken in the same way and kept apart from `segments`: a point of one is where its fan's
/// members are at that time, not necessarily the earliest arrival there (which parts are:
/// core/MATH.md § Fronts round the zones).
struct Wavefront {
    double time = 0.0;
    std::vector<std::vector<Vec2>> segments;
    std::vector<std::vector<Vec2>> diffracted;
    std::vector<int> diffractedZones; ///< the zone (from 1) each of `diffracted` goes round
};

/// Wavefronts of a family at the given times (each 0 ≤ τ ≤ family.duration), one per time, in order.
/// Positions are interpolated linearly in time between samples. maxGap ≤ 0 (or not finite) disables
/// the gap test. When the family goes all the way round and nothing breaks the front, it is one
/// closed polyline (the first point repeated at the end). A segment may be a single point. A time
/// that no member reaches gives a front with no segments.
std::vector<Wavefront> wavefronts(const Family& family, const std::vector<double>& times, double maxGap);

} // namespace zermelo
