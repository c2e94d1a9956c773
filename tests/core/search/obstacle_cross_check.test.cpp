// The solver round no-fly zones against the grid value function (gridRoute, Dijkstra over
// straight segments that knows nothing of extremals) on random scenarios: one to five disks and
// polygons (some not convex, some overlapping) across or near AB, in jets, vortices and linear
// shears, and a few with A or B walled in. Where neither finds a way, the calm-air visibility
// graph of tests/core/obstacles_oracle.hpp says whether a wall of zones is why.
#include "zermelo/search/solver.hpp"
#include "zermelo/value/grid_solver.hpp"
#include "zermelo/fields/wind_field.hpp"

#include "obstacles_oracle.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

using namespace zermelo;
using namespace zermelo::test::oracle;

namespace {

struct Case {
    std::string label;
    Scenario scenario;
};

/// The least signed distance from a's boundary (sampled every 1/400 of its perimeter) to zone b:
/// below zero when they overlap (by about that depth), else about their gap.
double boundaryDistance(const ObstacleShape& a, const ObstacleShape& b)
{
    std::vector<Vec2> samples;
    if (const auto* c = std::get_if<CircleZone>(&a)) {
        for (int k = 0; k < 400; ++k)
            samples.push_back(c->center + c->radius * Vec2(std::cos(k * kTwoPi / 400), std::sin(k * kTwoPi / 400)));
    } else {
        const auto& v = std::get<PolygonZone>(a).vertices;
        for (std::size_t k = 0; k < v.size(); ++k)
            for (int m = 0; m < 60; ++m)
                samples.push_back(v[k] + (m / 60.0) * (v[(k + 1) % v.size()] - v[k]));
    }
    double d = kInf;
    for (const Vec2& p : samples)
        d = std::min(d, signedDistance(b, p));
    return d;
}

/// A disk, or a polygon whose corners all turn the same way.
bool convex(const ObstacleShape& shape)
{
    const auto* poly = std::get_if<PolygonZone>(&shape);
    if (!poly)
        return true;
    const auto& v = poly->vertices;
    int left = 0, right = 0;
    for (std::size_t k = 0; k < v.size(); ++k) {
        const double turn = cross2(v[(k + 1) % v.size()] - v[k], v[(k + 2) % v.size()] - v[(k + 1) % v.size()]);
        left += turn > 0.0;
        right += turn < 0.0;
    }
    return left == 0 || right == 0;
}

/// The random scenarios. Zones across or near AB: centres along it (a fraction 0.15–0.85 of the
/// way, up to 0.3|AB| aside), sizes 0.06–0.25|AB|, disks, and star-shaped polygons: 3–7 vertices
/// at random radii (not convex where they differ enough), or stars of 3–5 points. Two zones
/// either overlap by at least 0.03|AB| (both convex) or keep 0.06|AB| apart, and A and B keep
/// 0.08|AB| from every zone: no passage narrower than a few of the grid's cells (|AB|/100 or
/// so), which it could not see. Every twelfth scenario walls B (or A)
/// in by a ring of five overlapping disks. Winds: jets with U up to 1.2 V, vortices whose largest
/// speed is up to 1.2 V, linear shears with |u| = V at |y| = h, h from 1.5 to 6 km.
std::vector<Case> randomCases(int count, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const auto sign = [&] { return uniform(0, 1) < 0.5 ? -1.0 : 1.0; };
    std::vector<Case> out;
    for (int i = 0; i < count; ++i) {
        Case c;
        Scenario& s = c.scenario;
        s.airspeed = uniform(5.0, 15.0);
        const double V = s.airspeed;
        char label[256];
        if (i % 3 == 0) {
            const double U = uniform(0.1, 1.2) * V * sign(), L = uniform(0.5, 3.0);
            s.field = makeField("jet", {{"U", U}, {"L", L}}, V);
            std::snprintf(label, sizeof label, "jet U=%.4g L=%.4g", U, L);
        } else if (i % 3 == 1) {
            // |w| = |k| r exp(−r²/r0²) is largest at r = r0/√2: |k| r0 / √(2e).
            const double r0 = uniform(0.5, 2.0), k = sign() * uniform(0.2, 1.2) * V * std::sqrt(2.0 * std::exp(1.0)) / r0;
            const double cx = uniform(-1.5, 1.5), cy = uniform(-1.5, 1.5);
            s.field = makeField("vortex", {{"k", k}, {"r0", r0}, {"cx", cx}, {"cy", cy}}, V);
            std::snprintf(label, sizeof label, "vortex k=%.4g r0=%.4g c=(%.3g,%.3g)", k, r0, cx, cy);
        } else {
            const double h = sign() * uniform(1.5, 6.0);
            s.field = makeField("linear-shear", {{"h", h}}, V);
            std::snprintf(label, sizeof label, "linear-shear h=%.4g", h);
        }
        s.target = uniform(0, 1) < 0.5 ? Vec2(uniform(-1.0, 1.0), uniform(-1.0, 1.0)) : Vec2(0.0, 0.0);
        const double r = uniform(1.0, 4.0), phi = uniform(0.0, kTwoPi);
        s.start = s.target + r * Vec2(std::cos(phi), std::sin(phi));
        const Vec2 A = s.start, B = s.target, along = B - A, aside(-along.y(), along.x());
        const double d = along.norm();
        if (i % 12 == 11) {
            // A ring round B (or A): centres 0.25|AB| out, radii 0.75 of that; neighbours overlap by 0.08|AB|.
            const Vec2 centre = i % 24 == 11 ? B : A;
            const double rho = 0.25 * d, turn = uniform(0.0, kTwoPi);
            for (int k = 0; k < 5; ++k)
                s.obstacles.shapes.push_back(CircleZone{centre + rho * Vec2(std::cos(turn + k * kTwoPi / 5), std::sin(turn + k * kTwoPi / 5)), 0.75 * rho});
        } else {
            const int zones = 1 + static_cast<int>(uniform(0.0, 5.0));
            for (int z = 0, tries = 0; z < zones && tries < 200; ++tries) {
                const Vec2 centre = A + uniform(0.15, 0.85) * along + uniform(-0.3, 0.3) * aside;
                const double size = uniform(0.06, 0.25) * d;
                ObstacleShape shape;
                if (uniform(0, 1) < 0.5) {
                    shape = CircleZone{centre, size};
                } else {
                    // Random radii, or a star whose points alternate with notches (not convex).
                    const bool star = uniform(0, 1) < 0.5;
                    const int n = star ? 2 * (3 + static_cast<int>(uniform(0.0, 3.0))) : 3 + static_cast<int>(uniform(0.0, 5.0));
                    std::vector<Vec2> v;
                    const double turn = uniform(0.0, kTwoPi);
                    for (int m = 0; m < n; ++m) {
                        const double t = turn + (m + uniform(0.2, 0.8)) * kTwoPi / n;
                        const double radius = star ? (m % 2 ? uniform(0.35, 0.6) : 1.0) : uniform(0.45, 1.0);
                        v.push_back(centre + size * radius * Vec2(std::cos(t), std::sin(t)));
                    }
                    if (uniform(0, 1) < 0.5)
                        std::reverse(v.begin(), v.end());
                    shape = PolygonZone{v};
                }
                const Obstacles alone{{shape}};
                bool fits = leastDistance(alone, A) >= 0.08 * d && leastDistance(alone, B) >= 0.08 * d;
                for (const ObstacleShape& other : s.obstacles.shapes) {
                    const double gap = std::min(boundaryDistance(shape, other), boundaryDistance(other, shape));
                    // Overlaps only of convex zones: two convex zones overlapping leave wedges
                    // between them, never a passage; a notch half closed by another zone could be one.
                    const bool overlapAllowed = convex(shape) && convex(other);
                    fits = fits && ((overlapAllowed && gap <= -0.03 * d) || gap >= 0.06 * d);
                }
                if (fits) {
                    s.obstacles.shapes.push_back(shape);
                    ++z;
                }
            }
        }
        std::string zonesText;
        for (const ObstacleShape& shape : s.obstacles.shapes) {
            zonesText += ' ';
            zonesText += formatObstacle(shape);
        }
        char where[200];
        std::snprintf(where, sizeof where, ", V=%.4g, A=(%.4f,%.4f), B=(%.4f,%.4f), zones:", V, A.x(), A.y(), B.x(), B.y());
        c.label = std::string(label) + where + zonesText;
        out.push_back(std::move(c));
    }
    return out;
}

/// The polyline (its points and the segments between them) enters a zone deeper than tol.
bool polylineEnters(const Obstacles& zones, const std::vector<Vec2>& points, double tol)
{
    for (std::size_t k = 0; k < points.size(); ++k) {
        if (leastDistance(zones, points[k]) < -tol)
            return true;
        if (k > 0 && segmentBlocked(zones, points[k - 1], points[k], tol))
            return true;
    }
    return false;
}

} // namespace

TEST_CASE("Obstacles: random scenarios against the grid value function", "[cross-check][obstacles]")
{
    // Seeds fixed: the same scenarios every run; the sanitizer build runs the first
    // ZERMELO_CROSS_CHECK_CASES of them (its .ci/run sets 40).
    const char* limit = std::getenv("ZERMELO_CROSS_CHECK_CASES");
    const int count = limit ? std::clamp(std::atoi(limit), 1, 120) : 120;
    const std::vector<Case> cases = randomCases(count, 20261224);
    int solved = 0, byFront = 0, byGrid = 0, certified = 0, roundZones = 0, roundCertified = 0, noPath = 0, enclosed = 0, zonesTotal = 0, nonConvex = 0, overlaps = 0;
    int aboveGrid = 0;
    double mostAbove = 0.0, mostBelow = 0.0;
    std::vector<std::string> disagreements;
    for (const Case& c : cases) {
        const Scenario& s = c.scenario;
        zonesTotal += static_cast<int>(s.obstacles.size());
        for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
            nonConvex += !convex(s.obstacles.shapes[i]);
            for (std::size_t j = i + 1; j < s.obstacles.size(); ++j)
                overlaps += boundaryDistance(s.obstacles.shapes[i], s.obstacles.shapes[j]) < 0.0;
        }
        const double scale = layoutScale(s.obstacles, s.start, s.target);
        const Solution sol = solve(s);
        GridRouteOptions go;
        if (sol)
            for (const PathSample& p : sol.best()->path)
                go.include.push_back(p.position());
        const GridRoute grid = gridRoute(s, go);
        const bool walledIn = !std::isfinite(shortestCalmPath(s.obstacles, s.start, s.target, 1e-9 * scale).length);
        enclosed += walledIn;
        std::vector<std::string> why;
        if (sol) {
            ++solved;
            byFront += sol.check.method == CheckMethod::Front && sol.check.certified;
            byGrid += sol.check.method == CheckMethod::Grid;
            certified += sol.check.certified;
            roundZones += sol.check.aroundZones;
            roundCertified += sol.check.aroundZones && sol.check.certified;
            // A certified answer's proven lower bound is no higher than the grid's flyable route.
            if (sol.check.certified && grid.found)
                CHECK(sol.check.lowerBound <= grid.time * (1.0 + 1e-9));
            std::vector<Vec2> path;
            for (const PathSample& p : sol.best()->path)
                path.push_back(p.position());
            // The samples only: a chord of an arc cuts into its disk by its sagitta.
            for (const Vec2& p : path)
                if (leastDistance(s.obstacles, p) < -1e-7 * scale) {
                    why.push_back("the solver's path enters a zone");
                    break;
                }
            if (walledIn)
                why.push_back("the solver flies to a point walled in by zones");
            // Its time is that of its own path, integrated here from its samples.
            const OwnTime own = ownTime(path, s.airspeed, [&](const Vec2& p) { return s.field->velocity(p, kStationaryTime); }, sol.travelTime);
            if (!own.flyable)
                why.push_back("the wind leaves no way along an interval of the solver's path");
            else if (std::abs(own.at.back() - sol.travelTime) > own.allowed.back())
                why.push_back("the solver's path takes " + std::to_string(own.at.back()) + " h flown from its samples");
        } else {
            ++noPath;
        }
        if (grid.found && polylineEnters(s.obstacles, grid.path, 1e-6 * scale))
            why.push_back("the grid's path enters a zone");
        if (sol && grid.found) {
            // The grid's time is that of a flyable path: an upper bound of the optimum.
            const double excess = (sol.travelTime - grid.time) / grid.time;
            aboveGrid += excess > 1e-9;
            mostAbove = std::max(mostAbove, excess);
            mostBelow = std::max(mostBelow, -excess);
            // Faster than the solver at all (beyond its quadrature's error), the grid would have
            // found a path the solver missed.
            if (excess > 1e-6)
                why.push_back("the grid is faster than the solver");
            if (grid.time - sol.travelTime > grid.resolution)
                why.push_back("the solver is faster than the grid's resolution allows");
        } else if (sol && !grid.found) {
            why.push_back("the solver finds a path the grid cannot");
        } else if (!sol && grid.found) {
            why.push_back("the grid finds a path the solver does not");
        } else if (walledIn && sol.diagnostic.code != DiagnosticCode::TargetEnclosed && sol.diagnostic.code != DiagnosticCode::StartEnclosed) {
            why.push_back("walled in, but not said so: " + sol.message);
        }
        if (!why.empty()) {
            std::string text = c.label + ": solver " + statusName(sol.status) + " T = " + std::to_string(sol.travelTime) + ", grid " +
                               (grid.found ? std::to_string(grid.time) + " ± " + std::to_string(grid.resolution) : std::string("no way"));
            for (const std::string& w : why)
                text += "; " + w;
            disagreements.push_back(text);
        }
    }
    for (std::size_t k = 0; k < std::min<std::size_t>(disagreements.size(), 12); ++k)
        UNSCOPED_INFO(disagreements[k]);
    WARN("obstacles cross-check: " << cases.size() << " scenarios (" << zonesTotal << " zones, " << nonConvex << " polygons not convex, "
                                   << overlaps << " overlapping pairs, " << enclosed << " walled in), " << solved
                                   << " solved, " << certified << " certified (" << byFront << " by the front; " << roundCertified << " of the "
                                   << roundZones << " round zones), " << byGrid << " checked by the grid, " << noPath
                                   << " without a path, " << disagreements.size() << " disagreements; the solver above the grid in "
                                   << aboveGrid << " (at most " << 100.0 * mostAbove << " %), below it by at most " << 100.0 * mostBelow << " %");
    REQUIRE(disagreements.empty());
    // The certificate round the zones holds for nearly every answer that goes round one (in a
    // stationary wind, as here): a certificate that failed wholesale would show here.
    CHECK(roundCertified * 10 >= roundZones * 9);
}
