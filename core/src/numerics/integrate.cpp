#include "zermelo/numerics/integrate.hpp"

#include "fields/field_dispatch.hpp"
#include "numerics/sampled_integration.hpp"
#include "numerics/steppers.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace zermelo {

namespace {

template <class Field>
void integrate(const Field& field, double airspeed, const Vec2& p0, double beta0, double direction,
               const IntegrationOptions& options, IntegratedPath& out)
{
    out = IntegratedPath{std::move(out.path)};
    out.path.clear();
    out.path.reserve(static_cast<std::size_t>(options.samples));
    const HeadingVectorRhs<Field> rhs{&field, airspeed, direction, options.clock};
    auto stepper = detail::denseDopri5(options.tolerances.absTol, options.tolerances.relTol);
    HeadingVectorState state{p0.x(), p0.y(), std::cos(beta0), std::sin(beta0)};
    const double scale = std::max(1.0, airspeed + field.velocity(p0, options.clock).norm());
    stepper.initialize(state, 0.0, std::min(options.duration / options.samples, 0.01 / scale));

    // β is reported continuous along the path from β0 itself: atan2 of the heading vector plus
    // 2π for every turn through atan2's branch cut, counted step by step (a step turns by < π).
    const double offset = beta0 - std::atan2(state[3], state[2]); // 2πk, to round-off
    int turns = 0;
    double cStart = state[2], sStart = state[3]; // the heading vector at the start of the step
    const auto heading = [&](const HeadingVectorState& s) {
        return std::atan2(s[3], s[2]) + offset + kTwoPi * (turns + branchCrossings(cStart, sStart, s[2], s[3]));
    };
    const auto emit = [&](double t, const HeadingVectorState& s, double beta) {
        out.path.push_back({t, s[0], s[1], beta});
        return options.bounds && !options.bounds->contains({s[0], s[1]});
    };
    if (emit(0.0, state, beta0)) {
        out.leftBounds = true;
        return;
    }
    const double dtSample = options.duration / (options.samples - 1);
    const int last = options.samples - 1;
    int next = 1;
    std::size_t steps = 0;
    const auto sampleTime = [&](int k) { return k == last ? options.duration : k * dtSample; };
    const auto sample = [&](int, double t, const HeadingVectorState& s) { return emit(t, s, heading(s)); };
    const auto countTurns = [&](double, const HeadingVectorState& cur) {
        turns += branchCrossings(cStart, sStart, cur[2], cur[3]);
        cStart = cur[2];
        sStart = cur[3];
    };
    switch (detail::integrateSampled(stepper, rhs, next, last, sampleTime, steps, options.tolerances.maxSteps, sample, countTurns)) {
    case detail::SampledEnd::Done:
        out.completed = true;
        break;
    case detail::SampledEnd::Stopped:
        out.leftBounds = true;
        break;
    case detail::SampledEnd::Failed:
        out.failed = true;
        break;
    }
}

} // namespace

void integrateExtremal(const WindField& field, double airspeed, const Vec2& p0, double beta0, double direction,
                       const IntegrationOptions& options, IntegratedPath& out)
{
    if (!(options.duration > 0.0) || !std::isfinite(options.duration))
        throw DiagnosticError(Diagnostic(DiagnosticCode::IntegrationDuration));
    if (options.samples < 2)
        throw DiagnosticError(Diagnostic(DiagnosticCode::IntegrationSamples));
    if (!std::isfinite(options.clock))
        throw DiagnosticError(Diagnostic(DiagnosticCode::DepartNotFinite));
    detail::withConcreteField(field, [&](const auto& f) { integrate(f, airspeed, p0, beta0, direction, options, out); });
}

IntegratedPath integrateExtremal(const WindField& field, double airspeed, const Vec2& p0, double beta0,
                                 double direction, const IntegrationOptions& options)
{
    IntegratedPath out;
    integrateExtremal(field, airspeed, p0, beta0, direction, options, out);
    return out;
}

} // namespace zermelo
