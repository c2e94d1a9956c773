#include "zermelo/fields/expression_field.hpp"

#include <muParser.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace zermelo {

namespace {

// ---------------------------------------------------------------------------------------------
// The compiled form: two parsers bound to their own x and y. muParser's Eval() stores into the
// bound variables' stack buffer and switches its parse function on first use, so one instance
// must never be shared between threads.

struct Compiled {
    double x = 0.0;
    double y = 0.0;
    double t = 0.0;
    mu::Parser u;
    mu::Parser v;
};

void defineLanguage(mu::Parser& p, double* x, double* y, double* t, const ParameterMap& params)
{
    p.ClearConst(); // drops muParser's _pi and _e (its _pi is rounded to 13 digits)
    p.DefineConst("pi", std::numbers::pi);
    p.DefineConst("e", std::numbers::e);
    for (const auto& [key, value] : params)
        p.DefineConst(key, value);
    p.DefineVar("x", x);
    p.DefineVar("y", y);
    p.DefineVar("t", t);
    p.DefineFun("hypot", +[](double a, double b) { return std::hypot(a, b); });
    p.DefineFun("pow", +[](double a, double b) { return std::pow(a, b); });
    p.DefineFun("floor", +[](double a) { return std::floor(a); });
    p.DefineFun("ceil", +[](double a) { return std::ceil(a); });
}

/// Throws mu::Parser::exception_type (or std::bad_alloc).
std::unique_ptr<Compiled> compile(const std::string& u, const std::string& v, const ParameterMap& params)
{
    auto c = std::make_unique<Compiled>();
    defineLanguage(c->u, &c->x, &c->y, &c->t, params);
    defineLanguage(c->v, &c->x, &c->y, &c->t, params);
    c->u.SetExpr(u);
    c->v.SetExpr(v);
    // muParser builds the bytecode lazily, on the first Eval().
    c->u.Eval();
    c->v.Eval();
    return c;
}

const std::set<std::string, std::less<>>& functionNames()
{
    static const std::set<std::string, std::less<>> names = [] {
        std::set<std::string, std::less<>> s;
        double dummy = 0.0;
        mu::Parser p;
        defineLanguage(p, &dummy, &dummy, &dummy, {});
        for (const auto& f : p.GetFunDef())
            s.insert(f.first);
        return s;
    }();
    return names;
}

// ---------------------------------------------------------------------------------------------
// The per-thread cache: most recently used first, keyed by the field's id (never reused, so an
// entry of a destroyed field can only be evicted, never mistaken for a new field).

struct CacheEntry {
    std::uint64_t id;
    std::unique_ptr<Compiled> compiled;
};

constexpr std::size_t kCacheSize = 8;
thread_local std::vector<CacheEntry> t_cache;

Compiled* cached(std::uint64_t id)
{
    auto& cache = t_cache;
    if (!cache.empty() && cache.front().id == id)
        return cache.front().compiled.get();
    for (auto it = cache.begin(); it != cache.end(); ++it)
        if (it->id == id) {
            std::rotate(cache.begin(), it, it + 1);
            return cache.front().compiled.get();
        }
    return nullptr;
}

Compiled* remember(std::uint64_t id, std::unique_ptr<Compiled> compiled)
{
    auto& cache = t_cache;
    if (cache.size() >= kCacheSize)
        cache.pop_back();
    cache.insert(cache.begin(), CacheEntry{id, std::move(compiled)});
    return cache.front().compiled.get();
}

std::atomic<std::uint64_t> g_nextId{1};

// ---------------------------------------------------------------------------------------------
// Validation before muParser sees the text: it gives clearer messages and positions than
// muParser's own, and keeps to a small, well-tested subset of its input (printable ASCII, no
// strings, no assignment, one result).

bool isIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

bool isIdentifier(std::string_view s)
{
    if (s.empty() || !isIdentStart(s.front()))
        return false;
    return std::all_of(s.begin(), s.end(), isIdentChar);
}

std::string quoted(std::string_view name)
{
    std::string s(1, '\'');
    s.append(name);
    s.push_back('\'');
    return s;
}

using C = DiagnosticCode;

/// The note on the known names, for hints: "x, y, pi, e and the parameters k, r0".
Diagnostic knownNames(const ParameterMap& params)
{
    if (params.empty())
        return Diagnostic(C::KnownNames);
    if (params.size() == 1)
        return Diagnostic(C::KnownNamesOneParameter, {params.begin()->first});
    std::string list;
    for (const auto& kv : params) {
        if (!list.empty())
            list += ", ";
        list += kv.first;
    }
    return Diagnostic(C::KnownNamesParameters, {list});
}

/// Length in bytes of the UTF-8 sequence starting with lead byte c, 0 when c cannot start one.
int utf8Length(unsigned char c)
{
    if (c >= 0xC2 && c <= 0xDF)
        return 2;
    if (c >= 0xE0 && c <= 0xEF)
        return 3;
    if (c >= 0xF0 && c <= 0xF4)
        return 4;
    return 0;
}

std::optional<ExpressionError> checkCharacters(const std::string& which, std::string_view text)
{
    static constexpr std::string_view kPunctuation = "+-*/^(),.?:<>=!&|_ \t\r\n";
    int codePoint = 0;
    for (std::size_t i = 0; i < text.size(); ++codePoint) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x80) {
            if (!std::isalnum(c) && kPunctuation.find(static_cast<char>(c)) == std::string_view::npos) {
                if (std::isprint(c))
                    return ExpressionError{which, codePoint,
                                           Diagnostic(C::ExpressionUnexpectedCharacter, {std::string(1, static_cast<char>(c))})};
                return ExpressionError{which, codePoint, Diagnostic(C::ExpressionControlCharacter, {std::int64_t{c}})};
            }
            ++i;
            continue;
        }
        const int len = utf8Length(c);
        bool valid = len > 0 && i + static_cast<std::size_t>(len) <= text.size();
        for (int k = 1; valid && k < len; ++k)
            valid = (static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]) & 0xC0) == 0x80;
        if (!valid)
            return ExpressionError{which, codePoint, Diagnostic(C::ExpressionInvalidUtf8)};
        return ExpressionError{which, codePoint,
                               Diagnostic(C::ExpressionNonAscii, {std::string(text.substr(i, static_cast<std::size_t>(len)))})};
    }
    return std::nullopt;
}

/// Parentheses, assignment and top-level commas. The text is ASCII here.
std::optional<ExpressionError> checkStructure(const std::string& which, std::string_view text)
{
    std::vector<int> open;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        const int pos = static_cast<int>(i);
        if (c == '(') {
            open.push_back(pos);
        } else if (c == ')') {
            if (open.empty())
                return ExpressionError{which, pos, Diagnostic(C::ExpressionUnmatchedClose)};
            open.pop_back();
        } else if (c == ',' && open.empty()) {
            return ExpressionError{which, pos, Diagnostic(C::ExpressionTopLevelComma)};
        } else if (c == '=') {
            const char prev = i > 0 ? text[i - 1] : '\0';
            const char next = i + 1 < text.size() ? text[i + 1] : '\0';
            if (next != '=' && prev != '=' && prev != '<' && prev != '>' && prev != '!')
                return ExpressionError{which, pos, Diagnostic(C::ExpressionAssignment)};
        }
    }
    if (!open.empty())
        return ExpressionError{which, open.back(), Diagnostic(C::ExpressionUnclosed)};
    return std::nullopt;
}

/// Every identifier that is neither x, y, pi, e, a parameter nor a function. Identifiers glued to a
/// preceding digit or '.' belong to a number ("2e5") or are muParser's to report ("2x").
std::optional<ExpressionError> checkNames(const std::string& which, std::string_view text, const ParameterMap& params)
{
    std::vector<std::string> unknown;
    int firstPos = -1;
    bool firstIsCall = false;
    for (std::size_t i = 0; i < text.size();) {
        if (!isIdentStart(text[i]) || (i > 0 && (isIdentChar(text[i - 1]) || text[i - 1] == '.'))) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < text.size() && isIdentChar(text[j]))
            ++j;
        const std::string_view name = text.substr(i, j - i);
        const bool known = name == "x" || name == "y" || name == "t" || name == "pi" || name == "e" || params.contains(name)
                        || functionNames().contains(name);
        if (!known && std::find(unknown.begin(), unknown.end(), name) == unknown.end()) {
            if (unknown.empty()) {
                firstPos = static_cast<int>(i);
                std::size_t k = j;
                while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k])))
                    ++k;
                firstIsCall = k < text.size() && text[k] == '(';
            }
            unknown.emplace_back(name);
        }
        i = j;
    }
    if (unknown.empty())
        return std::nullopt;
    Diagnostic d;
    if (unknown.size() == 1) {
        d = Diagnostic(firstIsCall ? C::ExpressionUnknownFunction : C::ExpressionUnknownName, {unknown.front()});
    } else {
        std::string names;
        for (std::size_t k = 0; k < unknown.size() && k < 10; ++k)
            names += (k ? ", " : "") + quoted(unknown[k]);
        if (unknown.size() > 10)
            names += ", …";
        d = Diagnostic(C::ExpressionUnknownNames, {names});
    }
    d.note(knownNames(params));
    return ExpressionError{which, firstPos, std::move(d)};
}

/// muParser's message without its "at position N" suffix, starting in lower case.
Diagnostic cleanMessage(const mu::Parser::exception_type& e)
{
    std::string m = e.GetMsg();
    for (const char* suffix : {" found at position ", " at expression position ", " at position "}) {
        const std::size_t at = m.rfind(suffix);
        if (at != std::string::npos) {
            const std::size_t rest = at + std::strlen(suffix);
            const bool digits = rest < m.size()
                             && std::all_of(m.begin() + static_cast<std::ptrdiff_t>(rest), m.end(),
                                            [](char c) { return std::isdigit(static_cast<unsigned char>(c)) || c == '.'; });
            if (digits) {
                m.erase(at);
                break;
            }
        }
    }
    while (!m.empty() && (m.back() == '.' || m.back() == ' '))
        m.pop_back();
    if (!m.empty())
        m.front() = static_cast<char>(std::tolower(static_cast<unsigned char>(m.front())));
    const std::string& token = e.GetToken();
    if (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN && functionNames().contains(token))
        return Diagnostic(C::ExpressionNeedsParentheses, {token});
    return m.empty() ? Diagnostic(C::ExpressionCannotParse) : Diagnostic(C::ExpressionSyntax, {m});
}

std::optional<ExpressionError> checkExpression(const std::string& which, std::string_view text, const ParameterMap& params)
{
    if (text.size() > ExpressionField::kMaxExpressionLength)
        return ExpressionError{which, static_cast<int>(ExpressionField::kMaxExpressionLength),
                               Diagnostic(C::ExpressionTooLong,
                                          {static_cast<std::int64_t>(ExpressionField::kMaxExpressionLength)})};
    if (std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }))
        return ExpressionError{which, -1, Diagnostic(C::ExpressionEmpty)};
    if (auto e = checkCharacters(which, text))
        return e;
    if (auto e = checkStructure(which, text))
        return e;
    return checkNames(which, text, params);
}

std::optional<ExpressionError> checkParameters(const ParameterMap& params)
{
    for (const auto& [key, value] : params) {
        Diagnostic why;
        if (key.size() > ExpressionField::kMaxNameLength)
            why = Diagnostic(C::ExpressionParameterTooLong,
                             {key, static_cast<std::int64_t>(ExpressionField::kMaxNameLength)});
        else if (!isIdentifier(key))
            why = Diagnostic(C::ExpressionParameterNotName, {key});
        else if (key == "x" || key == "y" || key == "t")
            why = Diagnostic(C::ExpressionParameterVariable, {key});
        else if (key == "pi" || key == "e")
            why = Diagnostic(C::ExpressionParameterConstant, {key});
        else if (functionNames().contains(key))
            why = Diagnostic(C::ExpressionParameterFunction, {key});
        else if (!std::isfinite(value))
            why = Diagnostic(C::ExpressionParameterNotFinite, {key});
        if (why)
            return ExpressionError{"parameter", -1, std::move(why)};
    }
    return std::nullopt;
}

} // namespace

ExpressionError::ExpressionError(std::string w, int p, Diagnostic d)
    : which(std::move(w)), position(p), diagnostic(std::move(d)), message(zermelo::describe(diagnostic))
{
}

std::string ExpressionError::describe() const
{
    std::string s = which;
    if (position >= 0)
        s += ", position " + std::to_string(shownPosition());
    return s + ": " + message;
}

double defaultJacobianStep(double scale)
{
    if (!std::isfinite(scale))
        return 1e-5;
    return 1e-5 * std::max(1.0, std::abs(scale));
}

ExpressionField::ExpressionField(std::string u, std::string v, ParameterMap params, double step, bool usesTime)
    : m_u(std::move(u)), m_v(std::move(v)), m_params(std::move(params)), m_step(step), m_usesTime(usesTime),
      m_id(g_nextId.fetch_add(1, std::memory_order_relaxed))
{
}

ExpressionField::~ExpressionField() = default;

ExpressionFieldResult ExpressionField::create(std::string_view u, std::string_view v, const ParameterMap& params,
                                              double jacobianStep)
{
    if (!std::isfinite(jacobianStep) || jacobianStep <= 0.0)
        throw DiagnosticError(Diagnostic(C::JacobianStepInvalid));
    ExpressionFieldResult result;
    try {
        if ((result.error = checkParameters(params)))
            return result;
        if ((result.error = checkExpression("u", u, params)))
            return result;
        if ((result.error = checkExpression("v", v, params)))
            return result;
        // u and v are compiled one by one so that an error names the right expression.
        auto compiled = std::make_unique<Compiled>();
        std::string uText(u), vText(v);
        bool usesTime = false;
        for (auto [which, text, parser] : {std::tuple{"u", &uText, &compiled->u}, std::tuple{"v", &vText, &compiled->v}}) {
            try {
                defineLanguage(*parser, &compiled->x, &compiled->y, &compiled->t, params);
                parser->SetExpr(*text);
                parser->Eval(); // muParser builds the bytecode lazily, on the first Eval()
                if (parser->GetNumResults() != 1) {
                    result.error = ExpressionError{which, -1, Diagnostic(C::ExpressionOneValue)};
                    return result;
                }
                // GetUsedVar() parses on its own and leaves the parser to compile again: the
                // second Eval() does that here, not in the first velocity().
                usesTime = usesTime || parser->GetUsedVar().contains("t");
                parser->Eval();
            } catch (const mu::Parser::exception_type& e) {
                int pos = e.GetPos();
                if (pos < 0 && e.GetCode() == mu::ecMISSING_ELSE_CLAUSE)
                    pos = static_cast<int>(text->find('?'));
                result.error = ExpressionError{which, pos < 0 ? -1 : std::min(pos, static_cast<int>(text->size())),
                                               cleanMessage(e)};
                return result;
            }
        }
        std::shared_ptr<ExpressionField> field(new ExpressionField(std::move(uText), std::move(vText), params, jacobianStep, usesTime));
        // The creating thread keeps the copy compiled for the check.
        remember(field->m_id, std::move(compiled));
        result.field = std::move(field);
    } catch (const mu::Parser::exception_type& e) {
        result.error = ExpressionError{"u", -1, cleanMessage(e)};
    } catch (const std::bad_alloc&) {
        result.error = ExpressionError{"u", -1, Diagnostic(C::ExpressionOutOfMemory)};
    }
    return result;
}

Vec2 ExpressionField::velocity(const Vec2& p, double t) const
{
    try {
        Compiled* c = cached(m_id);
        if (!c)
            c = remember(m_id, compile(m_u, m_v, m_params));
        c->x = p.x();
        c->y = p.y();
        c->t = t;
        const double u = c->u.Eval();
        const double v = c->v.Eval();
        return {u, v};
    } catch (...) {
        // Validated at construction, so only a failed allocation can land here.
        return {kNaN, kNaN};
    }
}

Mat2 ExpressionField::jacobian(const Vec2& p, double t) const { return numericJacobian(*this, p, t, m_step); }

ExpressionFieldError::ExpressionFieldError(ExpressionError error)
    : DiagnosticError(error.diagnostic, error.describe()), m_error(std::move(error))
{
}

WindFieldPtr makeExpressionField(std::string_view u, std::string_view v, const ParameterMap& params, double jacobianStep)
{
    ExpressionFieldResult r = ExpressionField::create(u, v, params, jacobianStep);
    if (!r)
        throw ExpressionFieldError(std::move(*r.error));
    return r.field;
}

std::optional<Diagnostic> scanForNonFinite(const WindField& field, const Box& box, int n, double t)
{
    if (!box.valid())
        throw DiagnosticError(Diagnostic(C::BoxInvalid));
    n = std::clamp(n, 2, 2048);
    for (int j = 0; j < n; ++j) {
        const double y = j + 1 == n ? box.yMax : box.yMin + box.height() * j / (n - 1);
        for (int i = 0; i < n; ++i) {
            const double x = i + 1 == n ? box.xMax : box.xMin + box.width() * i / (n - 1);
            if (!isFinite(field.velocity({x, y}, t)))
                return Diagnostic(C::WindNotFiniteAt, {Vec2(x, y)});
        }
    }
    return std::nullopt;
}

namespace {

/// Samples of an n × n grid over a box, in row order from (xMin, yMin), corners exact.
struct SampleGrid {
    const Box& box;
    int n;
    double x(int i) const { return i + 1 == n ? box.xMax : box.xMin + box.width() * i / (n - 1); }
    double y(int j) const { return j + 1 == n ? box.yMax : box.yMin + box.height() * j / (n - 1); }
};

constexpr double kHugeWind = 1e6; // km/h: no wind of this planet; near a pole of the expression

/// Bisects the sign change of component c between p and q (c(p)·c(q) < 0): a pole where the
/// value at the end grows past ten times the larger of |c(p)|, |c(q)| or turns not finite.
std::optional<Vec2> poleBetween(const WindField& field, double t, int c, Vec2 p, Vec2 q, double fp, double fq)
{
    const double scale = std::max(std::abs(fp), std::abs(fq));
    for (int k = 0; k < 60; ++k) {
        const Vec2 m = 0.5 * (p + q);
        const double fm = field.velocity(m, t)[c];
        if (!std::isfinite(fm))
            return m;
        if ((fm < 0.0) == (fp < 0.0)) {
            p = m;
            fp = fm;
        } else {
            q = m;
            fq = fm;
        }
        if (fm == 0.0)
            return std::nullopt; // a zero, not a pole
    }
    if (std::min(std::abs(fp), std::abs(fq)) > 10.0 * scale)
        return 0.5 * (p + q);
    return std::nullopt;
}

} // namespace

std::optional<WindSingularity> findSingularity(const WindField& field, const Box& box, int n, double t)
{
    if (!box.valid())
        throw DiagnosticError(Diagnostic(C::BoxInvalid));
    n = std::clamp(n, 2, 2048);
    const SampleGrid grid{box, n};
    std::vector<Vec2> w(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
    const auto at = [n](int i, int j) { return static_cast<std::size_t>(j) * static_cast<std::size_t>(n) + static_cast<std::size_t>(i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const Vec2 p(grid.x(i), grid.y(j));
            const Vec2 v = field.velocity(p, t);
            for (int c = 0; c < 2; ++c)
                if (!std::isfinite(v[c]) || std::abs(v[c]) > kHugeWind)
                    return WindSingularity{c, p, !std::isfinite(v[c])};
            w[at(i, j)] = v;
        }
    for (const bool alongX : {true, false})
        for (int j = 0; j < n; ++j)
            for (int i = 0; i + 1 < n; ++i) {
                const int i0 = alongX ? i : j, j0 = alongX ? j : i, i1 = alongX ? i + 1 : j, j1 = alongX ? j : i + 1;
                const Vec2 &a = w[at(i0, j0)], &b = w[at(i1, j1)];
                for (int c = 0; c < 2; ++c)
                    if (a[c] * b[c] < 0.0)
                        if (auto pole = poleBetween(field, t, c, Vec2(grid.x(i0), grid.y(j0)), Vec2(grid.x(i1), grid.y(j1)), a[c], b[c]))
                            return WindSingularity{c, *pole, false};
            }
    return std::nullopt;
}

std::optional<Diagnostic> scanExpressionField(const ExpressionField& field, const Box& box, int n, double t)
{
    const std::optional<WindSingularity> s = findSingularity(field, box, n, t);
    if (!s)
        return std::nullopt;
    const std::string which = s->component == 0 ? "u" : "v";
    const std::string& text = s->component == 0 ? field.uExpression() : field.vExpression();
    Diagnostic d(s->sampled ? C::ExpressionNotFiniteAt : C::ExpressionSingularNear, {which, text, s->point.x(), s->point.y()});
    if (s->sampled) {
        if (text.find('/') != std::string::npos)
            d.note(Diagnostic(C::HintDivision));
        else if (text.find("log") != std::string::npos)
            d.note(Diagnostic(C::HintLogarithm));
        else if (text.find("sqrt") != std::string::npos)
            d.note(Diagnostic(C::HintSquareRoot));
    }
    return d;
}

} // namespace zermelo
