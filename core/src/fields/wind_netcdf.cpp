// NetCDF wind files with the CF conventions, through the NetCDF C library
// (core/MATH.md § Winds from data; README "Wind files").
#include "fields/wind_readers.hpp"

#include <netcdf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace zermelo::detail {

namespace {

using C = DiagnosticCode;

[[noreturn]] void refuse(C code, std::vector<DiagnosticArg> args) { throw DiagnosticError(Diagnostic(code, std::move(args))); }

/// Closes the file on every way out.
class NcFile {
public:
    explicit NcFile(const std::string& path) : m_path(path)
    {
        check(nc_open(path.c_str(), NC_NOWRITE, &m_id));
        m_open = true;
    }
    ~NcFile()
    {
        if (m_open)
            nc_close(m_id);
    }
    NcFile(const NcFile&) = delete;
    NcFile& operator=(const NcFile&) = delete;
    int id() const { return m_id; }
    void check(int status) const
    {
        if (status != NC_NOERR)
            refuse(C::WindNcError, {m_path, std::string(nc_strerror(status))});
    }

private:
    std::string m_path;
    int m_id = -1;
    bool m_open = false;
};

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c); });
    return s;
}

/// A text attribute of a variable, or "" when it has none (or one that is not text).
std::string textAttribute(int nc, int var, const char* name)
{
    nc_type type = NC_NAT;
    std::size_t length = 0;
    if (nc_inq_att(nc, var, name, &type, &length) != NC_NOERR || type != NC_CHAR || length > 4096)
        return {};
    std::string s(length, '\0');
    if (nc_get_att_text(nc, var, name, s.data()) != NC_NOERR)
        return {};
    s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
    while (!s.empty() && (s.back() == ' '))
        s.pop_back();
    return s;
}

/// A numeric attribute's first value.
std::optional<double> numberAttribute(int nc, int var, const char* name)
{
    nc_type type = NC_NAT;
    std::size_t length = 0;
    if (nc_inq_att(nc, var, name, &type, &length) != NC_NOERR || type == NC_CHAR || type == NC_STRING || length < 1 || length > 64)
        return std::nullopt;
    std::array<double, 64> v{};
    if (nc_get_att_double(nc, var, name, v.data()) != NC_NOERR)
        return std::nullopt;
    return v[0];
}

std::string variableName(int nc, int var)
{
    std::array<char, NC_MAX_NAME + 1> name{};
    nc_inq_varname(nc, var, name.data());
    return name.data();
}

std::string dimensionName(int nc, int dim)
{
    std::array<char, NC_MAX_NAME + 1> name{};
    nc_inq_dimname(nc, dim, name.data());
    return name.data();
}

/// The pairs of CF standard names (and then of plain names) that make a wind, in order of preference.
constexpr std::array<std::array<const char*, 2>, 5> kStandardPairs{{
    {"eastward_wind", "northward_wind"},
    {"x_wind", "y_wind"},
    {"eastward_sea_water_velocity", "northward_sea_water_velocity"},
    {"sea_water_x_velocity", "sea_water_y_velocity"},
    {"surface_eastward_sea_water_velocity", "surface_northward_sea_water_velocity"},
}};
constexpr std::array<std::array<const char*, 2>, 6> kNamePairs{{
    {"u", "v"}, {"u10", "v10"}, {"uwnd", "vwnd"}, {"water_u", "water_v"}, {"uo", "vo"}, {"ugrd10m", "vgrd10m"},
}};

/// The variable ids of u and v: by standard_name first, then by name (case-insensitive).
std::pair<int, int> windVariables(int nc, const std::string& path)
{
    int count = 0;
    nc_inq_nvars(nc, &count);
    const auto find = [&](const char* wanted, bool byStandardName) {
        for (int v = 0; v < count; ++v) {
            const std::string s = byStandardName ? textAttribute(nc, v, "standard_name") : lower(variableName(nc, v));
            if (s == wanted)
                return v;
        }
        return -1;
    };
    for (const auto& pair : kStandardPairs)
        if (const int u = find(pair[0], true), v = find(pair[1], true); u >= 0 && v >= 0)
            return {u, v};
    for (const auto& pair : kNamePairs)
        if (const int u = find(pair[0], false), v = find(pair[1], false); u >= 0 && v >= 0)
            return {u, v};
    refuse(C::WindNcNoWind, {path});
}

enum class Role { X, Y, T, Other };

/// What a dimension is, from its coordinate variable (a variable of the same name) or its name.
Role roleOf(int nc, int dim, int& coordinate)
{
    const std::string name = dimensionName(nc, dim);
    coordinate = -1;
    if (nc_inq_varid(nc, name.c_str(), &coordinate) != NC_NOERR)
        coordinate = -1;
    std::string axis, standard, units;
    if (coordinate >= 0) {
        axis = lower(textAttribute(nc, coordinate, "axis"));
        standard = lower(textAttribute(nc, coordinate, "standard_name"));
        units = lower(textAttribute(nc, coordinate, "units"));
    }
    const std::string n = lower(name);
    if (axis == "t" || standard == "time" || units.find(" since ") != std::string::npos || n == "time" || n == "t")
        return Role::T;
    const bool east = units.rfind("degree", 0) == 0 && (units.find("east") != std::string::npos || units.back() == 'e');
    const bool north = units.rfind("degree", 0) == 0 && (units.find("north") != std::string::npos || units.back() == 'n');
    if (axis == "x" || standard == "longitude" || standard == "projection_x_coordinate" || east || n == "x" || n == "lon" || n == "longitude")
        return Role::X;
    if (axis == "y" || standard == "latitude" || standard == "projection_y_coordinate" || north || n == "y" || n == "lat" || n == "latitude")
        return Role::Y;
    return Role::Other;
}

/// A coordinate variable's values.
std::vector<double> coordinateValues(const NcFile& f, int var, std::size_t length)
{
    std::vector<double> v(length);
    f.check(nc_get_var_double(f.id(), var, v.data()));
    return v;
}

/// A horizontal axis in km or degrees, from its coordinate variable's units.
Axis horizontalAxis(const NcFile& f, const std::string& path, int coordinate, std::size_t length, const std::string& dimension)
{
    if (coordinate < 0)
        refuse(C::WindNcNoCoordinate, {path, dimension});
    Axis a;
    a.values = coordinateValues(f, coordinate, length);
    const std::string units = lower(textAttribute(f.id(), coordinate, "units"));
    const std::string standard = lower(textAttribute(f.id(), coordinate, "standard_name"));
    double factor = 1.0;
    if (units.rfind("degree", 0) == 0 || standard == "longitude" || standard == "latitude")
        a.degrees = true;
    else if (units == "km" || units == "kilometer" || units == "kilometre" || units == "kilometers" || units == "kilometres")
        factor = 1.0;
    else if (units == "m" || units == "meter" || units == "metre" || units == "meters" || units == "metres")
        factor = 1e-3;
    else
        refuse(C::WindNcUnknownUnits, {path, dimension, units.empty() ? std::string("(none)") : units, std::string("km, m, degrees_east, degrees_north")});
    for (double& x : a.values)
        x *= factor;
    return a;
}

/// The layers' times in hours from the first, from CF units "<unit> since <date>".
std::vector<double> layerTimes(const NcFile& f, const std::string& path, int coordinate, std::size_t length)
{
    if (coordinate < 0) { // layers without a time coordinate: refuse rather than guess their spacing
        if (length == 1)
            return {0.0};
        refuse(C::WindNcNoCoordinate, {path, std::string("time")});
    }
    std::vector<double> t = coordinateValues(f, coordinate, length);
    const std::string units = lower(textAttribute(f.id(), coordinate, "units"));
    const std::size_t since = units.find(" since ");
    const std::string unit = units.substr(0, since);
    double hours = 0.0;
    if (unit == "hours" || unit == "hour" || unit == "h" || unit == "hr" || unit == "hrs")
        hours = 1.0;
    else if (unit == "minutes" || unit == "minute" || unit == "min" || unit == "mins")
        hours = 1.0 / 60.0;
    else if (unit == "seconds" || unit == "second" || unit == "s" || unit == "sec" || unit == "secs")
        hours = 1.0 / 3600.0;
    else if (unit == "days" || unit == "day" || unit == "d")
        hours = 24.0;
    else
        refuse(C::WindNcUnknownUnits, {path, std::string("time"), units.empty() ? std::string("(none)") : units,
                                       std::string("hours, minutes, seconds or days since a date")});
    const double first = t.front();
    for (double& x : t)
        x = (x - first) * hours;
    return t;
}

/// One wind component: the values of every layer in file order (T, Y, X after dropping
/// dimensions of length 1), unpacked (scale_factor, add_offset), in km/h; holes refused.
void readComponent(const NcFile& f, const std::string& path, int var, const std::vector<int>& order, const WindGrid& g,
                   const std::array<std::size_t, 3>& lengths, bool flipX, bool flipY, std::vector<double>& out)
{
    const std::string name = variableName(f.id(), var);
    const std::string units = textAttribute(f.id(), var, "units");
    const std::optional<double> factor = speedUnitFactor(units);
    if (!factor)
        refuse(C::WindNcUnknownUnits, {path, name, units.empty() ? std::string("(none)") : units, std::string("m s-1, m/s, km/h, knots, cm s-1")});
    const double scale = numberAttribute(f.id(), var, "scale_factor").value_or(1.0);
    const double offset = numberAttribute(f.id(), var, "add_offset").value_or(0.0);
    const std::optional<double> fill = numberAttribute(f.id(), var, "_FillValue");
    const std::optional<double> missing = numberAttribute(f.id(), var, "missing_value");
    const std::size_t total = lengths[0] * lengths[1] * lengths[2];
    std::vector<double> raw(total);
    f.check(nc_get_var_double(f.id(), var, raw.data()));
    // Into (T, Y, X) order: order[k] is the position among T, Y, X of the variable's k-th kept dimension.
    std::vector<double> tyx;
    const bool natural = order == std::vector<int>{0, 1, 2};
    if (!natural)
        tyx.resize(total);
    const std::size_t nt = g.times.size(), ny = static_cast<std::size_t>(g.ny), nx = static_cast<std::size_t>(g.nx);
    std::array<std::size_t, 3> fileLength{};
    for (std::size_t k = 0; k < 3; ++k)
        fileLength[k] = order[k] == 0 ? nt : order[k] == 1 ? ny : nx;
    const auto where = [&](std::size_t n, std::array<std::size_t, 3>& tyxAt) { // n in file order → (t, y, x) indices
        std::array<std::size_t, 3> at{};
        for (std::size_t k = 3; k-- > 0;) {
            at[k] = n % fileLength[k];
            n /= fileLength[k];
        }
        for (std::size_t k = 0; k < 3; ++k)
            tyxAt[static_cast<std::size_t>(order[k])] = at[k];
    };
    for (std::size_t n = 0; n < total; ++n) {
        const double value = raw[n];
        if (!std::isfinite(value) || (fill && value == *fill) || (missing && value == *missing) || std::abs(value) >= 9.0e36) {
            std::array<std::size_t, 3> tyxAt{};
            where(n, tyxAt);
            const std::size_t i = flipX ? nx - 1 - tyxAt[2] : tyxAt[2], j = flipY ? ny - 1 - tyxAt[1] : tyxAt[1];
            const Vec2 p = g.origin + Vec2(static_cast<double>(i) * g.spacing.x(), static_cast<double>(j) * g.spacing.y());
            refuse(C::WindNcHole, {path, name, p, g.times[tyxAt[0]]});
        }
        raw[n] = (value * scale + offset) * *factor;
    }
    if (!natural)
        for (std::size_t n = 0; n < total; ++n) {
            std::array<std::size_t, 3> tyxAt{};
            where(n, tyxAt);
            tyx[(tyxAt[0] * ny + tyxAt[1]) * nx + tyxAt[2]] = raw[n];
        }
    if (natural && !flipX && !flipY) { // already in the grid's order
        out = std::move(raw);
        return;
    }
    const std::vector<double>& source = natural ? raw : tyx;
    out.resize(total);
    for (std::size_t k = 0; k < nt; ++k)
        storeLayer(&source[k * nx * ny], g, k, flipX, flipY, out);
}

} // namespace

WindGrid readWindNetCdf(const std::string& path)
{
    const NcFile f(path);
    const int nc = f.id();
    const auto [u, v] = windVariables(nc, path);
    int ndims = 0, vdims = 0;
    f.check(nc_inq_varndims(nc, u, &ndims));
    f.check(nc_inq_varndims(nc, v, &vdims));
    std::vector<int> dims(static_cast<std::size_t>(std::max(ndims, 0))), vd(static_cast<std::size_t>(std::max(vdims, 0)));
    f.check(nc_inq_vardimid(nc, u, dims.data()));
    f.check(nc_inq_vardimid(nc, v, vd.data()));
    const std::string uName = variableName(nc, u);
    if (dims != vd)
        refuse(C::WindNcShape, {path, uName, variableName(nc, v)});
    // The kept dimensions (length > 1, or the roles x, y, t) in file order, and their roles.
    std::array<int, 3> dimOf{-1, -1, -1}, coordinateOf{-1, -1, -1};
    std::array<std::size_t, 3> lengthOf{1, 1, 1};
    std::vector<int> order;
    for (const int d : dims) {
        std::size_t length = 0;
        f.check(nc_inq_dimlen(nc, d, &length));
        int coordinate = -1;
        const Role role = roleOf(nc, d, coordinate);
        if (role == Role::Other) {
            if (length != 1)
                refuse(C::WindNcDimensions, {path, uName, dimensionName(nc, d)});
            continue;
        }
        const auto r = static_cast<std::size_t>(role == Role::T ? 0 : role == Role::Y ? 1 : 2);
        if (dimOf[r] >= 0)
            refuse(C::WindNcDimensions, {path, uName, dimensionName(nc, d)});
        dimOf[r] = d;
        coordinateOf[r] = coordinate;
        lengthOf[r] = length;
        order.push_back(static_cast<int>(r));
    }
    if (dimOf[1] < 0 || dimOf[2] < 0)
        refuse(C::WindNcDimensions, {path, uName, std::string(dimOf[2] < 0 ? "x" : "y")});
    if (dimOf[0] < 0)
        order.insert(order.begin(), 0);
    const std::size_t nodes = lengthOf[0] * lengthOf[1] * lengthOf[2];
    if (lengthOf[1] > kMaxWindGridNodes || lengthOf[2] > kMaxWindGridNodes || lengthOf[0] > kMaxWindGridNodes || nodes > kMaxWindGridNodes)
        refuse(C::WindGridTooLarge, {path, static_cast<std::int64_t>(kMaxWindGridNodes)});
    WindGrid g;
    g.source = path;
    const Axis y = horizontalAxis(f, path, coordinateOf[1], lengthOf[1], dimensionName(nc, dimOf[1]));
    const Axis x = horizontalAxis(f, path, coordinateOf[2], lengthOf[2], dimensionName(nc, dimOf[2]));
    bool flipX = false, flipY = false;
    layAxes(g, x, y, flipX, flipY);
    g.times = dimOf[0] >= 0 ? layerTimes(f, path, coordinateOf[0], lengthOf[0]) : std::vector<double>{0.0};
    readComponent(f, path, u, order, g, lengthOf, flipX, flipY, g.u);
    readComponent(f, path, v, order, g, lengthOf, flipX, flipY, g.v);
    if (auto problem = validateWindGrid(g))
        throw DiagnosticError(*problem);
    return g;
}

} // namespace zermelo::detail
