// Solver timings: the closed form for one start point, shooting on the shear and on the jet, in
// the double gyre, a wind that changes with time (the front's certified solve and the grid in
// time), and round ten no-fly zones.
#include "zermelo/value/grid_solver.hpp"
#include "zermelo/search/solver.hpp"

#include <benchmark/benchmark.h>

namespace {

zermelo::Scenario shearScenario(zermelo::Vec2 start)
{
    zermelo::Scenario s;
    s.start = start;
    s.airspeed = 10.0;
    s.field = zermelo::makeField("linear-shear", {{"h", 1.0}}, s.airspeed);
    return s;
}

// Every extremal on both branches, the fastest chosen; the start moves a little each time so the
// scan is not served from a cache of identical work.
void BM_ClosedFormNoPath(benchmark::State& state)
{
    zermelo::SolverOptions o;
    o.pathSamples = 0;
    zermelo::Scenario s = shearScenario({1.5, 1.0});
    double dx = 0.0;
    for (auto _ : state) {
        s.start.x() = 1.5 + dx;
        dx = dx > 0.1 ? 0.0 : dx + 1e-4;
        benchmark::DoNotOptimize(zermelo::solveLinearShear(s, o));
    }
}
BENCHMARK(BM_ClosedFormNoPath)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_ClosedFormWithPath(benchmark::State& state)
{
    zermelo::Scenario s = shearScenario({1.5, 1.0});
    for (auto _ : state)
        benchmark::DoNotOptimize(zermelo::solveLinearShear(s));
}
BENCHMARK(BM_ClosedFormWithPath)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_ShootingShear(benchmark::State& state)
{
    zermelo::Scenario s = shearScenario({1.5, 1.0});
    for (auto _ : state)
        benchmark::DoNotOptimize(zermelo::solveShooting(s));
}
BENCHMARK(BM_ShootingShear)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

// The argument is SolverOptions::threads: 0 the default (two on a two-core machine), 1 one thread.
void BM_ShootingJet(benchmark::State& state)
{
    zermelo::Scenario s;
    s.start = {1.5, 1.0};
    s.airspeed = 10.0;
    s.field = zermelo::makeField("jet", {}, s.airspeed);
    zermelo::SolverOptions o;
    o.threads = static_cast<int>(state.range(0));
    zermelo::Solution sol;
    for (auto _ : state) {
        sol = zermelo::solveShooting(s, o);
        benchmark::DoNotOptimize(sol);
    }
    // The goal (≤ 2 ms) holds when the search certifies itself: say whether it did, and how.
    state.counters["certified"] = sol.check.certified ? 1.0 : 0.0;
    state.counters["by_front"] = sol.check.method == zermelo::CheckMethod::Front ? 1.0 : 0.0;
    state.counters["rays"] = sol.check.rays;
}
BENCHMARK(BM_ShootingJet)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

// The grid's check of the jet case: its route A → B on 200 cells and the coarse one for its resolution.
void BM_GridRouteJet(benchmark::State& state)
{
    zermelo::Scenario s;
    s.start = {1.5, 1.0};
    s.airspeed = 10.0;
    s.field = zermelo::makeField("jet", {}, s.airspeed);
    for (auto _ : state)
        benchmark::DoNotOptimize(zermelo::gridRoute(s));
}
BENCHMARK(BM_GridRouteJet)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

/// The double gyre (A = 1, ε = 0.25, ω = 2π/10 h⁻¹, L = 1 km: gusts up to about 4.7 km/h) with
/// V = 5 km/h, across the two gyres, departing at t0 = 1 h.
zermelo::Scenario gyreScenario()
{
    zermelo::Scenario s;
    s.start = {0.3, 0.4};
    s.target = {1.7, 0.6};
    s.airspeed = 5.0;
    s.depart = 1.0;
    s.field = zermelo::makeField("double-gyre", {}, s.airspeed);
    return s;
}

// The goal for a wind that changes with time (≤ 20 ms): the fan from A certifies its optimum.
// The argument is SolverOptions::threads as for the jet.
void BM_ShootingDoubleGyre(benchmark::State& state)
{
    const zermelo::Scenario s = gyreScenario();
    zermelo::SolverOptions o;
    o.threads = static_cast<int>(state.range(0));
    zermelo::Solution sol;
    for (auto _ : state) {
        sol = zermelo::solveShooting(s, o);
        benchmark::DoNotOptimize(sol);
    }
    state.counters["certified"] = sol.check.certified ? 1.0 : 0.0;
    state.counters["by_front"] = sol.check.method == zermelo::CheckMethod::Front ? 1.0 : 0.0;
    state.counters["rays"] = sol.check.rays;
}
BENCHMARK(BM_ShootingDoubleGyre)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

// The grid in time on the same flight: its route from A at t0 on 200 cells and the coarse one.
void BM_GridRouteDoubleGyre(benchmark::State& state)
{
    const zermelo::Scenario s = gyreScenario();
    for (auto _ : state)
        benchmark::DoNotOptimize(zermelo::gridRoute(s));
}
BENCHMARK(BM_GridRouteDoubleGyre)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

/// Ten no-fly zones between A = (−2.5, 0.3) and B = (2.5, −0.2): six circles and four polygons
/// (one not convex), so that the fastest path goes round several of them.
zermelo::Scenario tenZones(const char* field)
{
    zermelo::Scenario s;
    s.start = {-2.5, 0.3};
    s.target = {2.5, -0.2};
    s.airspeed = 10.0;
    s.field = zermelo::makeField(field, {}, s.airspeed);
    using zermelo::CircleZone;
    using zermelo::PolygonZone;
    s.obstacles.shapes = {CircleZone{{-1.5, 0.2}, 0.4},
                          CircleZone{{-0.6, -0.7}, 0.35},
                          CircleZone{{0.3, 0.5}, 0.45},
                          CircleZone{{1.4, -0.3}, 0.3},
                          CircleZone{{-0.2, 1.5}, 0.3},
                          CircleZone{{1.0, 1.2}, 0.25},
                          PolygonZone{{{-0.9, 0.0}, {-0.5, -0.1}, {-0.4, 0.3}, {-0.8, 0.4}}},
                          PolygonZone{{{0.6, -0.6}, {1.0, -0.9}, {0.9, -0.2}}},
                          PolygonZone{{{1.8, 0.1}, {2.1, 0.1}, {2.1, 0.5}, {1.9, 0.5}, {1.9, 0.3}, {1.8, 0.3}}},
                          PolygonZone{{{-2.0, -1.0}, {-1.4, -1.1}, {-1.6, -0.6}}}};
    return s;
}

// The goal round zones (≤ 50 ms): the whole solve, the grid's check included, in calm air (Arg 0)
// and in the jet (Arg 1).
void BM_SolveTenZones(benchmark::State& state)
{
    const zermelo::Scenario s = tenZones(state.range(0) == 0 ? "calm" : "jet");
    zermelo::Solution sol;
    for (auto _ : state) {
        sol = zermelo::solve(s);
        benchmark::DoNotOptimize(sol);
    }
    state.counters["rays"] = sol.check.rays;
    state.counters["grid_agrees"] = sol.check.gridAgrees ? 1.0 : 0.0;
    state.counters["certified"] = sol.check.certified ? 1.0 : 0.0;
    state.counters["legs"] = sol.best() ? static_cast<double>(sol.best()->legs.size()) : 0.0;
}
BENCHMARK(BM_SolveTenZones)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

} // namespace
