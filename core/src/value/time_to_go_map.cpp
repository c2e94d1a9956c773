// The time-to-go map: the backward extremals from B (or the extremals from A), refined where
// neighbours diverge, rasterised as linear triangles with the least time kept, in passes of shrinking
// horizon near the origin; its error estimated from a coarser fan; and its isochrones.
#include "zermelo/value/time_to_go_map.hpp"

#include "flights/family_member.hpp"
#include "numerics/task_pool.hpp"
#include "zermelo/value/grid_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace zermelo {

namespace {

using C = DiagnosticCode;
using Path = std::vector<PathSample>;

constexpr int kMaxHeadings = 100000;
constexpr int kMaxSamples = 100000;
constexpr double kMaxMapPoints = 5e7; // headings × samples

void requireInput(const Scenario& scenario, const GridSpec& grid, const MapOptions& options)
{
    const auto refuse = [](Diagnostic d) { throw DiagnosticError(std::move(d)); };
    if (grid.nx < 1 || grid.nx > kMaxMapGridSide || grid.ny < 1 || grid.ny > kMaxMapGridSide)
        refuse(Diagnostic(C::MapGridSize, {std::int64_t{kMaxMapGridSide}}));
    if (!grid.box.valid())
        refuse(Diagnostic(C::MapGridBox));
    // The time from A departing at scenario.depart is a function of the place in a wind that
    // changes with time too (its fan's first arrivals); the time to go to B is not (it depends on
    // when the airship is at the place: core/MATH.md § The grid in time).
    if (options.direction == MapDirection::FromStart) {
        if (auto problem = validateScenario(scenario))
            refuse(std::move(*problem));
    } else {
        detail::requireScenario(scenario);
    }
    if (options.headings < 3 || options.headings > kMaxHeadings)
        refuse(Diagnostic(C::MapHeadings, {std::int64_t{kMaxHeadings}}));
    if (options.samples < 2 || options.samples > kMaxSamples)
        refuse(Diagnostic(C::MapSamples, {std::int64_t{kMaxSamples}}));
    if (static_cast<double>(options.headings) * options.samples > kMaxMapPoints)
        refuse(Diagnostic(C::MapTooLarge));
    if (!(options.horizon >= 0.0) || !std::isfinite(options.horizon))
        refuse(Diagnostic(C::MapHorizon));
}

/// Three times the time to cross the box at airspeed, measured from the fan's origin (B, or A) to
/// the farthest corner when it lies outside the box (so that the far side is still reached).
double automaticHorizon(const Box& box, const Vec2& target, double airspeed)
{
    double reach = std::hypot(box.width(), box.height());
    for (const Vec2& corner : {Vec2(box.xMin, box.yMin), Vec2(box.xMax, box.yMin), Vec2(box.xMin, box.yMax),
                              Vec2(box.xMax, box.yMax)})
        reach = std::max(reach, (corner - target).norm());
    return 3.0 * reach / airspeed;
}

/// The backward extremals from B, one per arrival heading, each stopped where it leaves the box
/// grown by three times its size on every side (optimal paths in strong winds make wide detours:
/// in the linear shear over [−5, 5]² some reach x = −15.4; farther out they are not followed),
/// and stretched to take in B, with a margin, when B lies outside.
detail::MemberRequest rayRequest(const Box& box, const Vec2& b, int samples, double horizon)
{
    detail::MemberRequest req;
    req.samples = samples;
    req.duration = horizon;
    req.bounds = Box{std::min(box.xMin - 3.0 * box.width(), b.x() - box.width()),
                     std::max(box.xMax + 3.0 * box.width(), b.x() + box.width()),
                     std::min(box.yMin - 3.0 * box.height(), b.y() - box.height()),
                     std::max(box.yMax + 3.0 * box.height(), b.y() + box.height())};
    return req;
}

/// The rays of the map in heading order (a heading after the last may lie past 2π).
struct Rays {
    std::vector<double> headings;
    std::vector<Path> paths;
};

/// Computes the rays of these headings on the pool; false when cancelled.
class RayCaster {
public:
    RayCaster(const Scenario& scenario, const Vec2& origin, double direction, const detail::MemberRequest& req,
              detail::TaskPool& pool, const std::atomic<bool>* cancel)
        : m_scenario(scenario), m_origin(origin), m_direction(direction), m_req(req), m_pool(pool), m_cancel(cancel)
    {
    }

    bool cast(const std::vector<double>& headings, std::vector<Path>& paths) const
    {
        // Reserved on this thread, not in the workers (see the families).
        paths.assign(headings.size(), Path());
        for (auto& p : paths)
            p.reserve(static_cast<std::size_t>(m_req.samples));
        const auto done = m_pool.run(static_cast<int>(headings.size()), [&](int i) {
            const auto k = static_cast<std::size_t>(i);
            detail::sampleMember(m_scenario, m_origin, headings[k], m_direction, m_req, paths[k]);
        }, m_cancel);
        return detail::TaskPool::allRan(done);
    }

private:
    const Scenario& m_scenario;
    Vec2 m_origin;
    double m_direction;
    const detail::MemberRequest& m_req;
    detail::TaskPool& m_pool;
    const std::atomic<bool>* m_cancel;
};

/// Two neighbouring rays separate by more than maxCross somewhere near the grid.
bool separated(const Path& a, const Path& b, const Box& near, double maxCross)
{
    const std::size_t len = std::min(a.size(), b.size());
    for (std::size_t k = 1; k < len; ++k) {
        const Vec2 pa = a[k].position(), pb = b[k].position();
        if ((near.contains(pa) || near.contains(pb)) && (pa - pb).norm() > maxCross)
            return true;
    }
    return false;
}

/// The intervals (i, i+1) to halve, in heading order: wider than 1.5 finest steps, and separated.
std::vector<std::size_t> intervalsToSplit(const Rays& rays, double finestStep, const Box& near, double maxCross)
{
    std::vector<std::size_t> split;
    const std::size_t n = rays.headings.size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        const double step = j == 0 ? rays.headings[0] + kTwoPi - rays.headings[i] : rays.headings[j] - rays.headings[i];
        if (step > 1.5 * finestStep && separated(rays.paths[i], rays.paths[j], near, maxCross))
            split.push_back(i);
    }
    return split;
}

/// The rays with the added ones inserted after the interval each halves.
Rays merged(Rays rays, const std::vector<std::size_t>& split, std::vector<double>& added, std::vector<Path>& addedPaths)
{
    Rays out;
    out.headings.reserve(rays.headings.size() + split.size());
    out.paths.reserve(rays.headings.size() + split.size());
    for (std::size_t i = 0, m = 0; i < rays.headings.size(); ++i) {
        out.headings.push_back(rays.headings[i]);
        out.paths.push_back(std::move(rays.paths[i]));
        if (m < split.size() && split[m] == i) {
            out.headings.push_back(added[m]); // after the last member it lies past 2π: still in order
            out.paths.push_back(std::move(addedPaths[m]));
            ++m;
        }
    }
    return out;
}

/// Neighbours may diverge strongly (the extremals depend smoothly but steeply on β_B, e.g. where
/// the linear shear outruns the airship), leaving holes between them. Wherever two neighbours
/// separate by more than maxCross near the grid, the member with the mid heading is added, down
/// to 1/64 of the initial heading step and up to four times the initial number of members.
/// False when cancelled.
bool refine(Rays& rays, const RayCaster& caster, int initialHeadings, const Box& box, double maxCross)
{
    const Box near{box.xMin - maxCross, box.xMax + maxCross, box.yMin - maxCross, box.yMax + maxCross};
    const double finestStep = kTwoPi / initialHeadings / 64.0;
    const std::size_t budget = 4 * static_cast<std::size_t>(initialHeadings);
    while (rays.headings.size() < budget) {
        std::vector<std::size_t> split = intervalsToSplit(rays, finestStep, near, maxCross);
        if (split.empty())
            return true;
        split.resize(std::min(split.size(), budget - rays.headings.size()));
        std::vector<double> added(split.size());
        for (std::size_t m = 0; m < split.size(); ++m) {
            const std::size_t i = split[m], j = (i + 1) % rays.headings.size();
            added[m] = 0.5 * (rays.headings[i] + (j == 0 ? rays.headings[0] + kTwoPi : rays.headings[j]));
        }
        std::vector<Path> addedPaths;
        const bool complete = caster.cast(added, addedPaths);
        rays = merged(std::move(rays), split, added, addedPaths);
        if (!complete)
            return false;
    }
    return true;
}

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

    /// T(x) is the least time-to-go over the extremals through x. Between neighbouring rays a, b
    /// and neighbouring samples k, k+1 the surface T is approximated by two linear triangles.
    /// Triangles whose sides between members are long would smear T over regions no extremal
    /// visits, so they are skipped; sides along a member may be longer (fast ground speed) but
    /// not arbitrarily.
    void band(const Path& a, const Path& b, double maxCross, double maxAlong)
    {
        const std::size_t len = std::min(a.size(), b.size());
        for (std::size_t k = 0; k + 1 < len; ++k) {
            const Vec2 a0 = a[k].position(), a1 = a[k + 1].position();
            const Vec2 b0 = b[k].position(), b1 = b[k + 1].position();
            if ((a1 - a0).norm() > maxAlong || (b1 - b0).norm() > maxAlong)
                continue;
            const bool near0 = (b0 - a0).norm() <= maxCross, near1 = (b1 - a1).norm() <= maxCross;
            if (near0 && near1 && (b1 - a0).norm() <= maxCross + maxAlong) {
                triangle(a0, a[k].t, a1, a[k + 1].t, b1, b[k + 1].t);
                triangle(a0, a[k].t, b1, b[k + 1].t, b0, b[k].t);
            }
        }
    }

private:
    const GridSpec& m_grid;
    double m_dx, m_dy;
    std::vector<double>& m_values;
    int m_rowBegin, m_rowEnd;
};

/// The least time over the rays' triangles at every cell centre (+∞ where none covers it), one
/// band of rows per worker; false when cancelled.
bool rasterise(const Rays& rays, const GridSpec& grid, detail::TaskPool& pool, double maxCross, double maxAlong,
               const std::atomic<bool>* cancel, std::vector<double>& values)
{
    const int n = static_cast<int>(rays.paths.size());
    const int workers = pool.threads();
    values.assign(static_cast<std::size_t>(grid.nx) * grid.ny, std::numeric_limits<double>::infinity());
    std::atomic<bool> stopped{false};
    pool.run(workers, [&](int w) {
        Rasteriser r(grid, values, grid.ny * w / workers, grid.ny * (w + 1) / workers);
        for (int i = 0; i < n; ++i) {
            if (detail::cancelledFlag(cancel)) {
                stopped = true;
                return;
            }
            r.band(rays.paths[static_cast<std::size_t>(i)], rays.paths[static_cast<std::size_t>((i + 1) % n)],
                   maxCross, maxAlong);
        }
    });
    return !stopped;
}

} // namespace

namespace {

/// Where the map's fan starts: B for the time to go, A for the time from A.
Vec2 fanOrigin(const Scenario& scenario, const MapOptions& options)
{
    return options.direction == MapDirection::FromStart ? scenario.start : scenario.target;
}

/// One fan from the origin over `horizon`, rasterised: the least time at every cell centre (+∞
/// where no triangle covers it); false when cancelled.
bool fanValues(const Scenario& scenario, const GridSpec& grid, const MapOptions& options, int headings, int samples,
               double horizon, double coarseness, std::vector<double>& values)
{
    const Box& box = grid.box;
    const Vec2 origin = fanOrigin(scenario, options);
    const bool forward = options.direction == MapDirection::FromStart;
    const double diagonal = std::hypot(box.width(), box.height());
    const double maxCross = 0.05 * coarseness * diagonal, maxAlong = 0.25 * diagonal;
    detail::MemberRequest req = rayRequest(box, origin, samples, horizon);
    if (forward)
        req.clock = scenario.depart; // the rays leave A at the departure (ToTarget: a stationary wind)
    detail::TaskPool& pool = detail::TaskPool::ofThisThread();
    const RayCaster caster(scenario, origin, forward ? 1.0 : -1.0, req, pool, options.cancel);

    Rays rays;
    rays.headings.resize(static_cast<std::size_t>(headings));
    for (int i = 0; i < headings; ++i)
        rays.headings[static_cast<std::size_t>(i)] = kTwoPi * i / headings;
    bool complete = caster.cast(rays.headings, rays.paths);
    complete = complete && refine(rays, caster, headings, box, 0.4 * maxCross);
    return complete && rasterise(rays, grid, pool, maxCross, maxAlong, options.cancel, values);
}

/// Each cell's error, estimated from the fan sampled half as finely (half the headings and samples,
/// its refinement stopping where neighbours part by twice as much, so that where the fan was
/// refined the two differ too): twice the largest difference
/// between the two in the cell and its eight neighbours (two second-order interpolations can agree
/// by chance at one cell, hardly over nine; for a second-order scheme the difference is three
/// times the finer one's error), and never below 1e-5 of the time (the rays' integration and the
/// parts of the error the two share). An estimate, not a proof. NaN where the cell has no value,
/// or none of the nine has both.
std::vector<double> estimatedError(const GridSpec& grid, const std::vector<double>& fine, const std::vector<double>& coarse)
{
    const auto index = [&](int i, int j) { return static_cast<std::size_t>(j) * grid.nx + i; };
    std::vector<double> error(fine.size(), kNaN);
    for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i) {
            const double t = fine[index(i, j)];
            if (!std::isfinite(t))
                continue;
            double worst = -1.0;
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di) {
                    const int a = i + di, b = j + dj;
                    if (a < 0 || b < 0 || a >= grid.nx || b >= grid.ny)
                        continue;
                    const double f = fine[index(a, b)], c = coarse[index(a, b)];
                    if (std::isfinite(f) && std::isfinite(c))
                        worst = std::max(worst, std::abs(f - c));
                }
            if (worst >= 0.0)
                error[index(i, j)] = std::max(2.0 * worst, 1e-5 * t);
        }
    return error;
}

/// The passes of the map, the horizon shrinking eightfold from one to the next while it still
/// spans more than a few cells' crossing: each finer pass gives the cells it reaches in less than
/// 90 % of its horizon (away from its far edge, where its triangles end). False when cancelled.
bool layeredValues(const Scenario& scenario, const GridSpec& grid, const MapOptions& options, int headings, int samples,
                   double horizon, double coarseness, std::vector<double>& values)
{
    if (!fanValues(scenario, grid, options, headings, samples, horizon, coarseness, values))
        return false;
    const double cell = std::max(grid.box.width() / grid.nx, grid.box.height() / grid.ny);
    std::vector<double> finer;
    for (double h = horizon / 8.0; h * scenario.airspeed > 4.0 * cell; h /= 8.0) {
        if (!fanValues(scenario, grid, options, headings, samples, h, coarseness, finer))
            return false;
        for (std::size_t c = 0; c < values.size(); ++c)
            if (finer[c] < 0.9 * h)
                values[c] = finer[c];
    }
    return true;
}

} // namespace

namespace {

/// The map among no-fly zones: the free extremals of the fan do not know the zones, so the map is
/// the grid solver's (gridMap), whose segments avoid them; its error column is the grid's stated
/// resolution per cell. Values past the horizon are dropped as the fan's are.
TimeToGoMap zonedMap(const Scenario& scenario, const GridSpec& grid, const MapOptions& options, double horizon)
{
    GridSolverOptions solver;
    solver.cancel = options.cancel;
    const GridDirection direction = options.direction == MapDirection::FromStart ? GridDirection::FromStart : GridDirection::ToTarget;
    TimeToGoMap out = gridMap(scenario, grid, direction, solver, options.estimateError);
    out.horizon = horizon;
    for (std::size_t c = 0; c < out.values.size(); ++c)
        if (!(out.values[c] <= horizon)) {
            out.values[c] = kNaN;
            if (!out.error.empty())
                out.error[c] = kNaN;
        }
    if (options.estimateError && out.error.empty())
        out.error.assign(out.values.size(), kNaN);
    return out;
}

} // namespace

TimeToGoMap timeToGoMap(const Scenario& scenario, const GridSpec& grid, const MapOptions& options)
{
    requireInput(scenario, grid, options);
    if (!scenario.obstacles.empty())
        return zonedMap(scenario, grid, options,
                        options.horizon == 0.0 ? automaticHorizon(grid.box, fanOrigin(scenario, options), scenario.airspeed)
                                               : options.horizon);
    TimeToGoMap out;
    out.grid = grid;
    out.horizon = options.horizon == 0.0 ? automaticHorizon(grid.box, fanOrigin(scenario, options), scenario.airspeed)
                                         : options.horizon;
    const std::size_t cells = static_cast<std::size_t>(grid.nx) * grid.ny;
    out.values.assign(cells, kNaN);
    if (options.estimateError)
        out.error.assign(cells, kNaN);
    if (out.horizon == 0.0)
        return out;

    std::vector<double> values, coarse;
    bool complete = layeredValues(scenario, grid, options, options.headings, options.samples, out.horizon, 1.0, values);
    if (complete && options.estimateError)
        complete = layeredValues(scenario, grid, options, std::max(3, options.headings / 2), std::max(2, options.samples / 2),
                                 out.horizon, 2.0, coarse);
    if (!complete) {
        out.complete = false;
        return out;
    }
    for (std::size_t c = 0; c < cells; ++c)
        if (std::isfinite(values[c]))
            out.values[c] = values[c];
    if (options.estimateError)
        out.error = estimatedError(grid, out.values, coarse);
    return out;
}

Isoline isolineOnCells(const std::vector<double>& values, const GridSpec& grid, double level)
{
    const Vec2 first = grid.cellCentre(0, 0);
    return isoline(values, grid.nx, grid.ny, first.x(), first.y(), grid.box.width() / grid.nx,
                   grid.box.height() / grid.ny, level);
}

std::vector<Isoline> isochrones(const TimeToGoMap& map, int count, const std::atomic<bool>* cancel)
{
    double maxValue = 0.0;
    for (double v : map.values)
        if (std::isfinite(v))
            maxValue = std::max(maxValue, v);
    std::vector<Isoline> out;
    for (double level : niceLevels(maxValue, count)) {
        if (detail::cancelledFlag(cancel))
            break;
        out.push_back(isolineOnCells(map.values, map.grid, level));
    }
    return out;
}

} // namespace zermelo
