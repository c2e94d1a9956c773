/// Solvers of Zermelo's problem: the closed form for the linear shear, shooting for any field,
/// and the dispatcher that picks the right one. None needs an initial guess.
#pragma once

#include "zermelo/base/scenario.hpp"
#include "zermelo/base/solution.hpp"
#include "zermelo/numerics/tolerances.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>

namespace zermelo {

enum class MethodChoice { Automatic, ClosedForm, Shooting };

/// The range of SolverOptions::headingSamples.
inline constexpr int kMinHeadingSamples = 8;
inline constexpr int kMaxHeadingSamples = 100000;

/// The work one front search may do (the shooting solver runs up to four): these bound it, so
/// that the same input gives the same answer on every machine, under a sanitizer too.
struct SearchBudget {
    int rays = 6000;                        ///< rays traced, the first ones included
    int newtonSolves = 400;
    std::int64_t steps = 2'000'000;         ///< integration steps of all rays and Newton solves
    /// Once the earliest arrival is found with nothing missed before it, the slower extremals (the
    /// families, the loops round a vortex) get at most this many steps more.
    std::int64_t stepsAfterOptimum = 300'000;
};

/// Tolerances and bounds shared by the solvers. Defaults give T to ~1e-9 relative.
struct SolverOptions {
    MethodChoice method = MethodChoice::Automatic;
    /// Longest flight considered (h). 0 picks one automatically from |B − A|, V and the wind.
    double maxTime = 0.0;
    /// Initial headings of the shooting solver's front over [0, 2π) (more are inserted where the
    /// front bends); in [kMinHeadingSamples, kMaxHeadingSamples].
    int headingSamples = 64;
    /// Integration tolerances of the refining stage and of the returned paths (the scan uses
    /// looser ones; absTol is relative to |B − A|), and the step limit of each single integration.
    /// Extremals of the presets take at most a few hundred steps; a path that needs more is caught
    /// near a singularity of the wind (e.g. u = 1/x) and counts as failed, which bounds the whole
    /// search at a few seconds in such a wind.
    Tolerances tolerances{1e-12, 1e-13, 20000};
    /// Samples of each returned path; 0 returns no paths (faster, for tables).
    int pathSamples = 400;
    /// Threads the shooting search runs on, the caller's included; 0 picks the hardware's thread
    /// count. The result is the same for every count.
    int threads = 0;
    /// The work of each front search of a shooting solve.
    SearchBudget budget;
    /// Wall-clock bound of one shooting solve (s), only the last guard: the front searches are
    /// bounded by their work (rays, Newton solves, integration steps) and the grid check by its
    /// size, so that the same input gives the same answer on every machine, under a sanitizer
    /// too. Where the limit cuts them short all the same, the solution says so
    /// (GlobalCheck::timedOut) and returns the best extremals found by then.
    double timeLimit = 120.0;
    /// When set and true, the solver gives up and returns SolveStatus::Cancelled.
    const std::atomic<bool>* cancel = nullptr;
};

/// The automatic flight-time bound used when options.maxTime is 0.
double automaticMaxTime(const Scenario& scenario);

/// Closed form for the linear shear u = −(V/h)·y with B on the line y = 0
/// (core/MATH.md § Extremals through A and B): every extremal through A and B on both heading
/// branches, found by bracketing the one-dimensional equation left after eliminating the
/// headings, refined to full double precision.
/// Returns InvalidInput when the field is not a LinearShearField or B is off the line y = 0.
Solution solveLinearShear(const Scenario& scenario, const SolverOptions& options = {});

/// Shooting for any field: the front of the fan of extremals from A is traced with its Jacobi
/// fields, its cells are refined until every arrival at B within the horizon is either excluded or
/// found by Newton's method in (β_A, T) (core/src/search/front_search.hpp); the fan into B is searched too
/// where the wind at A exceeds 2V or the first search could not certify itself, and the grid
/// value function (gridRoute) is the check when neither could. Every extremal found is returned,
/// fastest first, with the certificate in Solution::check. Bounded by options.maxTime,
/// options.tolerances.maxSteps, the front's work budget and, as the last guard, options.timeLimit.
Solution solveShooting(const Scenario& scenario, const SolverOptions& options = {});

/// Closed form for calm and uniform wind: constant heading, straight ground track, both roots of
/// |B − A − w·T| = V·T when the wind is faster than V; Unreachable when there is none.
Solution solveUniformWind(const Scenario& scenario, const SolverOptions& options = {});

/// Closed form for a wind uniform in space that changes with time (the tidal preset): constant
/// heading, straight ground track relative to the air's drift, the least root of
/// |B − A − (W(t0 + T) − W(t0))| = V·T (uniformInSpaceTime) over options.maxTime, or over ten times
/// automaticMaxTime when that is 0, scanned in steps of at most a 32nd of the period and an eighth
/// of |B − A|/(V + max|w|) (at most 10⁶ steps). Certified: it is a proof
/// (core/MATH.md § A wind uniform in space). InvalidInput for any other field.
Solution solveUniformInSpace(const Scenario& scenario, const SolverOptions& options = {});

/// Picks the method: closed form for the linear shear with B on y = 0, for calm and uniform
/// wind (straight line, constant heading; Unreachable when the wind leaves no way to B) and for
/// the tidal stream; shooting otherwise. Validates the scenario first (InvalidInput with a
/// message).
Solution solve(const Scenario& scenario, const SolverOptions& options = {});

/// Uniform wind w0 (calm when w0 = 0): T is the positive root of |B − A − w0·T| = V·T; the
/// smallest such root, or NaN when none exists (the start is in the unreachable cone).
double uniformWindTime(const Vec2& start, const Vec2& target, double airspeed, const Vec2& wind);

} // namespace zermelo
