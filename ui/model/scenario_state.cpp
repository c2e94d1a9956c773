#include "scenario_state.h"

#include "core_text.h"
#include "wind_files.h"

#include <zermelo/fields/expression_field.hpp>

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QRegularExpression>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace zermelo::model {

namespace {

constexpr int kVersion = 1;

QJsonArray pointJson(const Vec2& p) { return QJsonArray{p.x(), p.y()}; }

/// The overlays' switches and their keys in the files, in one table.
struct OverlayKey {
    const char* key;
    bool Overlays::*on;
};
constexpr OverlayKey kOverlayKeys[] = {
    {"quiver", &Overlays::quiver},
    {"windSpeed", &Overlays::windSpeed},
    {"fastRegion", &Overlays::fastRegion},
    {"otherExtremals", &Overlays::otherExtremals},
    {"backwardFamily", &Overlays::backwardFamily},
    {"forwardFan", &Overlays::forwardFan},
    {"wavefronts", &Overlays::wavefronts},
    {"timeToGo", &Overlays::timeToGo},
    {"caustic", &Overlays::caustic},
    {"cutLocus", &Overlays::cutLocus},
    {"corridor", &Overlays::corridor},
    {"baselines", &Overlays::baselines},
};

bool* overlaySwitch(Overlays& o, const QString& key)
{
    for (const OverlayKey& k : kOverlayKeys)
        if (key == QLatin1String(k.key))
            return &(o.*k.on);
    return nullptr;
}

} // namespace

QString describeJson(const QJsonValue& value)
{
    switch (value.type()) {
    case QJsonValue::Undefined: return ScenarioState::tr("nothing (the key is missing)");
    case QJsonValue::Null: return ScenarioState::tr("null");
    case QJsonValue::Bool: return value.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    case QJsonValue::Double: return QString::number(value.toDouble(), 'g', 10);
    case QJsonValue::String: {
        const QString text = value.toString();
        return ScenarioState::tr("the string \"%1\"").arg(text.size() > 40 ? text.left(37) + QStringLiteral("...") : text);
    }
    case QJsonValue::Array: return ScenarioState::tr("a list of %n value(s)", nullptr, static_cast<int>(value.toArray().size()));
    case QJsonValue::Object: return ScenarioState::tr("an object");
    }
    return QString();
}

bool ScenarioState::operator==(const ScenarioState& o) const
{
    return fieldName == o.fieldName && parameters == o.parameters && airspeed == o.airspeed && depart == o.depart && start == o.start
        && target == o.target && extraStarts == o.extraStarts && obstacles == o.obstacles && overlays == o.overlays
        && wavefrontTimes == o.wavefrontTimes && view.xMin == o.view.xMin && view.xMax == o.view.xMax
        && view.yMin == o.view.yMin && view.yMax == o.view.yMax && title == o.title
        && description == o.description
        && (!isExpression() || (uExpression == o.uExpression && vExpression == o.vExpression))
        && (!isWindFile() || windFile == o.windFile);
}

ScenarioState ScenarioState::defaults() { return ScenarioState{}; }

QJsonObject ScenarioState::toJson(const QString& baseDir) const
{
    QJsonObject params;
    for (const auto& [key, value] : parameters)
        params.insert(QString::fromStdString(key), value);
    QJsonArray extras;
    for (const Vec2& p : extraStarts)
        extras.append(pointJson(p));
    QJsonArray times;
    for (double t : wavefrontTimes)
        times.append(t);
    QJsonObject ov;
    for (const OverlayKey& k : kOverlayKeys)
        ov.insert(QLatin1String(k.key), overlays.*k.on);
    QJsonObject json{{"version", kVersion},
                       {"field", QString::fromStdString(fieldName)},
                       {"parameters", params},
                       {"airspeed", airspeed},
                       {"start", pointJson(start)},
                       {"target", pointJson(target)},
                       {"extraStarts", extras},
                       {"overlays", ov},
                       {"wavefrontTimes", times},
                       {"view", QJsonArray{view.xMin, view.xMax, view.yMin, view.yMax}},
                       {"title", title},
                       {"description", description}};
    if (depart != 0.0)
        json.insert("depart", depart);
    if (!obstacles.empty())
        json.insert("obstacles", obstaclesJson(obstacles));
    if (isExpression())
        json.insert("expressions", QJsonObject{{"u", QString::fromStdString(uExpression)},
                                               {"v", QString::fromStdString(vExpression)}});
    if (isWindFile()) {
        const bool relative = !baseDir.isEmpty() && !windFile.startsWith(QLatin1String(":/")) && !baseDir.startsWith(QLatin1String(":/"));
        json.insert("wind_file", relative ? QDir(baseDir).relativeFilePath(windFile) : windFile);
    }
    return json;
}

QJsonArray obstaclesJson(const Obstacles& obstacles)
{
    QJsonArray list;
    for (const ObstacleShape& shape : obstacles.shapes) {
        if (const auto* c = std::get_if<CircleZone>(&shape)) {
            list.append(QJsonObject{{"circle", QJsonObject{{"center", pointJson(c->center)}, {"radius", c->radius}}}});
        } else {
            QJsonArray corners;
            for (const Vec2& p : std::get<PolygonZone>(shape).vertices)
                corners.append(pointJson(p));
            list.append(QJsonObject{{"polygon", corners}});
        }
    }
    return list;
}

namespace {

/// A structural fault of a scenario's JSON, as a message naming the key; none when it reads.
using Fault = std::optional<QString>;

QString expected(const QString& key, const QString& what, const QJsonValue& got)
{
    return ScenarioState::tr("key \"%1\": expected %2, got %3").arg(key, what, describeJson(got));
}

bool readPoint(const QJsonValue& v, Vec2* out)
{
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 2 || !a[0].isDouble() || !a[1].isDouble())
        return false;
    *out = Vec2(a[0].toDouble(), a[1].toDouble());
    return true;
}

QString pointWanted() { return ScenarioState::tr("[x, y] in km with |x|, |y| ≤ %1").arg(kMaxCoordinate); }

/// One zone of "obstacles": {"circle": {"center": [x, y], "radius": r}} or {"polygon": [[x, y], …]}.
Fault readObstacle(const QJsonValue& value, const QString& key, ObstacleShape* out)
{
    const QJsonObject o = value.toObject();
    if (!value.isObject() || o.size() != 1 || !(o.contains("circle") || o.contains("polygon")))
        return expected(key, ScenarioState::tr("{\"circle\": {\"center\": [x, y], \"radius\": r}} or {\"polygon\": [[x, y], …]}"), value);
    if (o.contains("circle")) {
        const QString circleKey = key + QStringLiteral(".circle");
        const QJsonValue c = o.value("circle");
        const QJsonObject circle = c.toObject();
        if (!c.isObject() || circle.size() != 2 || !circle.contains("center") || !circle.contains("radius"))
            return expected(circleKey, ScenarioState::tr("{\"center\": [x, y], \"radius\": r} in km"), c);
        CircleZone zone;
        if (!readPoint(circle.value("center"), &zone.center))
            return expected(circleKey + QStringLiteral(".center"), pointWanted(), circle.value("center"));
        if (!circle.value("radius").isDouble())
            return expected(circleKey + QStringLiteral(".radius"), ScenarioState::tr("the radius r in km"), circle.value("radius"));
        zone.radius = circle.value("radius").toDouble();
        *out = zone;
        return std::nullopt;
    }
    const QString polygonKey = key + QStringLiteral(".polygon");
    const QJsonValue p = o.value("polygon");
    if (!p.isArray())
        return expected(polygonKey, ScenarioState::tr("a list of at least 3 corners [x, y] in km"), p);
    PolygonZone zone;
    const QJsonArray corners = p.toArray();
    for (qsizetype k = 0; k < corners.size(); ++k) {
        Vec2 corner;
        if (!readPoint(corners[k], &corner))
            return expected(QStringLiteral("%1[%2]").arg(polygonKey).arg(k), pointWanted(), corners[k]);
        zone.vertices.push_back(corner);
    }
    *out = std::move(zone);
    return std::nullopt;
}

} // namespace

std::optional<QString> readObstaclesJson(const QJsonValue& value, Obstacles* out)
{
    out->shapes.clear();
    if (value.isUndefined())
        return std::nullopt;
    if (!value.isArray())
        return expected(QStringLiteral("obstacles"), ScenarioState::tr("a list of no-fly zones"), value);
    const QJsonArray list = value.toArray();
    if (list.size() > kMaxObstacles)
        return QStringLiteral("key \"obstacles\": ")
            + diagnosticText(Diagnostic(DiagnosticCode::TooManyObstacles, {static_cast<std::int64_t>(kMaxObstacles)}));
    for (qsizetype i = 0; i < list.size(); ++i) {
        ObstacleShape shape;
        if (const Fault fault = readObstacle(list[i], QStringLiteral("obstacles[%1]").arg(i), &shape))
            return fault;
        out->shapes.push_back(std::move(shape));
    }
    return std::nullopt;
}

namespace {

Fault readVersion(const QJsonObject& json, ScenarioState&)
{
    const QJsonValue version = json.value("version");
    if (!version.isDouble() || version.toDouble() != kVersion)
        return expected(QStringLiteral("version"), QString::number(kVersion), version);
    return std::nullopt;
}

Fault readField(const QJsonObject& json, ScenarioState& s)
{
    const QJsonValue value = json.value("field");
    if (!value.isString())
        return expected(QStringLiteral("field"), ScenarioState::tr("the name of a wind field"), value);
    const QString field = value.toString();
    if (!findPreset(field.toStdString()) && field != QLatin1String(kExpressionFieldName) && field != QLatin1String(kWindFileFieldName)) {
        QStringList known;
        for (const FieldPreset& preset : fieldPresets())
            known << QString::fromStdString(preset.name);
        known << QLatin1String(kExpressionFieldName) << QLatin1String(kWindFileFieldName);
        return ScenarioState::tr("key \"field\": unknown field \"%1\" (known: %2)").arg(field, known.join(QStringLiteral(", ")));
    }
    s.fieldName = field.toStdString();
    return std::nullopt;
}

Fault readParameters(const QJsonObject& json, ScenarioState& s)
{
    s.parameters.clear();
    const QJsonValue value = json.value("parameters");
    if (!value.isUndefined() && !value.isObject())
        return expected(QStringLiteral("parameters"), ScenarioState::tr("an object of numbers"), value);
    const QJsonObject params = value.toObject();
    for (auto it = params.begin(); it != params.end(); ++it) {
        if (!it.value().isDouble())
            return ScenarioState::tr("key \"%1\": expected a number, got %2")
                .arg(QStringLiteral("parameters.%1").arg(it.key()), describeJson(it.value()));
        s.parameters[it.key().toStdString()] = it.value().toDouble();
    }
    return std::nullopt;
}

Fault readAirspeed(const QJsonObject& json, ScenarioState& s)
{
    const QJsonValue value = json.value("airspeed");
    if (!value.isDouble())
        return expected(QStringLiteral("airspeed"), ScenarioState::tr("the airspeed V in km/h"), value);
    s.airspeed = value.toDouble();
    return std::nullopt;
}

/// "depart" is optional (0 when absent); its range is validateState's.
Fault readDepart(const QJsonObject& json, ScenarioState& s)
{
    const QJsonValue value = json.value("depart");
    if (value.isUndefined())
        return std::nullopt;
    if (!value.isDouble())
        return QStringLiteral("key \"depart\": ") + diagnosticText(Diagnostic(DiagnosticCode::DepartNotFinite));
    s.depart = value.toDouble();
    return std::nullopt;
}

Fault readEnds(const QJsonObject& json, ScenarioState& s)
{
    for (const auto& [key, point] : {std::pair{"start", &s.start}, std::pair{"target", &s.target}})
        if (!readPoint(json.value(QLatin1String(key)), point))
            return expected(QLatin1String(key), pointWanted(), json.value(QLatin1String(key)));
    return std::nullopt;
}

Fault readExtraStarts(const QJsonObject& json, ScenarioState& s)
{
    const QJsonValue extras = json.value("extraStarts");
    if (!extras.isUndefined() && !extras.isArray())
        return expected(QStringLiteral("extraStarts"), ScenarioState::tr("a list of [x, y]"), extras);
    for (const QJsonValue& v : extras.toArray()) {
        Vec2 p;
        if (!readPoint(v, &p))
            return expected(QStringLiteral("extraStarts[%1]").arg(s.extraStarts.size()), pointWanted(), v);
        s.extraStarts.push_back(p);
    }
    return std::nullopt;
}

Fault readObstacles(const QJsonObject& json, ScenarioState& s)
{
    return readObstaclesJson(json.value("obstacles"), &s.obstacles);
}

Fault readOverlays(const QJsonObject& json, ScenarioState& s)
{
    const QJsonValue overlays = json.value("overlays");
    if (!overlays.isUndefined() && !overlays.isObject())
        return expected(QStringLiteral("overlays"), ScenarioState::tr("an object of true/false switches"), overlays);
    const QJsonObject ov = overlays.toObject();
    for (auto it = ov.begin(); it != ov.end(); ++it) {
        bool* const on = overlaySwitch(s.overlays, it.key());
        if (!on)
            return ScenarioState::tr("key \"overlays.%1\": unknown overlay").arg(it.key());
        if (!it.value().isBool())
            return ScenarioState::tr("key \"overlays.%1\": expected true or false, got %2").arg(it.key(), describeJson(it.value()));
        *on = it.value().toBool();
    }
    return std::nullopt;
}

Fault readWavefrontTimes(const QJsonObject& json, ScenarioState& s)
{
    const QJsonValue times = json.value("wavefrontTimes");
    if (!times.isUndefined() && !times.isArray())
        return expected(QStringLiteral("wavefrontTimes"), ScenarioState::tr("a list of positive times in h"), times);
    for (const QJsonValue& v : times.toArray()) {
        if (!v.isDouble() || !(v.toDouble() > 0.0))
            return ScenarioState::tr("key \"wavefrontTimes[%1]\": expected a positive time in h, got %2")
                .arg(s.wavefrontTimes.size())
                .arg(describeJson(v));
        s.wavefrontTimes.push_back(v.toDouble());
    }
    return std::nullopt;
}

Fault readView(const QJsonObject& json, ScenarioState& s)
{
    const QJsonValue value = json.value("view");
    if (value.isUndefined())
        return std::nullopt;
    const QJsonArray view = value.toArray();
    const bool numbers = value.isArray() && view.size() == 4
        && std::all_of(view.begin(), view.end(), [](const QJsonValue& v) { return v.isDouble(); });
    if (numbers)
        s.view = Box{view[0].toDouble(), view[1].toDouble(), view[2].toDouble(), view[3].toDouble()};
    if (!numbers || !s.view.valid())
        return expected(QStringLiteral("view"), ScenarioState::tr("[xMin, xMax, yMin, yMax] in km with min < max"), value);
    return std::nullopt;
}

Fault readTexts(const QJsonObject& json, ScenarioState& s)
{
    for (const auto& [key, text] : {std::pair{"title", &s.title}, std::pair{"description", &s.description}}) {
        const QJsonValue v = json.value(QLatin1String(key));
        if (!v.isUndefined() && !v.isString())
            return expected(QLatin1String(key), ScenarioState::tr("a string"), v);
        *text = v.toString();
    }
    return std::nullopt;
}

Fault readExpressions(const QJsonObject& json, ScenarioState& s)
{
    if (!s.isExpression())
        return std::nullopt;
    const QJsonValue expressions = json.value("expressions");
    if (!expressions.isObject())
        return ScenarioState::tr("key \"expressions\": expected {\"u\": \"…\", \"v\": \"…\"} for the field \"expr\"");
    for (const char* which : {"u", "v"}) {
        const QJsonValue text = expressions.toObject().value(QLatin1String(which));
        if (!text.isString())
            return ScenarioState::tr("key \"expressions.%1\": expected a string").arg(QLatin1String(which));
        (which[0] == 'u' ? s.uExpression : s.vExpression) = text.toString().toStdString();
    }
    return std::nullopt;
}

/// "wind_file" of a wind from a file: a path, relative to the scenario's folder `baseDir`.
Fault readWindFilePath(const QJsonObject& json, ScenarioState& s, const QString& baseDir)
{
    if (!s.isWindFile())
        return std::nullopt;
    const QJsonValue value = json.value("wind_file");
    if (!value.isString() || value.toString().isEmpty())
        return expected(QStringLiteral("wind_file"), ScenarioState::tr("the path of the wind's data file for the field \"wind-file\""), value);
    const QString path = value.toString();
    const bool absolute = path.startsWith(QLatin1String(":/")) || QFileInfo(path).isAbsolute();
    s.windFile = absolute ? QDir::cleanPath(path) : QDir::cleanPath(QDir(baseDir.isEmpty() ? QDir::currentPath() : baseDir).filePath(path));
    return std::nullopt;
}

std::optional<StateProblem> problem(const QString& key, const QString& reason)
{
    return StateProblem{key, reason, std::nullopt};
}

/// The preset's own ranges (ParameterSpec), one key at a time so the message can name it.
std::optional<StateProblem> checkPresetParameters(const ScenarioState& s)
{
    if (s.isExpression())
        return std::nullopt;
    if (s.isWindFile()) // a wind from data has no parameters
        return s.parameters.empty() ? std::nullopt : problem(QStringLiteral("parameters"), ScenarioState::tr("a wind from a data file takes no parameters"));
    for (const auto& [key, value] : s.parameters)
        if (const auto refused = checkParameter(s.fieldName, key, value))
            return problem(QStringLiteral("parameters.%1").arg(QString::fromStdString(key)), diagnosticText(*refused));
    return std::nullopt;
}

std::optional<StateProblem> checkAirspeedAndPoints(const ScenarioState& s)
{
    if (checkAirspeed(s.airspeed))
        return problem(QStringLiteral("airspeed"),
                       ScenarioState::tr("the airspeed V must be positive and at most %1 km/h, got %2").arg(kMaxAirspeed).arg(s.airspeed));
    if (!std::isfinite(s.depart))
        return problem(QStringLiteral("depart"), diagnosticText(Diagnostic(DiagnosticCode::DepartNotFinite)));
    if (std::abs(s.depart) > kMaxDepart)
        return problem(QStringLiteral("depart"),
                       diagnosticText(Diagnostic(DiagnosticCode::DepartTooLarge, {static_cast<std::int64_t>(kMaxDepart)})));
    const auto bad = [](const Vec2& p) { return !admissiblePoint(p); };
    const auto wanted = [](const Vec2& p) {
        return ScenarioState::tr("expected %1, got %2").arg(pointWanted(), describeJson(QJsonArray{p.x(), p.y()}));
    };
    if (bad(s.start))
        return problem(QStringLiteral("start"), wanted(s.start));
    if (bad(s.target))
        return problem(QStringLiteral("target"), wanted(s.target));
    for (std::size_t i = 0; i < s.extraStarts.size(); ++i)
        if (bad(s.extraStarts[i]))
            return problem(QStringLiteral("extraStarts[%1]").arg(i), wanted(s.extraStarts[i]));
    return std::nullopt;
}

/// A refused expression names "expressions.u" or "expressions.v" and the position of the
/// offending character; a refused parameter of it, "parameters".
std::optional<StateProblem> checkExpressions(const ScenarioState& s)
{
    if (!s.isExpression())
        return std::nullopt;
    const ExpressionFieldResult r = ExpressionField::create(s.uExpression, s.vExpression, s.parameters);
    if (r)
        return std::nullopt;
    const ExpressionError& e = *r.error;
    const QString message = diagnosticText(e.diagnostic);
    if (e.which != "u" && e.which != "v")
        return StateProblem{QStringLiteral("parameters"), message, e};
    const QString key = QStringLiteral("expressions.%1").arg(QString::fromStdString(e.which));
    return StateProblem{key, e.position < 0 ? message : ScenarioState::tr("position %1: %2").arg(e.shownPosition()).arg(message), e};
}

/// The zones one by one (validateObstacle's reason under the zone's key), then B, A and the extra
/// starts inside one; the index of the key counts from 0, the zone's number in the reason from 1.
std::optional<StateProblem> checkObstacles(const ScenarioState& s, bool checkStarts)
{
    const Obstacles& zones = s.obstacles;
    if (zones.empty())
        return std::nullopt;
    if (zones.size() > static_cast<std::size_t>(kMaxObstacles))
        return problem(QStringLiteral("obstacles"),
                       diagnosticText(Diagnostic(DiagnosticCode::TooManyObstacles, {static_cast<std::int64_t>(kMaxObstacles)})));
    for (std::size_t i = 0; i < zones.size(); ++i)
        if (const auto why = validateObstacle(zones.shapes[i], static_cast<int>(i) + 1)) {
            QString key = QStringLiteral("obstacles[%1]").arg(i);
            if (why->code == DiagnosticCode::CircleRadiusNotPositive)
                key += QStringLiteral(".circle.radius");
            return problem(key, diagnosticText(*why));
        }
    const auto inside = [&](const Vec2& start, const Vec2& p) {
        return zones.zoneAt(p, obstacleTolerance(zones, start, s.target));
    };
    if (const int zone = inside(s.start, s.target); zone >= 0)
        return problem(QStringLiteral("target"),
                       diagnosticText(Diagnostic(DiagnosticCode::TargetInObstacle, {static_cast<std::int64_t>(zone + 1)})));
    if (!checkStarts)
        return std::nullopt;
    const auto startInside = [&](const Vec2& a) -> std::optional<QString> {
        const int zone = inside(a, a);
        if (zone < 0)
            return std::nullopt;
        return diagnosticText(Diagnostic(DiagnosticCode::StartInObstacle, {static_cast<std::int64_t>(zone + 1)}));
    };
    if (const auto why = startInside(s.start))
        return problem(QStringLiteral("start"), *why);
    for (std::size_t i = 0; i < s.extraStarts.size(); ++i)
        if (const auto why = startInside(s.extraStarts[i]))
            return problem(QStringLiteral("extraStarts[%1]").arg(i), *why);
    return std::nullopt;
}

/// What the core refuses to solve (A = B, no finite wind at A or B) is refused here too.
std::optional<StateProblem> checkSolvable(const ScenarioState& s, bool checkStarts)
{
    WindFieldPtr field;
    try {
        field = buildField(s);
    } catch (const DiagnosticError& e) {
        return problem(s.isWindFile() ? QStringLiteral("wind_file") : QStringLiteral("parameters"), diagnosticText(e.diagnostic()));
    }
    if (!checkStarts)
        return std::nullopt;
    if (const auto why = validateScenario(coreScenario(s, field, s.start)))
        return problem(QStringLiteral("start"), diagnosticText(*why));
    for (std::size_t i = 0; i < s.extraStarts.size(); ++i)
        if (const auto why = validateScenario(coreScenario(s, field, s.extraStarts[i])))
            return problem(QStringLiteral("extraStarts[%1]").arg(i), diagnosticText(*why));
    return std::nullopt;
}

} // namespace

QString StateProblem::text() const { return ScenarioState::tr("key \"%1\": %2").arg(key, reason); }

std::optional<StateProblem> validateState(const ScenarioState& s, bool checkStarts)
{
    for (const auto check : {checkPresetParameters, checkAirspeedAndPoints, checkExpressions})
        if (auto p = check(s))
            return p;
    if (auto p = checkObstacles(s, checkStarts))
        return p;
    return checkSolvable(s, checkStarts);
}

std::optional<ScenarioState> ScenarioState::fromJson(const QJsonObject& json, QString* error, const QString& baseDir)
{
    const auto fail = [error](const QString& message) -> std::optional<ScenarioState> {
        if (error)
            *error = message;
        return std::nullopt;
    };
    ScenarioState s;
    for (const auto read : {readVersion, readField, readParameters, readAirspeed, readDepart, readEnds, readExtraStarts,
                            readObstacles, readOverlays, readWavefrontTimes, readView, readTexts, readExpressions})
        if (const Fault fault = read(json, s))
            return fail(*fault);
    if (const Fault fault = readWindFilePath(json, s, baseDir))
        return fail(*fault);
    if (const auto p = validateState(s))
        return fail(p->text());
    return s;
}

WindFieldPtr buildField(const ScenarioState& state)
{
    return buildField(state, state.view.valid() ? std::max(state.view.width(), state.view.height()) : 1.0);
}

WindFieldPtr buildField(const ScenarioState& state, double jacobianScale)
{
    if (state.isExpression())
        return makeExpressionField(state.uExpression, state.vExpression, state.parameters, defaultJacobianStep(jacobianScale));
    if (state.isWindFile())
        return loadWindField(state.windFile);
    return makeField(state.fieldName, state.parameters, state.airspeed);
}

Scenario coreScenario(const ScenarioState& state, const WindFieldPtr& field, const Vec2& start)
{
    Scenario s;
    s.start = start;
    s.target = state.target;
    s.airspeed = state.airspeed;
    s.field = field;
    s.depart = state.depart;
    s.obstacles = state.obstacles;
    return s;
}

std::optional<std::vector<double>> parseTimes(const QString& text)
{
    std::vector<double> out;
    const QStringList parts = text.split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts);
    for (const QString& part : parts) {
        bool ok = false;
        const double t = part.toDouble(&ok);
        if (!ok || !(t > 0.0) || !std::isfinite(t))
            return std::nullopt;
        out.push_back(t);
    }
    return out;
}

QString formatTimes(const std::vector<double>& times)
{
    QStringList parts;
    for (double t : times)
        parts << QString::number(t, 'g', 6);
    return parts.join(QStringLiteral(", "));
}

Box framingBox(const std::vector<Vec2>& points, double margin, double minSide)
{
    Box b{INFINITY, -INFINITY, INFINITY, -INFINITY};
    for (const Vec2& p : points) {
        if (!isFinite(p))
            continue;
        b.xMin = std::min(b.xMin, p.x());
        b.xMax = std::max(b.xMax, p.x());
        b.yMin = std::min(b.yMin, p.y());
        b.yMax = std::max(b.yMax, p.y());
    }
    if (!std::isfinite(b.xMin))
        return ScenarioState::defaults().view;
    const double m = margin * std::max({b.width(), b.height(), minSide});
    const double wx = std::max(0.0, minSide - b.width()) / 2.0, wy = std::max(0.0, minSide - b.height()) / 2.0;
    return Box{b.xMin - m - wx, b.xMax + m + wx, b.yMin - m - wy, b.yMax + m + wy};
}

} // namespace zermelo::model
