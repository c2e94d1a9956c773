#include "zermelo/base/scenario.hpp"

#include <cstdint>

namespace zermelo {

using C = DiagnosticCode;

std::optional<Diagnostic> checkAirspeed(double airspeed)
{
    if (!std::isfinite(airspeed))
        return Diagnostic(C::AirspeedNotFinite);
    if (airspeed <= 0.0)
        return Diagnostic(C::AirspeedNotPositive);
    if (airspeed > kMaxAirspeed)
        return Diagnostic(C::AirspeedTooLarge, {static_cast<std::int64_t>(kMaxAirspeed)});
    return std::nullopt;
}

bool admissiblePoint(const Vec2& p) { return isFinite(p) && p.cwiseAbs().maxCoeff() <= kMaxCoordinate; }

std::optional<Diagnostic> validateScenario(const Scenario& s)
{
    const auto fail = [](C code) { return std::optional<Diagnostic>(Diagnostic(code)); };
    if (!s.field)
        return fail(C::NoField);
    if (auto airspeed = checkAirspeed(s.airspeed))
        return airspeed;
    if (!isFinite(s.start))
        return fail(C::StartNotFinite);
    if (!isFinite(s.target))
        return fail(C::TargetNotFinite);
    if (!admissiblePoint(s.start) || !admissiblePoint(s.target))
        return Diagnostic(C::CoordinatesTooLarge, {static_cast<std::int64_t>(kMaxCoordinate)});
    if ((s.start - s.target).norm() <= 1e-12 * (1.0 + s.target.norm()))
        return fail(C::StartAtTarget);
    if (!std::isfinite(s.depart))
        return fail(C::DepartNotFinite);
    if (std::abs(s.depart) > kMaxDepart)
        return Diagnostic(C::DepartTooLarge, {static_cast<std::int64_t>(kMaxDepart)});
    const Vec2 wA = s.field->velocity(s.start, s.depart), wB = s.field->velocity(s.target, s.depart);
    if (!isFinite(wA) || !isFinite(wB))
        return fail(C::WindNotFiniteAtEnds);
    if (auto zones = validateObstacles(s.obstacles))
        return zones;
    const double tol = obstacleTolerance(s.obstacles, s.start, s.target);
    if (const int zone = s.obstacles.zoneAt(s.start, tol); zone >= 0)
        return Diagnostic(C::StartInObstacle, {static_cast<std::int64_t>(zone + 1)});
    if (const int zone = s.obstacles.zoneAt(s.target, tol); zone >= 0)
        return Diagnostic(C::TargetInObstacle, {static_cast<std::int64_t>(zone + 1)});
    return std::nullopt;
}

std::optional<Diagnostic> validateStationaryScenario(const Scenario& s)
{
    if (auto problem = validateScenario(s))
        return problem;
    return requireStationary(*s.field);
}

} // namespace zermelo
