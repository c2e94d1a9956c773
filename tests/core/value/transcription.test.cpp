// The time-to-go map against a direct transcription (tests/core/value/transcription.hpp): polygons
// of straight legs whose corners BFGS moves to the least flown time, started from the straight
// line, from bowed paths and from the grid solver's route. It shares nothing with the map's fan of
// extremals, so it tests the map's completeness: no path that can be flown beats the map.
#include "zermelo/closed_form/closed_form.hpp"
#include "zermelo/fields/expression_field.hpp"
#include "zermelo/search/solver.hpp"
#include "zermelo/value/grid_solver.hpp"
#include "zermelo/value/time_to_go_map.hpp"

#include "test_support.hpp"
#include "value/transcription.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace zermelo;
using namespace zermelo::test;

namespace {

constexpr int kLegs = 48;

// The least times the transcription finds from p to b, on `legs` legs and on twice as many: its
// descents on 16 legs from the straight line, from paths bowed to either side by a quarter and a
// half of |b − p| and from `route` (when it has one), the best two of them refined to `legs`, the
// better of those to 2·legs. +∞ when none can be flown.
struct Transcribed {
    double time = std::numeric_limits<double>::infinity(); ///< on 2·legs legs: the flown time
    double coarse = std::numeric_limits<double>::infinity(); ///< on `legs` legs
    /// Richardson's extrapolation of the two (the polygon's excess falls as 1/N²): an estimate of
    /// the optimum, no longer a time that is flown
    double extrapolated() const { return (4.0 * time - coarse) / 3.0; }
};

Transcribed transcribe(const Transcription& tr, const Vec2& p, const Vec2& b, const std::vector<Vec2>& route, int legs = kLegs)
{
    std::vector<std::vector<Vec2>> guesses;
    const Vec2 d = b - p, n(-d.y(), d.x());
    for (const double bow : {0.0, 0.25, -0.25, 0.5, -0.5}) {
        std::vector<Vec2> g;
        for (int k = 0; k <= 16; ++k) {
            const double s = k / 16.0;
            g.push_back(p + s * d + 4.0 * bow * s * (1.0 - s) * n);
        }
        guesses.push_back(std::move(g));
    }
    if (route.size() >= 2)
        guesses.push_back(route);
    std::vector<std::pair<double, std::vector<Vec2>>> found;
    for (const std::vector<Vec2>& g : guesses) {
        std::vector<Vec2> c = tr.optimise(g, 16);
        found.emplace_back(tr.pathTime(c), std::move(c));
    }
    const auto faster = [](const auto& a, const auto& b) { return a.first < b.first; };
    std::sort(found.begin(), found.end(), faster);
    found.resize(std::min<std::size_t>(2, found.size()));
    for (auto& [time, corners] : found)
        if (std::isfinite(time)) {
            corners = tr.optimise(corners, legs, 16);
            time = tr.pathTime(corners);
        }
    std::sort(found.begin(), found.end(), faster);
    Transcribed out;
    if (found.empty() || !std::isfinite(found.front().first))
        return out;
    out.coarse = found.front().first;
    out.time = tr.pathTime(tr.optimise(found.front().second, 2 * legs, legs));
    return out;
}

} // namespace

TEST_CASE("Transcription: calm air, a uniform wind and the linear shear against their closed forms", "[core][map][transcription]")
{
    // The reference itself first: it must find the optimum where the optimum is known.
    const double V = 10.0;
    const Vec2 b(0.0, 0.0);
    {
        const WindFieldPtr calm = makeField("uniform", {{"u0", 0.0}, {"v0", 0.0}}, V);
        const Transcription tr(*calm, V);
        const Vec2 p(3.0, -1.5);
        CHECK(std::abs(transcribe(tr, p, b, {}).time - p.norm() / V) <= 1e-12 * p.norm() / V);
    }
    {
        const Vec2 w(14.0, -3.0); // faster than V: B is reached from inside the cone only
        const WindFieldPtr uniform = makeField("uniform", {{"u0", w.x()}, {"v0", w.y()}}, V);
        const Transcription tr(*uniform, V);
        const Vec2 p(-2.0, 0.4);
        const double exact = uniformTime(p, b, V, w);
        REQUIRE(std::isfinite(exact));
        CHECK(std::abs(transcribe(tr, p, b, {}).time - exact) <= 1e-9 * exact);
    }
    {
        // The paper's shear, u = −(V/h)·y, h = 1: curved optimal paths, so the polygon is slower by
        // O(1/N²): never below the closed form, its excess a quarter when the legs double.
        const WindFieldPtr shear = makeField("linear-shear", {{"h", 1.0}}, V);
        const Transcription tr(*shear, V);
        const Scenario base = scenarioWith(shear, b, V);
        int compared = 0;
        for (const Vec2& p : {Vec2(1.5, 1.0), Vec2(-2.0, -1.2), Vec2(0.5, 1.8), Vec2(3.0, -0.4)}) {
            Scenario s = base;
            s.start = p;
            const Solution exact = solveLinearShear(s);
            REQUIRE(exact);
            const GridRoute route = gridRoute(s); // the grid's route: a start that can be flown where |w| > V
            const Transcribed t = transcribe(tr, p, b, route.found ? route.path : std::vector<Vec2>{});
            INFO("from " << p.x() << ", " << p.y() << ": closed form " << exact.travelTime << " h, transcription " << t.coarse
                         << " h (48 legs), " << t.time << " h (96 legs)");
            CHECK(t.time >= exact.travelTime * (1.0 - 1e-12));
            CHECK(t.time <= exact.travelTime * (1.0 + 1e-3));
            const double ratio = (t.coarse - exact.travelTime) / (t.time - exact.travelTime);
            CHECK(ratio > 3.5);
            CHECK(ratio < 4.5);
            ++compared;
        }
        CHECK(compared == 4);
    }
}

TEST_CASE("Time-to-go map: random winds, strong ones included, against a direct transcription", "[core][map][exact][transcription]")
{
    // Random cells of random maps. For each: the transcription's least time T_tr on 96 legs (a time
    // that is flown, so an upper bound of the optimum, within O(1/N²) of it) against the map's T.
    //   - No flown path is faster than the map: T ≤ T_tr (1 + 1e-3). A missing sheet of the fan, or a
    //     cell left empty that can be reached, fails here.
    //   - The map's value is a time that can be flown: T_tr ≤ T (1 + 1e-3), the transcription
    //     reaching it from one of its starts (the grid's route among them).
    //   - Against Richardson's extrapolation of 48 and 96 legs, an estimate of the optimum: the map
    //     within 0.1 % everywhere, and within its stated error (MapOptions::estimateError, the
    //     export's error column, an estimate) in at least nine cells of ten.
    std::mt19937_64 rng(20261224);
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const int fields = std::getenv("ZERMELO_CROSS_CHECK_CASES") ? 4 : 12;
    const double V = 10.0;
    int compared = 0, covered = 0, withError = 0, mapAndGridOnly = 0, unreachable = 0;
    double worstAbove = 0.0, worstBelow = 0.0, worstOff = 0.0;
    for (int k = 0; k < fields; ++k) {
        WindFieldPtr field;
        switch (k % 4) {
        case 0: field = makeField("jet", {{"U", uniform(5.0, 20.0)}, {"L", uniform(1.0, 3.0)}}, V); break;
        case 1: field = makeField("vortex", {{"k", uniform(-25.0, 25.0)}, {"r0", uniform(0.8, 2.0)}}, V); break;
        case 2:
            field = makeExpressionField(std::to_string(uniform(3.0, 12.0)) + "*sin(" + std::to_string(uniform(0.5, 2.0)) + "*y)",
                                        std::to_string(uniform(2.0, 8.0)) + "*cos(" + std::to_string(uniform(0.5, 2.0)) + "*x)");
            break;
        default: // a strong uniform stream with a shear across it, |w| up to 2 V
            field = makeExpressionField(std::to_string(uniform(8.0, 16.0)) + "+" + std::to_string(uniform(-2.0, 2.0)) + "*y",
                                        std::to_string(uniform(-3.0, 3.0)));
        }
        const Scenario s = scenarioWith(field, Vec2(0.0, 0.0), V);
        GridSpec grid;
        grid.box = Box{-3.0, 3.0, -2.5, 2.5};
        grid.nx = grid.ny = 96;
        MapOptions mo;
        mo.estimateError = true;
        const TimeToGoMap map = timeToGoMap(s, grid, mo);
        REQUIRE(map.complete);
        const Transcription tr(*field, V);
        for (int c = 0; c < 6; ++c) {
            const int i = static_cast<int>(uniform(0.0, grid.nx - 1e-9)), j = static_cast<int>(uniform(0.0, grid.ny - 1e-9));
            Scenario from = s;
            from.start = grid.cellCentre(i, j);
            GridRouteOptions ro;
            ro.cells = 120;
            const GridRoute route = gridRoute(from, ro);
            const Transcribed tr96 = transcribe(tr, from.start, s.target, route.found ? route.path : std::vector<Vec2>{});
            const double t = tr96.time, m = map.at(i, j);
            INFO(field->name() << " k = " << k << ", cell (" << from.start.x() << ", " << from.start.y() << "): map " << m
                               << " h, transcription " << t << " h, grid " << route.time << " h");
            if (!std::isfinite(t)) {
                // No flown path found: the map may still know one (the transcription's starts may all
                // be unflyable in a wind faster than V), but then the grid must know one too; and
                // where the map knows none, neither may the grid within the map's horizon.
                if (std::isfinite(m)) {
                    CHECK(route.found);
                    ++mapAndGridOnly;
                } else {
                    CHECK((!route.found || route.time > map.horizon));
                    ++unreachable;
                }
                continue;
            }
            if (t > map.horizon)
                continue;
            ++compared;
            REQUIRE(std::isfinite(m));
            CHECK(m <= t * (1.0 + 1e-3));
            CHECK(t <= m * (1.0 + 1e-3));
            worstAbove = std::max(worstAbove, (m - t) / t);
            worstBelow = std::max(worstBelow, (t - m) / t);
            // The export's error column against the extrapolated optimum (itself good to about 1e-5).
            if (std::isfinite(map.errorAt(i, j))) {
                ++withError;
                const double truth = tr96.extrapolated();
                worstOff = std::max(worstOff, std::abs(m - truth) / truth);
                covered += std::abs(m - truth) <= map.errorAt(i, j) + 1e-5 * truth ? 1 : 0;
            }
        }
    }
    CHECK(compared >= 4 * fields);
    CHECK(worstOff <= 1e-3);
    CHECK(covered >= 0.9 * withError);
    WARN("map vs transcription: " << compared << " cells of " << fields << " maps compared (" << mapAndGridOnly
                                  << " more reached by the map and the grid only, " << unreachable
                                  << " unreachable by all three); the map above the best flown path (96 legs) by at most "
                                  << 100.0 * worstAbove << " %, below it by at most " << 100.0 * worstBelow
                                  << " %; against the extrapolated optimum off by at most " << 100.0 * worstOff
                                  << " %, within the stated error in " << covered << " of " << withError << " cells");
}
