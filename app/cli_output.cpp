#include "cli_output.h"

#include "cli_options.h"

#include "result_text.h"
#include "scenario_file.h"

#include <zermelo/fields/wind_field.hpp>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace zermelo::cli {

namespace {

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

double degrees(double rad) { return rad * 180.0 / kPi; }

/// v as printf's %.15g writes it (std::to_chars with a precision is specified so), at a fraction
/// of snprintf's cost: the batch writes five numbers a row. Nothing for NaN and infinities.
void appendNumber(std::string& line, double v)
{
    if (std::isfinite(v)) {
        char buf[32];
        const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 15);
        line.append(buf, ec == std::errc() ? end : buf);
    }
}

QJsonValue jsonNumber(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }

/// true or false where the extremal was classified, null where it was not.
QJsonValue locallyOptimalJson(ExtremalClass kind)
{
    switch (kind) {
    case ExtremalClass::GloballyOptimal:
    case ExtremalClass::LocallyOptimal: return true;
    case ExtremalClass::NotLocallyOptimal: return false;
    case ExtremalClass::Unclassified: break;
    }
    return QJsonValue(QJsonValue::Null);
}

QJsonObject checkJson(const GlobalCheck& c)
{
    QJsonObject o{{"method", QString::fromLatin1(checkMethodName(c.method))},
                  {"grid_time", jsonNumber(c.gridTime)},
                  {"certified", c.certified}};
    o["lower_bound"] = jsonNumber(c.lowerBound);
    o["certified_up_to"] = jsonNumber(c.certifiedUpTo);
    o["front_resolution"] = jsonNumber(c.frontResolution);
    o["rays"] = c.rays;
    o["steps"] = static_cast<qint64>(c.steps);
    o["grid_resolution"] = jsonNumber(c.gridResolution);
    o["grid_gap"] = jsonNumber(c.gridGap);
    o["grid_agrees"] = c.gridAgrees;
    o["search_cut"] = c.searchCut;
    o["timed_out"] = c.timedOut;
    o["time_varying"] = c.timeVarying;
    o["around_zones"] = c.aroundZones;
    // A wind from data: where the fastest route of the wind continued beyond the data left them.
    o["leaves_data_at"] = isFinite(c.leavesDataAt) ? QJsonValue(QJsonArray{c.leavesDataAt.x(), c.leavesDataAt.y()}) : QJsonValue(QJsonValue::Null);
    const Diagnostic note = c.note();
    o["note"] = note.code != DiagnosticCode::None ? QJsonValue(QString::fromStdString(describe(note))) : QJsonValue(QJsonValue::Null);
    return o;
}

/// The global check's line of text, in the results panel's words (the command line stays
/// English: no translator is installed for it), empty where there is none.
std::string checkLine(const Solution& s)
{
    if (const Diagnostic note = s.check.note(); note.code != DiagnosticCode::None)
        return "Global check: " + describe(note) + '\n';
    const QString check = model::globalCheckText(s);
    return check.isEmpty() ? std::string() : "Global check: " + check.toStdString() + '\n';
}

} // namespace

QByteArray solutionJson(const Scenario& sc, const Solution& s)
{
    QJsonObject o;
    o["status"] = QString::fromLatin1(statusName(s.status));
    o["message"] = QString::fromStdString(s.message);
    o["code"] = QString::fromLatin1(diagnosticId(s.diagnostic.code)); // "none" on success
    o["depart"] = jsonNumber(sc.depart);
    o["time"] = jsonNumber(s.travelTime);
    o["arrival"] = jsonNumber(sc.depart + s.travelTime);
    o["heading_start"] = jsonNumber(s.headingAtStart);
    o["heading_end"] = jsonNumber(s.headingAtTarget);
    o["method"] = QString::fromLatin1(methodName(s.method));
    o["obstacles"] = model::obstaclesJson(sc.obstacles);
    QJsonArray list;
    for (const auto& e : s.candidates) {
        // Round no-fly zones: the pieces of the path (free extremal, arc along a zone, corner).
        QJsonArray legs;
        for (const PathLeg& leg : e.legs) {
            const char* kind = leg.kind == PathLeg::Kind::Free ? "free" : leg.kind == PathLeg::Kind::Boundary ? "boundary" : "corner";
            QJsonObject l{{"kind", QString::fromLatin1(kind)}, {"from", jsonNumber(leg.t0)}, {"to", jsonNumber(leg.t1)}};
            l["zone"] = leg.zone >= 0 ? QJsonValue(leg.zone + 1) : QJsonValue(QJsonValue::Null);
            legs.append(l);
        }
        list.append(QJsonObject{{"time", jsonNumber(e.time)},
                                {"heading_start", jsonNumber(e.headingStart)},
                                {"heading_end", jsonNumber(e.headingEnd)},
                                {"class", QString::fromLatin1(extremalClassName(e.kind))},
                                {"conjugate_time", jsonNumber(e.conjugateTime)},
                                {"locally_optimal", locallyOptimalJson(e.kind)},
                                {"legs", legs}});
    }
    o["extremals"] = list;
    o["global_check"] = checkJson(s.check);
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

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
    for (std::size_t i = 0; i < sc.obstacles.size(); ++i)
        out += "No-fly zone " + std::to_string(i + 1) + ": " + formatObstacle(sc.obstacles.shapes[i]) + '\n';
    if (!s) {
        // The plain reason first; the status and the method, for a script, after it.
        out += "No path: " + s.message + " [" + statusName(s.status) + ", " + methodName(s.method) + "]\n";
        if (s.check.gridRan)
            out += checkLine(s);
        return out;
    }
    std::snprintf(buf, sizeof buf, "Minimum time: %.10g h (%.4f min), by the %s method\n", s.travelTime,
                  60.0 * s.travelTime, methodName(s.method));
    out += buf;
    if (sc.depart != 0.0 || (sc.field && !sc.field->stationary())) {
        std::snprintf(buf, sizeof buf, "Departure at t = %.10g h, arrival at t = %.10g h\n", sc.depart, sc.depart + s.travelTime);
        out += buf;
    }
    std::snprintf(buf, sizeof buf, "Heading at A: %.6f° (%.10g rad); on arrival at B: %.6f° (%.10g rad)\n",
                  degrees(s.headingAtStart), s.headingAtStart, degrees(s.headingAtTarget), s.headingAtTarget);
    out += buf;
    std::snprintf(buf, sizeof buf, "Extremals through A and B: %zu\n", s.candidates.size());
    out += buf;
    for (std::size_t i = 0; i < s.candidates.size(); ++i) {
        const auto& e = s.candidates[i];
        std::snprintf(buf, sizeof buf, "  %zu. T = %.10g h, heading at A %.4f°, at B %.4f°: %s", i + 1, e.time,
                      degrees(e.headingStart), degrees(e.headingEnd), model::extremalClassText(e).toStdString().c_str());
        out += buf;
        out += i == 0 ? "  (fastest)\n" : "\n";
    }
    out += checkLine(s);
    return out;
}

std::string batchHeader() { return "x,y,status,time,heading_start,heading_end,n_extremals\n"; }

std::string batchRow(double x, double y, const Solution& s)
{
    std::string line;
    appendNumber(line, x);
    line += ',';
    appendNumber(line, y);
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
    return line;
}

std::string invalidBatchRow(const QString& raw)
{
    QString cell = raw;
    cell.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return '"' + cell.toStdString() + "\",,invalid-input,,,,0\n";
}

std::string expressionMessage(const ExpressionError& e, const std::string& u, const std::string& v)
{
    if (e.which != "u" && e.which != "v")
        return "--param: " + e.message;
    const std::string& text = e.which == "u" ? u : v;
    std::string out = "--" + e.which + " \"" + (text.size() > 60 ? text.substr(0, byteOffset(text, 57)) + "..." : text)
                    + "\": " + e.message;
    if (e.position < 0)
        return out;
    out += " at position " + std::to_string(e.shownPosition()); // as a person counts, from 1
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
        "  expr: your own wind, u = --u EXPR, v = --v EXPR (km/h), in x and y (km) and the time t (h), the\n"
        "      constants pi and e and the --param KEY=VALUE names, e.g. --field expr --u \"-k*y\" --v \"0\"\n"
        "      --param k=10;\n"
        "      + - * / ^, comparisons, && ||, c ? a : b and the functions sin cos tan asin acos atan atan2\n"
        "      sinh cosh tanh asinh acosh atanh exp log (= ln) log10 log2 sqrt abs sign rint floor ceil\n"
        "      hypot pow min max sum avg\n");
    return text;
}

QString helpDescription()
{
    return QStringLiteral(
        "Zermelo Navigator: the time-optimal path of an airship at constant airspeed through a wind field, "
        "stationary or changing with time (--depart T0 sets the departure on the wind's clock, in hours;\n"
        "times printed are from the departure, \"arrival\" in the JSON is T0 + the flight time; in a wind\n"
        "that changes with time the solver's answer is certified only where the front of extremals from A\n"
        "at T0 proves it (or by the tidal stream's closed form), otherwise checked by a grid in time, and the\n"
        "maps and overlays that assume a stationary wind refuse it). Without options it opens the window; with one FILE argument, or --scenario FILE|NAME\n"
        "and no other option, it opens the window on that scenario (a file that does not validate is\n"
        "refused in the window, which stays on the last session's scenario). Qt's own options (-platform,\n"
        "-style, -qwindowgeometry, -reverse, ...) are accepted; any other unknown option is refused.\n\n")
        + fieldHelp()
        + QStringLiteral(
            "\nScenario files (--scenario FILE or NAME): the JSON the window saves, or a bundled scenario by\n"
            "name (%1). With --solve, --solve-batch or an export, the options given on top of it override\n"
            "its values.\n"
            "\nExports (the window's drawing, rendered without a display): --export-png/--export-pdf/\n"
            "--export-svg FILE at --size WxH (default %2x%3, each side %4 to %5 pixels), --export-csv FILE for\n"
            "the optimal path (t,x,y,beta,u,v,ground_speed,H,beta_deg,clock: h, km, km, rad, km/h, km/h, km/h, 1,\n"
            "deg, h; t from the departure, clock = T0 + t, the wind taken at the clock time),\n"
            "--export-handout FILE.pdf for a handout for the class (one A4 page, two at most: the title and\n"
            "date, the plane view as vectors, the scenario, the results with the baselines and the global\n"
            "check, the heading plot and notes on the figure; in English). They can be combined, and wait up\n"
            "to %6 s for the background computations.\n"
            "\nExit codes: 0 success; 1 no path (--solve; --export-csv without an optimal path); 2 bad\n"
            "arguments or input, the reason on standard error (for a scenario file: the file and the key).\n")
              .arg(libraryNames())
              .arg(kDefaultExportSize.width())
              .arg(kDefaultExportSize.height())
              .arg(kMinExportSide)
              .arg(kMaxExportSide)
              .arg(kIdleTimeoutMs / 1000);
}

} // namespace zermelo::cli
