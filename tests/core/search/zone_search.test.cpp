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
