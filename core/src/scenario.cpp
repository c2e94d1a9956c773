#include "zermelo/scenario.hpp"

#include <sstream>

namespace zermelo {

namespace {
constexpr double kMaxCoordinate = 1e6; // km
}

std::optional<std::string> validateScenario(const Scenario& s)
{
    if (!s.field)
        return "no wind field is set";
    if (!std::isfinite(s.airspeed))
        return "the airspeed V must be a finite number";
    if (s.airspeed <= 0.0)
        return "the airspeed V must be positive";
    if (s.airspeed > 1e6)
        return "the airspeed V is absurdly large (more than 1e6 km/h)";
    if (!isFinite(s.start))
        return "the start A must have finite coordinates";
    if (!isFinite(s.target))
        return "the target B must have finite coordinates";
    if (s.start.cwiseAbs().maxCoeff() > kMaxCoordinate || s.target.cwiseAbs().maxCoeff() > kMaxCoordinate)
        return "coordinates beyond ±1e6 km are not supported";
    if ((s.start - s.target).norm() <= 1e-12 * (1.0 + s.target.norm()))
        return "the start A is at the target B: there is nothing to fly";
    const Vec2 wA = s.field->velocity(s.start), wB = s.field->velocity(s.target);
    if (!isFinite(wA) || !isFinite(wB))
        return "the wind is not finite at the start or at the target";
    return std::nullopt;
}

} // namespace zermelo
