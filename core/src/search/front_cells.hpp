// The cells of the front of extremals and the test that clears them (not part of the public API).
#pragma once

#include "zermelo/base/types.hpp"
#include "zermelo/search/solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace zermelo::detail {

/// Tuned numbers of the front search, each with the reason for its value. Changing one changes
/// what the certificate of the search means (or how much work it does): tests/core/search/front_*.test.cpp
/// and the random cross-check against the grid solver check them together.
struct FrontTuning {
    /// Time samples of every ray over the horizon, at least; more when the start's neighbourhood
    /// would otherwise be crossed in less than eight steps (so that the target is never inside the
    /// first cells, whose corners all lie at the start). Fewer samples make the time part of the
    /// cell bound larger (it grows as Δt²) and more cells candidates for Newton.
    int minTimeSteps = 128;
    /// And at most this many: a ray holds 56 bytes a sample, so that the ray budget (budget.rays) bounds
    /// the memory (1.4 GB at the very most). Where that leaves fewer than eight steps across the
    /// start's neighbourhood, the first cells are only larger candidates.
    int maxTimeSteps = 4096;
    /// Relative tolerance of the rays' integration. The cells' error bound adds 10× this times the
    /// size of the front, so looser only means more candidate cells, never a missed one.
    double rayRelTol = 1e-5;
    /// The cells' error bound assumes the second derivatives of x(β, t) inside a cell are at most
    /// this many times the largest of their cubic-Hermite estimates at its edges (from the exact
    /// values and first derivatives there). Refinement makes the assumption hold: under halving
    /// the estimates converge like the second derivatives themselves.
    double safety = 2.0;
    /// A candidate cell is resolved in β (Newton may start from it) when its β-curvature bound is
    /// at most this fraction of its chord across β; otherwise the heading interval is halved.
    double straightness = 0.25;
    /// Heading intervals are not halved below this width (rad).
    double minWidth = 1e-12;
    /// The search's work: rays, Newton solves and integration steps (the deadline of a request
    /// is only the last guard).
    SearchBudget budget;
    /// In a wind that changes with time, the slower extremals get at most this many steps once the
    /// optimum is resolved (budget.stepsAfterOptimum where that is smaller). Such a fan can fold
    /// more and more with the time flown (the double gyre's, like its material lines), and the
    /// stationary budget was then spent whole, at sixty times the work of the certificate, on
    /// flights two to four times slower than the optimum. The optimum's certificate does not
    /// depend on it (core/MATH.md § Winds that change with time).
    std::int64_t stepsAfterOptimumInTime = 5'000;
    /// Newton iterations of one solve, and its targets: stop below tightMiss·d0, accept a root
    /// below acceptMiss·d0 (d0 = |B − A|).
    int newtonIterations = 12;
    double tightMiss = 1e-11;
    double acceptMiss = 1e-7;
    /// A root explains the cells it lies in, grown by this many cells on every side.
    double explainMargin = 0.5;
    /// The wind bound W of the pruning radius (V + W)(T − t) is this many times the largest wind
    /// sampled where the airship could go.
    double windSafety = 1.25;
};

/// A sample of a ray of the front at one time: the position and its derivative with respect to
/// the ray's initial heading (the Jacobi field).
struct FrontSample {
    Vec2 x, dx;
};

/// The cubic Hermite interpolant p(s), s ∈ [0, 1], of values f0, f1 with derivatives d0, d1 (in
/// units of the step) has p'' linear in s, so its largest |p''| is at an end:
///   p''(0) = 6(f1 − f0) − 4 d0 − 2 d1,   p''(1) = −6(f1 − f0) + 2 d0 + 4 d1.
/// This is the estimate of the second derivative along one step (in units of the step squared)
/// that the cell bound uses; it sees a bend between the samples that the values alone would miss.
inline double hermiteCurvature(const Vec2& f0, const Vec2& d0, const Vec2& f1, const Vec2& d1)
{
    const Vec2 df = f1 - f0;
    return std::max((6.0 * df - 4.0 * d0 - 2.0 * d1).norm(), (-6.0 * df + 2.0 * d0 + 4.0 * d1).norm());
}

/// Second difference |x0 − 2 x1 + x2|: the second derivative along three equally spaced samples
/// (in units of the step squared).
inline double secondDifference(const Vec2& x0, const Vec2& x1, const Vec2& x2) { return (x0 - 2.0 * x1 + x2).norm(); }

/// The determinant of the 2 × 2 matrix with columns c0, c1 (their cross product).
inline double cross(const Vec2& c0, const Vec2& c1) { return c0.x() * c1.y() - c0.y() * c1.x(); }

/// (u, v) with u·c0 + v·c1 = rhs, by Cramer's rule; det is cross(c0, c1) and must not be 0.
inline Vec2 solve2(const Vec2& c0, const Vec2& c1, const Vec2& rhs, double det)
{
    return {cross(rhs, c1) / det, cross(c0, rhs) / det};
}

/// Distance from p to the segment [a, b].
inline double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b)
{
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + u * ab)).norm();
}

/// Distance from p to the convex hull of four points: 0 inside. The hull is the union of the four
/// triangles of three of the points, and its boundary lies on the six segments between them.
inline double hullDistance(const Vec2& p, const std::array<Vec2, 4>& q)
{
    const auto inTriangle = [&](const Vec2& a, const Vec2& b, const Vec2& c) {
        // A triangle without area holds nothing its edges do not: those the segments measure.
        const double area = cross(b - a, c - a);
        if (!(std::abs(area) > 1e-14 * ((b - a).squaredNorm() + (c - a).squaredNorm())))
            return false;
        const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
        const bool neg = d1 < 0.0 || d2 < 0.0 || d3 < 0.0, pos = d1 > 0.0 || d2 > 0.0 || d3 > 0.0;
        return !(neg && pos);
    };
    if (inTriangle(q[0], q[1], q[2]) || inTriangle(q[0], q[1], q[3]) || inTriangle(q[0], q[2], q[3])
        || inTriangle(q[1], q[2], q[3]))
        return 0.0;
    double d = segmentDistance(p, q[0], q[1]);
    for (const auto& [i, j] : {std::pair{0, 2}, std::pair{0, 3}, std::pair{1, 2}, std::pair{1, 3}, std::pair{2, 3}})
        d = std::min(d, segmentDistance(p, q[i], q[j]));
    return d;
}

/// One cell of the front: rays a and b (headings βa < βb, Δβ = βb − βa) at the times t_k and
/// t_{k+1}, with what the bound needs around it.
struct CellCorners {
    FrontSample a0, a1, b0, b1;   ///< ray a at t_k and t_{k+1}, ray b likewise
    double dBeta = 0.0;           ///< βb − βa (rad)
    double timeCurvature = 0.0;   ///< the largest second difference in time at the cell's four corners (km)
    double integrationError = 0.0;///< bound of the rays' own integration error there (km)
};

/// What the cell test says.
enum class CellVerdict {
    Excluded,  ///< the target is farther from the cell's image than its error bound: no arrival in it
    Candidate, ///< the target may lie in the image, and the cell is straight enough in β for Newton
    Bent       ///< the target may lie in the image, and the cell bends too much in β: halve Δβ
};

/// The bound of the cell test. The image of the cell under x(β, t) lies within
/// error = (safety / 8)(Mβ + Mt) + integrationError of the convex hull of its four corners: the
/// bilinear interpolant of the corners stays inside their hull, and the interpolant's error is at
/// most (1/8)(Δβ² sup|x_ββ| + Δt² sup|x_tt|) (linear interpolation in each direction), with the
/// suprema estimated as `safety` times the largest cubic-Hermite second derivative along the two
/// β-edges (Mβ, from the values and the Jacobi fields) and the largest second difference in time
/// at the corners (Mt).
struct CellBound {
    double distance = 0.0;  ///< from the target to the corners' hull (km)
    double error = 0.0;     ///< the bound above (km)
    double betaError = 0.0; ///< its β part, (safety / 8)·Mβ (km)
    double chord = 0.0;     ///< the shorter β-edge chord, |b0 − a0| or |b1 − a1| (km); 0 when excluded by the disc
};

/// The cubic-Hermite second difference across β at one time: between ray a's and ray b's samples.
inline double edgeCurvature(const FrontSample& a, const FrontSample& b, double dBeta)
{
    return hermiteCurvature(a.x, a.dx * dBeta, b.x, b.dx * dBeta);
}

/// The bound of a cell whose β-edges have the Hermite second differences mBeta0 (at t_k) and
/// mBeta1 (at t_{k+1}). The distance is exact when it is at most the error; beyond, it may be
/// the cheaper lower bound |target − c| − r of the disc (centre c, radius r) around the corners.
inline CellBound boundCell(const CellCorners& c, double mBeta0, double mBeta1, const Vec2& target, const FrontTuning& tuning)
{
    CellBound out;
    out.betaError = tuning.safety / 8.0 * std::max(mBeta0, mBeta1);
    out.error = out.betaError + tuning.safety / 8.0 * c.timeCurvature + c.integrationError;
    const Vec2 centre = 0.25 * (c.a0.x + c.a1.x + c.b0.x + c.b1.x);
    const double radius = std::sqrt(std::max({(c.a0.x - centre).squaredNorm(), (c.a1.x - centre).squaredNorm(),
                                              (c.b0.x - centre).squaredNorm(), (c.b1.x - centre).squaredNorm()}));
    const double reach = radius + out.error;
    const double far2 = (target - centre).squaredNorm();
    if (far2 > reach * reach) {
        out.distance = std::sqrt(far2) - radius; // beyond the disc: excluded without the hull
        return out;
    }
    out.distance = hullDistance(target, {c.a0.x, c.a1.x, c.b0.x, c.b1.x});
    out.chord = std::min((c.b0.x - c.a0.x).norm(), (c.b1.x - c.a1.x).norm());
    return out;
}

inline CellBound boundCell(const CellCorners& c, const Vec2& target, const FrontTuning& tuning)
{
    return boundCell(c, edgeCurvature(c.a0, c.b0, c.dBeta), edgeCurvature(c.a1, c.b1, c.dBeta), target, tuning);
}

/// The verdict on a cell from its bound: excluded when the target keeps farther than the error;
/// otherwise a candidate when the β part of the error is within `straightness` of the chord (or
/// below `floor`, e.g. where the whole cell is smaller than the acceptance distance), else bent.
inline CellVerdict judgeCell(const CellBound& b, const FrontTuning& tuning, double floor)
{
    if (b.distance > b.error)
        return CellVerdict::Excluded;
    if (b.betaError <= std::max(tuning.straightness * b.chord, floor))
        return CellVerdict::Candidate;
    return CellVerdict::Bent;
}

} // namespace zermelo::detail
