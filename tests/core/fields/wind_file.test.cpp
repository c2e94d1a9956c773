// CSV wind files (core/MATH.md § Winds from data): an analytic wind written in any row order and
// in other units is read back as the same grid, and every malformed file is refused naming the
// file and the line.
#include "zermelo/fields/wind_file.hpp"
#include "zermelo/fields/time_fields.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace zermelo;
using Catch::Matchers::WithinAbs;

namespace {

struct Node {
    double x, y, t;
};

/// The rows of a CSV wind file sampling w on nx × ny nodes over [x0, x0 + (nx − 1)h] × … at `times`,
/// shuffled, with x, y written in metres and u, v in m/s when `metric`.
std::string csvOf(const WindField& w, double x0, double y0, double h, int nx, int ny, const std::vector<double>& times, bool metric,
                  unsigned seed)
{
    std::vector<Node> nodes;
    for (double t : times)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                nodes.push_back({x0 + i * h, y0 + j * h, t});
    std::mt19937 rng(seed);
    std::shuffle(nodes.begin(), nodes.end(), rng);
    std::ostringstream out;
    out.precision(17);
    out << "# a sampled wind\n";
    const bool timed = times.size() > 1;
    out << (metric ? "u [m/s], y [m], x [m], v(m/s)" : "x,y,u,v") << (timed ? ", t (min)" : "") << "\n\n";
    for (const Node& n : nodes) {
        const Vec2 v = w.velocity(Vec2(n.x, n.y), n.t);
        if (metric)
            out << v.x() / 3.6 << "," << n.y * 1000 << "," << n.x * 1000 << "," << v.y() / 3.6;
        else
            out << n.x << "," << n.y << "," << v.x() << "," << v.y();
        if (timed)
            out << "," << n.t * 60.0;
        out << "\n";
    }
    return out.str();
}

Diagnostic refusalOf(const std::string& text)
{
    std::istringstream in(text);
    try {
        readWindCsv(in, "wind.csv");
    } catch (const DiagnosticError& e) {
        return e.diagnostic();
    }
    return Diagnostic();
}

} // namespace

TEST_CASE("Wind CSV: an analytic wind in any row order and in metres, m/s and minutes reads back as its grid",
          "[core][fields][windfile]")
{
    const VortexField vortex(5.0, 1.0, 0.2, 0.1);
    const TidalField tide(1.0, -0.5, 2.0, 1.0, 3.0, 0.4);
    for (const bool metric : {false, true}) {
        std::istringstream in(csvOf(vortex, -2.0, -1.5, 0.25, 17, 13, {0.0}, metric, 5));
        const WindGrid g = readWindCsv(in, "vortex.csv");
        CHECK(g.nx == 17);
        CHECK(g.ny == 13);
        REQUIRE(g.times.size() == 1);
        CHECK_THAT(g.origin.x(), WithinAbs(-2.0, 1e-12));
        CHECK_THAT(g.origin.y(), WithinAbs(-1.5, 1e-12));
        CHECK_THAT(g.spacing.x(), WithinAbs(0.25, 1e-12));
        CHECK_THAT(g.spacing.y(), WithinAbs(0.25, 1e-12));
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i) {
                const Vec2 w = vortex.velocity(g.origin + Vec2(i * 0.25, j * 0.25), 0.0);
                CHECK_THAT(g.u[g.index(i, j, 0)], WithinAbs(w.x(), 1e-9));
                CHECK_THAT(g.v[g.index(i, j, 0)], WithinAbs(w.y(), 1e-9));
            }
    }
    std::istringstream in(csvOf(tide, 0.0, 0.0, 0.5, 5, 6, {0.0, 0.5, 1.0, 2.0}, true, 9));
    const WindGrid g = readWindCsv(in, "tide.csv");
    REQUIRE(g.times.size() == 4);
    CHECK_THAT(g.times[3], WithinAbs(2.0, 1e-12));
    const GriddedWindField field(g);
    CHECK_FALSE(field.stationary());
    for (const double t : {0.0, 0.5, 1.0, 2.0})
        CHECK_THAT(field.velocity(Vec2(1.1, 0.7), t).y(), WithinAbs(tide.velocity(Vec2::Zero(), t).y(), 1e-9));
}

TEST_CASE("Wind CSV: malformed files are refused with the file, the line and the reason", "[core][fields][windfile]")
{
    using C = DiagnosticCode;
    const CalmField calm;
    const std::string good = csvOf(calm, 0.0, 0.0, 1.0, 5, 4, {0.0}, false, 1);
    std::vector<std::string> lines;
    std::istringstream split(good);
    for (std::string l; std::getline(split, l);)
        lines.push_back(l);
    const auto join = [](const std::vector<std::string>& ls) {
        std::string s;
        for (const auto& l : ls)
            s += l + "\n";
        return s;
    };
    REQUIRE(refusalOf(good).code == C::None);
    // lines[0] the comment, [1] the header, [2] blank, [3…] the 20 nodes (file lines 4…).
    struct Case {
        std::string text;
        C code;
        std::string says;
    };
    std::vector<Case> cases;
    const auto with = [&](std::size_t at, const std::string& line) {
        std::vector<std::string> ls = lines;
        ls[at] = line;
        return join(ls);
    };
    const auto without = [&](std::size_t at) {
        std::vector<std::string> ls = lines;
        ls.erase(ls.begin() + static_cast<std::ptrdiff_t>(at));
        return join(ls);
    };
    cases.push_back({"", C::WindCsvNoHeader, "no header"});
    cases.push_back({"x,y,u,v\n", C::WindCsvNoRows, "no data rows"});
    cases.push_back({with(1, "x,y,u,w"), C::WindCsvUnknownColumn, "'w'"});
    cases.push_back({with(1, "x,y,u,u"), C::WindCsvRepeatedColumn, "'u' twice"});
    cases.push_back({with(1, "x,y,t,u"), C::WindCsvMissingColumn, "no column 'v'"});
    cases.push_back({with(1, "x [miles],y,u,v"), C::WindCsvUnknownUnit, "'miles'"});
    cases.push_back({with(1, "x [km,y,u,v"), C::WindCsvBadHeader, "'x [km'"});
    cases.push_back({with(5, "1,2,3"), C::WindCsvFieldCount, "line 6"});
    cases.push_back({with(6, "1,2,abc,0"), C::WindCsvNotNumber, "line 7"});
    cases.push_back({with(6, "1,2,,0"), C::WindCsvHole, "line 7"});
    cases.push_back({with(7, "1,2,nan,0"), C::WindCsvHole, "line 8"});
    cases.push_back({with(7, "1,2,1e999,0"), C::WindCsvHole, "line 8"});
    cases.push_back({without(9), C::WindCsvMissingNode, "1 nodes missing"});
    cases.push_back({join(lines) + lines[3] + "\n", C::WindCsvRepeatedNode, "line 24"});
    cases.push_back({join(lines) + "4.5,0,0,0\n", C::WindGridUneven, "x coordinates"});
    cases.push_back({"x,y,u,v\n0,0,0,0\n1,0,0,0\n0,1,0,0\n1,1,0,0\n", C::WindGridTooFewNodes, "2 × 2 nodes"});
    cases.push_back({"x,y,u,v\n" + std::string(kMaxWindCsvLine + 1, '1') + "\n", C::WindCsvLineTooLong, "line 2"});
    for (const Case& c : cases) {
        const Diagnostic d = refusalOf(c.text);
        INFO(c.says << ": " << describe(d));
        CHECK(d.code == c.code);
        CHECK(describe(d).find("wind.csv") != std::string::npos);
        CHECK(describe(d).find(c.says) != std::string::npos);
    }
}

TEST_CASE("Wind files: the format comes from the content, and a missing file is named", "[core][fields][windfile]")
{
    CHECK(detectWindFileFormat("x,y,u,v\n0,0,1,1\n") == WindFileFormat::Csv);
    CHECK(detectWindFileFormat(std::string("CDF\x01\0\0\0\0", 8)) == WindFileFormat::NetCdf);
    CHECK(detectWindFileFormat("\x89HDF\r\n\x1a\n....") == WindFileFormat::NetCdf);
    CHECK(detectWindFileFormat("GRIB\0\0\0\x02") == WindFileFormat::Grib);
    CHECK(detectWindFileFormat(std::string("\x7f" "ELF\x02\x01", 6)) == WindFileFormat::Unknown);
    try {
        readWindFile("/nonexistent/wind.csv");
        FAIL("read a file that is not there");
    } catch (const DiagnosticError& e) {
        CHECK(e.diagnostic().code == DiagnosticCode::WindFileUnreadable);
        CHECK(describe(e.diagnostic()).find("/nonexistent/wind.csv") != std::string::npos);
    }
    // A CSV named .nc is still read as CSV.
    const std::string path = (std::filesystem::temp_directory_path() / "zermelo-wind-file-test.nc").string();
    {
        std::ofstream out(path);
        out << csvOf(CalmField(), 0.0, 0.0, 1.0, 4, 4, {0.0}, false, 2);
    }
    const std::shared_ptr<const GriddedWindField> f = loadWindFile(path);
    CHECK(f->nx() == 4);
    CHECK(f->source() == path);
    std::remove(path.c_str());
}

TEST_CASE("Wind CSV: lon and lat columns are laid on the local plane the reader states", "[core][fields][windfile]")
{
    // Nodes every 0.05° about (10° E, 45° N); the projection computed here: x = R cos φ0 Δλ, y = R Δφ.
    const double lon0 = 10.0, lat0 = 45.0, d = 0.05, degree = 3.14159265358979323846 / 180.0, radius = 6371.0088;
    std::ostringstream out;
    out << "lat,lon,u [kn],v [kn]\n";
    for (int j = -3; j <= 3; ++j)
        for (int i = -4; i <= 4; ++i)
            out << lat0 + j * d << "," << lon0 + i * d << "," << 10.0 + i << "," << 2.0 * j << "\n";
    std::istringstream in(out.str());
    const WindGrid g = readWindCsv(in, "lonlat.csv");
    CHECK(g.nx == 9);
    CHECK(g.ny == 7);
    CHECK(g.projection.find("equirectangular") != std::string::npos);
    CHECK_THAT(g.origin.x(), WithinAbs(-4 * d * degree * radius * std::cos(lat0 * degree), 1e-9));
    CHECK_THAT(g.origin.y(), WithinAbs(-3 * d * degree * radius, 1e-9));
    CHECK_THAT(g.spacing.x(), WithinAbs(d * degree * radius * std::cos(lat0 * degree), 1e-9));
    // Knots to km/h; node (i, j) = (0, 0) is the south-west corner.
    CHECK_THAT(g.u[g.index(0, 0, 0)], WithinAbs((10.0 - 4) * 1.852, 1e-9));
    CHECK_THAT(g.v[g.index(8, 6, 0)], WithinAbs(6.0 * 1.852, 1e-9));
    std::istringstream mixed("lon,y,u,v\n0,0,0,0\n");
    CHECK_THROWS_AS(readWindCsv(mixed, "mixed.csv"), DiagnosticError);
}
