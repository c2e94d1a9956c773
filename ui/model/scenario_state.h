/// The editable state of one navigation problem as the window shows it: field, airspeed, start,
/// target, extra start points, overlays and view. A plain value with a versioned JSON form.
#pragma once

#include <zermelo/fields/expression_field.hpp>
#include <zermelo/base/scenario.hpp>
#include <zermelo/fields/wind_field.hpp>

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>
#include <QString>

#include <optional>
#include <string>
#include <vector>

namespace zermelo::model {

/// Which layers of the plane view are drawn.
struct Overlays {
    bool quiver = true;          ///< wind arrows
    bool windSpeed = false;      ///< colour map of |w|
    bool fastRegion = true;      ///< where |w| > V
    bool otherExtremals = true;  ///< non-optimal extremals through A and B
    bool backwardFamily = false; ///< extremals into B
    bool forwardFan = false;     ///< extremals from A
    bool wavefronts = false;     ///< fronts of the forward fan at chosen times
    bool timeToGo = false;       ///< time-to-go map with isochrones
    bool caustic = false;        ///< the caustic of the fan from A: where neighbouring extremals focus
    bool cutLocus = false;       ///< the cut locus of A: where two optimal extremals from A meet
    bool corridor = false;       ///< the near-optimal corridor A → B with its contours
    bool baselines = true;       ///< pursuit and straight-track flights
    bool operator==(const Overlays&) const = default;
};

/// The custom wind offered first: a gentle vortex, k·(−y, x)·exp(−r²/r0²), written out.
struct DefaultExpressions {
    static constexpr const char* u = "-k*y*exp(-(x^2 + y^2)/r0^2)";
    static constexpr const char* v = "k*x*exp(-(x^2 + y^2)/r0^2)";
    static ParameterMap parameters() { return {{"k", 8.0}, {"r0", 1.0}}; }
};

/// The field name of a wind read from a data file (ScenarioState::windFile).
inline constexpr const char* kWindFileFieldName = "wind-file";

/// Everything the user edits. Invariant: none (validation happens when the core Scenario is built).
struct ScenarioState {
    Q_DECLARE_TR_FUNCTIONS(zermelo::model::ScenarioState)

public:
    std::string fieldName = "linear-shear"; ///< a preset's name, kExpressionFieldName or kWindFileFieldName
    /// For fieldName "expr" the named constants of the expressions, otherwise the preset's parameters.
    ParameterMap parameters{{"h", 1.0}};
    /// u(x, y) and v(x, y) in km/h of fieldName "expr" (muParser syntax, see ExpressionField);
    /// ignored, and not saved, for a preset.
    std::string uExpression = DefaultExpressions::u;
    std::string vExpression = DefaultExpressions::v;
    /// For fieldName "wind-file": the wind's data file (an absolute path, or ":/…" for the bundled
    /// library's); ignored, and not saved, otherwise. Files store it relative to themselves.
    QString windFile;
    double airspeed = 10.0;              ///< km/h
    double depart = 0.0;                 ///< h: the clock time of the departure from A (for a wind that changes with time); saved only when not 0
    Vec2 start{-2.0, 0.8};               ///< km; against the wind, so the optimum dips into the favourable shear
    Vec2 target{0.0, 0.0};               ///< km
    std::vector<Vec2> extraStarts;       ///< further start points drawn with their optimal paths (experiments)
    Obstacles obstacles;                 ///< the no-fly zones (core/MATH.md § No-fly zones)
    Overlays overlays;
    std::vector<double> wavefrontTimes;  ///< h; empty → quarters of the optimal time
    Box view{-2.5, 2.5, -2.5, 2.5};      ///< km
    QString title;                       ///< shown in the window title, e.g. the experiment's name
    QString description;                 ///< one line on what the scenario shows (library files, tooltips)

    /// Compares the expressions only when both states are "expr".
    bool operator==(const ScenarioState& other) const;
    bool isExpression() const { return fieldName == kExpressionFieldName; }
    bool isWindFile() const { return fieldName == kWindFileFieldName; }

    /// The default scenario of the application: the linear shear (core/MATH.md § The linear shear),
    /// h = 1 km, V = 10 km/h.
    static ScenarioState defaults();

    /// Versioned JSON ({"version": 1, ...}); a custom wind adds "expressions": {"u": …, "v": …}
    /// beside "parameters", a wind from a file "wind_file": its path, relative to `baseDir` (the
    /// folder of the file being written) when one is given; no-fly zones add "obstacles"
    /// (obstaclesJson), written only when there are some.
    QJsonObject toJson(const QString& baseDir = QString()) const;
    /// Parses toJson()'s output. Returns std::nullopt and sets *error (naming the key and what is
    /// wrong with it) on any malformed, missing or out-of-range value: "field", "airspeed", "start"
    /// and "target" are required, the other keys default when absent. Each key is read by a
    /// reader of its own (the structure and the types), then the whole by validateState.
    /// A relative "wind_file" is taken relative to `baseDir` (the scenario file's folder; the
    /// working folder when empty).
    static std::optional<ScenarioState> fromJson(const QJsonObject& json, QString* error, const QString& baseDir = QString());
};

/// The no-fly zones as a scenario file writes them (the key "obstacles"): a list of objects of one
/// key each, {"circle": {"center": [x, y], "radius": r}} or {"polygon": [[x1, y1], [x2, y2], …]}
/// (km; a polygon's corners in order, either orientation, the closing edge implied). The JSON of
/// --solve --json uses the same spelling.
QJsonArray obstaclesJson(const Obstacles& obstacles);

/// Reads obstaclesJson's spelling into *out; the structural fault as a message naming its key
/// ("obstacles[2]", "obstacles[2].circle.radius", "obstacles[0].polygon[3]", … the index counted
/// from 0 as in the list), or std::nullopt. The shapes are not validated here (validateState does
/// that, with validateObstacle's reason); more than kMaxObstacles zones are refused.
std::optional<QString> readObstaclesJson(const QJsonValue& value, Obstacles* out);

/// What is wrong with a state: the key of its file that holds the fault, and why.
struct StateProblem {
    QString key;    ///< "airspeed", "parameters.h", "parameters", "expressions.u", "start", "extraStarts[2]", "obstacles[1]", …
    QString reason; ///< what is wrong with it, in the current language
    std::optional<ExpressionError> expression; ///< the core's error, when an expression or its parameters were refused
    QString text() const; ///< key "…": reason
};

/// The one check of a state, for files and the command line alike: the preset's parameters
/// against their ParameterSpec ranges, the airspeed (0 < V ≤ kMaxAirspeed) and the coordinates
/// (|x|, |y| ≤ kMaxCoordinate), the expressions, and the scenario as the core would refuse it
/// (validateScenario: A ≠ B, finite wind at A and B) for the start and, with checkStarts, each
/// extra start; the no-fly zones (validateObstacle's reason under "obstacles[i]", too many under
/// "obstacles") and B inside one ("target"), A inside one ("start") and each extra start
/// ("extraStarts[i]") with checkStarts; the first fault found, or std::nullopt. With checkStarts
/// false the starts are not checked against the field or the zones (a batch brings its own).
std::optional<StateProblem> validateState(const ScenarioState& state, bool checkStarts = true);

/// A JSON value as an error message shows it: 2.5, true, null, the string "abc", a list of 3 value(s)…
QString describeJson(const QJsonValue& value);

/// Builds the field of a state (throws DiagnosticError, an std::invalid_argument, with the
/// core's diagnostic). A custom wind gets the Jacobian step defaultJacobianStep(larger side of
/// state.view).
WindFieldPtr buildField(const ScenarioState& state);
/// The same with the Jacobian step defaultJacobianStep(jacobianScale) for a custom wind.
WindFieldPtr buildField(const ScenarioState& state, double jacobianScale);

/// The core scenario for start point `start` (throws like buildField).
Scenario coreScenario(const ScenarioState& state, const WindFieldPtr& field, const Vec2& start);

/// The box that frames `points` (km): their bounds widened on each side by `margin` times the
/// larger side, at least `minSide` km a side; the default box for no finite point.
Box framingBox(const std::vector<Vec2>& points, double margin = 0.08, double minSide = 1.0);

/// Parses "0.1, 0.25 0.5" into times (h). Returns std::nullopt on a malformed or non-positive entry.
std::optional<std::vector<double>> parseTimes(const QString& text);
/// The inverse of parseTimes.
QString formatTimes(const std::vector<double>& times);

} // namespace zermelo::model
