/// Diagnostics as data: every status and refusal of the core is a code with its arguments; the
/// English words are made from them here, other languages make theirs from the same code.
#pragma once

#include "zermelo/base/types.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace zermelo {

/// What went wrong (or what is worth saying). Each code has a fixed list of arguments, named in
/// its comment in the order they are stored; the English text of each is in diagnostic.cpp.
/// Every text leads with a plain clause a student reads first (what happened, in words), the
/// technical details after it. A note marked "lead:" is such a clause for its diagnostic: it is
/// written before it, the diagnostic and its other notes then in parentheses (leadsDiagnostic).
/// Codes are never renumbered meaningfully: their stable names (diagnosticId) are what a
/// translation or a JSON reader keys on.
enum class DiagnosticCode {
    None,
    // --- the scenario (validateScenario)
    NoField,                 ///< —
    AirspeedNotFinite,       ///< —
    AirspeedNotPositive,     ///< —
    AirspeedTooLarge,        ///< the largest airspeed (km/h, a count)
    StartNotFinite,          ///< —
    TargetNotFinite,         ///< —
    CoordinatesTooLarge,     ///< the largest coordinate (km, a count)
    StartAtTarget,           ///< —
    WindNotFiniteAtEnds,     ///< —
    DepartNotFinite,         ///< —
    DepartTooLarge,          ///< the largest |departure time| (h, a count)
    WindNotStationary,       ///< the field's name
    WindNotFiniteAt,         ///< point
    ExpressionNotFiniteAt,   ///< the component ("u" or "v"), its expression, x (km), y (km); a hint may follow
    ExpressionSingularNear,  ///< the component ("u" or "v"), its expression, x (km), y (km)
    HintDivision,            ///< note: —
    HintLogarithm,           ///< note: —
    HintSquareRoot,          ///< note: —
    BoxInvalid,              ///< —
    StartInObstacle,         ///< the zone's number (from 1)
    TargetInObstacle,        ///< the zone's number (from 1)
    // --- no-fly zones (obstacles.hpp)
    ObstacleSyntax,          ///< the text as written
    TooManyObstacles,        ///< the most zones (a count)
    CircleNotFinite,         ///< the zone's number
    CircleRadiusNotPositive, ///< the zone's number, the radius (km)
    ObstacleTooFar,          ///< the zone's number, the largest coordinate (km, a count)
    PolygonTooFewVertices,   ///< the zone's number, its vertices (a count)
    PolygonTooManyVertices,  ///< the zone's number, the most vertices (a count)
    PolygonNotFinite,        ///< the zone's number
    PolygonZeroArea,         ///< the zone's number
    PolygonSelfIntersecting, ///< the zone's number, one edge, another edge (edge k joins vertices k and k + 1)
    TargetEnclosed,          ///< —
    StartEnclosed,           ///< —
    TrackEntersObstacle,     ///< the zone's number, the point where the track enters it
    ObstaclesUnsupported,    ///< —
    // --- wind fields (makeField, the presets' constructors)
    UnknownField,            ///< name, the known names separated by spaces
    UnknownParameterNone,    ///< key, field
    UnknownParameter,        ///< key, field, the known keys separated by spaces
    ParameterNotFinite,      ///< key, field
    ParameterOutOfRange,     ///< key, field, min, max, value
    ParameterZero,           ///< key, field
    FieldArgumentNotFinite,  ///< the argument's name ("u0", "h", …)
    ShearLengthZero,         ///< —
    VortexRadiusNotPositive, ///< —
    JetLengthZero,           ///< —
    // --- custom winds (ExpressionField)
    JacobianStepInvalid,          ///< —
    ExpressionTooLong,            ///< the limit (characters)
    ExpressionEmpty,              ///< —
    ExpressionUnexpectedCharacter, ///< the character
    ExpressionControlCharacter,   ///< its code
    ExpressionInvalidUtf8,        ///< —
    ExpressionNonAscii,           ///< the character (UTF-8)
    ExpressionUnmatchedClose,     ///< —
    ExpressionTopLevelComma,      ///< —
    ExpressionAssignment,         ///< —
    ExpressionUnclosed,           ///< —
    ExpressionUnknownName,        ///< the name; a note Known… follows
    ExpressionUnknownFunction,    ///< the name; a note Known… follows
    ExpressionUnknownNames,       ///< the names, quoted and separated by ", "; a note Known… follows
    KnownNames,                   ///< note: —
    KnownNamesOneParameter,       ///< note: the parameter
    KnownNamesParameters,         ///< note: the parameters separated by ", "
    ExpressionNeedsParentheses,   ///< the function's name
    ExpressionSyntax,             ///< muParser's own (English) message
    ExpressionCannotParse,        ///< —
    ExpressionOneValue,           ///< —
    ExpressionOutOfMemory,        ///< —
    ExpressionParameterTooLong,   ///< key, the limit (characters)
    ExpressionParameterNotName,   ///< key
    ExpressionParameterVariable,  ///< key
    ExpressionParameterConstant,  ///< key
    ExpressionParameterFunction,  ///< key
    ExpressionParameterNotFinite, ///< key
    // --- solvers
    Cancelled,                    ///< —
    HeadingSamplesOutOfRange,     ///< the smallest, the largest
    TimeBoundInvalid,             ///< —
    TimeLimitInvalid,             ///< —
    SearchBudgetInvalid,          ///< —
    IntegrationFailedEverywhere,  ///< —
    NoExtremalWithin,             ///< T_max (h); notes may follow
    GridFindsNoWay,               ///< note: —
    GridBeyondTimeBound,          ///< note: the grid's time (h)
    GridOnly,                     ///< the grid's time (h); notes may follow
    SearchCut,                    ///< note: the time limit (s), the last guard
    SearchBudget,                 ///< note: the rays traced, their integration steps
    MinimumPrincipleRejected,     ///< note: the number of paths
    IntegrationFailedFor,         ///< note: the number of headings, the number traced
    NotCertifiedTimeVarying,      ///< —: why a solution in a wind that changes with time is not certified
    NotCertifiedObstacles,        ///< —: why a path round no-fly zones is not certified
    ZoneSearchNoPath,             ///< T_max (h)
    LeadNoPath,                   ///< lead: —
    LeadUnreachable,              ///< lead: —
    LeadWindAway,                 ///< lead: —
    LeadBeyondBound,              ///< lead: —
    LeadNoExactPath,              ///< lead: —
    LeadWindSingular,             ///< lead: a point near which the wind is not finite
    ClosedFormShearOnly,          ///< —
    ClosedFormTargetOffAxis,      ///< —
    ClosedFormAirspeedMismatch,   ///< —
    ClosedFormStraightOnly,       ///< —
    NoClosedForm,                 ///< the field's name
    ShearTimeBound,               ///< T_max (h)
    UniformUnreachable,           ///< the wind speed (km/h), V (km/h)
    UniformTimeBound,             ///< T_max (h)
    // --- baselines
    BaselineSamples,              ///< the largest number of samples
    BaselineMaxTime,              ///< —
    PursuitBlownAway,             ///< t (h), point
    PursuitStalls,                ///< point
    PursuitTimeout,               ///< T_max (h), point, distance from B (km)
    PursuitStepLimit,             ///< steps, point
    PursuitIntegrationFailed,     ///< point
    CrossWindTooStrong,           ///< point
    HeadWindTooStrong,            ///< point
    // --- families and the time-to-go map
    FamilyMembers,                ///< the largest number of members
    FamilySamples,                ///< the largest number of samples
    FamilyTooLarge,               ///< —
    FamilyDuration,               ///< —
    FamilyBounds,                 ///< —
    FamilyArrival,                ///< the largest |arrival time| (h, a count)
    FamilyDiffractedRays,         ///< the largest number of rays of a fan round a zone
    MapGridSize,                  ///< the most cells a side
    MapGridBox,                   ///< —
    MapHeadings,                  ///< the largest number of headings
    MapSamples,                   ///< the largest number of samples
    MapTooLarge,                  ///< —
    MapHorizon,                   ///< —
    // --- the grid value function (grid_solver.hpp)
    GridNodes,                    ///< the largest number of nodes a side
    GridStencil,                  ///< the smallest radius, the largest
    GridRouteCells,               ///< the smallest number of cells, the largest
    // --- single integrations (integrateExtremal)
    IntegrationDuration,          ///< —
    IntegrationSamples,           ///< —
    // --- Jacobi fields, the caustic, the corridor and contours
    FanRays,                      ///< the smallest number of rays, the largest
    JacobiDirection,              ///< —
    CausticOrder,                 ///< —
    CorridorFractions,            ///< the largest fraction
    CorridorOptimalTime,          ///< —
    ContourValues,                ///< —
    // --- wind files (wind_file.hpp, gridded_field.hpp)
    WindFileUnreadable,           ///< the file
    WindFileUnknownFormat,        ///< the file
    WindCsvNoHeader,              ///< the file
    WindCsvBadHeader,             ///< the file, the column as written
    WindCsvUnknownColumn,         ///< the file, the column's name
    WindCsvRepeatedColumn,        ///< the file, the column's name
    WindCsvMissingColumn,         ///< the file, the column's name
    WindCsvUnknownUnit,           ///< the file, the column, the unit, the known units
    WindCsvLineTooLong,           ///< the file, the line, the limit (characters)
    WindCsvTooManyRows,           ///< the file, the limit
    WindCsvFieldCount,            ///< the file, the line, the fields expected, the fields found
    WindCsvNotNumber,             ///< the file, the line, the column, the text
    WindCsvHole,                  ///< the file, the line, the column
    WindCsvNoRows,                ///< the file
    WindCsvRepeatedNode,          ///< the file, the line, the earlier line
    WindCsvMissingNode,           ///< the file, a missing node (km), its time (h), how many are missing
    WindGridUneven,                ///< the file, the axis, a coordinate, where it should be
    WindGridTooFewNodes,          ///< the source, the fewest nodes, nx, ny
    WindGridNoLayer,              ///< the source
    WindGridTooLarge,             ///< the source, the most nodes
    WindGridSizes,                ///< the source
    WindGridSpacing,              ///< the source
    WindGridTimes,                ///< the source
    WindGridHole,                 ///< the source, the node (km), its time (h)
    WindGridTooStrong,            ///< the source, the node (km), its time (h), the component (km/h), the limit (km/h)
    WindNcError,                  ///< the file, the library's message
    WindNcNoWind,                 ///< the file
    WindNcShape,                  ///< the file, u's name, v's name
    WindNcDimensions,             ///< the file, the variable, the dimension
    WindNcNoCoordinate,           ///< the file, the dimension
    WindNcUnknownUnits,           ///< the file, the variable, its units, the known units
    WindNcHole,                   ///< the file, the variable, the node (km), its time (h)
    WindGridMixedUnits,           ///< the file
    WindGridLatitude,             ///< the file
    WindGribError,                ///< the file, the library's message
    WindGribNoWind,               ///< the file
    WindGribGrid,                 ///< the file, the grid's type
    WindGribMismatch,             ///< the file
    WindGribUnpaired,             ///< the file, the time (h from the first)
    WindGribHole,                 ///< the file, the message's short name, the node (longitude, latitude), its validity (h since 1970)
    WindRouteLeavesData,          ///< the point where the fastest route leaves the data (km), its clock time (h)
    // --- anything else an exception carried
    Unexpected,                   ///< the exception's (English) what()
};

/// One argument of a diagnostic: a number, a count, a name (not translated) or a point (km).
using DiagnosticArg = std::variant<double, std::int64_t, std::string, Vec2>;

/// A code, its arguments and the notes that add to it (a compiler's "note:"), each itself a
/// diagnostic. Invariant: the arguments are those listed at the code.
struct Diagnostic {
    DiagnosticCode code = DiagnosticCode::None;
    std::vector<DiagnosticArg> args;
    std::vector<Diagnostic> notes;

    Diagnostic() = default;
    explicit Diagnostic(DiagnosticCode c, std::vector<DiagnosticArg> arguments = {})
        : code(c), args(std::move(arguments))
    {
    }
    explicit operator bool() const { return code != DiagnosticCode::None; }
    bool operator==(const Diagnostic&) const = default;
    /// Appends a note; returns *this.
    Diagnostic& note(Diagnostic n);
};

/// Every code but None, in declaration order (tests, translation tables).
const std::vector<DiagnosticCode>& allDiagnosticCodes();

/// The stable name of a code, e.g. "scenario.start-at-target" (JSON, translation keys).
const char* diagnosticId(DiagnosticCode code);

/// The English form of a code with %1, %2, … where its arguments go.
const char* englishFormat(DiagnosticCode code);

/// True for the notes that lead their diagnostic (the "lead:" codes): describe() writes them first,
/// joined by "; ", and the diagnostic with its other notes after them in parentheses.
bool leadsDiagnostic(DiagnosticCode code);

/// The significant digits of the numbers a person reads in a diagnostic (and in the window).
inline constexpr int kReadableDigits = 4;

/// How an argument is written in every language: numbers to kReadableDigits significant digits
/// (printf's %.4g: 2.585, 0.05, -204.4), counts in full, points as "(x, y)" with such
/// coordinates, names as they are.
std::string formatArgument(const DiagnosticArg& arg);

/// `format` with %1…%9 replaced by the formatted arguments, in one pass.
std::string substituteArguments(std::string_view format, const std::vector<DiagnosticArg>& args);

/// The English text of a diagnostic with its notes appended (empty for None).
std::string describe(const Diagnostic& diagnostic);

/// An invalid argument at the core's boundary, with its diagnostic; what() is describe(diagnostic()).
class DiagnosticError : public std::invalid_argument {
public:
    explicit DiagnosticError(Diagnostic diagnostic);
    const Diagnostic& diagnostic() const { return m_diagnostic; }

protected:
    /// For errors that say more than their diagnostic (where it is: "u, position 2: …").
    DiagnosticError(Diagnostic diagnostic, const std::string& what);

private:
    Diagnostic m_diagnostic;
};

} // namespace zermelo
