// One row of the parameter table (param_table.hpp, generated): a field of Params<T> with its
// stable id, name, default, range and unit.
#pragma once

#include <cstdint>

namespace mht {

template <class T>
struct Params;

template <class T>
struct ParamField {
    int16_t id;        // the ParamWrite / ParamRead address and the flash record key; never reused
    const char* name;  // "lf.kp_x"
    T& (*ref)(Params<T>&);
    T default_value;
    T min;
    T max;
    const char* unit;

    constexpr T get(const Params<T>& p) const { return ref(const_cast<Params<T>&>(p)); }
};

}  // namespace mht
