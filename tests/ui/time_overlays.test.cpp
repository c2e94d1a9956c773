// The overlays in a wind that changes with time, checked against independent computations: the
// wavefronts drawn against the test's own Runge–Kutta integration of Zermelo's equation with the
// clock, the family into B likewise backward from its arrival, and the map of the time from A
// against solves from A to its cells departing at the same time.
#include "plane_view.h"
#include "scenario_document.h"
#include "scenario_state.h"

#include "test_support.h"

#include <zermelo/search/solver.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>

using namespace zermelo;
using namespace zermelo::model;

namespace {

/// The double gyre, A and B inside its gyres, leaving at 1:40, every overlay on.
ScenarioState gyreWithOverlays()
{
    ScenarioState s = ui::test::doubleGyreState(5.0 / 3.0);
    Overlays& o = s.overlays;
    o.backwardFamily = o.forwardFan = o.wavefronts = o.timeToGo = o.caustic = o.cutLocus = o.baselines = true;
    return s;
}

using State = std::array<double, 3>; // x, y, β

/// Zermelo's system x' = V cos β + u, y' = V sin β + v,
/// β' = v_x sin²β + (u_x − v_y) sin β cos β − u_y cos²β, the wind at the clock time `clock`;
/// `sense` −1 traces it backward (the parameter is then the time to go).
State rate(const WindField& f, double V, const State& s, double clock, double sense)
{
    const Vec2 p(s[0], s[1]);
    const Vec2 w = f.velocity(p, clock);
    const Mat2 J = f.jacobian(p, clock);
    const double c = std::cos(s[2]), n = std::sin(s[2]);
    return {sense * (V * c + w.x()), sense * (V * n + w.y()),
            sense * (J(1, 0) * n * n + (J(0, 0) - J(1, 1)) * n * c - J(0, 1) * c * c)};
}

/// The extremal from (p0, β0) at the clock time `clock`, flown for `tau` by the classical RK4 in
/// `steps` steps, forward (sense 1) or backward (sense −1).
Vec2 fly(const WindField& f, double V, const Vec2& p0, double beta0, double clock, double tau, int steps, double sense)
{
    State s{p0.x(), p0.y(), beta0};
    const double h = tau / steps;
    const auto axpy = [](const State& a, const State& b, double k) { return State{a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]}; };
    for (int i = 0; i < steps; ++i) {
        const double t = clock + sense * i * h;
        const State k1 = rate(f, V, s, t, sense);
        const State k2 = rate(f, V, axpy(s, k1, 0.5 * h), t + sense * 0.5 * h, sense);
        const State k3 = rate(f, V, axpy(s, k2, 0.5 * h), t + sense * 0.5 * h, sense);
        const State k4 = rate(f, V, axpy(s, k3, h), t + sense * h, sense);
        for (std::size_t k = 0; k < 3; ++k)
            s[k] += h / 6.0 * (k1[k] + 2.0 * k2[k] + 2.0 * k3[k] + k4[k]);
    }
    return {s[0], s[1]};
}

/// The distance (km) from p to the nearest segment of the front's polylines.
double distanceToFront(const Wavefront& front, const Vec2& p)
{
    double best = std::numeric_limits<double>::infinity();
    for (const auto& line : front.segments) {
        if (line.size() == 1)
            best = std::min(best, (line[0] - p).norm());
        for (std::size_t k = 1; k < line.size(); ++k) {
            const Vec2 a = line[k - 1], d = line[k] - a;
            const double along = d.squaredNorm() > 0.0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
            best = std::min(best, (a + along * d - p).norm());
        }
    }
    return best;
}

} // namespace

TEST_CASE("Time overlays: the double gyre's overlays against independent integration and solves", "[ui][clock][overlays][exact]")
{
    ui::test::WindowFixture w(QSize(1024, 768));
    const ScenarioState s = gyreWithOverlays();
    w.doc().loadState(s, QStringLiteral("gyre"));
    REQUIRE(w.doc().waitForIdle(300000));
    REQUIRE(w.doc().timeVarying());
    REQUIRE(w.doc().solution());
    const WindField& field = *w.doc().field();
    const double V = s.airspeed, t0 = s.depart;

    SECTION("the wavefronts drawn are where the extremals from A leaving at t0 are at τ")
    {
        const FlightResults& fl = w.doc().flights();
        REQUIRE(fl.fronts.size() == 4);
        REQUIRE(fl.fan.members.size() >= 72);
        int checked = 0;
        double worst = 0.0, wrongClock = 0.0;
        for (const Wavefront& front : fl.fronts) {
            REQUIRE_FALSE(front.segments.empty());
            for (std::size_t m = 0; m < fl.fan.members.size(); m += fl.fan.members.size() / 12) {
                const FamilyMember& member = fl.fan.members[m];
                if (member.path.empty() || member.path.back().t < front.time)
                    continue; // it left the view's box before τ
                const Vec2 p = fly(field, V, s.start, member.heading, t0, front.time, 4000, 1.0);
                worst = std::max(worst, distanceToFront(front, p));
                // Flown from another clock time the same heading lands elsewhere: the clock matters.
                const Vec2 q = fly(field, V, s.start, member.heading, t0 + 2.5, front.time, 4000, 1.0);
                wrongClock = std::max(wrongClock, distanceToFront(front, q));
                ++checked;
            }
        }
        INFO("members checked " << checked << ", farthest from its front " << worst << " km, flown 2.5 h later "
                                 << wrongClock << " km");
        CHECK(checked >= 20);
        CHECK(worst < 2e-4);
        CHECK(wrongClock > 50.0 * worst);
    }

    SECTION("the family into B arrives at B at t0 + T")
    {
        const Family& family = w.doc().backwardFamily();
        const double arrival = t0 + w.doc().solution().travelTime;
        REQUIRE(family.members.size() > 12);
        double worst = 0.0;
        int checked = 0;
        for (std::size_t m = 0; m < family.members.size(); m += family.members.size() / 12) {
            const FamilyMember& member = family.members[m];
            if (member.path.size() < 20)
                continue;
            const PathSample& sample = member.path[member.path.size() / 2];
            const Vec2 p = fly(field, V, s.target, member.heading, arrival, sample.t, 4000, -1.0);
            worst = std::max(worst, (p - sample.position()).norm());
            ++checked;
        }
        INFO("members checked " << checked << ", farthest " << worst << " km");
        CHECK(checked >= 6);
        CHECK(worst < 1e-5);
    }

    SECTION("the map is the time from A leaving at t0, against solves from A to its cells")
    {
        const MapResults& mr = w.doc().mapResults();
        REQUIRE(mr.map);
        REQUIRE(mr.fromStart);
        const TimeToGoMap& map = *mr.map;
        const GridSpec& g = map.grid;
        int certified = 0;
        double worst = 0.0;
        // Cells spread over the view, each a solve from A to its centre departing at t0.
        for (const auto& [fx, fy] : {std::pair{0.2, 0.3}, {0.7, 0.6}, {0.45, 0.8}, {0.85, 0.2}, {0.1, 0.9}, {0.6, 0.4}}) {
            const int i = static_cast<int>(fx * g.nx), j = static_cast<int>(fy * g.ny);
            const double mapped = map.at(i, j);
            if (!std::isfinite(mapped))
                continue;
            Scenario toCell = coreScenario(s, w.doc().field(), s.start);
            toCell.target = g.cellCentre(i, j);
            const Solution solved = solve(toCell);
            if (!solved || !solved.check.certified)
                continue;
            ++certified;
            INFO("cell (" << i << ", " << j << "): map " << mapped << " h, solve " << solved.travelTime << " h");
            CHECK(std::abs(mapped - solved.travelTime) <= 1e-3 * solved.travelTime + 1e-5);
            worst = std::max(worst, std::abs(mapped - solved.travelTime) / solved.travelTime);
        }
        INFO("certified cells " << certified << ", largest relative difference " << worst);
        CHECK(certified >= 3);
    }
}
