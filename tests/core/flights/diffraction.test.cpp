// The fans of the families round no-fly zones and their fronts, against paths written out here:
// tangent, arc and tangent round a disk (in calm air their length over V, in a uniform wind
// the same geometry with the ground speed of each piece, the arc by Simpson's rule), and chains
// of corners round a square.
#include "zermelo/flights/families.hpp"
#include "zermelo/flights/wavefronts.hpp"

#include "flights/time_test_support.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace zermelo;
using namespace zermelo::test;

namespace {

Vec2 left90(const Vec2& v) { return {-v.y(), v.x()}; }
Vec2 unitAt(double a) { return {std::cos(a), std::sin(a)}; }

/// The ground speed along the unit track e in the uniform wind w, holding the track.
double groundSpeed(const Vec2& e, const Vec2& w, double V)
{
    const double across = w.dot(left90(e));
    return w.dot(e) + std::sqrt(V * V - across * across);
}

/// The time of the path from P to Q round the disk (C, R) in the sense s (+1 counter-clockwise):
/// the tangent from P, the arc, the tangent to Q, each flown holding its track in the wind w.
double roundTime(const Vec2& P, const Vec2& Q, const Vec2& C, double R, int s, const Vec2& w, double V)
{
    const double dP = (P - C).norm(), dQ = (Q - C).norm();
    const double a1 = std::atan2(P.y() - C.y(), P.x() - C.x()) + s * std::acos(std::min(1.0, R / dP));
    const double a2 = std::atan2(Q.y() - C.y(), Q.x() - C.x()) - s * std::acos(std::min(1.0, R / dQ));
    const Vec2 T1 = C + R * unitAt(a1), T2 = C + R * unitAt(a2);
    double sweep = std::fmod(s * (a2 - a1), 2.0 * kPi);
    if (sweep < 0.0)
        sweep += 2.0 * kPi;
    double t = 0.0;
    if ((T1 - P).norm() > 0.0)
        t += (T1 - P).norm() / groundSpeed((T1 - P).normalized(), w, V);
    if ((Q - T2).norm() > 0.0)
        t += (Q - T2).norm() / groundSpeed((Q - T2).normalized(), w, V);
    const int n = 2000; // Simpson's rule on R dθ / g(θ)
    double sum = 0.0;
    for (int k = 0; k <= n; ++k) {
        const double a = a1 + s * sweep * k / n;
        const double g = groundSpeed(s * left90(unitAt(a)), w, V);
        sum += (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * R / g;
    }
    return t + sum * sweep / (3.0 * n);
}

double distanceToSegment(const Vec2& c, const Vec2& p, const Vec2& q)
{
    const Vec2 d = q - p;
    const double f = d.squaredNorm() > 0.0 ? std::clamp((c - p).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return (c - (p + f * d)).norm();
}

double distanceToLines(const Vec2& c, const std::vector<std::vector<Vec2>>& lines)
{
    double best = 1e300;
    for (const auto& l : lines)
        for (std::size_t k = 1; k < l.size(); ++k)
            best = std::min(best, distanceToSegment(c, l[k - 1], l[k]));
    return best;
}

Scenario diskScenario(const Vec2& w, const CircleZone& disk)
{
    Scenario s;
    s.field = w.norm() > 0.0 ? WindFieldPtr(std::make_shared<UniformField>(w.x(), w.y())) : WindFieldPtr(std::make_shared<CalmField>());
    s.start = {-3.0, 0.2};
    s.target = {3.0, -0.1};
    s.airspeed = 10.0;
    s.obstacles.shapes = {disk};
    return s;
}

FamilyOptions options(double duration)
{
    FamilyOptions o;
    o.count = 180;
    o.samples = 120;
    o.duration = duration;
    return o;
}

} // namespace

TEST_CASE("Fans round a disk: the fronts are the times of tangent, arc and tangent", "[core][families][obstacles][diffraction]")
{
    const CircleZone disk{{0.2, 0.1}, 1.0};
    // Calm air, and a uniform wind of 0.3 V (every track on the circle can be flown).
    const Vec2 w = GENERATE(Vec2(0.0, 0.0), Vec2(2.0, -2.2));
    const bool backward = GENERATE(false, true);
    CAPTURE(w.x(), w.y(), backward);
    const Scenario sc = diskScenario(w, disk);
    FamilyOptions o = options(0.9);
    const Family family = backward ? backwardFamily(sc, o) : forwardFan(sc, o);
    // Two grazes, one each side, each a fan along the circle.
    REQUIRE(family.diffracted.size() == 2);
    const std::vector<double> times{0.45, 0.6, 0.75, 0.9};
    const auto fronts = wavefronts(family, times, 0.0);
    std::size_t checked = 0;
    for (const DiffractedFan& fan : family.diffracted) {
        CHECK(fan.zone == 1);
        CHECK_FALSE(fan.corner);
        CHECK_THAT((fan.origin - disk.center).norm(), Catch::Matchers::WithinAbs(disk.radius, 1e-9));
        for (const FamilyMember& m : fan.members) {
            CHECK(m.diffractedAt == 1);
            for (const PathSample& p : m.path)
                REQUIRE(family.obstacles.clearance(p.position()) >= -1e-9);
        }
    }
    const Vec2 origin = backward ? sc.target : sc.start;
    const auto roundTo = [&](const Vec2& p, int s) {
        return backward ? roundTime(p, origin, disk.center, disk.radius, s, w, sc.airspeed)
                        : roundTime(origin, p, disk.center, disk.radius, s, w, sc.airspeed);
    };
    // The flights along the circle, one each way, end where they meet: the point of the circle
    // that the paths round either side reach at the same time.
    for (const DiffractedFan& fan : family.diffracted) {
        REQUIRE(fan.boundary.size() >= 2);
        const PathSample& end = fan.boundary.back();
        REQUIRE(end.t < o.duration - 0.05);
        CHECK_THAT(roundTo(end.position(), 1), Catch::Matchers::WithinAbs(end.t, 1e-7));
        CHECK_THAT(roundTo(end.position(), -1), Catch::Matchers::WithinAbs(end.t, 1e-7));
    }
    for (const Wavefront& f : fronts)
        for (const auto& line : f.diffracted)
            for (const Vec2& p : line) {
                // Not inside the disk, and on a path round it that takes the front's time.
                REQUIRE(family.obstacles.clearance(p) >= -1e-9);
                const double miss = std::min(std::abs(roundTo(p, 1) - f.time), std::abs(roundTo(p, -1) - f.time));
                CHECK(miss <= 1e-7);
                ++checked;
            }
    CHECK(checked > 200);
}

TEST_CASE("Fans round a disk in calm air: the points whose shortest path has length V t lie on the front",
          "[core][families][obstacles][diffraction]")
{
    const CircleZone disk{{0.2, 0.1}, 1.0};
    const Scenario sc = diskScenario({0.0, 0.0}, disk);
    const Family family = forwardFan(sc, options(0.7));
    const double t = 0.6, L = sc.airspeed * t;
    const auto fronts = wavefronts(family, {t}, 0.0);
    REQUIRE(fronts.size() == 1);
    const Vec2 A = sc.start, C = disk.center;
    const double R = disk.radius, dA = (A - C).norm(), tangent = std::sqrt(dA * dA - R * R);
    int tested = 0;
    for (const int s : {1, -1}) {
        // The point reached by the tangent from A, an arc of sweep a and the tangent leaving it,
        // of total length L; kept where it is the shortest path there (the other side no shorter).
        const double a1 = std::atan2(A.y() - C.y(), A.x() - C.x()) + s * std::acos(R / dA);
        for (int k = 1; k < 80; ++k) {
            const double a = kPi * k / 80.0;
            const double rest = L - tangent - R * a;
            if (rest <= 0.0)
                break;
            const double leave = a1 + s * a;
            const Vec2 p = C + R * unitAt(leave) + rest * s * left90(unitAt(leave));
            const double here = roundTime(A, p, C, R, s, {0, 0}, 1.0), there = roundTime(A, p, C, R, -s, {0, 0}, 1.0);
            REQUIRE_THAT(here, Catch::Matchers::WithinRel(L, 1e-9));
            if (there < here || sc.obstacles.segmentClear(A, p))
                continue;
            CAPTURE(s, a, p.x(), p.y());
            // Within the chords' sagitta (48 departures along the circle).
            CHECK(distanceToLines(p, fronts[0].diffracted) <= 5e-3 * R);
            ++tested;
        }
    }
    CHECK(tested >= 20);
}

TEST_CASE("Fans round a square in calm air: chains of corners", "[core][families][obstacles][diffraction]")
{
    Scenario sc;
    sc.field = std::make_shared<CalmField>();
    sc.start = {-3.0, 0.3};
    sc.target = {3.0, 0.0};
    sc.airspeed = 10.0;
    const std::vector<Vec2> v{{-0.8, -0.8}, {0.8, -0.8}, {0.8, 0.8}, {-0.8, 0.8}};
    sc.obstacles.shapes = {PolygonZone{v}};
    const Family family = forwardFan(sc, options(0.7));
    REQUIRE(family.diffracted.size() >= 2);
    for (const DiffractedFan& fan : family.diffracted)
        CHECK(fan.corner);
    const auto fronts = wavefronts(family, {0.35, 0.5, 0.65}, 0.0);
    const std::size_t n = v.size();
    std::size_t checked = 0;
    for (const Wavefront& f : fronts)
        for (const auto& line : f.diffracted)
            for (const Vec2& p : line) {
                REQUIRE(sc.obstacles.clearance(p) >= -1e-9);
                // Some chain A → corner i → … → corner j → p, its legs clear of the square, has
                // length V t.
                double miss = 1e300;
                for (std::size_t i = 0; i < n; ++i) {
                    if (!sc.obstacles.segmentClear(sc.start, v[i], 1e-12))
                        continue;
                    for (const int dir : {1, -1}) {
                        double length = (v[i] - sc.start).norm();
                        std::size_t j = i;
                        for (std::size_t step = 0; step < n; ++step) {
                            if (sc.obstacles.segmentClear(v[j], p, 1e-9))
                                miss = std::min(miss, std::abs(length + (p - v[j]).norm() - sc.airspeed * f.time));
                            const auto next = static_cast<std::size_t>((static_cast<int>(j) + dir + static_cast<int>(n)) % static_cast<int>(n));
                            length += (v[next] - v[j]).norm();
                            j = next;
                        }
                    }
                }
                CHECK(miss <= 1e-8);
                ++checked;
            }
    CHECK(checked > 100);
}

TEST_CASE("Fans round the zones: none without zones or rays, and the rays' limits", "[core][families][obstacles][diffraction]")
{
    const CircleZone disk{{0.2, 0.1}, 1.0};
    FamilyOptions o = options(0.7);
    CHECK(forwardFan(diskScenario({0, 0}, disk), o).diffracted.size() == 2);
    Scenario free = diskScenario({0, 0}, disk);
    free.obstacles.shapes.clear();
    CHECK(forwardFan(free, o).diffracted.empty());
    o.diffractedRays = 0;
    CHECK(forwardFan(diskScenario({0, 0}, disk), o).diffracted.empty());
    for (const int rays : {-1, 1001}) {
        o.diffractedRays = rays;
        CHECK_THROWS_AS(forwardFan(diskScenario({0, 0}, disk), o), DiagnosticError);
    }
    o.diffractedRays = 1000;
    o.samples = 2000; // 2e6 samples a fan
    CHECK_THROWS_AS(forwardFan(diskScenario({0, 0}, disk), o), DiagnosticError);
}

TEST_CASE("Fans round a disk in the jet: integrated members, outside the zones, leaving the circle tangentially",
          "[core][families][obstacles][diffraction]")
{
    const CircleZone disk{{0.0, 0.3}, 0.6};
    Scenario sc = diskScenario({0, 0}, disk);
    sc.field = makeField("jet", {}, 10.0);
    sc.start = {-2.0, 0.0};
    sc.target = {2.0, 0.0};
    const bool backward = GENERATE(false, true);
    const Family family = backward ? backwardFamily(sc, options(0.6)) : forwardFan(sc, options(0.6));
    REQUIRE_FALSE(family.diffracted.empty());
    std::size_t members = 0, flying = 0;
    for (const DiffractedFan& fan : family.diffracted) {
        REQUIRE(fan.members.size() >= 2);
        for (const FamilyMember& m : fan.members) {
            // The first sample on the circle, every sample outside it, and the first step along
            // its tangent (to the step's curvature). Where the jet bends a departure into the
            // disk faster than the circle bends, it stops at once (one sample).
            REQUIRE_FALSE(m.path.empty());
            CHECK_THAT((m.path[0].position() - disk.center).norm(), Catch::Matchers::WithinAbs(disk.radius, 1e-9));
            for (const PathSample& p : m.path)
                REQUIRE(family.obstacles.clearance(p.position()) >= -1e-9);
            ++members;
            if (m.path.size() < 3)
                continue;
            ++flying;
            const Vec2 n = (m.path[0].position() - disk.center).normalized();
            const Vec2 step = m.path[1].position() - m.path[0].position();
            CHECK(std::abs(step.normalized().dot(n)) < 0.05);
        }
    }
    CHECK(2 * flying > members);
    for (const Wavefront& f : wavefronts(family, {0.2, 0.4, 0.6}, 0.0))
        for (const auto& line : f.diffracted)
            for (const Vec2& p : line)
                REQUIRE(family.obstacles.clearance(p) >= -1e-9);
}

TEST_CASE("Fans round a disk on the road of a wind that changes with time: integrated, at the clock's times",
          "[core][families][obstacles][diffraction][time]")
{
    // A uniform wind that says it changes with time: the members are integrated and the flights
    // along the circle read the wind at the clock time, departing at 2 h or arriving at 3 h; the
    // fronts are still the times of tangent, arc and tangent.
    const CircleZone disk{{0.2, 0.1}, 1.0};
    const Vec2 w(2.0, -2.2);
    Scenario sc = diskScenario(w, disk);
    sc.field = std::make_shared<ClaimsToChange>(sc.field);
    sc.depart = 2.0;
    const bool backward = GENERATE(false, true);
    FamilyOptions o = options(0.9);
    o.arrival = 3.0;
    const Family family = backward ? backwardFamily(sc, o) : forwardFan(sc, o);
    REQUIRE(family.diffracted.size() == 2);
    const Vec2 origin = backward ? sc.target : sc.start;
    std::size_t checked = 0;
    for (const Wavefront& f : wavefronts(family, {0.5, 0.7, 0.9}, 0.0))
        for (const auto& line : f.diffracted)
            for (const Vec2& p : line) {
                REQUIRE(family.obstacles.clearance(p) >= -1e-9);
                const auto time = [&](int s) {
                    return backward ? roundTime(p, origin, disk.center, disk.radius, s, w, sc.airspeed)
                                    : roundTime(origin, p, disk.center, disk.radius, s, w, sc.airspeed);
                };
                CHECK(std::min(std::abs(time(1) - f.time), std::abs(time(-1) - f.time)) <= 1e-6);
                ++checked;
            }
    CHECK(checked > 100);
}
