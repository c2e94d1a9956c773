/// Jacobi fields along extremals (core/MATH.md § Jacobi fields) and their conjugate points
/// (core/MATH.md § Conjugate points).
#pragma once

#include "zermelo/flights/families.hpp"
#include "zermelo/base/scenario.hpp"
#include "zermelo/base/solution.hpp"
#include "zermelo/numerics/tolerances.hpp"

#include <atomic>
#include <cstddef>
#include <optional>
#include <vector>

namespace zermelo {

/// Bounds and tolerances of one Jacobi-field integration.
struct JacobiOptions {
    double duration = 1.0;         ///< h, > 0 and finite
    /// +1: forward in time from the origin (t = time since it, β0 = the heading there); −1: backward
    /// (t = time-to-go to the origin, as for the family into B, β0 = the heading on arrival).
    double direction = 1.0;
    int samples = 200;             ///< uniform in t over [0, duration], ≥ 2
    std::optional<Box> bounds;     ///< stop where the path leaves this box (the first sample outside is kept)
    /// Of the extremal (absTol in km); its variation is held 1000× looser (see steppers.hpp).
    Tolerances tolerances{1e-9, 1e-11, 100000};
    /// The clock time (h) at the origin: the wind and its derivatives are taken at
    /// clock + direction·t (core/MATH.md § Winds that change with time). Finite; irrelevant to a
    /// stationary wind.
    double clock = 0.0;
};

/// A conjugate point: where J changes sign.
struct ConjugatePoint {
    double time = kNaN;    ///< h along the integration (0 at the origin)
    Vec2 position;         ///< km
    double heading = kNaN; ///< β there, in [0, 2π)
    int order = 1;         ///< 1 for the first conjugate point of its extremal, 2 for the second, …
};

/// An extremal with its Jacobi field δx = ∂x/∂β0, the derivative of the position with respect to
/// the heading β0 at its origin, sampled uniformly in t, and its conjugate points.
///
/// J(t) = (dx/dt) × ∂x/∂β0 (dx/dt the velocity along the integration, −f for a backward one; a × b
/// = a_x b_y − a_y b_x), the orientation of core/MATH.md § Jacobi fields, in which J = V² t in
/// calm air (∂x/∂β0 × ẋ has the same zeros). In any wind J = V t (V + w·e_β0) + O(t²): it
/// starts with the sign of the minimum-principle margin V + w·e_β (positive along a time-optimal
/// extremal). J vanishes where the fan of extremals from the origin focuses: ∂x/∂β0 parallel to
/// the velocity; and since the variation stays normal to the heading (λ·δx is conserved and 0 at
/// the origin, λ ∥ e_β), δx = ρ e⊥_β and J = ±ρ (V + w·e_β), so J = 0 exactly where δx = 0: the
/// wavefront through x(t) has a cusp there. Each change of sign of J for t > 0 is a conjugate
/// point, located as a change of sign of ρ (the same points, and still meaningful on an extremal
/// whose margin is 0, where J vanishes identically) by TOMS 748 root finding on the integrator's
/// dense output (to about 1e-12 of the step); a double zero (touching 0 without changing sign) is
/// not one, and two changes of sign within one step are seen only where a sample falls between them.
struct JacobiField {
    double heading = 0.0;                         ///< β0 (rad)
    double direction = 1.0;                       ///< as in JacobiOptions
    std::vector<PathSample> path;                 ///< t, position, β (continuous from β0)
    std::vector<Vec2> variation;                  ///< ∂x/∂β0 at each sample (km/rad)
    std::vector<double> focus;                    ///< J at each sample (km²/(h·rad))
    std::vector<ConjugatePoint> conjugatePoints;  ///< every change of sign of J in (0, end], in order
    bool completed = false;                       ///< integrated over the whole duration
    bool leftBounds = false;
    bool failed = false;                          ///< step limit, step size collapse or non-finite state
    /// The first conjugate time, NaN when there is none.
    double firstConjugateTime() const { return conjugatePoints.empty() ? kNaN : conjugatePoints.front().time; }
};

/// The Jacobi field along the extremal from `origin` with heading `heading` (the variational
/// equations of dynamics.hpp, JacobiRhs, integrated with the extremal by Dormand–Prince 5(4)),
/// in a wind that changes with time with its coefficients at the clock time (options.clock): the
/// variation of β0 at a fixed time at the origin. Throws DiagnosticError (a std::invalid_argument)
/// for a non-positive duration, fewer than 2 samples, a bad box or a clock that is not finite.
JacobiField jacobiField(const WindField& field, double airspeed, const Vec2& origin, double heading,
                        const JacobiOptions& options);

/// The Jacobi field along an extremal A → B of a solution: from A with β_A over its time,
/// departing at scenario.depart.
JacobiField jacobiField(const Scenario& scenario, const Extremal& extremal, int samples = 200);

/// The margin V + w(A)·e_β of an extremal at its start. Its sign is the same all along the
/// extremal (the costate λ = −e_β / (V + w·e_β) of a linear equation cannot blow up), positive for
/// a minimum-principle extremal; where it is negative the extremal maximises the Hamiltonian and
/// no neighbouring path is slower. In a wind that changes with time the margin can change sign
/// along the way, and only its sign at arrival decides (arrivalMargin).
double startMargin(const Scenario& scenario, const Extremal& extremal);

/// The margin V + w·e_β of an extremal at its arrival at B, at the clock time depart + T with the
/// heading β_B: positive for a minimum-principle extremal in any wind, the wind that changes with
/// time included (core/MATH.md § Winds that change with time: μ keeps its sign and H(T) = 0 gives
/// μ(T) = 1/m(T)).
double arrivalMargin(const Scenario& scenario, const Extremal& extremal);

/// Options of the fans of Jacobi fields. count in [3, 100000], samples in [2, 100000],
/// count × samples ≤ 5e7; otherwise DiagnosticError.
struct JacobiFanOptions {
    int count = 360;            ///< rays, uniformly spaced headings β0 = 2π i / count
    int samples = 200;          ///< per ray, uniform in t over [0, duration]
    double duration = 1.0;      ///< h
    std::optional<Box> bounds;  ///< rays stop where they leave it
    Tolerances tolerances{1e-8, 1e-10, 100000}; ///< as in JacobiOptions
    const std::atomic<bool>* cancel = nullptr; ///< when set and true, the fan returns incomplete
    /// The family into B only: the clock time (h) of the arrival at B, as FamilyOptions::arrival
    /// (needed for a wind that changes with time, else FamilyArrival; irrelevant to a stationary
    /// one). The fan from A departs at scenario.depart.
    std::optional<double> arrival;
};

/// A fan of extremals with their Jacobi fields from one origin, in heading order.
struct JacobiFan {
    Vec2 origin;
    bool backward = false;          ///< the family into B (t = time-to-go, β0 = β_B) rather than the fan from A
    double duration = 0.0;
    /// The clock time at the origin (the departure from A, the arrival at B): the rays' samples at
    /// t are at the clock time clock ± t.
    double clock = 0.0;
    /// The wind does not change with time: the margin keeps the sign it has at the origin along
    /// every ray (in a wind that changes with time it may not, and the cut locus reads its sign
    /// at each sample from J).
    bool stationary = true;
    /// The scenario has no-fly zones, which the rays ignore (they are free extremals): caustic()
    /// and cutLocus() refuse such a fan (ObstaclesUnsupported).
    bool obstacles = false;
    std::vector<JacobiField> rays;  ///< rays[i].heading = 2π i / count
    bool complete = true;           ///< false when cancelled (rays then holds a prefix)
};

/// The fan from A (forward, over β_A) with Jacobi fields, on the calling thread's pool, departing
/// at scenario.depart. Throws DiagnosticError (a std::invalid_argument) for an invalid scenario or
/// options.
JacobiFan forwardJacobiFan(const Scenario& scenario, const JacobiFanOptions& options);

/// The family into B (backward, over β_B) with Jacobi fields, arriving at options.arrival: its
/// conjugate points are the focal points of the optimal synthesis into B. Throws as
/// forwardJacobiFan, and FamilyArrival for a wind that changes with time without an arrival.
JacobiFan backwardJacobiFan(const Scenario& scenario, const JacobiFanOptions& options);

/// The fan as a plain Family (heading and path of each ray), for wavefronts().
Family toFamily(const JacobiFan& fan);

} // namespace zermelo
