#include "zermelo/base/solution.hpp"

namespace zermelo {

Diagnostic GlobalCheck::note() const
{
    if (aroundZones && !certified)
        return Diagnostic(DiagnosticCode::NotCertifiedObstacles);
    return timeVarying && !certified ? Diagnostic(DiagnosticCode::NotCertifiedTimeVarying) : Diagnostic();
}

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

const char* extremalClassName(ExtremalClass kind)
{
    switch (kind) {
    case ExtremalClass::Unclassified: return "unclassified";
    case ExtremalClass::GloballyOptimal: return "globally-optimal";
    case ExtremalClass::LocallyOptimal: return "locally-optimal";
    case ExtremalClass::NotLocallyOptimal: return "not-locally-optimal";
    }
    return "unclassified";
}

const char* checkMethodName(CheckMethod method)
{
    switch (method) {
    case CheckMethod::None: return "none";
    case CheckMethod::ClosedForm: return "closed-form";
    case CheckMethod::Front: return "front";
    case CheckMethod::Grid: return "grid";
    }
    return "none";
}

} // namespace zermelo
