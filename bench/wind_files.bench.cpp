// Winds from data files: loading a large NetCDF grid (the goal: 500 × 500 × 24 in at most 1 s,
// memory within 3 × the data), and the solver on a gridded wind against the same analytic wind
// (the goal: at most 3 × slower).
#include "zermelo/fields/wind_file.hpp"
#include "zermelo/search/solver.hpp"

#include <benchmark/benchmark.h>
#include <netcdf.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

/// The resident set's peak (kB) since the last reset (Linux: VmHWM of /proc/self/status).
long peakKilobytes()
{
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("VmHWM:", 0) == 0)
            return std::stol(line.substr(6));
    return 0;
}

void resetPeak() { std::ofstream("/proc/self/clear_refs") << "5"; }

/// A 500 × 500 × 24 NetCDF file of float u, v (the data: 2 × 6 million floats, 48 MB), written once.
const std::string& largeFile()
{
    static const std::string path = [] {
        const std::string p = (std::filesystem::temp_directory_path() / "zermelo-bench-500x500x24.nc").string();
        constexpr std::size_t nx = 500, ny = 500, nt = 24;
        int id = 0, dx = 0, dy = 0, dt = 0, vx = 0, vy = 0, vt = 0, vu = 0, vv = 0;
        nc_create(p.c_str(), NC_CLOBBER | NC_NETCDF4, &id);
        nc_def_dim(id, "x", nx, &dx);
        nc_def_dim(id, "y", ny, &dy);
        nc_def_dim(id, "time", nt, &dt);
        nc_def_var(id, "x", NC_DOUBLE, 1, &dx, &vx);
        nc_def_var(id, "y", NC_DOUBLE, 1, &dy, &vy);
        nc_def_var(id, "time", NC_DOUBLE, 1, &dt, &vt);
        nc_put_att_text(id, vx, "units", 2, "km");
        nc_put_att_text(id, vy, "units", 2, "km");
        nc_put_att_text(id, vt, "units", 29, "hours since 2026-01-01 00:00");
        const int dims[3] = {dt, dy, dx};
        nc_def_var(id, "u", NC_FLOAT, 3, dims, &vu);
        nc_def_var(id, "v", NC_FLOAT, 3, dims, &vv);
        nc_put_att_text(id, vu, "units", 5, "m s-1");
        nc_put_att_text(id, vv, "units", 5, "m s-1");
        nc_enddef(id);
        std::vector<double> axis(nx), times(nt);
        for (std::size_t i = 0; i < nx; ++i)
            axis[i] = 0.2 * static_cast<double>(i);
        for (std::size_t k = 0; k < nt; ++k)
            times[k] = static_cast<double>(k);
        nc_put_var_double(id, vx, axis.data());
        nc_put_var_double(id, vy, axis.data());
        nc_put_var_double(id, vt, times.data());
        std::vector<float> u(nx * ny * nt), v(u.size());
        for (std::size_t k = 0; k < nt; ++k)
            for (std::size_t j = 0; j < ny; ++j)
                for (std::size_t i = 0; i < nx; ++i) {
                    const double x = 0.2 * static_cast<double>(i), y = 0.2 * static_cast<double>(j), t = static_cast<double>(k);
                    u[(k * ny + j) * nx + i] = static_cast<float>(3.0 * std::sin(0.05 * y + 0.1 * t));
                    v[(k * ny + j) * nx + i] = static_cast<float>(2.0 * std::cos(0.04 * x));
                }
        nc_put_var_float(id, vu, u.data());
        nc_put_var_float(id, vv, v.data());
        nc_close(id);
        return p;
    }();
    return path;
}

void BM_LoadNetCdf500x500x24(benchmark::State& state)
{
    const std::string& path = largeFile();
    long before = 0, peak = 0;
    for (auto _ : state) {
        state.PauseTiming();
        resetPeak();
        before = peakKilobytes();
        state.ResumeTiming();
        auto field = zermelo::loadWindFile(path);
        benchmark::DoNotOptimize(field);
        state.PauseTiming();
        peak = std::max(peak, peakKilobytes() - before);
        field.reset();
        state.ResumeTiming();
    }
    // The data: 2 components × 6 million values, as floats in the file (48 MB) and as doubles (96 MB).
    constexpr double kFloatMB = 2.0 * 500 * 500 * 24 * 4 / 1e6;
    state.counters["peak_MB"] = static_cast<double>(peak) / 1e3;
    state.counters["peak_per_float_data"] = static_cast<double>(peak) / 1e3 / kFloatMB;
    state.counters["peak_per_double_data"] = static_cast<double>(peak) / 1e3 / (2.0 * kFloatMB);
}
BENCHMARK(BM_LoadNetCdf500x500x24)->Unit(benchmark::kMillisecond)->Iterations(3)->Repetitions(3)->ReportAggregatesOnly(true);

/// The scenario of BM_ShootingJet (solver.bench.cpp), on the analytic jet (argument 0) or on the
/// jet sampled every 0.05 km over [−10, 10] × [−8, 8] (argument 1).
void BM_SolveJetAnalyticOrGridded(benchmark::State& state)
{
    zermelo::Scenario s;
    s.start = {1.5, 1.0};
    s.airspeed = 10.0;
    s.field = zermelo::makeField("jet", {}, s.airspeed);
    if (state.range(0) == 1) {
        zermelo::WindGrid g;
        g.source = "sampled jet";
        g.origin = zermelo::Vec2(-10.0, -8.0);
        g.spacing = zermelo::Vec2(0.05, 0.05);
        g.nx = 401;
        g.ny = 321;
        g.times = {0.0};
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i) {
                const zermelo::Vec2 w = s.field->velocity(g.origin + zermelo::Vec2(0.05 * i, 0.05 * j), 0.0);
                g.u.push_back(w.x());
                g.v.push_back(w.y());
            }
        s.field = std::make_shared<zermelo::GriddedWindField>(g);
    }
    zermelo::Solution sol;
    for (auto _ : state) {
        sol = zermelo::solve(s);
        benchmark::DoNotOptimize(sol);
    }
    state.counters["certified"] = sol.check.certified ? 1.0 : 0.0;
    state.counters["rays"] = sol.check.rays;
    state.counters["time_h"] = sol.travelTime;
}
BENCHMARK(BM_SolveJetAnalyticOrGridded)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

} // namespace
