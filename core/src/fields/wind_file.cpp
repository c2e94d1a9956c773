// Wind files: the CSV grid reader and the format detection (core/MATH.md § Winds from data).
#include "zermelo/fields/wind_file.hpp"

#include "fields/wind_readers.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <optional>
#include <string_view>

namespace zermelo {

namespace {

using C = DiagnosticCode;

[[noreturn]] void refuse(C code, std::vector<DiagnosticArg> args) { throw DiagnosticError(Diagnostic(code, std::move(args))); }

std::int64_t count(std::size_t n) { return static_cast<std::int64_t>(n); }

std::string_view trim(std::string_view s)
{
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    while (!s.empty() && blank(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && blank(s.back()))
        s.remove_suffix(1);
    return s;
}

std::string lower(std::string_view s)
{
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c); });
    return out;
}

/// The columns of a CSV wind file, in the order of Column.
enum Column { X, Y, T, U, V, kColumns };
constexpr std::array<const char*, kColumns> kColumnNames{"x", "y", "t", "u", "v"};

struct Unit {
    const char* name;
    double factor; ///< to km, h or km/h
};
constexpr std::array<Unit, 2> kLengthUnits{{{"km", 1.0}, {"m", 1e-3}}};
constexpr std::array<Unit, 3> kTimeUnits{{{"h", 1.0}, {"min", 1.0 / 60.0}, {"s", 1.0 / 3600.0}}};
constexpr std::array<Unit, 3> kSpeedUnits{{{"km/h", 1.0}, {"m/s", 3.6}, {"kn", 1.852}}};

template <std::size_t N>
std::optional<double> unitFactor(const std::array<Unit, N>& units, std::string_view name)
{
    for (const Unit& u : units)
        if (name == u.name)
            return u.factor;
    return std::nullopt;
}

template <std::size_t N>
std::string unitList(const std::array<Unit, N>& units)
{
    std::string out;
    for (const Unit& u : units)
        out += (out.empty() ? "" : ", ") + std::string(u.name);
    return out;
}

/// The header: which field of a row holds each column, and each column's factor to the core's units.
struct Header {
    std::array<int, kColumns> field{-1, -1, -1, -1, -1};
    std::array<double, kColumns> factor{1.0, 1.0, 1.0, 1.0, 1.0};
    int fields = 0;
    bool xDegrees = false, yDegrees = false; ///< lon or lat columns in place of x or y
};

/// Splits a line at its commas (a CSV wind file has no quoted fields).
void split(std::string_view line, std::vector<std::string_view>& out)
{
    out.clear();
    std::size_t from = 0;
    while (true) {
        const std::size_t comma = line.find(',', from);
        out.push_back(trim(line.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from)));
        if (comma == std::string_view::npos)
            return;
        from = comma + 1;
    }
}

Header parseHeader(std::string_view line, const std::string& source)
{
    Header h;
    std::vector<std::string_view> names;
    split(line, names);
    h.fields = static_cast<int>(names.size());
    for (int f = 0; f < h.fields; ++f) {
        std::string_view name = names[static_cast<std::size_t>(f)];
        std::string unit;
        const std::size_t open = name.find_first_of("[(");
        if (open != std::string_view::npos) {
            const char close = name[open] == '[' ? ']' : ')';
            const std::size_t end = name.find(close, open);
            if (end == std::string_view::npos || !trim(name.substr(end + 1)).empty())
                refuse(C::WindCsvBadHeader, {source, std::string(names[static_cast<std::size_t>(f)])});
            unit = lower(trim(name.substr(open + 1, end - open - 1)));
            name = trim(name.substr(0, open));
        }
        std::string key = lower(name);
        // Longitude and latitude (degrees) stand for x and y: laid on the local plane (layAxes).
        const bool lonLat = key == "lon" || key == "longitude" || key == "lat" || key == "latitude";
        if (lonLat) {
            if (!unit.empty() && unit != "deg" && unit != "degrees" && unit != "°" && unit != "degrees_east" && unit != "degrees_north")
                refuse(C::WindCsvUnknownUnit, {source, key, unit, std::string("degrees")});
            unit.clear();
            const bool longitude = key.rfind("lon", 0) == 0;
            key.assign(1, longitude ? 'x' : 'y');
            (longitude ? h.xDegrees : h.yDegrees) = true;
        }
        const auto known = std::find(kColumnNames.begin(), kColumnNames.end(), key);
        if (known == kColumnNames.end())
            refuse(C::WindCsvUnknownColumn, {source, std::string(name)});
        const auto c = static_cast<std::size_t>(known - kColumnNames.begin());
        if (h.field[c] >= 0)
            refuse(C::WindCsvRepeatedColumn, {source, key});
        h.field[c] = f;
        if (unit.empty())
            continue;
        const bool length = c == X || c == Y, time = c == T;
        const std::optional<double> factor = length ? unitFactor(kLengthUnits, unit) : time ? unitFactor(kTimeUnits, unit) : unitFactor(kSpeedUnits, unit);
        if (!factor)
            refuse(C::WindCsvUnknownUnit, {source, key, unit, length ? unitList(kLengthUnits) : time ? unitList(kTimeUnits) : unitList(kSpeedUnits)});
        h.factor[c] = *factor;
    }
    for (std::size_t c = 0; c < kColumns; ++c)
        if (c != T && h.field[c] < 0)
            refuse(C::WindCsvMissingColumn, {source, std::string(kColumnNames[c])});
    return h;
}

/// One data row in the core's units, with its line number.
struct Row {
    std::array<double, kColumns> value{};
    std::size_t line = 0;
};

/// The distinct values of one coordinate (sorted, values closer than a billionth of their span
/// merged), and each row's index among them.
std::vector<double> distinct(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    const double tol = 1e-9 * (values.back() - values.front());
    std::vector<double> out;
    for (double v : values)
        if (out.empty() || v - out.back() > tol)
            out.push_back(v);
    return out;
}

/// The index of v among the sorted distinct values (the nearest one).
std::size_t indexOf(const std::vector<double>& sorted, double v)
{
    const auto it = std::lower_bound(sorted.begin(), sorted.end(), v);
    if (it == sorted.end())
        return sorted.size() - 1;
    if (it == sorted.begin())
        return 0;
    return (*it - v) < (v - *(it - 1)) ? static_cast<std::size_t>(it - sorted.begin()) : static_cast<std::size_t>(it - sorted.begin()) - 1;
}

/// How far a coordinate may be from its place on an even axis: a ten-thousandth of the spacing, or
/// what single precision rounds at the axis's magnitude (coordinates stored as float).
double evenTolerance(const std::vector<double>& nodes, double spacing)
{
    const double magnitude = std::max(std::abs(nodes.front()), std::abs(nodes.back()));
    return std::max(1e-4 * std::abs(spacing), 4e-7 * magnitude);
}

/// Checks that the distinct values of an axis are evenly spaced; its origin and spacing.
void evenAxis(const std::vector<double>& nodes, const char* axis, const std::string& source, double& origin, double& spacing)
{
    origin = nodes.front();
    spacing = nodes.size() > 1 ? (nodes.back() - nodes.front()) / static_cast<double>(nodes.size() - 1) : 1.0;
    for (std::size_t i = 1; i + 1 < nodes.size(); ++i) {
        const double expected = origin + static_cast<double>(i) * spacing;
        if (std::abs(nodes[i] - expected) > evenTolerance(nodes, spacing))
            refuse(C::WindGridUneven, {source, std::string(axis), nodes[i], expected});
    }
}

} // namespace

WindGrid readWindCsv(std::istream& in, const std::string& source)
{
    std::string line;
    std::size_t lineNumber = 0;
    std::optional<Header> header;
    std::vector<Row> rows;
    std::vector<std::string_view> fields;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (line.size() > kMaxWindCsvLine)
            refuse(C::WindCsvLineTooLong, {source, count(lineNumber), count(kMaxWindCsvLine)});
        const std::string_view text = trim(line);
        if (text.empty() || text.front() == '#')
            continue;
        if (!header) {
            header = parseHeader(text, source);
            continue;
        }
        split(text, fields);
        if (static_cast<int>(fields.size()) != header->fields)
            refuse(C::WindCsvFieldCount, {source, count(lineNumber), count(static_cast<std::size_t>(header->fields)), count(fields.size())});
        if (rows.size() >= kMaxWindCsvRows)
            refuse(C::WindCsvTooManyRows, {source, count(kMaxWindCsvRows)});
        Row row;
        row.line = lineNumber;
        for (std::size_t c = 0; c < kColumns; ++c) {
            if (header->field[c] < 0)
                continue;
            const std::string_view f = fields[static_cast<std::size_t>(header->field[c])];
            if (f.empty())
                refuse(C::WindCsvHole, {source, count(lineNumber), std::string(kColumnNames[c])});
            double value = 0.0;
            const std::string_view number = f.front() == '+' ? f.substr(1) : f;
            const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
            if (ec == std::errc::result_out_of_range || (ec == std::errc() && !std::isfinite(value)))
                refuse(C::WindCsvHole, {source, count(lineNumber), std::string(kColumnNames[c])});
            if (ec != std::errc() || end != number.data() + number.size() || number.empty())
                refuse(C::WindCsvNotNumber, {source, count(lineNumber), std::string(kColumnNames[c]), std::string(f.substr(0, 40))});
            row.value[c] = value * header->factor[c];
            if (!std::isfinite(row.value[c]))
                refuse(C::WindCsvHole, {source, count(lineNumber), std::string(kColumnNames[c])});
        }
        rows.push_back(row);
    }
    if (in.bad())
        refuse(C::WindFileUnreadable, {source});
    if (!header)
        refuse(C::WindCsvNoHeader, {source});
    if (rows.empty())
        refuse(C::WindCsvNoRows, {source});

    const auto column = [&](Column c) {
        std::vector<double> v(rows.size());
        std::transform(rows.begin(), rows.end(), v.begin(), [c](const Row& r) { return r.value[c]; });
        return distinct(std::move(v));
    };
    const std::vector<double> xs = column(X), ys = column(Y), ts = header->field[T] >= 0 ? column(T) : std::vector<double>{0.0};
    WindGrid g;
    g.source = source;
    g.nx = static_cast<int>(std::min<std::size_t>(xs.size(), kMaxWindCsvRows));
    g.ny = static_cast<int>(std::min<std::size_t>(ys.size(), kMaxWindCsvRows));
    g.times = ts;
    detail::Axis ax, ay;
    ax.values = xs;
    ay.values = ys;
    ax.degrees = header->xDegrees;
    ay.degrees = header->yDegrees;
    bool flipX = false, flipY = false; // distinct() sorted them: never flipped
    detail::layAxes(g, ax, ay, flipX, flipY);
    // Each row's node, sorted: a node twice sits next to itself, a missing node leaves a gap. Only
    // the rows are held (a few rows may span a huge grid), the grid's values once it is complete.
    const std::size_t nodes = xs.size() * ys.size() * ts.size();
    std::vector<std::pair<std::size_t, std::size_t>> order; // (node, row)
    order.reserve(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const Row& row = rows[r];
        const std::size_t i = indexOf(xs, row.value[X]), j = indexOf(ys, row.value[Y]);
        const std::size_t k = header->field[T] >= 0 ? indexOf(ts, row.value[T]) : 0;
        order.emplace_back((k * ys.size() + j) * xs.size() + i, r);
    }
    std::sort(order.begin(), order.end());
    for (std::size_t n = 0; n < order.size(); ++n) {
        if (n > 0 && order[n].first == order[n - 1].first)
            refuse(C::WindCsvRepeatedNode, {source, count(rows[order[n].second].line), count(rows[order[n - 1].second].line)});
        if (order[n].first != n) {
            const std::size_t i = n % xs.size(), j = n / xs.size() % ys.size(), k = n / (xs.size() * ys.size());
            refuse(C::WindCsvMissingNode, {source, Vec2(xs[i], ys[j]), ts[k], count(nodes - rows.size())});
        }
    }
    if (nodes != rows.size()) { // the rows are nodes 0 … rows − 1: the missing ones come after
        const std::size_t n = rows.size(), i = n % xs.size(), j = n / xs.size() % ys.size(), k = n / (xs.size() * ys.size());
        refuse(C::WindCsvMissingNode, {source, Vec2(xs[i], ys[j]), ts[k], count(nodes - rows.size())});
    }
    g.u.resize(nodes);
    g.v.resize(nodes);
    for (const auto& [n, r] : order) {
        g.u[n] = rows[r].value[U];
        g.v[n] = rows[r].value[V];
    }
    if (auto problem = validateWindGrid(g))
        throw DiagnosticError(*problem);
    return g;
}

WindFileFormat detectWindFileFormat(std::string_view head)
{
    if (head.substr(0, 3) == "CDF" || head.substr(0, 8) == "\x89HDF\r\n\x1a\n")
        return WindFileFormat::NetCdf;
    if (head.substr(0, 4) == "GRIB")
        return WindFileFormat::Grib;
    // Text: printable ASCII (and UTF-8 bytes) with line breaks, and a comma on some line.
    const bool text = std::all_of(head.begin(), head.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u >= 0x20 || c == '\n' || c == '\r' || c == '\t';
    });
    return text && head.find(',') != std::string_view::npos ? WindFileFormat::Csv : WindFileFormat::Unknown;
}

WindGrid readWindFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        refuse(C::WindFileUnreadable, {path});
    std::string head(4096, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    if (in.bad())
        refuse(C::WindFileUnreadable, {path});
    switch (detectWindFileFormat(head)) {
    case WindFileFormat::Csv:
        in.clear();
        in.seekg(0);
        return readWindCsv(in, path);
    case WindFileFormat::NetCdf:
        in.close();
        return detail::readWindNetCdf(path);
    case WindFileFormat::Grib:
        in.close();
        return detail::readWindGrib(path);
    case WindFileFormat::Unknown:
        break;
    }
    refuse(C::WindFileUnknownFormat, {path});
}

std::optional<double> detail::speedUnitFactor(std::string_view units)
{
    std::string u;
    for (const char c : units)
        if (c != ' ' && c != '*' && c != '^')
            u += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    // "m s-1" and "m s**-1" become "ms-1"; "m/s" stays.
    if (u == "ms-1" || u == "m/s" || u == "meter/second" || u == "meters/second" || u == "metre/second" || u == "metres/second" || u == "meterspersecond"
        || u == "metersecond-1" || u == "metresecond-1")
        return 3.6;
    if (u == "kmh-1" || u == "km/h" || u == "kph" || u == "kilometers/hour" || u == "kilometres/hour")
        return 1.0;
    if (u == "knots" || u == "knot" || u == "kt" || u == "kts" || u == "kn")
        return 1.852;
    if (u == "cms-1" || u == "cm/s")
        return 0.036;
    return std::nullopt;
}

void detail::layAxes(WindGrid& g, const Axis& x, const Axis& y, bool& flipX, bool& flipY)
{
    const auto lay = [&](const Axis& a, const char* name, bool& flip, double& origin, double& spacing, int& n) {
        std::vector<double> values = a.values;
        flip = values.size() > 1 && values.back() < values.front();
        if (flip)
            std::reverse(values.begin(), values.end());
        for (std::size_t i = 1; i < values.size(); ++i)
            if (!(values[i] > values[i - 1]) || !std::isfinite(values[i]))
                refuse(C::WindGridUneven, {g.source, std::string(name), values[i], values[i - 1]});
        n = static_cast<int>(values.size());
        if (n < kMinWindGridNodes)
            return;
        evenAxis(values, name, g.source, origin, spacing);
    };
    double ox = 0.0, oy = 0.0, hx = 1.0, hy = 1.0;
    lay(x, "x", flipX, ox, hx, g.nx);
    lay(y, "y", flipY, oy, hy, g.ny);
    if (g.nx < kMinWindGridNodes || g.ny < kMinWindGridNodes)
        refuse(C::WindGridTooFewNodes, {g.source, std::int64_t{kMinWindGridNodes}, std::int64_t{g.nx}, std::int64_t{g.ny}});
    if (x.degrees != y.degrees)
        refuse(C::WindGridMixedUnits, {g.source});
    if (!x.degrees) {
        g.origin = Vec2(ox, oy);
        g.spacing = Vec2(hx, hy);
        return;
    }
    // The local equirectangular plane about the grid's centre (λ0, φ0), in km.
    const double lon0 = ox + 0.5 * (g.nx - 1) * hx, lat0 = oy + 0.5 * (g.ny - 1) * hy;
    if (!(std::abs(oy) <= 90.0 && std::abs(oy + (g.ny - 1) * hy) <= 90.0))
        refuse(C::WindGridLatitude, {g.source});
    const double degree = kPi / 180.0, k = detail::kEarthRadius * degree, kx = k * std::cos(lat0 * degree);
    g.origin = Vec2(kx * (ox - lon0), k * (oy - lat0));
    g.spacing = Vec2(kx * hx, k * hy);
    char text[256];
    std::snprintf(text, sizeof text,
                  "longitude and latitude on the local plane about (%.4g° E, %.4g° N): x = %.6g km × cos(%.4g°) × (λ − λ0)·π/180, "
                  "y = %.6g km × (φ − φ0)·π/180 (equirectangular)",
                  lon0, lat0, detail::kEarthRadius, lat0, detail::kEarthRadius);
    g.projection = text;
}

void detail::storeLayer(const double* values, const WindGrid& g, std::size_t layer, bool flipX, bool flipY, std::vector<double>& out)
{
    const auto nx = static_cast<std::size_t>(g.nx), ny = static_cast<std::size_t>(g.ny);
    out.resize(nx * ny * g.times.size());
    for (std::size_t j = 0; j < ny; ++j) {
        const double* row = values + (flipY ? ny - 1 - j : j) * nx;
        double* to = &out[g.index(0, static_cast<int>(j), layer)];
        if (flipX)
            std::reverse_copy(row, row + nx, to);
        else
            std::copy(row, row + nx, to);
    }
}

std::shared_ptr<const GriddedWindField> loadWindFile(const std::string& path)
{
    WindGrid grid = readWindFile(path);
    return std::make_shared<const GriddedWindField>(std::move(grid));
}

} // namespace zermelo
