// The parameter set (param_set.hpp), its table (param_fields.hpp) and its defaults.
#pragma once

#include "firmware/math/scalar.hpp"
#include "firmware/params/param_fields.hpp"
#include "firmware/params/param_set.hpp"

namespace mht {

namespace param_detail {
template <class T>
constexpr Params<T> make_default_params() {
    Params<T> p{};
    for (const ParamField<T>& f : kParamFields<T>) f.ref(p) = f.default_value;
    return p;
}
}  // namespace param_detail

// The table's defaults, folded at compile time: building a Params<Q16> on the target copies
// constants and does no double arithmetic.
template <class T>
inline constexpr Params<T> kDefaultParams = param_detail::make_default_params<T>();

template <class T>
Params<T> default_params() {
    return kDefaultParams<T>;
}

// Operator commands before the operator has said anything: IDLE, the default posture, the
// paper's formation (1 m straight ahead).
template <class T>
OperatorCommands<T> default_commands(const Params<T>& p) {
    OperatorCommands<T> c;
    c.range_d = num<T>(1.0);
    c.bearing_d = zero<T>();
    c.posture = p.posture_default;
    return c;
}

}  // namespace mht
