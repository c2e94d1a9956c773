// The families of extremals into B and from A: order, origins, the closed form, H = 0, bad input.
#include "zermelo/numerics/dynamics.hpp"
#include "zermelo/flights/families.hpp"
#include "zermelo/numerics/integrate.hpp"
#include "zermelo/search/solver.hpp"

#include "numerics/task_pool.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cmath>
#include <memory>
#include <vector>

using namespace zermelo;
using namespace zermelo::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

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

TEST_CASE("Families: linear-shear closed form matches direct integration", "[core][families][closed-form]")
{
    // The linear shear is computed from the closed form (core/MATH.md § The linear shear);
    // integrateExtremal integrates the ODE independently. count = 8 includes the headings ±π/2,
    // where the secants are largest.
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
    io.tolerances.relTol = 1e-12;
    io.tolerances.absTol = 1e-13;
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

TEST_CASE("Families: H = 0 and the costate equation hold along members of every stationary preset", "[core][families][hamiltonian]")
{
    // Stationary winds only: the families refuse a wind that changes with time, in which H is not
    // conserved (core/MATH.md § Winds that change with time; tests/core/numerics/dynamics.test.cpp
    // checks dH/dt = λ·∂w/∂t there).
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
    o.tolerances.relTol = 1e-11;
    o.tolerances.absTol = 1e-12;
    const Family f = backwardFamily(s, o);
    REQUIRE(f.members.size() == 36);
    const double dt = o.duration / (o.samples - 1);
    int checked = 0;
    for (const auto& m : f.members) {
        REQUIRE(m.path.size() == 801);
        for (std::size_t k = 1; k + 1 < m.path.size(); ++k) {
            const auto& c = m.path[k];
            if (headingSpeedMargin(*field, v, c.position(), c.beta, kStationaryTime) < 0.2 * v)
                continue; // λ is singular where V + w·e_β vanishes
            const auto& lo = m.path[k - 1];
            const auto& hi = m.path[k + 1];
            if (headingSpeedMargin(*field, v, lo.position(), lo.beta, kStationaryTime) < 0.2 * v
                || headingSpeedMargin(*field, v, hi.position(), hi.beta, kStationaryTime) < 0.2 * v)
                continue;
            CHECK_THAT(hamiltonian(*field, v, c.position(), c.beta, kStationaryTime), WithinAbs(0.0, 1e-12));
            const Vec2 lam = costate(*field, v, c.position(), c.beta, kStationaryTime);
            const Vec2 dLam = (costate(*field, v, hi.position(), hi.beta, kStationaryTime) - costate(*field, v, lo.position(), lo.beta, kStationaryTime)) / (2 * dt);
            const Vec2 expected = field->jacobian(c.position(), kStationaryTime).transpose() * lam;
            INFO(name << " heading " << m.heading << " τ = " << c.t);
            CHECK((dLam - expected).norm() <= 1e-3 * (1.0 + expected.norm()) * (1.0 + lam.norm()));
            ++checked;
        }
    }
    CHECK(checked > 1000);
}

TEST_CASE("Families: bad input throws, cancellation stops within the members in hand", "[core][families]")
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
    SECTION("cancelled while running: a prefix of members, within the members in hand")
    {
        // The flag goes up at the 500,000th evaluation of the wind; past it each of the pool's
        // threads finishes at most the member it integrates: maxSteps steps of Dormand–Prince's
        // six evaluations (and its first one).
        std::atomic<bool> cancel{false};
        o.cancel = &cancel;
        o.count = 20000;
        o.samples = 200;
        o.duration = 5.0;
        constexpr std::int64_t kRaiseAt = 500000;
        auto counted = s;
        const auto field = std::make_shared<CountingField>(s.field, &cancel, kRaiseAt);
        counted.field = field;
        const Family f = backwardFamily(counted, o);
        REQUIRE(cancel);
        CHECK(f.members.size() < 20000);
        CHECK(!f.members.empty());
        const auto threads = static_cast<std::int64_t>(detail::TaskPool::ofThisThread(o.threads).threads());
        INFO("evaluations after the flag: " << field->evaluations() - kRaiseAt);
        CHECK(field->evaluations() - kRaiseAt <= threads * (6 * static_cast<std::int64_t>(o.tolerances.maxSteps) + 1));
        for (std::size_t i = 0; i < f.members.size(); ++i)
            CHECK_THAT(f.members[i].heading, WithinAbs(kTwoPi * static_cast<double>(i) / 20000.0, 1e-15));
    }
}

TEST_CASE("Families: the members do not depend on the number of threads", "[core][families][threads]")
{
    const auto s = scenarioWith(makeField("vortex", {}, 10.0));
    FamilyOptions o;
    o.count = 48;
    o.samples = 40;
    o.duration = 0.4;
    o.threads = 1;
    const Family one = forwardFan(s, o);
    o.threads = 3;
    const Family three = forwardFan(s, o);
    REQUIRE(one.members.size() == three.members.size());
    for (std::size_t i = 0; i < one.members.size(); ++i) {
        REQUIRE(one.members[i].path.size() == three.members[i].path.size());
        for (std::size_t k = 0; k < one.members[i].path.size(); ++k) {
            CHECK(one.members[i].path[k].x == three.members[i].path[k].x);
            CHECK(one.members[i].path[k].y == three.members[i].path[k].y);
        }
    }
}
