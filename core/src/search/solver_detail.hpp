// Helpers shared by the solver implementations (not part of the public API).
#pragma once

#include "zermelo/search/solver.hpp"

#include <cmath>

namespace zermelo::detail {

inline bool cancelled(const SolverOptions& o) { return o.cancel && o.cancel->load(std::memory_order_relaxed); }

/// Sets the solution's diagnostic and its English message together.
inline void setDiagnostic(Solution& s, Diagnostic d)
{
    s.message = describe(d);
    s.diagnostic = std::move(d);
}

inline Solution failure(SolveStatus status, SolveMethod method, Diagnostic why)
{
    Solution s;
    s.status = status;
    s.method = method;
    setDiagnostic(s, std::move(why));
    return s;
}

/// The grid's confirmation of a best time (core/MATH.md § Around the front search): the grid's
/// route is no faster than it and within the grid's stated resolution of it. The caller adds that
/// the grid ran to its end.
inline bool gridConfirms(double best, double gridTime, double gridResolution)
{
    return std::isfinite(best) && std::isfinite(gridTime) && best <= gridTime * (1.0 + 1e-9)
        && gridTime - best <= gridResolution;
}

/// Sorts the candidates fastest first, merges duplicates (same time and start heading) and, when
/// any is left, marks the solution converged with the fastest one's figures.
void finishSolution(Solution& sol);

/// Fills conjugateTime and kind of every candidate (core/src/theory/classify.cpp): NotLocallyOptimal with
/// a conjugate point before B or a negative margin V + w·e_β, else LocallyOptimal, and the fastest
/// GloballyOptimal when sol.check certified it. Call once the check is set.
void classifyExtremals(Solution& sol, const Scenario& scenario, const SolverOptions& options);

} // namespace zermelo::detail
