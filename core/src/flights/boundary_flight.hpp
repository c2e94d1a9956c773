/// The flight along a no-fly zone's boundary with the heading that holds the ground track on it
/// (core/MATH.md § No-fly zones, "The shape of a fastest path"): a circle's arc or a polygon's
/// edge, integrated in time (not part of the public API).
#pragma once

#include "zermelo/base/types.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace zermelo::detail {

/// One piece of a zone's boundary: a circle (position q: the angle of the point from the centre)
/// or the edge from a to b (q: the distance from a). orientation +1 flies counter-clockwise round
/// the circle or from a towards b, −1 the other way.
struct BoundaryPiece {
    bool circle = true;
    Vec2 center{0.0, 0.0};
    double radius = 1.0;
    Vec2 a{0.0, 0.0}, b{1.0, 0.0};
    int orientation = 1;

    double edgeLength() const { return (b - a).norm(); }

    /// The point at position q and the unit direction of the flight's motion there.
    void frame(double q, Vec2& point, Vec2& track) const
    {
        if (circle) {
            const Vec2 n(std::cos(q), std::sin(q));
            point = center + radius * n;
            track = orientation * Vec2(-n.y(), n.x());
        } else {
            const Vec2 e = (b - a) / edgeLength();
            point = a + e * q;
            track = orientation * e;
        }
    }
};

/// A flight along a boundary piece: the time u from its start against the position q, with the
/// rate dq/du at the nodes of the integration. Between nodes q is the cubic Hermite polynomial on
/// the values and rates.
struct BoundaryFlight {
    std::vector<double> u, q, dq;
    bool reachesCorner = false; ///< an edge flown to its far end

    double duration() const { return u.empty() ? 0.0 : u.back(); }

    double along(double uu) const
    {
        if (u.size() < 2)
            return q.empty() ? kNaN : q.front();
        const auto it = std::upper_bound(u.begin(), u.end(), uu);
        const std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(it - u.begin()), 1, u.size() - 1) - 1;
        const double h = u[i + 1] - u[i];
        if (h <= 0.0)
            return q[i];
        const double s = std::clamp((uu - u[i]) / h, 0.0, 1.0);
        const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
        const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
        return h00 * q[i] + h10 * h * dq[i] + h01 * q[i + 1] + h11 * h * dq[i + 1];
    }

    /// The first time the flight is at position target (q monotone along it), by bisection; the
    /// flight's duration when it never gets there.
    double timeAt(double target) const
    {
        if (q.size() < 2)
            return duration();
        const double sense = q.back() >= q.front() ? 1.0 : -1.0;
        if (sense * (target - q.back()) > 0.0)
            return duration();
        double lo = 0.0, hi = duration();
        for (int k = 0; k < 60; ++k) {
            const double mid = 0.5 * (lo + hi);
            (sense * (along(mid) - target) < 0.0 ? lo : hi) = mid;
        }
        return hi;
    }

    /// Ends the flight at time uEnd (the node there interpolated).
    void truncate(double uEnd)
    {
        if (u.size() < 2 || !(uEnd < u.back()))
            return;
        const double qEnd = along(uEnd);
        std::size_t keep = 1;
        while (keep < u.size() && u[keep] < uEnd)
            ++keep;
        const double rate = dq[keep - 1];
        u.resize(keep);
        q.resize(keep);
        dq.resize(keep);
        if (uEnd > u.back()) {
            u.push_back(uEnd);
            q.push_back(qEnd);
            dq.push_back(rate);
        }
        reachesCorner = false;
    }
};

/// Flies a boundary piece from position q0 for at most tMax by the classical Runge–Kutta method
/// in time, at most 1/720 of a turn or 1/200 of the edge a step and at most `maxNodes` nodes.
/// speed(p, track, u) is the ground speed along the unit track at p at the flight's time u (≤ 0
/// or NaN where the wind does not allow the track); blocked(p) tells a point inside another
/// zone. The flight ends where the track cannot be flown, at a blocked point, after a full turn,
/// at the edge's far end (reachesCorner) or at tMax.
template <class Speed, class Blocked>
BoundaryFlight flyBoundary(const BoundaryPiece& piece, double q0, double tMax, const Speed& speed, const Blocked& blocked,
                           int maxNodes = 20000)
{
    BoundaryFlight f;
    const double scale = piece.circle ? piece.radius : 1.0;
    const double length = piece.circle ? 0.0 : piece.edgeLength();
    const double end = piece.orientation > 0 ? length : 0.0;
    const double step = piece.circle ? kTwoPi / 720.0 : length / 200.0;
    const auto rate = [&](double q, double u) {
        Vec2 p, track;
        piece.frame(q, p, track);
        const double g = speed(p, track, u);
        return g > 0.0 ? piece.orientation * g / scale : kNaN;
    };
    double q = q0, u = 0.0;
    double r = rate(q, u);
    if (!std::isfinite(r))
        return f;
    f.u.push_back(0.0);
    f.q.push_back(q);
    f.dq.push_back(r);
    while (u < tMax && static_cast<int>(f.u.size()) < maxNodes) {
        double h = step / std::abs(r);
        if (!piece.circle) {
            const double left = std::abs(end - q);
            if (left <= 1e-12 * length) {
                f.reachesCorner = true;
                break;
            }
            h = std::min(h, left / std::abs(r));
        }
        h = std::min(h, tMax - u);
        const double k1 = r, k2 = rate(q + 0.5 * h * k1, u + 0.5 * h), k3 = rate(q + 0.5 * h * k2, u + 0.5 * h);
        const double k4 = rate(q + h * k3, u + h);
        if (!std::isfinite(k2) || !std::isfinite(k3) || !std::isfinite(k4))
            break;
        double qn = q + h * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0;
        if (!piece.circle && (qn - end) * piece.orientation > 0.0)
            qn = end;
        if (piece.circle && std::abs(qn - q0) >= kTwoPi)
            break;
        Vec2 p, track;
        piece.frame(qn, p, track);
        if (blocked(p))
            break;
        const double rn = rate(qn, u + h);
        if (!std::isfinite(rn))
            break;
        q = qn;
        u += h;
        r = rn;
        f.u.push_back(u);
        f.q.push_back(q);
        f.dq.push_back(r);
    }
    if (!piece.circle && std::abs(end - q) <= 1e-12 * length)
        f.reachesCorner = true;
    return f;
}

} // namespace zermelo::detail
