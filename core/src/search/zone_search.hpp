// The search for the fastest path round no-fly zones (core/MATH.md § No-fly zones): a label-setting (A*)
// search over the sources a path can leave from (A, the zones' corners, the points of their
// boundaries), each scanned by a fan of free extremals. Not part of the public API.
#pragma once

#include "flights/boundary_flight.hpp"

#include "zermelo/base/scenario.hpp"
#include "zermelo/base/solution.hpp"
#include "zermelo/search/solver.hpp"

#include <cstdint>
#include <vector>

namespace zermelo::detail {

/// The work the search round the zones may do: it stops, with what it found, past either bound.
struct ZoneBudget {
    int rays = 60000;            ///< free extremals traced (each bisection step is one)
    std::int64_t steps = 6'000'000; ///< their integration steps
    int sources = 3000;          ///< sources scanned (A, corners, boundary arcs)
};

/// S = V + 1.5 max|w|, the wind sampled on a 21 × 21 lattice over A, B and the zones with a margin
/// (at the departure): the fastest ground speed the search and its certificate assume, so that no
/// path covers a distance d in less than d / S.
double zoneSpeedBound(const Scenario& scenario);

/// A source whose fan the search scanned (core/MATH.md § The search round the zones): A, a
/// polygon's corner, or a flight along a circle (Arc) or an edge (Edge), as the certificate of the
/// search (zone_certificate.hpp) reads it.
struct ZoneSource {
    enum class Kind { Start, Corner, Arc, Edge };
    Kind kind = Kind::Start;
    int id = -1;          ///< the search's own number of the source (a seed's parent: ZoneSeed)
    double time = 0.0;    ///< when the airship is at the source (h after the departure)
    int zone = -1;        ///< Corner, Arc, Edge: the zone
    int index = -1;       ///< Corner: the vertex (of the counter-clockwise polygon); Edge: the edge from it
    int orientation = 1;  ///< Arc: +1 counter-clockwise; Edge: +1 from the edge's first corner
    double q0 = 0.0;      ///< Arc: the entry angle (rad); Edge: the entry's distance from the first corner (km)
    Vec2 point{kNaN, kNaN};
    /// Arc, Edge: the flight, times u after `time` against positions q (angle or distance).
    BoundaryFlight flight;
    double along(double uu) const { return flight.along(uu); }
    double duration() const { return flight.duration(); }
};

/// An event the search is told of (by its certificate, which found it): the ray of parameter
/// sigma of source `parent` (ZoneSource::id), flown for t, reaches a corner of zone `zone` (vertex
/// `index`), or touches a circle (`q` the angle, `orientation` its sense) or an edge (`index`, `q`
/// the distance along it) tangentially, at `time`. The search, run again with it, takes it up when
/// it scans the parent, as if its own bisection had found it.
struct ZoneSeed {
    ZoneSource::Kind kind = ZoneSource::Kind::Corner;
    int parent = -1;
    double sigma = 0.0, t = 0.0, time = 0.0;
    int zone = -1, index = -1, orientation = 1;
    double q = 0.0;
    Vec2 point{kNaN, kNaN};
};

/// What the search found: the paths through A and B round the zones, fastest first (each with
/// its legs and samples), and the work it did.
struct ZoneSearchResult {
    std::vector<Extremal> paths;
    std::vector<ZoneSource> scanned; ///< every source whose fan was scanned, in the order of the scan
    /// The search ended because no source left could beat its best arrival (or none was left):
    /// not cut by its budget, not cancelled.
    bool complete = false;
    int rays = 0;
    std::int64_t steps = 0;
    int sources = 0;
    bool budgetCut = false; ///< a bound of ZoneBudget ended it before every source was scanned
    bool cancelled = false;
};

/// The search itself, for a valid scenario with at least one zone. `horizon` bounds the flight
/// time (h); `pathSamples` samples each returned path (0: none).
ZoneSearchResult searchAroundZones(const Scenario& scenario, double horizon, int pathSamples,
                                   const ZoneBudget& budget = {}, const std::atomic<bool>* cancel = nullptr,
                                   const std::vector<ZoneSeed>& seeds = {});

/// The least clearance (km) of a sampled path from the zones, over its samples and the chords
/// between them: negative when it enters one.
double pathClearance(const Obstacles& zones, const std::vector<PathSample>& path);

} // namespace zermelo::detail
