// The search round no-fly zones (core/MATH.md § No-fly zones).
//
// A path round the zones is a chain of free extremals, boundary arcs and corners. Every free
// extremal of it leaves a *source*: A, a polygon's corner (any heading), or a point of a zone's
// boundary (tangentially, with the heading that holds the boundary's track). The search settles
// the sources in the order of their times, like Dijkstra's algorithm: each is scanned by a fan of
// free extremals, whose rays stop where they enter a zone. Between two neighbouring rays of a fan
// it looks for
//  - the target: the rays pass B on opposite sides, so one between them passes through it;
//  - a graze: one ray enters zone k, the other passes it, so the one between them touches it: at a
//    circle or an edge tangentially (an arc along the boundary starts there, a new source), or at
//    a corner (the corner is reached, a new source),
// each found by bisection on the fan's parameter. A boundary arc is flown with the heading that
// keeps the ground track on the boundary while the wind allows it, and from each of its points a
// free extremal leaves tangentially: the arc's fan.
#include "search/zone_search.hpp"

#include "fields/field_dispatch.hpp"
#include "zermelo/numerics/dynamics.hpp"
#include "zermelo/numerics/integrate.hpp"
#include "numerics/steppers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace zermelo::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// How much looser than the fine tolerance (relative 1e-10) the fans' rays are integrated: they
/// only tell what each ray hits and how near it passes; the bisections that pin down an arrival
/// or a graze integrate at the fine tolerance.
constexpr double kScanLoosening = 100.0;

Vec2 turnLeft(const Vec2& v) { return {-v.y(), v.x()}; }
double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Golden-section search for the least value of f on [lo, hi] (`iterations` steps, each shrinking
/// the bracket by 0.618): its place and value, f taken unimodal there.
template <class F>
std::pair<double, double> goldenMinimum(const F& f, double lo, double hi, int iterations)
{
    constexpr double g = 0.6180339887498949;
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = f(x1), f2 = f(x2);
    for (int k = 0; k < iterations; ++k) {
        if (f1 < f2) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = f(x2);
        }
    }
    return f1 < f2 ? std::pair{x1, f1} : std::pair{x2, f2};
}

/// The least value of a touch: clearance from a zone (or distance from B), where and when.
struct Touch {
    double clear = kInf;
    double t = kNaN;
    Vec2 p{kNaN, kNaN};
    Vec2 v{kNaN, kNaN}; ///< ground velocity there
};

/// One free extremal of a fan, up to where it enters a zone or its time runs out.
struct Ray {
    int entered = -1;        ///< the zone it entered first (where it stops), or −1
    bool failed = false;
    double tEnd = 0.0;       ///< time flown
    Vec2 pEnd{kNaN, kNaN};   ///< where it ended (the entry into a zone, or the last point flown)
    std::vector<Touch> zone; ///< per zone: its least clearance before the stop
    Touch target;            ///< its closest approach to B
    double side = 0.0;       ///< which side of it B lies on there: cross(velocity, B − point)
    bool fine = false;       ///< integrated at the fine tolerance (else the scan's)
};

enum class SourceKind { Start, Corner, Arc, Edge };

struct Source {
    SourceKind kind = SourceKind::Start;
    double time = 0.0;  ///< when the airship is at the source (h after the departure)
    int zone = -1;
    int index = -1;     ///< Corner: the vertex; Edge: the edge (from vertex index to index + 1)
    int orientation = 1; ///< Arc: +1 counter-clockwise; Edge: +1 from the edge's first corner
    double q0 = 0.0;    ///< Arc: the entry angle; Edge: the entry's distance from the first corner
    Vec2 point{kNaN, kNaN};
    int parent = -1;    ///< the source whose ray (or, for an edge from a corner, whose corner) led here
    double parentSigma = kNaN; ///< that ray's parameter (NaN: straight from the parent corner)
    double parentT = 0.0;      ///< that ray's time to here
    BoundaryFlight flight;     ///< Arc, Edge
};

struct Candidate {
    int source = -1;
    double sigma = kNaN, t = kNaN, time = kInf, miss = kInf;
};

/// The search, for the wind's concrete class Field.
template <class Field>
class ZoneSearch {
public:
    ZoneSearch(const Scenario& sc, const Field& field, double horizon, const ZoneBudget& budget, const std::atomic<bool>* cancel,
               const std::vector<ZoneSeed>& seeds)
        : m_sc(sc), m_field(field), m_zones(sc.obstacles), m_V(sc.airspeed), m_B(sc.target), m_horizon(horizon),
          m_budget(budget), m_cancel(cancel), m_seeds(seeds)
    {
        const Vec2 A = sc.start;
        m_scale = std::max((m_B - A).norm(), 1e-9);
        m_tol = obstacleTolerance(m_zones, A, m_B);
        const Box zb = m_zones.bounds();
        double span = m_scale;
        if (zb.valid())
            span = std::max({span, zb.width(), zb.height()});
        m_delta = std::min(0.01 * m_scale, 0.004 * span);
        m_absTol = 1e-11 * std::max(m_scale, span);
        for (const auto& shape : m_zones.shapes) {
            if (const auto* p = std::get_if<PolygonZone>(&shape)) {
                std::vector<Vec2> v = counterClockwise(*p);
                std::vector<char> corner(v.size(), 0);
                const std::size_t n = v.size();
                for (std::size_t i = 0; i < n; ++i) {
                    const Vec2& a = v[(i + n - 1) % n];
                    const Vec2& b = v[i];
                    const Vec2& c = v[(i + 1) % n];
                    // Convex (a left turn on the counter-clockwise boundary) and not inside another zone.
                    corner[i] = cross2(b - a, c - b) > 0.0 && m_zones.clearance(b) > -m_tol;
                    if (corner[i])
                        for (std::size_t z = 0; z < m_zones.size(); ++z)
                            if (&m_zones.shapes[z] != &shape && shapeClearance(m_zones.shapes[z], b) < -m_tol)
                                corner[i] = 0;
                }
                m_polygons.push_back(std::move(v));
                m_corners.push_back(std::move(corner));
            } else {
                m_polygons.emplace_back();
                m_corners.emplace_back();
            }
        }
        for (std::size_t z = 0; z < m_zones.size(); ++z) {
            const auto& shape = m_zones.shapes[z];
            Bounding b;
            if (const auto* c = std::get_if<CircleZone>(&shape)) {
                b.centre = c->center;
                b.radius = c->radius;
                b.convex = true;
            } else {
                const auto& v = std::get<PolygonZone>(shape).vertices;
                b.polygon = true;
                const auto& ccw = m_polygons[z];
                const std::size_t n = ccw.size();
                b.convex = true;
                for (std::size_t i = 0; i < n; ++i)
                    if (cross2(ccw[i] - ccw[(i + n - 1) % n], ccw[(i + 1) % n] - ccw[i]) < 0.0)
                        b.convex = false;
                b.centre = Vec2::Zero();
                for (const Vec2& q : v)
                    b.centre += q / static_cast<double>(v.size());
                for (const Vec2& q : v)
                    b.radius = std::max(b.radius, (q - b.centre).norm());
            }
            m_bounding.push_back(b);
        }
        m_cornerLabel.resize(m_zones.size());
        for (std::size_t z = 0; z < m_zones.size(); ++z)
            m_cornerLabel[z].assign(m_polygons[z].size(), kInf);
        m_processedArcs.resize(m_zones.size());
        m_speedBound = zoneSpeedBound(sc);
    }

    ZoneSearchResult run(int pathSamples)
    {
        Source start;
        start.kind = SourceKind::Start;
        start.point = m_sc.start;
        push(std::move(start));
        while (!m_queue.empty() && !m_cut) {
            const auto [bound, id] = m_queue.top();
            m_queue.pop();
            if (bound >= m_best.time)
                break;
            if (++m_sourcesScanned > m_budget.sources) {
                m_cut = true;
                break;
            }
            scan(id);
            takeSeeds(id);
        }
        ZoneSearchResult out;
        out.complete = !m_cut && !m_cancelled;
        for (int id : m_scanned) {
            const Source& src = m_sources[static_cast<std::size_t>(id)];
            ZoneSource z;
            z.id = id;
            z.kind = static_cast<ZoneSource::Kind>(static_cast<int>(src.kind));
            z.time = src.time;
            z.zone = src.zone;
            z.index = src.index;
            z.orientation = src.orientation;
            z.q0 = src.q0;
            z.point = src.point;
            z.flight = BoundaryFlight(src.flight);
            out.scanned.push_back(std::move(z));
        }
        out.rays = m_rays;
        out.steps = m_steps;
        out.sources = m_sourcesScanned;
        out.budgetCut = m_cut && !m_cancelled;
        out.cancelled = m_cancelled;
        std::sort(m_found.begin(), m_found.end(), [](const Candidate& a, const Candidate& b) { return a.time < b.time; });
        std::vector<Candidate> distinct;
        for (const Candidate& c : m_found) {
            const bool dup = std::any_of(distinct.begin(), distinct.end(), [&](const Candidate& d) {
                return std::abs(d.time - c.time) <= 1e-9 * c.time;
            });
            if (!dup)
                distinct.push_back(c);
            if (distinct.size() >= 6)
                break;
        }
        for (const Candidate& c : distinct)
            out.paths.push_back(buildPath(c, pathSamples));
        return out;
    }

private:
    // --- sources -----------------------------------------------------------------------------

    int push(Source s)
    {
        m_sources.push_back(std::move(s));
        const int id = static_cast<int>(m_sources.size()) - 1;
        // A*: ordered by the time at the source plus a lower bound of the time from it to B
        // (its distance at the fastest ground speed), a consistent bound, so that a corner's
        // label is still its earliest arrival when it is taken.
        const Source& added = m_sources.back();
        m_queue.emplace(added.time + lowerBoundToTarget(added), id);
        return id;
    }

    /// A lower bound of the time from the source to B.
    double lowerBoundToTarget(const Source& s) const
    {
        double d = (s.point - m_B).norm();
        if (s.kind == SourceKind::Arc) {
            const auto& c = std::get<CircleZone>(m_zones.shapes[static_cast<std::size_t>(s.zone)]);
            d = std::max(0.0, (c.center - m_B).norm() - c.radius);
        } else if (s.kind == SourceKind::Edge) {
            const auto& v = m_polygons[static_cast<std::size_t>(s.zone)];
            const Vec2 a = v[static_cast<std::size_t>(s.index)], b = v[(static_cast<std::size_t>(s.index) + 1) % v.size()];
            const double len2 = (b - a).squaredNorm();
            const double f = len2 > 0 ? std::clamp((m_B - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
            d = (m_B - (a + f * (b - a))).norm();
        }
        return d / m_speedBound;
    }

    void scan(int id)
    {
        // push() may move the sources: copy what is needed of this one.
        const Source s = m_sources[static_cast<std::size_t>(id)];
        if (s.time + lowerBoundToTarget(s) >= m_best.time)
            return;
        switch (s.kind) {
        case SourceKind::Start:
            leaveRim(id);
            m_scanned.push_back(id);
            scanFan(id, 0.0, kTwoPi, 64, true);
            break;
        case SourceKind::Corner: {
            if (s.time > m_cornerLabel[static_cast<std::size_t>(s.zone)][static_cast<std::size_t>(s.index)] + 1e-14 * (1.0 + s.time))
                return; // a later arrival at a corner settled before
            // Along the two edges from the corner, and every heading into the free plane.
            const auto& v = m_polygons[static_cast<std::size_t>(s.zone)];
            const int n = static_cast<int>(v.size());
            const double lengthPrev = (v[static_cast<std::size_t>(s.index)] - v[static_cast<std::size_t>((s.index + n - 1) % n)]).norm();
            startEdge(id, s.zone, s.index, +1, 0.0);
            startEdge(id, s.zone, (s.index + n - 1) % n, -1, lengthPrev);
            m_scanned.push_back(id);
            scanFan(id, 0.0, kTwoPi, 40, true);
            break;
        }
        case SourceKind::Arc:
        case SourceKind::Edge: {
            if (dominated(s))
                return;
            flyBoundary(m_sources[static_cast<std::size_t>(id)]);
            m_scanned.push_back(id);
            if (s.kind == SourceKind::Arc)
                m_processedArcs[static_cast<std::size_t>(s.zone)].push_back(id);
            const BoundaryFlight f = m_sources[static_cast<std::size_t>(id)].flight;
            const double U = f.duration();
            arriveAlongBoundary(id, s, f);
            if (f.reachesCorner) {
                const int n = static_cast<int>(m_polygons[static_cast<std::size_t>(s.zone)].size());
                const int vertex = s.orientation > 0 ? (s.index + 1) % n : s.index;
                arriveAtCorner(s.zone, vertex, s.time + U, id, kNaN, U);
            }
            if (U > 0.0) {
                const int rays = s.kind == SourceKind::Arc
                    ? std::max(6, static_cast<int>(std::ceil(40.0 * std::abs(f.q.back() - f.q.front()) / kTwoPi)))
                    : 12;
                scanFan(id, 0.0, U, rays, false);
            }
            break;
        }
        }
    }

    /// The seeds whose parent is source id, taken up as the bisections take up what they find.
    void takeSeeds(int id)
    {
        for (const ZoneSeed& seed : m_seeds) {
            if (seed.parent != id || !(seed.time < m_best.time))
                continue;
            if (seed.kind == ZoneSource::Kind::Corner) {
                arriveAtCorner(seed.zone, seed.index, seed.time, id, seed.sigma, seed.t);
                continue;
            }
            Source s;
            s.kind = seed.kind == ZoneSource::Kind::Arc ? SourceKind::Arc : SourceKind::Edge;
            s.time = seed.time;
            s.zone = seed.zone;
            s.index = seed.index;
            s.orientation = seed.orientation;
            s.q0 = seed.q;
            s.point = seed.point;
            s.parent = id;
            s.parentSigma = seed.sigma;
            s.parentT = seed.t;
            push(std::move(s));
        }
    }

    /// A on a zone's rim: the flights along it both ways start at A (a ray from A cannot graze
    /// the zone it starts on), and A's fan treats the zone as its own.
    void leaveRim(int id)
    {
        const Vec2 A = m_sc.start;
        for (std::size_t z = 0; z < m_zones.size(); ++z) {
            if (std::abs(shapeClearance(m_zones.shapes[z], A)) > 1e-9 * m_scale)
                continue;
            m_startZone = static_cast<int>(z);
            if (const auto* c = std::get_if<CircleZone>(&m_zones.shapes[z])) {
                const Vec2 n = A - c->center;
                for (int orientation : {1, -1}) {
                    Source arc;
                    arc.kind = SourceKind::Arc;
                    arc.zone = static_cast<int>(z);
                    arc.orientation = orientation;
                    arc.q0 = std::atan2(n.y(), n.x());
                    arc.point = A;
                    arc.parent = id;
                    push(std::move(arc));
                }
                return;
            }
            const auto& v = m_polygons[z];
            const int count = static_cast<int>(v.size());
            for (int i = 0; i < count; ++i) {
                const Vec2 a = v[static_cast<std::size_t>(i)], b = v[static_cast<std::size_t>((i + 1) % count)];
                const double len = (b - a).norm();
                const double q = (A - a).dot(b - a) / len;
                if (std::abs(cross2((b - a) / len, A - a)) > 1e-9 * m_scale || q < -1e-9 * m_scale || q > len + 1e-9 * m_scale)
                    continue;
                const double at = std::clamp(q, 0.0, len);
                if (at < len)
                    startEdge(id, static_cast<int>(z), i, +1, at);
                if (at > 0.0)
                    startEdge(id, static_cast<int>(z), i, -1, at);
            }
            return;
        }
    }

    /// B on the boundary a flight runs along (a target on a zone's rim): the flight reaches it.
    void arriveAlongBoundary(int id, const Source& s, const BoundaryFlight& f)
    {
        if (f.q.size() < 2)
            return;
        const auto& shape = m_zones.shapes[static_cast<std::size_t>(s.zone)];
        if (std::abs(shapeClearance(shape, m_B)) > 1e-9 * m_scale)
            return;
        double ahead = 0.0, swept = std::abs(f.q.back() - f.q.front());
        if (const auto* c = std::get_if<CircleZone>(&shape)) {
            const Vec2 n = m_B - c->center;
            ahead = wrapAngle(s.orientation * (std::atan2(n.y(), n.x()) - s.q0));
        } else {
            const auto& v = m_polygons[static_cast<std::size_t>(s.zone)];
            const Vec2 a = v[static_cast<std::size_t>(s.index)], b = v[(static_cast<std::size_t>(s.index) + 1) % v.size()];
            const Vec2 e = (b - a).normalized();
            if (std::abs(cross2(e, m_B - a)) > 1e-9 * m_scale)
                return; // on another edge of the polygon
            ahead = s.orientation * ((m_B - a).dot(e) - s.q0);
            if (ahead < 0.0)
                return;
        }
        if (ahead > swept)
            return;
        double lo = 0.0, hi = f.duration();
        for (int k = 0; k < 100; ++k) {
            const double mid = 0.5 * (lo + hi);
            (std::abs(f.along(mid) - s.q0) < ahead ? lo : hi) = mid;
        }
        Candidate c;
        c.source = id;
        c.sigma = hi;
        c.t = 0.0;
        c.miss = 0.0;
        c.time = s.time + hi;
        m_found.push_back(c);
        if (c.time < m_best.time)
            m_best = c;
    }

    /// An arc or edge entry already covered, no later, by a boundary flight settled before (a
    /// later start along the same boundary arrives no earlier anywhere after it).
    bool dominated(const Source& s) const
    {
        if (s.kind != SourceKind::Arc)
            return false;
        for (int other : m_processedArcs[static_cast<std::size_t>(s.zone)]) {
            const Source& o = m_sources[static_cast<std::size_t>(other)];
            if (o.orientation != s.orientation || o.flight.q.size() < 2)
                continue;
            const double swept = std::abs(o.flight.q.back() - o.flight.q.front());
            const double ahead = wrapAngle(s.orientation * (s.q0 - o.q0));
            if (ahead > swept)
                continue;
            // The time o passes the angle: invert its monotone angle by bisection on u.
            double lo = 0.0, hi = o.flight.duration();
            for (int k = 0; k < 60; ++k) {
                const double mid = 0.5 * (lo + hi);
                if (std::abs(o.flight.along(mid) - o.q0) < ahead)
                    lo = mid;
                else
                    hi = mid;
            }
            if (o.time + hi <= s.time + 1e-12 * (1.0 + s.time))
                return true;
        }
        return false;
    }

    void startEdge(int parent, int zone, int edge, int orientation, double q0)
    {
        Source e;
        e.kind = SourceKind::Edge;
        e.time = m_sources[static_cast<std::size_t>(parent)].time;
        e.zone = zone;
        e.index = edge;
        e.orientation = orientation;
        e.q0 = q0;
        e.point = edgePoint(zone, edge, q0);
        e.parent = parent;
        push(std::move(e));
    }

    void arriveAtCorner(int zone, int vertex, double time, int parent, double sigma, double t)
    {
        double& label = m_cornerLabel[static_cast<std::size_t>(zone)][static_cast<std::size_t>(vertex)];
        if (!(time < label - 1e-14 * (1.0 + time)))
            return;
        label = time;
        Source c;
        c.kind = SourceKind::Corner;
        c.time = time;
        c.zone = zone;
        c.index = vertex;
        c.point = m_polygons[static_cast<std::size_t>(zone)][static_cast<std::size_t>(vertex)];
        c.parent = parent;
        c.parentSigma = sigma;
        c.parentT = t;
        push(std::move(c));
    }

    Vec2 edgePoint(int zone, int edge, double q) const
    {
        const auto& v = m_polygons[static_cast<std::size_t>(zone)];
        const Vec2 a = v[static_cast<std::size_t>(edge)], b = v[(static_cast<std::size_t>(edge) + 1) % v.size()];
        return a + (b - a).normalized() * q;
    }

    /// The boundary an arc or edge source flies along, in its sense.
    BoundaryPiece piece(const Source& s) const
    {
        BoundaryPiece b;
        b.orientation = s.orientation;
        if (s.kind == SourceKind::Arc) {
            const auto& c = std::get<CircleZone>(m_zones.shapes[static_cast<std::size_t>(s.zone)]);
            b.center = c.center;
            b.radius = c.radius;
            return b;
        }
        const auto& v = m_polygons[static_cast<std::size_t>(s.zone)];
        b.circle = false;
        b.a = v[static_cast<std::size_t>(s.index)];
        b.b = v[(static_cast<std::size_t>(s.index) + 1) % v.size()];
        return b;
    }

    /// The boundary point of an arc or edge source at position q and its track direction.
    void boundaryFrame(const Source& s, double q, Vec2& point, Vec2& track) const { piece(s).frame(q, point, track); }

    /// The ground speed along the track at a boundary point at clock time t (≤ 0: not flyable).
    double trackSpeed(const Vec2& p, const Vec2& track, double clock) const
    {
        const Vec2 w = m_field.velocity(p, clock);
        const double cross = w.dot(turnLeft(track));
        if (!(std::abs(cross) < m_V))
            return -1.0;
        return trackGroundSpeed(m_V, w.dot(track), cross);
    }

    /// Flies an arc or edge source along its boundary (classical Runge–Kutta in time, steps of at
    /// most 1/720 of a turn or 1/200 of the edge) until the wind no longer allows the track, the
    /// boundary enters another zone, the circle is closed, the edge's corner is reached, or the
    /// time runs out.
    void flyBoundary(Source& s)
    {
        const double tMax = std::min(m_best.time, m_horizon) - s.time;
        const auto speed = [&](const Vec2& p, const Vec2& track, double u) {
            const double g = trackSpeed(p, track, m_sc.depart + s.time + u);
            return g > 1e-9 * m_V ? g : kNaN;
        };
        const auto blocked = [&](const Vec2& p) {
            for (std::size_t z = 0; z < m_zones.size(); ++z)
                if (static_cast<int>(z) != s.zone && shapeClearance(m_zones.shapes[z], p) < -m_tol)
                    return true;
            return false;
        };
        s.flight = detail::flyBoundary(piece(s), s.q0, tMax, speed, blocked);
    }

    // --- fans ----------------------------------------------------------------------------------

    /// The start of the ray of parameter sigma of a source: point, heading, clock (h after the
    /// departure).
    bool rayStart(const Source& s, double sigma, Vec2& p, double& beta, double& t0) const
    {
        if (s.kind == SourceKind::Start || s.kind == SourceKind::Corner) {
            p = s.point;
            beta = sigma;
            t0 = s.time;
            return true;
        }
        const double q = s.flight.along(sigma);
        Vec2 track;
        boundaryFrame(s, q, p, track);
        t0 = s.time + sigma;
        const Vec2 w = m_field.velocity(p, m_sc.depart + t0);
        const Vec2 n = turnLeft(track);
        const double cross = w.dot(n);
        if (!(std::abs(cross) < m_V))
            return false;
        const Vec2 air = trackAirVelocity(m_V, cross, track, n);
        beta = std::atan2(air.y(), air.x());
        return true;
    }

    struct FanRay {
        double sigma;
        Ray ray;
    };

    /// The ray of parameter sigma of a source: at the scan's tolerance for the fans and their
    /// refinement, at the fine one (`fine`) for the bisections that find an arrival or a graze.
    Ray traceAt(const Source& s, double sigma, int own, bool fine = false)
    {
        Vec2 p;
        double beta = 0.0, t0 = 0.0;
        if (!rayStart(s, sigma, p, beta, t0)) {
            Ray r;
            r.failed = true;
            r.zone.assign(m_zones.size(), Touch{});
            return r;
        }
        return trace(p, beta, t0, std::min(m_best.time, m_horizon) - t0, own, fine);
    }

    /// Scans the fan of a source over sigma in [lo, hi] (periodic for headings): rays, refinement
    /// where neighbours may hide a graze or an arrival, then bisection of every change.
    void scanFan(int id, double lo, double hi, int count, bool periodic)
    {
        const Source s = m_sources[static_cast<std::size_t>(id)]; // a copy: push() may reallocate
        const int own = s.kind == SourceKind::Start ? m_startZone : s.zone;
        std::vector<FanRay> fan;
        const int n = periodic ? count : count + 1;
        for (int k = 0; k < n; ++k) {
            const double sigma = lo + (hi - lo) * k / count;
            fan.push_back({sigma, traceAt(s, sigma, own)});
            if (m_cut)
                return;
        }
        if (periodic)
            fan.push_back({hi, fan.front().ray});
        const double range = hi - lo;
        // Refinement: halve an interval while its neighbours differ in what they hit (down to
        // 2^-10 of the range), or come closer to a zone or to B than they are apart (down to 2^-20).
        for (std::size_t i = 0; i + 1 < fan.size() && !m_cut;) {
            const FanRay& a = fan[i];
            const FanRay& b = fan[i + 1];
            const double width = b.sigma - a.sigma;
            bool split = false;
            if (a.ray.entered != b.ray.entered && width > range * 0x1p-10)
                split = true;
            if (!split && width > range * 0x1p-20) {
                for (std::size_t z = 0; z < m_zones.size() && !split; ++z) {
                    if (a.ray.entered == static_cast<int>(z) || b.ray.entered == static_cast<int>(z))
                        continue;
                    const Touch& ta = a.ray.zone[z];
                    const Touch& tb = b.ray.zone[z];
                    if (std::isfinite(ta.clear) && std::isfinite(tb.clear)
                        && std::min(ta.clear, tb.clear) < (ta.p - tb.p).norm())
                        split = true;
                }
                const Touch& ta = a.ray.target;
                const Touch& tb = b.ray.target;
                if (!split && std::isfinite(ta.clear) && std::isfinite(tb.clear) && a.ray.side * b.ray.side > 0.0
                    && std::min(ta.clear, tb.clear) < (ta.p - tb.p).norm())
                    split = true;
            }
            if (split) {
                const double mid = 0.5 * (a.sigma + b.sigma);
                Ray r = traceAt(s, mid, own);
                fan.insert(fan.begin() + static_cast<std::ptrdiff_t>(i) + 1, FanRay{mid, std::move(r)});
                continue; // look at the left half again
            }
            ++i;
        }
        // Bisection of every change between neighbours.
        for (std::size_t i = 0; i + 1 < fan.size() && !m_cut; ++i) {
            const FanRay& a = fan[i];
            const FanRay& b = fan[i + 1];
            if (a.ray.failed || b.ray.failed)
                continue;
            for (std::size_t z = 0; z < m_zones.size(); ++z) {
                const bool inA = a.ray.entered == static_cast<int>(z), inB = b.ray.entered == static_cast<int>(z);
                if (inA == inB)
                    continue;
                // A graze that cannot lead to B before the best arrival (or the horizon) is not
                // worth finding: between the entering ray's stop and the passing ray's touch, the
                // graze is no earlier, and no nearer B, than they are less the distance between them.
                const FanRay& rin = inA ? a : b;
                const FanRay& rout = inA ? b : a;
                const Touch& near = rout.ray.zone[z];
                if (isFinite(near.p) && isFinite(rin.ray.pEnd)) {
                    const double gap = (near.p - rin.ray.pEnd).norm();
                    const double start = s.time + (s.kind == SourceKind::Arc || s.kind == SourceKind::Edge ? std::min(a.sigma, b.sigma) : 0.0);
                    const double reach = std::max(0.0, std::min((near.p - m_B).norm(), (rin.ray.pEnd - m_B).norm()) - gap);
                    if (start + std::min(near.t, rin.ray.tEnd) - gap / m_speedBound + reach / m_speedBound >= std::min(m_best.time, m_horizon))
                        continue;
                }
                graze(id, s, own, static_cast<int>(z), inA ? a : b, inA ? b : a);
            }
            const Touch& ta = a.ray.target;
            const Touch& tb = b.ray.target;
            if (a.ray.side * b.ray.side < 0.0 && std::isfinite(ta.clear) && std::isfinite(tb.clear)
                && std::min(ta.clear, tb.clear) < (ta.p - tb.p).norm() + 1e-3 * m_scale)
                arrival(id, s, own, a, b);
        }
    }

    /// Between a ray that enters zone z and one that does not: the ray that touches z.
    void graze(int id, const Source& s, int own, int z, FanRay in, FanRay out)
    {
        // The clearance of the rays that pass z falls about linearly to 0 at the grazing ray: a
        // secant step through the last two of them, kept inside the bracket, and halving where
        // there are not two yet or the last secant step overshot into z, until the passing ray is
        // within 1e-11 |AB| of z.
        // A passing ray that still has no touch of z once the bracket has been cut 16 times (a
        // ray from z's own boundary that does not come back near it, or one that stops at
        // another zone first) is not closing in on a touch of z: the change is not one, and the
        // final test below would say so after all 60 steps.
        const std::size_t zi = static_cast<std::size_t>(z);
        double prevSigma = kNaN, prevClear = kNaN;
        bool overshot = false;
        for (int k = 0; k < 60 && !m_cut; ++k) {
            const double clear = out.ray.zone[zi].clear;
            if ((clear <= 1e-11 * m_scale && out.ray.fine) || std::abs(in.sigma - out.sigma) <= 1e-15 * (1.0 + std::abs(out.sigma)))
                break;
            if (k == 16 && !std::isfinite(clear))
                return;
            double next = 0.5 * (in.sigma + out.sigma);
            bool bySecant = false;
            if (!overshot && std::isfinite(prevClear) && std::isfinite(clear) && prevClear != clear) {
                const double secant = out.sigma - clear * (out.sigma - prevSigma) / (clear - prevClear);
                const double lo = std::min(in.sigma, out.sigma), hi = std::max(in.sigma, out.sigma);
                const double margin = 1e-3 * (hi - lo);
                if (secant > lo + margin && secant < hi - margin) {
                    next = secant;
                    bySecant = true;
                }
            }
            FanRay m{next, traceAt(s, next, own, true)};
            if (m.ray.failed)
                return;
            overshot = bySecant && m.ray.entered == z;
            if (m.ray.entered == z) {
                in = std::move(m);
            } else {
                prevSigma = out.sigma;
                prevClear = clear;
                out = std::move(m);
            }
        }
        if (!out.ray.fine) {
            // The passing ray is still the fan's: its touch again at the fine tolerance.
            out.ray = traceAt(s, out.sigma, own, true);
            if (out.ray.failed || out.ray.entered == z)
                return;
        }
        const Touch& touch = out.ray.zone[static_cast<std::size_t>(z)];
        if (!std::isfinite(touch.clear) || std::abs(touch.clear) > 1e-6 * m_scale || !isFinite(touch.p))
            return; // the change was not a touch of z (the ray stopped at another zone first)
        const double time = s.time + (s.kind == SourceKind::Arc || s.kind == SourceKind::Edge ? out.sigma : 0.0) + touch.t;
        if (time >= m_best.time || (touch.t <= 1e-12 * m_scale / m_V && z == own))
            return;
        // Not on another zone's boundary or inside it (a re-entrant corner of the union).
        for (std::size_t o = 0; o < m_zones.size(); ++o)
            if (static_cast<int>(o) != z && shapeClearance(m_zones.shapes[o], touch.p) < 1e-7 * m_scale)
                return;
        const Vec2 dir = touch.v.normalized();
        const auto& shape = m_zones.shapes[static_cast<std::size_t>(z)];
        if (const auto* c = std::get_if<CircleZone>(&shape)) {
            const Vec2 n = (touch.p - c->center).normalized();
            if (std::abs(dir.dot(n)) > 1e-3)
                return;
            Source arc;
            arc.kind = SourceKind::Arc;
            arc.time = time;
            arc.zone = z;
            arc.orientation = cross2(n, dir) > 0.0 ? 1 : -1;
            arc.q0 = std::atan2(n.y(), n.x());
            arc.point = c->center + c->radius * n;
            arc.parent = id;
            arc.parentSigma = out.sigma;
            arc.parentT = touch.t;
            push(std::move(arc));
            return;
        }
        const auto& v = m_polygons[static_cast<std::size_t>(z)];
        const std::size_t n = v.size();
        std::size_t nearest = 0;
        for (std::size_t i = 1; i < n; ++i)
            if ((v[i] - touch.p).norm() < (v[nearest] - touch.p).norm())
                nearest = i;
        if ((v[nearest] - touch.p).norm() <= 1e-6 * m_scale) {
            if (m_corners[static_cast<std::size_t>(z)][nearest])
                arriveAtCorner(z, static_cast<int>(nearest), time, id, out.sigma, touch.t);
            return;
        }
        // Tangent to an edge inside it: the flight along the edge starts there.
        double bestDist = kInf;
        std::size_t edge = 0;
        double q = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const Vec2 a = v[i], b = v[(i + 1) % n];
            const double len = (b - a).norm();
            const double f = std::clamp((touch.p - a).dot(b - a) / (len * len), 0.0, 1.0);
            const double d = (touch.p - (a + f * (b - a))).norm();
            if (d < bestDist) {
                bestDist = d;
                edge = i;
                q = f * len;
            }
        }
        const Vec2 e = (v[(edge + 1) % n] - v[edge]).normalized();
        if (std::abs(dir.dot(turnLeft(e))) > 1e-3)
            return;
        Source ed;
        ed.kind = SourceKind::Edge;
        ed.time = time;
        ed.zone = z;
        ed.index = static_cast<int>(edge);
        ed.orientation = dir.dot(e) > 0.0 ? 1 : -1;
        ed.q0 = q;
        ed.point = edgePoint(z, static_cast<int>(edge), q);
        ed.parent = id;
        ed.parentSigma = out.sigma;
        ed.parentT = touch.t;
        push(std::move(ed));
    }

    /// Between two rays passing B on opposite sides: the ray through B.
    void arrival(int id, const Source& s, int own, FanRay a, FanRay b)
    {
        // The signed miss (the distance, signed by the side B lies on) is smooth and changes sign
        // at the ray through B: the Illinois variant of regula falsi, with halving where a step
        // lands far from both ends (the closest approach jumped elsewhere on the ray).
        const auto signedMiss = [](const FanRay& r) { return r.ray.side > 0.0 ? r.ray.target.clear : -r.ray.target.clear; };
        double fa = signedMiss(a), fb = signedMiss(b);
        for (int k = 0; k < 60 && !m_cut; ++k) {
            const FanRay& closer = a.ray.target.clear < b.ray.target.clear ? a : b;
            if ((closer.ray.target.clear <= 1e-11 * m_scale && closer.ray.fine)
                || std::abs(a.sigma - b.sigma) <= 1e-16 * (1.0 + std::abs(a.sigma)))
                break;
            double next = b.sigma - fb * (b.sigma - a.sigma) / (fb - fa);
            const double lo = std::min(a.sigma, b.sigma), hi = std::max(a.sigma, b.sigma);
            if (!(next > lo && next < hi) || k % 4 == 3)
                next = 0.5 * (a.sigma + b.sigma);
            FanRay m{next, traceAt(s, next, own, true)};
            if (m.ray.failed || !std::isfinite(m.ray.target.clear))
                return;
            const double fm = signedMiss(m);
            if ((fm > 0.0) == (fb > 0.0)) {
                fa *= 0.5; // Illinois: the end kept is weighted down
            } else {
                a = std::move(b);
                fa = fb;
            }
            b = std::move(m);
            fb = fm;
        }
        if (b.ray.target.clear < a.ray.target.clear)
            std::swap(a, b);
        if (!a.ray.fine) {
            // The closest ray is still the fan's: its approach again at the fine tolerance.
            a.ray = traceAt(s, a.sigma, own, true);
            if (a.ray.failed)
                return;
        }
        const Touch& t = a.ray.target;
        if (!(t.clear <= 1e-8 * m_scale))
            return;
        Candidate c;
        c.source = id;
        c.sigma = a.sigma;
        c.t = t.t;
        c.miss = t.clear;
        c.time = s.time + (s.kind == SourceKind::Arc || s.kind == SourceKind::Edge ? a.sigma : 0.0) + t.t;
        m_found.push_back(c);
        if (c.time < m_best.time)
            m_best = c;
    }

    // --- rays --------------------------------------------------------------------------------

    /// The clearance from zone z, exact within 4 m_delta of it; farther from a polygon, the
    /// distance from its bounding circle, a lower bound (cheaper than every edge's distance).
    double clearance(std::size_t z, const Vec2& p) const
    {
        const Bounding& b = m_bounding[z];
        const double far = (p - b.centre).norm() - b.radius;
        if (b.polygon && far > 4.0 * m_delta)
            return far;
        return b.polygon ? shapeClearance(m_zones.shapes[z], p) : far;
    }

    /// Whether the least clearance from zone z over the piece [ta, tb] of a ray is at an end of
    /// it, so that the golden section (which takes the clearance unimodal there) would find no
    /// lower value: the distance from a circle or a convex polygon is convex along a line, so on a
    /// piece this short it is unimodal, and then falling just before tb (or rising just after ta)
    /// puts its least value at that end. The probes lie within the golden section's own final
    /// bracket (0.618^40 of the piece) of the end. A polygon that is not convex is left to the
    /// golden section.
    template <class ClearanceAt>
    bool monotoneInPiece(std::size_t z, double ta, double tb, double ca, double cb, const ClearanceAt& clearanceAt) const
    {
        if (!m_bounding[z].convex)
            return false;
        const double eps = 1e-9 * (tb - ta);
        if (cb <= ca)
            return clearanceAt(z, tb - eps) > cb;
        return clearanceAt(z, ta + eps) > ca;
    }

    /// Traces the free extremal from p0 at heading beta0, leaving at t0 (h after the departure),
    /// for `duration`, stopping where it enters a zone. Along it the least clearance from each zone
    /// and the closest approach to B are refined by golden section on the dense output wherever
    /// the samples allow a value below what is known. `own` is the zone the ray starts on: its
    /// clearance counts only once the ray is away from it. `fine`: at the relative tolerance
    /// 1e-10, else at the scan's 1e-8.
    Ray trace(const Vec2& p0, double beta0, double t0, double duration, int own, bool fine)
    {
        Ray r;
        r.fine = fine;
        r.zone.assign(m_zones.size(), Touch{});
        if (!(duration > 0.0))
            return r;
        if (++m_rays > m_budget.rays || (m_cancel && m_cancel->load(std::memory_order_relaxed))) {
            m_cancelled = m_cancel && m_cancel->load(std::memory_order_relaxed);
            m_cut = true;
            r.failed = true;
            return r;
        }
        const HeadingVectorRhs<Field> rhs{&m_field, m_V, 1.0, m_sc.depart + t0};
        auto stepper = fine ? denseDopri5(m_absTol, 1e-10) : denseDopri5(kScanLoosening * m_absTol, kScanLoosening * 1e-10);
        HeadingVectorState x{p0.x(), p0.y(), std::cos(beta0), std::sin(beta0)};
        const double speed = m_V + m_field.velocity(p0, m_sc.depart + t0).norm();
        stepper.initialize(x, 0.0, std::min(duration / 16.0, m_delta / speed));
        bool away = own < 0;
        double tPrev = 0.0;
        Vec2 pPrev = p0;
        HeadingVectorState y{};
        // The position at t, and (for a touch) the ground velocity there.
        const auto place = [&](double t) {
            stepper.calc_state(t, y);
            return Vec2(y[0], y[1]);
        };
        const auto at = [&](double t, Vec2& p, Vec2& v) {
            p = place(t);
            const double inv = 1.0 / std::sqrt(y[2] * y[2] + y[3] * y[3]);
            v = m_V * Vec2(y[2] * inv, y[3] * inv) + m_field.velocity(p, m_sc.depart + t0 + t);
        };
        const auto clearanceAt = [&](std::size_t z, double t) { return clearance(z, place(t)); };
        std::vector<double> cPrev(m_zones.size());
        for (std::size_t z = 0; z < m_zones.size(); ++z)
            cPrev[z] = clearance(z, p0);
        double dPrev = (p0 - m_B).norm();
        std::int64_t steps = 0;
        // A touch keeps its clearance and time as it improves; its point and velocity are found
        // once, before the stepper leaves the step that holds it (the wind's evaluation is the
        // costly part, and a touch improves on most pieces while the ray closes in).
        m_pendingTouch.assign(m_zones.size(), 0);
        bool pendingTarget = false;
        const auto resolveTouches = [&] {
            for (std::size_t z = 0; z < m_zones.size(); ++z)
                if (m_pendingTouch[z]) {
                    m_pendingTouch[z] = 0;
                    Touch& t = r.zone[z];
                    if (std::isfinite(t.clear))
                        at(t.t, t.p, t.v);
                }
            if (pendingTarget) {
                pendingTarget = false;
                Touch& t = r.target;
                at(t.t, t.p, t.v);
                r.side = cross2(t.v, m_B - t.p);
            }
        };
        while (tPrev < duration) {
            resolveTouches();
            // Too far from B to reach it before the horizon by any path, through a zone's
            // boundary or not: nothing after this can matter.
            if (dPrev > m_speedBound * (duration - tPrev))
                break;
            if (++steps > 200000 || ++m_steps > m_budget.steps) {
                if (m_steps > m_budget.steps)
                    m_cut = true;
                r.failed = true;
                break;
            }
            double t1;
            try {
                t1 = stepper.do_step(rhs).second;
            } catch (const std::exception&) {
                r.failed = true;
                break;
            }
            const auto& cur = stepper.current_state();
            if (!std::all_of(cur.begin(), cur.end(), [](double v) { return std::isfinite(v); })) {
                r.failed = true;
                break;
            }
            const double tEnd = std::min(t1, duration);
            const Vec2 pEnd = place(tEnd);
            // Pieces of at most m_delta, or of half the distance to the nearest zone or to B
            // where that is more (clearance is 1-Lipschitz: nothing is missed in between), that
            // distance taken again at the start of every piece: a long step that closes in on a
            // zone is cut finer as it comes nearer.
            const double chord = (pEnd - pPrev).norm();
            bool stopped = false;
            double ta = tPrev;
            for (int i = 1; ta < tEnd && !stopped; ++i) {
                double nearest = dPrev;
                for (double c : cPrev)
                    nearest = std::min(nearest, std::abs(c));
                const double piece = std::max(m_delta, 0.5 * nearest);
                const double left = chord * (tEnd - ta) / (tEnd - tPrev);
                const int m = i >= 256 ? 1 : std::clamp(static_cast<int>(std::ceil(left / piece)), 1, 256);
                const double tb = m == 1 ? tEnd : ta + (tEnd - ta) / m;
                const Vec2 pb = place(tb);
                const double len = 1.01 * (pb - pPrev).norm() + 1e-15;
                // Zones: the earliest entry in this piece, and the least clearances.
                double entry = kInf;
                int entryZone = -1;
                for (std::size_t z = 0; z < m_zones.size(); ++z) {
                    const double cb = clearance(z, pb);
                    const bool mine = static_cast<int>(z) == own;
                    double lowest = std::min(cPrev[z], cb);
                    double tLow = cPrev[z] < cb ? ta : tb;
                    const double bound = 0.5 * (cPrev[z] + cb - len);
                    const Touch& known = r.zone[z];
                    if (bound < 2.0 * m_delta && (bound < known.clear || bound < m_tol)
                        && !monotoneInPiece(z, ta, tb, cPrev[z], cb, clearanceAt)) {
                        const auto [tm, fm] = goldenMinimum([&](double t) { return clearanceAt(z, t); }, ta, tb, 40);
                        if (fm < lowest) {
                            lowest = fm;
                            tLow = tm;
                        }
                    }
                    if (lowest < -(mine ? 10.0 : 1.0) * m_tol) {
                        // Entered: the crossing of the boundary, by bisection before tLow.
                        double lo = ta, hi = tLow;
                        if (clearanceAt(z, lo) < 0.0)
                            hi = lo;
                        else
                            for (int k = 0; k < 60; ++k) {
                                const double mid = 0.5 * (lo + hi);
                                if (mid <= lo || mid >= hi)
                                    break; // neighbouring doubles: nothing left to halve
                                (clearanceAt(z, mid) < 0.0 ? hi : lo) = mid;
                            }
                        if (hi < entry) {
                            entry = hi;
                            entryZone = static_cast<int>(z);
                        }
                        continue;
                    }
                    if (!away && mine && lowest > 1e-3 * m_scale)
                        away = true;
                    if ((!mine || (away && lowest < 1e-3 * m_scale)) && lowest < known.clear) {
                        Touch t;
                        t.clear = lowest;
                        t.t = tLow;
                        r.zone[z] = t;
                        m_pendingTouch[z] = 1;
                    }
                    cPrev[z] = cb;
                }
                double pieceEnd = tb;
                if (entryZone >= 0) {
                    r.entered = entryZone;
                    pieceEnd = entry;
                    stopped = true;
                    // Touches after the entry do not count.
                    for (std::size_t z = 0; z < m_zones.size(); ++z)
                        if (r.zone[z].t > entry)
                            r.zone[z] = Touch{};
                }
                // B: the closest approach in this piece (up to the stop).
                {
                    const Vec2 pe = place(pieceEnd);
                    const double de = (pe - m_B).norm();
                    const double bound = 0.5 * (dPrev + de - 1.01 * (pe - pPrev).norm());
                    double best = std::min(dPrev, de);
                    double tBest = dPrev < de ? ta : pieceEnd;
                    if (bound < 2.0 * m_delta && bound < r.target.clear) {
                        const auto [tm, fm] = goldenMinimum([&](double t) { return (place(t) - m_B).norm(); }, ta, pieceEnd, 50);
                        if (fm < best) {
                            best = fm;
                            tBest = tm;
                        }
                    }
                    if (best < r.target.clear) {
                        Touch t;
                        t.clear = best;
                        t.t = tBest;
                        r.target = t;
                        pendingTarget = true;
                    }
                    dPrev = de;
                }
                pPrev = pb;
                r.tEnd = pieceEnd;
                if (stopped) {
                    r.pEnd = place(pieceEnd);
                } else {
                    r.pEnd = pb;
                }
                ta = tb;
            }
            if (stopped)
                break;
            tPrev = tEnd;
        }
        resolveTouches();
        return r;
    }

    // --- the path ------------------------------------------------------------------------------

    /// The samples of a free leg: the ray of a source at sigma up to time t.
    void freeLeg(const Source& s, double sigma, double t, std::vector<PathSample>& path)
    {
        Vec2 p;
        double beta = 0.0, t0 = 0.0;
        if (!rayStart(s, sigma, p, beta, t0) || !(t > 0.0))
            return;
        IntegrationOptions o;
        o.duration = t;
        o.tolerances = Tolerances{1e-12, 1e-13, 200000};
        o.samples = std::max(8, static_cast<int>(std::ceil(200.0 * t / std::max(m_best.time, 1e-12))));
        o.clock = m_sc.depart + t0;
        const IntegratedPath ip = integrateExtremal(m_field, m_V, p, beta, 1.0, o);
        for (const PathSample& q : ip.path)
            path.push_back({t0 + q.t, q.x, q.y, q.beta});
    }

    void boundaryLeg(const Source& s, double uEnd, std::vector<PathSample>& path)
    {
        const int n = std::max(2, static_cast<int>(std::ceil(100.0 * uEnd / std::max(m_best.time, 1e-12))));
        for (int k = 0; k <= n; ++k) {
            const double u = uEnd * k / n;
            Vec2 p, track;
            boundaryFrame(s, s.flight.along(u), p, track);
            const Vec2 w = m_field.velocity(p, m_sc.depart + s.time + u);
            const Vec2 nrm = turnLeft(track);
            const Vec2 air = trackAirVelocity(m_V, w.dot(nrm), track, nrm);
            path.push_back({s.time + u, p.x(), p.y(), std::atan2(air.y(), air.x())});
        }
    }

    Extremal buildPath(const Candidate& c, int samples)
    {
        // The chain of sources back to A.
        struct Link {
            int source;
            double sigma, t; ///< the free leg from it: its ray's parameter and duration
        };
        std::vector<Link> chain{{c.source, c.sigma, c.t}};
        for (int id = c.source; m_sources[static_cast<std::size_t>(id)].parent >= 0;) {
            const Source& s = m_sources[static_cast<std::size_t>(id)];
            chain.push_back({s.parent, s.parentSigma, s.parentT});
            id = s.parent;
        }
        std::reverse(chain.begin(), chain.end());
        Extremal e;
        e.time = c.time;
        e.miss = c.miss;
        std::vector<PathSample> path;
        for (const Link& l : chain) {
            const Source& s = m_sources[static_cast<std::size_t>(l.source)];
            const bool boundary = s.kind == SourceKind::Arc || s.kind == SourceKind::Edge;
            if (s.kind == SourceKind::Corner)
                e.legs.push_back({PathLeg::Kind::Corner, s.zone, s.time, s.time});
            double tFree = s.time;
            if (boundary) {
                // From the entry along the boundary to where the free leg leaves it (or, for an
                // edge flown to its corner, the whole edge).
                const double uEnd = std::isnan(l.sigma) ? l.t : l.sigma;
                if (uEnd > 0.0) {
                    e.legs.push_back({PathLeg::Kind::Boundary, s.zone, s.time, s.time + uEnd});
                    if (samples > 0)
                        boundaryLeg(s, uEnd, path);
                }
                tFree = s.time + uEnd;
                if (std::isnan(l.sigma))
                    continue; // the edge led straight to a corner
            }
            if (std::isnan(l.sigma))
                continue; // an edge started at its corner: no free leg
            if (l.t > 0.0) {
                e.legs.push_back({PathLeg::Kind::Free, -1, tFree, tFree + l.t});
                if (samples > 0)
                    freeLeg(s, l.sigma, l.t, path);
            }
        }
        // Samples: sorted by time, duplicates at the joins dropped.
        std::vector<PathSample> clean;
        for (const PathSample& p : path)
            if (clean.empty() || p.t > clean.back().t + 1e-15 * (1.0 + p.t))
                clean.push_back(p);
        e.path = std::move(clean);
        if (!e.path.empty()) {
            e.headingStart = wrapAngle(e.path.front().beta);
            e.headingEnd = wrapAngle(e.path.back().beta);
        }
        return e;
    }

    const Scenario& m_sc;
    const Field& m_field;
    const Obstacles& m_zones;
    double m_V;
    Vec2 m_B;
    double m_horizon;
    ZoneBudget m_budget;
    const std::atomic<bool>* m_cancel;
    double m_scale = 1.0, m_tol = 0.0, m_delta = 0.01, m_absTol = 1e-11, m_speedBound = 1.0;
    struct Bounding {
        Vec2 centre{0.0, 0.0};
        double radius = 0.0;
        bool polygon = false;
        bool convex = false; ///< a circle or a convex polygon: its distance is convex along a line
    };
    std::vector<Bounding> m_bounding; ///< each zone's circle: itself, or the one round the polygon
    std::vector<char> m_pendingTouch; ///< trace's: the touches whose point and velocity are still to be found
    std::vector<std::vector<Vec2>> m_polygons;
    std::vector<std::vector<char>> m_corners;
    std::vector<std::vector<double>> m_cornerLabel;
    std::vector<std::vector<int>> m_processedArcs;
    std::vector<Source> m_sources;
    std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> m_queue;
    std::vector<Candidate> m_found;
    std::vector<int> m_scanned; ///< the sources whose fans were scanned, in order
    std::vector<ZoneSeed> m_seeds;
    Candidate m_best;
    int m_rays = 0;
    std::int64_t m_steps = 0;
    int m_sourcesScanned = 0;
    int m_startZone = -1; ///< the zone whose rim A lies on, or −1
    bool m_cut = false, m_cancelled = false;
};

} // namespace

double zoneSpeedBound(const Scenario& sc)
{
    // The wind sampled over the zones, A and B with a margin, times 1.5.
    const Vec2 A = sc.start, B = sc.target;
    const Box zb = sc.obstacles.bounds();
    Box box{std::min(A.x(), B.x()), std::max(A.x(), B.x()), std::min(A.y(), B.y()), std::max(A.y(), B.y())};
    if (zb.valid())
        box = Box{std::min(box.xMin, zb.xMin), std::max(box.xMax, zb.xMax), std::min(box.yMin, zb.yMin), std::max(box.yMax, zb.yMax)};
    const double margin = 0.5 * std::max(box.width(), box.height()) + std::max((B - A).norm(), 1e-9);
    double wMax = 0.0;
    for (int i = 0; i <= 20; ++i)
        for (int j = 0; j <= 20; ++j) {
            const Vec2 p(box.xMin - margin + (box.width() + 2 * margin) * i / 20.0,
                         box.yMin - margin + (box.height() + 2 * margin) * j / 20.0);
            const double w = sc.field->velocity(p, sc.depart).norm();
            if (std::isfinite(w))
                wMax = std::max(wMax, w);
        }
    return sc.airspeed + 1.5 * wMax;
}

ZoneSearchResult searchAroundZones(const Scenario& scenario, double horizon, int pathSamples, const ZoneBudget& budget,
                                   const std::atomic<bool>* cancel, const std::vector<ZoneSeed>& seeds)
{
    return withConcreteField(*scenario.field, [&](const auto& field) {
        using Field = std::decay_t<decltype(field)>;
        ZoneSearch<Field> search(scenario, field, horizon, budget, cancel, seeds);
        return search.run(pathSamples);
    });
}

double pathClearance(const Obstacles& zones, const std::vector<PathSample>& path)
{
    double least = kInf;
    for (std::size_t i = 0; i < path.size(); ++i) {
        least = std::min(least, zones.clearance(path[i].position()));
        if (i > 0 && zones.firstEntry(path[i - 1].position(), path[i].position()))
            for (int k = 1; k < 16; ++k)
                least = std::min(least, zones.clearance(path[i - 1].position() + (k / 16.0) * (path[i].position() - path[i - 1].position())));
    }
    return least;
}

} // namespace zermelo::detail
