#include "zermelo/families.hpp"

#include "zermelo/integrate.hpp"

#include "shear_extremal.hpp"
#include "task_pool.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace zermelo {

namespace {

constexpr int kMaxMembers = 100000;
constexpr int kMaxSamples = 100000;
constexpr double kMaxFamilyPoints = 5e7; // members × samples

bool cancelled(const std::atomic<bool>* cancel)
{
    return cancel && cancel->load(std::memory_order_relaxed);
}

using C = DiagnosticCode;

void requireScenario(const Scenario& scenario)
{
    if (auto problem = validateScenario(scenario))
        throw DiagnosticError(std::move(*problem));
}

[[noreturn]] void refuse(C code) { throw DiagnosticError(Diagnostic(code)); }
[[noreturn]] void refuse(C code, int limit) { throw DiagnosticError(Diagnostic(code, {std::int64_t{limit}})); }

struct MemberRequest {
    int samples = 200;
    double duration = 1.0;
    std::optional<Box> bounds;
    double relTol = 1e-8;
    double absTol = 1e-10;
    std::size_t maxSteps = 100000;
};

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

// One extremal from (p0, β0), forward (direction +1, t = time since p0) or backward (direction −1,
// t = time-to-go to p0), sampled uniformly in t. Calm and uniform wind have straight extremals with
// constant heading, p = p0 ± (V e_β + w) t; the linear shear has the closed form above; any other
// field is integrated with Boost.Odeint. Fills path, keeping its capacity.
void member(const Scenario& scenario, const Vec2& p0, double beta0, double direction, const MemberRequest& req,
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
        const detail::ShearExtremal extremal(p0, beta0, shear->rate(), v);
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
    io.relTol = req.relTol;
    io.absTol = req.absTol;
    io.maxSteps = req.maxSteps;
    IntegratedPath integrated{std::move(path)}; // its storage is reused
    integrateExtremal(field, v, p0, beta0, direction, io, integrated);
    path = std::move(integrated.path);
}

Family family(const Scenario& scenario, const FamilyOptions& options, bool backward)
{
    requireScenario(scenario);
    if (options.count < 1 || options.count > kMaxMembers)
        refuse(C::FamilyMembers, kMaxMembers);
    if (options.samples < 2 || options.samples > kMaxSamples)
        refuse(C::FamilySamples, kMaxSamples);
    if (static_cast<double>(options.count) * options.samples > kMaxFamilyPoints)
        refuse(C::FamilyTooLarge);
    if (!(options.duration > 0.0) || !std::isfinite(options.duration))
        refuse(C::FamilyDuration);
    if (options.bounds && !options.bounds->valid())
        refuse(C::FamilyBounds);

    MemberRequest req{options.samples, options.duration, options.bounds,
                      options.relTol, options.absTol, options.maxSteps};
    const Vec2 origin = backward ? scenario.target : scenario.start;
    const double direction = backward ? -1.0 : 1.0;

    Family out;
    out.duration = options.duration;
    // The storage is reserved here rather than in the workers: memory taken from a worker thread's
    // malloc arena is returned to the system when the family is freed and faulted in again next time.
    std::vector<FamilyMember> members(static_cast<std::size_t>(options.count));
    for (auto& m : members)
        m.path.reserve(static_cast<std::size_t>(options.samples));
    detail::TaskPool& pool = detail::TaskPool::ofThisThread();
    const auto done = pool.run(options.count, [&](int i) {
        auto& m = members[static_cast<std::size_t>(i)];
        m.heading = kTwoPi * i / options.count;
        member(scenario, origin, m.heading, direction, req, m.path);
    }, options.cancel);
    // On cancellation keep the members finished in heading order, up to the first one missing, so
    // that neighbours in the result are neighbours in heading.
    const auto firstMissing = std::find(done.begin(), done.end(), 0) - done.begin();
    members.resize(static_cast<std::size_t>(firstMissing));
    out.members = std::move(members);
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

std::vector<Wavefront> wavefronts(const Family& family, const std::vector<double>& times, double maxGap)
{
    const std::size_t n = family.members.size();
    const bool gapTest = maxGap > 0.0 && std::isfinite(maxGap);

    // The front closes on itself when the members go all the way round: the step from the last
    // heading back to the first (through 2π) is no larger than the largest step between members.
    bool closes = false;
    if (n >= 3) {
        double largest = 0.0;
        for (std::size_t i = 1; i < n; ++i)
            largest = std::max(largest, family.members[i].heading - family.members[i - 1].heading);
        const double wrap = family.members.front().heading + kTwoPi - family.members.back().heading;
        closes = wrap > 0.0 && wrap <= 1.5 * largest;
    }

    std::vector<Wavefront> out;
    out.reserve(times.size());
    std::vector<std::optional<Vec2>> points(n);
    for (const double tau : times) {
        Wavefront front;
        front.time = tau;
        const double slack = 1e-12 * std::max(1.0, std::abs(family.duration));
        // Linear interpolation in time between the samples that bracket τ.
        for (std::size_t i = 0; i < n; ++i) {
            const auto& path = family.members[i].path;
            points[i].reset();
            if (path.empty() || !std::isfinite(tau) || tau < path.front().t - slack || tau > path.back().t + slack)
                continue;
            const auto hi = std::upper_bound(path.begin(), path.end(), tau,
                                             [](double t, const PathSample& s) { return t < s.t; });
            if (hi == path.begin()) {
                points[i] = path.front().position();
            } else if (hi == path.end()) {
                points[i] = path.back().position();
            } else {
                const PathSample& a = *(hi - 1);
                const PathSample& b = *hi;
                const double u = b.t > a.t ? (tau - a.t) / (b.t - a.t) : 0.0;
                points[i] = (1.0 - u) * a.position() + u * b.position();
            }
        }
        const auto linked = [&](std::size_t i, std::size_t j) {
            return points[i] && points[j] && (!gapTest || (*points[i] - *points[j]).norm() <= maxGap);
        };

        std::size_t start = 0;
        bool cyclic = false;
        if (closes) {
            std::size_t breakAt = n;
            for (std::size_t i = 0; i < n; ++i)
                if (!linked(i, (i + 1) % n)) {
                    breakAt = i;
                    break;
                }
            if (breakAt == n) {
                std::vector<Vec2> ring;
                ring.reserve(n + 1);
                for (std::size_t i = 0; i < n; ++i)
                    ring.push_back(*points[i]);
                ring.push_back(*points[0]);
                front.segments.push_back(std::move(ring));
                out.push_back(std::move(front));
                continue;
            }
            start = (breakAt + 1) % n;
            cyclic = true;
        }
        std::vector<Vec2> current;
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t i = cyclic ? (start + k) % n : k;
            if (!points[i])
                continue;
            current.push_back(*points[i]);
            const bool last = k + 1 == n;
            if (last || !linked(i, (i + 1) % n)) {
                front.segments.push_back(std::move(current));
                current.clear();
            }
        }
        out.push_back(std::move(front));
    }
    return out;
}

namespace {

// Min-composites the time-to-go of one triangle onto the cell centres it covers: T is interpolated
// linearly with barycentric coordinates (the extremals carry T exactly at the vertices). Each
// rasteriser writes only the rows [rowBegin, rowEnd) of the shared values, so two can run at once.
class Rasteriser {
public:
    Rasteriser(const GridSpec& grid, std::vector<double>& values, int rowBegin, int rowEnd)
        : m_grid(grid), m_dx(grid.box.width() / grid.nx), m_dy(grid.box.height() / grid.ny), m_values(values),
          m_rowBegin(rowBegin), m_rowEnd(rowEnd)
    {
    }

    void triangle(const Vec2& p0, double t0, const Vec2& p1, double t1, const Vec2& p2, double t2)
    {
        const double area2 = (p1 - p0).x() * (p2 - p0).y() - (p1 - p0).y() * (p2 - p0).x();
        const double scale = (p1 - p0).squaredNorm() + (p2 - p0).squaredNorm();
        if (!(std::abs(area2) > 1e-14 * scale))
            return; // degenerate (e.g. two vertices at B)
        // Cell centres (i + ½, j + ½) inside the triangle's bounding box.
        const double x0 = std::min({p0.x(), p1.x(), p2.x()}), x1 = std::max({p0.x(), p1.x(), p2.x()});
        const double y0 = std::min({p0.y(), p1.y(), p2.y()}), y1 = std::max({p0.y(), p1.y(), p2.y()});
        const int iMin = std::max(0, static_cast<int>(std::ceil((x0 - m_grid.box.xMin) / m_dx - 0.5)));
        const int iMax = std::min(m_grid.nx - 1, static_cast<int>(std::floor((x1 - m_grid.box.xMin) / m_dx - 0.5)));
        const int jMin = std::max(m_rowBegin, static_cast<int>(std::ceil((y0 - m_grid.box.yMin) / m_dy - 0.5)));
        const int jMax = std::min(m_rowEnd - 1, static_cast<int>(std::floor((y1 - m_grid.box.yMin) / m_dy - 0.5)));
        if (iMin > iMax || jMin > jMax)
            return;
        const double inv = 1.0 / area2;
        const double eps = -1e-12; // closes cracks along shared edges
        for (int j = jMin; j <= jMax; ++j) {
            const double y = m_grid.box.yMin + (j + 0.5) * m_dy;
            for (int i = iMin; i <= iMax; ++i) {
                const double x = m_grid.box.xMin + (i + 0.5) * m_dx;
                const double l1 = ((x - p0.x()) * (p2.y() - p0.y()) - (y - p0.y()) * (p2.x() - p0.x())) * inv;
                const double l2 = ((p1.x() - p0.x()) * (y - p0.y()) - (p1.y() - p0.y()) * (x - p0.x())) * inv;
                const double l0 = 1.0 - l1 - l2;
                if (l0 < eps || l1 < eps || l2 < eps)
                    continue;
                const double t = l0 * t0 + l1 * t1 + l2 * t2;
                double& cell = m_values[static_cast<std::size_t>(j) * m_grid.nx + i];
                cell = std::min(cell, t);
            }
        }
    }

private:
    const GridSpec& m_grid;
    double m_dx, m_dy;
    std::vector<double>& m_values;
    int m_rowBegin, m_rowEnd;
};

} // namespace

TimeToGoMap timeToGoMap(const Scenario& scenario, const GridSpec& grid, const MapOptions& options)
{
    if (grid.nx < 1 || grid.nx > 4096 || grid.ny < 1 || grid.ny > 4096)
        refuse(C::MapGridSize);
    if (!grid.box.valid())
        refuse(C::MapGridBox);
    requireScenario(scenario);
    if (options.headings < 3 || options.headings > kMaxMembers)
        refuse(C::MapHeadings, kMaxMembers);
    if (options.samples < 2 || options.samples > kMaxSamples)
        refuse(C::MapSamples, kMaxSamples);
    if (static_cast<double>(options.headings) * options.samples > kMaxFamilyPoints)
        refuse(C::MapTooLarge);
    if (!(options.horizon >= 0.0) || !std::isfinite(options.horizon))
        refuse(C::MapHorizon);

    const Box& box = grid.box;
    const double diagonal = std::hypot(box.width(), box.height());
    TimeToGoMap out;
    out.grid = grid;
    // Automatic horizon: three times the time to cross the box at airspeed, measured from B to the
    // farthest corner when B lies outside the box (so that the far side is still reached).
    double horizon = options.horizon;
    if (horizon == 0.0) {
        double reach = diagonal;
        for (const Vec2& corner : {Vec2(box.xMin, box.yMin), Vec2(box.xMax, box.yMin), Vec2(box.xMin, box.yMax),
                                  Vec2(box.xMax, box.yMax)})
            reach = std::max(reach, (corner - scenario.target).norm());
        horizon = 3.0 * reach / scenario.airspeed;
    }
    out.horizon = horizon;
    out.values.assign(static_cast<std::size_t>(grid.nx) * grid.ny, kNaN);
    if (horizon == 0.0)
        return out;

    // The backward extremals from B, one per arrival heading, each stopped where it leaves the box
    // grown by three times its size on every side (optimal paths in strong winds make wide detours:
    // in the linear shear over [−5, 5]² some reach x = −15.4; farther out they are not followed),
    // and stretched to take in B, with a margin, when B lies outside.
    MemberRequest req;
    req.samples = options.samples;
    req.duration = horizon;
    const Vec2& b = scenario.target;
    req.bounds = Box{std::min(box.xMin - 3.0 * box.width(), b.x() - box.width()),
                     std::max(box.xMax + 3.0 * box.width(), b.x() + box.width()),
                     std::min(box.yMin - 3.0 * box.height(), b.y() - box.height()),
                     std::max(box.yMax + 3.0 * box.height(), b.y() + box.height())};
    const auto ray = [&](double heading, std::vector<PathSample>& path) {
        member(scenario, scenario.target, heading, -1.0, req, path);
    };
    const auto storage = [&](std::size_t count) {
        std::vector<std::vector<PathSample>> paths(count);
        for (auto& p : paths)
            p.reserve(static_cast<std::size_t>(req.samples));
        return paths;
    };

    // T(x) is the least time-to-go over the extremals through x. Between neighbouring extremals
    // i, i+1 and neighbouring samples k, k+1 the surface T is approximated by two linear triangles.
    // Triangles whose sides between members are long would smear T over regions no extremal visits,
    // so they are skipped; sides along a member may be longer (fast ground speed) but not arbitrarily.
    const double maxCross = 0.05 * diagonal;
    const double maxAlong = 0.25 * diagonal;

    std::vector<double> headings(static_cast<std::size_t>(options.headings));
    for (int i = 0; i < options.headings; ++i)
        headings[static_cast<std::size_t>(i)] = kTwoPi * i / options.headings;
    auto paths = storage(headings.size());
    detail::TaskPool& pool = detail::TaskPool::ofThisThread();
    auto done = pool.run(options.headings, [&](int i) {
        ray(headings[static_cast<std::size_t>(i)], paths[static_cast<std::size_t>(i)]);
    }, options.cancel);
    bool complete = detail::TaskPool::allRan(done);

    // Neighbours may diverge strongly (the extremals depend smoothly but steeply on β_B, e.g. where
    // the linear shear outruns the airship), leaving holes between them. Wherever two neighbours
    // separate by more than maxCross near the grid, the member with the mid heading is added, down
    // to 1/64 of the initial heading step and up to four times the initial number of members.
    const Box near{box.xMin - maxCross, box.xMax + maxCross, box.yMin - maxCross, box.yMax + maxCross};
    const auto separated = [&](const std::vector<PathSample>& a, const std::vector<PathSample>& b) {
        const std::size_t len = std::min(a.size(), b.size());
        for (std::size_t k = 1; k < len; ++k) {
            const Vec2 pa = a[k].position(), pb = b[k].position();
            if ((near.contains(pa) || near.contains(pb)) && (pa - pb).norm() > maxCross)
                return true;
        }
        return false;
    };
    const double finestStep = kTwoPi / options.headings / 64.0;
    const std::size_t budget = 4 * static_cast<std::size_t>(options.headings);
    while (complete && headings.size() < budget) {
        std::vector<std::size_t> split; // intervals (i, i+1) to halve, in heading order
        for (std::size_t i = 0; i < headings.size(); ++i) {
            const std::size_t j = (i + 1) % headings.size();
            const double step = j == 0 ? headings[0] + kTwoPi - headings[i] : headings[j] - headings[i];
            if (step > 1.5 * finestStep && separated(paths[i], paths[j]))
                split.push_back(i);
        }
        if (split.empty())
            break;
        split.resize(std::min(split.size(), budget - headings.size()));
        std::vector<double> added(split.size());
        auto addedPaths = storage(split.size());
        for (std::size_t m = 0; m < split.size(); ++m) {
            const std::size_t i = split[m], j = (i + 1) % headings.size();
            added[m] = 0.5 * (headings[i] + (j == 0 ? headings[0] + kTwoPi : headings[j]));
        }
        done = pool.run(static_cast<int>(split.size()), [&](int m) {
            ray(added[static_cast<std::size_t>(m)], addedPaths[static_cast<std::size_t>(m)]);
        }, options.cancel);
        complete = detail::TaskPool::allRan(done);
        std::vector<double> mergedHeadings;
        std::vector<std::vector<PathSample>> mergedPaths;
        mergedHeadings.reserve(headings.size() + split.size());
        mergedPaths.reserve(headings.size() + split.size());
        for (std::size_t i = 0, m = 0; i < headings.size(); ++i) {
            mergedHeadings.push_back(headings[i]);
            mergedPaths.push_back(std::move(paths[i]));
            if (m < split.size() && split[m] == i) {
                mergedHeadings.push_back(added[m]); // after the last member it lies past 2π: still in order
                mergedPaths.push_back(std::move(addedPaths[m]));
                ++m;
            }
        }
        headings = std::move(mergedHeadings);
        paths = std::move(mergedPaths);
    }
    const int n = static_cast<int>(headings.size());
    const int workers = pool.threads();
    std::vector<double> values(out.values.size(), std::numeric_limits<double>::infinity());
    std::atomic<bool> stopped{false};
    const auto rasterise = [&](int w) {
        Rasteriser r(grid, values, grid.ny * w / workers, grid.ny * (w + 1) / workers);
        for (int i = 0; i < n; ++i) {
            if (cancelled(options.cancel)) {
                stopped = true;
                return;
            }
            const auto& a = paths[static_cast<std::size_t>(i)];
            const auto& b = paths[static_cast<std::size_t>((i + 1) % n)];
            const std::size_t len = std::min(a.size(), b.size());
            for (std::size_t k = 0; k + 1 < len; ++k) {
                const Vec2 a0 = a[k].position(), a1 = a[k + 1].position();
                const Vec2 b0 = b[k].position(), b1 = b[k + 1].position();
                if ((a1 - a0).norm() > maxAlong || (b1 - b0).norm() > maxAlong)
                    continue;
                const bool near0 = (b0 - a0).norm() <= maxCross, near1 = (b1 - a1).norm() <= maxCross;
                if (near0 && near1 && (b1 - a0).norm() <= maxCross + maxAlong) {
                    r.triangle(a0, a[k].t, a1, a[k + 1].t, b1, b[k + 1].t);
                    r.triangle(a0, a[k].t, b1, b[k + 1].t, b0, b[k].t);
                }
            }
        }
    };
    if (complete) {
        pool.run(workers, rasterise); // one band of rows each
        complete = !stopped;
    }

    if (complete)
        for (std::size_t c = 0; c < out.values.size(); ++c)
            out.values[c] = std::isfinite(values[c]) ? values[c] : kNaN;
    out.complete = complete;
    return out;
}

} // namespace zermelo
