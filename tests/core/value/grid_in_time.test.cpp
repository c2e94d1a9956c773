// The grid in a wind that changes with time (core/MATH.md § The grid in time): a segment's arrival
// never comes earlier for a later departure, the route against the closed form of a tide at several
// departures, the map of the time from A against the same closed form, a stationary wind that only
// claims to change against the stationary grid, and the time to go to B refused.
#include "value/grid_in_time.hpp"

#include "zermelo/closed_form/closed_form.hpp"
#include "zermelo/fields/expression_field.hpp"
#include "zermelo/fields/time_fields.hpp"
#include "zermelo/value/grid_solver.hpp"

#include "flights/time_test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

using namespace zermelo;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using test::ClaimsToChange; // a stationary wind that says it changes: the time-varying road

/// The tide's least time A → p from the closed form's scan (uniformInSpaceTime), with its own
/// antiderivative W(t) = u0·t − a·P/(2π)·cos(2πt/P + φ) written here.
double tideTime(const Vec2& a, const Vec2& p, double V, double depart, const Vec2& mean, const Vec2& amplitude, double period,
                double phase)
{
    const double w = kTwoPi / period;
    const auto drift = [&](double t) { return Vec2(mean * t - amplitude * (std::cos(w * t + phase) / w)); };
    return uniformInSpaceTime(a, p, V, depart, drift, 20.0 * (p - a).norm() / V + 1.0, 4000);
}

} // namespace

TEST_CASE("Grid in time: a segment flown later never arrives earlier", "[core][grid][time]")
{
    // Two solutions of the scalar equation dt/ds = 1/g(x(s), t) cannot cross, so the arrival
    // t + τ(t) is non-decreasing in the departure t (FIFO); checked for the Runge–Kutta map on
    // random segments in random winds that change with time, some faster than V.
    std::mt19937 rng(20261223);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
    const double V = 5.0;
    std::vector<WindFieldPtr> winds{
        std::make_shared<DoubleGyreField>(1.5, 0.4, 3.0, 1.0),
        std::make_shared<DoubleGyreField>(3.0, 0.25, 8.0, 0.5),
        std::make_shared<MovingVortexField>(20.0, 0.6, 0.5, 0.5, -3.0, 1.0),
        std::make_shared<TidalField>(1.0, 0.0, 8.0, 3.0, 0.5, 0.2),
        makeExpressionField("6*sin(3*y+4*t)", "3*cos(2*x-5*t)"),
    };
    int feasible = 0, pairs = 0, strict = 0;
    for (const WindFieldPtr& field : winds)
        for (int trial = 0; trial < 40; ++trial) {
            const Vec2 p0(in(0.0, 2.0), in(0.0, 1.0));
            const double length = in(0.02, 0.4), angle = in(0.0, kTwoPi);
            const Vec2 p1 = p0 + length * Vec2(std::cos(angle), std::sin(angle));
            const int substeps = 1 + trial % 3;
            double previousArrival = -kInf;
            for (int k = 0; k <= 200; ++k) {
                const double t = 0.01 * k + 1e-7 * in(0.0, 1.0);
                const double tau = detail::segmentDuration(*field, V, p0, p1, t, substeps);
                if (!std::isfinite(tau)) {
                    previousArrival = -kInf; // an infeasible stretch of departures: start again
                    continue;
                }
                ++feasible;
                CHECK(tau > 0.0);
                const double arrival = t + tau;
                if (std::isfinite(previousArrival)) {
                    ++pairs;
                    INFO(field->name() << " segment " << p0.transpose() << " -> " << p1.transpose() << " from " << t);
                    // Exact for the equation; the integration keeps it to its own error, which is
                    // largest next to a departure that cannot fly the segment (where the cross
                    // wind reaches V and ∂g/∂t is unbounded).
                    CHECK(arrival >= previousArrival - 1e-3 * tau);
                    strict += arrival < previousArrival - 1e-12 * (1.0 + std::abs(arrival));
                }
                previousArrival = arrival;
            }
        }
    CHECK(feasible > 5000);
    CHECK(pairs > 5000);
    CHECK(strict <= pairs / 1000); // a decrease at all only where a segment is barely flyable
}

TEST_CASE("Grid in time: a segment's time converges to the integral of 1/g with the clock", "[core][grid][time]")
{
    // In a tide w(t) the ground speed along e depends on t alone; the segment's time τ solves
    // ∫_{t0}^{t0+τ} g(t) dt = L, which a fine composite Simpson in t and a bisection find here.
    const double V = 4.0;
    const TidalField tide(0.5, -0.3, 2.5, 1.0, 2.0, 0.7);
    const Vec2 p0(0.3, -0.2), p1(0.9, 0.25);
    const Vec2 e = (p1 - p0).normalized(), n(-e.y(), e.x());
    const double L = (p1 - p0).norm();
    for (const double t0 : {0.0, 0.13, 1.7}) {
        const auto g = [&](double t) {
            const Vec2 w = tide.velocity(p0, t);
            return w.dot(e) + std::sqrt(V * V - w.dot(n) * w.dot(n));
        };
        const auto distance = [&](double tau) {
            const int m = 2000;
            double sum = 0.0;
            for (int k = 0; k <= 2 * m; ++k)
                sum += (k == 0 || k == 2 * m ? 1.0 : k % 2 == 1 ? 4.0 : 2.0) * g(t0 + tau * k / (2.0 * m));
            return sum * tau / (6.0 * m);
        };
        double lo = 0.0, hi = 10.0 * L / V;
        for (int it = 0; it < 80; ++it)
            (distance(0.5 * (lo + hi)) < L ? lo : hi) = 0.5 * (lo + hi);
        const double exact = 0.5 * (lo + hi);
        const double coarse = detail::segmentDuration(tide, V, p0, p1, t0, 4);
        const double fine = detail::segmentDuration(tide, V, p0, p1, t0, 64);
        INFO("t0 = " << t0 << ": exact " << exact << ", 4 steps " << coarse << ", 64 steps " << fine);
        CHECK(std::abs(fine - exact) <= 1e-10 * exact);
        CHECK(std::abs(coarse - exact) <= 1e-5 * exact);
    }
}

TEST_CASE("Grid in time: the route in a tide against the closed form at several departures", "[core][grid][time][tidal]")
{
    const double V = 3.0;
    const Vec2 mean(0.5, 0.0), amplitude(2.0, -1.0);
    const double period = 2.0, phase = 0.3;
    const auto tide = std::make_shared<TidalField>(mean.x(), mean.y(), amplitude.x(), amplitude.y(), period, phase);
    for (const Vec2& b : {Vec2(4.0, 2.0), Vec2(-3.0, 1.0)})
        for (const double t0 : {0.0, 0.8, 1.55, -3.1}) {
            const Scenario s = test::timeScenario(tide, {0.0, 0.0}, b, V, t0);
            const double T = tideTime(s.start, b, V, t0, mean, amplitude, period, phase);
            const GridRoute r = gridRoute(s);
            INFO("B = " << b.transpose() << ", depart " << t0 << ": exact " << T << ", grid " << r.time << " ± " << r.resolution);
            REQUIRE(r.found);
            CHECK(r.complete);
            CHECK(r.time >= T * (1.0 - 1e-9));
            CHECK(r.time - T <= r.resolution);
            CHECK(r.resolution <= 0.15 * T);
            // The route's clock: from 0 at A to its time at B, increasing along the way.
            REQUIRE(r.times.size() == r.path.size());
            CHECK(r.times.front() == 0.0);
            CHECK(r.times.back() == r.time);
            for (std::size_t k = 1; k < r.times.size(); ++k)
                CHECK(r.times[k] > r.times[k - 1]);
        }
}

TEST_CASE("Grid in time: the map of the time from A in a tide against the closed form", "[core][grid][time][tidal]")
{
    const double V = 3.0, t0 = 0.6;
    const Vec2 mean(0.3, 0.2), amplitude(1.5, 0.5);
    const double period = 1.5, phase = 0.0;
    const Scenario s = test::timeScenario(std::make_shared<TidalField>(mean.x(), mean.y(), amplitude.x(), amplitude.y(), period, phase),
                                {0.0, 0.0}, {2.0, 1.0}, V, t0);
    GridSpec view;
    view.box = {-2.0, 2.0, -2.0, 2.0};
    view.nx = view.ny = 24;
    const TimeToGoMap map = gridTimeFromStartMap(s, view);
    REQUIRE(map.complete);
    const double cell = 4.0 / 24;
    int compared = 0;
    for (int j = 0; j < view.ny; ++j)
        for (int i = 0; i < view.nx; ++i) {
            const Vec2 p = view.cellCentre(i, j);
            if (p.norm() < 2.0 * cell)
                continue; // next to A the links dominate
            const double T = tideTime(s.start, p, V, t0, mean, amplitude, period, phase);
            INFO("at " << p.transpose() << ": exact " << T << ", map " << map.at(i, j));
            REQUIRE(std::isfinite(map.at(i, j)));
            // An upper bound at the nodes, interpolated between them: within 4 % and a cell's flight.
            CHECK(map.at(i, j) >= T * (1.0 - 0.01) - cell / V);
            CHECK(map.at(i, j) - T <= 0.04 * T + cell / V);
            ++compared;
        }
    CHECK(compared > 400);
}

TEST_CASE("Grid in time: a stationary wind taken as changing gives the stationary grid", "[core][grid][time]")
{
    const double V = 10.0;
    struct Case {
        const char* name;
        Vec2 a, b;
    };
    for (const Case& c : {Case{"vortex", {-1.0, 0.3}, {1.5, 0.8}}, Case{"linear-shear", {2.0, 0.5}, {0.0, 0.3}},
                          Case{"jet", {1.0, 1.0}, {0.0, 0.0}}}) {
        INFO(c.name);
        const WindFieldPtr still = makeField(c.name, {}, V);
        const Scenario s = test::timeScenario(still, c.a, c.b, V);
        const Scenario timed = test::timeScenario(std::make_shared<ClaimsToChange>(still), c.a, c.b, V, 4.25);
        GridSpec grid;
        grid.box = {-2.0, 3.0, -1.5, 2.5};
        grid.nx = 90;
        grid.ny = 72;
        const ValueGrid a = gridValueFunction(s, grid, GridDirection::FromStart);
        const ValueGrid b = gridValueFunction(timed, grid, GridDirection::FromStart);
        REQUIRE(a.values.size() == b.values.size());
        int finite = 0;
        for (std::size_t k = 0; k < a.values.size(); ++k) {
            REQUIRE(std::isfinite(a.values[k]) == std::isfinite(b.values[k]));
            if (std::isfinite(a.values[k])) {
                ++finite;
                CHECK(std::abs(a.values[k] - b.values[k]) <= 1e-9 * a.values[k]);
            }
        }
        CHECK(finite > 1000);
        GridSpec view;
        view.box = {-1.0, 2.0, -0.5, 1.5};
        view.nx = view.ny = 20;
        const TimeToGoMap ma = gridTimeFromStartMap(s, view), mb = gridTimeFromStartMap(timed, view);
        for (std::size_t k = 0; k < ma.values.size(); ++k)
            if (std::isfinite(ma.values[k]))
                CHECK(std::abs(ma.values[k] - mb.values[k]) <= 1e-9 * ma.values[k]);
    }
}

TEST_CASE("Grid in time: the time to go to B is refused, the time from A is not", "[core][grid][time][refuse]")
{
    const double V = 10.0;
    const Scenario s = test::timeScenario(makeField("double-gyre", {}, V), {1.0, 1.0}, {0.0, 0.0}, V, 0.5);
    GridSpec grid;
    grid.box = {-1.0, 2.0, -1.0, 2.0};
    grid.nx = grid.ny = 16;
    CHECK(test::refusedAsNotStationary([&] { gridValueFunction(s, grid, GridDirection::ToTarget); }));
    CHECK(test::refusedAsNotStationary([&] { gridTimeToGoMap(s, grid); }));
    const ValueGrid from = gridValueFunction(s, grid, GridDirection::FromStart);
    CHECK(from.complete);
    const GridRoute r = gridRoute(s);
    CHECK(r.found);
    // A departure that is not a number is refused as for any solver.
    Scenario bad = s;
    bad.depart = kNaN;
    CHECK_THROWS_AS(gridRoute(bad), DiagnosticError);
}
