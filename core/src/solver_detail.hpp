// Helpers shared by the solver implementations (not part of the public API).
#pragma once

#include "zermelo/solver.hpp"

#include <string>

namespace zermelo::detail {

inline bool cancelled(const SolverOptions& o) { return o.cancel && o.cancel->load(std::memory_order_relaxed); }

inline Solution failure(SolveStatus status, SolveMethod method, std::string message)
{
    Solution s;
    s.status = status;
    s.method = method;
    s.message = std::move(message);
    return s;
}

/// Sorts the candidates fastest first, merges duplicates (same time and start heading) and, when
/// any is left, marks the solution converged with the fastest one's figures.
void finishSolution(Solution& sol);

/// Fills conjugateTime and kind of every candidate (core/src/classify.cpp): NotLocallyOptimal with
/// a conjugate point before B or a negative margin V + w·e_β, else LocallyOptimal, and the fastest
/// GloballyOptimal when sol.check certified it. Call once the check is set.
void classifyExtremals(Solution& sol, const Scenario& scenario, const SolverOptions& options);

} // namespace zermelo::detail
