// Winds on a regular grid: tensor cubic B-splines in space, linear in time
// (core/MATH.md § Winds from data).
#include "zermelo/fields/gridded_field.hpp"

#include <algorithm>
#include <cmath>

namespace zermelo {

namespace {

using C = DiagnosticCode;

/// The slope at the first of n unit-spaced values f_0, f_s, f_2s, …: one-sided differences of the
/// highest order the values allow, up to the fourth (error O(h⁴) for n ≥ 5).
double endSlope(const double* f, std::ptrdiff_t s, int n)
{
    if (n >= 5)
        return (-25.0 * f[0] + 48.0 * f[s] - 36.0 * f[2 * s] + 16.0 * f[3 * s] - 3.0 * f[4 * s]) / 12.0;
    if (n == 4)
        return (-11.0 * f[0] + 18.0 * f[s] - 9.0 * f[2 * s] + 2.0 * f[3 * s]) / 6.0;
    if (n == 3)
        return (-3.0 * f[0] + 4.0 * f[s] - f[2 * s]) / 2.0;
    return f[s] - f[0];
}

/// The uniform cubic B-spline basis at s ∈ [0, 1] (the four coefficients c_{i−1} … c_{i+2} of the
/// cell [x_i, x_{i+1}]) and its first and second derivatives in s.
struct Basis {
    double b[4], d[4], dd[4];
    explicit Basis(double s)
    {
        const double s2 = s * s, s3 = s2 * s, m = 1.0 - s;
        b[0] = m * m * m / 6.0;
        b[1] = (3.0 * s3 - 6.0 * s2 + 4.0) / 6.0;
        b[2] = (-3.0 * s3 + 3.0 * s2 + 3.0 * s + 1.0) / 6.0;
        b[3] = s3 / 6.0;
        d[0] = -0.5 * m * m;
        d[1] = 0.5 * (3.0 * s2 - 4.0 * s);
        d[2] = 0.5 * (-3.0 * s2 + 2.0 * s + 1.0);
        d[3] = 0.5 * s2;
        dd[0] = m;
        dd[1] = 3.0 * s - 2.0;
        dd[2] = 1.0 - 3.0 * s;
        dd[3] = s;
    }
};

/// Where x falls among n nodes x0 + i·h: the cell i in [0, n − 2] and s in [0, 1]; false outside
/// [x0, x_{n−1}] (with a rounding allowance of 1e-9 of a cell). With `extend`, any finite x: beyond
/// an end, x is first drawn back by the C² map φ(x_e + d) = x_e + m·tanh(d/m) (m = kExtensionCells
/// cells; φ' = 1 and φ'' = 0 at the end), and `slope`, `bend` get φ' and φ'' (in cells), so the end
/// cell's polynomial goes on over at most m cells and the wind stays bounded and C².
constexpr double kExtensionCells = 2.0;

bool cellOf(double x, double x0, double h, int n, bool extend, int& i, double& s, double& slope, double& bend)
{
    double q = (x - x0) / h;
    constexpr double kSlack = 1e-9;
    slope = 1.0;
    bend = 0.0;
    if (extend) {
        if (!std::isfinite(q))
            return false;
        const double last = n - 1;
        const double d = q < 0.0 ? q : q > last ? q - last : 0.0;
        if (d != 0.0) {
            const double th = std::tanh(d / kExtensionCells), sech2 = 1.0 - th * th;
            q = (q < 0.0 ? 0.0 : last) + kExtensionCells * th;
            slope = sech2;
            bend = -2.0 * sech2 * th / kExtensionCells;
        }
        i = static_cast<int>(std::clamp(std::floor(q), 0.0, last - 1.0));
        s = q - i;
        return true;
    }
    if (!(q >= -kSlack && q <= (n - 1) + kSlack))
        return false;
    i = std::clamp(static_cast<int>(std::floor(q)), 0, n - 2);
    s = std::clamp(q - i, 0.0, 1.0);
    return true;
}

} // namespace

void cubicSplineCoefficients(const double* f, std::size_t stride, int n, double* out, std::size_t outStride)
{
    cubicSplineLines(f, stride, 1, 1, n, out, outStride);
}

void cubicSplineLines(const double* f, std::size_t stride, std::size_t lineStride, std::size_t lines, int n, double* out, std::size_t outStride)
{
    // Unknowns c_0 … c_{n−1} (out[1 … n]); rows: 4c_0 + 2c_1 = 6f_0 + 2f'_0, c_{i−1} + 4c_i + c_{i+1} = 6f_i,
    // 2c_{n−2} + 4c_{n−1} = 6f_{n−1} − 2f'_{n−1} (the ghosts c_{−1} = c_1 − 2f'_0, c_n = c_{n−2} + 2f'_{n−1}
    // eliminated). Diagonally dominant: Thomas' algorithm without pivoting, its factors shared by
    // every line, which are swept together element by element (adjacent lines: contiguous memory).
    const auto N = static_cast<std::size_t>(n);
    const auto sub = [&](std::size_t i) { return i == N - 1 ? 2.0 : 1.0; };
    const auto sup = [&](std::size_t i) { return i == 0 ? 2.0 : 1.0; };
    std::vector<double> diag(N), mult(N, 0.0);
    diag[0] = 4.0;
    for (std::size_t i = 1; i < N; ++i) {
        mult[i] = sub(i) / diag[i - 1];
        diag[i] = 4.0 - mult[i] * sup(i - 1);
    }
    const auto s = static_cast<std::ptrdiff_t>(stride);
    std::vector<double> slope0(lines), slope1(lines);
    for (std::size_t l = 0; l < lines; ++l) {
        const double* fl = f + l * lineStride;
        slope0[l] = endSlope(fl, s, n);
        slope1[l] = -endSlope(fl + (n - 1) * s, -s, n);
    }
    const auto o = [&](std::size_t i, std::size_t l) -> double& { return out[(i + 1) * outStride + l * lineStride]; };
    // Forward sweep into out[1 … n] (the right-hand sides as they are eliminated).
    for (std::size_t i = 0; i < N; ++i) {
        const double* fi = f + i * stride;
        for (std::size_t l = 0; l < lines; ++l) {
            double r = 6.0 * fi[l * lineStride];
            if (i == 0)
                r += 2.0 * slope0[l];
            if (i == N - 1)
                r -= 2.0 * slope1[l];
            o(i, l) = i == 0 ? r : r - mult[i] * o(i - 1, l);
        }
    }
    for (std::size_t l = 0; l < lines; ++l)
        o(N - 1, l) /= diag[N - 1];
    for (std::size_t i = N - 1; i-- > 0;)
        for (std::size_t l = 0; l < lines; ++l)
            o(i, l) = (o(i, l) - sup(i) * o(i + 1, l)) / diag[i];
    for (std::size_t l = 0; l < lines; ++l) {
        out[l * lineStride] = o(1, l) - 2.0 * slope0[l];
        out[(N + 1) * outStride + l * lineStride] = o(N - 2, l) + 2.0 * slope1[l];
    }
}

std::optional<Diagnostic> validateWindGrid(const WindGrid& g)
{
    if (g.nx < kMinWindGridNodes || g.ny < kMinWindGridNodes)
        return Diagnostic(C::WindGridTooFewNodes, {g.source, std::int64_t{kMinWindGridNodes}, std::int64_t{g.nx}, std::int64_t{g.ny}});
    if (g.times.empty())
        return Diagnostic(C::WindGridNoLayer, {g.source});
    const std::size_t nodes = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny) * g.times.size();
    if (nodes / g.times.size() / static_cast<std::size_t>(g.ny) != static_cast<std::size_t>(g.nx) || nodes > kMaxWindGridNodes)
        return Diagnostic(C::WindGridTooLarge, {g.source, static_cast<std::int64_t>(kMaxWindGridNodes)});
    if (g.u.size() != nodes || g.v.size() != nodes)
        return Diagnostic(C::WindGridSizes, {g.source});
    if (!isFinite(g.origin) || !isFinite(g.spacing) || !(g.spacing.x() > 0.0) || !(g.spacing.y() > 0.0) || !isFinite(g.corner()))
        return Diagnostic(C::WindGridSpacing, {g.source});
    for (std::size_t k = 0; k < g.times.size(); ++k)
        if (!std::isfinite(g.times[k]) || (k > 0 && !(g.times[k] > g.times[k - 1])))
            return Diagnostic(C::WindGridTimes, {g.source});
    for (std::size_t n = 0; n < nodes; ++n)
        if (!std::isfinite(g.u[n]) || !std::isfinite(g.v[n])) {
            const std::size_t i = n % static_cast<std::size_t>(g.nx), j = n / static_cast<std::size_t>(g.nx) % static_cast<std::size_t>(g.ny);
            const std::size_t k = n / (static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny));
            const Vec2 p = g.origin + Vec2(static_cast<double>(i) * g.spacing.x(), static_cast<double>(j) * g.spacing.y());
            return Diagnostic(C::WindGridHole, {g.source, p, g.times[k]});
        }
    for (std::size_t n = 0; n < nodes; ++n)
        if (std::abs(g.u[n]) > kMaxWindGridSpeed || std::abs(g.v[n]) > kMaxWindGridSpeed) {
            const std::size_t i = n % static_cast<std::size_t>(g.nx), j = n / static_cast<std::size_t>(g.nx) % static_cast<std::size_t>(g.ny);
            const std::size_t k = n / (static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny));
            const Vec2 p = g.origin + Vec2(static_cast<double>(i) * g.spacing.x(), static_cast<double>(j) * g.spacing.y());
            return Diagnostic(C::WindGridTooStrong, {g.source, p, g.times[k], std::max(std::abs(g.u[n]), std::abs(g.v[n])), kMaxWindGridSpeed});
        }
    return std::nullopt;
}

GriddedWindField::GriddedWindField(const WindGrid& grid) { build(grid, nullptr, nullptr); }

GriddedWindField::GriddedWindField(WindGrid&& grid) { build(grid, &grid.u, &grid.v); }

void GriddedWindField::build(const WindGrid& grid, std::vector<double>* releaseU, std::vector<double>* releaseV)
{
    if (auto problem = validateWindGrid(grid))
        throw DiagnosticError(*problem);
    m_source = grid.source;
    m_projection = grid.projection;
    m_origin = grid.origin;
    m_spacing = grid.spacing;
    m_nx = grid.nx;
    m_ny = grid.ny;
    m_times = grid.times;
    m_stride = static_cast<std::size_t>(m_nx) + 2;
    m_layerSize = m_stride * (static_cast<std::size_t>(m_ny) + 2);
    const Vec2 last = grid.corner();
    m_extent = Box{m_origin.x(), last.x(), m_origin.y(), last.y()};
    // Along x row by row into a (nx + 2) × ny array, then along y column by column (the ghost
    // columns too): the tensor product of the two one-dimensional interpolations.
    const auto fill = [&](const std::vector<double>& values) {
        auto made = std::make_shared<std::vector<double>>(m_layerSize * m_times.size(), 0.0);
        std::vector<double>& coeffs = *made;
        std::vector<double> rows(m_stride * static_cast<std::size_t>(m_ny));
        for (std::size_t k = 0; k < m_times.size(); ++k) {
            for (int j = 0; j < m_ny; ++j)
                cubicSplineCoefficients(&values[grid.index(0, j, k)], 1, m_nx, &rows[static_cast<std::size_t>(j) * m_stride], 1);
            cubicSplineLines(rows.data(), m_stride, 1, m_stride, m_ny, &coeffs[k * m_layerSize], m_stride);
        }
        return std::shared_ptr<const std::vector<double>>(std::move(made));
    };
    m_cu = fill(grid.u);
    if (releaseU)
        std::vector<double>().swap(*releaseU);
    m_cv = fill(grid.v);
    if (releaseV)
        std::vector<double>().swap(*releaseV);
}

std::string GriddedWindField::name() const { return "wind-file"; }

std::shared_ptr<const GriddedWindField> GriddedWindField::extended() const
{
    auto ext = std::shared_ptr<GriddedWindField>(new GriddedWindField());
    *ext = *this;
    ext->m_extend = true;
    return ext;
}

bool GriddedWindField::locate(const Vec2& p, double t, Locus& at) const
{
    int i = 0, j = 0;
    if (!cellOf(p.x(), m_origin.x(), m_spacing.x(), m_nx, m_extend, i, at.s, at.sx, at.sxx)
        || !cellOf(p.y(), m_origin.y(), m_spacing.y(), m_ny, m_extend, j, at.r, at.ry, at.ryy))
        return false;
    at.cell = static_cast<std::size_t>(j) * m_stride + static_cast<std::size_t>(i);
    if (m_times.size() == 1) {
        at.k0 = at.k1 = 0;
        at.weight = 0.0;
        return true;
    }
    if (m_extend && std::isfinite(t))
        t = std::clamp(t, m_times.front(), m_times.back());
    if (!(t >= m_times.front() && t <= m_times.back()))
        return false;
    const auto upper = std::upper_bound(m_times.begin(), m_times.end(), t);
    at.k1 = std::min(static_cast<std::size_t>(upper - m_times.begin()), m_times.size() - 1);
    at.k0 = at.k1 - 1;
    at.weight = (t - m_times[at.k0]) / (m_times[at.k1] - m_times[at.k0]);
    return true;
}

bool GriddedWindField::covers(const Vec2& p, double t) const
{
    Locus at;
    return locate(p, t, at);
}

template <int Order>
void GriddedWindField::evaluate(const Locus& at, Vec2& w, Mat2* jac, WindCurvature* curv) const
{
    const Basis bx(at.s), by(at.r);
    const double hx = 1.0 / m_spacing.x(), hy = 1.0 / m_spacing.y();
    // Per component: value, d/dx, d/dy, d²/dx², d²/dxdy, d²/dy².
    double out[2][6] = {};
    const auto accumulate = [&](const std::vector<double>& coeffs, std::size_t layer, double weight, double* o) {
        const double* c = &coeffs[layer * m_layerSize + at.cell];
        for (int b = 0; b < 4; ++b) {
            const double* row = c + static_cast<std::size_t>(b) * m_stride;
            double v = 0.0, vx = 0.0, vxx = 0.0;
            for (int a = 0; a < 4; ++a) {
                v += row[a] * bx.b[a];
                if constexpr (Order >= 1)
                    vx += row[a] * bx.d[a];
                if constexpr (Order >= 2)
                    vxx += row[a] * bx.dd[a];
            }
            o[0] += weight * v * by.b[b];
            if constexpr (Order >= 1) {
                o[1] += weight * vx * by.b[b];
                o[2] += weight * v * by.d[b];
            }
            if constexpr (Order >= 2) {
                o[3] += weight * vxx * by.b[b];
                o[4] += weight * vx * by.d[b];
                o[5] += weight * v * by.dd[b];
            }
        }
    };
    const bool blend = at.k1 != at.k0;
    accumulate(*m_cu, at.k0, blend ? 1.0 - at.weight : 1.0, out[0]);
    accumulate(*m_cv, at.k0, blend ? 1.0 - at.weight : 1.0, out[1]);
    if (blend) {
        accumulate(*m_cu, at.k1, at.weight, out[0]);
        accumulate(*m_cv, at.k1, at.weight, out[1]);
    }
    w = Vec2(out[0][0], out[1][0]);
    // The chain rule through the extension's map (sx = φ', sxx = φ'' in cells; 1 and 0 inside).
    const double gx = at.sx * hx, gy = at.ry * hy;
    if constexpr (Order >= 1)
        *jac << out[0][1] * gx, out[0][2] * gy, out[1][1] * gx, out[1][2] * gy;
    if constexpr (Order >= 2) {
        const double bx2 = at.sxx * hx * hx, by2 = at.ryy * hy * hy;
        curv->uxx = out[0][3] * gx * gx + out[0][1] * bx2;
        curv->uxy = out[0][4] * gx * gy;
        curv->uyy = out[0][5] * gy * gy + out[0][2] * by2;
        curv->vxx = out[1][3] * gx * gx + out[1][1] * bx2;
        curv->vxy = out[1][4] * gx * gy;
        curv->vyy = out[1][5] * gy * gy + out[1][2] * by2;
    }
}

Vec2 GriddedWindField::velocity(const Vec2& p, double t) const
{
    Locus at;
    if (!locate(p, t, at))
        return Vec2(kNaN, kNaN);
    Vec2 w;
    evaluate<0>(at, w, nullptr, nullptr);
    return w;
}

void GriddedWindField::velocityAndJacobian(const Vec2& p, double t, Vec2& w, Mat2& j) const
{
    Locus at;
    if (!locate(p, t, at)) {
        w = Vec2(kNaN, kNaN);
        j.setConstant(kNaN);
        return;
    }
    evaluate<1>(at, w, &j, nullptr);
}

Mat2 GriddedWindField::jacobian(const Vec2& p, double t) const
{
    Vec2 w;
    Mat2 j;
    velocityAndJacobian(p, t, w, j);
    return j;
}

void GriddedWindField::velocityJacobianCurvature(const Vec2& p, double t, Vec2& w, Mat2& j, WindCurvature& c) const
{
    Locus at;
    if (!locate(p, t, at)) {
        w = Vec2(kNaN, kNaN);
        j.setConstant(kNaN);
        c = {kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
        return;
    }
    evaluate<2>(at, w, &j, &c);
}

Vec2 GriddedWindField::timeDerivative(const Vec2& p, double t) const
{
    if (stationary() || (m_extend && !(t > m_times.front() && t < m_times.back())))
        return Vec2::Zero(); // the extension holds the first and the last layer
    Locus at;
    if (!locate(p, t, at))
        return Vec2(kNaN, kNaN);
    // Between layers k0 and k1 the wind is (1 − θ) w_k0 + θ w_k1 with θ linear in t.
    Locus first = at, second = at;
    first.k1 = first.k0;
    second.k0 = second.k1;
    Vec2 w0, w1;
    evaluate<0>(first, w0, nullptr, nullptr);
    evaluate<0>(second, w1, nullptr, nullptr);
    return (w1 - w0) / (m_times[at.k1] - m_times[at.k0]);
}

} // namespace zermelo
