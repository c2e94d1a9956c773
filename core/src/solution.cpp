#include "zermelo/solution.hpp"

namespace zermelo {

const char* statusName(SolveStatus status)
{
    switch (status) {
    case SolveStatus::Converged: return "ok";
    case SolveStatus::Unreachable: return "unreachable";
    case SolveStatus::NotFound: return "not-found";
    case SolveStatus::IntegrationFailed: return "integration-failed";
    case SolveStatus::InvalidInput: return "invalid-input";
    case SolveStatus::Cancelled: return "cancelled";
    }
    return "unknown";
}

const char* methodName(SolveMethod method)
{
    return method == SolveMethod::ClosedForm ? "closed-form" : "shooting";
}

} // namespace zermelo
