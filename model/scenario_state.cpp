#include "scenario_state.h"

#include "core_text.h"

#include <zermelo/expression_field.hpp>

#include <QJsonArray>
#include <QRegularExpression>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace zermelo::model {

namespace {

constexpr int kVersion = 1;

QJsonArray pointJson(const Vec2& p) { return QJsonArray{p.x(), p.y()}; }

bool readPoint(const QJsonValue& v, Vec2* out)
{
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 2 || !a[0].isDouble() || !a[1].isDouble())
        return false;
    *out = Vec2(a[0].toDouble(), a[1].toDouble());
    return isFinite(*out) && out->cwiseAbs().maxCoeff() <= kMaxCoordinate;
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
    return fieldName == o.fieldName && parameters == o.parameters && airspeed == o.airspeed && start == o.start
        && target == o.target && extraStarts == o.extraStarts && overlays == o.overlays
        && wavefrontTimes == o.wavefrontTimes && view.xMin == o.view.xMin && view.xMax == o.view.xMax
        && view.yMin == o.view.yMin && view.yMax == o.view.yMax && title == o.title
        && description == o.description
        && (!isExpression() || (uExpression == o.uExpression && vExpression == o.vExpression));
}

ScenarioState ScenarioState::defaults() { return ScenarioState{}; }

QJsonObject ScenarioState::toJson() const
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
    const QJsonObject ov{{"quiver", overlays.quiver},
                         {"windSpeed", overlays.windSpeed},
                         {"fastRegion", overlays.fastRegion},
                         {"otherExtremals", overlays.otherExtremals},
                         {"backwardFamily", overlays.backwardFamily},
                         {"forwardFan", overlays.forwardFan},
                         {"wavefronts", overlays.wavefronts},
                         {"timeToGo", overlays.timeToGo},
                         {"baselines", overlays.baselines}};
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
    if (isExpression())
        json.insert("expressions", QJsonObject{{"u", QString::fromStdString(uExpression)},
                                               {"v", QString::fromStdString(vExpression)}});
    return json;
}

std::optional<ScenarioState> ScenarioState::fromJson(const QJsonObject& json, QString* error)
{
    const auto fail = [error](const QString& message) -> std::optional<ScenarioState> {
        if (error)
            *error = message;
        return std::nullopt;
    };
    const auto expected = [](const char* key, const QString& what, const QJsonValue& got) {
        return tr("key \"%1\": expected %2, got %3").arg(QLatin1String(key), what, describeJson(got));
    };
    const QJsonValue version = json.value("version");
    if (!version.isDouble() || version.toDouble() != kVersion)
        return fail(expected("version", QString::number(kVersion), version));
    ScenarioState s;
    const QJsonValue fieldValue = json.value("field");
    if (!fieldValue.isString())
        return fail(expected("field", tr("the name of a wind field"), fieldValue));
    const QString field = fieldValue.toString();
    if (!findPreset(field.toStdString()) && field != QLatin1String(kExpressionFieldName)) {
        QStringList known;
        for (const FieldPreset& preset : fieldPresets())
            known << QString::fromStdString(preset.name);
        known << QLatin1String(kExpressionFieldName);
        return fail(tr("key \"field\": unknown field \"%1\" (known: %2)").arg(field, known.join(QStringLiteral(", "))));
    }
    s.fieldName = field.toStdString();
    s.parameters.clear();
    const QJsonValue paramsValue = json.value("parameters");
    if (!paramsValue.isUndefined() && !paramsValue.isObject())
        return fail(expected("parameters", tr("an object of numbers"), paramsValue));
    const QJsonObject params = paramsValue.toObject();
    for (auto it = params.begin(); it != params.end(); ++it) {
        const QString key = QStringLiteral("parameters.%1").arg(it.key());
        if (!it.value().isDouble())
            return fail(tr("key \"%1\": expected a number, got %2").arg(key, describeJson(it.value())));
        s.parameters[it.key().toStdString()] = it.value().toDouble();
        if (!s.isExpression()) {
            // The preset's own ranges (ParameterSpec), one key at a time so the message can name it.
            if (const auto refused = checkParameter(s.fieldName, it.key().toStdString(), it.value().toDouble()))
                return fail(tr("key \"%1\": %2").arg(key, diagnosticText(*refused)));
        }
    }
    const QJsonValue airspeed = json.value("airspeed");
    if (!airspeed.isDouble())
        return fail(expected("airspeed", tr("the airspeed V in km/h"), airspeed));
    s.airspeed = airspeed.toDouble();
    if (!(s.airspeed > 0.0) || s.airspeed > kMaxAirspeed)
        return fail(tr("key \"airspeed\": the airspeed V must be positive and at most %1 km/h, got %2")
                        .arg(kMaxAirspeed)
                        .arg(s.airspeed));
    for (const auto& [key, point] : {std::pair{"start", &s.start}, std::pair{"target", &s.target}}) {
        if (!readPoint(json.value(QLatin1String(key)), point))
            return fail(expected(key, tr("[x, y] in km with |x|, |y| ≤ %1").arg(kMaxCoordinate),
                                 json.value(QLatin1String(key))));
    }
    const QJsonValue extras = json.value("extraStarts");
    if (!extras.isUndefined() && !extras.isArray())
        return fail(expected("extraStarts", tr("a list of [x, y]"), extras));
    for (const QJsonValue& v : extras.toArray()) {
        Vec2 p;
        if (!readPoint(v, &p))
            return fail(tr("key \"extraStarts[%1]\": expected [x, y] in km with |x|, |y| ≤ %2, got %3")
                            .arg(s.extraStarts.size())
                            .arg(kMaxCoordinate)
                            .arg(describeJson(v)));
        s.extraStarts.push_back(p);
    }
    const QJsonValue overlays = json.value("overlays");
    if (!overlays.isUndefined() && !overlays.isObject())
        return fail(expected("overlays", tr("an object of true/false switches"), overlays));
    const QJsonObject ov = overlays.toObject();
    bool* const switches[] = {&s.overlays.quiver, &s.overlays.windSpeed, &s.overlays.fastRegion,
                              &s.overlays.otherExtremals, &s.overlays.backwardFamily, &s.overlays.forwardFan,
                              &s.overlays.wavefronts, &s.overlays.timeToGo, &s.overlays.baselines};
    const char* const switchNames[] = {"quiver", "windSpeed", "fastRegion", "otherExtremals", "backwardFamily",
                                       "forwardFan", "wavefronts", "timeToGo", "baselines"};
    for (auto it = ov.begin(); it != ov.end(); ++it) {
        const auto name = std::find_if(std::begin(switchNames), std::end(switchNames),
                                       [&](const char* n) { return it.key() == QLatin1String(n); });
        if (name == std::end(switchNames))
            return fail(tr("key \"overlays.%1\": unknown overlay").arg(it.key()));
        if (!it.value().isBool())
            return fail(tr("key \"overlays.%1\": expected true or false, got %2").arg(it.key(), describeJson(it.value())));
        *switches[name - std::begin(switchNames)] = it.value().toBool();
    }
    const QJsonValue times = json.value("wavefrontTimes");
    if (!times.isUndefined() && !times.isArray())
        return fail(expected("wavefrontTimes", tr("a list of positive times in h"), times));
    for (const QJsonValue& v : times.toArray()) {
        if (!v.isDouble() || !(v.toDouble() > 0.0))
            return fail(tr("key \"wavefrontTimes[%1]\": expected a positive time in h, got %2")
                            .arg(s.wavefrontTimes.size())
                            .arg(describeJson(v)));
        s.wavefrontTimes.push_back(v.toDouble());
    }
    const QJsonValue viewValue = json.value("view");
    if (!viewValue.isUndefined()) {
        const QJsonArray view = viewValue.toArray();
        const bool numbers = viewValue.isArray() && view.size() == 4
            && std::all_of(view.begin(), view.end(), [](const QJsonValue& v) { return v.isDouble(); });
        if (numbers)
            s.view = Box{view[0].toDouble(), view[1].toDouble(), view[2].toDouble(), view[3].toDouble()};
        if (!numbers || !s.view.valid())
            return fail(expected("view", tr("[xMin, xMax, yMin, yMax] in km with min < max"), viewValue));
    }
    for (const auto& [key, text] : {std::pair{"title", &s.title}, std::pair{"description", &s.description}}) {
        const QJsonValue v = json.value(QLatin1String(key));
        if (!v.isUndefined() && !v.isString())
            return fail(expected(key, tr("a string"), v));
        *text = v.toString();
    }
    if (s.isExpression()) {
        const QJsonValue expressions = json.value("expressions");
        if (!expressions.isObject())
            return fail(tr("key \"expressions\": expected {\"u\": \"…\", \"v\": \"…\"} for the field \"expr\""));
        for (const char* which : {"u", "v"}) {
            const QJsonValue text = expressions.toObject().value(QLatin1String(which));
            if (!text.isString())
                return fail(tr("key \"expressions.%1\": expected a string").arg(QLatin1String(which)));
            (which[0] == 'u' ? s.uExpression : s.vExpression) = text.toString().toStdString();
        }
        const ExpressionFieldResult r = ExpressionField::create(s.uExpression, s.vExpression, s.parameters);
        if (!r) {
            const ExpressionError& e = *r.error;
            const QString message = diagnosticText(e.diagnostic);
            if (e.which != "u" && e.which != "v")
                return fail(tr("key \"parameters\": %1").arg(message));
            const QString key = QStringLiteral("expressions.%1").arg(QString::fromStdString(e.which));
            if (e.position < 0)
                return fail(tr("key \"%1\": %2").arg(key, message));
            return fail(tr("key \"%1\": position %2: %3").arg(key).arg(e.position).arg(message));
        }
    }
    WindFieldPtr windField;
    try {
        windField = buildField(s);
    } catch (const DiagnosticError& e) {
        return fail(tr("key \"parameters\": %1").arg(diagnosticText(e.diagnostic())));
    }
    // What the core refuses to solve (A = B, no finite wind at A or B) is refused here too.
    if (const auto why = validateScenario(coreScenario(s, windField, s.start)))
        return fail(tr("key \"start\": %1").arg(diagnosticText(*why)));
    for (std::size_t i = 0; i < s.extraStarts.size(); ++i)
        if (const auto why = validateScenario(coreScenario(s, windField, s.extraStarts[i])))
            return fail(tr("key \"extraStarts[%1]\": %2").arg(i).arg(diagnosticText(*why)));
    return s;
}

WindFieldPtr buildField(const ScenarioState& state)
{
    if (state.isExpression()) {
        const double scale = state.view.valid() ? std::max(state.view.width(), state.view.height()) : 1.0;
        return makeExpressionField(state.uExpression, state.vExpression, state.parameters, defaultJacobianStep(scale));
    }
    return makeField(state.fieldName, state.parameters, state.airspeed);
}

Scenario coreScenario(const ScenarioState& state, const WindFieldPtr& field, const Vec2& start)
{
    Scenario s;
    s.start = start;
    s.target = state.target;
    s.airspeed = state.airspeed;
    s.field = field;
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

} // namespace zermelo::model
