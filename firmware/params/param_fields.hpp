// Parameters by id and by name, over the generated table (param_table.hpp): what the CAN
// parameter protocol, the flash record and the CLI address fields with.
#pragma once

#include "firmware/params/param_field.hpp"
#include "firmware/params/param_table.hpp"

namespace mht {

// NOLINTBEGIN(bugprone-sizeof-expression): clang-tidy 14 sees the variable template as
// sizeof(T)/sizeof(T); it is an array's size over its element's.
template <class T>
inline constexpr int kParamFieldCount =
    static_cast<int>(sizeof(kParamFields<T>) / sizeof(kParamFields<T>[0]));
// NOLINTEND(bugprone-sizeof-expression)

namespace param_detail {
constexpr bool same_name(const char* a, const char* b) {
    while (*a != '\0' && *a == *b) {
        ++a;
        ++b;
    }
    return *a == *b;
}
}  // namespace param_detail

// The row of parameter `id`, or nullptr for an id no parameter has (out of range or retired).
// A search, not an index, so retired ids may leave gaps (~100 rows: about a microsecond).
template <class T>
constexpr const ParamField<T>* param_by_id(int id) {
    for (const ParamField<T>& f : kParamFields<T>) {
        if (f.id == id) return &f;
    }
    return nullptr;
}

// Id of the parameter called name, or -1.
template <class T>
constexpr int find_param_field(const char* name) {
    if (name == nullptr) return -1;
    for (const ParamField<T>& f : kParamFields<T>) {
        if (param_detail::same_name(f.name, name)) return f.id;
    }
    return -1;
}

// nullptr for an id no parameter has.
template <class T>
constexpr const char* param_field_name(int id) {
    const ParamField<T>* f = param_by_id<T>(id);
    return f != nullptr ? f->name : nullptr;
}

}  // namespace mht
