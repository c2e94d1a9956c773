// The families in a wind that changes with time (core/MATH.md § Fans and baselines in time):
// the fan from A and its wavefronts in a tide against the drift of the air
// computed here by quadrature, in a shear of changing strength against this file's own RK4, a
// stationary wind that only claims to change against the stationary answers, the family into B
// traced from its arrival time and flown forward again, and the refusals.
#include "zermelo/flights/families.hpp"
#include "zermelo/flights/wavefronts.hpp"
#include "zermelo/search/solver.hpp"

#include "flights/time_test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <memory>
#include <vector>

using namespace zermelo;
using namespace zermelo::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

bool refusedWith(DiagnosticCode code, const auto& call)
{
    try {
        call();
    } catch (const DiagnosticError& e) {
        return e.diagnostic().code == code;
    }
    return false;
}

} // namespace

TEST_CASE("Families in time: in a tide the fan from A is straight rays carried by the air, its fronts circles", "[core][families][time]")
{
    const double V = 3.0;
    Scenario sc;
    sc.start = {0.5, -1.0};
    sc.target = {4.0, 2.0};
    sc.airspeed = V;
    // Up to 1.3 V of tide: the margin V + w·e_β changes sign on some rays, which the fan ignores.
    sc.field = makeField("tidal", {{"u0", 0.4}, {"au", 3.5}, {"av", -1.2}, {"period", 2.0}, {"phase", 0.3}}, V);
    REQUIRE_FALSE(sc.field->stationary());
    FamilyOptions o;
    o.count = 48;
    o.samples = 41;
    o.duration = 1.5;
    o.tolerances = {1e-12, 1e-13, 100000};
    for (const double t0 : {0.0, 0.7, -5.2}) {
        sc.depart = t0;
        INFO("depart " << t0);
        const Family fan = forwardFan(sc, o);
        REQUIRE(fan.members.size() == 48);
        std::vector<double> times;
        for (int k = 0; k < o.samples; k += 8)
            times.push_back(o.duration * k / (o.samples - 1));
        const auto fronts = wavefronts(fan, times, 0.0);
        for (std::size_t i = 0; i < times.size(); ++i) {
            const double tau = times[i];
            const Vec2 centre = sc.start + drift(*sc.field, t0, t0 + tau);
            const int k = static_cast<int>(i) * 8;
            for (const FamilyMember& m : fan.members) {
                REQUIRE(m.path.size() == 41);
                const PathSample& p = m.path[static_cast<std::size_t>(k)];
                const Vec2 expected = centre + V * tau * Vec2(std::cos(m.heading), std::sin(m.heading));
                CHECK((p.position() - expected).norm() <= 1e-9);
                CHECK_THAT(p.beta, WithinAbs(m.heading, 1e-12)); // no gradient: the heading stays
            }
            // The isochrone at τ is the circle of radius Vτ about the drifted start.
            REQUIRE(fronts[i].segments.size() == 1);
            for (const Vec2& q : fronts[i].segments.front())
                CHECK_THAT((q - centre).norm(), WithinAbs(V * tau, 1e-9));
        }
    }
}

TEST_CASE("Families in time: in a shear of changing strength the fan follows its own RK4", "[core][families][time]")
{
    const double V = 10.0;
    Scenario sc;
    sc.start = {0.3, 0.4};
    sc.target = {2.0, 0.0};
    sc.airspeed = V;
    const auto shear = std::make_shared<ShearInTime>(8.0, 0.6, 3.0);
    sc.field = shear;
    sc.depart = 0.9;
    FamilyOptions o;
    o.count = 24;
    o.samples = 21;
    o.duration = 0.6;
    o.tolerances = {1e-12, 1e-13, 100000};
    const Family fan = forwardFan(sc, o);
    REQUIRE(fan.members.size() == 24);
    for (const FamilyMember& m : fan.members) {
        REQUIRE(m.path.size() == 21);
        // The sign of Zermelo's equation: u_y = −k(t) < 0 turns every heading counter-clockwise.
        // (The vertical headings are at rest: cos β = 0.)
        for (std::size_t k = 1; k < m.path.size(); ++k)
            CHECK(m.path[k].beta - m.path[k - 1].beta > (std::abs(std::cos(m.heading)) > 0.1 ? 0.0 : -1e-12));
        for (int k = 4; k < o.samples; k += 4) {
            const double tau = o.duration * k / (o.samples - 1);
            const Ray r = flyRay(*shear, V, sc.start, m.heading, sc.depart, tau, 40 * k);
            const PathSample& p = m.path[static_cast<std::size_t>(k)];
            INFO("β0 " << m.heading << ", τ " << tau);
            CHECK_THAT(p.x, WithinAbs(r[0], 1e-8));
            CHECK_THAT(p.y, WithinAbs(r[1], 1e-8));
            CHECK_THAT(p.beta, WithinAbs(r[2], 1e-9));
        }
    }
    // The departure matters: the same fan an hour later is another.
    Scenario later = sc;
    later.depart = sc.depart + 0.5;
    const Family other = forwardFan(later, o);
    double moved = 0.0;
    for (std::size_t i = 0; i < fan.members.size(); ++i)
        moved = std::max(moved, (fan.members[i].path.back().position() - other.members[i].path.back().position()).norm());
    CHECK(moved > 0.05);
}

TEST_CASE("Families in time: a stationary wind that claims to change gives the stationary families", "[core][families][time]")
{
    const double V = 10.0;
    for (const char* name : {"jet", "vortex"}) {
        INFO(name);
        Scenario still;
        still.start = {1.0, 1.0};
        still.target = {0.0, 0.0};
        still.airspeed = V;
        still.field = makeField(name, {}, V);
        Scenario timed = still;
        timed.field = std::make_shared<ClaimsToChange>(still.field);
        timed.depart = 4.25;
        FamilyOptions o;
        o.count = 36;
        o.samples = 50;
        o.duration = 0.4;
        o.bounds = Box{-3.0, 3.0, -3.0, 3.0};
        FamilyOptions into = o;
        into.arrival = -2.5;
        const Family pairs[2][2] = {{forwardFan(still, o), forwardFan(timed, o)}, {backwardFamily(still, o), backwardFamily(timed, into)}};
        for (const auto& pair : pairs) {
            REQUIRE(pair[0].members.size() == pair[1].members.size());
            for (std::size_t i = 0; i < pair[0].members.size(); ++i) {
                const auto& a = pair[0].members[i].path;
                const auto& b = pair[1].members[i].path;
                REQUIRE(a.size() == b.size());
                for (std::size_t k = 0; k < a.size(); ++k) {
                    CHECK(std::abs(a[k].t - b[k].t) <= 1e-12);
                    CHECK((a[k].position() - b[k].position()).norm() <= 1e-12);
                    CHECK(std::abs(a[k].beta - b[k].beta) <= 1e-12);
                }
            }
        }
    }
}

TEST_CASE("Families in time: the family into B traced from its arrival time reaches B then when flown forward", "[core][families][time]")
{
    const double V = 10.0;
    Scenario sc;
    sc.start = {-1.0, 0.5};
    sc.target = {1.0, 0.2};
    sc.airspeed = V;
    const auto jet = std::make_shared<PulsingJet>(6.0, 0.4, 5.0, 1.5);
    const WindFieldPtr moving = makeField("moving-vortex", {{"vx", 2.0}, {"vy", -1.0}, {"cx", 0.0}, {"cy", 0.0}}, V);
    for (const WindFieldPtr& field : {WindFieldPtr(jet), moving}) {
        INFO(field->name());
        sc.field = field;
        sc.depart = 0.0;
        FamilyOptions o;
        o.count = 16;
        o.samples = 11;
        o.duration = 0.5;
        o.tolerances = {1e-12, 1e-13, 100000};
        o.arrival = 1.75;
        const Family family = backwardFamily(sc, o);
        REQUIRE(family.members.size() == 16);
        for (const FamilyMember& m : family.members) {
            REQUIRE(m.path.size() == 11);
            for (int k = 2; k < o.samples; k += 4) {
                const PathSample& start = m.path[static_cast<std::size_t>(k)];
                const double tau = start.t;
                // From its point at t_B − τ, flown forward for τ, the member lands on B at t_B.
                const Ray r = flyRay(*field, V, start.position(), start.beta, *o.arrival - tau, tau, 400 * k);
                INFO("β_B " << m.heading << ", τ " << tau);
                CHECK((Vec2(r[0], r[1]) - sc.target).norm() <= 1e-8);
                CHECK(std::abs(std::remainder(r[2] - m.heading, kTwoPi)) <= 1e-8);
            }
        }
        // Another arrival time is another family.
        FamilyOptions later = o;
        later.arrival = *o.arrival + 0.3;
        const Family other = backwardFamily(sc, later);
        double moved = 0.0;
        for (std::size_t i = 0; i < family.members.size(); ++i)
            moved = std::max(moved, (family.members[i].path.back().position() - other.members[i].path.back().position()).norm());
        CHECK(moved > 1e-3);
    }
}

TEST_CASE("Families in time: the family into B without an arrival time is refused with the reason", "[core][families][time][refuse]")
{
    const double V = 10.0;
    Scenario sc;
    sc.start = {1.0, 1.0};
    sc.target = {0.0, 0.0};
    sc.airspeed = V;
    sc.field = makeField("double-gyre", {}, V);
    FamilyOptions o;
    o.count = 8;
    o.samples = 5;
    CHECK(refusedWith(DiagnosticCode::FamilyArrival, [&] { backwardFamily(sc, o); }));
    const std::string why = describe(Diagnostic(DiagnosticCode::FamilyArrival, {std::int64_t{1000000}}));
    CHECK(why.find("time of arrival at B") != std::string::npos);
    for (const double bad : {kNaN, std::numeric_limits<double>::infinity(), 2e6}) {
        o.arrival = bad;
        CHECK(refusedWith(DiagnosticCode::FamilyArrival, [&] { backwardFamily(sc, o); }));
    }
    o.arrival = 3.0;
    CHECK(backwardFamily(sc, o).members.size() == 8);
    // The fan from A departs at the scenario's departure: it needs no arrival.
    o.arrival.reset();
    CHECK(forwardFan(sc, o).members.size() == 8);
    // A stationary wind needs none either; a given one must still be a number.
    sc.field = makeField("jet", {}, V);
    CHECK(backwardFamily(sc, o).members.size() == 8);
    o.arrival = kNaN;
    CHECK(refusedWith(DiagnosticCode::FamilyArrival, [&] { backwardFamily(sc, o); }));
}
