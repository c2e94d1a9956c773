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

} // namespace zermelo::detail
