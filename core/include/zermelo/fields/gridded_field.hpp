/// Winds given on a regular grid (read from data files): w(x, y, t) by a tensor cubic spline in
/// space and linear interpolation between time layers (core/MATH.md § Winds from data).
#pragma once

#include "zermelo/fields/wind_field.hpp"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace zermelo {

/// The most grid nodes (x·y·t) a wind grid may hold: the memory limit of the data a wind file
/// brings (each node then costs about 16 bytes of spline coefficients).
inline constexpr std::size_t kMaxWindGridNodes = std::size_t{1} << 24;

/// The strongest wind component (km/h) a wind grid may hold, like the airspeed's kMaxAirspeed:
/// beyond it a file is absurd, and the splines' rounding (about 1e-16 of the largest value) would
/// no longer give back the calm nodes beside it.
inline constexpr double kMaxWindGridSpeed = 1e6;

/// The fewest nodes along x and along y: a cubic spline needs four.
inline constexpr int kMinWindGridNodes = 4;

/// A wind sampled on a regular grid: nx × ny nodes at origin + (i·spacing.x, j·spacing.y) (km),
/// one layer per time (h on the scenario's clock, strictly increasing; one layer: a stationary
/// wind). u and v in km/h, node (i, j) of layer k at index (k·ny + j)·nx + i.
struct WindGrid {
    std::string source;              ///< where it came from (a file name), for the messages
    Vec2 origin = Vec2::Zero();      ///< km: the node (0, 0)
    Vec2 spacing = Vec2::Ones();     ///< km: both positive
    int nx = 0, ny = 0;
    std::vector<double> times;       ///< h, strictly increasing, at least one
    std::vector<double> u, v;        ///< km/h, nx·ny·times.size() each, all finite
    std::string projection;          ///< how longitude and latitude became km ("" when the file was in km)

    std::size_t index(int i, int j, std::size_t k) const
    {
        return (k * static_cast<std::size_t>(ny) + static_cast<std::size_t>(j)) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
    }
    /// The last node's position (km).
    Vec2 corner() const { return origin + Vec2((nx - 1) * spacing.x(), (ny - 1) * spacing.y()); }
};

/// A WindGrid's problem, or std::nullopt: too few nodes along x or y, no time layer, times not
/// increasing, sizes that do not match, more than kMaxWindGridNodes, spacing not positive, a value
/// not finite or a component beyond ±kMaxWindGridSpeed. The messages name grid.source.
std::optional<Diagnostic> validateWindGrid(const WindGrid& grid);

/// The wind of a WindGrid. In space, each layer is the tensor product of cubic splines through
/// the nodes (C², with exact first and second derivatives; the end slopes taken from one-sided
/// differences of fourth order); in time, the layers are blended linearly (so ∂w/∂t is constant
/// between two layers). Outside the grid's extent, or outside its time layers when there are
/// several, the wind has no value (NaN): a path that leaves the data stops there, and the solver
/// says so, rather than extrapolating.
class GriddedWindField final : public WindField {
public:
    /// Throws DiagnosticError with validateWindGrid's problem.
    explicit GriddedWindField(const WindGrid& grid);
    /// The same, releasing each component's values as soon as its coefficients are made, so that
    /// a large grid is held about once, not twice.
    explicit GriddedWindField(WindGrid&& grid);

    Vec2 velocity(const Vec2& p, double t) const override;
    Mat2 jacobian(const Vec2& p, double t) const override;
    void velocityAndJacobian(const Vec2& p, double t, Vec2& w, Mat2& j) const override;
    void velocityJacobianCurvature(const Vec2& p, double t, Vec2& w, Mat2& j, WindCurvature& c) const override;
    Vec2 timeDerivative(const Vec2& p, double t) const override;
    bool stationary() const override { return m_times.size() == 1; }
    std::string name() const override; ///< "wind-file"
    ParameterMap parameters() const override { return {}; }

    /// The grid's extent in space (km).
    Box extent() const { return m_extent; }
    /// The first and the last layer's time (h); equal for a stationary wind.
    double firstTime() const { return m_times.front(); }
    double lastTime() const { return m_times.back(); }
    const std::string& source() const { return m_source; }
    const std::string& projection() const { return m_projection; }
    int nx() const { return m_nx; }
    int ny() const { return m_ny; }
    std::size_t layers() const { return m_times.size(); }
    /// True when (p, t) lies where the data give the wind.
    bool covers(const Vec2& p, double t) const;

    /// The same wind continued beyond the data, for the solver's search only: outside the extent
    /// the boundary cells' cubic polynomials go on, along coordinates drawn back by a C² map that
    /// never goes more than two cells past the edge (so the wind stays C² and bounded), and
    /// before the first layer or after the last the nearest layer holds. The solver searches this
    /// extension, whose extremals include every one that stays within the data, and then keeps
    /// only the routes that do (solve, core/MATH.md § Winds from data). Shares the coefficients.
    std::shared_ptr<const GriddedWindField> extended() const;
    /// True for the extension made by extended().
    bool isExtension() const { return m_extend; }

private:
    /// Where (p, t) falls: the cell's first coefficient, the local coordinates in [0, 1], the two
    /// layers and the weight of the second; false outside the data.
    struct Locus {
        std::size_t cell = 0; ///< index of the coefficient c(i − 1, j − 1) of the cell's layer 0 offset
        double s = 0.0, r = 0.0;
        double sx = 1.0, sxx = 0.0, ry = 1.0, ryy = 0.0; ///< the extension's map: φ' and φ'' in x and in y
        std::size_t k0 = 0, k1 = 0;
        double weight = 0.0;
    };
    bool locate(const Vec2& p, double t, Locus& at) const;
    void build(const WindGrid& grid, std::vector<double>* releaseU, std::vector<double>* releaseV);
    template <int Order>
    void evaluate(const Locus& at, Vec2& w, Mat2* j, WindCurvature* c) const;

    GriddedWindField() = default;

    bool m_extend = false;
    std::string m_source, m_projection;
    Vec2 m_origin, m_spacing;
    int m_nx = 0, m_ny = 0;
    std::size_t m_stride = 0; ///< coefficients per row: nx + 2
    std::size_t m_layerSize = 0; ///< coefficients per layer: (nx + 2)(ny + 2)
    std::vector<double> m_times;
    /// B-spline coefficients of u and of v, layer by layer (shared with the extension).
    std::shared_ptr<const std::vector<double>> m_cu, m_cv;
    Box m_extent;
};

/// The coefficients c_{-1} … c_n of the uniform cubic B-spline through f_0 … f_{n−1} (n ≥ 2, unit
/// spacing): f_i = (c_{i−1} + 4 c_i + c_{i+1})/6, with the end slopes from one-sided differences
/// (of fourth order where n ≥ 5). `out` gets n + 2 values. Exposed for the tests.
void cubicSplineCoefficients(const double* f, std::size_t stride, int n, double* out, std::size_t outStride);

/// cubicSplineCoefficients for `lines` lines at once, line l starting at f + l·lineStride (and
/// out + l·lineStride), its values `stride` apart (its coefficients `outStride` apart).
void cubicSplineLines(const double* f, std::size_t stride, std::size_t lineStride, std::size_t lines, int n, double* out,
                      std::size_t outStride);

} // namespace zermelo
