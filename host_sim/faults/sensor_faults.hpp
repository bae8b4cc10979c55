// The sensor faults that act on the values the joint drivers and the IMU would send, before
// they become CAN frames (SimSession::fill_inputs): encoder-dropout marks that joint's reading
// invalid (the driver's valid bit, JointAngles.valid_*), imu-dropout removes the IMU sample so
// no ImuGyro/ImuAccel frame is sent. stuck-joint acts on the plant instead (Plant::jam_joint).
#pragma once

#include "firmware/core/step_io.hpp"
#include "firmware/math/q16.hpp"
#include "host_sim/faults/fault_plan.hpp"

namespace mht::sim {

inline void apply_sensor_faults(const FaultPlan& plan, double manoeuvre_t, StepInputs<Q16>& in) {
    for (int j = 0; j < kJointCount; ++j)
        if (plan.encoder_invalid(j, manoeuvre_t)) in.joints.value.valid[static_cast<size_t>(j)] = false;
    if (plan.imu_dropped(manoeuvre_t)) in.imu.present = false;
}

}  // namespace mht::sim
