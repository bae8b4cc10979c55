// Tick stage 6, posture: the operator's setpoint clamped to the setpoint limits, and the
// velocity-based IK posture law (posture_law.hpp) towards it. No state of its own.
#pragma once

#include "firmware/params/params.hpp"
#include "firmware/app/stages/state_estimator.hpp"
#include "firmware/control/posture_law.hpp"
#include "firmware/core/step_io.hpp"

namespace mht {

template <class T>
PostureSetpoint<T> clamp_posture_setpoint(const PostureSetpoint<T>& s, const PostureSetpointLimits<T>& l) {
    return PostureSetpoint<T>{clamp_abs(s.pitch, l.pitch_max), clamp_abs(s.roll, l.roll_max),
                              clamp(s.height, l.height_min, l.height_max),
                              clamp(s.wheel_separation, l.separation_min, l.separation_max)};
}

template <class T>
PostureCommand<T> posture_stage(const Params<T>& p, const PostureSetpoint<T>& setpoint, const StateEstimate<T>& est,
                                T period) {
    return posture_law(p.geometry, p.posture, setpoint, est.posture, est.legs, period);
}

}  // namespace mht
