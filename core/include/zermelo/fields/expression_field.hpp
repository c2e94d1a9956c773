/// A user-defined wind field w = (u(x, y), v(x, y)) given by two expressions, parsed with muParser.
#pragma once

#include "zermelo/base/diagnostic.hpp"
#include "zermelo/base/types.hpp"
#include "zermelo/fields/wind_field.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace zermelo {

/// The name of a wind given by expressions (not a preset): ExpressionField::name(), the scenario
/// files' "field" and the command line's --field.
inline constexpr const char* kExpressionFieldName = "expr";

/// Why an expression (or a parameter) was refused.
struct ExpressionError {
    /// "u" or "v" for an error in that expression; "parameter" for a bad parameter name or value.
    std::string which;
    /// 0-based index of the offending character in the expression, counted in Unicode code points
    /// (equal to the byte index for ASCII text); −1 when no single character is at fault. Texts
    /// for a person count from 1 (shownPosition).
    int position = -1;
    /// The reason without the position, as data.
    Diagnostic diagnostic;
    /// describe(diagnostic), e.g. "unknown name 'foo' (the variables are x and y, …)".
    std::string message;

    ExpressionError() = default;
    ExpressionError(std::string which, int position, Diagnostic diagnostic);

    /// The position as a person counts characters: position + 1 (the first is 1), or −1.
    int shownPosition() const { return position < 0 ? -1 : position + 1; }
    /// "u, position 3: unknown name 'foo'" (counted from 1; "u: …" when position is −1).
    std::string describe() const;
};

/// The outcome of ExpressionField::create: the field, or the first error found.
class ExpressionField;
struct ExpressionFieldResult {
    std::shared_ptr<const ExpressionField> field; ///< null exactly when error is set
    std::optional<ExpressionError> error;
    explicit operator bool() const { return field != nullptr; }
};

/// The default finite-difference step (km) of the Jacobian for a view whose size is `scale` km:
/// 1e-5·max(1, |scale|) (1e-5 when scale is not finite). Central differences have truncation error
/// O(step²·|w'''|) and rounding error O(ε·|w|/step); a step near ε^{1/3} ≈ 6e-6 times the length
/// scale of the field balances the two, leaving about 10 significant digits.
double defaultJacobianStep(double scale = 1.0);

/// w = (u(x, y, t), v(x, y, t)) in km/h from two muParser expressions in x and y (km) and the
/// clock time t (h). The field is stationary() exactly when neither expression uses t.
///
/// Language: the variables x, y and t; the constants pi and e; the named parameters (constants fixed
/// at construction); numbers such as 2, 0.5, 1e-3; the operators + − * / ^ (power, right
/// associative, binding tighter than unary minus: -x^2 = −(x²)), comparisons < <= > >= == !=,
/// && ||, parentheses and the ternary c ? a : b (evaluated lazily). Functions: sin cos tan asin
/// acos atan atan2(y, x) sinh cosh tanh asinh acosh atanh exp log = ln (natural) log10 log2 sqrt
/// abs sign rint floor ceil hypot(a, b) pow(a, b) and the variadic min max sum avg. Assignment
/// (=) and several comma-separated results are refused, as is any character outside printable
/// ASCII.
///
/// The Jacobian is by central differences, J·e_c = (w(p + h·e_c) − w(p − h·e_c)) / (2h), with the
/// step h fixed at construction (see defaultJacobianStep).
///
/// Where an expression is undefined (1/x at x = 0, sqrt(−1), log(0)) the velocity is NaN or
/// infinite; scanForNonFinite finds such points in a box.
///
/// Class invariant: both expressions parsed, each yields exactly one value, every name in them is
/// x, y, t, pi, e, a parameter or a function. Immutable and thread-safe: muParser's evaluator writes to
/// its variable bindings and stack, so every thread evaluates through its own compiled copy, kept
/// in a small thread-local cache keyed by a process-unique id of the field (at most 8 fields per
/// thread; the least recently used copy is dropped first).
class ExpressionField final : public WindField {
public:
    /// Longest accepted expression, in bytes. It bounds the work of parsing (muParser's grows faster
    /// than the length: 4096 bytes of "x+x+…" took 2 s under ASan, found by tests/fuzz) and of every
    /// evaluation, and the nesting (at most 511 parentheses deep); a wind takes a few dozen.
    static constexpr std::size_t kMaxExpressionLength = 1024;
    /// Longest accepted parameter name.
    static constexpr std::size_t kMaxNameLength = 64;

    /// Validates and compiles. Never throws on any expression or parameter: a refused one comes
    /// back as the error. Parameter names must be identifiers ([A-Za-z_][A-Za-z0-9_]*) other than
    /// x, y, t, pi, e and the function names, with finite values. Throws std::invalid_argument only
    /// when jacobianStep is not finite and positive.
    static ExpressionFieldResult create(std::string_view u, std::string_view v, const ParameterMap& params = {},
                                        double jacobianStep = defaultJacobianStep());

    ~ExpressionField() override;
    ExpressionField(const ExpressionField&) = delete;
    ExpressionField& operator=(const ExpressionField&) = delete;

    /// (u, v) at p and time t; NaN components where an expression cannot be evaluated.
    Vec2 velocity(const Vec2& p, double t) const override;
    /// Central differences with jacobianStep() (see the class comment).
    Mat2 jacobian(const Vec2& p, double t) const override;
    /// The velocity, jacobian() and second differences from one nine-point stencil of step
    /// jacobianStep() (see core/src/fields/wind_curvature.cpp).
    void velocityJacobianCurvature(const Vec2& p, double t, Vec2& w, Mat2& j, WindCurvature& c) const override;
    /// Neither expression uses t.
    bool stationary() const override { return !m_usesTime; }
    std::string name() const override { return kExpressionFieldName; }
    ParameterMap parameters() const override { return m_params; }

    const std::string& uExpression() const { return m_u; }
    const std::string& vExpression() const { return m_v; }
    /// The finite-difference step h of the Jacobian (km).
    double jacobianStep() const { return m_step; }

private:
    ExpressionField(std::string u, std::string v, ParameterMap params, double step, bool usesTime);

    std::string m_u, m_v;
    ParameterMap m_params;
    double m_step;
    bool m_usesTime;
    std::uint64_t m_id; ///< process-unique, never reused: the key of the thread-local cache
};

/// Thrown by makeExpressionField; carries the structured error (its diagnostic() is error().diagnostic).
class ExpressionFieldError : public DiagnosticError {
public:
    explicit ExpressionFieldError(ExpressionError error);
    const ExpressionError& error() const { return m_error; }

private:
    ExpressionError m_error;
};

/// Factory in the style of makeField: ExpressionField::create, throwing ExpressionFieldError (an
/// std::invalid_argument whose what() is error.describe()) when an expression or a parameter is
/// refused.
WindFieldPtr makeExpressionField(std::string_view u, std::string_view v, const ParameterMap& params = {},
                                 double jacobianStep = defaultJacobianStep());

/// Samples field.velocity at clock time t on an n × n grid over box (corners included; n is clamped to [2, 2048])
/// in row order from (xMin, yMin) and returns WindNotFiniteAt (x, y) ("the wind is not finite at
/// (x, y)") for the first sample with a NaN or infinite component, or std::nullopt when all are
/// finite. For live validation: it does not prove the field finite between the samples. Throws
/// DiagnosticError (BoxInvalid) when the box is not valid().
std::optional<Diagnostic> scanForNonFinite(const WindField& field, const Box& box, int n, double t = kStationaryTime);

/// A place where a wind is not finite: a sample where a component is NaN or infinite, or a pole
/// between two neighbouring samples (found by findSingularity).
struct WindSingularity {
    int component = 0;    ///< 0 for u, 1 for v
    Vec2 point;           ///< the sample, or the pole as bisected between two samples (km)
    bool sampled = false; ///< true where a sample itself is not finite
};

/// Samples field.velocity on an n × n grid over box (as scanForNonFinite; n clamped to [2, 2048])
/// and returns the first sample with a component that is not finite or larger than 10⁶ km/h;
/// failing that, the first pole between two neighbouring samples (along x, then along y): a
/// component changes sign between them, and bisecting the sign change 60 times makes it grow past
/// ten times its larger value at the two samples (at a zero it shrinks; at a finite jump, such as
/// sign(x), it stays). A pole of odd order (1/x, tan) is caught wherever it crosses the box; an
/// even one (1/x²) only where a sample lands near enough. Throws DiagnosticError (BoxInvalid)
/// when the box is not valid().
std::optional<WindSingularity> findSingularity(const WindField& field, const Box& box, int n, double t = kStationaryTime);

/// For live validation of a custom wind over the view: findSingularity, in words that name the
/// expression: ExpressionNotFiniteAt ("u = x/0 is not finite at x = -2.5 km, y = -2.5 km"), with a
/// hint where the expression divides, takes a logarithm or a square root, for a sample that is not
/// finite, or ExpressionSingularNear for a pole between samples.
std::optional<Diagnostic> scanExpressionField(const ExpressionField& field, const Box& box, int n, double t = kStationaryTime);

} // namespace zermelo
