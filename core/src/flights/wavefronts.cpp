// Wavefronts of a family: its members' positions at one time, joined in heading order.
#include "zermelo/flights/wavefronts.hpp"

#include <algorithm>
#include <cmath>

namespace zermelo {

namespace {

using Points = std::vector<std::optional<Vec2>>;

/// The front closes on itself when the members go all the way round: the step from the last
/// heading back to the first (through 2π) is no larger than the largest step between members.
bool goesAllTheWayRound(const Family& family)
{
    const std::size_t n = family.members.size();
    if (n < 3)
        return false;
    double largest = 0.0;
    for (std::size_t i = 1; i < n; ++i)
        largest = std::max(largest, family.members[i].heading - family.members[i - 1].heading);
    const double wrap = family.members.front().heading + kTwoPi - family.members.back().heading;
    return wrap > 0.0 && wrap <= 1.5 * largest;
}

/// A path's position at τ, linearly interpolated in time between the samples that bracket it;
/// none where it does not reach τ.
std::optional<Vec2> positionAt(const std::vector<PathSample>& path, double tau, double slack)
{
    if (path.empty() || !std::isfinite(tau) || tau < path.front().t - slack || tau > path.back().t + slack)
        return std::nullopt;
    const auto hi = std::upper_bound(path.begin(), path.end(), tau, [](double t, const PathSample& s) { return t < s.t; });
    if (hi == path.begin())
        return path.front().position();
    if (hi == path.end())
        return path.back().position();
    const PathSample& a = *(hi - 1);
    const PathSample& b = *hi;
    const double u = b.t > a.t ? (tau - a.t) / (b.t - a.t) : 0.0;
    return (1.0 - u) * a.position() + u * b.position();
}

/// Each member's position at τ.
void positionsAt(const std::vector<FamilyMember>& members, double tau, double slack, Points& points)
{
    points.resize(members.size());
    for (std::size_t i = 0; i < members.size(); ++i)
        points[i] = positionAt(members[i].path, tau, slack);
}

/// A fan round a zone at τ: its members' positions in the order of their departures and, along a
/// circle, the point the flight along the boundary has reached. Round a circle the points inside
/// it are put back on it: the chords of the boundary's samples cut it, and so does a member's
/// first chord where the member curves towards the circle (less than the circle does, or it
/// would have stopped: cutAtZones).
void fanPositionsAt(const DiffractedFan& fan, const Family& family, double tau, double slack, Points& points)
{
    positionsAt(fan.members, tau, slack, points);
    if (fan.corner || fan.zone < 1 || static_cast<std::size_t>(fan.zone) > family.obstacles.size())
        return;
    const auto* circle = std::get_if<CircleZone>(&family.obstacles.shapes[static_cast<std::size_t>(fan.zone - 1)]);
    if (!circle)
        return;
    const auto onCircle = [circle](std::optional<Vec2>& p) {
        if (p && (*p - circle->center).norm() < circle->radius && (*p - circle->center).norm() > 0.0)
            *p = circle->center + circle->radius * (*p - circle->center).normalized();
    };
    for (auto& p : points)
        onCircle(p);
    if (fan.boundary.empty())
        return;
    auto p = positionAt(fan.boundary, tau, slack);
    onCircle(p);
    points.push_back(p);
}

/// The points joined into polylines: neighbours are linked when both exist, (with the gap test)
/// lie within maxGap and the segment between them enters no zone of the family's; a front that
/// closes and is linked all round is one closed ring.
std::vector<std::vector<Vec2>> link(const Points& points, bool closes, bool gapTest, double maxGap, const Family& family)
{
    const std::size_t n = points.size();
    const auto linked = [&](std::size_t i, std::size_t j) {
        return points[i] && points[j] && (!gapTest || (*points[i] - *points[j]).norm() <= maxGap)
            && (family.obstacles.empty() || family.obstacles.segmentClear(*points[i], *points[j], family.obstacleTolerance));
    };
    std::vector<std::vector<Vec2>> segments;
    std::size_t start = 0;
    bool cyclic = false;
    if (closes) {
        std::size_t breakAt = n;
        for (std::size_t i = 0; i < n; ++i)
            if (!linked(i, (i + 1) % n)) {
                breakAt = i;
                break;
            }
        if (breakAt == n) {
            std::vector<Vec2> ring;
            ring.reserve(n + 1);
            for (std::size_t i = 0; i < n; ++i)
                ring.push_back(*points[i]);
            ring.push_back(*points[0]);
            segments.push_back(std::move(ring));
            return segments;
        }
        start = (breakAt + 1) % n;
        cyclic = true;
    }
    std::vector<Vec2> current;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = cyclic ? (start + k) % n : k;
        if (!points[i])
            continue;
        current.push_back(*points[i]);
        if (k + 1 == n || !linked(i, (i + 1) % n)) {
            segments.push_back(std::move(current));
            current.clear();
        }
    }
    return segments;
}

} // namespace

std::vector<Wavefront> wavefronts(const Family& family, const std::vector<double>& times, double maxGap)
{
    const bool gapTest = maxGap > 0.0 && std::isfinite(maxGap);
    const bool closes = goesAllTheWayRound(family);
    std::vector<Wavefront> out;
    out.reserve(times.size());
    const double slack = 1e-12 * std::max(1.0, std::abs(family.duration));
    Points points;
    for (const double tau : times) {
        positionsAt(family.members, tau, slack, points);
        Wavefront w{tau, link(points, closes, gapTest, maxGap, family), {}, {}};
        for (const DiffractedFan& fan : family.diffracted) {
            fanPositionsAt(fan, family, tau, slack, points);
            for (auto& segment : link(points, false, gapTest, maxGap, family))
                if (segment.size() >= 2) {
                    w.diffracted.push_back(std::move(segment));
                    w.diffractedZones.push_back(fan.zone);
                }
        }
        out.push_back(std::move(w));
    }
    return out;
}

} // namespace zermelo
