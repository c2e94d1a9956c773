#include "zone_edit.h"

#include "language.h"

#include <algorithm>
#include <cmath>

namespace zermelo::model {

int circleSegments(double radiusPixels)
{
    if (!(radiusPixels > 0.0) || !std::isfinite(radiusPixels))
        return 24;
    // r (1 − cos(π/n)) ≤ 0.25 px  ⇔  n ≥ π / acos(1 − 0.25/r).
    const double c = 1.0 - 0.25 / radiusPixels;
    if (c <= 0.0)
        return 24;
    const double n = std::ceil(kPi / std::acos(c));
    return static_cast<int>(std::clamp(n, 24.0, static_cast<double>(kMaxCircleSegments)));
}

std::vector<Vec2> circleOutline(const CircleZone& circle, int segments)
{
    segments = std::max(segments, 3);
    std::vector<Vec2> out;
    out.reserve(static_cast<std::size_t>(segments));
    for (int k = 0; k < segments; ++k) {
        const double a = 2.0 * kPi * k / segments;
        out.emplace_back(circle.center.x() + circle.radius * std::cos(a), circle.center.y() + circle.radius * std::sin(a));
    }
    return out;
}

ObstacleShape translatedShape(const ObstacleShape& shape, const Vec2& delta)
{
    if (const auto* c = std::get_if<CircleZone>(&shape))
        return CircleZone{c->center + delta, c->radius};
    PolygonZone p = std::get<PolygonZone>(shape);
    for (Vec2& v : p.vertices)
        v += delta;
    return p;
}

Vec2 shapeCentre(const ObstacleShape& shape)
{
    if (const auto* c = std::get_if<CircleZone>(&shape))
        return c->center;
    const auto& v = std::get<PolygonZone>(shape).vertices;
    Vec2 sum(0.0, 0.0);
    for (const Vec2& p : v)
        sum += p;
    return v.empty() ? sum : Vec2(sum / static_cast<double>(v.size()));
}

CircleZone newCircleZone(const ScenarioState& state, const Box& view)
{
    const double r = 0.1 * std::min(view.width(), view.height());
    const Vec2 centre(0.5 * (view.xMin + view.xMax), 0.5 * (view.yMin + view.yMax));
    std::vector<Vec2> points{state.start, state.target};
    points.insert(points.end(), state.extraStarts.begin(), state.extraStarts.end());
    const auto free = [&](const Vec2& c) {
        for (const Vec2& p : points)
            if ((p - c).norm() < 1.3 * r)
                return false;
        return state.obstacles.clearance(c) >= 1.05 * r;
    };
    // A grid of 9 × 9 spots over the inner 70 % of the view, nearest to the centre first.
    std::vector<Vec2> spots;
    constexpr int n = 9;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            spots.emplace_back(view.xMin + view.width() * (0.15 + 0.7 * i / (n - 1)),
                               view.yMin + view.height() * (0.15 + 0.7 * j / (n - 1)));
    std::stable_sort(spots.begin(), spots.end(),
                     [&centre](const Vec2& a, const Vec2& b) { return (a - centre).norm() < (b - centre).norm(); });
    spots.insert(spots.begin(), centre);
    for (const Vec2& c : spots)
        if (free(c))
            return CircleZone{c, r};
    return CircleZone{centre, r};
}

QString zoneDescription(const ObstacleShape& shape, int index)
{
    if (const auto* c = std::get_if<CircleZone>(&shape))
        return ZoneText::tr("No-fly zone %1 (circle, centre (%2, %3) km, radius %4 km)")
            .arg(index + 1)
            .arg(formatReadable(c->center.x()), formatReadable(c->center.y()), formatReadable(c->radius));
    const auto& p = std::get<PolygonZone>(shape);
    return ZoneText::tr("No-fly zone %1 (polygon, %2 corners)").arg(index + 1).arg(p.vertices.size());
}

} // namespace zermelo::model
