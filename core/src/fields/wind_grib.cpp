// GRIB wind files (the 10 m wind on regular latitude–longitude grids, forecast steps as time
// layers), through ecCodes (core/MATH.md § Winds from data; README "Wind files").
#include "fields/wind_readers.hpp"

#include <eccodes.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

namespace zermelo::detail {

namespace {

using C = DiagnosticCode;

[[noreturn]] void refuse(C code, std::vector<DiagnosticArg> args) { throw DiagnosticError(Diagnostic(code, std::move(args))); }

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
struct HandleDeleter {
    void operator()(codes_handle* h) const { codes_handle_delete(h); }
};
using Handle = std::unique_ptr<codes_handle, HandleDeleter>;

/// One message's grid: what must agree between the messages.
struct GribGrid {
    long ni = 0, nj = 0;
    double lat1 = 0, lon1 = 0, di = 0, dj = 0;
    long iNegative = 0, jPositive = 0;
    bool operator==(const GribGrid&) const = default;
};

class Message {
public:
    Message(codes_handle* h, const std::string& path) : m_h(h), m_path(path) {}
    long integer(const char* key) const
    {
        long v = 0;
        check(codes_get_long(m_h, key, &v), key);
        return v;
    }
    double number(const char* key) const
    {
        double v = 0;
        check(codes_get_double(m_h, key, &v), key);
        return v;
    }
    std::string text(const char* key) const
    {
        std::array<char, 256> buffer{};
        std::size_t length = buffer.size();
        if (codes_get_string(m_h, key, buffer.data(), &length) != CODES_SUCCESS)
            return {};
        return buffer.data();
    }
    const std::string& path() const { return m_path; }
    std::vector<double> values() const
    {
        std::size_t n = 0;
        check(codes_get_size(m_h, "values", &n), "values");
        std::vector<double> v(n);
        check(codes_get_double_array(m_h, "values", v.data(), &n), "values");
        v.resize(n);
        return v;
    }

private:
    void check(int status, const char* key) const
    {
        if (status != CODES_SUCCESS)
            refuse(C::WindGribError, {m_path, std::string(key) + ": " + codes_get_error_message(status)});
    }
    codes_handle* m_h;
    const std::string& m_path;
};

/// The validity time of a message in hours since 1970 (validityDate YYYYMMDD, validityTime HHMM).
double validityHours(const Message& m)
{
    const long date = m.integer("validityDate"), time = m.integer("validityTime");
    namespace ch = std::chrono;
    const ch::year_month_day day{ch::year(static_cast<int>(date / 10000)), ch::month(static_cast<unsigned>(date / 100 % 100)),
                                 ch::day(static_cast<unsigned>(date % 100))};
    if (!day.ok())
        refuse(C::WindGribError, {m.path(), "validityDate " + std::to_string(date)});
    const long days = ch::sys_days(day).time_since_epoch().count();
    return 24.0 * static_cast<double>(days) + static_cast<double>(time / 100) + static_cast<double>(time % 100) / 60.0;
}

/// Which wind component a message is: 0 for u, 1 for v at 10 m above ground, −1 otherwise.
int componentOf(const Message& m)
{
    const std::string name = m.text("shortName");
    if (name == "10u")
        return 0;
    if (name == "10v")
        return 1;
    if ((name == "u" || name == "v") && m.text("typeOfLevel") == "heightAboveGround" && m.integer("level") == 10)
        return name == "u" ? 0 : 1;
    return -1;
}

} // namespace

WindGrid readWindGrib(const std::string& path)
{
    const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
    if (!file)
        refuse(C::WindFileUnreadable, {path});
    std::optional<GribGrid> grid;
    std::map<double, std::array<std::vector<double>, 2>> layers; // validity time → u, v
    double factor = 0.0;
    int error = CODES_SUCCESS;
    while (true) {
        const Handle h(codes_handle_new_from_file(nullptr, file.get(), PRODUCT_GRIB, &error));
        if (!h)
            break;
        const Message m(h.get(), path);
        const int component = componentOf(m);
        if (component < 0)
            continue;
        const std::string type = m.text("gridType");
        if (type != "regular_ll")
            refuse(C::WindGribGrid, {path, type.empty() ? std::string("(unknown)") : type});
        if (m.integer("jPointsAreConsecutive") != 0)
            refuse(C::WindGribGrid, {path, std::string("regular_ll with columns first")});
        GribGrid g;
        g.ni = m.integer("Ni");
        g.nj = m.integer("Nj");
        g.lat1 = m.number("latitudeOfFirstGridPointInDegrees");
        g.lon1 = m.number("longitudeOfFirstGridPointInDegrees");
        g.di = m.number("iDirectionIncrementInDegrees");
        g.dj = m.number("jDirectionIncrementInDegrees");
        g.iNegative = m.integer("iScansNegatively");
        g.jPositive = m.integer("jScansPositively");
        if (g.ni < 1 || g.nj < 1 || static_cast<std::size_t>(g.ni) * static_cast<std::size_t>(g.nj) > kMaxWindGridNodes)
            refuse(C::WindGridTooLarge, {path, static_cast<std::int64_t>(kMaxWindGridNodes)});
        if (grid && !(*grid == g))
            refuse(C::WindGribMismatch, {path});
        grid = g;
        const std::optional<double> f = speedUnitFactor(m.text("units"));
        if (!f)
            refuse(C::WindNcUnknownUnits, {path, m.text("shortName"), m.text("units"), std::string("m s**-1, km/h, knots")});
        factor = *f;
        std::vector<double> values = m.values();
        if (values.size() != static_cast<std::size_t>(g.ni) * static_cast<std::size_t>(g.nj))
            refuse(C::WindGribMismatch, {path});
        const double missing = m.integer("bitmapPresent") != 0 ? m.number("missingValue") : kNaN;
        for (std::size_t n = 0; n < values.size(); ++n)
            if (!std::isfinite(values[n]) || values[n] == missing) {
                const double lat = g.lat1 + (g.jPositive ? 1.0 : -1.0) * g.dj * static_cast<double>(n / static_cast<std::size_t>(g.ni));
                const double lon = g.lon1 + (g.iNegative ? -1.0 : 1.0) * g.di * static_cast<double>(n % static_cast<std::size_t>(g.ni));
                refuse(C::WindGribHole, {path, m.text("shortName"), Vec2(lon, lat), validityHours(m)});
            }
        for (double& v : values)
            v *= factor;
        auto& slot = layers[validityHours(m)][static_cast<std::size_t>(component)];
        if (!slot.empty())
            refuse(C::WindGribUnpaired, {path, validityHours(m) - (layers.empty() ? 0.0 : layers.begin()->first)});
        slot = std::move(values);
        if (layers.size() * static_cast<std::size_t>(g.ni) * static_cast<std::size_t>(g.nj) > kMaxWindGridNodes)
            refuse(C::WindGridTooLarge, {path, static_cast<std::int64_t>(kMaxWindGridNodes)});
    }
    if (error != CODES_SUCCESS && error != CODES_END_OF_FILE)
        refuse(C::WindGribError, {path, std::string(codes_get_error_message(error))});
    if (!grid)
        refuse(C::WindGribNoWind, {path});
    WindGrid out;
    out.source = path;
    Axis x, y;
    x.degrees = y.degrees = true;
    for (long i = 0; i < grid->ni; ++i)
        x.values.push_back(grid->lon1 + (grid->iNegative ? -1.0 : 1.0) * grid->di * static_cast<double>(i));
    for (long j = 0; j < grid->nj; ++j)
        y.values.push_back(grid->lat1 + (grid->jPositive ? 1.0 : -1.0) * grid->dj * static_cast<double>(j));
    bool flipX = false, flipY = false;
    layAxes(out, x, y, flipX, flipY);
    const double first = layers.begin()->first;
    std::size_t k = 0;
    for (const auto& [time, uv] : layers) {
        if (uv[0].empty() || uv[1].empty())
            refuse(C::WindGribUnpaired, {path, time - first});
        out.times.push_back(time - first);
    }
    for (const auto& [time, uv] : layers) {
        storeLayer(uv[0].data(), out, k, flipX, flipY, out.u);
        storeLayer(uv[1].data(), out, k, flipX, flipY, out.v);
        ++k;
    }
    if (auto problem = validateWindGrid(out))
        throw DiagnosticError(*problem);
    return out;
}

} // namespace zermelo::detail
