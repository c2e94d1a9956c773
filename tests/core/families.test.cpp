#include "zermelo/dynamics.hpp"
#include "zermelo/families.hpp"
#include "zermelo/integrate.hpp"
#include "zermelo/solver.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

using namespace zermelo;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

Scenario scenarioWith(WindFieldPtr field, Vec2 target = {0.0, 0.0}, double airspeed = 10.0)
{
    Scenario s;
    s.field = std::move(field);
    s.target = target;
    s.start = target + Vec2(1.0, 0.5);
    s.airspeed = airspeed;
    return s;
}

// Smallest positive root T of |d − w T| = V T, d = B − P (the straight flight in a uniform wind),
// or NaN: (|w|² − V²) T² − 2 (d·w) T + |d|² = 0.
double uniformTime(const Vec2& p, const Vec2& b, double v, const Vec2& w)
{
    const Vec2 d = b - p;
    const double qa = w.squaredNorm() - v * v, qb = -2.0 * d.dot(w), qc = d.squaredNorm();
    if (std::abs(qa) < 1e-14)
        return qb < 0.0 ? -qc / qb : kNaN;
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc < 0.0)
        return kNaN;
    const double r1 = (-qb - std::sqrt(disc)) / (2.0 * qa), r2 = (-qb + std::sqrt(disc)) / (2.0 * qa);
    const double lo = std::min(r1, r2), hi = std::max(r1, r2);
    return lo > 0.0 ? lo : (hi > 0.0 ? hi : kNaN);
}

} // namespace

TEST_CASE("Families: members are ordered by heading and start at their origin", "[core][families]")
{
    const auto s = scenarioWith(makeField("jet", {}, 10.0), {0.2, -0.1});
    FamilyOptions o;
    o.count = 24;
    o.samples = 31;
    o.duration = 0.3;
    SECTION("backward family into B")
    {
        const Family f = backwardFamily(s, o);
        REQUIRE(f.members.size() == 24);
        CHECK(f.duration == 0.3);
        for (std::size_t i = 0; i < f.members.size(); ++i) {
            const auto& m = f.members[i];
            CHECK_THAT(m.heading, WithinAbs(kTwoPi * static_cast<double>(i) / 24.0, 1e-15));
            REQUIRE(m.path.size() == 31);
            CHECK(m.path.front().t == 0.0);
            CHECK_THAT(m.path.front().x, WithinAbs(0.2, 1e-15));
            CHECK_THAT(m.path.front().y, WithinAbs(-0.1, 1e-15));
            CHECK_THAT(m.path.back().t, WithinAbs(0.3, 1e-15));
            for (std::size_t k = 1; k < m.path.size(); ++k)
                CHECK_THAT(m.path[k].t - m.path[k - 1].t, WithinAbs(0.01, 1e-12));
        }
    }
    SECTION("forward fan from A")
    {
        const Family f = forwardFan(s, o);
        REQUIRE(f.members.size() == 24);
        for (const auto& m : f.members) {
            CHECK_THAT(m.path.front().x, WithinAbs(s.start.x(), 1e-15));
            CHECK_THAT(m.path.front().y, WithinAbs(s.start.y(), 1e-15));
        }
    }
    SECTION("members stop where they leave the bounds, keeping the exit sample")
    {
        o.bounds = Box{-0.5, 0.5, -0.5, 0.5};
        o.duration = 1.0;
        const Family f = backwardFamily(s, o);
        for (const auto& m : f.members) {
            REQUIRE(m.path.size() >= 2);
            for (std::size_t k = 0; k + 1 < m.path.size(); ++k)
                CHECK(o.bounds->contains(m.path[k].position()));
            if (m.path.size() < 31)
                CHECK_FALSE(o.bounds->contains(m.path.back().position()));
        }
    }
}

TEST_CASE("Families: calm-air wavefronts are circles of radius V·τ", "[core][families][wavefronts]")
{
    const Vec2 b(0.5, -1.0);
    const auto s = scenarioWith(std::make_shared<CalmField>(), b, 12.0);
    FamilyOptions o;
    o.count = 90;
    o.samples = 41;
    o.duration = 0.5;
    const bool backward = GENERATE(true, false);
    const Family f = backward ? backwardFamily(s, o) : forwardFan(s, o);
    const Vec2 centre = backward ? s.target : s.start;
    const double tau = GENERATE(0.0, 0.1, 0.2375, 0.5);
    const auto fronts = wavefronts(f, {tau}, 0.0);
    REQUIRE(fronts.size() == 1);
    CHECK(fronts[0].time == tau);
    REQUIRE(fronts[0].segments.size() == 1);
    const auto& ring = fronts[0].segments[0];
    REQUIRE(ring.size() == 91); // closed: the first point is repeated at the end
    CHECK_THAT((ring.front() - ring.back()).norm(), WithinAbs(0.0, 1e-15));
    for (std::size_t i = 0; i < 90; ++i) {
        CHECK_THAT((ring[i] - centre).norm(), WithinAbs(12.0 * tau, 1e-12));
        // ordered along the front: the i-th point lies in direction of heading i (forward) or
        // opposite to it (backward: the airship flies with heading β_B into B)
        const Vec2 dir = (backward ? -1.0 : 1.0) * headingVector(kTwoPi * static_cast<double>(i) / 90.0);
        if (tau > 0.0)
            CHECK_THAT((ring[i] - centre).normalized().dot(dir), WithinAbs(1.0, 1e-12));
    }
}

TEST_CASE("Families: uniform-wind wavefronts are drifting circles", "[core][families][wavefronts]")
{
    // Backward from B: the starts that reach B in time τ are B − w τ − V e τ, the circle of radius V τ
    // centred at B − w τ. Forward from A: the circle of radius V τ centred at A + w τ.
    const Vec2 w = GENERATE(Vec2(3.0, -4.0), Vec2(-15.0, 2.0));
    const auto s = scenarioWith(std::make_shared<UniformField>(w.x(), w.y()), {1.0, 2.0}, 10.0);
    FamilyOptions o;
    o.count = 72;
    o.samples = 21;
    o.duration = 0.4;
    const double tau = 0.3;
    SECTION("backward")
    {
        const auto fronts = wavefronts(backwardFamily(s, o), {tau}, 0.0);
        const Vec2 centre = s.target - w * tau;
        for (const auto& seg : fronts.at(0).segments)
            for (const Vec2& p : seg)
                CHECK_THAT((p - centre).norm(), WithinAbs(10.0 * tau, 1e-12));
    }
    SECTION("forward")
    {
        const auto fronts = wavefronts(forwardFan(s, o), {tau}, 0.0);
        const Vec2 centre = s.start + w * tau;
        for (const auto& seg : fronts.at(0).segments)
            for (const Vec2& p : seg)
                CHECK_THAT((p - centre).norm(), WithinAbs(10.0 * tau, 1e-12));
    }
}

TEST_CASE("Families: wavefronts break where members stop or separate", "[core][families][wavefronts]")
{
    const auto s = scenarioWith(std::make_shared<CalmField>(), {0.0, 0.0}, 10.0);
    FamilyOptions o;
    o.count = 12;
    o.samples = 11;
    o.duration = 0.1;
    SECTION("a gap limit below the spacing of neighbours leaves single points")
    {
        const Family f = backwardFamily(s, o);
        // neighbours at τ = 0.1 are 2·1·sin(15°) ≈ 0.518 km apart
        CHECK(wavefronts(f, {0.1}, 0.3).at(0).segments.size() == 12);
        const auto joined = wavefronts(f, {0.1}, 0.6);
        REQUIRE(joined.at(0).segments.size() == 1);
        CHECK(joined[0].segments[0].size() == 13);
    }
    SECTION("members that left the bounds split the front into one open arc")
    {
        // backward members with heading β move along −e_β; those with cos β < −0.5 leave x ≤ 0.5
        o.count = 72;
        o.bounds = Box{-2.0, 0.5, -2.0, 2.0};
        const Family f = backwardFamily(s, o);
        const auto front = wavefronts(f, {0.1}, 0.0).at(0);
        REQUIRE(front.segments.size() == 1);
        const auto& arc = front.segments[0];
        CHECK(arc.size() < 72);
        CHECK((arc.front() - arc.back()).norm() > 0.5);
        for (const Vec2& p : arc) {
            CHECK_THAT(p.norm(), WithinAbs(1.0, 1e-12));
            CHECK(p.x() <= 0.5 + 1e-12);
        }
    }
    SECTION("times outside the family give empty fronts; points interpolate linearly in time")
    {
        const Family f = backwardFamily(s, o);
        const auto fronts = wavefronts(f, {-0.1, 0.2, 0.055}, 0.0);
        REQUIRE(fronts.size() == 3);
        CHECK(fronts[0].segments.empty());
        CHECK(fronts[1].segments.empty());
        REQUIRE(fronts[2].segments.size() == 1);
        for (const Vec2& p : fronts[2].segments[0])
            CHECK_THAT(p.norm(), WithinAbs(0.55, 1e-12));
    }
}

TEST_CASE("Families: linear-shear closed form matches direct integration", "[core][families][closed-form]")
{
    // The linear shear is computed from the closed form (MATH.md); integrateExtremal integrates the
    // ODE independently. count = 8 includes the headings ±π/2, where the secants are largest.
    const double h = GENERATE(1.0, -0.5, 10.0, 0.1);
    const Vec2 b = GENERATE(Vec2(0.0, 0.0), Vec2(0.3, -0.4));
    const double v = 10.0;
    const auto field = makeField("linear-shear", {{"h", h}}, v);
    const auto s = scenarioWith(field, b, v);
    FamilyOptions o;
    o.count = 8;
    o.samples = 41;
    o.duration = 0.25;
    const bool backward = GENERATE(true, false);
    const Family f = backward ? backwardFamily(s, o) : forwardFan(s, o);
    REQUIRE(f.members.size() == 8);
    IntegrationOptions io;
    io.duration = o.duration;
    io.samples = o.samples;
    io.relTol = 1e-12;
    io.absTol = 1e-13;
    for (const auto& m : f.members) {
        const Vec2 origin = backward ? s.target : s.start;
        const auto ref = integrateExtremal(*field, v, origin, m.heading, backward ? -1.0 : 1.0, io);
        REQUIRE(ref.completed);
        REQUIRE(m.path.size() == ref.path.size());
        double scale = 1.0;
        for (const auto& p : ref.path)
            scale = std::max(scale, p.position().norm());
        for (std::size_t k = 0; k < m.path.size(); ++k) {
            INFO("h = " << h << ", heading " << m.heading << ", sample " << k);
            CHECK_THAT(m.path[k].t, WithinAbs(ref.path[k].t, 1e-14));
            CHECK_THAT(m.path[k].x, WithinAbs(ref.path[k].x, 1e-8 * scale));
            CHECK_THAT(m.path[k].y, WithinAbs(ref.path[k].y, 1e-8 * scale));
            CHECK_THAT(wrapAngleSigned(m.path[k].beta - ref.path[k].beta), WithinAbs(0.0, 1e-9));
        }
    }
}

TEST_CASE("Families: H = 0 and the costate equation hold along members of every preset", "[core][families][hamiltonian]")
{
    // H = 1 + λ·f with λ = −e_β/(V + w·e_β) vanishes by construction wherever λ exists; the real
    // content is that this λ, followed along the sampled member, obeys the costate equation
    // dλ/dt = −Jᵀλ (forward time), i.e. dλ/dτ = +Jᵀλ in the time-to-go τ of the backward family.
    const std::string name = GENERATE(as<std::string>{}, "calm", "uniform", "linear-shear", "rotation", "vortex", "jet");
    const double v = 10.0;
    const auto field = makeField(name, {}, v);
    const auto s = scenarioWith(field, {0.1, 0.2}, v);
    FamilyOptions o;
    o.count = 36;
    o.samples = 801;
    o.duration = 0.2;
    o.relTol = 1e-11;
    o.absTol = 1e-12;
    const Family f = backwardFamily(s, o);
    REQUIRE(f.members.size() == 36);
    const double dt = o.duration / (o.samples - 1);
    int checked = 0;
    for (const auto& m : f.members) {
        REQUIRE(m.path.size() == 801);
        for (std::size_t k = 1; k + 1 < m.path.size(); ++k) {
            const auto& c = m.path[k];
            if (headingSpeedMargin(*field, v, c.position(), c.beta) < 0.2 * v)
                continue; // λ is singular where V + w·e_β vanishes
            const auto& lo = m.path[k - 1];
            const auto& hi = m.path[k + 1];
            if (headingSpeedMargin(*field, v, lo.position(), lo.beta) < 0.2 * v
                || headingSpeedMargin(*field, v, hi.position(), hi.beta) < 0.2 * v)
                continue;
            CHECK_THAT(hamiltonian(*field, v, c.position(), c.beta), WithinAbs(0.0, 1e-12));
            const Vec2 lam = costate(*field, v, c.position(), c.beta);
            const Vec2 dLam = (costate(*field, v, hi.position(), hi.beta) - costate(*field, v, lo.position(), lo.beta)) / (2 * dt);
            const Vec2 expected = field->jacobian(c.position()).transpose() * lam;
            INFO(name << " heading " << m.heading << " τ = " << c.t);
            CHECK((dLam - expected).norm() <= 1e-3 * (1.0 + expected.norm()) * (1.0 + lam.norm()));
            ++checked;
        }
    }
    CHECK(checked > 1000);
}

TEST_CASE("Families: bad input throws, cancellation returns promptly", "[core][families]")
{
    const auto s = scenarioWith(makeField("vortex", {}, 10.0));
    FamilyOptions o;
    SECTION("invalid scenario")
    {
        auto bad = s;
        bad.airspeed = -1.0;
        CHECK_THROWS_AS(backwardFamily(bad, o), std::invalid_argument);
        bad = s;
        bad.field = nullptr;
        CHECK_THROWS_AS(forwardFan(bad, o), std::invalid_argument);
    }
    SECTION("invalid options")
    {
        o.count = 0;
        CHECK_THROWS_AS(backwardFamily(s, o), std::invalid_argument);
        o.count = 10;
        o.samples = 1;
        CHECK_THROWS_AS(backwardFamily(s, o), std::invalid_argument);
        o.samples = 10;
        o.duration = std::nan("");
        CHECK_THROWS_AS(backwardFamily(s, o), std::invalid_argument);
        o.duration = 1.0;
        o.bounds = Box{1.0, -1.0, 0.0, 1.0};
        CHECK_THROWS_AS(forwardFan(s, o), std::invalid_argument);
    }
    SECTION("already cancelled: nothing computed")
    {
        std::atomic<bool> cancel{true};
        o.cancel = &cancel;
        CHECK(backwardFamily(s, o).members.empty());
    }
    SECTION("cancelled while running: a prefix of members, soon")
    {
        std::atomic<bool> cancel{false};
        o.cancel = &cancel;
        o.count = 20000;
        o.samples = 200;
        o.duration = 5.0;
        std::thread canceller([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(30));
            cancel = true;
        });
        const auto t0 = std::chrono::steady_clock::now();
        const Family f = backwardFamily(s, o);
        const auto elapsed = std::chrono::steady_clock::now() - t0;
        canceller.join();
        CHECK(f.members.size() < 20000);
        CHECK(elapsed < std::chrono::seconds(2));
        for (std::size_t i = 0; i < f.members.size(); ++i)
            CHECK_THAT(f.members[i].heading, WithinAbs(kTwoPi * static_cast<double>(i) / 20000.0, 1e-15));
    }
}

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
            residuals.push_back(std::abs(v * grad.norm() - 1.0 - field->velocity(p).dot(grad)));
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
    SECTION("cancelled")
    {
        std::atomic<bool> cancel{false};
        MapOptions mo;
        mo.cancel = &cancel;
        mo.headings = 20000;
        mo.samples = 200;
        grid.nx = grid.ny = 512;
        std::thread canceller([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(30));
            cancel = true;
        });
        const auto t0 = std::chrono::steady_clock::now();
        const auto map = timeToGoMap(s, grid, mo);
        const auto elapsed = std::chrono::steady_clock::now() - t0;
        canceller.join();
        CHECK_FALSE(map.complete);
        CHECK(elapsed < std::chrono::seconds(2));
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
