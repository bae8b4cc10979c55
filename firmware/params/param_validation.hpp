// Validation of a whole parameter set, and changes that keep the old set when they fail.
//
// A set is valid when every field of the table (param_table.hpp, generated from
// tools/params/params.py) lies in its [min, max] and
// the fields agree with each other:
//   limits.hip_min < limits.hip_max, limits.knee_min < limits.knee_max,
//   setpoint.height_min < setpoint.height_max, setpoint.separation_min <= separation_max,
//   the default setpoint inside the setpoint limits,
//   setpoint.height_max - geom.wheel_radius < geom.thigh + geom.shank (reachable), and
//   setpoint.height_min > geom.wheel_radius (the hips above the wheel centres), and
//   posture.law < 0.5 in a build without the contact posture law (posture_law_choice.hpp).
// The status names the first offending field (its id): for a pair that disagrees, the second
// field of the pair. The range rules are the table's; these cross-field rules are the only
// hand-written ones.
#pragma once

#include <cstdint>

#include "firmware/control/posture_law_choice.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/params/param_fields.hpp"
#include "firmware/params/params.hpp"

namespace mht {

enum class ParamError : uint8_t {
    Ok = 0,
    OutOfRange = 1,    // a field outside its [min, max]
    Inconsistent = 2,  // fields that disagree with each other
    UnknownName = 3,   // no field of that name
};

struct ParamStatus {
    ParamError error = ParamError::Ok;
    int16_t field = -1;  // id of the offending field (param_table.hpp), -1 when none applies

    constexpr bool ok() const { return error == ParamError::Ok; }
};

namespace param_detail {

constexpr ParamStatus inconsistent(int16_t id) { return ParamStatus{ParamError::Inconsistent, id}; }

template <class T>
ParamStatus check_consistency(const Params<T>& p) {
    const LegJointLimits<T>& lim = p.posture.limits;
    if (!(lim.hip_min < lim.hip_max)) return inconsistent(param_id::limits_hip_max);
    if (!(lim.knee_min < lim.knee_max)) return inconsistent(param_id::limits_knee_max);
    const PostureSetpointLimits<T>& sl = p.posture_limits;
    if (!(sl.height_min < sl.height_max)) return inconsistent(param_id::setpoint_height_max);
    if (sl.separation_max < sl.separation_min) return inconsistent(param_id::setpoint_separation_max);
    const PostureSetpoint<T>& d = p.posture_default;
    if (abs_of(d.pitch) > sl.pitch_max) return inconsistent(param_id::setpoint_pitch);
    if (abs_of(d.roll) > sl.roll_max) return inconsistent(param_id::setpoint_roll);
    if (d.height < sl.height_min || d.height > sl.height_max) {
        return inconsistent(param_id::setpoint_height);
    }
    if (d.wheel_separation < sl.separation_min || d.wheel_separation > sl.separation_max) {
        return inconsistent(param_id::setpoint_separation);
    }
    const ChassisGeometry<T>& g = p.geometry;
    if (!(sl.height_max - g.wheel_radius < g.leg.thigh + g.leg.shank)) {
        return inconsistent(param_id::setpoint_height_max);
    }
    if (!(sl.height_min > g.wheel_radius)) return inconsistent(param_id::setpoint_height_min);
    if (!kHasContactPostureLaw && !(p.posture.law < num<T>(0.5))) return inconsistent(param_id::posture_law);
    return ParamStatus{};
}

}  // namespace param_detail

template <class T>
ParamStatus validate_params(const Params<T>& p) {
    for (const ParamField<T>& f : kParamFields<T>) {
        const T v = f.get(p);
        if (v < f.min || v > f.max) return ParamStatus{ParamError::OutOfRange, f.id};
    }
    return param_detail::check_consistency(p);
}

// Replaces `current` by `candidate` only if the candidate is valid.
template <class T>
ParamStatus assign_params(Params<T>& current, const Params<T>& candidate) {
    const ParamStatus s = validate_params(candidate);
    if (s.ok()) current = candidate;
    return s;
}

// Sets one field by id; the set is validated as a whole, unchanged on failure.
template <class T>
ParamStatus set_param(Params<T>& current, int id, T value) {
    const ParamField<T>* field = param_by_id<T>(id);
    if (field == nullptr) return ParamStatus{ParamError::UnknownName, -1};
    Params<T> candidate = current;
    field->ref(candidate) = value;
    return assign_params(current, candidate);
}

template <class T>
ParamStatus set_param(Params<T>& current, const char* name, T value) {
    return set_param(current, find_param_field<T>(name), value);
}

// Reads one field by name; false (and `value` untouched) for an unknown name.
template <class T>
bool get_param(const Params<T>& p, const char* name, T& value) {
    const ParamField<T>* field = param_by_id<T>(find_param_field<T>(name));
    if (field == nullptr) return false;
    value = field->get(p);
    return true;
}

extern template ParamStatus validate_params(const Params<Q16>&);
extern template ParamStatus set_param(Params<Q16>&, int, Q16);
extern template ParamStatus set_param(Params<Q16>&, const char*, Q16);
extern template bool get_param(const Params<Q16>&, const char*, Q16&);

}  // namespace mht
