/// Result types of the solvers: sampled paths, extremals and the solution with its status.
#pragma once

#include "zermelo/diagnostic.hpp"
#include "zermelo/types.hpp"

#include <string>
#include <vector>

namespace zermelo {

/// One sample of a path: time t (h, from 0 at the path's start), position (km), heading β (rad).
struct PathSample {
    double t = 0.0, x = 0.0, y = 0.0, beta = 0.0;
    Vec2 position() const { return {x, y}; }
};

/// An extremal of Zermelo's problem through A and B.
/// Invariant: path.front() is A at t = 0, path.back() is (to the solver's tolerance) B at t = time.
struct Extremal {
    double time = kNaN;           ///< flight time A → B (h)
    double headingStart = kNaN;   ///< β_A in [0, 2π)
    double headingEnd = kNaN;     ///< β_B in [0, 2π)
    double miss = 0.0;            ///< residual (km): how far the computed path's far end lies from the
                                  ///< point it must reach (B when shot from A, A when shot back from B)
    std::vector<PathSample> path; ///< densely sampled, increasing t
};

enum class SolveStatus { Converged, Unreachable, NotFound, IntegrationFailed, InvalidInput, Cancelled };
enum class SolveMethod { ClosedForm, Shooting };

/// The command-line / JSON spelling: "ok", "unreachable", "not-found", "integration-failed",
/// "invalid-input", "cancelled".
const char* statusName(SolveStatus status);
/// "closed-form" or "shooting".
const char* methodName(SolveMethod method);

/// The answer of a solver. On success travelTime, headingAtStart and headingAtTarget are those of
/// candidates.front(), the fastest extremal; otherwise they are NaN and diagnostic says why.
struct Solution {
    SolveStatus status = SolveStatus::NotFound;
    SolveMethod method = SolveMethod::Shooting;
    Diagnostic diagnostic; ///< why there is no path, as data (None on success)
    std::string message;   ///< describe(diagnostic), for the command line and JSON; empty on success
    double travelTime = kNaN, headingAtStart = kNaN, headingAtTarget = kNaN;
    std::vector<Extremal> candidates; ///< every extremal through A and B found, fastest first
    explicit operator bool() const { return status == SolveStatus::Converged; }
    const Extremal* best() const { return candidates.empty() ? nullptr : &candidates.front(); }
};

} // namespace zermelo
