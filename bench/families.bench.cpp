#include "zermelo/flights/baselines.hpp"
#include "zermelo/flights/families.hpp"
#include "zermelo/value/grid_solver.hpp"
#include "zermelo/value/time_to_go_map.hpp"

#include <benchmark/benchmark.h>

namespace {

zermelo::Scenario scenario(const char* field, zermelo::ParameterMap params = {})
{
    zermelo::Scenario s;
    s.airspeed = 10.0;
    s.start = {1.0, 1.0};
    s.target = {0.0, 0.0};
    s.field = zermelo::makeField(field, params, s.airspeed);
    return s;
}

void family(benchmark::State& state, const zermelo::Scenario& s)
{
    zermelo::FamilyOptions o;
    o.count = 360;
    o.samples = 200;
    o.duration = 0.5;
    o.bounds = zermelo::Box{-4.0, 4.0, -4.0, 4.0};
    // The previous family stays alive until the next one is built, as in the UI: freeing it first
    // would hand its pages back to the system and time the page faults of the next allocation.
    zermelo::Family previous;
    for (auto _ : state) {
        previous = zermelo::backwardFamily(s, o);
        benchmark::DoNotOptimize(previous);
    }
}

} // namespace

// 360 backward extremals × 200 samples over 0.5 h (goal ≤ 5 ms).
static void BM_BackwardFamilyLinearShear(benchmark::State& state) { family(state, scenario("linear-shear")); }
BENCHMARK(BM_BackwardFamilyLinearShear)->Unit(benchmark::kMillisecond);

static void BM_BackwardFamilyJet(benchmark::State& state) { family(state, scenario("jet")); }
BENCHMARK(BM_BackwardFamilyJet)->Unit(benchmark::kMillisecond);

// 256 × 256 time-to-go map of the linear shear V = 10, h = 1 over [−2, 2]² (goal ≤ 200 ms).
static void BM_TimeToGoMapLinearShear(benchmark::State& state)
{
    const auto s = scenario("linear-shear");
    zermelo::GridSpec grid;
    grid.box = zermelo::Box{-2.0, 2.0, -2.0, 2.0};
    grid.nx = grid.ny = 256;
    zermelo::TimeToGoMap previous;
    for (auto _ : state) {
        previous = zermelo::timeToGoMap(s, grid);
        benchmark::DoNotOptimize(previous);
    }
}
BENCHMARK(BM_TimeToGoMapLinearShear)->Unit(benchmark::kMillisecond);

// The maps the window and --export-map draw: the fan into B, 256 × 256 over [−2, 2]², for the
// shear, the jet and the vortex (goal ≤ 100 ms), and with the error estimate (--export-map).
void fanMap(benchmark::State& state, const zermelo::Scenario& s, bool withError)
{
    zermelo::GridSpec grid;
    grid.box = zermelo::Box{-2.0, 2.0, -2.0, 2.0};
    grid.nx = grid.ny = 256;
    zermelo::MapOptions o;
    o.estimateError = withError;
    zermelo::TimeToGoMap previous;
    for (auto _ : state) {
        previous = zermelo::timeToGoMap(s, grid, o);
        benchmark::DoNotOptimize(previous);
    }
}
static void BM_FanMapJet(benchmark::State& state) { fanMap(state, scenario("jet"), false); }
BENCHMARK(BM_FanMapJet)->Unit(benchmark::kMillisecond);
static void BM_FanMapVortex(benchmark::State& state) { fanMap(state, scenario("vortex"), false); }
BENCHMARK(BM_FanMapVortex)->Unit(benchmark::kMillisecond);
static void BM_FanMapWithErrorLinearShear(benchmark::State& state) { fanMap(state, scenario("linear-shear"), true); }
BENCHMARK(BM_FanMapWithErrorLinearShear)->Unit(benchmark::kMillisecond);
static void BM_FanMapWithErrorJet(benchmark::State& state) { fanMap(state, scenario("jet"), true); }
BENCHMARK(BM_FanMapWithErrorJet)->Unit(benchmark::kMillisecond);

// The same map from the grid value function (goal ≤ 150 ms), for the shear and the jet.
void gridMap(benchmark::State& state, const zermelo::Scenario& s)
{
    zermelo::GridSpec grid;
    grid.box = zermelo::Box{-2.0, 2.0, -2.0, 2.0};
    grid.nx = grid.ny = 256;
    zermelo::TimeToGoMap previous;
    for (auto _ : state) {
        previous = zermelo::gridTimeToGoMap(s, grid);
        benchmark::DoNotOptimize(previous);
    }
}
static void BM_GridMapLinearShear(benchmark::State& state) { gridMap(state, scenario("linear-shear")); }
BENCHMARK(BM_GridMapLinearShear)->Unit(benchmark::kMillisecond);
static void BM_GridMapJet(benchmark::State& state) { gridMap(state, scenario("jet")); }
BENCHMARK(BM_GridMapJet)->Unit(benchmark::kMillisecond);

// The baselines on the default scenario: linear shear h = 1, V = 10, A = (1, 1), B = (0, 0).
static void BM_Pursuit(benchmark::State& state)
{
    const auto s = scenario("linear-shear");
    for (auto _ : state)
        benchmark::DoNotOptimize(zermelo::flyPursuit(s));
}
BENCHMARK(BM_Pursuit)->Unit(benchmark::kMicrosecond);

static void BM_StraightTrack(benchmark::State& state)
{
    const auto s = scenario("linear-shear");
    for (auto _ : state)
        benchmark::DoNotOptimize(zermelo::flyStraightTrack(s));
}
BENCHMARK(BM_StraightTrack)->Unit(benchmark::kMicrosecond);

namespace {

/// The jet's scenario with ten no-fly zones over [−2, 2]² (six circles, four polygons, one of them
/// non-convex), clear of A and B.
zermelo::Scenario jetWithZones()
{
    zermelo::Scenario s = scenario("jet");
    using zermelo::CircleZone;
    using zermelo::PolygonZone;
    s.obstacles.shapes = {CircleZone{{-1.2, 0.8}, 0.3},
                          CircleZone{{-0.5, -1.3}, 0.25},
                          CircleZone{{1.5, -0.6}, 0.3},
                          CircleZone{{0.6, -0.2}, 0.15},
                          CircleZone{{-1.6, -0.4}, 0.2},
                          CircleZone{{0.2, 1.6}, 0.25},
                          PolygonZone{{{-0.75, 0.15}, {-0.45, 0.15}, {-0.45, 0.45}, {-0.75, 0.45}}},
                          PolygonZone{{{1.2, 0.3}, {1.7, 0.2}, {1.5, 0.6}}},
                          PolygonZone{{{0.9, -1.6}, {1.3, -1.5}, {1.1, -1.1}}},
                          PolygonZone{{{0.1, 0.5}, {0.6, 0.5}, {0.6, 0.6}, {0.2, 0.6}, {0.2, 0.9}, {0.1, 0.9}}}};
    return s;
}

void zonedMap(benchmark::State& state, bool withError)
{
    const zermelo::Scenario s = jetWithZones();
    zermelo::GridSpec grid;
    grid.box = zermelo::Box{-2.0, 2.0, -2.0, 2.0};
    grid.nx = grid.ny = 256;
    zermelo::MapOptions o;
    o.estimateError = withError;
    zermelo::TimeToGoMap previous;
    for (auto _ : state) {
        previous = zermelo::timeToGoMap(s, grid, o);
        benchmark::DoNotOptimize(previous);
    }
}

} // namespace

// The 256 × 256 map of the jet among ten no-fly zones, the grid's map (see
// core/MATH.md § No-fly zones on the grid), to pair with BM_FanMapJet and BM_GridMapJet (the
// same map without zones), and with its error column (the grid on half as many cells again) as
// --export-map writes it.
static void BM_ZonedMapJet(benchmark::State& state) { zonedMap(state, false); }
BENCHMARK(BM_ZonedMapJet)->Unit(benchmark::kMillisecond);
static void BM_ZonedMapWithErrorJet(benchmark::State& state) { zonedMap(state, true); }
BENCHMARK(BM_ZonedMapWithErrorJet)->Unit(benchmark::kMillisecond);

// The grid's route A → B (200 cells and the coarse grid for its resolution) in the same jet with
// the ten zones (Arg 1) and without them (Arg 0).
static void BM_GridRouteJetZones(benchmark::State& state)
{
    zermelo::Scenario s = jetWithZones();
    if (state.range(0) == 0)
        s.obstacles.shapes.clear();
    zermelo::GridRoute route;
    for (auto _ : state) {
        route = zermelo::gridRoute(s);
        benchmark::DoNotOptimize(route);
    }
    state.counters["found"] = route.found ? 1.0 : 0.0;
}
BENCHMARK(BM_GridRouteJetZones)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
