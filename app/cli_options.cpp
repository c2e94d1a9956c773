#include "cli_options.h"

#include "cli_output.h"

#include "scenario_file.h"

#include <zermelo/fields/expression_field.hpp>

#include <QCommandLineParser>
#include <QFileInfo>
#include <QRegularExpression>

#include <charconv>
#include <cmath>
#include <string>

namespace zermelo::cli {

namespace {

// The names the parser knows --u and --v by: "v" is taken by -v, --version.
constexpr const char* kUOption = "u-expression";
constexpr const char* kVOption = "v-expression";

std::string str(const QString& s) { return s.toStdString(); }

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

/// The arguments as the parser reads them: Qt's own options left out (with their values), and
/// --u and --v under the parser's names for them (QCommandLineParser reserves "v" for -v,
/// --version): "--v EXPR" and "--v=EXPR" become "--v-expression …". Option values are skipped.
QStringList forTheParser(const QStringList& arguments)
{
    static const QStringList valued = {"solve-batch", "field", "wind-file", "param", "speed", "depart", "from", "to", "obstacle",
                                       "u", "v", "scenario",
                                       "export-png", "export-pdf", "export-svg", "export-csv", "size",
                                       "export-handout", "export-map", "map-box", "map-size"};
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
        bool qtValue = false;
        if (isQtOption(a, &qtValue)) {
            i += qtValue ? 1 : 0;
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

void addOptions(QCommandLineParser& p)
{
    p.setApplicationDescription(helpDescription());
    p.addOptions({
        {"solve", "Solve one start point (--from) and print the result."},
        {"solve-batch", "Solve every start point x,y of FILE.csv; writes CSV to standard output.", "FILE.csv"},
        {"field", "Wind field preset (default linear-shear).", "NAME"},
        {"wind-file", "The wind from a data file instead of a preset: a CSV grid (x,y[,t],u,v or lon,lat[,t],u,v), "
                      "NetCDF (CF conventions) or GRIB (the 10 m wind); the format is read from the content.", "FILE"},
        {"param", "Field parameter, repeatable (e.g. h=1).", "KEY=VALUE"},
        {"speed", "Airspeed V in km/h (default 10).", "V"},
        {"depart", "Departure time from A in hours on the wind's clock t (default 0); it matters for a wind that "
                   "changes with time (tidal, moving-vortex, double-gyre, or --u/--v using t). The arrival is at "
                   "T0 + the flight time.", "T0"},
        {"from", "Start point A in km.", "X,Y"},
        {"to", "Target point B in km (default 0,0).", "X,Y"},
        {"obstacle", "A no-fly zone, repeatable: circle:CX,CY,R or polygon:X1,Y1;X2,Y2;X3,Y3... (km; quote it, ';' "
                     "is the shell's), added to a scenario file's zones. The text output lists the zones, the JSON "
                     "output has them under \"obstacles\" as a scenario file does: {\"circle\": {\"center\": [x, y], "
                     "\"radius\": r}} or {\"polygon\": [[x, y], ...]}.", "SPEC"},
        {"json", "With --solve: print the result as JSON."},
        {"scenario", "A scenario file, or a bundled scenario by name, for --solve, --solve-batch and the exports, or alone to open it in the window.",
         "FILE|NAME"},
        {"export-png", "Render the plane view to a PNG image.", "FILE.png"},
        {"export-pdf", "Render the plane view to a PDF document.", "FILE.pdf"},
        {"export-svg", "Render the plane view to an SVG drawing.", "FILE.svg"},
        {"export-csv", "Write the optimal path as CSV.", "FILE.csv"},
        {"export-handout", "Write a one-page handout for the class: the plane view, the scenario, the results and the "
                           "heading plot on an A4 page of PDF.", "FILE.pdf"},
        {"size", "Size of --export-png/-pdf/-svg in pixels (default 1280x800).", "WxH"},
        {"export-map", "Write the minimum time to go to B, from the fan of extremals into B, as CSV (x,y,time,error "
                       "per cell centre, h; time empty where B cannot be reached, error the estimated error).", "FILE.csv"},
        {"map-box", "With --export-map: the region in km (default: the scenario's view).", "X0,X1,Y0,Y1"},
        {"map-size", "With --export-map: cells a side (default 256).", "N"},
    });
    // Documented in the description as --u EXPR and --v EXPR.
    for (const char* name : {kUOption, kVOption}) {
        QCommandLineOption o(QString::fromLatin1(name), QStringLiteral("With --field expr: u(x, y) or v(x, y)."),
                             QStringLiteral("EXPR"));
        o.setFlags(QCommandLineOption::HiddenFromHelp);
        p.addOption(o);
    }
}

/// The options that set up a scenario for --solve, --solve-batch and the exports.
constexpr const char* kScenarioFlags[] = {"field", "wind-file", "param", "speed", "depart", "from", "to", "obstacle", "json",
                                          kUOption, kVOption};

/// The flag as the user typed it: --u and --v for the parser's names of them.
std::string flagName(const QString& name)
{
    if (name == QLatin1String(kUOption))
        return "--u";
    if (name == QLatin1String(kVOption))
        return "--v";
    return (name.size() == 1 ? "-" : "--") + str(name);
}

/// No action flag: the window, on --scenario or on one positional FILE (the desktop's %f).
Action windowAction(const QCommandLineParser& p)
{
    const QStringList files = p.positionalArguments();
    if (files.size() > 1)
        throw BadInput("unexpected argument '" + str(files[1]) + "' (the window opens one scenario file)");
    if (!files.isEmpty() && p.isSet("scenario"))
        throw BadInput("unexpected argument '" + str(files[0]) + "': --scenario names the scenario already");
    if (!files.isEmpty() && !QFileInfo(files[0]).isFile())
        throw BadInput("'" + str(files[0]) + "' is not a file (the window opens a scenario file given by its name)");
    for (const char* flag : kScenarioFlags)
        if (p.isSet(QString::fromLatin1(flag)))
            throw BadInput(flagName(QString::fromLatin1(flag))
                           + " needs --solve, --solve-batch or an --export option (the window opens a scenario as it is)");
    return Action::Window;
}

/// The action the flags ask for; the combinations that exclude each other are refused.
Action actionOf(const QCommandLineParser& p)
{
    const bool exports = p.isSet("export-png") || p.isSet("export-pdf") || p.isSet("export-svg") || p.isSet("export-csv")
        || p.isSet("export-handout") || p.isSet("export-map");
    const bool action = exports || p.isSet("solve") || p.isSet("solve-batch");
    if (action && !p.positionalArguments().isEmpty())
        throw BadInput("unexpected argument '" + str(p.positionalArguments().front())
                       + "' (a scenario file for --solve, --solve-batch and the exports goes with --scenario)");
    if (p.isSet("solve") && p.isSet("solve-batch"))
        throw BadInput("--solve and --solve-batch exclude each other");
    if (exports && (p.isSet("solve") || p.isSet("solve-batch")))
        throw BadInput("the exports and --solve/--solve-batch exclude each other");
    if (p.isSet("size") && !(p.isSet("export-png") || p.isSet("export-pdf") || p.isSet("export-svg")))
        throw BadInput("--size needs --export-png, --export-pdf or --export-svg");
    if ((p.isSet("map-box") || p.isSet("map-size")) && !p.isSet("export-map"))
        throw BadInput("--map-box and --map-size need --export-map");
    if (p.isSet("solve"))
        return Action::Solve;
    if (p.isSet("solve-batch"))
        return Action::Batch;
    if (exports)
        return Action::Export;
    return windowAction(p);
}

/// The parser's refusal: an unknown option as it was typed, anything else in Qt's words.
std::string parseError(const QCommandLineParser& p)
{
    const QStringList unknown = p.unknownOptionNames();
    if (!unknown.isEmpty())
        return "unknown option '" + flagName(unknown.front()) + "'";
    QString text = p.errorText();
    if (text.endsWith(QLatin1Char('.')))
        text.chop(1);
    return str(text.left(1).toLower() + text.mid(1));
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
                       + std::to_string(kMaxExportSide) + ", got '" + str(p.value("size")) + "'");
    return QSize(w, h);
}

Exports exportsOf(const QCommandLineParser& p)
{
    Exports e;
    const struct {
        const char* option;
        const char* suffix;
        QString* path;
    } images[] = {{"export-png", "png", &e.png},
                  {"export-pdf", "pdf", &e.pdf},
                  {"export-svg", "svg", &e.svg},
                  {"export-handout", "pdf", &e.handout}};
    for (const auto& image : images) {
        if (!p.isSet(image.option))
            continue;
        *image.path = p.value(image.option);
        if (QFileInfo(*image.path).suffix().toLower() != QLatin1String(image.suffix))
            throw BadInput(std::string("--") + image.option + ": the file name must end in ." + image.suffix + ", got '"
                           + str(*image.path) + "'");
    }
    e.csv = p.value("export-csv");
    e.size = exportSize(p);
    e.map = p.value("export-map");
    if (p.isSet("map-box")) {
        const QStringList parts = p.value("map-box").split(QLatin1Char(','));
        std::optional<double> v[4];
        for (qsizetype k = 0; k < parts.size() && k < 4; ++k)
            v[k] = parseNumber(parts[k]);
        const bool numbers = parts.size() == 4 && v[0] && v[1] && v[2] && v[3];
        const Box box = numbers ? Box{*v[0], *v[1], *v[2], *v[3]} : Box{};
        if (!numbers || !box.valid() || !admissiblePoint({box.xMin, box.yMin}) || !admissiblePoint({box.xMax, box.yMax}))
            throw BadInput("--map-box: expected X0,X1,Y0,Y1 in km with X0 < X1, Y0 < Y1, each within ±"
                           + std::to_string(static_cast<long long>(kMaxCoordinate)) + ", got '" + str(p.value("map-box"))
                           + "'");
        e.mapBox = box;
    }
    if (p.isSet("map-size")) {
        bool ok = false;
        const int n = p.value("map-size").trimmed().toInt(&ok);
        if (!ok || n < 2 || n > kMaxMapSize)
            throw BadInput("--map-size: expected a whole number of cells from 2 to " + std::to_string(kMaxMapSize)
                           + ", got '" + str(p.value("map-size")) + "'");
        e.mapSize = n;
    }
    return e;
}

/// The file of --scenario FILE|NAME: the file, or the bundled scenario of that name.
QString scenarioPath(const QCommandLineParser& p)
{
    const QString arg = p.value("scenario");
    const std::optional<QString> path = model::resolveScenario(arg);
    if (!path)
        throw BadInput("--scenario: '" + str(arg) + "' is neither a readable file nor a bundled scenario ("
                       + str(libraryNames()) + ")");
    return *path;
}

/// The state of --scenario FILE|NAME, or the defaults without it; the file's name in *source.
model::ScenarioState baseState(const QCommandLineParser& p, QString* source)
{
    if (!p.isSet("scenario"))
        return model::ScenarioState::defaults();
    const QString path = scenarioPath(p);
    const model::ScenarioFileResult r = model::readScenarioFile(path);
    if (!r)
        throw BadInput(str(r.error));
    *source = model::displayName(path);
    return *r.state;
}

/// --field, --u and --v on top of the state: another field starts from its preset's defaults.
void applyField(const QCommandLineParser& p, model::ScenarioState& s)
{
    const bool hasExpressions = p.isSet(kUOption) || p.isSet(kVOption);
    if (p.isSet("wind-file")) {
        if (p.isSet("field") || hasExpressions)
            throw BadInput("--wind-file gives the wind: --field, --u and --v cannot be given with it");
        const QString file = p.value("wind-file");
        if (file.isEmpty())
            throw BadInput("--wind-file: expected the path of a wind file");
        s.fieldName = model::kWindFileFieldName;
        s.parameters.clear();
        s.windFile = QFileInfo(file).absoluteFilePath();
        return;
    }
    if (!p.isSet("field") && !hasExpressions)
        return;
    const std::string field = p.isSet("field") ? str(p.value("field")) : kExpressionFieldName;
    const bool expression = field == kExpressionFieldName;
    if (!expression && hasExpressions)
        throw BadInput("--u and --v give the wind of --field expr, not of --field " + field);
    if (!expression && !findPreset(field))
        throw BadInput("--field: " + describe(*checkParameters(field, {})));
    if (field != s.fieldName) {
        if (expression && (!p.isSet(kUOption) || !p.isSet(kVOption)))
            throw BadInput("--field expr needs both --u EXPR and --v EXPR (the wind in km/h as functions of x, y in km)");
        s.parameters.clear();
        if (const FieldPreset* preset = findPreset(field))
            for (const ParameterSpec& ps : preset->parameters)
                s.parameters[ps.key] = ps.defaultValue;
        s.fieldName = field;
    }
    if (p.isSet(kUOption))
        s.uExpression = str(p.value(kUOption));
    if (p.isSet(kVOption))
        s.vExpression = str(p.value(kVOption));
}

/// --param, --speed, --depart, --from, --to and --obstacle on top of the state, each parsed (not
/// yet validated); the zones of --obstacle follow a scenario file's, in their order.
void applyValues(const QCommandLineParser& p, model::ScenarioState& s)
{
    for (const QString& kv : p.values("param")) {
        const qsizetype eq = kv.indexOf(QLatin1Char('='));
        if (eq <= 0)
            throw BadInput("--param: expected KEY=VALUE, got '" + str(kv) + "'");
        const QString key = kv.left(eq).trimmed();
        const auto value = parseNumber(kv.mid(eq + 1));
        if (!value)
            throw BadInput("--param " + str(key) + ": '" + str(kv.mid(eq + 1)) + "' is not a finite number");
        s.parameters[str(key)] = *value;
    }
    if (p.isSet("speed")) {
        const auto v = parseNumber(p.value("speed"));
        if (!v)
            throw BadInput("--speed: '" + str(p.value("speed")) + "' is not a finite number");
        s.airspeed = *v;
    }
    if (p.isSet("depart")) {
        const auto v = parseNumber(p.value("depart"));
        if (!v)
            throw BadInput("--depart: '" + str(p.value("depart")) + "' is not a finite number (the departure time in hours)");
        s.depart = *v;
    }
    for (const auto& [flag, point] : {std::pair{"from", &s.start}, std::pair{"to", &s.target}}) {
        if (!p.isSet(flag))
            continue;
        const auto v = parsePoint(p.value(flag));
        if (!v)
            throw BadInput(std::string("--") + flag + ": expected X,Y with finite numbers, got '" + str(p.value(flag)) + "'");
        *point = *v;
    }
    for (const QString& spec : p.values("obstacle")) {
        try {
            s.obstacles.shapes.push_back(parseObstacle(str(spec)));
        } catch (const DiagnosticError& e) {
            throw BadInput("--obstacle: " + describe(e.diagnostic()));
        }
    }
}

/// The flag that set a state's key, for the messages of a command line without a scenario file.
QString flagOf(const QString& key)
{
    if (key == QLatin1String("airspeed"))
        return QStringLiteral("--speed");
    if (key == QLatin1String("depart"))
        return QStringLiteral("--depart");
    if (key == QLatin1String("start"))
        return QStringLiteral("--from");
    if (key == QLatin1String("target"))
        return QStringLiteral("--to");
    if (key.startsWith(QLatin1String("parameters.")))
        return QStringLiteral("--param ") + key.mid(11);
    if (key == QLatin1String("parameters"))
        return QStringLiteral("--param");
    if (key == QLatin1String("wind_file"))
        return QStringLiteral("--wind-file");
    return QString();
}

/// The one validation; its refusal names the file and the key, or without a file the flag.
void validate(const Request& r, bool checkStarts)
{
    const auto problem = model::validateState(r.state, checkStarts);
    if (!problem)
        return;
    if (!r.source.isEmpty())
        throw BadInput(str(QStringLiteral("%1 with the options given: %2").arg(r.source, problem->text())));
    if (problem->expression)
        throw BadInput(expressionMessage(*problem->expression, r.state.uExpression, r.state.vExpression));
    QString flag = flagOf(problem->key);
    if (problem->key.startsWith(QLatin1String("obstacles"))) {
        // Without a file every zone is an --obstacle, in order: name the one refused as it was read.
        static const QRegularExpression index(QStringLiteral("^obstacles\\[(\\d+)\\]"));
        const QRegularExpressionMatch m = index.match(problem->key);
        const std::size_t i = m.hasMatch() ? m.captured(1).toULongLong() : r.state.obstacles.size();
        flag = QStringLiteral("--obstacle");
        if (i < r.state.obstacles.size())
            flag += QLatin1Char(' ') + QString::fromStdString(formatObstacle(r.state.obstacles.shapes[i]));
    }
    throw BadInput(str(flag.isEmpty() ? problem->text() : flag + QStringLiteral(": ") + problem->reason));
}

} // namespace

bool isQtOption(const QString& argument, bool* takesValue)
{
    // QGuiApplication's (with the xcb platform's) and QApplication's options, as their
    // documentation lists them; Qt reads "-name value", "--name value" and, for some, "-name=value".
    static const QStringList valued = {"platform", "platformpluginpath", "platformtheme", "plugin", "qwindowgeometry",
                                       "qwindowicon", "qwindowtitle", "session", "display", "geometry", "title", "icon",
                                       "name", "visual", "ncols", "cmap", "im", "inputstyle", "style", "stylesheet",
                                       "qmljsdebugger"};
    static const QStringList flags = {"reverse", "testability", "nograb", "dograb", "sync", "widgetcount"};
    *takesValue = false;
    if (!argument.startsWith(QLatin1Char('-')) || argument == QLatin1String("-"))
        return false;
    const QString body = argument.mid(argument.startsWith(QLatin1String("--")) ? 2 : 1);
    const qsizetype eq = body.indexOf(QLatin1Char('='));
    const QString name = eq < 0 ? body : body.left(eq);
    if (valued.contains(name)) {
        *takesValue = eq < 0;
        return true;
    }
    return eq < 0 && flags.contains(name);
}

std::optional<double> parseNumber(const QString& text)
{
    // The common case, a plain ASCII number, by std::from_chars (QString::toDouble goes through
    // QLocale and took longer than a closed-form solve in --solve-batch); anything else, and
    // anything from_chars does not take whole, by Qt as before. Both round correctly, so where
    // both take a string they give the same double.
    const QString trimmed = text.trimmed();
    if (trimmed.size() > 0 && trimmed.size() < 64) {
        char buf[64];
        qsizetype n = 0;
        for (const QChar c : trimmed) {
            if (c.unicode() > 127)
                break;
            buf[n++] = static_cast<char>(c.unicode());
        }
        const char* first = buf + (n > 1 && buf[0] == '+' && buf[1] != '-' ? 1 : 0); // Qt takes "+1", not "+-1"
        double v = 0.0;
        const auto [end, ec] = std::from_chars(first, buf + n, v);
        if (n == trimmed.size() && ec == std::errc() && end == buf + n && std::isfinite(v))
            return v;
    }
    bool ok = false;
    const double v = trimmed.toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return std::nullopt;
    return v;
}

Request parseRequest(const QStringList& arguments)
{
    QCommandLineParser p;
    addOptions(p);
    const QCommandLineOption help = p.addHelpOption();
    const QCommandLineOption version = p.addVersionOption();
    if (!p.parse(forTheParser(arguments)))
        throw BadInput(parseError(p));
    Request r;
    if (p.isSet(help)) {
        r.helpText = p.helpText();
        return r;
    }
    if (p.isSet(version)) {
        r.action = Action::Version;
        return r;
    }
    r.action = actionOf(p);
    if (r.action == Action::Window) {
        if (p.isSet("scenario"))
            r.openFile = scenarioPath(p);
        else if (!p.positionalArguments().isEmpty())
            r.openFile = p.positionalArguments().front();
        return r;
    }
    if (r.action == Action::Export)
        r.exports = exportsOf(p);
    r.json = p.isSet("json");
    r.batchFile = p.value("solve-batch");
    r.state = baseState(p, &r.source);
    applyField(p, r.state);
    applyValues(p, r.state);
    const bool fromFile = !r.source.isEmpty();
    if (r.action == Action::Solve && !fromFile && !p.isSet("from"))
        throw BadInput("--solve needs the start point: --from X,Y (km)");
    if (!fromFile && r.action != Action::Export) {
        // The Jacobian's finite-difference step follows the size of the problem.
        const Vec2& b = r.state.target;
        r.jacobianScale = b.norm() + (r.action == Action::Solve ? (r.state.start - b).norm() : 0.0);
    }
    // A batch without a file brings its own starts; everything else is checked with its start.
    validate(r, fromFile || r.action != Action::Batch);
    return r;
}

WindFieldPtr buildField(const Request& r)
{
    try {
        return r.jacobianScale ? model::buildField(r.state, *r.jacobianScale) : model::buildField(r.state);
    } catch (const std::invalid_argument& e) {
        throw BadInput(e.what());
    }
}

} // namespace zermelo::cli
