#include "zermelo/wind_field.hpp"

#include <benchmark/benchmark.h>

static void BM_VortexVelocity(benchmark::State& state)
{
    const zermelo::VortexField field(20.0, 1.0, 0.5, 0.5);
    zermelo::Vec2 p(0.3, -0.2);
    for (auto _ : state) {
        benchmark::DoNotOptimize(field.velocity(p));
        p.x() += 1e-9;
    }
}
BENCHMARK(BM_VortexVelocity);
