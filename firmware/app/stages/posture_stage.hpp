// Tick stage 6, posture: the operator's setpoint clamped to the setpoint limits, and the
// posture law towards it: the paper's per-leg small-angle law (posture_law.hpp) by default
// (posture.law < 0.5), the stacked contact law after Hylos (posture_law_contact.hpp) when
// posture.law >= 0.5 in a build that carries it (posture_law_choice.hpp). No state of its own.
#pragma once

#include "firmware/app/stages/state_estimator.hpp"
#include "firmware/control/posture_law.hpp"
#include "firmware/control/posture_law_choice.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/params/params.hpp"
#if MHT_CONTACT_POSTURE_LAW
#include "firmware/control/posture_law_contact.hpp"
#endif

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
#if MHT_CONTACT_POSTURE_LAW
    if (p.posture.law >= num<T>(0.5)) {
        // The contact geometry is one divide and ten products: cheaper to form here than to
        // keep in step with every parameter write.
        return posture_law_contact(p.geometry, contact_geometry(p.geometry), p.posture, setpoint, est.posture,
                                   est.legs, ContactTerrain<T>{}, period);
    }
#endif
    return posture_law(p.geometry, p.posture, setpoint, est.posture, est.legs, period);
}

}  // namespace mht
