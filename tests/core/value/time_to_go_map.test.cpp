// The time-to-go map: analytic fields, the HJB equation, bad grids, agreement with the solver.
#include "zermelo/fields/expression_field.hpp"
#include "zermelo/fields/time_fields.hpp"
#include "zermelo/flights/families.hpp"
#include "zermelo/closed_form/closed_form.hpp"
#include "zermelo/search/solver.hpp"
#include "zermelo/value/time_to_go_map.hpp"

#include "flights/time_test_support.hpp"
#include "numerics/task_pool.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <memory>
#include <vector>

using namespace zermelo;
using namespace zermelo::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("Time-to-go map: analytic fields", "[core][families][map]")
{
    GridSpec grid;
    grid.box = Box{-2.0, 2.0, -1.5, 2.5};
    grid.nx = 64;
    grid.ny = 48;
    const Vec2 b(0.25, 0.4);
    const double v = 10.0;
    SECTION("calm: T = |x − B| / V everywhere")
    {
        const auto map = timeToGoMap(scenarioWith(std::make_shared<CalmField>(), b, v), grid);
        CHECK(map.complete);
        REQUIRE(map.values.size() == 64u * 48u);
        for (int j = 0; j < grid.ny; ++j)
            for (int i = 0; i < grid.nx; ++i) {
                REQUIRE(std::isfinite(map.at(i, j)));
                CHECK_THAT(map.at(i, j), WithinAbs((grid.cellCentre(i, j) - b).norm() / v, 1e-4));
            }
    }
    SECTION("uniform wind slower than V: the straight-flight time")
    {
        const Vec2 w(4.0, -6.0);
        const auto map = timeToGoMap(scenarioWith(std::make_shared<UniformField>(w.x(), w.y()), b, v), grid);
        for (int j = 0; j < grid.ny; ++j)
            for (int i = 0; i < grid.nx; ++i) {
                const double exact = uniformTime(grid.cellCentre(i, j), b, v, w);
                REQUIRE(std::isfinite(exact));
                REQUIRE(std::isfinite(map.at(i, j)));
                CHECK_THAT(map.at(i, j), WithinAbs(exact, 1e-4 + 1e-4 * exact));
            }
    }
    SECTION("uniform wind faster than V: the cone behind B is unreachable (NaN)")
    {
        // Starts that reach B lie in the cone around −w with half-angle asin(V/|w|) = 30°.
        const Vec2 w(20.0, 0.0);
        MapOptions mo;
        mo.horizon = 1.0;
        const auto map = timeToGoMap(scenarioWith(std::make_shared<UniformField>(w.x(), w.y()), b, v), grid, mo);
        int inside = 0, outside = 0;
        for (int j = 0; j < grid.ny; ++j)
            for (int i = 0; i < grid.nx; ++i) {
                const Vec2 d = grid.cellCentre(i, j) - b;
                if (d.norm() < 0.2)
                    continue;
                const double angle = std::acos(std::clamp(d.normalized().dot(Vec2(-1.0, 0.0)), -1.0, 1.0));
                if (angle > 35.0 * kPi / 180.0) {
                    CHECK(std::isnan(map.at(i, j)));
                    ++outside;
                } else if (angle < 25.0 * kPi / 180.0) {
                    const double exact = uniformTime(grid.cellCentre(i, j), b, v, w);
                    REQUIRE(std::isfinite(map.at(i, j)));
                    CHECK_THAT(map.at(i, j), WithinAbs(exact, 1e-4 + 1e-3 * exact));
                    ++inside;
                }
            }
        CHECK(inside > 50);
        CHECK(outside > 1000);
    }
    SECTION("B far outside the box")
    {
        const Vec2 far(40.0, -25.0);
        const auto map = timeToGoMap(scenarioWith(std::make_shared<CalmField>(), far, v), grid);
        CHECK(map.horizon >= (Vec2(grid.box.xMin, grid.box.yMax) - far).norm() / v);
        for (int j = 0; j < grid.ny; j += 5)
            for (int i = 0; i < grid.nx; i += 5) {
                REQUIRE(std::isfinite(map.at(i, j)));
                CHECK_THAT(map.at(i, j), WithinRel((grid.cellCentre(i, j) - far).norm() / v, 1e-4));
            }
    }
    SECTION("beyond the horizon: NaN")
    {
        MapOptions mo;
        mo.horizon = 0.1; // radius V·0.1 = 1 km
        const auto map = timeToGoMap(scenarioWith(std::make_shared<CalmField>(), b, v), grid, mo);
        CHECK(map.horizon == 0.1);
        for (int j = 0; j < grid.ny; ++j)
            for (int i = 0; i < grid.nx; ++i) {
                const double r = (grid.cellCentre(i, j) - b).norm();
                if (r > 1.01)
                    CHECK(std::isnan(map.at(i, j)));
                else if (r < 0.99)
                    CHECK(std::isfinite(map.at(i, j)));
            }
    }
}

TEST_CASE("Time-to-go map: satisfies the HJB equation V|∇T| = 1 + w·∇T", "[core][families][map]")
{
    // Finite differences of the map itself, in a region away from B (where T has a cone point) and
    // from the places where extremals from different sides meet (where ∇T jumps).
    const std::string name = GENERATE(as<std::string>{}, "linear-shear", "rotation", "jet");
    const double v = 10.0;
    ParameterMap params;
    if (name == "rotation")
        params = {{"omega", 3.0}};
    else if (name == "jet")
        params = {{"U", 4.0}};
    const auto field = makeField(name, params, v);
    GridSpec grid;
    grid.box = Box{-1.0, 1.0, -1.0, 1.0};
    grid.nx = grid.ny = 160;
    const auto map = timeToGoMap(scenarioWith(field, {0.0, 0.0}, v), grid);
    const double dx = grid.box.width() / grid.nx, dy = grid.box.height() / grid.ny;
    std::vector<double> residuals;
    for (int j = 1; j + 1 < grid.ny; ++j)
        for (int i = 1; i + 1 < grid.nx; ++i) {
            const Vec2 p = grid.cellCentre(i, j);
            if (p.norm() < 0.2 || p.norm() > 0.6)
                continue;
            const Vec2 grad((map.at(i + 1, j) - map.at(i - 1, j)) / (2 * dx), (map.at(i, j + 1) - map.at(i, j - 1)) / (2 * dy));
            REQUIRE(isFinite(grad));
            residuals.push_back(std::abs(v * grad.norm() - 1.0 - field->velocity(p, kStationaryTime).dot(grad)));
        }
    REQUIRE(residuals.size() > 1000);
    std::sort(residuals.begin(), residuals.end());
    INFO(name << ": median residual " << residuals[residuals.size() / 2] << ", 95th percentile "
              << residuals[residuals.size() * 95 / 100]);
    // (a map that ignored the wind would leave residuals of order |w|/V ≈ 0.1–0.5 here)
    CHECK(residuals[residuals.size() / 2] < 2e-3);
    CHECK(residuals[residuals.size() * 95 / 100] < 1e-2);
}

TEST_CASE("Time-to-go map: bad grids throw, cancellation returns promptly", "[core][families][map]")
{
    const auto s = scenarioWith(makeField("vortex", {}, 10.0));
    GridSpec grid;
    SECTION("bad grids")
    {
        grid.nx = 0;
        CHECK_THROWS_AS(timeToGoMap(s, grid), std::invalid_argument);
        grid.nx = 4097;
        CHECK_THROWS_AS(timeToGoMap(s, grid), std::invalid_argument);
        grid.nx = 16;
        grid.ny = -3;
        CHECK_THROWS_AS(timeToGoMap(s, grid), std::invalid_argument);
        grid.ny = 16;
        grid.box = Box{0.0, 0.0, -1.0, 1.0};
        CHECK_THROWS_AS(timeToGoMap(s, grid), std::invalid_argument);
        grid.box = Box{-1.0, std::nan(""), -1.0, 1.0};
        CHECK_THROWS_AS(timeToGoMap(s, grid), std::invalid_argument);
        grid.box = Box{-1.0, 1.0, -1.0, std::numeric_limits<double>::infinity()};
        CHECK_THROWS_AS(timeToGoMap(s, grid), std::invalid_argument);
    }
    SECTION("bad scenario or options")
    {
        auto bad = s;
        bad.target = Vec2(std::nan(""), 0.0);
        CHECK_THROWS_AS(timeToGoMap(bad, grid), std::invalid_argument);
        MapOptions mo;
        mo.headings = 2;
        CHECK_THROWS_AS(timeToGoMap(s, grid, mo), std::invalid_argument);
        mo.headings = 100;
        mo.horizon = -1.0;
        CHECK_THROWS_AS(timeToGoMap(s, grid, mo), std::invalid_argument);
    }
    SECTION("a single-cell grid works")
    {
        grid.nx = grid.ny = 1;
        grid.box = Box{-0.1, 0.1, -0.1, 0.1};
        const auto map = timeToGoMap(scenarioWith(std::make_shared<CalmField>(), {0.05, 0.0}), grid);
        REQUIRE(map.values.size() == 1);
        CHECK_THAT(map.values[0], WithinAbs(0.005, 1e-6));
    }
    SECTION("cancelled: within the rays in hand")
    {
        // Raised by the wind itself at its 300,000th evaluation (not by a clock): each of the
        // pool's threads finishes at most the ray it integrates, Dormand–Prince's six evaluations
        // a step for at most the map's step limit, and the map is marked incomplete.
        std::atomic<bool> cancel{false};
        MapOptions mo;
        mo.cancel = &cancel;
        mo.headings = 20000;
        mo.samples = 200;
        grid.nx = grid.ny = 512;
        constexpr std::int64_t kRaiseAt = 300000;
        auto counted = s;
        const auto field = std::make_shared<CountingField>(s.field, &cancel, kRaiseAt);
        counted.field = field;
        const auto map = timeToGoMap(counted, grid, mo);
        REQUIRE(cancel);
        CHECK_FALSE(map.complete);
        const auto threads = static_cast<std::int64_t>(detail::TaskPool::ofThisThread(0).threads());
        constexpr std::int64_t kMemberStepLimit = 100000; // MemberRequest's
        INFO("evaluations after the flag: " << field->evaluations() - kRaiseAt);
        CHECK(field->evaluations() - kRaiseAt <= threads * (6 * kMemberStepLimit + 1));
    }
}

TEST_CASE("Time-to-go map: agrees with the solver", "[core][families][map]")
{
    // The map takes the least time-to-go over backward extremals; solve() finds the extremals through
    // each start independently (closed form for the linear shear, shooting for the jet). In the
    // linear shear over [−5, 5]² the wind outruns the airship wherever |y| > 1, so the optimal paths
    // there make wide detours.
    const std::string name = GENERATE(as<std::string>{}, "linear-shear", "jet");
    const double v = 10.0;
    const auto field = makeField(name, {}, v);
    const double half = name == "jet" ? 2.0 : 5.0;
    GridSpec grid;
    grid.box = Box{-half, half, -half, half};
    grid.nx = grid.ny = 128;
    auto s = scenarioWith(field, {0.0, 0.0}, v);
    const auto map = timeToGoMap(s, grid);
    REQUIRE(map.complete);
    const int stride = name == "jet" ? 16 : 8;
    int compared = 0;
    for (int j = stride / 2; j < grid.ny; j += stride)
        for (int i = stride / 2; i < grid.nx; i += stride) {
            s.start = grid.cellCentre(i, j);
            const Solution sol = solve(s);
            INFO(name << " at (" << s.start.x() << ", " << s.start.y() << "): " << sol.message);
            REQUIRE(sol);
            REQUIRE(std::isfinite(map.at(i, j)));
            CHECK_THAT(map.at(i, j), WithinAbs(sol.travelTime, 1e-4 + 2e-3 * sol.travelTime));
            ++compared;
        }
    CHECK(compared >= 64);
}

namespace {

/// The map's cells against a reference time of each cell centre (NaN: B unreachable from it):
/// the share of reachable cells within `tolerance` (relative), the empty reachable cells, and the
/// share whose stated error covers the difference.
struct MapAgreement {
    int reachable = 0, within = 0, empty = 0, covered = 0, filledUnreachable = 0;
    double worst = 0.0;
};

template <class Reference>
MapAgreement compare(const TimeToGoMap& map, Reference reference, double tolerance)
{
    MapAgreement a;
    for (int j = 0; j < map.grid.ny; ++j)
        for (int i = 0; i < map.grid.nx; ++i) {
            const double exact = reference(map.grid.cellCentre(i, j));
            const double t = map.at(i, j);
            if (!std::isfinite(exact)) {
                a.filledUnreachable += std::isfinite(t);
                continue;
            }
            ++a.reachable;
            if (!std::isfinite(t)) {
                ++a.empty;
                continue;
            }
            const double relative = std::abs(t - exact) / exact;
            a.worst = std::max(a.worst, relative);
            a.within += relative <= tolerance;
            if (!map.error.empty())
                a.covered += std::abs(t - exact) <= map.errorAt(i, j);
        }
    return a;
}

/// The map of `field` (V = 10, B = 0) over `box` with n × n cells.
TimeToGoMap mapOf(WindFieldPtr field, const Box& box, int n, const MapOptions& options)
{
    GridSpec grid;
    grid.box = box;
    grid.nx = grid.ny = n;
    TimeToGoMap map = timeToGoMap(scenarioWith(std::move(field)), grid, options);
    REQUIRE(map.complete);
    return map;
}

} // namespace

TEST_CASE("Time-to-go map: the value function to 0.1 % in every cell, strong winds included", "[core][map][exact]")
{
    MapOptions mo;
    mo.estimateError = true;
    SECTION("the paper's shear u = −(V/h)·y over the whole box, where the wind reaches 2.5 V, against the closed form")
    {
        // The field typed as an expression, so that the map's extremals are integrated, not taken
        // from the shear's closed form; the reference is the closed-form solver, cell by cell.
        const TimeToGoMap map = mapOf(makeExpressionField("-10*y", "0"), Box{-4.0, 4.0, -2.5, 2.5}, 96, mo);
        Scenario shear = scenarioWith(std::make_shared<LinearShearField>(10.0, 1.0));
        SolverOptions so;
        so.pathSamples = 0;
        const MapAgreement a = compare(map, [&](const Vec2& p) {
            shear.start = p;
            const Solution sol = solveLinearShear(shear, so);
            return sol ? sol.travelTime : kNaN;
        }, 1e-3);
        INFO("worst " << 100.0 * a.worst << " %, covered " << a.covered << " of " << a.reachable);
        CHECK(a.empty == 0);
        CHECK(a.within == a.reachable);
        CHECK(a.covered >= 0.95 * a.reachable);
    }
    SECTION("a uniform wind 1.5 V: the cone of starts that reach B to within a cell, and the closed-form times")
    {
        const TimeToGoMap map = mapOf(makeExpressionField("15", "0"), Box{-8.0, 8.0, -6.0, 6.0}, 96, mo);
        const GridSpec& grid = map.grid;
        const Vec2 target(0.0, 0.0);
        const double cell = grid.box.width() / grid.nx, half = std::asin(10.0 / 15.0);
        // Cells more than a cell's angle from the cone's edge must agree: inside with the closed
        // form's time to 0.1 % (within the stated error), outside empty.
        int inside = 0, outside = 0, within = 0, covered = 0, emptyInside = 0, filledOutside = 0;
        for (int j = 0; j < grid.ny; ++j)
            for (int i = 0; i < grid.nx; ++i) {
                const Vec2 p = grid.cellCentre(i, j), d = target - p;
                const double angle = std::abs(std::atan2(d.y(), d.x())), slack = cell / std::max(d.norm(), 1e-9);
                const double t = map.at(i, j);
                if (angle > half + slack) {
                    ++outside;
                    filledOutside += std::isfinite(t);
                } else if (angle < half - slack) {
                    ++inside;
                    const double exact = uniformTime(p, target, 10.0, {15.0, 0.0});
                    if (!std::isfinite(t)) {
                        ++emptyInside;
                        continue;
                    }
                    within += std::abs(t - exact) <= 1e-3 * exact;
                    covered += std::abs(t - exact) <= map.errorAt(i, j);
                }
            }
        CHECK(inside > 1000);
        CHECK(outside > 1000);
        CHECK(emptyInside == 0);
        CHECK(filledOutside == 0);
        CHECK(within == inside);
        CHECK(covered >= 0.95 * inside);
    }
    SECTION("a solid-body rotation up to 2 V: the closed form in the turning frame")
    {
        // w = ω(−(y − c_y), x − c_x): in the frame turning with the air every extremal is straight,
        // so T(P) is the first root of |c + R(−ωT)(B − c) − P| = V T, found here by a scan and
        // bisection (core/MATH.md § Solid-body rotation).
        const double omega = 6.0, V = 10.0;
        const Vec2 c(0.5, 0.3), b(0.0, 0.0);
        const TimeToGoMap map = mapOf(makeExpressionField("-6*(y-0.3)", "6*(x-0.5)"), Box{-2.0, 2.0, -2.0, 2.0}, 64, mo);
        const auto gap = [&](const Vec2& p, double t) {
            const double a = -omega * t;
            const Vec2 r = b - c;
            const Vec2 turned(std::cos(a) * r.x() - std::sin(a) * r.y(), std::sin(a) * r.x() + std::cos(a) * r.y());
            return (c + turned - p).norm() - V * t;
        };
        const MapAgreement a = compare(map, [&](const Vec2& p) {
            double lo = 0.0;
            for (double t = 1e-4; t < 5.0; t += 1e-4) {
                if (gap(p, t) <= 0.0) {
                    double hi = t;
                    for (int k = 0; k < 60; ++k) {
                        const double mid = 0.5 * (lo + hi);
                        (gap(p, mid) > 0.0 ? lo : hi) = mid;
                    }
                    return 0.5 * (lo + hi);
                }
                lo = t;
            }
            return kNaN;
        }, 1e-3);
        INFO("worst " << 100.0 * a.worst << " %, covered " << a.covered << " of " << a.reachable);
        CHECK(a.reachable == 64 * 64);
        CHECK(a.empty == 0);
        CHECK(a.within == a.reachable);
        CHECK(a.covered >= 0.95 * a.reachable);
    }
    SECTION("the fan from A: the time from A, in calm air |x − A| / V")
    {
        mo.direction = MapDirection::FromStart;
        const TimeToGoMap map = mapOf(makeExpressionField("0", "0"), Box{-2.0, 3.0, -2.0, 2.5}, 64, mo);
        const Vec2 start = scenarioWith(nullptr).start;
        const MapAgreement a = compare(map, [&](const Vec2& p) { return (p - start).norm() / 10.0; }, 1e-3);
        CHECK(a.empty == 0);
        CHECK(a.within == a.reachable);
    }
}

TEST_CASE("Time-to-go map: random jets, vortices and typed winds against certified solves", "[core][map][exact]")
{
    // A few cells of each map against the shooting solver's certified optimum from that cell: a
    // search that shares no code with the map's rasterised fan.
    std::mt19937_64 rng(20261223);
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    SolverOptions so;
    so.pathSamples = 0;
    // Six fields; the sanitizer build (ZERMELO_CROSS_CHECK_CASES set) the first three.
    const int fields = std::getenv("ZERMELO_CROSS_CHECK_CASES") ? 3 : 6;
    int compared = 0;
    for (int k = 0; k < fields; ++k) {
        const double V = 10.0;
        WindFieldPtr field;
        if (k % 3 == 0)
            field = makeField("jet", {{"U", uniform(5.0, 18.0)}, {"L", uniform(1.0, 3.0)}}, V);
        else if (k % 3 == 1)
            field = makeField("vortex", {{"k", uniform(-25.0, 25.0)}, {"r0", uniform(0.8, 2.0)}}, V);
        else
            field = makeExpressionField(std::to_string(uniform(3.0, 12.0)) + "*sin(" + std::to_string(uniform(0.5, 2.0)) + "*y)",
                                        std::to_string(uniform(2.0, 8.0)) + "*cos(" + std::to_string(uniform(0.5, 2.0)) + "*x)");
        Scenario s = scenarioWith(field);
        GridSpec grid;
        grid.box = Box{-3.0, 3.0, -2.5, 2.5};
        grid.nx = grid.ny = 96;
        const TimeToGoMap map = timeToGoMap(s, grid, {});
        REQUIRE(map.complete);
        for (int c = 0; c < 8; ++c) {
            const int i = static_cast<int>(uniform(0.0, grid.nx - 1e-9)), j = static_cast<int>(uniform(0.0, grid.ny - 1e-9));
            Scenario from = s;
            from.start = grid.cellCentre(i, j);
            const Solution sol = solve(from, so);
            INFO(field->name() << " k = " << k << ", cell " << from.start.x() << ", " << from.start.y() << ": " << sol.message);
            if (!sol || !sol.check.certified)
                continue;
            ++compared;
            REQUIRE(std::isfinite(map.at(i, j)));
            CHECK(std::abs(map.at(i, j) - sol.travelTime) <= 1e-3 * sol.travelTime);
        }
    }
    CHECK(compared >= 6 * fields);
}

TEST_CASE("Time-to-go map: the time from A in a tide, leaving at t0, against its closed form", "[core][map][time]")
{
    // A wind uniform in space, w(t) = w0 + a sin(ωt): the extremals are straight with constant
    // heading, x(t0 + T) = A + V e_β T + D(T), D(T) = ∫ w over [t0, t0 + T]
    // (core/MATH.md § A wind uniform in space), so the earliest arrival at x is the root of
    // |x − A − D(T)| = V T, unique while |w| < V (the left side grows slower than V T). The drift
    // is the test's own quadrature.
    const double V = 10.0, t0 = 1.7;
    const auto tide = std::make_shared<TidalField>(2.0, -1.0, 5.0, 3.0, 2.0, 0.3);
    REQUIRE_FALSE(tide->stationary());
    Scenario s;
    s.field = tide;
    s.start = Vec2(-0.4, 0.3);
    s.target = Vec2(1.0, 0.0);
    s.airspeed = V;
    s.depart = t0;
    GridSpec grid;
    grid.box = Box{-2.0, 2.0, -1.5, 1.5};
    grid.nx = 40;
    grid.ny = 30;
    MapOptions o;
    o.direction = MapDirection::FromStart;
    o.headings = 360;
    o.samples = 200;
    const TimeToGoMap map = timeToGoMap(s, grid, o);
    REQUIRE(map.complete);
    const auto exact = [&](const Vec2& x) {
        double lo = 0.0, hi = 1.0;
        const auto gap = [&](double T) { return (x - s.start - drift(*tide, t0, t0 + T, 400)).norm() - V * T; };
        REQUIRE(gap(hi) < 0.0);
        for (int k = 0; k < 60; ++k)
            (gap(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
        return 0.5 * (lo + hi);
    };
    double worst = 0.0;
    for (int j = 0; j < grid.ny; j += 3)
        for (int i = 0; i < grid.nx; i += 3) {
            const double T = exact(grid.cellCentre(i, j));
            REQUIRE(std::isfinite(map.at(i, j)));
            worst = std::max(worst, std::abs(map.at(i, j) - T) / T);
        }
    INFO("largest relative error " << worst);
    CHECK(worst < 1e-3);
    // Leaving at another time gives another map: the clock is taken.
    Scenario later = s;
    later.depart = t0 + 0.5;
    const TimeToGoMap other = timeToGoMap(later, grid, o);
    double apart = 0.0;
    for (std::size_t c = 0; c < map.values.size(); ++c)
        apart = std::max(apart, std::abs(other.values[c] - map.values[c]));
    CHECK(apart > 0.01);
    // The time to go to B depends on when the airship is at a place: refused.
    o.direction = MapDirection::ToTarget;
    try {
        timeToGoMap(s, grid, o);
        FAIL("the time to go to B was mapped in a wind that changes with time");
    } catch (const DiagnosticError& e) {
        CHECK(e.diagnostic().code == DiagnosticCode::WindNotStationary);
    }
}
