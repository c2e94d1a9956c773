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

/// Each member's position at τ, linearly interpolated in time between the samples that bracket
/// it; none where the member does not reach τ.
void positionsAt(const Family& family, double tau, Points& points)
{
    const double slack = 1e-12 * std::max(1.0, std::abs(family.duration));
    for (std::size_t i = 0; i < family.members.size(); ++i) {
        const auto& path = family.members[i].path;
        points[i].reset();
        if (path.empty() || !std::isfinite(tau) || tau < path.front().t - slack || tau > path.back().t + slack)
            continue;
        const auto hi = std::upper_bound(path.begin(), path.end(), tau, [](double t, const PathSample& s) { return t < s.t; });
        if (hi == path.begin()) {
            points[i] = path.front().position();
        } else if (hi == path.end()) {
            points[i] = path.back().position();
        } else {
            const PathSample& a = *(hi - 1);
            const PathSample& b = *hi;
            const double u = b.t > a.t ? (tau - a.t) / (b.t - a.t) : 0.0;
            points[i] = (1.0 - u) * a.position() + u * b.position();
        }
    }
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
    Points points(family.members.size());
    for (const double tau : times) {
        positionsAt(family, tau, points);
        out.push_back(Wavefront{tau, link(points, closes, gapTest, maxGap, family)});
    }
    return out;
}

} // namespace zermelo
