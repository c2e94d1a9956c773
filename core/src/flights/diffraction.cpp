// The fans of a family round the no-fly zones (core/MATH.md § Fronts round the zones).
//
// Between two neighbouring members of which one enters zone k and the other does not, a member
// touches k: found by bisection on the heading. Round a circle the fastest paths go on along the
// boundary from the touch, with the heading that holds the track on it, and leave it tangentially
// (§ No-fly zones, "The shape of a fastest path"); at a convex corner they leave in any direction
// between the grazing member's and the next edge's, and the one along the edge reaches the next
// corner. A flight along a circle is ended where another arrival reaches the boundary no later
// (a member of the family entering there, or another flight along the same circle): from there on
// a path along that other arrival is no slower.
#include "flights/diffraction.hpp"

#include "flights/boundary_flight.hpp"
#include "zermelo/numerics/dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>

namespace zermelo::detail {

namespace {

Vec2 turnLeft(const Vec2& v) { return {-v.y(), v.x()}; }
double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Where the family's motion goes round a zone from: a graze or a corner reached.
struct Source {
    int zone = -1;         ///< from 0
    int vertex = -1;       ///< a corner: its index among the counter-clockwise vertices; −1 on a circle
    double time = 0.0;     ///< the family's time there
    Vec2 point{0.0, 0.0};
    Vec2 motion{1.0, 0.0}; ///< the unit direction of the grazing member's motion there
    int orientation = 1;   ///< +1: round the zone counter-clockwise
    bool operator>(const Source& o) const { return time > o.time; }
};

class Diffraction {
public:
    Diffraction(const Scenario& sc, const Vec2& origin, double direction, const MemberRequest& req, int rays,
                const std::atomic<bool>* cancel, Family& family)
        : m_sc(sc), m_origin(origin), m_direction(direction), m_req(req), m_rays(rays), m_cancel(cancel), m_family(family),
          m_zones(family.obstacles), m_tol(family.obstacleTolerance)
    {
        for (const auto& shape : m_zones.shapes)
            m_ccw.push_back(std::holds_alternative<PolygonZone>(shape) ? counterClockwise(std::get<PolygonZone>(shape))
                                                                       : std::vector<Vec2>{});
        m_cornerLabel.resize(m_zones.size());
        for (std::size_t z = 0; z < m_zones.size(); ++z)
            m_cornerLabel[z].assign(m_ccw[z].size(), kInf);
    }

    void run()
    {
        std::vector<Source> arcs;
        std::priority_queue<Source, std::vector<Source>, std::greater<>> corners;
        findGrazes(arcs, corners);
        flyArcs(arcs);
        while (!corners.empty() && !full() && !cancelled()) {
            const Source s = corners.top();
            corners.pop();
            cornerFan(s, corners);
        }
    }

private:
    static constexpr double kInf = std::numeric_limits<double>::infinity();

    bool cancelled() const { return cancelledFlag(m_cancel); }
    bool full() const { return static_cast<int>(m_family.diffracted.size()) >= kMaxDiffractedFans; }
    double accept() const { return 1e3 * m_tol; } // 1e-6 of the scenario's scale

    /// The wind at a point at the family's time t.
    Vec2 wind(const Vec2& p, double t) const { return m_sc.field->velocity(p, m_req.clock + m_direction * t); }

    /// The heading that moves the family along the unit direction `motion` at p at time t (the
    /// airship's ground track direction·motion), or nullopt where the wind does not allow it.
    std::optional<double> headingAlong(const Vec2& p, const Vec2& motion, double t) const
    {
        const Vec2 track = m_direction * motion, n = turnLeft(track);
        const double across = wind(p, t).dot(n);
        if (!(std::abs(across) < m_sc.airspeed))
            return std::nullopt;
        const Vec2 air = trackAirVelocity(m_sc.airspeed, across, track, n);
        return std::atan2(air.y(), air.x());
    }

    /// The ground speed of the family's motion along `motion` at p at time t (≤ 0 or NaN: none).
    double speedAlong(const Vec2& p, const Vec2& motion, double t) const
    {
        const Vec2 track = m_direction * motion;
        const Vec2 w = wind(p, t);
        const double across = w.dot(turnLeft(track));
        if (!(std::abs(across) < m_sc.airspeed))
            return -1.0;
        return trackGroundSpeed(m_sc.airspeed, w.dot(track), across);
    }

    bool blockedByOther(int zone, const Vec2& p) const
    {
        for (std::size_t z = 0; z < m_zones.size(); ++z)
            if (static_cast<int>(z) != zone && shapeClearance(m_zones.shapes[z], p) < -m_tol)
                return true;
        return false;
    }

    /// The extremal from p at heading beta leaving at the family's time t0, up to the family's
    /// duration, cut at the zones; its samples in the family's time.
    FamilyMember departure(const Vec2& p, double beta, double t0, int zone) const
    {
        FamilyMember m;
        m.heading = beta;
        m.diffractedAt = zone + 1;
        const double left = m_req.duration - t0;
        if (!(left > 0.0))
            return m;
        MemberRequest r = m_req;
        r.duration = left;
        r.samples = std::clamp(static_cast<int>(std::ceil(m_req.samples * left / m_req.duration)), 2, m_req.samples);
        r.clock = m_req.clock + m_direction * t0;
        sampleMember(m_sc, p, beta, m_direction, r, m.path);
        for (PathSample& s : m.path)
            s.t += t0;
        m.stoppedByZone = cutLeaving(zone, m.path);
        return m;
    }

    /// cutAtZones for a member leaving the boundary of `zone`: the chord of its first step cuts
    /// a circle's edge wherever the member curves towards it, even less than the circle does, so
    /// that step is taken when its end lies outside every zone and the chord enters no other
    /// zone (a member curving more than the circle has that end inside and stops at once).
    int cutLeaving(int zone, std::vector<PathSample>& path) const
    {
        if (path.size() < 2 || m_zones.clearance(path[1].position()) < -m_tol)
            return cutAtZones(m_zones, m_tol, path);
        Obstacles others = m_zones;
        others.shapes.erase(others.shapes.begin() + zone);
        if (others.firstEntry(path[0].position(), path[1].position(), m_tol))
            return cutAtZones(m_zones, m_tol, path);
        std::vector<PathSample> rest(path.begin() + 1, path.end());
        const int stopped = cutAtZones(m_zones, m_tol, rest);
        path.resize(1);
        path.insert(path.end(), rest.begin(), rest.end());
        return stopped;
    }

    FamilyMember fromOrigin(double beta) const
    {
        FamilyMember m;
        m.heading = beta;
        sampleMember(m_sc, m_origin, beta, m_direction, m_req, m.path);
        m.stoppedByZone = cutAtZones(m_zones, m_tol, m.path);
        return m;
    }

    /// Convex (a left turn on the counter-clockwise boundary) and outside the other zones.
    bool convexCorner(int zone, int vertex) const
    {
        const auto& v = m_ccw[static_cast<std::size_t>(zone)];
        const std::size_t n = v.size(), i = static_cast<std::size_t>(vertex);
        return cross2(v[i] - v[(i + n - 1) % n], v[(i + 1) % n] - v[i]) > 0.0 && !blockedByOther(zone, v[i]);
    }

    // --- grazes of the family's own members ---------------------------------------------------

    void findGrazes(std::vector<Source>& arcs, std::priority_queue<Source, std::vector<Source>, std::greater<>>& corners)
    {
        const auto& members = m_family.members;
        const std::size_t n = members.size();
        if (n < 2)
            return;
        for (std::size_t i = 0; i < n && !cancelled(); ++i) {
            const std::size_t j = (i + 1) % n;
            if (j == 0 && n < 3)
                break;
            for (std::size_t z = 0; z < m_zones.size(); ++z) {
                const int k = static_cast<int>(z) + 1;
                const bool inI = members[i].stoppedByZone == k, inJ = members[j].stoppedByZone == k;
                if (inI == inJ)
                    continue;
                double bIn = members[inI ? i : j].heading, bOut = members[inI ? j : i].heading;
                if (bOut - bIn > kPi)
                    bOut -= kTwoPi;
                else if (bIn - bOut > kPi)
                    bOut += kTwoPi;
                if (auto s = graze(static_cast<int>(z), bIn, bOut, members[inI ? j : i])) {
                    if (s->vertex < 0)
                        arcs.push_back(*s);
                    else
                        corners.push(*s);
                }
            }
        }
    }

    /// Bisection on the heading between a member entering `zone` and one passing it, then the
    /// touch of the passing member with the zone: a tangent point of a circle or a convex corner.
    std::optional<Source> graze(int zone, double bIn, double bOut, FamilyMember out) const
    {
        for (int k = 0; k < 60 && !cancelled(); ++k) {
            if (std::abs(bIn - bOut) <= 1e-15 * (1.0 + std::abs(bOut)))
                break;
            const double mid = 0.5 * (bIn + bOut);
            FamilyMember m = fromOrigin(mid);
            if (m.stoppedByZone == zone + 1) {
                bIn = mid;
            } else {
                bOut = mid;
                out = std::move(m);
            }
        }
        return touch(zone, out);
    }

    std::optional<Source> touch(int zone, const FamilyMember& m) const
    {
        const auto& shape = m_zones.shapes[static_cast<std::size_t>(zone)];
        const auto* circle = std::get_if<CircleZone>(&shape);
        const auto& v = m_ccw[static_cast<std::size_t>(zone)];
        double best = kInf;
        Source s;
        s.zone = zone;
        for (std::size_t k = 1; k < m.path.size(); ++k) {
            const PathSample& a = m.path[k - 1];
            const PathSample& b = m.path[k];
            const Vec2 pa = a.position(), d = b.position() - pa;
            const double dd = d.squaredNorm();
            if (!(dd > 0.0))
                continue;
            const auto consider = [&](const Vec2& target, double radius, int vertex) {
                const double f = std::clamp((target - pa).dot(d) / dd, 0.0, 1.0);
                const Vec2 q = pa + f * d;
                const double dist = (q - target).norm() - radius;
                if (dist < best) {
                    best = dist;
                    s.vertex = vertex;
                    s.time = a.t + f * (b.t - a.t);
                    s.motion = d.normalized();
                    s.point = radius > 0.0 ? Vec2(target + radius * (q - target).normalized()) : target;
                }
            };
            if (circle)
                consider(circle->center, circle->radius, -1);
            else
                for (std::size_t i = 0; i < v.size(); ++i)
                    if (convexCorner(zone, static_cast<int>(i)))
                        consider(v[i], 0.0, static_cast<int>(i));
        }
        if (!(std::abs(best) <= accept()) || !(s.time < m_req.duration) || blockedByOther(zone, s.point))
            return std::nullopt;
        for (std::size_t z = 0; z < m_zones.size(); ++z)
            if (static_cast<int>(z) != zone && shapeClearance(m_zones.shapes[z], s.point) < accept())
                return std::nullopt; // a re-entrant corner of the union
        if (circle) {
            const Vec2 n = (s.point - circle->center).normalized();
            if (std::abs(s.motion.dot(n)) > 1e-3)
                return std::nullopt;
            s.orientation = cross2(n, s.motion) > 0.0 ? 1 : -1;
        } else {
            Vec2 centroid = Vec2::Zero();
            for (const Vec2& p : v)
                centroid += p / static_cast<double>(v.size());
            s.orientation = cross2(s.motion, centroid - s.point) > 0.0 ? 1 : -1;
        }
        return s;
    }

    // --- along the circles ----------------------------------------------------------------------

    BoundaryPiece arcPiece(const Source& s) const
    {
        const auto& c = std::get<CircleZone>(m_zones.shapes[static_cast<std::size_t>(s.zone)]);
        BoundaryPiece piece;
        piece.center = c.center;
        piece.radius = c.radius;
        piece.orientation = s.orientation;
        return piece;
    }

    BoundaryFlight fly(const BoundaryPiece& piece, double q0, double t0, int zone) const
    {
        return flyBoundary(
            piece, q0, m_req.duration - t0,
            [&](const Vec2& p, const Vec2& motion, double u) { return speedAlong(p, motion, t0 + u); },
            [&](const Vec2& p) { return blockedByOther(zone, p); });
    }

    /// The flights along the circles from the grazes, each ended where another arrival on the
    /// same circle (a member entering it, another flight) is there no later, then their fans.
    void flyArcs(const std::vector<Source>& arcs)
    {
        std::vector<BoundaryFlight> flights;
        std::vector<double> q0s;
        for (const Source& s : arcs) {
            const Vec2 n = s.point - arcPiece(s).center;
            q0s.push_back(std::atan2(n.y(), n.x()));
            flights.push_back(fly(arcPiece(s), q0s.back(), s.time, s.zone));
        }
        std::vector<double> ends(arcs.size());
        for (std::size_t i = 0; i < arcs.size(); ++i) {
            // The members of the family entering this circle: (angle, time).
            std::vector<std::pair<double, double>> entries;
            for (const FamilyMember& m : m_family.members)
                if (m.stoppedByZone == arcs[i].zone + 1 && !m.path.empty()) {
                    const Vec2 n = m.path.back().position() - arcPiece(arcs[i]).center;
                    entries.emplace_back(std::atan2(n.y(), n.x()), m.path.back().t);
                }
            ends[i] = hiddenFrom(flights[i], q0s[i], arcs[i], entries);
            for (std::size_t j = 0; j < arcs.size(); ++j)
                if (j != i && arcs[j].zone == arcs[i].zone)
                    ends[i] = std::min(ends[i], overtaken(flights[i], arcs[i], flights[j], q0s[j], arcs[j]));
        }
        for (std::size_t i = 0; i < arcs.size() && !full() && !cancelled(); ++i) {
            flights[i].truncate(ends[i]);
            arcFan(arcs[i], flights[i]);
        }
    }

    /// The time along flight f (from angle q0, source s) to where it reaches an angle, nullopt
    /// where it does not get there.
    static std::optional<double> reaches(const BoundaryFlight& f, double q0, const Source& s, double angle)
    {
        if (f.q.size() < 2)
            return std::nullopt;
        const double ahead = wrapAngle(s.orientation * (angle - q0));
        if (ahead > std::abs(f.q.back() - q0))
            return std::nullopt;
        return f.timeAt(q0 + s.orientation * ahead);
    }

    /// The first time along a flight at which one of the entries (angle, time) is at its point earlier.
    static double hiddenFrom(const BoundaryFlight& f, double q0, const Source& s, const std::vector<std::pair<double, double>>& entries)
    {
        double end = f.duration();
        for (const auto& [angle, time] : entries)
            if (const auto u = reaches(f, q0, s, angle); u && s.time + *u > time + 1e-12 * (1.0 + time))
                end = std::min(end, *u);
        return end;
    }

    /// The first time along flight f at which flight g is at its point no later: f's nodes in
    /// turn, then bisection between the last two.
    static double overtaken(const BoundaryFlight& f, const Source& sf, const BoundaryFlight& g, double qg, const Source& sg)
    {
        const auto later = [&](double u) {
            const auto ug = reaches(g, qg, sg, f.along(u));
            return ug && sf.time + u > sg.time + *ug;
        };
        for (std::size_t k = 1; k < f.u.size(); ++k) {
            if (!later(f.u[k]))
                continue;
            double lo = f.u[k - 1], hi = f.u[k];
            if (later(lo))
                return lo;
            for (int it = 0; it < 60; ++it) {
                const double mid = 0.5 * (lo + hi);
                (later(mid) ? hi : lo) = mid;
            }
            return hi;
        }
        return f.duration();
    }

    void arcFan(const Source& s, const BoundaryFlight& f)
    {
        const BoundaryPiece piece = arcPiece(s);
        DiffractedFan fan;
        fan.zone = s.zone + 1;
        fan.time = s.time;
        fan.origin = s.point;
        const double U = f.duration();
        const int nb = std::clamp(static_cast<int>(std::ceil(m_req.samples * U / m_req.duration)), 2, m_req.samples);
        for (int k = 0; k < nb && f.u.size() >= 2; ++k) {
            const double u = U * k / (nb - 1);
            Vec2 p, motion;
            piece.frame(f.along(u), p, motion);
            const auto beta = headingAlong(p, motion, s.time + u);
            fan.boundary.push_back({s.time + u, p.x(), p.y(), beta.value_or(kNaN)});
        }
        const int rays = f.u.size() >= 2 ? m_rays : 1;
        for (int j = 0; j < rays && !cancelled(); ++j) {
            const double u = rays > 1 ? U * j / (rays - 1) : 0.0;
            Vec2 p, motion;
            piece.frame(f.u.empty() ? std::atan2(s.point.y() - piece.center.y(), s.point.x() - piece.center.x()) : f.along(u),
                        p, motion);
            if (const auto beta = headingAlong(p, motion, s.time + u))
                fan.members.push_back(departure(p, *beta, s.time + u, s.zone));
        }
        m_family.diffracted.push_back(std::move(fan));
    }

    // --- from the corners ---------------------------------------------------------------------

    /// The fan from a corner, the flight along the next edge, and that edge's far corner.
    void cornerFan(const Source& s, std::priority_queue<Source, std::vector<Source>, std::greater<>>& corners)
    {
        double& label = m_cornerLabel[static_cast<std::size_t>(s.zone)][static_cast<std::size_t>(s.vertex)];
        if (!(s.time < label))
            return;
        label = s.time;
        const auto& v = m_ccw[static_cast<std::size_t>(s.zone)];
        const std::size_t n = v.size(), i = static_cast<std::size_t>(s.vertex);
        const std::size_t next = s.orientation > 0 ? (i + 1) % n : (i + n - 1) % n;
        const Vec2 e = (v[next] - v[i]).normalized();
        const double from = std::atan2(s.motion.y(), s.motion.x());
        const double sweep = wrapAngle(s.orientation * (std::atan2(e.y(), e.x()) - from));
        if (!(sweep < kPi))
            return;
        DiffractedFan fan;
        fan.zone = s.zone + 1;
        fan.corner = true;
        fan.time = s.time;
        fan.origin = s.point;
        for (int j = 0; j < m_rays && !cancelled(); ++j) {
            const double phi = from + s.orientation * sweep * (m_rays > 1 ? static_cast<double>(j) / (m_rays - 1) : 0.0);
            if (const auto beta = headingAlong(s.point, headingVector(phi), s.time))
                fan.members.push_back(departure(s.point, *beta, s.time, s.zone));
        }
        BoundaryPiece edge;
        edge.circle = false;
        edge.a = v[i];
        edge.b = v[next];
        const BoundaryFlight f = fly(edge, 0.0, s.time, s.zone);
        const double U = f.duration();
        const int nb = std::clamp(static_cast<int>(std::ceil(m_req.samples * U / m_req.duration)), 2, m_req.samples);
        for (int k = 0; k < nb && f.u.size() >= 2; ++k) {
            const double u = U * k / (nb - 1);
            Vec2 p, motion;
            edge.frame(f.along(u), p, motion);
            const auto beta = headingAlong(p, motion, s.time + u);
            fan.boundary.push_back({s.time + u, p.x(), p.y(), beta.value_or(kNaN)});
        }
        m_family.diffracted.push_back(std::move(fan));
        if (f.reachesCorner && convexCorner(s.zone, static_cast<int>(next))) {
            Source c = s;
            c.vertex = static_cast<int>(next);
            c.time = s.time + U;
            c.point = v[next];
            c.motion = e;
            corners.push(c);
        }
    }

    const Scenario& m_sc;
    Vec2 m_origin;
    double m_direction;
    MemberRequest m_req;
    int m_rays;
    const std::atomic<bool>* m_cancel;
    Family& m_family;
    const Obstacles& m_zones;
    double m_tol;
    std::vector<std::vector<Vec2>> m_ccw;         ///< the polygons' vertices counter-clockwise
    std::vector<std::vector<double>> m_cornerLabel; ///< the earliest time a corner fan left each corner
};

} // namespace

void diffract(const Scenario& scenario, const Vec2& origin, double direction, const MemberRequest& req, int rays,
              const std::atomic<bool>* cancel, Family& family)
{
    if (family.obstacles.empty() || rays <= 0)
        return;
    Diffraction(scenario, origin, direction, req, rays, cancel, family).run();
}

} // namespace zermelo::detail
