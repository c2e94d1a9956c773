// The certificate of the search round no-fly zones (core/MATH.md § The certificate round the zones).
//
// Every fan the search scanned (A's, a corner's, the tangential departures along a boundary flight)
// is covered again, independently of the search's bisections, by cells of its rays with their
// Jacobi fields, as the front covers the fan from A (§ The cell test). An event of a fan is one of
//  - an arrival at B, or at a convex corner of a polygon (a point target: x(σ, s) = P);
//  - a graze of a circle or an edge: the ray touches its boundary tangentially, the roots of
//    G = (clearance, radial speed), which start a flight along the boundary.
// Each cell is excluded for every event (by the bound of its image, the bound of the ground
// velocity over it, or because every ray in it has already entered a zone or can no longer reach B
// before the best arrival), or explained by an event's root, unique in it by Kantorovich's
// argument, if need be after halving the fan's interval or sampling the cell finer in time. Every
// flyable event found must then be one the search had, no later: an arrival no faster than its
// best, a corner it reached no later, a boundary point its flight passed no later. By induction over
// the legs of any path, no path beats the search's best.

#include "search/zone_certificate.hpp"

#include "fields/field_dispatch.hpp"
#include "numerics/sampled_integration.hpp"
#include "numerics/steppers.hpp"
#include "search/front_cells.hpp"

#include "zermelo/base/obstacles.hpp"
#include "zermelo/numerics/dynamics.hpp"

#include <Eigen/LU>
#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <variant>
#include <vector>

namespace zermelo::detail {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// The most an event the search had may be later than the certificate's, relative to the best time.
constexpr double kLate = 1e-5;
/// Events the search lacked that one certificate collects before it stops.
constexpr int kMaxSeeds = 32;

Vec2 leftOf(const Vec2& v) { return {-v.y(), v.x()}; }

/// What can happen to a ray of a fan.
struct EventSpec {
    enum class Kind { Target, Corner, Circle, Edge };
    Kind kind = Kind::Target;
    int zone = -1;
    int index = -1;     ///< Corner: the vertex; Edge: the edge from vertex index to index + 1
    Vec2 p = Vec2::Zero(); ///< Target, Corner: the point; Circle: the centre; Edge: its first corner
    Vec2 q = Vec2::Zero(); ///< Edge: its second corner
    double r = 0.0;     ///< Circle: the radius; Edge: the length
    Vec2 e = Vec2::Zero(), n = Vec2::Zero(); ///< Edge: its direction and outward normal
};

/// A sample of a ray with what the cells need: position, velocity and their derivatives along the
/// fan (δx, δẋ), and the acceleration.
struct RayPoint {
    Vec2 x, dx, v, dv, acc;
};

struct CertRay {
    double sigma = 0.0;
    double t0 = 0.0;                  ///< the clock of its departure (h after the departure from A)
    std::vector<JacobiState> state;   ///< at s_k = k Δs
    std::vector<RayPoint> point;
    bool failed = false;
};

/// A root of an event in a fan: parameter, time since the ray's departure, and the Jacobian there.
struct EventRoot {
    int event = -1;
    double sigma = 0.0, s = 0.0;
    Mat2 jacobian = Mat2::Zero();
};

struct Fan {
    const ZoneSource* source = nullptr;
    bool periodic = true;
    double lo = 0.0, hi = kTwoPi;
    double ds = 0.0;
    int slabs = 0;
    double longest = 0.0;       ///< the longest flight time after departure looked at (h)
    std::vector<int> events;    ///< the events that can happen to its rays
    std::vector<CertRay> rays;  ///< by σ
    std::vector<EventRoot> roots;
};

template <class Field>
class Certifier {
public:
    Certifier(const Scenario& sc, const Field& field, const ZoneSearchResult& found, double best, const ZoneCertificateBudget& budget,
              const std::vector<ZoneSource>& skip, const std::atomic<bool>* cancel)
        : m_sc(sc), m_field(field), m_found(found), m_skip(skip), m_cancel(cancel), m_budget(budget), m_V(sc.airspeed),
          m_B(sc.target)
    {
        m_scale = std::max((sc.target - sc.start).norm(), 1e-9);
        m_speed = zoneSpeedBound(sc);
        m_best = best;
        m_clock = sc.depart;
        const Obstacles& zones = sc.obstacles;
        m_events.push_back(EventSpec{EventSpec::Kind::Target, -1, -1, m_B});
        for (std::size_t z = 0; z < zones.size(); ++z) {
            const auto& shape = zones.shapes[z];
            if (const auto* c = std::get_if<CircleZone>(&shape)) {
                EventSpec ev;
                ev.kind = EventSpec::Kind::Circle;
                ev.zone = static_cast<int>(z);
                ev.p = c->center;
                ev.r = c->radius;
                m_events.push_back(ev);
                m_bounds.push_back({c->center, c->radius});
                m_polygons.emplace_back();
                continue;
            }
            const std::vector<Vec2> v = counterClockwise(std::get<PolygonZone>(shape));
            const std::size_t n = v.size();
            Vec2 centre = Vec2::Zero();
            for (const Vec2& p : v)
                centre += p / static_cast<double>(n);
            double radius = 0.0;
            for (const Vec2& p : v)
                radius = std::max(radius, (p - centre).norm());
            m_bounds.push_back({centre, radius});
            for (std::size_t i = 0; i < n; ++i) {
                const Vec2& a = v[(i + n - 1) % n];
                const Vec2& b = v[i];
                const Vec2& c = v[(i + 1) % n];
                const double turn = (b - a).x() * (c - b).y() - (b - a).y() * (c - b).x();
                // A convex corner outside the other zones: a source of the search.
                if (turn > 0.0 && zones.clearance(b) > -obstacleTolerance(zones, sc.start, sc.target)) {
                    EventSpec ev;
                    ev.kind = EventSpec::Kind::Corner;
                    ev.zone = static_cast<int>(z);
                    ev.index = static_cast<int>(i);
                    ev.p = b;
                    m_events.push_back(ev);
                }
                EventSpec ed;
                ed.kind = EventSpec::Kind::Edge;
                ed.zone = static_cast<int>(z);
                ed.index = static_cast<int>(i);
                ed.p = b;
                ed.q = c;
                ed.r = (c - b).norm();
                ed.e = (c - b) / ed.r;
                ed.n = Vec2(ed.e.y(), -ed.e.x()); // the interior lies on the left of a counter-clockwise edge
                m_events.push_back(ed);
            }
            m_polygons.push_back(v);
        }
    }

    ZoneCertificate run()
    {
        ZoneCertificate out;
        out.best = m_best;
        if (!m_sc.field->stationary())
            return fail(out, ZoneCertificateGap::TimeVarying);
        for (const auto& shape : m_sc.obstacles.shapes)
            if (std::abs(shapeClearance(shape, m_B)) <= 1e-9 * m_scale)
                return fail(out, ZoneCertificateGap::TargetOnRim);
        if (!m_found.complete || !std::isfinite(m_best))
            return fail(out, ZoneCertificateGap::SearchIncomplete);
        for (const ZoneSource& src : m_found.scanned) {
            // A fan an earlier certificate of this scenario checked whole, with a best time no
            // better than this one's, needs no second look: its events are still the search's.
            const bool seen = std::any_of(m_skip.begin(), m_skip.end(), [&](const ZoneSource& o) { return sameFan(o, src); });
            if (seen) {
                out.checked.push_back(src);
                continue;
            }
            Fan fan;
            if (!buildFan(src, fan)) {
                out.checked.push_back(src);
                continue;
            }
            ++m_fans;
            if (!checkFan(fan))
                break;
            out.checked.push_back(src);
        }
        out.fans = m_fans;
        out.rays = m_rays;
        out.newton = m_newton;
        out.events = m_eventsFound;
        out.matched = m_matched;
        out.cells = m_cells;
        out.steps = m_steps;
        out.slack = m_slack;
        out.seeds = m_seeds;
        out.where = m_where;
        out.when = m_when;
        if (m_gap == ZoneCertificateGap::None && (!m_seeds.empty() || m_slack > kLate * m_best))
            m_gap = ZoneCertificateGap::Missed; // events the search lacked, or late too often, all told
        if (m_gap != ZoneCertificateGap::None)
            return fail(out, m_gap);
        out.certified = true;
        out.gap = ZoneCertificateGap::None;
        return out;
    }

private:
    struct Disc {
        Vec2 centre;
        double radius;
    };

    /// The same source, its flight (if any) no longer: the fan of b lies within a's.
    static bool sameFan(const ZoneSource& a, const ZoneSource& b)
    {
        const double tol = 1e-14 * (1.0 + std::abs(a.time));
        return a.kind == b.kind && a.zone == b.zone && a.index == b.index && a.orientation == b.orientation
            && a.q0 == b.q0 && std::abs(a.time - b.time) <= tol && (a.point - b.point).norm() <= 1e-14 * (1.0 + a.point.norm())
            && b.duration() <= a.duration() + tol && a.flight.u.size() >= b.flight.u.size()
            && std::equal(b.flight.u.begin(), b.flight.u.end(), a.flight.u.begin())
            && std::equal(b.flight.q.begin(), b.flight.q.end(), a.flight.q.begin());
    }

    static ZoneCertificate fail(ZoneCertificate out, ZoneCertificateGap gap)
    {
        out.certified = false;
        out.gap = gap;
        return out;
    }

    bool stop(ZoneCertificateGap gap, const Vec2& where = Vec2(kNaN, kNaN), double when = kNaN)
    {
        if (m_gap == ZoneCertificateGap::None) {
            m_gap = gap;
            if (gap != ZoneCertificateGap::Missed || std::isnan(m_where.x())) {
                m_where = where;
                m_when = when;
            }
        }
        return false;
    }

    // --- fans ----------------------------------------------------------------------------------

    /// The boundary point at position q of an Arc or Edge source, and its track direction.
    void boundaryFrame(const ZoneSource& s, double q, Vec2& point, Vec2& track) const
    {
        BoundaryPiece piece;
        piece.orientation = s.orientation;
        if (s.kind == ZoneSource::Kind::Arc) {
            const auto& c = std::get<CircleZone>(m_sc.obstacles.shapes[static_cast<std::size_t>(s.zone)]);
            piece.center = c.center;
            piece.radius = c.radius;
        } else {
            const auto& v = m_polygons[static_cast<std::size_t>(s.zone)];
            piece.circle = false;
            piece.a = v[static_cast<std::size_t>(s.index)];
            piece.b = v[(static_cast<std::size_t>(s.index) + 1) % v.size()];
        }
        piece.frame(q, point, track);
    }

    /// The heading that holds the boundary's track at time u of a flight (NaN where it cannot).
    double boundaryHeading(const ZoneSource& s, double u, Vec2& point, Vec2& ground) const
    {
        Vec2 track;
        boundaryFrame(s, s.along(u), point, track);
        const Vec2 w = m_field.velocity(point, m_clock + s.time + u);
        const Vec2 n = leftOf(track);
        const double cross = w.dot(n);
        if (!(std::abs(cross) < m_V))
            return kNaN;
        const Vec2 air = trackAirVelocity(m_V, cross, track, n);
        ground = air + w;
        return std::atan2(air.y(), air.x());
    }

    /// The initial state (with its variation along the fan) of the ray of parameter sigma.
    bool initialState(const Fan& fan, double sigma, JacobiState& s0, double& t0) const
    {
        const ZoneSource& src = *fan.source;
        if (src.kind == ZoneSource::Kind::Start || src.kind == ZoneSource::Kind::Corner) {
            s0 = {src.point.x(), src.point.y(), std::cos(sigma), std::sin(sigma), 0.0, 0.0, 1.0};
            t0 = src.time;
            return true;
        }
        // A tangential departure at time u = sigma along the flight: varying u moves the start
        // along the boundary at its ground velocity and turns the heading at the flight's rate.
        Vec2 p, ground, pa, ga, pb, gb;
        const double beta = boundaryHeading(src, sigma, p, ground);
        const double U = src.duration();
        const double h = 1e-6 * std::max(U, 1e-12);
        const double ua = std::max(0.0, sigma - h), ub = std::min(U, sigma + h);
        const double betaA = boundaryHeading(src, ua, pa, ga), betaB = boundaryHeading(src, ub, pb, gb);
        if (!std::isfinite(beta) || !std::isfinite(betaA) || !std::isfinite(betaB) || !(ub > ua))
            return false;
        const double rate = wrapAngleSigned(betaB - betaA) / (ub - ua);
        s0 = {p.x(), p.y(), std::cos(beta), std::sin(beta), ground.x(), ground.y(), rate};
        t0 = src.time + sigma;
        return true;
    }

    RayPoint derive(const JacobiState& s) const
    {
        RayPoint p;
        const double norm = std::hypot(s[2], s[3]);
        const double c = s[2] / norm, sn = s[3] / norm;
        p.x = Vec2(s[0], s[1]);
        p.dx = Vec2(s[4], s[5]);
        Vec2 w;
        Mat2 j;
        m_field.velocityAndJacobian(p.x, m_clock, w, j);
        const Vec2 e(c, sn), en(-sn, c);
        p.v = m_V * e + w;
        p.dv = m_V * s[6] * en + j * p.dx;
        p.acc = m_V * headingRate(j, c, sn) * en + j * p.v;
        return p;
    }

    /// The zone the source lies on (its own: its rays start on its boundary), or −1.
    int ownZone(const ZoneSource& src) const
    {
        if (src.kind != ZoneSource::Kind::Start)
            return src.zone;
        for (std::size_t z = 0; z < m_sc.obstacles.size(); ++z)
            if (std::abs(shapeClearance(m_sc.obstacles.shapes[z], src.point)) <= 1e-9 * m_scale)
                return static_cast<int>(z);
        return -1;
    }

    bool buildFan(const ZoneSource& src, Fan& fan)
    {
        fan.source = &src;
        const bool boundary = src.kind == ZoneSource::Kind::Arc || src.kind == ZoneSource::Kind::Edge;
        if (boundary && !(src.duration() > 0.0))
            return false;
        fan.periodic = !boundary;
        fan.lo = 0.0;
        fan.hi = boundary ? src.duration() : kTwoPi;
        fan.longest = m_best - src.time;
        if (!(fan.longest > 0.0))
            return false;
        const int own = ownZone(src);
        // The source's own zone: its circle is not searched for grazes, nor the edges whose line
        // holds the source, nor its own corner (for an edge, the corners at its ends)
        // (core/MATH.md § The certificate round the zones, assumption 5).
        std::vector<Vec2> from;
        if (boundary) {
            for (double u : src.flight.u) {
                Vec2 p, track;
                boundaryFrame(src, src.along(u), p, track);
                from.push_back(p);
            }
        } else {
            from.push_back(src.point);
        }
        double nearest = kInfinity;
        for (std::size_t i = 0; i < m_events.size(); ++i) {
            const EventSpec& ev = m_events[i];
            if (ev.zone == own && own >= 0) {
                if (ev.kind == EventSpec::Kind::Circle)
                    continue;
                if (ev.kind == EventSpec::Kind::Edge) {
                    const bool onLine = std::any_of(from.begin(), from.end(), [&](const Vec2& p) {
                        return std::abs(ev.n.dot(p - ev.p)) <= 1e-9 * m_scale;
                    });
                    if (onLine)
                        continue;
                }
                if (ev.kind == EventSpec::Kind::Corner) {
                    const bool atSource = std::any_of(from.begin(), from.end(), [&](const Vec2& p) {
                        return (p - ev.p).norm() <= 1e-9 * m_scale;
                    });
                    if (atSource)
                        continue;
                }
            }
            fan.events.push_back(static_cast<int>(i));
            if (ev.kind == EventSpec::Kind::Target || ev.kind == EventSpec::Kind::Corner)
                for (const Vec2& p : from)
                    nearest = std::min(nearest, (p - ev.p).norm());
        }
        // Time samples: at least 64 over the longest flight, and four across the distance to the
        // nearest point target, so that the first cells, whose corners meet at the source, lie
        // clear of it.
        const double far = m_speed * fan.longest;
        double slabs = 64.0;
        if (nearest > 0.0 && std::isfinite(nearest))
            slabs = std::max(slabs, std::ceil(4.0 * far / nearest));
        fan.slabs = static_cast<int>(std::min<double>(slabs, m_budget.maxSlabs));
        fan.ds = fan.longest / fan.slabs;
        const int count = boundary
            ? (src.kind == ZoneSource::Kind::Arc
                   ? std::max(8, static_cast<int>(std::ceil(48.0 * std::abs(src.flight.q.back() - src.flight.q.front()) / kTwoPi)))
                   : 12)
            : 64;
        for (int k = 0; k <= count; ++k) {
            CertRay ray;
            ray.sigma = fan.lo + (fan.hi - fan.lo) * k / count;
            if (!trace(fan, ray))
                return false;
            fan.rays.push_back(std::move(ray));
        }
        return true;
    }

    bool trace(const Fan& fan, CertRay& ray)
    {
        if (++m_rays > m_budget.rays || (m_cancel && m_cancel->load(std::memory_order_relaxed)))
            return stop(ZoneCertificateGap::Budget);
        JacobiState s0{};
        if (!initialState(fan, ray.sigma, s0, ray.t0)) {
            ray.failed = true;
            return true;
        }
        const JacobiRhs<Field> rhs{&m_field, m_V, 1.0, m_clock};
        auto stepper = denseDopri5<JacobiState, JacobiErrorChecker>(1e-11 * m_scale, 1e-10);
        stepper.initialize(s0, 0.0, std::min(fan.ds, 0.05 * m_scale / m_speed));
        ray.state.reserve(static_cast<std::size_t>(fan.slabs) + 1);
        ray.state.push_back(s0);
        int next = 1;
        std::size_t steps = 0;
        const auto sampleTime = [&](int k) { return k * fan.ds; };
        const auto sample = [&](int, double, const JacobiState& s) {
            ray.state.push_back(s);
            return false;
        };
        const SampledEnd end = integrateSampled(stepper, rhs, next, fan.slabs, sampleTime, steps, 200000, sample,
                                                [](double, const JacobiState&) {});
        m_steps += static_cast<std::int64_t>(steps);
        if (end != SampledEnd::Done)
            ray.failed = true;
        if (m_steps > m_budget.steps)
            return stop(ZoneCertificateGap::Budget);
        ray.point.reserve(ray.state.size());
        for (const JacobiState& s : ray.state)
            ray.point.push_back(derive(s));
        return true;
    }

    /// The ray of parameter sigma flown for time s (an exact shot at a fine tolerance).
    std::optional<JacobiState> shoot(const Fan& fan, double sigma, double s, double relTol, double* t0 = nullptr,
                                     std::vector<JacobiState>* samples = nullptr, int count = 0)
    {
        namespace odeint = boost::numeric::odeint;
        JacobiState st{};
        double start = 0.0;
        if (!initialState(fan, sigma, st, start))
            return std::nullopt;
        if (t0)
            *t0 = start;
        const JacobiRhs<Field> rhs{&m_field, m_V, 1.0, m_clock};
        JacobiDopri5 stepper(JacobiErrorChecker(0.1 * relTol * m_scale, relTol));
        double now = 0.0, dt = std::min(std::max(s, 1e-12), 0.05 * m_scale / m_speed);
        std::size_t steps = 0;
        const auto advance = [&](double to) {
            while (now < to) {
                if (++steps > 200000)
                    return false;
                dt = std::min(dt, to - now);
                int rejected = 0;
                while (stepper.try_step(rhs, st, now, dt) == odeint::fail) {
                    ++steps;
                    if (++rejected > 500 || !(dt > 0.0))
                        return false;
                }
                if (!std::all_of(st.begin(), st.end(), [](double v) { return std::isfinite(v); }))
                    return false;
                if (to - now <= 1e-15 * std::max(to, 1e-300))
                    now = to;
            }
            return true;
        };
        bool ok = true;
        if (samples) {
            samples->clear();
            samples->push_back(st);
            for (int k = 1; k <= count && ok; ++k) {
                ok = advance(s * k / count);
                samples->push_back(st);
            }
        } else {
            ok = advance(s);
        }
        m_steps += static_cast<std::int64_t>(steps);
        if (!ok)
            return std::nullopt;
        return st;
    }

    // --- events --------------------------------------------------------------------------------

    /// The residual of an event at a ray point, and its Jacobian in (σ, s).
    void residual(const EventSpec& ev, const RayPoint& p, Vec2& g, Mat2& d) const
    {
        switch (ev.kind) {
        case EventSpec::Kind::Target:
        case EventSpec::Kind::Corner:
            g = p.x - ev.p;
            d.col(0) = p.dx;
            d.col(1) = p.v;
            return;
        case EventSpec::Kind::Circle: {
            const Vec2 rel = p.x - ev.p;
            const double rho = std::max(rel.norm(), 1e-300);
            const Vec2 n = rel / rho;
            const double ndx = n.dot(p.dx), nv = n.dot(p.v);
            g = Vec2(rho - ev.r, nv);
            d(0, 0) = ndx;
            d(0, 1) = nv;
            d(1, 0) = (p.dx.dot(p.v) - ndx * nv) / rho + n.dot(p.dv);
            d(1, 1) = (p.v.squaredNorm() - nv * nv) / rho + n.dot(p.acc);
            return;
        }
        case EventSpec::Kind::Edge:
            g = Vec2(ev.n.dot(p.x - ev.p), ev.n.dot(p.v));
            d(0, 0) = ev.n.dot(p.dx);
            d(0, 1) = ev.n.dot(p.v);
            d(1, 0) = ev.n.dot(p.dv);
            d(1, 1) = ev.n.dot(p.acc);
            return;
        }
    }

    /// The scales of an event's two residuals (km, and km/h for a graze's radial speed).
    Vec2 residualScale(const EventSpec& ev) const
    {
        if (ev.kind == EventSpec::Kind::Circle || ev.kind == EventSpec::Kind::Edge)
            return Vec2(m_scale, m_speed);
        return Vec2(m_scale, m_scale);
    }

    /// Newton's method on the event from (sigma, s) with the exact Jacobian of each shot.
    std::optional<EventRoot> newton(Fan& fan, int event, double sigma, double s, double dSigma, double dS)
    {
        if (++m_newton > m_budget.newton) {
            stop(ZoneCertificateGap::Budget);
            return std::nullopt;
        }
        const EventSpec& ev = m_events[static_cast<std::size_t>(event)];
        const Vec2 scale = residualScale(ev);
        // Shots at 1e-9 until close, then at the fine tolerance (as the front's Newton).
        double relTol = 1e-9;
        for (int it = 0; it < 16; ++it) {
            const auto st = shoot(fan, sigma, s, relTol);
            if (!st)
                return std::nullopt;
            const RayPoint p = derive(*st);
            Vec2 g;
            Mat2 d;
            residual(ev, p, g, d);
            const double miss = std::max(std::abs(g.x()) / scale.x(), std::abs(g.y()) / scale.y());
            if (relTol > 1e-12 && miss <= 1e-6) {
                relTol = 1e-12;
                continue; // the same point once more at the fine tolerance
            }
            if (miss <= 1e-12) {
                EventRoot r;
                r.event = event;
                r.sigma = sigma;
                r.s = s;
                r.jacobian = d;
                return r;
            }
            const double det = d.determinant();
            if (!(std::abs(det) > 1e-300))
                return std::nullopt;
            Vec2 step = -d.inverse() * g;
            const double shrink = std::max({1.0, std::abs(step.x()) / (2.0 * dSigma), std::abs(step.y()) / (2.0 * dS)});
            step /= shrink;
            sigma += step.x();
            s += step.y();
            if (!fan.periodic)
                sigma = std::clamp(sigma, fan.lo, fan.hi);
            if (!(s >= 0.0) || s > 1.05 * fan.longest)
                return std::nullopt;
            if (it == 15 && miss <= 1e-9 && relTol <= 1e-12) {
                EventRoot r;
                r.event = event;
                r.sigma = sigma - step.x();
                r.s = s - step.y();
                r.jacobian = d;
                return r;
            }
        }
        return std::nullopt;
    }

    /// A root's event: flyable (its ray keeps out of every zone up to it, and a graze touches the
    /// boundary inside an edge or outside the other zones), and then one the search had.
    bool account(Fan& fan, const EventRoot& root)
    {
        ++m_eventsFound;
        const EventSpec& ev = m_events[static_cast<std::size_t>(root.event)];
        std::vector<JacobiState> samples;
        double t0 = 0.0;
        const int count = 256;
        if (!shoot(fan, root.sigma, root.s, 1e-10, &t0, &samples, count))
            return stop(ZoneCertificateGap::Failed);
        const RayPoint end = derive(samples.back());
        const double when = t0 + root.s;
        // Of no use when it cannot lead to B before the best arrival.
        if (when + (end.x - m_B).norm() / m_speed >= m_best)
            return true;
        const double inside = -1e-7 * m_scale;
        for (std::size_t k = 1; k < samples.size(); ++k) {
            const Vec2 a(samples[k - 1][0], samples[k - 1][1]), b(samples[k][0], samples[k][1]);
            if ((k + 1 < samples.size() && m_sc.obstacles.clearance(b) < inside) || !m_sc.obstacles.segmentClear(a, b, -inside))
                return true; // it enters a zone first: not flyable
        }
        if (ev.kind == EventSpec::Kind::Target) {
            if (when < m_best * (1.0 - 1e-7))
                return stop(ZoneCertificateGap::Missed, end.x, when);
            ++m_matched;
            return true;
        }
        // The search's flights are integrated to about 1e-7 of their time; later by up to
        // kLate × the best time it still counts, and the lateness is subtracted from the bound.
        const double late = kLate * m_best;
        if (ev.kind == EventSpec::Kind::Corner) {
            // Head on: the ray continued beyond the corner would enter the polygon. No fastest
            // path passes a corner so: the chord between two points on either side of it stays
            // out of the polygon and is faster (core/MATH.md § The certificate round the zones).
            const auto& v = m_polygons[static_cast<std::size_t>(ev.zone)];
            const std::size_t n = v.size(), i = static_cast<std::size_t>(ev.index);
            const Vec2 before = v[i] - v[(i + n - 1) % n], after = v[(i + 1) % n] - v[i];
            const auto left = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
            if (left(before, end.v) > 0.0 && left(after, end.v) > 0.0)
                return true;
            // From inside: just before the corner the ray was in the polygon.
            if (left(before, -end.v) > 0.0 && left(after, -end.v) > 0.0)
                return true;
            for (const ZoneSource& s : m_found.scanned)
                if (s.kind == ZoneSource::Kind::Corner && s.zone == ev.zone && s.index == ev.index && s.time <= when + late)
                    return matched(s.time - when);
            return missed(fan, root, when, end.x, ZoneSource::Kind::Corner, ev.zone, ev.index, 1, 0.0);
        }
        // A graze: on the boundary, outside the other zones.
        for (std::size_t z = 0; z < m_sc.obstacles.size(); ++z)
            if (static_cast<int>(z) != ev.zone && shapeClearance(m_sc.obstacles.shapes[z], end.x) < 1e-7 * m_scale)
                return true; // a re-entrant corner of the union: no flight starts there
        if (ev.kind == EventSpec::Kind::Circle) {
            const Vec2 n = (end.x - ev.p).normalized();
            const int sense = n.x() * end.v.y() - n.y() * end.v.x() > 0.0 ? 1 : -1;
            const double theta = std::atan2(n.y(), n.x());
            for (const ZoneSource& s : m_found.scanned) {
                if (s.kind != ZoneSource::Kind::Arc || s.zone != ev.zone || s.orientation != sense || s.flight.q.size() < 2)
                    continue;
                double ahead = wrapAngle(sense * (theta - s.q0));
                if (ahead > kTwoPi - 1e-6)
                    ahead = 0.0;
                const double swept = std::abs(s.flight.q.back() - s.flight.q.front());
                if (ahead > swept + 1e-9)
                    continue;
                const double pass = s.time + passTime(s, ahead);
                if (pass <= when + late)
                    return matched(pass - when);
            }
            return missed(fan, root, when, ev.p + ev.r * n, ZoneSource::Kind::Arc, ev.zone, -1, sense, theta);
        }
        // An edge: inside it (a touch at a corner is the corner's event).
        const double along = (end.x - ev.p).dot(ev.e);
        if (along <= 1e-6 * ev.r || along >= (1.0 - 1e-6) * ev.r)
            return true;
        const int sense = end.v.dot(ev.e) > 0.0 ? 1 : -1;
        for (const ZoneSource& s : m_found.scanned) {
            if (s.kind != ZoneSource::Kind::Edge || s.zone != ev.zone || s.index != ev.index || s.orientation != sense
                || s.flight.q.size() < 2)
                continue;
            const double ahead = sense * (along - s.q0);
            if (ahead < -1e-9 * ev.r || ahead > std::abs(s.flight.q.back() - s.flight.q.front()) + 1e-9 * ev.r)
                continue;
            const double pass = s.time + passTime(s, std::max(ahead, 0.0));
            if (pass <= when + late)
                return matched(pass - when);
        }
        return missed(fan, root, when, ev.p + along * ev.e, ZoneSource::Kind::Edge, ev.zone, ev.index, sense, along);
    }

    /// A flyable event the search did not have: the certificate fails, and the event is kept to
    /// seed the search with (all of them, up to kMaxSeeds, before it stops).
    bool missed(const Fan& fan, const EventRoot& root, double when, const Vec2& point, ZoneSource::Kind kind, int zone,
                int index, int orientation, double q)
    {
        ZoneSeed seed;
        seed.kind = kind;
        seed.parent = fan.source->id;
        seed.sigma = root.sigma;
        seed.t = root.s;
        seed.time = when;
        seed.zone = zone;
        seed.index = index;
        seed.orientation = orientation;
        seed.q = q;
        seed.point = point;
        m_seeds.push_back(seed);
        if (std::isnan(m_where.x())) {
            m_where = point;
            m_when = when;
        }
        if (static_cast<int>(m_seeds.size()) >= kMaxSeeds)
            return stop(ZoneCertificateGap::Missed, m_where, m_when);
        return true;
    }

    /// A flyable event the search had, `lateness` (h) later than the certificate's.
    bool matched(double lateness)
    {
        ++m_matched;
        m_slack += std::max(0.0, lateness);
        return true;
    }

    /// The time after its start at which a flight has gone `ahead` along its boundary.
    static double passTime(const ZoneSource& s, double ahead) { return s.flight.timeAt(s.q0 + s.orientation * ahead); }

    // --- cells ---------------------------------------------------------------------------------

    struct Cell {
        std::array<RayPoint, 4> c;     ///< a at s0, a at s1, b at s0, b at s1
        std::array<double, 4> sigma, s;
        double dSigma = 0.0, dS = 0.0;
        double error = 0.0, betaError = 0.0, velocityError = 0.0, chord = 0.0;
        Vec2 centre = Vec2::Zero();
        double radius = 0.0;
        double tLow = 0.0;
    };

    /// The bounds of a cell from its corners and the second differences in time around them.
    void bound(Cell& cell, double timeCurvature, double velocityCurvature) const
    {
        const FrontTuning tuning;
        const auto& c = cell.c;
        const double mBeta = std::max(hermiteCurvature(c[0].x, c[0].dx * cell.dSigma, c[2].x, c[2].dx * cell.dSigma),
                                      hermiteCurvature(c[1].x, c[1].dx * cell.dSigma, c[3].x, c[3].dx * cell.dSigma));
        const double mBetaV = std::max(hermiteCurvature(c[0].v, c[0].dv * cell.dSigma, c[2].v, c[2].dv * cell.dSigma),
                                       hermiteCurvature(c[1].v, c[1].dv * cell.dSigma, c[3].v, c[3].dv * cell.dSigma));
        cell.betaError = tuning.safety / 8.0 * mBeta;
        cell.error = cell.betaError + tuning.safety / 8.0 * timeCurvature + 1e-8 * m_scale;
        cell.velocityError = tuning.safety / 8.0 * (mBetaV + velocityCurvature) + 1e-8 * m_speed;
        cell.centre = 0.25 * (c[0].x + c[1].x + c[2].x + c[3].x);
        cell.radius = 0.0;
        for (const RayPoint& p : c)
            cell.radius = std::max(cell.radius, (p.x - cell.centre).norm());
        cell.chord = std::min((c[2].x - c[0].x).norm(), (c[3].x - c[1].x).norm());
    }

    enum class Verdict { Excluded, Open };

    /// Whether the cell may hold a root of the event.
    Verdict judge(const Cell& cell, const EventSpec& ev) const
    {
        const double reach = cell.radius + cell.error;
        const std::array<Vec2, 4> hull{cell.c[0].x, cell.c[1].x, cell.c[2].x, cell.c[3].x};
        switch (ev.kind) {
        case EventSpec::Kind::Target:
        case EventSpec::Kind::Corner:
            if ((ev.p - cell.centre).norm() > reach)
                return Verdict::Excluded;
            return hullDistance(ev.p, hull) > cell.error ? Verdict::Excluded : Verdict::Open;
        case EventSpec::Kind::Circle: {
            const double rho = (ev.p - cell.centre).norm();
            if (rho - reach > ev.r)
                return Verdict::Excluded;
            if (hullDistance(ev.p, hull) - cell.error > ev.r)
                return Verdict::Excluded;
            double farthest = 0.0;
            for (const Vec2& x : hull)
                farthest = std::max(farthest, (x - ev.p).norm());
            if (farthest + cell.error < ev.r)
                return Verdict::Excluded; // wholly inside: no touch of the boundary
            // The radial speed (x − c)·ẋ over the boxes of positions and velocities.
            double lo = 0.0, hi = 0.0;
            for (int i = 0; i < 2; ++i) {
                double xl = kInfinity, xh = -kInfinity, vl = kInfinity, vh = -kInfinity;
                for (const RayPoint& p : cell.c) {
                    xl = std::min(xl, p.x[i] - ev.p[i]);
                    xh = std::max(xh, p.x[i] - ev.p[i]);
                    vl = std::min(vl, p.v[i]);
                    vh = std::max(vh, p.v[i]);
                }
                xl -= cell.error;
                xh += cell.error;
                vl -= cell.velocityError;
                vh += cell.velocityError;
                const double products[] = {xl * vl, xl * vh, xh * vl, xh * vh};
                lo += *std::min_element(std::begin(products), std::end(products));
                hi += *std::max_element(std::begin(products), std::end(products));
            }
            if (lo > 0.0 || hi < 0.0)
                return Verdict::Excluded;
            return speedKeepsSign(cell, ev) ? Verdict::Excluded : Verdict::Open;
        }
        case EventSpec::Kind::Edge: {
            if (segmentDistance(cell.centre, ev.p, ev.q) > reach)
                return Verdict::Excluded;
            double gl = kInfinity, gh = -kInfinity, vl = kInfinity, vh = -kInfinity;
            for (const RayPoint& p : cell.c) {
                gl = std::min(gl, ev.n.dot(p.x - ev.p));
                gh = std::max(gh, ev.n.dot(p.x - ev.p));
                vl = std::min(vl, ev.n.dot(p.v));
                vh = std::max(vh, ev.n.dot(p.v));
            }
            if (gl - cell.error > 0.0 || gh + cell.error < 0.0)
                return Verdict::Excluded;
            if (vl - cell.velocityError > 0.0 || vh + cell.velocityError < 0.0)
                return Verdict::Excluded;
            return speedKeepsSign(cell, ev) ? Verdict::Excluded : Verdict::Open;
        }
        }
        return Verdict::Open;
    }

    /// The normal speed of a graze (the second residual) keeps one sign over the cell: its corner
    /// values, each with its exact derivatives along the fan and in time, bound it as the positions
    /// bound x (§ The cell test: the bilinear interpolant within `safety` times the cubic-Hermite
    /// second differences along the cell's edges). Tighter than the boxes near a tangency, where
    /// the ray's motion is along the boundary.
    bool speedKeepsSign(const Cell& cell, const EventSpec& ev) const
    {
        std::array<double, 4> g{};
        std::array<double, 4> dSigma{}, dS{};
        for (std::size_t i = 0; i < 4; ++i) {
            Vec2 r;
            Mat2 d;
            residual(ev, cell.c[i], r, d);
            g[i] = r.y();
            dSigma[i] = d(1, 0) * cell.dSigma;
            dS[i] = d(1, 1) * cell.dS;
        }
        const auto hermite = [](double f0, double d0, double f1, double d1) {
            const double df = f1 - f0;
            return std::max(std::abs(6.0 * df - 4.0 * d0 - 2.0 * d1), std::abs(-6.0 * df + 2.0 * d0 + 4.0 * d1));
        };
        // Corners: 0 = (a, s0), 1 = (a, s1), 2 = (b, s0), 3 = (b, s1).
        const double across = std::max(hermite(g[0], dSigma[0], g[2], dSigma[2]), hermite(g[1], dSigma[1], g[3], dSigma[3]));
        const double along = std::max(hermite(g[0], dS[0], g[1], dS[1]), hermite(g[2], dS[2], g[3], dS[3]));
        const double error = FrontTuning{}.safety / 8.0 * (across + along) + 1e-8 * m_speed;
        const double lo = *std::min_element(g.begin(), g.end()), hi = *std::max_element(g.begin(), g.end());
        return lo > error || hi < -error;
    }

    /// Kantorovich: the root is the only one in the cell when ‖D(r)⁻¹(D(c) − D(r))‖ ≤ 1/2 (in the
    /// cell's units) at its corners and the root lies within one cell of it.
    bool explains(const EventRoot& root, const Cell& cell, const EventSpec& ev) const
    {
        const double sLo = std::min(cell.s[0], cell.s[1]), sHi = std::max(cell.s[0], cell.s[1]);
        const double gLo = std::min(cell.sigma[0], cell.sigma[2]), gHi = std::max(cell.sigma[0], cell.sigma[2]);
        if (root.s < sLo - cell.dS || root.s > sHi + cell.dS || root.sigma < gLo - cell.dSigma || root.sigma > gHi + cell.dSigma)
            return false;
        Mat2 scale = Mat2::Zero();
        scale(0, 0) = cell.dSigma;
        scale(1, 1) = cell.dS;
        const Mat2 dr = root.jacobian * scale;
        if (!(std::abs(dr.determinant()) > 1e-300))
            return false;
        const Mat2 inv = dr.inverse();
        for (const RayPoint& p : cell.c) {
            Vec2 g;
            Mat2 d;
            residual(ev, p, g, d);
            const Mat2 m = inv * (d * scale - dr);
            const double norm = std::max(std::abs(m(0, 0)) + std::abs(m(0, 1)), std::abs(m(1, 0)) + std::abs(m(1, 1)));
            if (!(norm <= 0.5))
                return false;
        }
        return true;
    }

    /// A cell of interval i of the fan at slab k.
    Cell makeCell(const Fan& fan, std::size_t i, int k) const
    {
        const CertRay& a = fan.rays[i];
        const CertRay& b = fan.rays[i + 1];
        Cell cell;
        const std::size_t k0 = static_cast<std::size_t>(k), k1 = k0 + 1;
        cell.c = {a.point[k0], a.point[k1], b.point[k0], b.point[k1]};
        cell.sigma = {a.sigma, a.sigma, b.sigma, b.sigma};
        cell.s = {k * fan.ds, (k + 1) * fan.ds, k * fan.ds, (k + 1) * fan.ds};
        cell.dSigma = b.sigma - a.sigma;
        cell.dS = fan.ds;
        const auto second = [&](const CertRay& r, std::size_t j, bool velocity) {
            const std::size_t m = std::clamp<std::size_t>(j, 1, r.point.size() - 2);
            const auto& p = r.point;
            return velocity ? secondDifference(p[m - 1].v, p[m].v, p[m + 1].v) : secondDifference(p[m - 1].x, p[m].x, p[m + 1].x);
        };
        double mt = 0.0, mv = 0.0;
        for (const CertRay* r : {&a, &b})
            for (std::size_t j : {k0, k1}) {
                mt = std::max(mt, second(*r, j, false));
                mv = std::max(mv, second(*r, j, true));
            }
        bound(cell, mt, mv);
        cell.tLow = std::min(a.t0, b.t0) + k * fan.ds;
        return cell;
    }

    /// The open event of a cell resolved: explained by a root found (Newton's from the cell if
    /// none explains it yet), or by sampling the cell finer in time and resolving each part.
    bool resolve(Fan& fan, std::size_t i, int k, const Cell& cell, int event, bool refine)
    {
        const EventSpec& ev = m_events[static_cast<std::size_t>(event)];
        const auto explained = [&](const Cell& c) {
            return std::any_of(fan.roots.begin(), fan.roots.end(),
                               [&](const EventRoot& r) { return r.event == event && explains(r, c, ev); });
        };
        if (explained(cell))
            return true;
        const double sigmaMid = 0.5 * (cell.sigma[0] + cell.sigma[2]);
        const double sMid = 0.5 * (cell.s[0] + cell.s[1]);
        if (auto root = newton(fan, event, sigmaMid, sMid, cell.dSigma, cell.dS)) {
            const bool known = std::any_of(fan.roots.begin(), fan.roots.end(), [&](const EventRoot& r) {
                return r.event == event && std::abs(r.sigma - root->sigma) <= 1e-9 * (fan.hi - fan.lo)
                    && std::abs(r.s - root->s) <= 1e-9 * fan.longest;
            });
            if (!known) {
                fan.roots.push_back(*root);
                if (!account(fan, *root))
                    return false;
            }
            if (explained(cell))
                return true;
        }
        if (m_gap != ZoneCertificateGap::None || !refine)
            return false;
        // Finer in time: the cell's two rays sampled m times across the slab.
        for (int m : {8, 64, 512}) {
            std::vector<JacobiState> sa, sb;
            const CertRay& a = fan.rays[i];
            const CertRay& b = fan.rays[i + 1];
            if (!subSample(fan, a, k, m, sa) || !subSample(fan, b, k, m, sb))
                return false;
            bool all = true;
            for (int j = 0; j < m && all; ++j) {
                Cell sub;
                sub.c = {derive(sa[static_cast<std::size_t>(j)]), derive(sa[static_cast<std::size_t>(j) + 1]),
                         derive(sb[static_cast<std::size_t>(j)]), derive(sb[static_cast<std::size_t>(j) + 1])};
                const double h = fan.ds / m, s0 = k * fan.ds + j * h;
                sub.sigma = cell.sigma;
                sub.s = {s0, s0 + h, s0, s0 + h};
                sub.dSigma = cell.dSigma;
                sub.dS = h;
                // The second differences in time within the slab, in units of the finer step.
                double mt = 0.0, mv = 0.0;
                for (const auto* st : {&sa, &sb})
                    for (int jj : {j, j + 1}) {
                        const int c = std::clamp(jj, 1, m - 1);
                        const RayPoint p0 = derive((*st)[static_cast<std::size_t>(c) - 1]);
                        const RayPoint p1 = derive((*st)[static_cast<std::size_t>(c)]);
                        const RayPoint p2 = derive((*st)[static_cast<std::size_t>(c) + 1]);
                        mt = std::max(mt, secondDifference(p0.x, p1.x, p2.x));
                        mv = std::max(mv, secondDifference(p0.v, p1.v, p2.v));
                    }
                bound(sub, mt, mv);
                ++m_cells;
                if (judge(sub, ev) == Verdict::Excluded)
                    continue;
                all = resolve(fan, i, k, sub, event, false);
            }
            if (all)
                return true;
            if (m_gap != ZoneCertificateGap::None)
                return false;
        }
        return false;
    }

    /// The states of ray r at m + 1 equal steps across slab k, from its sample at s_k.
    bool subSample(const Fan& fan, const CertRay& r, int k, int m, std::vector<JacobiState>& out)
    {
        namespace odeint = boost::numeric::odeint;
        const JacobiRhs<Field> rhs{&m_field, m_V, 1.0, m_clock};
        JacobiDopri5 stepper(JacobiErrorChecker(1e-12 * m_scale, 1e-11));
        JacobiState st = r.state[static_cast<std::size_t>(k)];
        out.assign(1, st);
        double now = k * fan.ds, dt = fan.ds / m;
        std::size_t steps = 0;
        for (int j = 1; j <= m; ++j) {
            const double to = k * fan.ds + j * fan.ds / m;
            while (now < to) {
                if (++steps > 100000)
                    return false;
                dt = std::min(dt, to - now);
                int rejected = 0;
                while (stepper.try_step(rhs, st, now, dt) == odeint::fail)
                    if (++rejected > 500)
                        return false;
                if (to - now <= 1e-15 * to)
                    now = to;
            }
            out.push_back(st);
        }
        m_steps += static_cast<std::int64_t>(steps);
        return true;
    }

    /// Covers the fan: every interval between neighbouring rays, slab after slab.
    bool checkFan(Fan& fan)
    {
        const double width = fan.hi - fan.lo;
        for (std::size_t i = 0; i + 1 < fan.rays.size();) {
            if (m_gap != ZoneCertificateGap::None)
                return false;
            const CertRay& a = fan.rays[i];
            const CertRay& b = fan.rays[i + 1];
            if (a.failed || b.failed) {
                // The last departures of a flight, where the wind stops allowing its track:
                // nothing leaves between two of them.
                if (!fan.periodic && a.failed && b.failed) {
                    ++i;
                    continue;
                }
                if (fan.periodic || !(b.sigma - a.sigma > 1e-9 * width))
                    return stop(ZoneCertificateGap::Failed, fan.source->point);
                if (!split(fan, i))
                    return false;
                continue;
            }
            bool halve = false;
            const int slabs = static_cast<int>(std::min(a.point.size(), b.point.size())) - 1;
            if (slabs < fan.slabs)
                return stop(ZoneCertificateGap::Failed, a.point.back().x);
            for (int k = 0; k < fan.slabs && !halve; ++k) {
                if (++m_cells > m_budget.cells)
                    return stop(ZoneCertificateGap::Budget);
                const Cell cell = makeCell(fan, i, k);
                // Of no use: nothing in it can reach B before the best arrival.
                const double toB = std::max(0.0, (m_B - cell.centre).norm() - cell.radius - cell.error);
                if (cell.tLow + toB / m_speed >= m_best)
                    continue;
                // Dead: every ray in it is inside a zone, so it entered one before.
                bool dead = false;
                for (std::size_t z = 0; z < m_sc.obstacles.size() && !dead; ++z) {
                    const Disc& d = m_bounds[z];
                    if ((cell.centre - d.centre).norm() > d.radius)
                        continue;
                    dead = shapeClearance(m_sc.obstacles.shapes[z], cell.centre) < -(cell.radius + cell.error);
                }
                if (dead)
                    break;
                for (int event : fan.events) {
                    const EventSpec& ev = m_events[static_cast<std::size_t>(event)];
                    if (ev.kind != EventSpec::Kind::Target && ev.zone >= 0) {
                        const Disc& d = m_bounds[static_cast<std::size_t>(ev.zone)];
                        if ((cell.centre - d.centre).norm() > d.radius + cell.radius + cell.error)
                            continue;
                    }
                    if (judge(cell, ev) == Verdict::Excluded)
                        continue;
                    const bool straight = cell.betaError <= std::max(0.25 * cell.chord, 1e-9 * m_scale);
                    if (straight && resolve(fan, i, k, cell, event, true))
                        continue;
                    if (m_gap != ZoneCertificateGap::None)
                        return false;
                    if (!(cell.dSigma > 1e-10 * width))
                        return stop(ZoneCertificateGap::Unresolved, cell.centre, cell.tLow);
                    halve = true;
                    break;
                }
            }
            if (halve) {
                if (!split(fan, i))
                    return false;
                continue;
            }
            ++i;
        }
        return true;
    }

    /// A new ray halfway between rays i and i + 1.
    bool split(Fan& fan, std::size_t i)
    {
        CertRay mid;
        mid.sigma = 0.5 * (fan.rays[i].sigma + fan.rays[i + 1].sigma);
        if (!trace(fan, mid))
            return false;
        fan.rays.insert(fan.rays.begin() + static_cast<std::ptrdiff_t>(i) + 1, std::move(mid));
        return true;
    }

    const Scenario& m_sc;
    const Field& m_field;
    const ZoneSearchResult& m_found;
    const std::vector<ZoneSource>& m_skip;
    const std::atomic<bool>* m_cancel;
    ZoneCertificateBudget m_budget;
    double m_V, m_scale = 1.0, m_speed = 1.0, m_best = kInfinity, m_clock = 0.0;
    Vec2 m_B;
    std::vector<EventSpec> m_events;
    std::vector<Disc> m_bounds;
    std::vector<std::vector<Vec2>> m_polygons;
    ZoneCertificateGap m_gap = ZoneCertificateGap::None;
    Vec2 m_where{kNaN, kNaN};
    double m_when = kNaN;
    int m_fans = 0, m_rays = 0, m_newton = 0, m_eventsFound = 0, m_matched = 0;
    long long m_cells = 0;
    std::int64_t m_steps = 0;
    double m_slack = 0.0;
    std::vector<ZoneSeed> m_seeds;
};

} // namespace

ZoneCertificate certifyAroundZones(const Scenario& scenario, const ZoneSearchResult& found, double best,
                                   const ZoneCertificateBudget& budget, const std::vector<ZoneSource>& checked,
                                   const std::atomic<bool>* cancel)
{
    return withConcreteField(*scenario.field, [&](const auto& field) {
        using Field = std::decay_t<decltype(field)>;
        Certifier<Field> c(scenario, field, found, best, budget, checked, cancel);
        return c.run();
    });
}

} // namespace zermelo::detail
