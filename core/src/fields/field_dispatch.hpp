// Calls into the integrators with a wind field's concrete type, so its evaluation inlines.
#pragma once

#include "zermelo/fields/time_fields.hpp"
#include "zermelo/fields/wind_field.hpp"

namespace zermelo::detail {

/// Calls fn(field) with the field as its final preset class where it is one of the presets whose
/// extremals are integrated numerically (jet, vortex, rotation, linear shear, the double gyre, the
/// drifting vortex): their evaluation then
/// inlines into the extremal equations, which take most of the time of shooting and of families.
/// Any other field (calm, uniform, expressions) goes through the virtual interface.
template <class Fn>
decltype(auto) withConcreteField(const WindField& field, Fn&& fn)
{
    if (const auto* f = dynamic_cast<const JetField*>(&field))
        return fn(*f);
    if (const auto* f = dynamic_cast<const VortexField*>(&field))
        return fn(*f);
    if (const auto* f = dynamic_cast<const RotationField*>(&field))
        return fn(*f);
    if (const auto* f = dynamic_cast<const LinearShearField*>(&field))
        return fn(*f);
    if (const auto* f = dynamic_cast<const DoubleGyreField*>(&field))
        return fn(*f);
    if (const auto* f = dynamic_cast<const MovingVortexField*>(&field))
        return fn(*f);
    return fn(field);
}

} // namespace zermelo::detail
