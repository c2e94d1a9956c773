#include "zermelo/wind_field.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace zermelo {

namespace {

void requireFinite(double value, const char* what)
{
    if (!std::isfinite(value))
        throw std::invalid_argument(std::string(what) + " must be a finite number");
}

} // namespace

UniformField::UniformField(double u0, double v0) : m_w(u0, v0)
{
    requireFinite(u0, "u0");
    requireFinite(v0, "v0");
}

ParameterMap UniformField::parameters() const { return {{"u0", m_w.x()}, {"v0", m_w.y()}}; }

LinearShearField::LinearShearField(double airspeed, double h) : m_airspeed(airspeed), m_h(h), m_rate(0.0)
{
    requireFinite(airspeed, "the airspeed V");
    requireFinite(h, "h");
    if (airspeed <= 0.0)
        throw std::invalid_argument("the airspeed V must be positive");
    if (h == 0.0)
        throw std::invalid_argument("h must not be zero (the shear u = -(V/h)·y would be infinite)");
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
        throw std::invalid_argument("r0 must be positive");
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
        throw std::invalid_argument("L must not be zero");
    m_k = kPi / L;
    m_shear = U * m_k;
}

const std::vector<FieldPreset>& fieldPresets()
{
    static const std::vector<FieldPreset> presets = {
        {"calm", "Calm", "w = 0", {}},
        {"uniform", "Uniform wind", "u = u0, v = v0",
         {{"u0", "wind towards +x (km/h)", 5.0, -1e4, 1e4, false},
          {"v0", "wind towards +y (km/h)", 0.0, -1e4, 1e4, false}}},
        {"linear-shear", "Linear shear (the paper)", "u = -(V/h)·y, v = 0",
         {{"h", "shear length: |u| = V at |y| = h (km)", 1.0, -1e4, 1e4, true}}},
        {"rotation", "Solid-body rotation", "w = ω·(-(y - cy), x - cx)",
         {{"omega", "angular velocity, counter-clockwise > 0 (1/h)", 1.0, -1e4, 1e4, false},
          {"cx", "centre x (km)", 0.0, -1e4, 1e4, false},
          {"cy", "centre y (km)", 0.0, -1e4, 1e4, false}}},
        {"vortex", "Smooth vortex", "w = k·(-(y - cy), x - cx)·exp(-r²/r0²)",
         {{"k", "strength (1/h)", 20.0, -1e4, 1e4, false},
          {"r0", "core radius (km)", 1.0, 1e-6, 1e4, false},
          {"cx", "centre x (km)", 0.5, -1e4, 1e4, false},
          {"cy", "centre y (km)", 0.5, -1e4, 1e4, false}}},
        {"jet", "Sinusoidal jet", "u = U·sin(π·y/L), v = 0",
         {{"U", "peak wind speed (km/h)", 8.0, -1e4, 1e4, false},
          {"L", "half wavelength (km)", 1.0, -1e4, 1e4, true}}},
    };
    return presets;
}

const FieldPreset* findPreset(std::string_view name)
{
    for (const auto& preset : fieldPresets())
        if (preset.name == name)
            return &preset;
    return nullptr;
}

WindFieldPtr makeField(std::string_view name, const ParameterMap& params, double airspeed)
{
    const FieldPreset* preset = findPreset(name);
    if (!preset) {
        std::ostringstream os;
        os << "unknown wind field '" << name << "' (known:";
        for (const auto& p : fieldPresets())
            os << ' ' << p.name;
        os << ')';
        throw std::invalid_argument(os.str());
    }
    for (const auto& [key, value] : params) {
        const ParameterSpec* spec = nullptr;
        for (const auto& s : preset->parameters)
            if (s.key == key)
                spec = &s;
        if (!spec) {
            std::ostringstream os;
            os << "unknown parameter '" << key << "' for field '" << name << "'";
            if (preset->parameters.empty())
                os << " (it takes none)";
            else {
                os << " (known:";
                for (const auto& s : preset->parameters)
                    os << ' ' << s.key;
                os << ')';
            }
            throw std::invalid_argument(os.str());
        }
        std::ostringstream os;
        os << "parameter '" << key << "' of field '" << name << "' ";
        if (!std::isfinite(value))
            throw std::invalid_argument(os.str() + "must be a finite number");
        if (value < spec->minValue || value > spec->maxValue) {
            os << "must lie in [" << spec->minValue << ", " << spec->maxValue << "], got " << value;
            throw std::invalid_argument(os.str());
        }
        if (spec->nonZero && value == 0.0)
            throw std::invalid_argument(os.str() + "must not be zero");
    }
    const auto get = [&](const char* key) {
        if (auto it = params.find(key); it != params.end())
            return it->second;
        for (const auto& s : preset->parameters)
            if (s.key == key)
                return s.defaultValue;
        throw std::logic_error("preset parameter without a default");
    };
    if (name == "calm")
        return std::make_shared<CalmField>();
    if (name == "uniform")
        return std::make_shared<UniformField>(get("u0"), get("v0"));
    if (name == "linear-shear")
        return std::make_shared<LinearShearField>(airspeed, get("h"));
    if (name == "rotation")
        return std::make_shared<RotationField>(get("omega"), get("cx"), get("cy"));
    if (name == "vortex")
        return std::make_shared<VortexField>(get("k"), get("r0"), get("cx"), get("cy"));
    return std::make_shared<JetField>(get("U"), get("L"));
}

Mat2 numericJacobian(const WindField& field, const Vec2& p, double step)
{
    Mat2 j;
    for (int c = 0; c < 2; ++c) {
        Vec2 d = Vec2::Zero();
        d[c] = step;
        j.col(c) = (field.velocity(p + d) - field.velocity(p - d)) / (2.0 * step);
    }
    return j;
}

} // namespace zermelo
