// The exact solver round no-fly zones against what it does not share (tests/core/obstacles_oracle.hpp):
// calm air round a disk (tangent, arc, tangent), a square (over two corners), a U-shaped polygon
// and two overlapping disks against the tangent visibility graph and the hand closed forms; a
// uniform wind round a disk against the minimisation over the two junction angles; a zone far
// from the path changing nothing; and every returned path outside the zones, from A to B, its
// legs in order and its own time, integrated here from its samples, the solver's; each answer
// certified, its proven lower bound no higher than the closed form.
#include "zermelo/search/solver.hpp"
#include "zermelo/fields/wind_field.hpp"

#include "obstacles_oracle.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace zermelo;
using namespace zermelo::test::oracle;
using Catch::Matchers::WithinRel;

namespace {

Scenario scenarioIn(WindFieldPtr field, const Vec2& A, const Vec2& B, double V, std::vector<ObstacleShape> shapes)
{
    Scenario s;
    s.field = std::move(field);
    s.start = A;
    s.target = B;
    s.airspeed = V;
    s.obstacles.shapes = std::move(shapes);
    return s;
}

Scenario calmScenario(const Vec2& A, const Vec2& B, std::vector<ObstacleShape> shapes)
{
    return scenarioIn(makeField("calm", {}, 10.0), A, B, 10.0, std::move(shapes));
}

/// The path's own time (ownTime: ∫ ds/g from its samples alone) at every sample its t, and at
/// the end the solver's time.
void checkOwnTime(const Scenario& s, const Extremal& e)
{
    std::vector<Vec2> points;
    for (const PathSample& p : e.path)
        points.push_back(p.position());
    const OwnTime own = ownTime(points, s.airspeed, [&](const Vec2& p) { return s.field->velocity(p, kStationaryTime); }, e.time);
    REQUIRE(own.flyable);
    int off = 0;
    for (std::size_t k = 0; k < points.size(); ++k)
        off += std::abs(own.at[k] - e.path[k].t) > own.allowed[k];
    CHECK(off == 0);
    CHECK(std::abs(own.at.back() - e.time) <= own.allowed.back());
}

/// The path is a flight from A to B round the zones: it starts at A at t = 0, ends at B at its
/// time, its t increase, every sample lies outside every zone (to 1e-7 of the scale) and so does
/// every chord between two samples (a chord of a disk's arc inside it by its sagitta at most).
void checkPathRoundZones(const Scenario& s, const Extremal& e)
{
    const double scale = layoutScale(s.obstacles, s.start, s.target), tol = 1e-7 * scale;
    const auto& path = e.path;
    REQUIRE(path.size() >= 3);
    CHECK((path.front().position() - s.start).norm() <= 1e-9 * scale);
    CHECK(path.front().t == 0.0);
    CHECK((path.back().position() - s.target).norm() <= tol);
    CHECK_THAT(path.back().t, WithinRel(e.time, 1e-9));
    Obstacles polygons;
    for (const ObstacleShape& shape : s.obstacles.shapes)
        if (std::holds_alternative<PolygonZone>(shape))
            polygons.shapes.push_back(shape);
    int inside = 0, chordsInside = 0, backwards = 0;
    for (std::size_t k = 0; k < path.size(); ++k) {
        const Vec2 p = path[k].position();
        inside += leastDistance(s.obstacles, p) < -tol;
        if (k == 0)
            continue;
        const Vec2 q = path[k - 1].position();
        backwards += path[k].t < path[k - 1].t;
        chordsInside += segmentBlocked(polygons, q, p, tol);
        for (const ObstacleShape& shape : s.obstacles.shapes)
            if (const auto* c = std::get_if<CircleZone>(&shape)) {
                const double len = (p - q).norm();
                chordsInside += distanceToSegment(c->center, q, p) < c->radius - 1.01 * len * len / (8.0 * c->radius) - tol;
            }
    }
    CHECK(inside == 0);
    CHECK(chordsInside == 0);
    CHECK(backwards == 0);
}

/// The legs: from t = 0 to the flight's time without gaps, in order; the first and the last free
/// (A and B lie outside the zones); a corner takes no time and is a polygon's vertex on the path;
/// an arc keeps to its zone's boundary; two free legs never meet without an arc or a corner between
/// them (they would be one free extremal).
void checkLegs(const Scenario& s, const Extremal& e)
{
    const double scale = layoutScale(s.obstacles, s.start, s.target);
    const auto& legs = e.legs;
    REQUIRE(!legs.empty());
    CHECK(legs.front().kind == PathLeg::Kind::Free);
    CHECK(legs.back().kind == PathLeg::Kind::Free);
    CHECK(legs.front().t0 == 0.0);
    CHECK_THAT(legs.back().t1, WithinRel(e.time, 1e-9));
    for (std::size_t k = 0; k < legs.size(); ++k) {
        const PathLeg& leg = legs[k];
        INFO("leg " << k << ": kind " << static_cast<int>(leg.kind) << ", zone " << leg.zone << ", t " << leg.t0 << " .. " << leg.t1);
        CHECK(leg.t0 <= leg.t1);
        if (k > 0) {
            CHECK(std::abs(leg.t0 - legs[k - 1].t1) <= 1e-9 * e.time);
            CHECK_FALSE((leg.kind == PathLeg::Kind::Free && legs[k - 1].kind == PathLeg::Kind::Free));
        }
        if (leg.kind == PathLeg::Kind::Free)
            continue;
        REQUIRE(leg.zone >= 0);
        REQUIRE(leg.zone < static_cast<int>(s.obstacles.size()));
        const ObstacleShape& zone = s.obstacles.shapes[static_cast<std::size_t>(leg.zone)];
        if (leg.kind == PathLeg::Kind::Corner) {
            CHECK(leg.t1 == leg.t0);
            REQUIRE(std::holds_alternative<PolygonZone>(zone));
            // The path holds the corner: a sample at the leg's time on a vertex of the zone.
            double nearest = kInf;
            for (const PathSample& p : e.path)
                if (std::abs(p.t - leg.t0) <= 1e-6 * e.time)
                    for (const Vec2& v : std::get<PolygonZone>(zone).vertices)
                        nearest = std::min(nearest, (p.position() - v).norm());
            CHECK(nearest <= 1e-7 * scale);
        } else {
            CHECK(leg.t1 > leg.t0);
            // The samples inside the arc's time on the zone's boundary.
            int off = 0;
            for (const PathSample& p : e.path)
                if (p.t > leg.t0 && p.t < leg.t1)
                    off += std::abs(signedDistance(zone, p.position())) > 1e-7 * scale;
            CHECK(off == 0);
        }
    }
}

/// The kinds of the legs, e.g. "FBF" for free, boundary, free ("C" a corner).
std::string legKinds(const Extremal& e)
{
    std::string out;
    for (const PathLeg& leg : e.legs)
        out += leg.kind == PathLeg::Kind::Free ? 'F' : (leg.kind == PathLeg::Kind::Boundary ? 'B' : 'C');
    return out;
}

/// Solve, and check the answer against the expected time and the path's own properties.
Solution solveRoundZones(const Scenario& s, double expected, double relTol)
{
    const Solution sol = solve(s);
    INFO(statusName(sol.status) << " " << sol.message);
    REQUIRE(sol);
    REQUIRE(sol.best() != nullptr);
    INFO("T = " << sol.travelTime << " h, expected " << expected << " h, legs " << legKinds(*sol.best()));
    CHECK_THAT(sol.travelTime, WithinRel(expected, relTol));
    // Certified by the cells of every fan the search scanned, with a proven lower bound no higher
    // than the exact optimum (core/MATH.md § The certificate round the zones).
    CHECK(sol.check.certified);
    CHECK(sol.check.method == CheckMethod::Front);
    CHECK(sol.check.lowerBound <= expected * (1.0 + 1e-9));
    CHECK(sol.check.lowerBound <= sol.travelTime);
    checkPathRoundZones(s, *sol.best());
    checkOwnTime(s, *sol.best());
    checkLegs(s, *sol.best());
    return sol;
}

} // namespace

TEST_CASE("Obstacles: calm air round a disk is tangent, arc, tangent", "[obstacles][solve]")
{
    SECTION("symmetric: 2 sqrt(d^2 - R^2) + R (pi - 2 arccos(R/d))")
    {
        const double d = 3.0, R = 1.0;
        const Scenario s = calmScenario({-d, 0.0}, {d, 0.0}, {CircleZone{{0.0, 0.0}, R}});
        const Solution sol = solveRoundZones(s, (2.0 * std::sqrt(d * d - R * R) + R * (kPi - 2.0 * std::acos(R / d))) / 10.0, 1e-7);
        CHECK(legKinds(*sol.best()) == "FBF");
    }
    SECTION("off the axis")
    {
        const Vec2 A(-3.0, 0.4), B(2.5, -0.9), c(0.1, 0.2);
        const double R = 1.1;
        const Scenario s = calmScenario(A, B, {CircleZone{c, R}});
        const Solution sol = solveRoundZones(s, calmDiskLength(A, B, c, R) / 10.0, 1e-7);
        CHECK(legKinds(*sol.best()) == "FBF");
        // Round the side the shorter arc is on: below the centre.
        double lowest = kInf;
        for (const PathSample& p : sol.best()->path)
            lowest = std::min(lowest, p.y);
        CHECK(lowest < c.y() - 0.9 * R);
    }
}

TEST_CASE("Obstacles: calm air round a square goes over two corners", "[obstacles][solve]")
{
    const Vec2 A(-3.0, -0.5), B(2.5, 0.3);
    const Scenario s = calmScenario(A, B, {PolygonZone{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}});
    const double top = (A - Vec2(-1, 1)).norm() + 2.0 + (B - Vec2(1, 1)).norm();
    const double bottom = (A - Vec2(-1, -1)).norm() + 2.0 + (B - Vec2(1, -1)).norm();
    const Solution sol = solveRoundZones(s, std::min(top, bottom) / 10.0, 1e-7);
    int corners = 0;
    for (const PathLeg& leg : sol.best()->legs) {
        corners += leg.kind == PathLeg::Kind::Corner;
        if (leg.kind != PathLeg::Kind::Free)
            CHECK(leg.zone == 0);
    }
    CHECK(corners == 2);
}

TEST_CASE("Obstacles: calm air out of a U-shaped polygon's notch", "[obstacles][solve]")
{
    // A in the notch, B below: up out of the notch to the inner corner (−0.5, 2) of an arm, over
    // its top, down its outer side and on to B (or the mirror image).
    const Vec2 A(0.0, 1.0), B(0.0, -1.0);
    const Scenario s = calmScenario(A, B, {PolygonZone{{{-1, 0}, {-1, 2}, {-0.5, 2}, {-0.5, 0.5}, {0.5, 0.5}, {0.5, 2}, {1, 2}, {1, 0}}}});
    const double expected = std::sqrt(1.25) + 0.5 + 2.0 + std::sqrt(2.0);
    REQUIRE_THAT(shortestCalmPath(s.obstacles, A, B, 1e-12).length, WithinRel(expected, 1e-14));
    const Solution sol = solveRoundZones(s, expected / 10.0, 1e-7);
    int corners = 0;
    for (const PathLeg& leg : sol.best()->legs)
        corners += leg.kind == PathLeg::Kind::Corner;
    CHECK(corners >= 3);
}

TEST_CASE("Obstacles: calm air round two overlapping disks", "[obstacles][solve]")
{
    const Vec2 A(-5.0, -0.3), B(5.0, 0.2);
    const Scenario s = calmScenario(A, B, {CircleZone{{-1.0, 0.0}, 1.2}, CircleZone{{1.0, 0.1}, 1.1}});
    const ShortestPath oracle = shortestCalmPath(s.obstacles, A, B, 1e-12);
    REQUIRE(oracle.arcs == 2);
    const Solution sol = solveRoundZones(s, oracle.length / 10.0, 1e-7);
    // Round the first disk, along the common tangent, round the second.
    std::vector<int> arcs;
    for (const PathLeg& leg : sol.best()->legs)
        if (leg.kind == PathLeg::Kind::Boundary)
            arcs.push_back(leg.zone);
    CHECK(arcs == std::vector<int>{0, 1});
}

TEST_CASE("Obstacles: a uniform wind round a disk against the minimisation over the junctions", "[obstacles][solve]")
{
    struct Case {
        Vec2 A, B, w, c;
        double V, R;
    };
    const Case cases[] = {
        // Not w = (0, 6) here: mirrored in x and flown backwards, A → B over the disk is A → B
        // under it, so both ways take the same time and the side is a tie.
        {{-3.0, 0.0}, {3.0, 0.0}, {1.5, 6.0}, {0.0, 0.0}, 10.0, 1.0},
        {{-3.0, 0.4}, {2.5, -0.9}, {-4.0, 5.0}, {0.1, 0.2}, 10.0, 1.1},
        {{-2.0, -2.0}, {2.5, 1.5}, {8.0, -3.0}, {0.0, 0.0}, 9.0, 1.3},
        {{0.0, -5.0}, {0.3, 4.0}, {0.0, -7.0}, {0.0, 0.0}, 10.0, 2.0},
    };
    for (const Case& k : cases) {
        INFO("A = (" << k.A.x() << ", " << k.A.y() << "), w = (" << k.w.x() << ", " << k.w.y() << ")");
        const Scenario s = scenarioIn(makeField("uniform", {{"u0", k.w.x()}, {"v0", k.w.y()}}, k.V), k.A, k.B, k.V, {CircleZone{k.c, k.R}});
        const WindDiskPath oracle = uniformWindRoundDisk(k.A, k.B, k.V, k.w, k.c, k.R);
        REQUIRE(oracle.orientation != 0);
        const Solution sol = solveRoundZones(s, oracle.time, 1e-6);
        CHECK(legKinds(*sol.best()) == "FBF");
        // Round the disk the oracle's way: the sign of the path's turn about the centre.
        const auto& path = sol.best()->path;
        double swept = 0.0;
        for (std::size_t i = 1; i < path.size(); ++i)
            swept += std::atan2(cross2(path[i - 1].position() - k.c, path[i].position() - k.c), (path[i - 1].position() - k.c).dot(path[i].position() - k.c));
        CHECK(swept * oracle.orientation > 0.0);
    }
}

TEST_CASE("Obstacles: a zone far from the path changes nothing", "[obstacles][solve]")
{
    struct Case {
        std::string name;
        ParameterMap params;
    };
    const Case cases[] = {{"jet", {{"U", 6.0}, {"L", 1.5}}}, {"vortex", {{"k", 15.0}, {"r0", 1.0}, {"cx", 0.5}, {"cy", 1.0}}}, {"calm", {}}};
    for (const Case& c : cases) {
        INFO(c.name);
        Scenario s;
        s.airspeed = 10.0;
        s.field = makeField(c.name, c.params, s.airspeed);
        s.start = {1.0, 0.5};
        s.target = {0.0, 0.0};
        const Solution free = solve(s);
        REQUIRE(free);
        s.obstacles.shapes = {CircleZone{{30.0, 30.0}, 2.0}, PolygonZone{{{-40, -40}, {-35, -40}, {-37, -36}, {-38, -39}}}};
        const Solution with = solve(s);
        INFO(with.message);
        REQUIRE(with);
        CHECK_THAT(with.travelTime, WithinRel(free.travelTime, 1e-9));
        checkPathRoundZones(s, *with.best());
    }
}

TEST_CASE("Obstacles: round a disk in a jet, the path outside and its own time the solver's", "[obstacles][solve]")
{
    // No closed form: the oracle here is the path itself. Its samples and chords outside the
    // disk, its time integrated from its samples, and no faster than the calm-air bound
    // |path|/(V + max|w|) of the shortest way round.
    Scenario s;
    s.airspeed = 10.0;
    s.field = makeField("jet", {{"U", 4.0}, {"L", 2.0}}, s.airspeed);
    s.start = {-3.0, 0.3};
    s.target = {3.0, -0.2};
    s.obstacles.shapes = {CircleZone{{0.0, 0.0}, 1.0}};
    const Solution sol = solve(s);
    INFO(sol.message);
    REQUIRE(sol);
    checkPathRoundZones(s, *sol.best());
    checkOwnTime(s, *sol.best());
    checkLegs(s, *sol.best());
    CHECK(sol.travelTime >= shortestCalmPath(s.obstacles, s.start, s.target, 1e-12).length / (s.airspeed + 4.0) * (1.0 - 1e-12));
}
