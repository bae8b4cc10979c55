// The sensor input service: accepted sensor frames become StepInputs' joint, IMU and leader
// groups, with their ages.
//
// A group is present once every frame of it has been accepted; its age is the oldest of its
// frames' receive ages (so a leg that went silent makes the group stale, never a mix that
// looks fresh). The leader's sequence counts accepted LeaderMeasurement frames (each one is a
// new camera image: frame_auth.hpp accepts only strictly newer freshness; the step only
// compares for change), and its age is the frame's exposure-to-send age plus the time since
// receipt.
#pragma once

#include <cstdint>

#include "firmware/can/can_receiver.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/math/q16.hpp"

namespace mht {

class SensorInputs {
public:
    // Takes an accepted frame of a sensor message; false for any other kind.
    bool on_frame(const can::RxResult& r, uint32_t now_us);

    // This tick's joint, IMU and leader groups.
    void fill(StepInputs<Q16>& in, uint32_t now_us) const;

    // True once since the last call when an ImuAccel frame was accepted: the plant sends it
    // last of a tick's sensor frames, so it marks "this tick's inputs are all here".
    bool take_tick_marker();

private:
    JointFeedback<Q16> joints_{};  // angles and rates arrive in separate frames, per leg
    uint32_t angles_rx_us_[kLegCount]{};
    uint32_t rates_rx_us_[kLegCount]{};
    bool angles_seen_[kLegCount]{};
    bool rates_seen_[kLegCount]{};

    ImuSample<Q16> imu_{};
    uint32_t gyro_rx_us_ = 0, accel_rx_us_ = 0;
    bool gyro_seen_ = false, accel_seen_ = false;
    bool tick_marker_ = false;

    LeaderMeasurement<Q16> leader_{};
    uint32_t leader_rx_us_ = 0;
    uint32_t leader_age_at_rx_us_ = 0;
    bool leader_seen_ = false;
};

}  // namespace mht
