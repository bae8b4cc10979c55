// Tick stage 6, posture: the operator's setpoint clamped to the setpoint limits, and the
// Hylos posture law (posture_law_contact.hpp) towards it. No state of its own.
#pragma once

#include "firmware/params/params.hpp"
#include "firmware/app/stages/state_estimator.hpp"
#include "firmware/control/posture_law_contact.hpp"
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
    // The contact geometry is one divide and ten products: cheaper to form here than to keep
    // in step with every parameter write.
    return posture_law_contact(p.geometry, contact_geometry(p.geometry), p.posture, setpoint, est.posture, est.legs,
                               ContactTerrain<T>{}, period);
}

}  // namespace mht
