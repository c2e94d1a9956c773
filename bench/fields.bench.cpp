// The wind fields' evaluation: a typed expression against the preset it spells out.
#include "zermelo/fields/expression_field.hpp"
#include "zermelo/fields/wind_field.hpp"

#include <benchmark/benchmark.h>

namespace {

void velocity(benchmark::State& state, const zermelo::WindField& field)
{
    double x = 0.0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(field.velocity({x, 0.3}, zermelo::kStationaryTime));
        x += 1e-5;
    }
}

} // namespace

// The vortex typed as two expressions (u and v each evaluated from its bytecode; expected well
// under a microsecond), and the preset itself.
static void BM_ExpressionVelocityVortex(benchmark::State& state)
{
    const auto field = zermelo::makeExpressionField("-k*(y - cy)*exp(-((x - cx)^2 + (y - cy)^2)/r0^2)",
                                                    "k*(x - cx)*exp(-((x - cx)^2 + (y - cy)^2)/r0^2)",
                                                    {{"k", 20.0}, {"r0", 1.0}, {"cx", 0.5}, {"cy", 0.5}});
    velocity(state, *field);
}
BENCHMARK(BM_ExpressionVelocityVortex)->Unit(benchmark::kNanosecond)->Repetitions(5)->ReportAggregatesOnly(true);

static void BM_PresetVelocityVortex(benchmark::State& state)
{
    const auto field = zermelo::makeField("vortex", {{"k", 20.0}, {"r0", 1.0}, {"cx", 0.5}, {"cy", 0.5}}, 10.0);
    velocity(state, *field);
}
BENCHMARK(BM_PresetVelocityVortex)->Unit(benchmark::kNanosecond)->Repetitions(5)->ReportAggregatesOnly(true);
