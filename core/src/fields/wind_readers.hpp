// The readers of the binary wind file formats and what they share (core/MATH.md § Winds from data).
#pragma once

#include "zermelo/fields/gridded_field.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace zermelo::detail {

/// The mean radius of the Earth (km), IUGG: the scale of the local plane of a longitude–latitude grid.
inline constexpr double kEarthRadius = 6371.0088;

/// A NetCDF file (CF conventions) read into a grid; throws DiagnosticError naming the file.
WindGrid readWindNetCdf(const std::string& path);

/// A GRIB file (edition 1 or 2, regular latitude–longitude grids) read into a grid; throws
/// DiagnosticError naming the file.
WindGrid readWindGrib(const std::string& path);

/// The factor from a speed unit as data files write it ("m s-1", "m/s", "km/h", "knots", …) to km/h.
std::optional<double> speedUnitFactor(std::string_view units);

/// One horizontal axis of a grid as read: the node coordinates in file order.
struct Axis {
    std::vector<double> values;
    bool degrees = false; ///< longitude or latitude (degrees), else km
};

/// Lays a grid's two axes onto the plane: km as they are; longitudes and latitudes by the local
/// equirectangular projection about the grid's centre (x = R cos φ0 (λ − λ0), y = R (φ − φ0)),
/// stated in grid.projection. Sets origin, spacing, nx, ny; `flipX`, `flipY` say whether the file's
/// order runs against increasing x, y. Throws for uneven or repeated coordinates.
void layAxes(WindGrid& grid, const Axis& x, const Axis& y, bool& flipX, bool& flipY);

/// Copies one component's values in file order (layer, row, column; rows along `y`) into `out` in
/// the grid's order, reversing the axes that run backwards.
void storeLayer(const double* values, const WindGrid& grid, std::size_t layer, bool flipX, bool flipY, std::vector<double>& out);

} // namespace zermelo::detail
