// NetCDF and GRIB wind files (core/MATH.md § Winds from data): the tests write analytic winds
// with the formats' own libraries (NetCDF's C API; GRIB from ecCodes' sample messages), read them
// back through readWindFile and compare with the analytic wind, in km and in longitude–latitude
// (the projection computed here), in time against a tide's closed form, and refuse broken files.
#include "zermelo/fields/wind_file.hpp"
#include "zermelo/fields/time_fields.hpp"
#include "zermelo/closed_form/closed_form.hpp"
#include "zermelo/search/solver.hpp"

#include <catch2/catch.hpp>
#include <eccodes.h>
#include <netcdf.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

using namespace zermelo;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

constexpr double kRadius = 6371.0088; // the Earth's mean radius (km), as the reader's projection states

std::string tempPath(const std::string& name) { return (std::filesystem::temp_directory_path() / ("zermelo-test-" + name)).string(); }

void nc(int status) { REQUIRE(status == NC_NOERR); }

void textAttribute(int id, int var, const char* name, const std::string& value) { nc(nc_put_att_text(id, var, name, value.size(), value.c_str())); }

/// What a NetCDF test file holds.
struct NcSpec {
    std::vector<double> x, y, t;   ///< coordinates as written (x, y in xUnits, t in tUnits)
    std::string xUnits = "m", yUnits = "m", tUnits = "minutes since 2026-12-23 00:00:00";
    std::string uName = "u", vName = "v", uStandard = "eastward_wind", vStandard = "northward_wind", speedUnits = "m s-1";
    bool timeFirst = true;         ///< (time, y, x); else (y, x, time) with a level dimension of length 1 in front
    bool packed = false;           ///< short with scale_factor and add_offset
    double hole = kNaN;            ///< a _FillValue written at one node when finite
};

/// Writes u, v = wind(x_i, y_j, t_k) (km/h, converted to the file's units m/s) at the file's nodes.
void writeNetCdf(const std::string& path, const NcSpec& s, const std::function<Vec2(std::size_t i, std::size_t j, std::size_t k)>& wind)
{
    int id = 0;
    nc(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &id));
    int dx = 0, dy = 0, dt = 0, dl = 0;
    nc(nc_def_dim(id, "x", s.x.size(), &dx));
    nc(nc_def_dim(id, "y", s.y.size(), &dy));
    nc(nc_def_dim(id, "time", s.t.size(), &dt));
    nc(nc_def_dim(id, "level", 1, &dl));
    int vx = 0, vy = 0, vt = 0;
    nc(nc_def_var(id, "x", NC_DOUBLE, 1, &dx, &vx));
    nc(nc_def_var(id, "y", NC_DOUBLE, 1, &dy, &vy));
    nc(nc_def_var(id, "time", NC_DOUBLE, 1, &dt, &vt));
    textAttribute(id, vx, "units", s.xUnits);
    textAttribute(id, vy, "units", s.yUnits);
    textAttribute(id, vt, "units", s.tUnits);
    const bool degrees = s.xUnits.rfind("degree", 0) == 0;
    textAttribute(id, vx, "standard_name", degrees ? "longitude" : "projection_x_coordinate");
    textAttribute(id, vy, "standard_name", degrees ? "latitude" : "projection_y_coordinate");
    std::vector<int> dims = s.timeFirst ? std::vector<int>{dt, dy, dx} : std::vector<int>{dl, dy, dx, dt};
    int vu = 0, vv = 0;
    const nc_type type = s.packed ? NC_SHORT : NC_DOUBLE;
    nc(nc_def_var(id, s.uName.c_str(), type, static_cast<int>(dims.size()), dims.data(), &vu));
    nc(nc_def_var(id, s.vName.c_str(), type, static_cast<int>(dims.size()), dims.data(), &vv));
    constexpr double kScale = 0.001, kOffset = 2.0;
    constexpr short kFill = -32767;
    for (const int var : {vu, vv}) {
        textAttribute(id, var, "units", s.speedUnits);
        textAttribute(id, var, "standard_name", var == vu ? s.uStandard : s.vStandard);
        if (s.packed) {
            nc(nc_put_att_double(id, var, "scale_factor", NC_DOUBLE, 1, &kScale));
            nc(nc_put_att_double(id, var, "add_offset", NC_DOUBLE, 1, &kOffset));
            nc(nc_put_att_short(id, var, "_FillValue", NC_SHORT, 1, &kFill));
        } else if (std::isfinite(s.hole)) {
            nc(nc_put_att_double(id, var, "_FillValue", NC_DOUBLE, 1, &s.hole));
        }
    }
    nc(nc_enddef(id));
    nc(nc_put_var_double(id, vx, s.x.data()));
    nc(nc_put_var_double(id, vy, s.y.data()));
    nc(nc_put_var_double(id, vt, s.t.data()));
    const std::size_t nx = s.x.size(), ny = s.y.size(), nt = s.t.size();
    std::vector<double> u(nx * ny * nt), v(u.size());
    for (std::size_t k = 0; k < nt; ++k)
        for (std::size_t j = 0; j < ny; ++j)
            for (std::size_t i = 0; i < nx; ++i) {
                const std::size_t n = s.timeFirst ? (k * ny + j) * nx + i : (j * nx + i) * nt + k;
                const Vec2 w = wind(i, j, k) / 3.6;
                u[n] = s.packed ? std::round((w.x() - kOffset) / kScale) : w.x();
                v[n] = s.packed ? std::round((w.y() - kOffset) / kScale) : w.y();
            }
    if (std::isfinite(s.hole))
        u[u.size() / 2] = s.packed ? kFill : s.hole;
    nc(nc_put_var_double(id, vu, u.data()));
    nc(nc_put_var_double(id, vv, v.data()));
    nc(nc_close(id));
}

std::vector<double> evenly(double from, double step, int n)
{
    std::vector<double> v;
    for (int i = 0; i < n; ++i)
        v.push_back(from + step * i);
    return v;
}

DiagnosticCode refusal(const std::string& path, std::string* text = nullptr)
{
    try {
        readWindFile(path);
    } catch (const DiagnosticError& e) {
        if (text)
            *text = describe(e.diagnostic());
        return e.diagnostic().code;
    }
    return DiagnosticCode::None;
}

} // namespace

TEST_CASE("NetCDF wind: a CF file in metres, m/s and minutes, in either dimension order, reads as the analytic wind",
          "[core][fields][windfile][netcdf]")
{
    const VortexField vortex(7.0, 1.1, 0.3, -0.2);
    for (const bool timeFirst : {true, false}) {
        NcSpec s;
        s.x = evenly(-3000.0, 100.0, 61); // m
        s.y = evenly(2500.0, -100.0, 51); // decreasing, as many files store latitude
        s.t = {0.0};
        s.timeFirst = timeFirst;
        const std::string path = tempPath(timeFirst ? "tyx.nc" : "yxt.nc");
        writeNetCdf(path, s, [&](std::size_t i, std::size_t j, std::size_t) { return vortex.velocity(Vec2(s.x[i], s.y[j]) / 1000.0, 0.0); });
        REQUIRE(detectWindFileFormat(std::string("\x89HDF\r\n\x1a\n", 8)) == WindFileFormat::NetCdf);
        const std::shared_ptr<const GriddedWindField> f = loadWindFile(path);
        CHECK(f->nx() == 61);
        CHECK(f->ny() == 51);
        CHECK(f->stationary());
        CHECK_THAT(f->extent().xMin, WithinAbs(-3.0, 1e-9));
        CHECK_THAT(f->extent().yMax, WithinAbs(2.5, 1e-9));
        CHECK_THAT(f->extent().yMin, WithinAbs(-2.5, 1e-9));
        for (const Vec2& p : {Vec2(0.13, 0.41), Vec2(-1.7, 2.2), Vec2(2.9, -2.4)}) {
            const Vec2 w = f->velocity(p, 0.0), exact = vortex.velocity(p, 0.0);
            CHECK((w - exact).norm() < 2e-3);
        }
        std::filesystem::remove(path);
    }
}

TEST_CASE("NetCDF wind: longitude and latitude land on the stated local plane, and packed shorts unpack",
          "[core][fields][windfile][netcdf]")
{
    // Nodes every 0.02° about (14.4° E, 50.1° N); the wind is a function of the plane's km, laid
    // here by the projection the reader states.
    const double lon0 = 14.4, lat0 = 50.1, d = 0.02, degree = kPi / 180.0;
    const auto km = [&](double lon, double lat) {
        return Vec2(kRadius * std::cos(lat0 * degree) * (lon - lon0) * degree, kRadius * (lat - lat0) * degree);
    };
    const JetField jet(8.0, 40.0); // a lane 40 km wide: the nodes are 2.2 km apart
    NcSpec s;
    s.x = evenly(lon0 - 20 * d, d, 41);
    s.y = evenly(lat0 + 15 * d, -d, 31);
    s.t = {0.0};
    s.xUnits = "degrees_east";
    s.yUnits = "degrees_north";
    s.packed = true;
    const std::string path = tempPath("lonlat.nc");
    writeNetCdf(path, s, [&](std::size_t i, std::size_t j, std::size_t) { return jet.velocity(km(s.x[i], s.y[j]), 0.0); });
    const std::shared_ptr<const GriddedWindField> f = loadWindFile(path);
    CHECK(f->projection().find("equirectangular") != std::string::npos);
    CHECK(f->projection().find("14.4") != std::string::npos);
    const Vec2 corner = km(s.x.front(), s.y.back());
    CHECK_THAT(f->extent().xMin, WithinAbs(corner.x(), 1e-6));
    CHECK_THAT(f->extent().yMin, WithinAbs(corner.y(), 1e-6));
    for (const Vec2& lonlat : {Vec2(14.41, 50.13), Vec2(14.05, 49.86), Vec2(14.77, 50.39)}) {
        const Vec2 p = km(lonlat.x(), lonlat.y());
        // Packing rounds to 0.001 m/s = 0.0036 km/h; the spline adds its own small error.
        CHECK((f->velocity(p, 0.0) - jet.velocity(p, 0.0)).norm() < 0.02);
    }
    std::filesystem::remove(path);
}

TEST_CASE("NetCDF wind: time layers of a tide reproduce the closed form of a wind uniform in space",
          "[core][fields][windfile][netcdf][time]")
{
    const TidalField tide(2.0, 1.0, 3.0, -2.0, 2.0, 0.3); // period 2 h
    NcSpec s;
    s.x = evenly(-10000.0, 1000.0, 21);
    s.y = evenly(-10000.0, 1000.0, 21);
    s.t = evenly(0.0, 1.5, 121); // minutes: layers every 1.5 min over 3 h
    const std::string path = tempPath("tide.nc");
    writeNetCdf(path, s, [&](std::size_t, std::size_t, std::size_t k) { return tide.velocity(Vec2::Zero(), s.t[k] / 60.0); });
    const std::shared_ptr<const GriddedWindField> f = loadWindFile(path);
    REQUIRE(f->layers() == 121);
    CHECK_THAT(f->lastTime(), WithinAbs(3.0, 1e-12));
    for (const double depart : {0.0, 0.4, 1.1}) {
        Scenario sc;
        sc.airspeed = 8.0;
        sc.start = Vec2(-3.0, -2.0);
        sc.target = Vec2(4.0, 3.0);
        sc.depart = depart;
        sc.field = std::make_shared<TidalField>(tide);
        const Solution exact = solveUniformInSpace(sc);
        REQUIRE(exact);
        sc.field = f;
        const Solution data = solve(sc);
        REQUIRE(data);
        INFO("departing at " << depart << " h: " << exact.travelTime << " h closed form, " << data.travelTime << " h from the file");
        // Linear blending of layers 0.025 h apart: the drift is off by at most Δt²/8·max|w''|·T.
        CHECK_THAT(data.travelTime, WithinRel(exact.travelTime, 1e-4));
        CHECK_THAT(data.headingAtStart, WithinAbs(exact.headingAtStart, 1e-3));
    }
    std::filesystem::remove(path);
}

TEST_CASE("NetCDF wind: holes, missing variables, unknown units and truncated files are refused naming the file",
          "[core][fields][windfile][netcdf]")
{
    const auto calm = [](std::size_t, std::size_t, std::size_t) { return Vec2(1.0, 2.0); };
    NcSpec s;
    s.x = evenly(0.0, 500.0, 8);
    s.y = evenly(0.0, 500.0, 6);
    s.t = {0.0, 60.0};
    const std::string path = tempPath("bad.nc");
    std::string text;

    NcSpec holed = s;
    holed.hole = -999.0;
    writeNetCdf(path, holed, calm);
    CHECK(refusal(path, &text) == DiagnosticCode::WindNcHole);
    CHECK(text.find(path) != std::string::npos);
    CHECK(text.find("u has no value") != std::string::npos);

    NcSpec nameless = s;
    nameless.uName = "speed";
    nameless.uStandard = "wind_speed";
    writeNetCdf(path, nameless, calm);
    CHECK(refusal(path, &text) == DiagnosticCode::WindNcNoWind);

    NcSpec furlongs = s;
    furlongs.speedUnits = "furlongs per fortnight";
    writeNetCdf(path, furlongs, calm);
    CHECK(refusal(path, &text) == DiagnosticCode::WindNcUnknownUnits);
    CHECK(text.find("furlongs per fortnight") != std::string::npos);

    NcSpec undated = s;
    undated.tUnits = "fortnights since 2000-01-01";
    writeNetCdf(path, undated, calm);
    CHECK(refusal(path) == DiagnosticCode::WindNcUnknownUnits);

    writeNetCdf(path, s, calm);
    REQUIRE(refusal(path) == DiagnosticCode::None);
    const auto size = std::filesystem::file_size(path);
    std::filesystem::resize_file(path, size / 2);
    CHECK(refusal(path, &text) == DiagnosticCode::WindNcError);
    CHECK(text.find(path) != std::string::npos);
    std::filesystem::remove(path);
}

namespace {

void ec(int status) { REQUIRE(status == CODES_SUCCESS); }

/// Appends one 10 m wind message (shortName 10u or 10v) on a regular lat/lon grid from north to
/// south (GRIB's usual scan) to `path`, values in m/s, valid `step` hours after 2026-12-23 00 UTC.
void appendGrib(const std::string& path, const char* shortName, long step, double lat1, double lon1, double d, long ni, long nj,
                const std::vector<double>& values)
{
    codes_handle* h = codes_grib_handle_new_from_samples(nullptr, "regular_ll_sfc_grib2");
    REQUIRE(h != nullptr);
    ec(codes_set_long(h, "Ni", ni));
    ec(codes_set_long(h, "Nj", nj));
    ec(codes_set_double(h, "latitudeOfFirstGridPointInDegrees", lat1));
    ec(codes_set_double(h, "longitudeOfFirstGridPointInDegrees", lon1));
    ec(codes_set_double(h, "latitudeOfLastGridPointInDegrees", lat1 - d * static_cast<double>(nj - 1)));
    ec(codes_set_double(h, "longitudeOfLastGridPointInDegrees", lon1 + d * static_cast<double>(ni - 1)));
    ec(codes_set_double(h, "iDirectionIncrementInDegrees", d));
    ec(codes_set_double(h, "jDirectionIncrementInDegrees", d));
    ec(codes_set_long(h, "jScansPositively", 0));
    ec(codes_set_long(h, "dataDate", 20261223));
    ec(codes_set_long(h, "dataTime", 0));
    ec(codes_set_long(h, "step", step));
    std::size_t length = std::strlen(shortName);
    ec(codes_set_string(h, "shortName", shortName, &length));
    ec(codes_set_long(h, "bitsPerValue", 24));
    ec(codes_set_double_array(h, "values", values.data(), values.size()));
    ec(codes_write_message(h, path.c_str(), "a"));
    codes_handle_delete(h);
}

} // namespace

TEST_CASE("GRIB wind: 10 m wind messages at two forecast steps read as time layers on the local plane",
          "[core][fields][windfile][grib]")
{
    const double lat1 = 50.5, lon1 = 14.0, d = 0.05, degree = kPi / 180.0;
    const long ni = 21, nj = 17;
    const double lon0 = lon1 + d * (ni - 1) / 2.0, lat0 = lat1 - d * (nj - 1) / 2.0;
    const auto km = [&](double lon, double lat) {
        return Vec2(kRadius * std::cos(lat0 * degree) * (lon - lon0) * degree, kRadius * (lat - lat0) * degree);
    };
    const VortexField vortex(4.0, 5.0, 1.0, -2.0);
    const std::string path = tempPath("wind.grib2");
    std::filesystem::remove(path);
    for (const long step : {0L, 3L})
        for (const int c : {0, 1}) {
            std::vector<double> values;
            for (long j = 0; j < nj; ++j)
                for (long i = 0; i < ni; ++i) {
                    const Vec2 w = vortex.velocity(km(lon1 + d * i, lat1 - d * j), 0.0) * (1.0 + 0.1 * step) / 3.6;
                    values.push_back(c == 0 ? w.x() : w.y());
                }
            appendGrib(path, c == 0 ? "10u" : "10v", step, lat1, lon1, d, ni, nj, values);
        }
    REQUIRE(detectWindFileFormat("GRIB") == WindFileFormat::Grib);
    const std::shared_ptr<const GriddedWindField> f = loadWindFile(path);
    REQUIRE(f->layers() == 2);
    CHECK_THAT(f->lastTime(), WithinAbs(3.0, 1e-12));
    CHECK(f->projection().find("equirectangular") != std::string::npos);
    for (const Vec2& lonlat : {Vec2(14.31, 50.27), Vec2(14.9, 49.8)})
        for (const double t : {0.0, 1.5, 3.0}) {
            const Vec2 p = km(lonlat.x(), lonlat.y());
            const Vec2 exact = vortex.velocity(p, 0.0) * (1.0 + 0.1 * t);
            INFO("t = " << t << ": " << f->velocity(p, t).transpose() << " against " << exact.transpose());
            CHECK((f->velocity(p, t) - exact).norm() < 0.02);
        }
    // Only one component at a step: refused naming the step.
    appendGrib(path, "10u", 6, lat1, lon1, d, ni, nj, std::vector<double>(static_cast<std::size_t>(ni * nj), 1.0));
    std::string text;
    CHECK(refusal(path, &text) == DiagnosticCode::WindGribUnpaired);
    CHECK(text.find(path) != std::string::npos);
    std::filesystem::remove(path);
}
