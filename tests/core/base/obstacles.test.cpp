// No-fly zones: their geometry against dense sampling, their validation and their spelling.
#include "zermelo/base/obstacles.hpp"
#include "zermelo/base/scenario.hpp"
#include "zermelo/fields/wind_field.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace zermelo;

namespace {

const ObstacleShape kDisk = CircleZone{{1.0, 0.5}, 0.75};
// A non-convex "U" open upwards, given clockwise.
const ObstacleShape kU = PolygonZone{{{-1, 0}, {-1, 2}, {-0.5, 2}, {-0.5, 0.5}, {0.5, 0.5}, {0.5, 2}, {1, 2}, {1, 0}}};

/// The segment sampled at 4001 points: does any lie deeper than `depth` inside a shape?
bool sampledEntry(const Obstacles& zones, const Vec2& a, const Vec2& b, double depth)
{
    for (int k = 0; k <= 4000; ++k)
        if (zones.clearance(a + (k / 4000.0) * (b - a)) < -depth)
            return true;
    return false;
}

} // namespace

TEST_CASE("a point's clearance is its distance to the boundary, negative inside", "[obstacles]")
{
    const Obstacles zones{{kDisk, kU}};
    CHECK(zones.clearance({1.0, 0.5}) == Approx(-0.75));
    CHECK(zones.clearance({1.0, 3.0}) == Approx(1.0));
    // Inside the U's notch: outside the polygon, 0.5 from either arm, 0.5 above the bottom... and
    // the disk is nearer.
    const Vec2 notch{0.0, 1.5};
    CHECK(shapeClearance(kU, notch) == Approx(0.5));
    CHECK(shapeClearance(kU, {-0.75, 1.0}) == Approx(-0.25));
    CHECK(zones.inside({-0.75, 1.0}));
    CHECK_FALSE(zones.inside(notch));
    CHECK(zones.zoneAt({1.0, 0.5}) == 0);
    CHECK(zones.zoneAt({-0.75, 1.0}) == 1);
    CHECK(zones.zoneAt({5.0, 5.0}) == -1);
    CHECK(Obstacles{}.clearance({0, 0}) == std::numeric_limits<double>::infinity());
}

TEST_CASE("a segment is clear exactly when no sample of it lies inside a zone", "[obstacles]")
{
    const Obstacles zones{{kDisk, kU, PolygonZone{{{3, -1}, {4, -1}, {3.5, 0.2}}}}};
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coord(-2.0, 5.0);
    int blocked = 0, clear = 0;
    for (int k = 0; k < 600; ++k) {
        const Vec2 a(coord(rng), coord(rng) * 0.6), b(coord(rng), coord(rng) * 0.6);
        const bool entersDeep = sampledEntry(zones, a, b, 1e-3);
        const bool entersAtAll = sampledEntry(zones, a, b, 0.0);
        const bool isClear = zones.segmentClear(a, b);
        // A sample deeper than 1e-3 proves an entry; no sample inside at all proves (to the
        // samples' spacing) none.
        if (entersDeep)
            CHECK_FALSE(isClear);
        if (!entersAtAll)
            CHECK(isClear);
        (isClear ? clear : blocked)++;
        if (!isClear && !zones.inside(a)) {
            const double s = *zones.firstEntry(a, b);
            // Before the entry no sample is inside; just after it one is.
            CHECK_FALSE(sampledEntry(zones, a, a + std::max(0.0, s - 1e-6) * (b - a), 1e-9));
        }
    }
    CHECK(blocked > 100);
    CHECK(clear > 100);
}

TEST_CASE("a segment along a boundary or tangent to a circle touches it without entering", "[obstacles]")
{
    const Obstacles disk{{kDisk}}, zones{{kU}};
    // Tangent to the disk at its top.
    CHECK(disk.segmentClear({0.0, 1.25}, {2.0, 1.25}, 1e-12));
    CHECK_FALSE(disk.segmentClear({0.0, 1.2}, {2.0, 1.2}));
    // Along the U's bottom edge, and down its inner arm.
    CHECK(zones.segmentClear({-1.5, 0.0}, {1.5, 0.0}, 1e-12));
    CHECK(zones.segmentClear({0.5, 2.0}, {0.5, 0.5}, 1e-12));
    // Across the notch's mouth, and through an arm.
    CHECK(zones.segmentClear({-0.5, 1.5}, {0.5, 1.5}, 1e-12));
    CHECK_FALSE(zones.segmentClear({-2.0, 1.5}, {0.0, 1.5}));
    CHECK(*zones.firstEntry({-2.0, 1.5}, {0.0, 1.5}) == Approx(0.5));
}

TEST_CASE("degenerate zones are refused, each named", "[obstacles]")
{
    using C = DiagnosticCode;
    const auto code = [](const ObstacleShape& s) { return validateObstacle(s, 3).value_or(Diagnostic()).code; };
    CHECK(code(CircleZone{{0, 0}, 0.0}) == C::CircleRadiusNotPositive);
    CHECK(code(CircleZone{{0, 0}, -1.0}) == C::CircleRadiusNotPositive);
    CHECK(code(CircleZone{{kNaN, 0}, 1.0}) == C::CircleNotFinite);
    CHECK(code(PolygonZone{{{0, 0}, {1, 0}}}) == C::PolygonTooFewVertices);
    CHECK(code(PolygonZone{{{0, 0}, {1, 1}, {2, 2}}}) == C::PolygonZeroArea);
    CHECK(code(PolygonZone{{{0, 0}, {2, 2}, {2, 0}, {0, 1}}}) == C::PolygonSelfIntersecting); // a bow tie
    CHECK(code(PolygonZone{{{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}}}) == C::PolygonSelfIntersecting);
    CHECK(code(PolygonZone{{{0, 0}, {1, 0}, {1, 0}, {0, 1}}}) == C::PolygonSelfIntersecting); // a repeated corner
    CHECK(code(PolygonZone{{{0, 0}, {kNaN, 0}, {0, 1}}}) == C::PolygonNotFinite);
    CHECK(code(PolygonZone{{{0, 0}, {1e7, 0}, {0, 1}}}) == C::ObstacleTooFar);
    CHECK_FALSE(validateObstacle(kU, 1));
    CHECK_FALSE(validateObstacle(kDisk, 1));
    const auto d = validateObstacle(PolygonZone{{{0, 0}, {2, 2}, {2, 0}, {0, 1}}}, 3);
    REQUIRE(d);
    CHECK(describe(*d).find("zone 3 (a polygon)") != std::string::npos);
}

TEST_CASE("a start or target inside a zone is refused with the zone named", "[obstacles]")
{
    Scenario s;
    s.field = makeField("calm", {}, 10.0);
    s.start = {-3.0, 0.0};
    s.target = {3.0, 0.0};
    s.obstacles.shapes = {kDisk, CircleZone{{3.0, 0.2}, 0.5}};
    const auto d = validateScenario(s);
    REQUIRE(d);
    CHECK(d->code == DiagnosticCode::TargetInObstacle);
    CHECK(std::get<std::int64_t>(d->args.at(0)) == 2);
    s.obstacles.shapes = {CircleZone{{-3.0, 0.0}, 0.1}};
    CHECK(validateScenario(s)->code == DiagnosticCode::StartInObstacle);
    // On the boundary is allowed.
    s.obstacles.shapes = {CircleZone{{-2.0, 0.0}, 1.0}};
    CHECK_FALSE(validateScenario(s));
    s.obstacles.shapes = {PolygonZone{{{0, 0}, {1, 0}}}};
    CHECK(validateScenario(s)->code == DiagnosticCode::PolygonTooFewVertices);
}

TEST_CASE("zones read back from their spelling", "[obstacles]")
{
    CHECK(parseObstacle("circle:1,-2.5,0.75") == ObstacleShape(CircleZone{{1.0, -2.5}, 0.75}));
    CHECK(parseObstacle(" polygon: 0,0 ; 1,0; 0.5, 1 ") == ObstacleShape(PolygonZone{{{0, 0}, {1, 0}, {0.5, 1}}}));
    for (const ObstacleShape& s : {kDisk, kU, ObstacleShape(CircleZone{{0.1, 1.0 / 3.0}, 2e-7})})
        CHECK(parseObstacle(formatObstacle(s)) == s);
    for (const char* bad : {"", "circle", "circle:1,2", "circle:1,2,3,4", "circle:a,b,c", "square:1,2,3",
                            "polygon:", "polygon:1,2;3", "polygon:1,2;;3,4", "circle:1,2,3x"}) {
        INFO(bad);
        CHECK_THROWS_AS(parseObstacle(bad), DiagnosticError);
    }
    try {
        parseObstacle("circle:1,2");
    } catch (const DiagnosticError& e) {
        CHECK(e.diagnostic().code == DiagnosticCode::ObstacleSyntax);
        CHECK(std::string(e.what()).find("circle:1,2") != std::string::npos);
    }
}
