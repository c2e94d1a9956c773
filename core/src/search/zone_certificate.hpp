// The certificate of the search round no-fly zones: the front's cell argument carried over to
// every fan the search scanned, so that no path round the zones beats the search's best arrival
// (core/MATH.md § The certificate round the zones). Not part of the public API.
#pragma once

#include "search/zone_search.hpp"

#include "zermelo/base/scenario.hpp"

#include <atomic>
#include <cstdint>
#include <vector>

namespace zermelo::detail {

/// The certificate's work: past a bound it stops, and the answer is not certified.
struct ZoneCertificateBudget {
    int rays = 40000;                 ///< rays of the fans, with their Jacobi fields
    std::int64_t steps = 8'000'000;   ///< their integration steps, and those of the Newton shots
    int newton = 4000;                ///< Newton solves of events
    long long cells = 60'000'000;     ///< cells judged
    int maxSlabs = 1024;              ///< time samples of one fan at most
};

/// Why a certificate failed (None: it holds).
enum class ZoneCertificateGap {
    None,
    TimeVarying,      ///< the wind changes with time (the fans of boundary flights are not time shifts)
    TargetOnRim,      ///< B lies on a zone's boundary
    SearchIncomplete, ///< the search was cut by its budget: not every source that could beat its best was scanned
    Unresolved,       ///< a cell that could hold an event was neither excluded nor explained by a root
    Missed,           ///< an event the search did not follow: a faster arrival, a corner or a boundary reached earlier
    Budget,           ///< the certificate's own budget ran out
    Failed            ///< a ray could not be integrated (a singular wind)
};

struct ZoneCertificate {
    bool certified = false;
    ZoneCertificateGap gap = ZoneCertificateGap::Unresolved;
    double best = 0.0;   ///< the search's best time (h): certified, no path round the zones is faster
    int fans = 0;        ///< fans checked
    int rays = 0;        ///< rays traced
    int newton = 0;      ///< Newton solves
    int events = 0;      ///< events found (arrivals at B, corners and boundaries reached, flyable or not)
    int matched = 0;     ///< flyable events the search had (no later)
    long long cells = 0; ///< cells judged (refinements in time included)
    /// The sum of how much later than the certificate's the search had the events it matched (h):
    /// certified, no path is faster than best − slack.
    double slack = 0.0;
    std::int64_t steps = 0;
    /// Missed: the events the search did not have, to run it again with (corners, circles and
    /// edges reached; never an arrival at B), up to 32.
    std::vector<ZoneSeed> seeds;
    /// The sources whose fans were checked whole (or needed no check): a certificate of the same
    /// scenario after the search ran again with the seeds may skip them.
    std::vector<ZoneSource> checked;
    Vec2 where{kNaN, kNaN}; ///< Unresolved, Missed: where (km), for the note
    double when = kNaN;     ///< and when (h)
};

/// Certifies the best arrival `best` (h) of a valid scenario with zones, a path's time, the fastest
/// of the search's (`found`) or of another flyable path: proves that no path round the zones
/// reaches B faster, under the assumptions of core/MATH.md § The certificate round the zones.
/// `checked`: the fans an earlier certificate of the same scenario checked whole, with a best time
/// no better (ZoneCertificate::checked), skipped.
/// `cancel`, when set, stops it (Budget) at its next ray.
ZoneCertificate certifyAroundZones(const Scenario& scenario, const ZoneSearchResult& found, double best,
                                   const ZoneCertificateBudget& budget = {}, const std::vector<ZoneSource>& checked = {},
                                   const std::atomic<bool>* cancel = nullptr);

} // namespace zermelo::detail
