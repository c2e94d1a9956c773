/// The caustic and the cut locus of a fan of extremals, as polylines
/// (core/MATH.md § Caustic and cut locus).
#pragma once

#include "zermelo/theory/conjugate.hpp"

#include <vector>

namespace zermelo {

/// A point of the caustic: a conjugate point of one ray of the fan.
struct CausticPoint {
    Vec2 position;         ///< km
    double time = kNaN;    ///< h along the ray (time-to-go for the family into B)
    double heading = kNaN; ///< the ray's β0 (rad)
    int order = 1;         ///< which conjugate point of its ray (1 = the first)
};

/// Options of caustic().
struct CausticOptions {
    /// Conjugate points up to this order are joined: 1 for the caustic proper (the locus of first
    /// conjugate points), 2 adds the second ones, and so on. ≥ 1.
    int maxOrder = 1;
    /// Neighbouring rays' points farther apart than this (km) are not joined; ≤ 0 picks 5 % of the
    /// diagonal of the box around the fan's samples.
    double maxGap = 0.0;
};

/// The locus of conjugate points of a fan, in heading order, as polylines. Between the rays i and
/// i + 1 each conjugate point of ray i is joined to the nearest one of ray i + 1 (of an order up to
/// maxOrder) where J changes sign in the same sense (the two are then on one fold of the fan) and
/// the two lie within maxGap, each point joined at most once per side; a polyline ends where no
/// such neighbour exists. Points are not smoothed or thinned, so the caustic's cusps (where it
/// reverses along the ray direction: the wavefronts' swallowtails are born there) stay as sharp
/// turns of one polyline. Its accuracy is that of the conjugate points themselves (conjugate.hpp)
/// along each ray, and the chord between neighbouring rays (Δβ = 2π / rays) in between. A
/// polyline that closes on itself repeats its first point at the end.
struct Caustic {
    std::vector<std::vector<CausticPoint>> branches;
};

/// The caustic of the fan (the forward one from A, or the family into B). Throws
/// DiagnosticError (a std::invalid_argument) for maxOrder < 1, and ObstaclesUnsupported for the
/// fan of a scenario with no-fly zones (JacobiFan::obstacles: not computed round zones yet).
Caustic caustic(const JacobiFan& fan, const CausticOptions& options = {});

/// A point of the cut locus: reached by two distinct extremals of the fan at the same time, and
/// by none earlier.
struct CutPoint {
    Vec2 position;                    ///< km
    double time = kNaN;               ///< h: one of the fan's sample times
    double headings[2] = {kNaN, kNaN}; ///< β0 of the two extremals through it (interpolated between rays)
    double error = 0.0;               ///< km: estimated bound of the position's error (see CutLocus)
};

/// Options of cutLocus().
struct CutLocusOptions {
    /// Front segments (neighbouring rays at one time) longer than this (km) are not used, and cut
    /// points farther apart are not joined; ≤ 0 picks 5 % of the diagonal of the box around the
    /// fan's samples.
    double maxGap = 0.0;
};

/// The cut locus of a fan as polylines, each ordered in time.
///
/// How: at every sample time t_k of the fan, the wavefront (the rays' points at t_k joined in
/// heading order, as wavefronts() draws it) is intersected with itself. A crossing of two segments
/// that are not neighbours, both of rays still before their first conjugate point (J > 0: on the
/// outer, locally optimal sheets of the front, not in a swallowtail's tail), is a point that two
/// distinct extremals reach at t_k; it is kept when no cell of the fan (rays r, r + 1 between two
/// sample times) reaches it earlier, by linear interpolation of time over the cell's two
/// triangles, by more than a quarter of a time step. The cut points of successive times whose
/// crossing segments are neighbours in heading are joined into polylines.
///
/// Each crossing found on the chords is then moved onto the crossing of the two edges' cubic
/// Hermite interpolants in β (from the rays' positions and Jacobi fields at t_k), which follow the
/// true front to O(Δβ⁴) where the chords are O(Δβ²) off, by Newton's method.
///
/// Resolution: in time, the fan's sample step Δt: the branches are sampled at the t_k, and a point
/// reached by a third extremal less than Δt/4 earlier is not excluded. In space, each point's
/// `error`: how far the Hermite refinement moved it from the chords' crossing, i.e. the chords'
/// error, an upper estimate of that of the refined point (where Newton's method fails the chords'
/// crossing stays, with its distance from the two curves over the sine of the crossing angle).
/// With 360 rays it is below 1e-4 km close to the caustic's cusp where the cut locus starts and
/// grows where the fan spreads (to ~0.01 km 3 km from A in the default vortex and jet);
/// `resolution` is the largest over the points.
struct CutLocus {
    std::vector<std::vector<CutPoint>> branches;
    double resolution = 0.0; ///< km
};

/// The cut locus of the fan (of A for the forward fan, of B for the family into B). Throws
/// DiagnosticError (ObstaclesUnsupported) for the fan of a scenario with no-fly zones.
CutLocus cutLocus(const JacobiFan& fan, const CutLocusOptions& options = {});

} // namespace zermelo
