#include "fuzz_entry.h"

#include "cli_options.h"
#include "cli_solve.h"
#include "scenario_file.h"

#include <zermelo/fields/expression_field.hpp>
#include <zermelo/fields/wind_file.hpp>

#include <QBuffer>
#include <QJsonObject>
#include <QStringList>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <string_view>
#include <vector>

namespace zermelo::fuzz {

namespace {

std::string_view takeLine(std::string_view& in)
{
    const std::size_t n = in.find('\n');
    const std::string_view line = in.substr(0, n);
    in = n == std::string_view::npos ? std::string_view() : in.substr(n + 1);
    return line;
}

/// "k=1,r0=2": names and values as given (a value that is no number becomes NaN, which the
/// field must refuse).
ParameterMap parseParameters(std::string_view text)
{
    ParameterMap params;
    while (!text.empty()) {
        const std::size_t comma = text.find(',');
        const std::string_view item = text.substr(0, comma);
        text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
        const std::size_t eq = item.find('=');
        if (eq == std::string_view::npos)
            continue;
        const std::string_view value = item.substr(eq + 1);
        double v = std::numeric_limits<double>::quiet_NaN();
        std::from_chars(value.data(), value.data() + value.size(), v);
        params[std::string(item.substr(0, eq))] = v;
    }
    return params;
}

/// An output stream in memory (glibc's open_memstream), closed and freed with the object.
struct MemoryStream {
    char* data = nullptr;
    std::size_t size = 0;
    std::FILE* file = open_memstream(&data, &size);
    std::string text()
    {
        std::fflush(file);
        return std::string(data, size);
    }
    ~MemoryStream()
    {
        std::fclose(file);
        std::free(data);
    }
};

} // namespace

std::string expression(const std::uint8_t* data, std::size_t size)
{
    std::string_view in(reinterpret_cast<const char*>(data), size);
    const std::string_view u = takeLine(in), v = takeLine(in);
    const ParameterMap params = parseParameters(takeLine(in));
    const ExpressionFieldResult r = ExpressionField::create(u, v, params);
    if (!r) {
        if (!r.error)
            return "neither a field nor an error";
        const ExpressionError& e = *r.error;
        if (e.message.empty())
            return "a refusal without a message";
        if (e.which != "u" && e.which != "v" && e.which != "parameter")
            return "a refusal naming '" + e.which + "'";
        const std::size_t length = e.which == "u" ? u.size() : e.which == "v" ? v.size() : 0;
        if (e.position < -1 || (e.position >= 0 && static_cast<std::size_t>(e.position) > length))
            return "position " + std::to_string(e.position) + " outside the text of " + e.which;
        return {};
    }
    std::vector<Vec2> points{{0.0, 0.0}, {1.5, -1.0}, {-1e308, 1e308}, {kNaN, 0.0}, {1e-320, -0.0}};
    for (std::size_t i = 0; i + 2 * sizeof(double) <= in.size() && points.size() < 37; i += 2 * sizeof(double)) {
        double xy[2];
        std::memcpy(xy, in.data() + i, sizeof xy);
        points.emplace_back(xy[0], xy[1]);
    }
    const ExpressionField& field = *r.field;
    for (const Vec2& p : points) {
        Vec2 w = field.velocity(p, kStationaryTime);
        Mat2 j = field.jacobian(p, kStationaryTime);
        WindCurvature c;
        field.velocityJacobianCurvature(p, kStationaryTime, w, j, c);
    }
    (void)scanForNonFinite(field, Box{-2.0, 2.0, -2.0, 2.0}, 4);
    return {};
}

std::string scenarioFile(const std::uint8_t* data, std::size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const QString name = QStringLiteral("fuzz.json");
    const model::ScenarioFileResult r = model::parseScenarioBytes(bytes, name);
    if (!r) {
        if (!r.error.startsWith(name + QStringLiteral(": ")) || r.error.size() <= name.size() + 2)
            return "a refusal that does not name the file: " + r.error.toStdString();
        return {};
    }
    if (!r.error.isEmpty())
        return "a state with an error: " + r.error.toStdString();
    const model::ScenarioState& state = *r.state;
    if (const auto problem = model::validateState(state))
        return "an accepted state that does not validate: " + problem->text().toStdString();
    try {
        const WindFieldPtr field = model::buildField(state);
        (void)field->velocity(state.start, kStationaryTime);
    } catch (const std::exception& e) {
        return std::string("an accepted state whose field is refused: ") + e.what();
    }
    QString error;
    const auto again = model::ScenarioState::fromJson(state.toJson(), &error);
    if (!again)
        return "the saved form of an accepted state is refused: " + error.toStdString();
    if (!(*again == state))
        return "the saved form of an accepted state reads back different";
    return {};
}

std::string batchCsv(const std::uint8_t* data, std::size_t size)
{
    QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    QBuffer input(&bytes);
    input.open(QIODevice::ReadOnly | QIODevice::Text);
    long rows = 0;
    for (const QByteArray& line : bytes.split('\n'))
        rows += !QString::fromUtf8(line).trimmed().isEmpty();
    cli::Request request;
    request.action = cli::Action::Batch;
    request.state = model::ScenarioState::defaults();
    MemoryStream out, err;
    const int code = cli::runBatch(request, input, QStringLiteral("fuzz.csv"), out.file, err.file);
    if (code != cli::ExitOk)
        return "exit code " + std::to_string(code);
    const std::string text = out.text();
    if (!text.empty() && text.back() != '\n')
        return "the table does not end with a line break";
    // One table line per non-empty input line; a header line (the first) may be skipped.
    long lines = 0;
    for (char c : text)
        lines += c == '\n';
    const long produced = lines - 1;
    if (produced != rows && produced != rows - 1)
        return "table rows " + std::to_string(produced) + " for " + std::to_string(rows) + " input rows";
    return {};
}

std::string commandLine(const std::uint8_t* data, std::size_t size)
{
    QStringList arguments{QStringLiteral("zermelo-navigator")};
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    if (!bytes.isEmpty())
        for (const QByteArray& a : bytes.split('\0'))
            arguments << QString::fromUtf8(a);
    try {
        const cli::Request r = cli::parseRequest(arguments);
        if (r.action == cli::Action::Solve || r.action == cli::Action::Batch)
            (void)cli::buildField(r)->velocity(r.state.start, kStationaryTime);
    } catch (const cli::BadInput& e) {
        if (std::strlen(e.what()) == 0)
            return "a refusal without a reason";
    }
    return {};
}

std::string windCsv(const std::uint8_t* data, std::size_t size)
{
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    WindGrid g;
    try {
        g = readWindCsv(in, "fuzz.csv");
    } catch (const DiagnosticError& e) {
        return describe(e.diagnostic()).find("fuzz.csv") == std::string::npos ? "a refusal that does not name the file: " + std::string(e.what())
                                                                               : std::string();
    }
    if (validateWindGrid(g))
        return "an accepted grid that is not valid";
    const GriddedWindField field(g);
    const double t = g.times.front();
    for (int j = 0; j < g.ny; j += std::max(1, g.ny / 8))
        for (int i = 0; i < g.nx; i += std::max(1, g.nx / 8)) {
            const Vec2 p = g.origin + Vec2(i * g.spacing.x(), j * g.spacing.y());
            const Vec2 w = field.velocity(p, t), given(g.u[g.index(i, j, 0)], g.v[g.index(i, j, 0)]);
            const double scale = 1.0 + given.norm();
            if (!isFinite(w) || (w - given).norm() > 1e-6 * scale)
                return "the field does not give back a node's wind";
        }
    const Box e = field.extent();
    const Vec2 mid(0.5 * (e.xMin + e.xMax), 0.5 * (e.yMin + e.yMax));
    if (!isFinite(field.velocity(mid, t)))
        return "no wind inside the extent";
    if (isFinite(field.velocity(Vec2(e.xMax + e.width(), mid.y()), t)))
        return "a wind outside the extent";
    return {};
}

} // namespace zermelo::fuzz
