#include "cli.h"

#include "zermelo/expression_field.hpp"
#include "zermelo/solver.hpp"

#include "csv_export.h"
#include "main_window.h"
#include "plane_view.h"
#include "scenario_file.h"
#include "settings.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

namespace zermelo::cli {

namespace {

constexpr const char* kDefaultField = "linear-shear";
constexpr const char* kExpressionField = "expr";
// The names the parser knows --u and --v by: "v" is taken by -v, --version.
constexpr const char* kUOption = "u-expression";
constexpr const char* kVOption = "v-expression";
constexpr double kDefaultSpeed = 10.0;

bool isOneOf(const char* arg, std::initializer_list<const char*> names)
{
    for (const char* n : names) {
        const std::size_t len = std::strlen(n);
        if (std::strncmp(arg, n, len) == 0 && (arg[len] == '\0' || arg[len] == '='))
            return true;
    }
    return false;
}

/// A strictly parsed finite double ("1e3", "-0.5"; not "", "abc", "nan", "1,5").
std::optional<double> parseNumber(const QString& text)
{
    bool ok = false;
    const double v = text.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return std::nullopt;
    return v;
}

std::optional<Vec2> parsePoint(const QString& text)
{
    const QStringList parts = text.split(QLatin1Char(','));
    if (parts.size() != 2)
        return std::nullopt;
    const auto x = parseNumber(parts[0]), y = parseNumber(parts[1]);
    if (!x || !y)
        return std::nullopt;
    return Vec2(*x, *y);
}

struct BadInput : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Adds every --param KEY=VALUE to `into` (later ones win); throws BadInput on a malformed one.
void readParams(const QCommandLineParser& p, ParameterMap& into)
{
    for (const QString& kv : p.values("param")) {
        const qsizetype eq = kv.indexOf(QLatin1Char('='));
        if (eq <= 0)
            throw BadInput("--param: expected KEY=VALUE, got '" + kv.toStdString() + "'");
        const QString key = kv.left(eq).trimmed();
        const auto value = parseNumber(kv.mid(eq + 1));
        if (!value)
            throw BadInput("--param " + key.toStdString() + ": '" + kv.mid(eq + 1).toStdString()
                           + "' is not a finite number");
        into[key.toStdString()] = *value;
    }
}

/// The problem described by the flags, without the start point.
struct Problem {
    Scenario scenario;
    SolverOptions options;
};

/// The index of the code point `position` in UTF-8 text, as a byte offset (clamped to the end).
std::size_t byteOffset(const std::string& text, int position)
{
    std::size_t i = 0;
    for (int cp = 0; cp < position && i < text.size(); ++cp) {
        ++i;
        while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80)
            ++i;
    }
    return i;
}

/// "--u "1+foo": unknown name 'foo' (…) at position 2", then the text (a window of it when long)
/// with a caret under the offending character.
std::string expressionMessage(const ExpressionError& e, const std::string& u, const std::string& v)
{
    if (e.which != "u" && e.which != "v")
        return "--param: " + e.message;
    const std::string& text = e.which == "u" ? u : v;
    std::string out = "--" + e.which + " \"" + (text.size() > 60 ? text.substr(0, byteOffset(text, 57)) + "..." : text)
                    + "\": " + e.message;
    if (e.position < 0)
        return out;
    out += " at position " + std::to_string(e.position);
    // The window of at most 70 code points around the position, on one line (tabs and newlines
    // become spaces so that the caret lines up).
    const int from = std::max(0, e.position - 35);
    const std::size_t b0 = byteOffset(text, from), b1 = byteOffset(text, from + 70);
    std::string window = text.substr(b0, b1 - b0);
    std::replace_if(window.begin(), window.end(), [](char c) { return c == '\t' || c == '\n' || c == '\r'; }, ' ');
    out += "\n    " + std::string(from > 0 ? "..." : "") + window + (b1 < text.size() ? "..." : "");
    out += "\n    " + std::string(static_cast<std::size_t>(e.position - from + (from > 0 ? 3 : 0)), ' ') + "^";
    return out;
}

Problem problemFromFlags(const QCommandLineParser& p, bool needStart)
{
    // Without --scenario: exactly the interface of the core issue.
    Problem pr;
    const bool hasExpressions = p.isSet(kUOption) || p.isSet(kVOption);
    const std::string field = p.isSet("field") ? p.value("field").toStdString()
                                               : (hasExpressions ? kExpressionField : kDefaultField);
    const bool isExpression = field == kExpressionField;
    double speed = kDefaultSpeed;
    if (p.isSet("speed")) {
        const auto v = parseNumber(p.value("speed"));
        if (!v)
            throw BadInput("--speed: '" + p.value("speed").toStdString() + "' is not a finite number");
        speed = *v;
    }
    if (!(speed > 0.0))
        throw BadInput("--speed: the airspeed V must be positive");
    ParameterMap params;
    readParams(p, params);
    if (isExpression) {
        if (!p.isSet(kUOption) || !p.isSet(kVOption))
            throw BadInput("--field expr needs both --u EXPR and --v EXPR (the wind in km/h as functions of x, y in km)");
    } else if (hasExpressions) {
        throw BadInput("--u and --v give the wind of --field expr, not of --field " + field);
    } else {
        try {
            pr.scenario.field = makeField(field, params, speed);
        } catch (const std::invalid_argument& e) {
            throw BadInput(e.what());
        }
    }
    pr.scenario.airspeed = speed;
    pr.scenario.target = Vec2::Zero();
    if (p.isSet("to")) {
        const auto to = parsePoint(p.value("to"));
        if (!to)
            throw BadInput("--to: expected X,Y with finite numbers, got '" + p.value("to").toStdString() + "'");
        pr.scenario.target = *to;
    }
    if (needStart) {
        if (!p.isSet("from"))
            throw BadInput("--solve needs the start point: --from X,Y (km)");
        const auto from = parsePoint(p.value("from"));
        if (!from)
            throw BadInput("--from: expected X,Y with finite numbers, got '" + p.value("from").toStdString() + "'");
        pr.scenario.start = *from;
    }
    if (isExpression) {
        // The Jacobian's finite-difference step follows the size of the problem.
        const double size = pr.scenario.target.norm() + (needStart ? (pr.scenario.start - pr.scenario.target).norm() : 0.0);
        const std::string u = p.value(kUOption).toStdString(), v = p.value(kVOption).toStdString();
        const ExpressionFieldResult r = ExpressionField::create(u, v, params, defaultJacobianStep(size));
        if (!r)
            throw BadInput(expressionMessage(*r.error, u, v));
        pr.scenario.field = r.field;
    }
    return pr;
}

constexpr int kIdleTimeoutMs = 60000; // background jobs before an export is rendered
constexpr int kMaxExportSide = 8000;  // pixels
constexpr int kMinExportSide = 16;    // pixels, as the window's export
const QSize kDefaultExportSize(1280, 800);

/// The scenario of --scenario FILE|NAME (or the default one) with the flags given on top of it:
/// --field, --param, --u, --v, --speed, --from and --to override the file's values.
model::ScenarioState stateFromScenario(const QCommandLineParser& p)
{
    model::ScenarioState s = model::ScenarioState::defaults();
    QString source;
    if (p.isSet("scenario")) {
        const QString arg = p.value("scenario");
        const std::optional<QString> path = model::resolveScenario(arg);
        if (!path) {
            QStringList names;
            for (const model::LibraryEntry& e : model::libraryScenarios())
                names << e.name;
            throw BadInput("--scenario: '" + arg.toStdString() + "' is neither a readable file nor a bundled scenario ("
                           + names.join(QStringLiteral(", ")).toStdString() + ")");
        }
        const model::ScenarioFileResult r = model::readScenarioFile(*path);
        if (!r)
            throw BadInput(r.error.toStdString());
        s = *r.state;
        source = model::displayName(*path);
    }
    const bool hasExpressions = p.isSet(kUOption) || p.isSet(kVOption);
    if (p.isSet("field") || hasExpressions) {
        const std::string field = p.isSet("field") ? p.value("field").toStdString() : kExpressionField;
        if (field != kExpressionField && hasExpressions)
            throw BadInput("--u and --v give the wind of --field expr, not of --field " + field);
        if (field != kExpressionField && !findPreset(field))
            throw BadInput("--field: unknown wind field '" + field + "'");
        if (field != s.fieldName) {
            if (field == kExpressionField && (!p.isSet(kUOption) || !p.isSet(kVOption)))
                throw BadInput("--field expr needs both --u EXPR and --v EXPR (the wind in km/h as functions of x, y in km)");
            s.parameters.clear();
            if (const FieldPreset* preset = findPreset(field))
                for (const ParameterSpec& ps : preset->parameters)
                    s.parameters[ps.key] = ps.defaultValue;
            s.fieldName = field;
        }
        if (p.isSet(kUOption))
            s.uExpression = p.value(kUOption).toStdString();
        if (p.isSet(kVOption))
            s.vExpression = p.value(kVOption).toStdString();
    }
    readParams(p, s.parameters);
    if (p.isSet("speed")) {
        const auto v = parseNumber(p.value("speed"));
        if (!v)
            throw BadInput("--speed: '" + p.value("speed").toStdString() + "' is not a finite number");
        if (!(*v > 0.0))
            throw BadInput("--speed: the airspeed V must be positive");
        s.airspeed = *v;
    }
    for (const auto& [flag, point] : {std::pair{"from", &s.start}, std::pair{"to", &s.target}}) {
        if (!p.isSet(flag))
            continue;
        const auto v = parsePoint(p.value(flag));
        if (!v)
            throw BadInput(std::string("--") + flag + ": expected X,Y with finite numbers, got '"
                           + p.value(flag).toStdString() + "'");
        *point = *v;
    }
    // The whole state once more, as a file would be checked, so every combination is refused alike.
    QString error;
    if (!model::ScenarioState::fromJson(s.toJson(), &error)) {
        const QString what = source.isEmpty() ? QStringLiteral("the scenario given by the options")
                                              : QStringLiteral("%1 with the options given").arg(source);
        throw BadInput((what + QStringLiteral(": ") + error).toStdString());
    }
    return s;
}

/// --solve and --solve-batch: the flags alone (the core issue's interface), or on top of --scenario.
Problem problem(const QCommandLineParser& p, bool needStart)
{
    if (!p.isSet("scenario"))
        return problemFromFlags(p, needStart);
    const model::ScenarioState s = stateFromScenario(p);
    Problem pr;
    try {
        pr.scenario = model::coreScenario(s, model::buildField(s), s.start);
    } catch (const std::invalid_argument& e) {
        throw BadInput(e.what());
    }
    return pr;
}

QSize exportSize(const QCommandLineParser& p)
{
    if (!p.isSet("size"))
        return kDefaultExportSize;
    static const QRegularExpression pattern(QStringLiteral("^\\s*(\\d{1,9})\\s*[xX×]\\s*(\\d{1,9})\\s*$"));
    const QRegularExpressionMatch m = pattern.match(p.value("size"));
    const int w = m.hasMatch() ? m.captured(1).toInt() : 0, h = m.hasMatch() ? m.captured(2).toInt() : 0;
    if (w < kMinExportSide || h < kMinExportSide || w > kMaxExportSide || h > kMaxExportSide)
        throw BadInput("--size: expected WxH in pixels with each side from " + std::to_string(kMinExportSide) + " to "
                       + std::to_string(kMaxExportSide) + ", got '" + p.value("size").toStdString() + "'");
    return QSize(w, h);
}

/// Renders the scenario with the window's own drawing code: an unshown MainWindow with its plane
/// view at the export size, every background job finished, then MainWindow::exportView.
int runExports(const QCommandLineParser& p, std::FILE* out, std::FILE* err)
{
    const struct {
        const char* option;
        const char* suffix;
    } images[] = {{"export-png", "png"}, {"export-pdf", "pdf"}, {"export-svg", "svg"}};
    for (const auto& image : images)
        if (p.isSet(image.option) && QFileInfo(p.value(image.option)).suffix().toLower() != QLatin1String(image.suffix))
            throw BadInput(std::string("--") + image.option + ": the file name must end in ." + image.suffix + ", got '"
                           + p.value(image.option).toStdString() + "'");
    const QSize size = exportSize(p);
    const model::ScenarioState state = stateFromScenario(p);
    if (!qobject_cast<QApplication*>(QCoreApplication::instance())) {
        std::fputs("zermelo-navigator: the exports need a QApplication (see cli::modeFor)\n", err);
        return ExitBadInput;
    }

    // The window's settings in a throw-away file: the user's session neither shows nor changes.
    QTemporaryDir settingsDir;
    model::Settings::useStorageFile(settingsDir.isValid() ? settingsDir.filePath(QStringLiteral("settings.ini")) : QString());
    int code = ExitOk;
    {
        ui::MainWindow window;
        window.setRenderSize(size);
        window.document()->loadState(state, QStringLiteral("Command line"));
        if (!window.waitUntilIdle(kIdleTimeoutMs))
            std::fprintf(err, "zermelo-navigator: the background computations did not finish within %d s; the "
                              "drawing may lack some overlays\n",
                         kIdleTimeoutMs / 1000);
        for (const auto& image : images) {
            if (!p.isSet(image.option))
                continue;
            const QString path = p.value(image.option);
            QString error;
            if (!window.exportView(path, size, &error)) {
                std::fprintf(err, "zermelo-navigator: --%s: %s\n", image.option, qPrintable(error));
                code = ExitBadInput;
            } else {
                std::fprintf(out, "Wrote %s (%d x %d)\n", qPrintable(QDir::toNativeSeparators(path)), size.width(),
                             size.height());
            }
        }
        if (p.isSet("export-csv")) {
            const QString path = p.value("export-csv");
            QString error;
            if (!model::writePathCsv(*window.document(), path, &error)) {
                std::fprintf(err, "zermelo-navigator: --export-csv: %s\n", qPrintable(error));
                if (code == ExitOk)
                    code = window.document()->solution() ? ExitBadInput : ExitNoPath;
            } else {
                std::fprintf(out, "Wrote %s\n", qPrintable(QDir::toNativeSeparators(path)));
            }
        }
    }
    model::Settings::useStorageFile(QString());
    return code;
}

QJsonValue jsonNumber(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }

QByteArray solutionJson(const Solution& s)
{
    QJsonObject o;
    o["status"] = QString::fromLatin1(statusName(s.status));
    o["message"] = QString::fromStdString(s.message);
    o["time"] = jsonNumber(s.travelTime);
    o["heading_start"] = jsonNumber(s.headingAtStart);
    o["heading_end"] = jsonNumber(s.headingAtTarget);
    o["method"] = QString::fromLatin1(methodName(s.method));
    QJsonArray list;
    for (const auto& e : s.candidates)
        list.append(QJsonObject{{"time", jsonNumber(e.time)},
                                {"heading_start", jsonNumber(e.headingStart)},
                                {"heading_end", jsonNumber(e.headingEnd)}});
    o["extremals"] = list;
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

double degrees(double rad) { return rad * 180.0 / kPi; }

std::string solutionText(const Scenario& sc, const Solution& s)
{
    char buf[512];
    std::string out;
    std::snprintf(buf, sizeof buf, "Field %s, V = %g km/h, A = (%g, %g) km, B = (%g, %g) km\n",
                  sc.field ? sc.field->name().c_str() : "?", sc.airspeed, sc.start.x(), sc.start.y(),
                  sc.target.x(), sc.target.y());
    out += buf;
    if (const auto* expr = dynamic_cast<const ExpressionField*>(sc.field.get())) {
        out += "Wind: u = " + expr->uExpression() + ", v = " + expr->vExpression();
        for (const auto& [key, value] : expr->parameters()) {
            std::snprintf(buf, sizeof buf, ", %s = %.15g", key.c_str(), value);
            out += buf;
        }
        out += '\n';
    }
    if (!s) {
        std::snprintf(buf, sizeof buf, "No path (%s, %s): %s\n", statusName(s.status), methodName(s.method),
                      s.message.c_str());
        return out + buf;
    }
    std::snprintf(buf, sizeof buf, "Minimum time: %.10g h (%.4f min), by the %s method\n", s.travelTime,
                  60.0 * s.travelTime, methodName(s.method));
    out += buf;
    std::snprintf(buf, sizeof buf, "Heading at A: %.6f° (%.10g rad); on arrival at B: %.6f° (%.10g rad)\n",
                  degrees(s.headingAtStart), s.headingAtStart, degrees(s.headingAtTarget), s.headingAtTarget);
    out += buf;
    std::snprintf(buf, sizeof buf, "Extremals through A and B: %zu\n", s.candidates.size());
    out += buf;
    for (std::size_t i = 0; i < s.candidates.size(); ++i) {
        const auto& e = s.candidates[i];
        std::snprintf(buf, sizeof buf, "  %zu. T = %.10g h, heading at A %.4f°, at B %.4f°%s\n", i + 1, e.time,
                      degrees(e.headingStart), degrees(e.headingEnd), i == 0 ? "  (fastest)" : "");
        out += buf;
    }
    return out;
}

int runSolve(const QCommandLineParser& p, std::FILE* out, std::FILE* err)
{
    Problem pr = problem(p, true);
    const Solution s = solve(pr.scenario, pr.options);
    if (s.status == SolveStatus::InvalidInput)
        std::fprintf(err, "zermelo-navigator: invalid input: %s\n", s.message.c_str());
    if (p.isSet("json")) {
        const QByteArray json = solutionJson(s);
        std::fwrite(json.constData(), 1, static_cast<std::size_t>(json.size()), out);
    } else {
        std::fputs(solutionText(pr.scenario, s).c_str(), out);
    }
    if (s.status == SolveStatus::InvalidInput)
        return ExitBadInput;
    return s ? ExitOk : ExitNoPath;
}

void appendNumber(std::string& line, double v)
{
    if (std::isfinite(v)) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.15g", v);
        line += buf;
    }
}

int runBatch(const QCommandLineParser& p, std::FILE* out, std::FILE* err)
{
    Problem pr = problem(p, false);
    pr.options.pathSamples = 0; // tables need no paths
    QFile file(p.value("solve-batch"));
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        std::fprintf(err, "zermelo-navigator: --solve-batch: cannot read '%s': %s\n",
                     qPrintable(file.fileName()), qPrintable(file.errorString()));
        return ExitBadInput;
    }
    std::string buffer = "x,y,status,time,heading_start,heading_end,n_extremals\n";
    int lineNo = 0;
    while (!file.atEnd()) {
        const QString raw = QString::fromUtf8(file.readLine()).trimmed();
        ++lineNo;
        if (raw.isEmpty())
            continue;
        const QStringList cells = raw.split(QLatin1Char(','));
        std::optional<double> x, y;
        if (cells.size() == 2) {
            x = parseNumber(cells[0]);
            y = parseNumber(cells[1]);
        }
        if (lineNo == 1 && (!x || !y) && cells.size() == 2 && !cells[0].isEmpty() && cells[0][0].isLetter())
            continue; // a header line
        std::string line;
        if (!x || !y) {
            // Keep the row, quoted, so the output still lines up with the input.
            QString cell = raw;
            cell.replace(QLatin1Char('"'), QStringLiteral("\"\""));
            line = '"';
            line += cell.toStdString();
            line += "\",,invalid-input,,,,0\n";
            std::fprintf(err, "zermelo-navigator: %s line %d: expected x,y with finite numbers\n",
                         qPrintable(file.fileName()), lineNo);
            buffer += line;
            continue;
        }
        pr.scenario.start = Vec2(*x, *y);
        const Solution s = solve(pr.scenario, pr.options);
        appendNumber(line, *x);
        line += ',';
        appendNumber(line, *y);
        line += ',';
        line += statusName(s.status);
        line += ',';
        appendNumber(line, s.travelTime);
        line += ',';
        appendNumber(line, s.headingAtStart);
        line += ',';
        appendNumber(line, s.headingAtTarget);
        line += ',';
        line += std::to_string(s.candidates.size());
        line += '\n';
        buffer += line;
        if (buffer.size() > (1u << 16)) {
            std::fwrite(buffer.data(), 1, buffer.size(), out);
            buffer.clear();
        }
    }
    std::fwrite(buffer.data(), 1, buffer.size(), out);
    return ExitOk;
}

QString libraryNames()
{
    QStringList names;
    for (const model::LibraryEntry& e : model::libraryScenarios())
        names << e.name;
    return names.join(QStringLiteral(", "));
}

QString fieldHelp()
{
    QString text = QStringLiteral("Wind fields (--field NAME, parameters with --param KEY=VALUE):\n");
    for (const auto& preset : fieldPresets()) {
        text += QStringLiteral("  %1: %2\n").arg(QString::fromStdString(preset.name), QString::fromStdString(preset.description));
        for (const auto& ps : preset.parameters)
            text += QStringLiteral("      %1 = %2 (default): %3\n")
                        .arg(QString::fromStdString(ps.key))
                        .arg(ps.defaultValue)
                        .arg(QString::fromStdString(ps.description));
    }
    text += QStringLiteral(
        "  expr: your own wind, u = --u EXPR, v = --v EXPR (km/h), in x and y (km), the constants pi and e\n"
        "      and the --param KEY=VALUE names, e.g. --field expr --u \"-k*y\" --v \"0\" --param k=10;\n"
        "      + - * / ^, comparisons, && ||, c ? a : b and the functions sin cos tan asin acos atan atan2\n"
        "      sinh cosh tanh asinh acosh atanh exp log (= ln) log10 log2 sqrt abs sign rint floor ceil\n"
        "      hypot pow min max sum avg\n");
    return text;
}

/// --u and --v under the parser's names for them (QCommandLineParser reserves "v" for -v,
/// --version): "--v EXPR" and "--v=EXPR" become "--v-expression …". Option values are skipped.
QStringList withExpressionOptions(const QStringList& arguments)
{
    static const QStringList valued = {"solve-batch", "field", "param", "speed", "from", "to", "u", "v", "scenario",
                                       "export-png", "export-pdf", "export-svg", "export-csv", "size"};
    QStringList out;
    bool value = false, positional = false;
    for (qsizetype i = 0; i < arguments.size(); ++i) {
        QString a = arguments[i];
        if (i == 0 || value || positional) {
            value = false;
            out << a;
            continue;
        }
        if (a == QLatin1String("--")) {
            positional = true;
            out << a;
            continue;
        }
        if (a.startsWith(QLatin1String("--"))) {
            const QString name = a.mid(2).section(QLatin1Char('='), 0, 0);
            const bool inlineValue = a.contains(QLatin1Char('='));
            if (name == QLatin1String("u") || name == QLatin1String("v"))
                a = QStringLiteral("--%1%2").arg(QLatin1String(name == QLatin1String("u") ? kUOption : kVOption),
                                                 inlineValue ? a.mid(a.indexOf(QLatin1Char('='))) : QString());
            value = !inlineValue && valued.contains(name);
        }
        out << a;
    }
    return out;
}

} // namespace

Mode modeFor(int argc, char** argv)
{
    Mode mode = Mode::Window;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--") == 0)
            break;
        if (isOneOf(argv[i], {"--help", "-h", "--help-all", "--version", "-v"}))
            return Mode::Console;
        if (isOneOf(argv[i], {"--export-png", "--export-pdf", "--export-svg", "--export-csv"}))
            mode = Mode::Render;
        else if (mode == Mode::Window && isOneOf(argv[i], {"--solve", "--solve-batch", "--scenario", "--size"}))
            mode = Mode::Console;
    }
    return mode;
}

int run(const QStringList& arguments, std::FILE* out, std::FILE* err)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Zermelo Navigator: the time-optimal path of an airship at constant airspeed through a stationary "
        "wind field. Without options it opens the window.\n\n")
        + fieldHelp()
        + QStringLiteral(
            "\nScenario files (--scenario FILE or NAME): the JSON the window saves, or a bundled scenario by\n"
            "name (%1). The options given on top of it override its values.\n"
            "\nExports (the window's drawing, rendered without a display): --export-png/--export-pdf/\n"
            "--export-svg FILE at --size WxH (default %2x%3, each side %4 to %5 pixels), --export-csv FILE for\n"
            "the optimal path (t,x,y,beta,u,v,ground_speed,H: h, km, km, rad, km/h, km/h, km/h, 1). They can be\n"
            "combined, and wait up to %6 s\n"
            "for the background computations.\n"
            "\nExit codes: 0 success; 1 no path (--solve; --export-csv without an optimal path); 2 bad\n"
            "arguments or input, the reason on standard error (for a scenario file: the file and the key).\n")
              .arg(libraryNames())
              .arg(kDefaultExportSize.width())
              .arg(kDefaultExportSize.height())
              .arg(kMinExportSide)
              .arg(kMaxExportSide)
              .arg(kIdleTimeoutMs / 1000));
    p.addOptions({
        {"solve", "Solve one start point (--from) and print the result."},
        {"solve-batch", "Solve every start point x,y of FILE.csv; writes CSV to standard output.", "FILE.csv"},
        {"field", "Wind field preset (default linear-shear).", "NAME"},
        {"param", "Field parameter, repeatable (e.g. h=1).", "KEY=VALUE"},
        {"speed", "Airspeed V in km/h (default 10).", "V"},
        {"from", "Start point A in km.", "X,Y"},
        {"to", "Target point B in km (default 0,0).", "X,Y"},
        {"json", "With --solve: print the result as JSON."},
        {"scenario", "A scenario file, or a bundled scenario by name, for --solve, --solve-batch and the exports.",
         "FILE|NAME"},
        {"export-png", "Render the plane view to a PNG image.", "FILE.png"},
        {"export-pdf", "Render the plane view to a PDF document.", "FILE.pdf"},
        {"export-svg", "Render the plane view to an SVG drawing.", "FILE.svg"},
        {"export-csv", "Write the optimal path as CSV.", "FILE.csv"},
        {"size", "Size of --export-png/-pdf/-svg in pixels (default 1280x800).", "WxH"},
    });
    // Documented in the description above as --u EXPR and --v EXPR.
    for (const char* name : {kUOption, kVOption}) {
        QCommandLineOption o(QString::fromLatin1(name), QStringLiteral("With --field expr: u(x, y) or v(x, y)."),
                             QStringLiteral("EXPR"));
        o.setFlags(QCommandLineOption::HiddenFromHelp);
        p.addOption(o);
    }
    const QCommandLineOption help = p.addHelpOption();
    const QCommandLineOption version = p.addVersionOption();
    if (!p.parse(withExpressionOptions(arguments))) {
        std::fprintf(err, "zermelo-navigator: %s\n", qPrintable(p.errorText()));
        return ExitBadInput;
    }
    if (p.isSet(help)) {
        std::fputs(qPrintable(p.helpText()), out);
        return ExitOk;
    }
    if (p.isSet(version)) {
        std::fprintf(out, "zermelo-navigator %s\n", ZERMELO_VERSION);
        return ExitOk;
    }
    if (!p.positionalArguments().isEmpty()) {
        std::fprintf(err, "zermelo-navigator: unexpected argument '%s'\n", qPrintable(p.positionalArguments().front()));
        return ExitBadInput;
    }
    if (p.isSet("solve") && p.isSet("solve-batch")) {
        std::fputs("zermelo-navigator: --solve and --solve-batch exclude each other\n", err);
        return ExitBadInput;
    }
    const bool exports = p.isSet("export-png") || p.isSet("export-pdf") || p.isSet("export-svg") || p.isSet("export-csv");
    if (exports && (p.isSet("solve") || p.isSet("solve-batch"))) {
        std::fputs("zermelo-navigator: the exports and --solve/--solve-batch exclude each other\n", err);
        return ExitBadInput;
    }
    if (p.isSet("size") && !(p.isSet("export-png") || p.isSet("export-pdf") || p.isSet("export-svg"))) {
        std::fputs("zermelo-navigator: --size needs --export-png, --export-pdf or --export-svg\n", err);
        return ExitBadInput;
    }
    try {
        if (p.isSet("solve"))
            return runSolve(p, out, err);
        if (p.isSet("solve-batch"))
            return runBatch(p, out, err);
        if (exports)
            return runExports(p, out, err);
    } catch (const BadInput& e) {
        std::fprintf(err, "zermelo-navigator: %s\n", e.what());
        return ExitBadInput;
    }
    std::fputs("zermelo-navigator: nothing to do (use --solve, --solve-batch or an --export option; see --help)\n", err);
    return ExitBadInput;
}

} // namespace zermelo::cli
