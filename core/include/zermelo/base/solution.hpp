/// Result types of the solvers: sampled paths, extremals and the solution with its status.
#pragma once

#include "zermelo/base/diagnostic.hpp"
#include "zermelo/base/types.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace zermelo {

/// One sample of a path: time t (h, from 0 at the path's start), position (km), heading β (rad).
struct PathSample {
    double t = 0.0, x = 0.0, y = 0.0, beta = 0.0;
    Vec2 position() const { return {x, y}; }
};

/// What an extremal through A and B is, by its conjugate points and the global check
/// (core/include/zermelo/theory/conjugate.hpp).
enum class ExtremalClass {
    Unclassified,      ///< not classified (yet), or its Jacobi field could not be integrated
    GloballyOptimal,   ///< the fastest, certified by the solution's global check, and locally optimal
    LocallyOptimal,    ///< no conjugate point before B and the minimum principle holds: no nearby path is faster
    NotLocallyOptimal  ///< a conjugate point before B (conjugateTime), or V + w·e_β < 0 (it maximises the Hamiltonian)
};

/// One piece of a path round no-fly zones (core/MATH.md § No-fly zones): a free extremal, an arc
/// flown along a zone's boundary (the heading keeping the ground track on it), or the turn at a
/// polygon's corner (zero duration).
struct PathLeg {
    enum class Kind { Free, Boundary, Corner };
    Kind kind = Kind::Free;
    int zone = -1;            ///< Boundary, Corner: the zone's index in Scenario::obstacles
    double t0 = 0.0, t1 = 0.0; ///< its times (h from A)
    bool operator==(const PathLeg&) const = default;
};

/// An extremal of Zermelo's problem through A and B.
/// Invariant: path.front() is A at t = 0, path.back() is (to the solver's tolerance) B at t = time.
/// Times are from the departure; the clock time of a sample is the scenario's depart + t.
struct Extremal {
    double time = kNaN;           ///< flight time A → B (h)
    double headingStart = kNaN;   ///< β_A in [0, 2π)
    double headingEnd = kNaN;     ///< β_B in [0, 2π)
    double miss = 0.0;            ///< residual (km): how far the computed path's far end lies from the
                                  ///< point it must reach (B when shot from A, A when shot back from B)
    std::vector<PathSample> path; ///< densely sampled, increasing t
    /// The first conjugate time (h from A) in (0, time): where the fan of extremals from A focuses
    /// on this one before it reaches B; NaN when there is none.
    double conjugateTime = kNaN;
    ExtremalClass kind = ExtremalClass::Unclassified;
    /// With no-fly zones: the pieces of the path, in order (empty when it is one free extremal).
    std::vector<PathLeg> legs;
};

enum class SolveStatus { Converged, Unreachable, NotFound, IntegrationFailed, InvalidInput, Cancelled };
enum class SolveMethod { ClosedForm, Shooting };

/// The command-line / JSON spelling: "ok", "unreachable", "not-found", "integration-failed",
/// "invalid-input", "cancelled".
const char* statusName(SolveStatus status);
/// "closed-form" or "shooting".
const char* methodName(SolveMethod method);

/// "globally-optimal", "locally-optimal", "not-locally-optimal" or "unclassified".
const char* extremalClassName(ExtremalClass kind);

/// How the fastest extremal was shown to be the global optimum.
enum class CheckMethod {
    None,       ///< no check (invalid input, cancelled)
    ClosedForm, ///< every extremal is known in closed form (calm, uniform wind, the linear shear with B on y = 0)
    Front,      ///< the front of extremals from A (or into B) was resolved up to the optimum's time
    Grid        ///< compared with the grid solution of the value function (gridTimeToGo)
};

/// The "front", "grid", "closed-form" of the command line's JSON ("none" for None).
const char* checkMethodName(CheckMethod method);

/// What the solver knows about the global optimality of its answer. The certificate of the front
/// search: every cell of the fan x(β, t) with t below certifiedUpTo was either shown to keep a
/// distance from B larger than its interpolation error or holds one of the extremals found (see
/// core/src/search/front_search.hpp), so no extremal arrives earlier than travelTime when certifiedUpTo ≥
/// travelTime. The grid check: gridTime is the time of a path made of short straight segments, an
/// upper bound of the optimum to within the quadrature's accuracy, and within gridResolution of it.
struct GlobalCheck {
    CheckMethod method = CheckMethod::None;
    /// The returned optimum is proved to be the global one: by the closed form, or by the front
    /// complete up to the optimum's time. A grid check alone never certifies (it is an
    /// independent check of a discretisation, not a proof).
    bool certified = false;
    /// The proven lower bound of the optimal time (h): the time itself when certified, else the
    /// front's certifiedUpTo (no path arrives before it); NaN when nothing is proved.
    double lowerBound = kNaN;
    double certifiedUpTo = kNaN;     ///< front: no arrival before this time was missed (h)
    double frontResolution = kNaN;   ///< front: its largest interpolation-error bound in the cells where it meets B (km)
    int rays = 0;                    ///< front: extremals traced from the start (or the target)
    std::int64_t steps = 0;          ///< front: integration steps of its rays and Newton solves, the work its budget counts
    double gridTime = kNaN;          ///< grid: its time A → B (h); NaN when it did not run or found no way
    double gridResolution = kNaN;    ///< grid: its stated accuracy (h), gridTime − T* ≤ gridResolution
    bool gridRan = false;            ///< the grid solver ran (gridTime NaN then means: no way found)
    /// The grid ran to its end, its route is no faster than the optimum and within its resolution
    /// of it: the independent check agrees (which proves nothing by itself).
    bool gridAgrees = false;
    bool searchCut = false;          ///< a bound (the work budget or the time limit) ended the search before it was complete
    bool timedOut = false;           ///< the wall-clock limit, the last guard, did (the answer then depends on the machine)
    /// (travelTime − gridTime) / gridTime: at most 0 (to quadrature accuracy) since the grid path is
    /// an upper bound, and above −gridResolution / gridTime; NaN without both times.
    double gridGap = kNaN;
    /// A wind from data (GriddedWindField): the point (km) where the fastest route of the wind
    /// continued beyond the data leaves them, and its clock time (h); NaN when no such route is
    /// faster than the answer. The answer is then the fastest route that stays within the data,
    /// not certified, and lowerBound is the continued wind's proven bound
    /// (core/MATH.md § Winds from data).
    Vec2 leavesDataAt = Vec2(kNaN, kNaN);
    double leavesDataTime = kNaN;
    /// The wind changes with time: the extremals were shot from A at the departure time. The
    /// front certifies as in a stationary wind (method Front) when it is resolved up to the
    /// optimum's time; otherwise the grid in time checks the answer (method Grid) and note() says
    /// why it is not certified.
    bool timeVarying = false;
    /// The scenario has no-fly zones and the fastest path found touches one: it was found by the
    /// search round the zones (core/MATH.md § No-fly zones). Certified (method Front) where the
    /// certificate round the zones holds, lowerBound then the best time less the search's summed
    /// lateness; otherwise checked by the grid, which respects them, and lowerBound the proven
    /// optimum of the wind without zones.
    bool aroundZones = false;
    /// NotCertifiedObstacles where aroundZones and not certified, NotCertifiedTimeVarying where
    /// timeVarying and not certified, else None: the plain reason a reader is told.
    Diagnostic note() const;
};

/// The answer of a solver. On success travelTime, headingAtStart and headingAtTarget are those of
/// candidates.front(), the fastest extremal; otherwise they are NaN and diagnostic says why.
struct Solution {
    SolveStatus status = SolveStatus::NotFound;
    SolveMethod method = SolveMethod::Shooting;
    Diagnostic diagnostic; ///< why there is no path, as data (None on success)
    std::string message;   ///< describe(diagnostic), for the command line and JSON; empty on success
    double travelTime = kNaN, headingAtStart = kNaN, headingAtTarget = kNaN;
    std::vector<Extremal> candidates; ///< every extremal through A and B found, fastest first
    GlobalCheck check;                ///< how the fastest is known to be the global optimum
    explicit operator bool() const { return status == SolveStatus::Converged; }
    const Extremal* best() const { return candidates.empty() ? nullptr : &candidates.front(); }
};

} // namespace zermelo
