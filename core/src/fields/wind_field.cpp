#include "zermelo/fields/wind_field.hpp"

#include "zermelo/fields/time_fields.hpp"

#include <cmath>
#include <stdexcept>

namespace zermelo {

namespace {

using C = DiagnosticCode;

void requireFinite(double value, const char* what)
{
    if (!std::isfinite(value))
        throw DiagnosticError(Diagnostic(C::FieldArgumentNotFinite, {std::string(what)}));
}

// The presets' names, each written once: the registry below and the classes' name() use them.
constexpr const char* kCalm = "calm";
constexpr const char* kUniform = "uniform";
constexpr const char* kLinearShear = "linear-shear";
constexpr const char* kRotation = "rotation";
constexpr const char* kVortex = "vortex";
constexpr const char* kJet = "jet";
constexpr const char* kTidal = "tidal";
constexpr const char* kMovingVortex = "moving-vortex";
constexpr const char* kDoubleGyre = "double-gyre";

/// The value of every parameter of one preset: the given one, else its default.
class Values {
public:
    Values(const FieldPreset& preset, const ParameterMap& given) : m_preset(preset), m_given(given) {}
    double operator()(const char* key) const
    {
        if (auto it = m_given.find(key); it != m_given.end())
            return it->second;
        for (const auto& s : m_preset.parameters)
            if (s.key == key)
                return s.defaultValue;
        throw std::logic_error("preset parameter without a default");
    }

private:
    const FieldPreset& m_preset;
    const ParameterMap& m_given;
};

/// One preset: its description and how it is built from its (checked) parameters and V.
struct Registered {
    FieldPreset preset;
    WindFieldPtr (*build)(const Values& get, double airspeed);
};

/// The registry of the presets, in menu order: the one place that knows them.
const std::vector<Registered>& registry()
{
    static const std::vector<Registered> presets = {
        {{kCalm, "Calm", "w = 0", {}}, [](const Values&, double) -> WindFieldPtr { return std::make_shared<CalmField>(); }},
        {{kUniform, "Uniform wind", "u = u0, v = v0",
          {{"u0", "wind towards +x (km/h)", 5.0, -1e4, 1e4, false},
           {"v0", "wind towards +y (km/h)", 0.0, -1e4, 1e4, false}}},
         [](const Values& get, double) -> WindFieldPtr { return std::make_shared<UniformField>(get("u0"), get("v0")); }},
        {{kLinearShear, "Linear shear (the paper)", "u = -(V/h)·y, v = 0",
          {{"h", "shear length: |u| = V at |y| = h (km)", 1.0, -1e4, 1e4, true}}},
         [](const Values& get, double airspeed) -> WindFieldPtr {
             return std::make_shared<LinearShearField>(airspeed, get("h"));
         }},
        {{kRotation, "Solid-body rotation", "w = ω·(-(y - cy), x - cx)",
          {{"omega", "angular velocity, counter-clockwise > 0 (1/h)", 1.0, -1e4, 1e4, false},
           {"cx", "centre x (km)", 0.0, -1e4, 1e4, false},
           {"cy", "centre y (km)", 0.0, -1e4, 1e4, false}}},
         [](const Values& get, double) -> WindFieldPtr {
             return std::make_shared<RotationField>(get("omega"), get("cx"), get("cy"));
         }},
        {{kVortex, "Smooth vortex", "w = k·(-(y - cy), x - cx)·exp(-r²/r0²)",
          {{"k", "strength (1/h)", 20.0, -1e4, 1e4, false},
           {"r0", "core radius (km)", 1.0, 1e-6, 1e4, false},
           {"cx", "centre x (km)", 0.5, -1e4, 1e4, false},
           {"cy", "centre y (km)", 0.5, -1e4, 1e4, false}}},
         [](const Values& get, double) -> WindFieldPtr {
             return std::make_shared<VortexField>(get("k"), get("r0"), get("cx"), get("cy"));
         }},
        {{kJet, "Sinusoidal jet", "u = U·sin(π·y/L), v = 0",
          {{"U", "peak wind speed (km/h)", 8.0, -1e4, 1e4, false},
           {"L", "half wavelength (km)", 1.0, -1e4, 1e4, true}}},
         [](const Values& get, double) -> WindFieldPtr { return std::make_shared<JetField>(get("U"), get("L")); }},
        // The winds that change with time (core/MATH.md § Winds that change with time).
        {{kTidal, "Tidal stream (changes with time)", "u = u0 + au·sin(2πt/P + φ), v = v0 + av·sin(2πt/P + φ)",
          {{"u0", "mean wind towards +x (km/h)", 0.0, -1e4, 1e4, false},
           {"v0", "mean wind towards +y (km/h)", 0.0, -1e4, 1e4, false},
           {"au", "amplitude towards +x (km/h)", 4.0, -1e4, 1e4, false},
           {"av", "amplitude towards +y (km/h)", 0.0, -1e4, 1e4, false},
           {"period", "period P (h)", 12.42, 1e-3, 1e6, false},
           {"phase", "phase φ at t = 0 (rad)", 0.0, -1e4, 1e4, false}}},
         [](const Values& get, double) -> WindFieldPtr {
             return std::make_shared<TidalField>(get("u0"), get("v0"), get("au"), get("av"), get("period"), get("phase"));
         }},
        {{kMovingVortex, "Drifting vortex (changes with time)",
          "w = k·(-(y - cy(t)), x - cx(t))·exp(-r²/r0²), centre (cx + vx·t, cy + vy·t)",
          {{"k", "strength (1/h)", 20.0, -1e4, 1e4, false},
           {"r0", "core radius (km)", 1.0, 1e-6, 1e4, false},
           {"cx", "centre x at t = 0 (km)", 0.5, -1e4, 1e4, false},
           {"cy", "centre y at t = 0 (km)", 0.5, -1e4, 1e4, false},
           {"vx", "drift of the centre towards +x (km/h)", -2.0, -1e4, 1e4, false},
           {"vy", "drift of the centre towards +y (km/h)", 0.0, -1e4, 1e4, false}}},
         [](const Values& get, double) -> WindFieldPtr {
             return std::make_shared<MovingVortexField>(get("k"), get("r0"), get("cx"), get("cy"), get("vx"), get("vy"));
         }},
        {{kDoubleGyre, "Double gyre (changes with time)",
          "u = -πA·sin(πf)·cos(πy/L), v = πA·cos(πf)·sin(πy/L)·∂f/∂ξ, f = ε·sin(ωt)·ξ² + (1 - 2ε·sin(ωt))·ξ, ξ = x/L",
          {{"A", "speed scale: |w| up to about πA (km/h)", 1.0, -1e4, 1e4, false},
           {"eps", "swing ε of the gyres' dividing line (fraction of L)", 0.25, -1e4, 1e4, false},
           {"omega", "angular frequency ω of the swing (1/h)", 0.2 * kPi, -1e4, 1e4, false},
           {"L", "length scale: the gyres fill [0, 2L] × [0, L] (km)", 1.0, 1e-6, 1e4, false}}},
         [](const Values& get, double) -> WindFieldPtr {
             return std::make_shared<DoubleGyreField>(get("A"), get("eps"), get("omega"), get("L"));
         }},
    };
    return presets;
}

const Registered* findRegistered(std::string_view name)
{
    for (const auto& r : registry())
        if (r.preset.name == name)
            return &r;
    return nullptr;
}

/// "a b c": the names for a message.
template <class Range, class Name>
std::string spaced(const Range& items, Name name)
{
    std::string out;
    for (const auto& item : items) {
        if (!out.empty())
            out += ' ';
        out += name(item);
    }
    return out;
}

} // namespace

std::string CalmField::name() const { return kCalm; }
std::string UniformField::name() const { return kUniform; }
std::string LinearShearField::name() const { return kLinearShear; }
std::string RotationField::name() const { return kRotation; }
std::string VortexField::name() const { return kVortex; }
std::string JetField::name() const { return kJet; }
std::string TidalField::name() const { return kTidal; }
std::string MovingVortexField::name() const { return kMovingVortex; }
std::string DoubleGyreField::name() const { return kDoubleGyre; }

Vec2 WindField::timeDerivative(const Vec2& p, double t) const
{
    if (stationary())
        return Vec2::Zero();
    // Central difference in t: truncation O(h²·|∂³w/∂t³|), rounding O(ε·|w|/h).
    const double h = 1e-4 * std::max(1.0, std::abs(t));
    return (velocity(p, t + h) - velocity(p, t - h)) / (2.0 * h);
}

std::optional<Diagnostic> requireStationary(const WindField& field)
{
    if (field.stationary())
        return std::nullopt;
    return Diagnostic(C::WindNotStationary, {field.name()});
}

UniformField::UniformField(double u0, double v0) : m_w(u0, v0)
{
    requireFinite(u0, "u0");
    requireFinite(v0, "v0");
}

ParameterMap UniformField::parameters() const { return {{"u0", m_w.x()}, {"v0", m_w.y()}}; }

LinearShearField::LinearShearField(double airspeed, double h) : m_airspeed(airspeed), m_h(h), m_rate(0.0)
{
    if (!std::isfinite(airspeed))
        throw DiagnosticError(Diagnostic(C::AirspeedNotFinite));
    requireFinite(h, "h");
    if (airspeed <= 0.0)
        throw DiagnosticError(Diagnostic(C::AirspeedNotPositive));
    if (h == 0.0)
        throw DiagnosticError(Diagnostic(C::ShearLengthZero));
    m_rate = airspeed / h;
}

RotationField::RotationField(double omega, double cx, double cy) : m_omega(omega), m_c(cx, cy)
{
    requireFinite(omega, "omega");
    requireFinite(cx, "cx");
    requireFinite(cy, "cy");
}

ParameterMap RotationField::parameters() const { return {{"omega", m_omega}, {"cx", m_c.x()}, {"cy", m_c.y()}}; }

VortexField::VortexField(double k, double r0, double cx, double cy) : m_k(k), m_r0(r0), m_c(cx, cy)
{
    requireFinite(k, "k");
    requireFinite(r0, "r0");
    requireFinite(cx, "cx");
    requireFinite(cy, "cy");
    if (r0 <= 0.0)
        throw DiagnosticError(Diagnostic(C::VortexRadiusNotPositive));
}

ParameterMap VortexField::parameters() const
{
    return {{"k", m_k}, {"r0", m_r0}, {"cx", m_c.x()}, {"cy", m_c.y()}};
}

JetField::JetField(double U, double L) : m_U(U), m_L(L), m_k(0.0), m_shear(0.0)
{
    requireFinite(U, "U");
    requireFinite(L, "L");
    if (L == 0.0)
        throw DiagnosticError(Diagnostic(C::JetLengthZero));
    m_k = kPi / L;
    m_shear = U * m_k;
}

const std::vector<FieldPreset>& fieldPresets()
{
    static const std::vector<FieldPreset> presets = [] {
        std::vector<FieldPreset> out;
        for (const auto& r : registry())
            out.push_back(r.preset);
        return out;
    }();
    return presets;
}

const FieldPreset* findPreset(std::string_view name)
{
    for (const auto& preset : fieldPresets())
        if (preset.name == name)
            return &preset;
    return nullptr;
}

std::optional<Diagnostic> checkParameter(std::string_view field, std::string_view key, double value)
{
    const FieldPreset* preset = findPreset(field);
    if (!preset)
        return Diagnostic(C::UnknownField,
                          {std::string(field), spaced(fieldPresets(), [](const FieldPreset& p) { return p.name; })});
    const ParameterSpec* spec = nullptr;
    for (const auto& s : preset->parameters)
        if (s.key == key)
            spec = &s;
    const std::string k(key), f(field);
    if (!spec && preset->parameters.empty())
        return Diagnostic(C::UnknownParameterNone, {k, f});
    if (!spec)
        return Diagnostic(C::UnknownParameter,
                          {k, f, spaced(preset->parameters, [](const ParameterSpec& s) { return s.key; })});
    if (!std::isfinite(value))
        return Diagnostic(C::ParameterNotFinite, {k, f});
    if (value < spec->minValue || value > spec->maxValue)
        return Diagnostic(C::ParameterOutOfRange, {k, f, spec->minValue, spec->maxValue, value});
    if (spec->nonZero && value == 0.0)
        return Diagnostic(C::ParameterZero, {k, f});
    return std::nullopt;
}

std::optional<Diagnostic> checkParameters(std::string_view field, const ParameterMap& params)
{
    if (!findPreset(field))
        return checkParameter(field, "", 0.0); // names the unknown field
    for (const auto& [key, value] : params)
        if (auto refused = checkParameter(field, key, value))
            return refused;
    return std::nullopt;
}

WindFieldPtr makeField(std::string_view name, const ParameterMap& params, double airspeed)
{
    if (auto refused = checkParameters(name, params))
        throw DiagnosticError(std::move(*refused));
    const Registered& r = *findRegistered(name);
    return r.build(Values(r.preset, params), airspeed);
}

Mat2 numericJacobian(const WindField& field, const Vec2& p, double t, double step)
{
    Mat2 j;
    for (int c = 0; c < 2; ++c) {
        Vec2 d = Vec2::Zero();
        d[c] = step;
        j.col(c) = (field.velocity(p + d, t) - field.velocity(p - d, t)) / (2.0 * step);
    }
    return j;
}

} // namespace zermelo
