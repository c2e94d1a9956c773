#include "scenario_state.h"

#include <zermelo/expression_field.hpp>

#include <QJsonArray>
#include <QRegularExpression>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace zermelo::ui {

namespace {

constexpr int kVersion = 1;

QJsonArray pointJson(const Vec2& p) { return QJsonArray{p.x(), p.y()}; }

bool readPoint(const QJsonValue& v, Vec2* out)
{
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 2 || !a[0].isDouble() || !a[1].isDouble())
        return false;
    *out = Vec2(a[0].toDouble(), a[1].toDouble());
    return isFinite(*out);
}

} // namespace

bool ScenarioState::operator==(const ScenarioState& o) const
{
    return fieldName == o.fieldName && parameters == o.parameters && airspeed == o.airspeed && start == o.start
        && target == o.target && extraStarts == o.extraStarts && overlays == o.overlays
        && wavefrontTimes == o.wavefrontTimes && view.xMin == o.view.xMin && view.xMax == o.view.xMax
        && view.yMin == o.view.yMin && view.yMax == o.view.yMax && title == o.title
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
                       {"title", title}};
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
    if (json.value("version").toInt(-1) != kVersion)
        return fail(tr("key \"version\": expected %1").arg(kVersion));
    ScenarioState s;
    const QString field = json.value("field").toString();
    if (!findPreset(field.toStdString()) && field != QLatin1String(kExpressionFieldName))
        return fail(tr("key \"field\": unknown field \"%1\"").arg(field));
    s.fieldName = field.toStdString();
    s.parameters.clear();
    const QJsonObject params = json.value("parameters").toObject();
    for (auto it = params.begin(); it != params.end(); ++it) {
        if (!it.value().isDouble())
            return fail(tr("key \"parameters.%1\": expected a number").arg(it.key()));
        s.parameters[it.key().toStdString()] = it.value().toDouble();
    }
    if (!json.value("airspeed").isDouble())
        return fail(tr("key \"airspeed\": expected a number"));
    s.airspeed = json.value("airspeed").toDouble();
    if (!readPoint(json.value("start"), &s.start))
        return fail(tr("key \"start\": expected [x, y]"));
    if (!readPoint(json.value("target"), &s.target))
        return fail(tr("key \"target\": expected [x, y]"));
    for (const QJsonValue& v : json.value("extraStarts").toArray()) {
        Vec2 p;
        if (!readPoint(v, &p))
            return fail(tr("key \"extraStarts\": expected a list of [x, y]"));
        s.extraStarts.push_back(p);
    }
    const QJsonObject ov = json.value("overlays").toObject();
    const auto flag = [&ov](const char* key, bool fallback) { return ov.value(key).toBool(fallback); };
    s.overlays.quiver = flag("quiver", s.overlays.quiver);
    s.overlays.windSpeed = flag("windSpeed", s.overlays.windSpeed);
    s.overlays.fastRegion = flag("fastRegion", s.overlays.fastRegion);
    s.overlays.otherExtremals = flag("otherExtremals", s.overlays.otherExtremals);
    s.overlays.backwardFamily = flag("backwardFamily", s.overlays.backwardFamily);
    s.overlays.forwardFan = flag("forwardFan", s.overlays.forwardFan);
    s.overlays.wavefronts = flag("wavefronts", s.overlays.wavefronts);
    s.overlays.timeToGo = flag("timeToGo", s.overlays.timeToGo);
    s.overlays.baselines = flag("baselines", s.overlays.baselines);
    for (const QJsonValue& v : json.value("wavefrontTimes").toArray()) {
        if (!v.isDouble() || !(v.toDouble() > 0.0))
            return fail(tr("key \"wavefrontTimes\": expected positive numbers"));
        s.wavefrontTimes.push_back(v.toDouble());
    }
    const QJsonArray view = json.value("view").toArray();
    if (view.size() == 4) {
        s.view = Box{view[0].toDouble(), view[1].toDouble(), view[2].toDouble(), view[3].toDouble()};
        if (!s.view.valid())
            return fail(tr("key \"view\": expected [xMin, xMax, yMin, yMax] with min < max"));
    }
    s.title = json.value("title").toString();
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
            const QString message = QString::fromStdString(e.message);
            if (e.which != "u" && e.which != "v")
                return fail(tr("key \"parameters\": %1").arg(message));
            const QString key = QStringLiteral("expressions.%1").arg(QString::fromStdString(e.which));
            if (e.position < 0)
                return fail(tr("key \"%1\": %2").arg(key, message));
            return fail(tr("key \"%1\": position %2: %3").arg(key).arg(e.position).arg(message));
        }
    }
    try {
        buildField(s);
    } catch (const std::exception& e) {
        return fail(tr("field parameters: %1").arg(QString::fromStdString(e.what())));
    }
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

} // namespace zermelo::ui
