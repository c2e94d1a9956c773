// The families of extremals into B and from A, one member per heading.
#include "zermelo/flights/families.hpp"

#include "flights/diffraction.hpp"
#include "flights/family_member.hpp"
#include "numerics/task_pool.hpp"

#include <algorithm>
#include <cmath>

namespace zermelo {

namespace {

using C = DiagnosticCode;

constexpr int kMaxMembers = 100000;
constexpr int kMaxSamples = 100000;
constexpr double kMaxFamilyPoints = 5e7; // members × samples
constexpr int kMaxDiffractedRays = 1000;
constexpr double kMaxDiffractedPoints = 1e6; // rays of one fan round a zone × samples

void requireOptions(const FamilyOptions& options)
{
    const auto refuse = [](Diagnostic d) { throw DiagnosticError(std::move(d)); };
    if (options.count < 1 || options.count > kMaxMembers)
        refuse(Diagnostic(C::FamilyMembers, {std::int64_t{kMaxMembers}}));
    if (options.samples < 2 || options.samples > kMaxSamples)
        refuse(Diagnostic(C::FamilySamples, {std::int64_t{kMaxSamples}}));
    if (static_cast<double>(options.count) * options.samples > kMaxFamilyPoints)
        refuse(Diagnostic(C::FamilyTooLarge));
    if (!(options.duration > 0.0) || !std::isfinite(options.duration))
        refuse(Diagnostic(C::FamilyDuration));
    if (options.bounds && !options.bounds->valid())
        refuse(Diagnostic(C::FamilyBounds));
    if (options.diffractedRays < 0 || options.diffractedRays > kMaxDiffractedRays
        || static_cast<double>(options.diffractedRays) * options.samples > kMaxDiffractedPoints)
        refuse(Diagnostic(C::FamilyDiffractedRays, {std::int64_t{kMaxDiffractedRays}}));
}

Family family(const Scenario& scenario, const FamilyOptions& options, bool backward)
{
    const double clock = detail::familyClock(scenario, backward, options.arrival);
    requireOptions(options);
    const detail::MemberRequest req{options.samples, options.duration, options.bounds, options.tolerances, clock};
    const Vec2 origin = backward ? scenario.target : scenario.start;
    const double direction = backward ? -1.0 : 1.0;

    Family out;
    out.duration = options.duration;
    out.obstacles = scenario.obstacles;
    out.obstacleTolerance = obstacleTolerance(scenario.obstacles, scenario.start, scenario.target);
    // The storage is reserved here rather than in the workers: memory taken from a worker thread's
    // malloc arena is returned to the system when the family is freed and faulted in again next time.
    std::vector<FamilyMember> members(static_cast<std::size_t>(options.count));
    for (auto& m : members)
        m.path.reserve(static_cast<std::size_t>(options.samples));
    detail::TaskPool& pool = detail::TaskPool::ofThisThread(options.threads);
    const auto done = pool.run(options.count, [&](int i) {
        auto& m = members[static_cast<std::size_t>(i)];
        m.heading = kTwoPi * i / options.count;
        detail::sampleMember(scenario, origin, m.heading, direction, req, m.path);
        m.stoppedByZone = detail::cutAtZones(out.obstacles, out.obstacleTolerance, m.path);
    }, options.cancel);
    // On cancellation keep the members finished in heading order, up to the first one missing, so
    // that neighbours in the result are neighbours in heading.
    const auto firstMissing = std::find(done.begin(), done.end(), 0) - done.begin();
    members.resize(static_cast<std::size_t>(firstMissing));
    out.members = std::move(members);
    // The fans round the zones need every member, neighbours being what the grazes lie between.
    if (out.members.size() == static_cast<std::size_t>(options.count))
        detail::diffract(scenario, origin, direction, req, options.diffractedRays, options.cancel, out);
    return out;
}

} // namespace

Family backwardFamily(const Scenario& scenario, const FamilyOptions& options)
{
    return family(scenario, options, true);
}

Family forwardFan(const Scenario& scenario, const FamilyOptions& options)
{
    return family(scenario, options, false);
}

} // namespace zermelo
