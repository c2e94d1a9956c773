// The English words of the core's diagnostics: one table, code → stable name and text.
#include "zermelo/base/diagnostic.hpp"

#include <algorithm>
#include <array>
#include <cinttypes>
#include <cstdio>

namespace zermelo {

namespace {

struct Entry {
    DiagnosticCode code;
    const char* id;
    const char* english;
    bool lead = false; ///< a plain clause written before its diagnostic (leadsDiagnostic)
};

using C = DiagnosticCode;

// Notes are appended to their diagnostic's text as they stand, so each begins with its own
// separator ("; …", " (…)"); the leading notes (lead = true) are clauses of their own.
constexpr Entry kTable[] = {
    {C::None, "none", ""},
    {C::NoField, "scenario.no-field", "no wind is set"},
    {C::AirspeedNotFinite, "scenario.airspeed-not-finite", "the airspeed V is not a number (it must be finite)"},
    {C::AirspeedNotPositive, "scenario.airspeed-not-positive", "the airspeed V must be more than zero"},
    {C::AirspeedTooLarge, "scenario.airspeed-too-large", "the airspeed V is too large (at most %1 km/h)"},
    {C::StartNotFinite, "scenario.start-not-finite", "the start A is not a point (its coordinates must be finite)"},
    {C::TargetNotFinite, "scenario.target-not-finite", "the target B is not a point (its coordinates must be finite)"},
    {C::CoordinatesTooLarge, "scenario.coordinates-too-large", "A or B is too far out (coordinates beyond ±%1 km are not supported)"},
    {C::StartAtTarget, "scenario.start-at-target", "the start A is at the target B: there is nothing to fly"},
    {C::WindNotFiniteAtEnds, "scenario.wind-not-finite-at-ends", "the wind has no value at A or at B (it is not finite there)"},
    {C::DepartNotFinite, "scenario.depart-not-finite", "the departure time is not a number (it must be finite)"},
    {C::DepartTooLarge, "scenario.depart-too-large", "the departure time is too far from 0 (at most ±%1 h)"},
    {C::WindNotStationary, "scenario.wind-not-stationary",
     "the wind changes with time: this is computed for winds that do not ('%1' changes with time)"},
    {C::WindNotFiniteAt, "wind.not-finite-at", "the wind has no value at %1 (it is not finite there)"},
    {C::ExpressionNotFiniteAt, "wind.expression-not-finite-at", "%1 = %2 is not finite at x = %3 km, y = %4 km"},
    {C::ExpressionSingularNear, "wind.expression-singular-near",
     "%1 = %2 is not finite near x = %3 km, y = %4 km: the wind has a singularity in view"},
    {C::HintDivision, "wind.hint-division", " (division by zero?)"},
    {C::HintLogarithm, "wind.hint-logarithm", " (logarithm of zero or of a negative number?)"},
    {C::HintSquareRoot, "wind.hint-square-root", " (square root of a negative number?)"},
    {C::BoxInvalid, "box.invalid", "the box is not valid (it must be finite, with min < max)"},
    {C::StartInObstacle, "scenario.start-in-obstacle", "the start A lies inside no-fly zone %1: the airship may not be there"},
    {C::TargetInObstacle, "scenario.target-in-obstacle", "the target B lies inside no-fly zone %1: the airship may not go there"},
    {C::ObstacleSyntax, "obstacle.syntax", "'%1' is not a no-fly zone (write circle:CX,CY,R or polygon:X1,Y1;X2,Y2;X3,Y3…, in km)"},
    {C::TooManyObstacles, "obstacle.too-many", "there are too many no-fly zones (at most %1)"},
    {C::CircleNotFinite, "obstacle.circle-not-finite", "no-fly zone %1 (a circle) has a centre or radius that is not a number"},
    {C::CircleRadiusNotPositive, "obstacle.circle-radius", "no-fly zone %1 (a circle) needs a radius of more than zero (it has %2 km)"},
    {C::ObstacleTooFar, "obstacle.too-far", "no-fly zone %1 is too far out (coordinates beyond ±%2 km are not supported)"},
    {C::PolygonTooFewVertices, "obstacle.polygon-too-few", "no-fly zone %1 (a polygon) needs at least 3 corners (it has %2)"},
    {C::PolygonTooManyVertices, "obstacle.polygon-too-many", "no-fly zone %1 (a polygon) has too many corners (at most %2)"},
    {C::PolygonNotFinite, "obstacle.polygon-not-finite", "no-fly zone %1 (a polygon) has a corner that is not a point (its coordinates must be finite)"},
    {C::PolygonZeroArea, "obstacle.polygon-zero-area", "no-fly zone %1 (a polygon) encloses no area (its corners lie on one line)"},
    {C::PolygonSelfIntersecting, "obstacle.polygon-self-intersecting",
     "no-fly zone %1 (a polygon) crosses itself (its edges %2 and %3 meet; edge k joins corners k and k + 1)"},
    {C::TargetEnclosed, "obstacle.target-enclosed", "B is enclosed by no-fly zones: no path from A can reach it"},
    {C::StartEnclosed, "obstacle.start-enclosed", "A is enclosed by no-fly zones: no path from it can leave them"},
    {C::TrackEntersObstacle, "obstacle.track-enters", "it runs into no-fly zone %1 (at %2)"},
    {C::ObstaclesUnsupported, "obstacle.unsupported", "this is not computed with no-fly zones yet"},
    {C::UnknownField, "field.unknown", "there is no wind field called '%1' (known: %2)"},
    {C::UnknownParameterNone, "field.unknown-parameter-none", "the field '%2' takes no parameters (got '%1')"},
    {C::UnknownParameter, "field.unknown-parameter", "the field '%2' has no parameter '%1' (known: %3)"},
    {C::ParameterNotFinite, "field.parameter-not-finite", "parameter '%1' of field '%2' is not a number (it must be finite)"},
    {C::ParameterOutOfRange, "field.parameter-out-of-range", "parameter '%1' of field '%2' is out of range (it must lie in [%3, %4], got %5)"},
    {C::ParameterZero, "field.parameter-zero", "parameter '%1' of field '%2' must not be zero"},
    {C::FieldArgumentNotFinite, "field.argument-not-finite", "%1 is not a number (it must be finite)"},
    {C::ShearLengthZero, "field.shear-length-zero", "h must not be zero (the shear u = -(V/h)·y would be infinite)"},
    {C::VortexRadiusNotPositive, "field.vortex-radius-not-positive", "r0 must be more than zero"},
    {C::JetLengthZero, "field.jet-length-zero", "L must not be zero"},
    {C::JacobianStepInvalid, "expression.jacobian-step", "the Jacobian step is not valid (it must be a finite positive number of km)"},
    {C::ExpressionTooLong, "expression.too-long", "the expression is too long (more than %1 characters)"},
    {C::ExpressionEmpty, "expression.empty", "the expression is empty"},
    {C::ExpressionUnexpectedCharacter, "expression.unexpected-character", "the character '%1' does not belong here"},
    {C::ExpressionControlCharacter, "expression.control-character", "an invisible control character does not belong here (code %1)"},
    {C::ExpressionInvalidUtf8, "expression.invalid-utf8", "the text is not valid UTF-8"},
    {C::ExpressionNonAscii, "expression.non-ascii",
     "the character '%1' is not understood (only ASCII is: write * for ·, - for −, x^2 for x²)"},
    {C::ExpressionUnmatchedClose, "expression.unmatched-close", "a ')' has no matching '('"},
    {C::ExpressionTopLevelComma, "expression.top-level-comma", "a ',' stands outside the arguments of a function (one value is expected)"},
    {C::ExpressionAssignment, "expression.assignment", "'=' is not allowed (it assigns; to compare, write ==)"},
    {C::ExpressionUnclosed, "expression.unclosed", "'(' is never closed"},
    {C::ExpressionUnknownName, "expression.unknown-name", "unknown name '%1'"},
    {C::ExpressionUnknownFunction, "expression.unknown-function", "unknown function '%1'"},
    {C::ExpressionUnknownNames, "expression.unknown-names", "unknown names %1"},
    {C::KnownNames, "expression.known-names", " (the variables are x, y and t, the constants pi and e)"},
    {C::KnownNamesOneParameter, "expression.known-names-one-parameter",
     " (the variables are x, y and t, the constants pi and e, the parameter %1)"},
    {C::KnownNamesParameters, "expression.known-names-parameters",
     " (the variables are x, y and t, the constants pi and e, the parameters %1)"},
    {C::ExpressionNeedsParentheses, "expression.needs-parentheses", "the function '%1' needs its arguments in parentheses"},
    {C::ExpressionSyntax, "expression.syntax", "the expression cannot be read (%1)"},
    {C::ExpressionCannotParse, "expression.cannot-parse", "the expression cannot be read"},
    {C::ExpressionOneValue, "expression.one-value", "the expression gives several values (one is expected)"},
    {C::ExpressionOutOfMemory, "expression.out-of-memory", "out of memory"},
    {C::ExpressionParameterTooLong, "expression.parameter-too-long", "parameter '%1' has too long a name (more than %2 characters)"},
    {C::ExpressionParameterNotName, "expression.parameter-not-name",
     "parameter '%1' is not a name (a letter or _ followed by letters, digits or _)"},
    {C::ExpressionParameterVariable, "expression.parameter-variable", "parameter '%1' is a variable of the field"},
    {C::ExpressionParameterConstant, "expression.parameter-constant", "parameter '%1' is a built-in constant"},
    {C::ExpressionParameterFunction, "expression.parameter-function", "parameter '%1' is the name of a function"},
    {C::ExpressionParameterNotFinite, "expression.parameter-not-finite", "parameter '%1' is not a number (it must be finite)"},
    {C::Cancelled, "solver.cancelled", "cancelled"},
    {C::HeadingSamplesOutOfRange, "solver.heading-samples", "too few or too many headings (headingSamples must lie in [%1, %2])"},
    {C::TimeBoundInvalid, "solver.time-bound", "the time bound is not valid (it must be positive and finite)"},
    {C::TimeLimitInvalid, "solver.time-limit", "the time limit is not valid (it must be positive and finite)"},
    {C::SearchBudgetInvalid, "solver.search-budget-invalid",
     "the search's work budget is too small (it needs at least 2 rays, 1 Newton solve and 1 integration step)"},
    {C::IntegrationFailedEverywhere, "solver.integration-failed-everywhere",
     "no path from A could be computed (the integration failed for every heading: step limit or a wind that is not finite)"},
    {C::NoExtremalWithin, "solver.no-extremal", "no extremal from A reaches B within T_max = %1 h"},
    {C::GridFindsNoWay, "solver.grid-finds-no-way", ", and a grid solution around A and B finds no way to B either"},
    {C::GridBeyondTimeBound, "solver.grid-beyond-time-bound", "; a grid solution reaches B in about %1 h, beyond that bound"},
    {C::GridOnly, "solver.grid-only",
     "a grid solution reaches B in about %1 h, but no exact extremal through A and B could be refined from it: the paths "
     "from A depend too sensitively on the heading"},
    {C::SearchCut, "solver.search-cut", "; the search was cut short by its time limit of %1 s"},
    {C::SearchBudget, "solver.search-budget", "; the search stopped at its work budget, after %1 rays and %2 integration steps"},
    {C::MinimumPrincipleRejected, "solver.minimum-principle-rejected", "; %1 path(s) through B violate the minimum principle"},
    {C::IntegrationFailedFor, "solver.integration-failed-for", "; the integration failed for %1 of %2 headings"},
    {C::NotCertifiedTimeVarying, "solver.not-certified-time-varying",
     "the wind changes with time: the optimality of this path is not certified (the front of extremals from A at the "
     "departure time was not resolved up to its time; the grid in time is a check, not a proof)"},
    {C::NotCertifiedObstacles, "solver.not-certified-obstacles",
     "the path goes round no-fly zones: its optimality is not certified (the certificate round the zones does not "
     "hold here: the wind changes with time, B lies on a zone's rim, or a cell stayed open; the grid, which respects "
     "the zones, checks it, and the fastest path ignoring them is a proven lower bound)"},
    {C::ZoneSearchNoPath, "solver.zone-search-no-path", "no path round the no-fly zones reaches B within %1 h"},
    {C::LeadNoPath, "solver.lead-no-path", "no path from A to B was found", true},
    {C::LeadUnreachable, "solver.lead-unreachable", "B cannot be reached from A", true},
    {C::LeadWindAway, "solver.lead-wind-away", "the wind blows away from B faster than the airship flies", true},
    {C::LeadBeyondBound, "solver.lead-beyond-bound", "no path reaches B within the time searched", true},
    {C::LeadNoExactPath, "solver.lead-no-exact-path", "no exact optimal path could be found", true},
    {C::LeadWindSingular, "solver.lead-wind-singular", "the wind is not finite along most paths, e.g. near %1", true},
    {C::ClosedFormShearOnly, "closed-form.shear-only", "the closed form applies only to the linear shear field"},
    {C::ClosedFormTargetOffAxis, "closed-form.target-off-axis", "the closed form needs the target B on the zero-wind line y = 0"},
    {C::ClosedFormAirspeedMismatch, "closed-form.airspeed-mismatch",
     "the linear shear was built for a different airspeed than the scenario's"},
    {C::ClosedFormStraightOnly, "closed-form.straight-only", "the straight-line closed form applies only to calm and uniform wind"},
    {C::NoClosedForm, "closed-form.none",
     "this wind has no closed form ('%1' with this target: only calm, uniform, and linear shear with B on y = 0 have one)"},
    {C::ShearTimeBound, "closed-form.shear-time-bound",
     "no path reaches B within the time bound (no extremal of the linear shear reaches B within T_max = %1 h)"},
    {C::UniformUnreachable, "closed-form.uniform-unreachable",
     "the wind blows away from B faster than the airship flies (the wind, %1 km/h, is at least as fast as the airspeed "
     "V = %2 km/h, and A is outside the cone of starts that reach B)"},
    {C::UniformTimeBound, "closed-form.uniform-time-bound",
     "the flight takes longer than the time bound (the straight flight needs more than T_max = %1 h)"},
    {C::BaselineSamples, "baseline.samples", "a baseline path needs between 2 and %1 samples"},
    {C::BaselineMaxTime, "baseline.max-time",
     "the maximum flight time is not valid (it must be finite and non-negative; 0 picks it automatically)"},
    {C::PursuitBlownAway, "baseline.pursuit-blown-away", "the wind carries it away from B (more than 100 × |AB| away by t = %1 h)"},
    {C::PursuitStalls, "baseline.pursuit-stalls", "the wind holds it still at %1 (the wind there cancels the airspeed)"},
    {C::PursuitTimeout, "baseline.pursuit-timeout", "it does not reach B in time (still %3 km from B at T_max = %1 h, at %2)"},
    {C::PursuitStepLimit, "baseline.pursuit-step-limit", "its path could not be computed to the end (the integration stopped after %1 steps at %2)"},
    {C::PursuitIntegrationFailed, "baseline.pursuit-integration-failed", "its path could not be computed (the integration failed at %1)"},
    {C::CrossWindTooStrong, "baseline.cross-wind", "the cross wind blows it off the track (at %1 it is faster than the airspeed)"},
    {C::HeadWindTooStrong, "baseline.head-wind", "the head wind holds it back (at %1 it leaves no ground speed towards B)"},
    {C::FamilyMembers, "family.members", "a family needs between 1 and %1 members"},
    {C::FamilySamples, "family.samples", "a family member needs between 2 and %1 samples"},
    {C::FamilyTooLarge, "family.too-large", "a family of that many members × samples is absurdly large"},
    {C::FamilyDuration, "family.duration", "the duration of a family must be positive and finite"},
    {C::FamilyBounds, "family.bounds", "the bounds of a family must be a valid box"},
    {C::FamilyArrival, "family.arrival",
     "the family into B in a wind that changes with time needs the time of arrival at B (a finite clock time within ±%1 h)"},
    {C::FamilyDiffractedRays, "family.diffracted-rays",
     "a fan round a no-fly zone needs between 0 and %1 rays, and at most a million samples in all"},
    {C::MapGridSize, "map.grid-size", "a time-to-go grid needs between 1 and %1 cells a side"},
    {C::MapGridBox, "map.grid-box", "the box of a time-to-go grid must be finite with xMin < xMax and yMin < yMax"},
    {C::MapHeadings, "map.headings", "a time-to-go map needs between 3 and %1 headings"},
    {C::MapSamples, "map.samples", "a time-to-go map needs between 2 and %1 samples per extremal"},
    {C::MapTooLarge, "map.too-large", "a time-to-go map of that many headings × samples is absurdly large"},
    {C::MapHorizon, "map.horizon", "the horizon of a time-to-go map must be finite and non-negative"},
    {C::GridNodes, "grid.nodes", "a grid of the value function needs between 2 and %1 nodes a side"},
    {C::GridStencil, "grid.stencil", "the stencil radius of the grid solver must lie in [%1, %2]"},
    {C::GridRouteCells, "grid.route-cells", "a grid route needs between %1 and %2 cells"},
    {C::IntegrationDuration, "integration.duration", "integration duration must be positive and finite"},
    {C::IntegrationSamples, "integration.samples", "an integrated path needs at least 2 samples"},
    {C::FanRays, "fan.rays", "a fan of Jacobi fields needs between %1 and %2 rays"},
    {C::JacobiDirection, "jacobi.direction", "the direction of a Jacobi field is +1 (from A) or -1 (into B)"},
    {C::CausticOrder, "caustic.order", "the caustic needs conjugate points of order 1 at least"},
    {C::CorridorFractions, "corridor.fractions", "the fractions of the corridor's contours must lie in (0, %1]"},
    {C::CorridorOptimalTime, "corridor.optimal-time", "the optimal time of a corridor must be positive and finite (or not given)"},
    {C::ContourValues, "contour.values", "the values of a contour must be one per node of its grid"},
    {C::WindFileUnreadable, "wind-file.unreadable", "cannot read the wind file %1"},
    {C::WindFileUnknownFormat, "wind-file.unknown-format", "%1 is not a wind file this program reads (a CSV grid, NetCDF or GRIB)"},
    {C::WindCsvNoHeader, "wind-csv.no-header", "%1 has no header: its first line must name the columns, e.g. x,y,u,v or x,y,t,u,v"},
    {C::WindCsvBadHeader, "wind-csv.bad-header", "%1: the column '%2' of the header is not a name with an optional unit, e.g. u [m/s]"},
    {C::WindCsvUnknownColumn, "wind-csv.unknown-column", "%1: the header names a column '%2', which is not one of x, y, t, u, v"},
    {C::WindCsvRepeatedColumn, "wind-csv.repeated-column", "%1: the header names the column '%2' twice"},
    {C::WindCsvMissingColumn, "wind-csv.missing-column", "%1: the header has no column '%2' (x, y, u and v are needed, t is optional)"},
    {C::WindCsvUnknownUnit, "wind-csv.unknown-unit", "%1: the unit '%3' of the column %2 is not known (known: %4)"},
    {C::WindCsvLineTooLong, "wind-csv.line-too-long", "%1, line %2: the line is longer than %3 characters"},
    {C::WindCsvTooManyRows, "wind-csv.too-many-rows", "%1 has more than %2 rows, the limit of a CSV wind file (a NetCDF file holds larger grids)"},
    {C::WindCsvFieldCount, "wind-csv.field-count", "%1, line %2: %4 values where the header names %3 columns"},
    {C::WindCsvNotNumber, "wind-csv.not-number", "%1, line %2: the %3 value '%4' is not a number"},
    {C::WindCsvHole, "wind-csv.hole", "%1, line %2: the %3 value is missing or not finite (the grid has a hole there)"},
    {C::WindCsvNoRows, "wind-csv.no-rows", "%1 has a header but no data rows"},
    {C::WindCsvRepeatedNode, "wind-csv.repeated-node", "%1, line %2: the node of this line was already given on line %3"},
    {C::WindCsvMissingNode, "wind-csv.missing-node", "%1 is not a complete grid: no row for the node %2 at t = %3 h (%4 nodes missing)"},
    {C::WindGridUneven, "wind-grid.uneven", "%1: the %2 coordinates are not evenly spaced (%3 where %4 was expected): a regular grid is needed"},
    {C::WindGridTooFewNodes, "wind-grid.too-few-nodes", "%1: the wind grid has %3 × %4 nodes; a cubic spline needs at least %2 along x and along y"},
    {C::WindGridNoLayer, "wind-grid.no-layer", "%1: the wind grid has no time layer"},
    {C::WindGridTooLarge, "wind-grid.too-large", "%1: the wind grid has more than %2 nodes (x · y · t), the memory limit"},
    {C::WindGridSizes, "wind-grid.sizes", "%1: the wind grid's values do not match its size"},
    {C::WindGridSpacing, "wind-grid.spacing", "%1: the wind grid's origin and spacing must be finite, the spacing positive"},
    {C::WindGridTimes, "wind-grid.times", "%1: the wind grid's times must be finite and increasing"},
    {C::WindGridHole, "wind-grid.hole", "%1: the wind at %2, t = %3 h is missing or not finite (the grid has a hole there)"},
    {C::WindGridTooStrong, "wind-grid.too-strong", "%1: the wind at %2, t = %3 h has a component of %4 km/h, beyond the %5 km/h a wind grid may hold"},
    {C::WindNcError, "wind-netcdf.error", "%1: the NetCDF library cannot read it (%2)"},
    {C::WindNcNoWind, "wind-netcdf.no-wind", "%1 has no wind: no pair of variables with the standard names eastward_wind and northward_wind, x_wind and y_wind or the sea water velocities, nor named u and v, u10 and v10"},
    {C::WindNcShape, "wind-netcdf.shape", "%1: the wind's variables %2 and %3 do not have the same dimensions"},
    {C::WindNcDimensions, "wind-netcdf.dimensions", "%1: the variable %2 must lie on (time,) y, x; its dimension %3 is not one of them (other dimensions must have length 1)"},
    {C::WindNcNoCoordinate, "wind-netcdf.no-coordinate", "%1: the dimension %2 has no coordinate variable, so where its nodes lie is not known"},
    {C::WindNcUnknownUnits, "wind-file.unknown-units", "%1: the units '%3' of %2 are not known (known: %4)"},
    {C::WindNcHole, "wind-netcdf.hole", "%1: %2 has no value at %3, t = %4 h (a _FillValue or missing_value: the grid has a hole there)"},
    {C::WindGridMixedUnits, "wind-grid.mixed-units", "%1: one horizontal axis is in degrees and the other in km or m"},
    {C::WindGridLatitude, "wind-grid.latitude", "%1: the latitudes go beyond ±90°"},
    {C::WindGribError, "wind-grib.error", "%1: ecCodes cannot read it (%2)"},
    {C::WindGribNoWind, "wind-grib.no-wind", "%1 has no 10 m wind: no messages 10u and 10v (or u and v 10 m above ground)"},
    {C::WindGribGrid, "wind-grib.grid", "%1: the wind is on a grid of type %2; only regular latitude–longitude grids (regular_ll) are read"},
    {C::WindGribMismatch, "wind-grib.mismatch", "%1: the wind's messages do not all lie on the same grid"},
    {C::WindGribUnpaired, "wind-grib.unpaired", "%1: at %2 h there is not exactly one u and one v message"},
    {C::WindGribHole, "wind-grib.hole", "%1: %2 has no value at %3 (a missing value: the grid has a hole there)"},
    {C::WindRouteLeavesData, "wind-file.route-leaves-data",
     "the fastest route leaves the wind data at %1 (t = %2 h): the data say nothing of the wind there"},
    {C::Unexpected, "unexpected", "%1"},
};

constexpr std::size_t kCodes = static_cast<std::size_t>(C::Unexpected) + 1;
static_assert(std::size(kTable) == kCodes, "one entry per diagnostic code");

constexpr bool tableInOrder()
{
    for (std::size_t i = 0; i < std::size(kTable); ++i)
        if (static_cast<std::size_t>(kTable[i].code) != i)
            return false;
    return true;
}
static_assert(tableInOrder(), "the table lists the codes in declaration order");

const Entry& entry(DiagnosticCode code)
{
    const auto i = static_cast<std::size_t>(code);
    return i < kCodes ? kTable[i] : kTable[0];
}

std::string number(double v)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", kReadableDigits, v);
    return buf;
}

struct ArgumentWriter {
    std::string operator()(double v) const { return number(v); }
    std::string operator()(std::int64_t v) const { return std::to_string(v); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const Vec2& p) const
    {
        char buf[96];
        std::snprintf(buf, sizeof buf, "(%.*g, %.*g)", kReadableDigits, p.x(), kReadableDigits, p.y());
        return buf;
    }
};

} // namespace

Diagnostic& Diagnostic::note(Diagnostic n)
{
    notes.push_back(std::move(n));
    return *this;
}

const std::vector<DiagnosticCode>& allDiagnosticCodes()
{
    static const std::vector<DiagnosticCode> codes = [] {
        std::vector<DiagnosticCode> out;
        for (std::size_t i = 1; i < kCodes; ++i)
            out.push_back(kTable[i].code);
        return out;
    }();
    return codes;
}

const char* diagnosticId(DiagnosticCode code) { return entry(code).id; }

const char* englishFormat(DiagnosticCode code) { return entry(code).english; }

bool leadsDiagnostic(DiagnosticCode code) { return entry(code).lead; }

std::string formatArgument(const DiagnosticArg& arg) { return std::visit(ArgumentWriter{}, arg); }

std::string substituteArguments(std::string_view format, const std::vector<DiagnosticArg>& args)
{
    std::string out;
    out.reserve(format.size() + 32);
    for (std::size_t i = 0; i < format.size(); ++i) {
        const char c = format[i];
        if (c == '%' && i + 1 < format.size() && format[i + 1] >= '1' && format[i + 1] <= '9') {
            const auto n = static_cast<std::size_t>(format[i + 1] - '1');
            if (n < args.size()) {
                out += formatArgument(args[n]);
                ++i;
                continue;
            }
        }
        out += c;
    }
    return out;
}

std::string describe(const Diagnostic& d)
{
    std::string lead, text = substituteArguments(englishFormat(d.code), d.args);
    for (const Diagnostic& n : d.notes) {
        if (leadsDiagnostic(n.code))
            lead += (lead.empty() ? "" : "; ") + describe(n);
        else
            text += describe(n);
    }
    return lead.empty() ? text : lead + " (" + text + ")";
}

DiagnosticError::DiagnosticError(Diagnostic diagnostic)
    : std::invalid_argument(describe(diagnostic)), m_diagnostic(std::move(diagnostic))
{
}

DiagnosticError::DiagnosticError(Diagnostic diagnostic, const std::string& what)
    : std::invalid_argument(what), m_diagnostic(std::move(diagnostic))
{
}

} // namespace zermelo
