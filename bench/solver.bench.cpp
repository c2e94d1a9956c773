// Solver timings: the closed form for one start point and shooting on the shear and on the jet.
#include "zermelo/solver.hpp"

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
    for (auto _ : state)
        benchmark::DoNotOptimize(zermelo::solveShooting(s, o));
}
BENCHMARK(BM_ShootingJet)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

} // namespace
