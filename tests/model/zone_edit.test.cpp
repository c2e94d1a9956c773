// The window's editing of no-fly zones without widgets: circles fine enough for their pixels, the
// place of a new circle, shapes moved, and the words for a zone.
#include "zone_edit.h"

#include "test_support.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace zermelo;
using namespace zermelo::model;

TEST_CASE("Zone editing: a circle's polygon strays at most a quarter of a pixel, at any size", "[model][zones]")
{
    for (const double radiusPixels : {0.5, 3.0, 20.0, 150.0, 1000.0, 30000.0}) {
        const int n = circleSegments(radiusPixels);
        CHECK(n >= 24);
        CHECK(n <= kMaxCircleSegments);
        // Measured on the outline itself (in pixels: a circle of that radius about the origin):
        // the middle of every chord lies within 0.25 px of the circle.
        const std::vector<Vec2> outline = circleOutline(CircleZone{Vec2(0.0, 0.0), radiusPixels}, n);
        REQUIRE(static_cast<int>(outline.size()) == n);
        double worst = 0.0;
        for (std::size_t k = 0; k < outline.size(); ++k) {
            const Vec2 a = outline[k], b = outline[(k + 1) % outline.size()];
            CHECK(a.norm() == Approx(radiusPixels).epsilon(1e-12));
            worst = std::max(worst, radiusPixels - (0.5 * (a + b)).norm());
        }
        CHECK(worst <= 0.25 + 1e-9);
        // And not far finer than needed, below the cap: half the segments would stray further.
        if (n > 24 && n < kMaxCircleSegments)
            CHECK(radiusPixels * (1.0 - std::cos(2.0 * kPi / n)) > 0.25);
    }
    // Counter-clockwise from due east.
    const std::vector<Vec2> c = circleOutline(CircleZone{Vec2(1.0, 2.0), 0.5}, 4);
    CHECK(c[0].x() == Approx(1.5));
    CHECK(c[1].y() == Approx(2.5));
    CHECK(twiceSignedArea(c) > 0.0);
    CHECK(circleSegments(0.0) == 24);
    CHECK(circleSegments(std::nan("")) == 24);
}

TEST_CASE("Zone editing: a new circle goes where it covers neither A, B, a start nor a zone", "[model][zones]")
{
    ScenarioState s = ScenarioState::defaults(); // A (−2, 0.8), B (0, 0): B at the view's centre
    const Box view{-2.5, 2.5, -2.5, 2.5};
    const auto clear = [&s](const CircleZone& c) {
        for (const Vec2& p : {s.start, s.target})
            if ((p - c.center).norm() < 1.3 * c.radius)
                return false;
        return s.obstacles.clearance(c.center) >= 1.05 * c.radius;
    };
    CircleZone first = newCircleZone(s, view);
    CHECK(first.radius == Approx(0.5));
    CHECK(clear(first));
    CHECK(view.contains(first.center));
    // The nearest free spot: no grid spot nearer the centre is free (B covers the centre).
    CHECK((first.center - Vec2(0.0, 0.0)).norm() <= 1.0 + 1e-9);
    // The next one keeps clear of the first.
    s.obstacles.shapes.push_back(first);
    const CircleZone second = newCircleZone(s, view);
    CHECK(clear(second));
    CHECK((second.center - first.center).norm() >= 2.05 * first.radius - 1e-9);
    // With B away from the centre, the centre itself.
    s.obstacles = {};
    s.target = Vec2(2.0, 2.0);
    const CircleZone centred = newCircleZone(s, view);
    CHECK(centred.center == Vec2(0.0, 0.0));
}

TEST_CASE("Zone editing: shapes moved by a vector, and their words", "[model][zones]")
{
    model::test::IsolatedSettings settings;
    const ObstacleShape c = translatedShape(CircleZone{Vec2(1.0, 2.0), 0.5}, Vec2(0.25, -1.0));
    CHECK(std::get<CircleZone>(c) == CircleZone{Vec2(1.25, 1.0), 0.5});
    const ObstacleShape p = translatedShape(PolygonZone{{Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)}}, Vec2(2.0, 3.0));
    CHECK(std::get<PolygonZone>(p) == PolygonZone{{Vec2(2, 3), Vec2(3, 3), Vec2(2, 4)}});
    CHECK(shapeCentre(p).x() == Approx(7.0 / 3.0));
    CHECK(shapeCentre(p).y() == Approx(10.0 / 3.0));
    CHECK(zoneDescription(c, 1) == QStringLiteral("No-fly zone 2 (circle, centre (1.25, 1) km, radius 0.5 km)"));
    CHECK(zoneDescription(p, 0) == QStringLiteral("No-fly zone 1 (polygon, 3 corners)"));
}
