// The search round no-fly zones on the cases the oracles' tests leave out: A or B on a zone's rim,
// against the closed form of calm air (an arc from the rim point, then the tangent).
#include "zermelo/search/solver.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace zermelo;

namespace {

/// Calm air, V = 10: from a point on the rim of the disk (centre c, radius R) at angle α round it
/// to the tangent point seen from P (|P − c| = d), then straight to P: the arc from α to the
/// tangent point's angle γ ± arccos(R/d), whichever side is shorter, plus √(d² − R²).
double rimThenTangent(const Vec2& c, double R, double alpha, const Vec2& P)
{
    const Vec2 q = P - c;
    const double d = q.norm();
    const double gamma = std::atan2(q.y(), q.x());
    const double spread = std::acos(R / d);
    double best = INFINITY;
    for (double side : {-1.0, 1.0}) {
        const double touch = gamma + side * spread;
        const double arc = std::abs(wrapAngleSigned(touch - alpha));
        best = std::min(best, R * arc);
    }
    return (best + std::sqrt(d * d - R * R)) / 10.0;
}

} // namespace

TEST_CASE("Zone search: a target on a disk's rim is reached along the rim", "[obstacles][solve]")
{
    Scenario s;
    s.airspeed = 10.0;
    s.field = makeField("calm", {}, s.airspeed);
    for (double alpha : {0.0, 0.4, -1.0}) {
        const Vec2 c(2.0, 0.1);
        const double R = 1.0;
        s.start = {-3.0, 0.0};
        s.target = c + R * Vec2(std::cos(alpha), std::sin(alpha));
        s.obstacles.shapes = {CircleZone{c, R}};
        INFO("B at angle " << alpha);
        const Solution sol = solve(s);
        REQUIRE(sol);
        CHECK(sol.travelTime == Approx(rimThenTangent(c, R, alpha, s.start)).epsilon(1e-8));
        CHECK(sol.best()->legs.back().kind == PathLeg::Kind::Boundary);
        CHECK((sol.best()->path.back().position() - s.target).norm() < 1e-8);
        // And backwards, from the rim point: the same time.
        std::swap(s.start, s.target);
        const Solution back = solve(s);
        REQUIRE(back);
        CHECK(back.travelTime == Approx(sol.travelTime).epsilon(1e-8));
        CHECK(back.best()->legs.front().kind == PathLeg::Kind::Boundary);
        std::swap(s.start, s.target);
    }
}

TEST_CASE("Zone search: a walled-in target is not found, with the reason", "[obstacles][solve]")
{
    Scenario s;
    s.airspeed = 10.0;
    s.field = makeField("jet", {}, s.airspeed);
    s.start = {-3.0, 0.0};
    s.target = {2.0, 0.0};
    // A square room round B.
    s.obstacles.shapes = {PolygonZone{{{1.0, -1.0}, {3.0, -1.0}, {3.0, -0.8}, {1.0, -0.8}}},
                          PolygonZone{{{1.0, 0.8}, {3.0, 0.8}, {3.0, 1.0}, {1.0, 1.0}}},
                          PolygonZone{{{1.0, -1.0}, {1.2, -1.0}, {1.2, 1.0}, {1.0, 1.0}}},
                          PolygonZone{{{2.8, -1.0}, {3.0, -1.0}, {3.0, 1.0}, {2.8, 1.0}}}};
    const Solution sol = solve(s);
    CHECK(sol.status == SolveStatus::NotFound);
    CHECK(sol.diagnostic.code == DiagnosticCode::TargetEnclosed);
    CHECK(sol.message.find("B is enclosed by no-fly zones") != std::string::npos);
    // A gap in one wall lets it in.
    s.obstacles.shapes[2] = PolygonZone{{{1.0, -1.0}, {1.2, -1.0}, {1.2, -0.2}, {1.0, -0.2}}};
    s.obstacles.shapes.push_back(PolygonZone{{{1.0, 0.2}, {1.2, 0.2}, {1.2, 1.0}, {1.0, 1.0}}});
    CHECK(solve(s));
}

TEST_CASE("Zone search: in a wind that changes with time the clock runs on round the zones", "[obstacles][solve][time]")
{
    // A tidal stream across the disk's way and the double gyre, each departing at two clock
    // times: the path round the disk is checked against the grid in time, which respects the
    // zones and whose time is that of a flyable route, an upper bound of the optimum.
    struct Case {
        const char* field;
        ParameterMap params;
        Vec2 A, B, c;
        double R, V;
    };
    const Case cases[] = {
        {"tidal", {{"u0", 1.0}, {"av", 5.0}, {"period", 1.0}}, {-3.0, 0.1}, {3.0, -0.1}, {0.0, 0.0}, 1.0, 10.0},
        {"double-gyre", {}, {0.3, 0.4}, {1.7, 0.6}, {1.0, 0.5}, 0.2, 5.0},
    };
    int round = 0;
    for (const Case& k : cases)
        for (double depart : {0.0, 1.0, 1.3}) {
            INFO(k.field << " departing at " << depart << " h");
            Scenario s;
            s.field = makeField(k.field, k.params, k.V);
            s.airspeed = k.V;
            s.start = k.A;
            s.target = k.B;
            s.depart = depart;
            s.obstacles.shapes = {CircleZone{k.c, k.R}};
            REQUIRE_FALSE(s.field->stationary());
            const Solution sol = solve(s);
            REQUIRE(sol);
            CHECK(sol.check.timeVarying);
            for (const PathSample& p : sol.best()->path)
                CHECK((p.position() - k.c).norm() >= k.R * (1.0 - 1e-7));
            if (!sol.check.aroundZones) {
                // The optimum without the zone misses it: that answer, as certified as it was.
                CHECK(sol.best()->legs.empty());
                continue;
            }
            ++round;
            CHECK_FALSE(sol.check.certified);
            CHECK(sol.check.note().code == DiagnosticCode::NotCertifiedObstacles);
            bool arc = false;
            for (const PathLeg& leg : sol.best()->legs)
                arc = arc || leg.kind == PathLeg::Kind::Boundary;
            CHECK(arc);
            REQUIRE(std::isfinite(sol.check.gridTime));
            CHECK(sol.travelTime <= sol.check.gridTime * (1.0 + 1e-6));
            CHECK(sol.check.gridTime - sol.travelTime <= sol.check.gridResolution);
            // The optimum without the zone, from the same departure, is a proven lower bound.
            CHECK(sol.check.lowerBound <= sol.travelTime * (1.0 + 1e-9));
        }
    CHECK(round >= 3);
}
