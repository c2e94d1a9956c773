// Jacobi fields and conjugate points (conjugate.hpp): the extremal with its variational equations
// (JacobiRhs, dynamics.hpp), J = (dx/dt) × ∂x/∂β0 watched for changes of sign on the dense output.
#include "zermelo/theory/conjugate.hpp"

#include "fields/field_dispatch.hpp"
#include "flights/family_member.hpp"
#include "numerics/sampled_integration.hpp"
#include "numerics/steppers.hpp"
#include "numerics/task_pool.hpp"

#include "zermelo/numerics/dynamics.hpp"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string>
#include <utility>

namespace zermelo {

namespace {

using Stepper = detail::DenseDopri5Of<JacobiState, detail::JacobiErrorChecker>;

/// J = (dx/dt) × δx at a state and clock time t, the velocity taken along the integration (direction · f).
template <class Field>
double focusAt(const Field& field, double airspeed, double direction, const JacobiState& s, double t)
{
    const double inv = 1.5 - 0.5 * (s[2] * s[2] + s[3] * s[3]); // as in JacobiRhs
    const Vec2 w = field.velocity(Vec2(s[0], s[1]), t);
    const double vx = direction * (airspeed * s[2] * inv + w.x()), vy = direction * (airspeed * s[3] * inv + w.y());
    return vx * s[5] - vy * s[4];
}

/// ρ = δx·e⊥_β, the variation along the normal of the heading. The variation is normal to the
/// heading all along (λ·δx is conserved and zero at the origin, λ ∥ e_β), δx = ρ e⊥_β, so
/// J = ±ρ (V + w·e_β): ρ changes sign exactly where J does, and where the margin V + w·e_β
/// vanishes (J ≡ 0 there, up to round-off) it still tells where the fan focuses.
inline double normalVariation(const JacobiState& s)
{
    const double inv = 1.5 - 0.5 * (s[2] * s[2] + s[3] * s[3]);
    return (s[5] * s[2] - s[4] * s[3]) * inv;
}

/// One integration: samples uniform in t, each step's end and each sample checked for a change of
/// sign of ρ against the last non-zero value, the root refined inside the step it lies in.
template <class Field>
class JacobiIntegration {
public:
    JacobiIntegration(const Field& field, double airspeed, const JacobiOptions& options, JacobiField& out)
        : m_field(field), m_V(airspeed), m_o(options), m_out(out),
          m_stepper(detail::denseDopri5<JacobiState, detail::JacobiErrorChecker>(options.tolerances.absTol, options.tolerances.relTol))
    {
    }

    void run(const Vec2& origin, double beta0)
    {
        const JacobiRhs<Field> rhs{&m_field, m_V, m_o.direction, m_o.clock};
        const JacobiState s0{origin.x(), origin.y(), std::cos(beta0), std::sin(beta0), 0.0, 0.0, 1.0};
        const double scale = std::max(1.0, m_V + m_field.velocity(origin, m_o.clock).norm());
        m_stepper.initialize(s0, 0.0, std::min(m_o.duration / m_o.samples, 0.01 / scale));
        m_offset = beta0 - std::atan2(s0[3], s0[2]);
        m_c = s0[2];
        m_s = s0[3];
        if (emit(0.0, s0))
            return;
        const double dtSample = m_o.duration / (m_o.samples - 1);
        const int last = m_o.samples - 1;
        int next = 1;
        std::size_t steps = 0;
        const auto sampleTime = [&](int k) { return k == last ? m_o.duration : k * dtSample; };
        const auto sample = [&](int, double t, const JacobiState& s) { return emit(t, s); };
        const auto afterStep = [&](double t1, const JacobiState& cur) {
            if (t1 < m_o.duration)
                watch(t1, cur);
            m_turns += branchCrossings(m_c, m_s, cur[2], cur[3]);
            m_c = cur[2];
            m_s = cur[3];
        };
        const auto end = detail::integrateSampled(m_stepper, rhs, next, last, sampleTime, steps, m_o.tolerances.maxSteps, sample, afterStep);
        m_out.completed = end == detail::SampledEnd::Done;
        m_out.failed = end == detail::SampledEnd::Failed;
    }

private:
    /// Appends a sample; true when the ray must stop (it left the bounds).
    bool emit(double t, const JacobiState& s)
    {
        const double beta = t == 0.0 ? m_out.heading
                                     : std::atan2(s[3], s[2]) + m_offset + kTwoPi * (m_turns + branchCrossings(m_c, m_s, s[2], s[3]));
        m_out.path.push_back({t, s[0], s[1], beta});
        m_out.variation.emplace_back(s[4], s[5]);
        m_out.focus.push_back(t == 0.0 ? 0.0 : focusAt(m_field, m_V, m_o.direction, s, m_o.clock + m_o.direction * t));
        if (t > 0.0)
            watch(t, normalVariation(s));
        return m_o.bounds && !m_o.bounds->contains(Vec2(s[0], s[1]));
    }

    void watch(double t, const JacobiState& s) { watch(t, normalVariation(s)); }

    /// A change of sign of ρ between the last non-zero value (at m_tLast, inside the current
    /// step or at its start) and t: the root on the dense output.
    void watch(double t, double rho)
    {
        if (rho == 0.0 || !std::isfinite(rho))
            return;
        if (m_last != 0.0 && (rho > 0.0) != (m_last > 0.0))
            locate(m_tLast, m_last, t, rho);
        m_tLast = t;
        m_last = rho;
    }

    void locate(double a, double fa, double b, double fb)
    {
        JacobiState s{};
        const auto F = [&](double t) {
            m_stepper.calc_state(t, s);
            return normalVariation(s);
        };
        std::uintmax_t iterations = 60;
        const auto tol = boost::math::tools::eps_tolerance<double>(40);
        double root = 0.5 * (a + b);
        try {
            const auto [lo, hi] = boost::math::tools::toms748_solve(F, a, b, fa, fb, tol, iterations);
            root = 0.5 * (lo + hi);
        } catch (const std::exception&) { // a non-finite J inside: the bracket's midpoint
        }
        m_stepper.calc_state(root, s);
        ConjugatePoint p;
        p.time = root;
        p.position = Vec2(s[0], s[1]);
        p.heading = wrapAngle(std::atan2(s[3], s[2]));
        p.order = static_cast<int>(m_out.conjugatePoints.size()) + 1;
        m_out.conjugatePoints.push_back(p);
    }

    const Field& m_field;
    double m_V;
    const JacobiOptions& m_o;
    JacobiField& m_out;
    Stepper m_stepper;
    double m_offset = 0.0, m_c = 1.0, m_s = 0.0;
    int m_turns = 0;
    double m_tLast = 0.0, m_last = 0.0;
};

void requireOptions(const JacobiOptions& o)
{
    if (!(o.duration > 0.0) || !std::isfinite(o.duration))
        throw DiagnosticError(Diagnostic(DiagnosticCode::FamilyDuration));
    if (o.samples < 2)
        throw DiagnosticError(Diagnostic(DiagnosticCode::IntegrationSamples));
    if (o.bounds && !o.bounds->valid())
        throw DiagnosticError(Diagnostic(DiagnosticCode::FamilyBounds));
    if (o.direction != 1.0 && o.direction != -1.0)
        throw DiagnosticError(Diagnostic(DiagnosticCode::JacobiDirection));
    if (!std::isfinite(o.clock))
        throw DiagnosticError(Diagnostic(DiagnosticCode::DepartNotFinite));
}

/// Integrates into `out`, reusing the storage it has.
void integrateInto(const WindField& field, double airspeed, const Vec2& origin, double heading, const JacobiOptions& options,
                   JacobiField& out)
{
    out.heading = heading;
    out.direction = options.direction;
    out.path.clear();
    out.variation.clear();
    out.focus.clear();
    out.conjugatePoints.clear();
    out.completed = out.leftBounds = out.failed = false;
    const auto n = static_cast<std::size_t>(options.samples);
    out.path.reserve(n);
    out.variation.reserve(n);
    out.focus.reserve(n);
    detail::withConcreteField(field, [&](const auto& f) {
        using Field = std::decay_t<decltype(f)>;
        JacobiIntegration<Field>(f, airspeed, options, out).run(origin, heading);
    });
    out.leftBounds = !out.completed && !out.failed;
}

JacobiFan fan(const Scenario& scenario, const JacobiFanOptions& options, bool backward)
{
    const double clock = detail::familyClock(scenario, backward, options.arrival);
    if (options.count < 3 || options.count > 100000)
        throw DiagnosticError(Diagnostic(DiagnosticCode::FanRays, {std::int64_t{3}, std::int64_t{100000}}));
    if (options.samples < 2 || options.samples > 100000)
        throw DiagnosticError(Diagnostic(DiagnosticCode::FamilySamples, {std::int64_t{100000}}));
    if (static_cast<double>(options.count) * options.samples > 5e7)
        throw DiagnosticError(Diagnostic(DiagnosticCode::FamilyTooLarge));
    JacobiOptions jo;
    jo.duration = options.duration;
    jo.direction = backward ? -1.0 : 1.0;
    jo.samples = options.samples;
    jo.bounds = options.bounds;
    jo.tolerances = options.tolerances;
    jo.clock = clock;
    requireOptions(jo);

    JacobiFan out;
    out.origin = backward ? scenario.target : scenario.start;
    out.backward = backward;
    out.duration = options.duration;
    out.clock = clock;
    out.stationary = scenario.field->stationary();
    out.obstacles = !scenario.obstacles.empty();
    // Reserved here, not in the workers (see families.cpp: a worker's arena gives its pages back).
    std::vector<JacobiField> rays(static_cast<std::size_t>(options.count));
    for (auto& r : rays) {
        r.path.reserve(static_cast<std::size_t>(options.samples));
        r.variation.reserve(static_cast<std::size_t>(options.samples));
        r.focus.reserve(static_cast<std::size_t>(options.samples));
    }
    const auto done = detail::TaskPool::ofThisThread().run(options.count, [&](int i) {
        integrateInto(*scenario.field, scenario.airspeed, out.origin, kTwoPi * i / options.count, jo,
                      rays[static_cast<std::size_t>(i)]);
    }, options.cancel);
    const auto firstMissing = std::find(done.begin(), done.end(), 0) - done.begin();
    out.complete = firstMissing == static_cast<std::ptrdiff_t>(rays.size());
    rays.resize(static_cast<std::size_t>(firstMissing));
    out.rays = std::move(rays);
    return out;
}

} // namespace

JacobiField jacobiField(const WindField& field, double airspeed, const Vec2& origin, double heading,
                        const JacobiOptions& options)
{
    requireOptions(options);
    if (!std::isfinite(airspeed))
        throw DiagnosticError(Diagnostic(DiagnosticCode::AirspeedNotFinite));
    if (!(airspeed > 0.0))
        throw DiagnosticError(Diagnostic(DiagnosticCode::AirspeedNotPositive));
    if (!isFinite(origin))
        throw DiagnosticError(Diagnostic(DiagnosticCode::StartNotFinite));
    if (!std::isfinite(heading))
        throw DiagnosticError(Diagnostic(DiagnosticCode::FieldArgumentNotFinite, {std::string("heading")}));
    JacobiField out;
    integrateInto(field, airspeed, origin, heading, options, out);
    return out;
}

JacobiField jacobiField(const Scenario& scenario, const Extremal& extremal, int samples)
{
    JacobiOptions o;
    o.duration = extremal.time;
    o.samples = samples;
    o.tolerances.absTol = 1e-11 * std::max(1.0, (scenario.target - scenario.start).norm());
    o.clock = scenario.depart;
    return jacobiField(*scenario.field, scenario.airspeed, scenario.start, extremal.headingStart, o);
}

double startMargin(const Scenario& scenario, const Extremal& extremal)
{
    return headingSpeedMargin(*scenario.field, scenario.airspeed, scenario.start, extremal.headingStart, scenario.depart);
}

double arrivalMargin(const Scenario& scenario, const Extremal& extremal)
{
    const Vec2 b = extremal.path.empty() ? scenario.target : extremal.path.back().position();
    return headingSpeedMargin(*scenario.field, scenario.airspeed, b, extremal.headingEnd, scenario.depart + extremal.time);
}

JacobiFan forwardJacobiFan(const Scenario& scenario, const JacobiFanOptions& options) { return fan(scenario, options, false); }

JacobiFan backwardJacobiFan(const Scenario& scenario, const JacobiFanOptions& options) { return fan(scenario, options, true); }

Family toFamily(const JacobiFan& fan)
{
    Family f;
    f.duration = fan.duration;
    f.members.reserve(fan.rays.size());
    for (const JacobiField& r : fan.rays)
        f.members.push_back({r.heading, r.path});
    return f;
}

} // namespace zermelo
