#include "flights/family_member.hpp"

#include "zermelo/numerics/integrate.hpp"

#include "closed_form/shear_extremal.hpp"

#include <cmath>
#include <cstdint>

namespace zermelo::detail {

namespace {

// Appends a sample; true when the member must stop (it left the bounds or stopped being finite).
// The first sample outside the bounds is kept, as integrateExtremal does.
bool pushSample(std::vector<PathSample>& path, const PathSample& s, const std::optional<Box>& bounds)
{
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.beta))
        return true;
    path.push_back(s);
    return bounds && !bounds->contains(s.position());
}

double sampleTime(int k, const MemberRequest& req)
{
    return k == req.samples - 1 ? req.duration : req.duration * k / (req.samples - 1);
}

} // namespace

int enteredZone(const Obstacles& zones, const Vec2& a, const Vec2& b, double tolerance, double* at)
{
    int zone = -1;
    double first = 2.0;
    if (!zones.firstEntry(a, b, tolerance)) {
        *at = first;
        return zone;
    }
    for (std::size_t i = 0; i < zones.size(); ++i) {
        const Obstacles one{{zones.shapes[i]}};
        if (const auto e = one.firstEntry(a, b, tolerance); e && *e < first) {
            first = *e;
            zone = static_cast<int>(i);
        }
    }
    *at = first;
    return zone;
}

int cutAtZones(const Obstacles& zones, double tolerance, std::vector<PathSample>& path)
{
    if (zones.empty())
        return 0;
    for (std::size_t k = 1; k < path.size(); ++k) {
        const PathSample a = path[k - 1], b = path[k];
        double u = 0.0;
        const int zone = enteredZone(zones, a.position(), b.position(), tolerance, &u);
        if (zone < 0)
            continue;
        // firstEntry's u is where the chord reaches the depth `tolerance`: the entry is moved back
        // to where it crosses the boundary itself, by bisection on the zone's clearance.
        const ObstacleShape& shape = zones.shapes[static_cast<std::size_t>(zone)];
        const Vec2 pa = a.position(), d = b.position() - a.position();
        double lo = 0.0, hi = u;
        if (shapeClearance(shape, pa) > 0.0)
            for (int i = 0; i < 60; ++i) {
                const double mid = 0.5 * (lo + hi);
                (shapeClearance(shape, pa + mid * d) > 0.0 ? lo : hi) = mid;
            }
        path.resize(k);
        if (lo > 0.0) {
            const Vec2 p = pa + lo * d;
            path.push_back({a.t + lo * (b.t - a.t), p.x(), p.y(), a.beta});
        }
        return zone + 1;
    }
    return 0;
}

void requireScenario(const Scenario& scenario)
{
    if (auto problem = validateStationaryScenario(scenario))
        throw DiagnosticError(std::move(*problem));
}

double familyClock(const Scenario& scenario, bool backward, const std::optional<double>& arrival)
{
    if (auto problem = validateScenario(scenario))
        throw DiagnosticError(std::move(*problem));
    if (!backward)
        return scenario.depart;
    const bool given = arrival.has_value();
    if ((!given && !scenario.field->stationary()) || (given && !(std::abs(*arrival) <= kMaxDepart)))
        throw DiagnosticError(Diagnostic(DiagnosticCode::FamilyArrival, {static_cast<std::int64_t>(kMaxDepart)}));
    if (!given)
        return scenario.depart;
    if (!isFinite(scenario.field->velocity(scenario.target, *arrival)))
        throw DiagnosticError(Diagnostic(DiagnosticCode::WindNotFiniteAtEnds));
    return *arrival;
}

void sampleMember(const Scenario& scenario, const Vec2& p0, double beta0, double direction, const MemberRequest& req,
                  std::vector<PathSample>& path)
{
    path.clear();
    const WindField& field = *scenario.field;
    const double v = scenario.airspeed;

    const UniformField* uniform = dynamic_cast<const UniformField*>(&field);
    if (uniform || dynamic_cast<const CalmField*>(&field)) {
        const Vec2 w = uniform ? uniform->wind() : Vec2::Zero();
        const Vec2 g = direction * (v * headingVector(beta0) + w);
        path.reserve(static_cast<std::size_t>(req.samples));
        for (int k = 0; k < req.samples; ++k) {
            const double t = sampleTime(k, req);
            const Vec2 p = p0 + g * t;
            if (pushSample(path, {t, p.x(), p.y(), beta0}, req.bounds))
                break;
        }
        return;
    }
    if (const auto* shear = dynamic_cast<const LinearShearField*>(&field)) {
        const ShearExtremal extremal(p0, beta0, shear->rate(), v);
        path.reserve(static_cast<std::size_t>(req.samples));
        for (int k = 0; k < req.samples; ++k) {
            const double t = sampleTime(k, req);
            if (pushSample(path, extremal.at(direction * shear->rate() * t, t), req.bounds))
                break;
        }
        return;
    }

    IntegrationOptions io;
    io.duration = req.duration;
    io.samples = req.samples;
    io.bounds = req.bounds;
    io.tolerances = req.tolerances;
    io.clock = req.clock;
    IntegratedPath integrated{std::move(path)}; // its storage is reused
    integrateExtremal(field, v, p0, beta0, direction, io, integrated);
    path = std::move(integrated.path);
}

} // namespace zermelo::detail
