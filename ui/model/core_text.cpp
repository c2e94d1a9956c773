#include "core_text.h"

#include "language.h"

#include <QCoreApplication>

#include <string>

namespace zermelo::model {

namespace {

constexpr auto kContext = "zermelo::model::CoreText";

// The keys of the catalogue (lupdate reads them here). The core's diagnostic ids
// (core/src/base/diagnostic.cpp, diagnosticId) ...
constexpr const char* kDiagnosticKeys[] = {
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "scenario.no-field"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "scenario.airspeed-not-finite"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "scenario.airspeed-not-positive"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "scenario.airspeed-too-large"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "scenario.start-not-finite"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "scenario.target-not-finite"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "scenario.coordinates-too-large"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "scenario.start-at-target"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "scenario.wind-not-finite-at-ends"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "scenario.depart-not-finite"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "scenario.depart-too-large"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "scenario.wind-not-stationary"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind.not-finite-at"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind.expression-not-finite-at"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind.expression-singular-near"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind.hint-division"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind.hint-logarithm"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind.hint-square-root"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "box.invalid"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "scenario.start-in-obstacle"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "scenario.target-in-obstacle"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "obstacle.syntax"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "obstacle.too-many"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "obstacle.circle-not-finite"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "obstacle.circle-radius"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "obstacle.too-far"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "obstacle.polygon-too-few"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "obstacle.polygon-too-many"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "obstacle.polygon-not-finite"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "obstacle.polygon-zero-area"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "obstacle.polygon-self-intersecting"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "obstacle.target-enclosed"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "obstacle.start-enclosed"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "obstacle.track-enters"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "obstacle.unsupported"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "field.unknown"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "field.unknown-parameter-none"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "field.unknown-parameter"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "field.parameter-not-finite"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "field.parameter-out-of-range"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "field.parameter-zero"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "field.argument-not-finite"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "field.shear-length-zero"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "field.vortex-radius-not-positive"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "field.jet-length-zero"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.jacobian-step"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.too-long"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.empty"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.unexpected-character"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.control-character"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.invalid-utf8"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.non-ascii"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.unmatched-close"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.top-level-comma"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.assignment"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.unclosed"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.unknown-name"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.unknown-function"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.unknown-names"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.known-names"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.known-names-one-parameter"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.known-names-parameters"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.needs-parentheses"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.syntax"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.cannot-parse"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.one-value"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.out-of-memory"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.parameter-too-long"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.parameter-not-name"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.parameter-variable"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.parameter-constant"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.parameter-function"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "expression.parameter-not-finite"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.cancelled"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.heading-samples"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.time-bound"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.time-limit"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.search-budget-invalid"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.integration-failed-everywhere"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.no-extremal"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.grid-finds-no-way"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.grid-beyond-time-bound"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.grid-only"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.search-cut"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.search-budget"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.minimum-principle-rejected"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "grid.nodes"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "grid.stencil"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "grid.route-cells"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.integration-failed-for"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.not-certified-time-varying"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.not-certified-obstacles"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.zone-search-no-path"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.lead-no-path"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.lead-unreachable"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.lead-wind-away"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.lead-beyond-bound"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.lead-no-exact-path"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "solver.lead-wind-singular"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "closed-form.shear-only"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "closed-form.target-off-axis"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "closed-form.airspeed-mismatch"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "closed-form.straight-only"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "closed-form.none"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "closed-form.shear-time-bound"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "closed-form.uniform-unreachable"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "closed-form.uniform-time-bound"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "baseline.samples"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "baseline.max-time"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "baseline.pursuit-blown-away"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "baseline.pursuit-stalls"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "baseline.pursuit-timeout"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "baseline.pursuit-step-limit"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "baseline.pursuit-integration-failed"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "baseline.cross-wind"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "baseline.head-wind"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "family.members"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "family.samples"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "family.too-large"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "family.duration"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "family.bounds"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "family.arrival"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "family.diffracted-rays"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "map.grid-size"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "map.grid-box"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "map.headings"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "map.samples"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "map.too-large"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "map.horizon"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "integration.duration"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "integration.samples"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "fan.rays"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "jacobi.direction"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "caustic.order"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "corridor.fractions"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "corridor.optimal-time"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "contour.values"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-file.unreadable"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-file.unknown-format"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-csv.no-header"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-csv.bad-header"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-csv.unknown-column"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-csv.repeated-column"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-csv.missing-column"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-csv.unknown-unit"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-csv.line-too-long"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-csv.too-many-rows"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-csv.field-count"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-csv.not-number"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-csv.hole"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-csv.no-rows"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-csv.repeated-node"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-csv.missing-node"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grid.uneven"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grid.too-few-nodes"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grid.no-layer"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grid.too-large"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grid.sizes"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grid.spacing"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grid.times"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grid.hole"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grid.too-strong"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-netcdf.error"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-netcdf.no-wind"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-netcdf.shape"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-netcdf.dimensions"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-netcdf.no-coordinate"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-file.unknown-units"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-netcdf.hole"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grid.mixed-units"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grid.latitude"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grib.error"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grib.no-wind"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grib.grid"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grib.mismatch"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grib.unpaired"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-grib.hole"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "wind-file.route-leaves-data"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "unexpected"),
};

// ... the presets' titles, formulas and parameters (core/src/fields/wind_field.cpp, fieldPresets) ...
constexpr const char* kPresetKeys[] = {
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.calm.title"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.calm.formula"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.uniform.title"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.uniform.formula"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.uniform.u0"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.uniform.v0"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.linear-shear.title"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.linear-shear.formula"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.linear-shear.h"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.rotation.title"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.rotation.formula"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.rotation.omega"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.rotation.cx"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.rotation.cy"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.vortex.title"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.vortex.formula"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.vortex.k"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.vortex.r0"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.vortex.cx"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.vortex.cy"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.jet.title"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.jet.formula"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.jet.U"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.jet.L"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.tidal.title"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.tidal.formula"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.tidal.u0"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.tidal.v0"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.tidal.au"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.tidal.av"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.tidal.period"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.tidal.phase"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.moving-vortex.title"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.moving-vortex.formula"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.moving-vortex.k"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.moving-vortex.r0"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.moving-vortex.cx"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.moving-vortex.cy"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.moving-vortex.vx"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.moving-vortex.vy"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.double-gyre.title"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.double-gyre.formula"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.double-gyre.A"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.double-gyre.eps"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.double-gyre.omega"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "preset.double-gyre.L"),
};

// ... and the solver methods (methodName).
constexpr const char* kMethodKeys[] = {
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "method.closed-form"),
    QT_TRANSLATE_NOOP("zermelo::model::CoreText", "method.shooting"),
};

/// The catalogue's text for key, or `english` when the current language has none (English).
QString lookUp(const QString& key, const std::string& english)
{
    const QByteArray k = key.toUtf8();
    const QString text = QCoreApplication::translate(kContext, k.constData());
    return text == key ? QString::fromStdString(english) : text;
}

/// An argument in the interface's language: numbers as formatReadable writes them (the core's
/// kReadableDigits significant digits), a point's coordinates apart by "; " where the decimal
/// point is a comma.
QString argumentText(const DiagnosticArg& arg)
{
    if (const double* v = std::get_if<double>(&arg))
        return formatReadable(*v);
    if (const Vec2* p = std::get_if<Vec2>(&arg)) {
        const bool comma = interfaceLocale().decimalPoint() == QLatin1String(",");
        return QStringLiteral("(%1%2 %3)").arg(formatReadable(p->x()), QLatin1String(comma ? ";" : ","), formatReadable(p->y()));
    }
    return QString::fromStdString(formatArgument(arg));
}

/// %1…%9 of `form` replaced by the formatted arguments in one pass (an argument may contain "%1").
QString substitute(const QString& form, const std::vector<DiagnosticArg>& args)
{
    QString out;
    out.reserve(form.size() + 32);
    for (qsizetype i = 0; i < form.size(); ++i) {
        const QChar c = form.at(i);
        if (c == QLatin1Char('%') && i + 1 < form.size() && form.at(i + 1) >= QLatin1Char('1')
            && form.at(i + 1) <= QLatin1Char('9')) {
            const auto n = static_cast<std::size_t>(form.at(i + 1).unicode() - '1');
            if (n < args.size()) {
                out += argumentText(args[n]);
                ++i;
                continue;
            }
        }
        out += c;
    }
    return out;
}

} // namespace

QString diagnosticKey(DiagnosticCode code) { return QString::fromLatin1(diagnosticId(code)); }

QString presetKey(const FieldPreset& preset, const char* what)
{
    return QStringLiteral("preset.%1.%2").arg(QString::fromStdString(preset.name), QString::fromLatin1(what));
}

QString methodKey(SolveMethod method) { return QStringLiteral("method.%1").arg(QString::fromLatin1(methodName(method))); }

QString diagnosticText(const Diagnostic& d)
{
    if (!d)
        return QString();
    // As describe(): the leading notes first, the diagnostic and its other notes after them.
    QString lead, text = substitute(lookUp(diagnosticKey(d.code), englishFormat(d.code)), d.args);
    for (const Diagnostic& note : d.notes) {
        if (leadsDiagnostic(note.code))
            lead += (lead.isEmpty() ? QString() : QStringLiteral("; ")) + diagnosticText(note);
        else
            text += diagnosticText(note);
    }
    return lead.isEmpty() ? text : QStringLiteral("%1 (%2)").arg(lead, text);
}

QString presetTitle(const FieldPreset& preset) { return lookUp(presetKey(preset, "title"), preset.title); }

QString presetFormula(const FieldPreset& preset) { return lookUp(presetKey(preset, "formula"), preset.description); }

QString parameterDescription(const FieldPreset& preset, const ParameterSpec& spec)
{
    return lookUp(presetKey(preset, spec.key.c_str()), spec.description);
}

QString methodText(SolveMethod method) { return lookUp(methodKey(method), methodName(method)); }

QStringList coreTextKeys()
{
    QStringList out;
    for (const char* k : kDiagnosticKeys)
        out << QString::fromLatin1(k);
    for (const char* k : kPresetKeys)
        out << QString::fromLatin1(k);
    for (const char* k : kMethodKeys)
        out << QString::fromLatin1(k);
    return out;
}

} // namespace zermelo::model
