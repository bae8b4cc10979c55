// Tick stage 2, the state estimator: attitude, leg states and posture, wheel odometry.
// The attitude filter runs on every fresh, plausible IMU sample, is held over an implausible
// one and reset when the IMU is stale, so a gap never integrates.
#pragma once

#include "firmware/params/params.hpp"
#include "firmware/app/stages/input_monitor.hpp"
#include "firmware/control/diff_drive.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/estimation/attitude_filter.hpp"
#include "firmware/estimation/posture_estimate.hpp"

namespace mht {

template <class T>
struct StateEstimate {
    bool attitude_ready = false;    // the IMU has looked like gravity at least once
    LegState<T> legs[kLegCount]{};  // default while the joints are stale
    PostureEstimate<T> posture{};   // zero while the joints are stale
    T v_odometry{};  // chassis forward speed from the wheels' rolling rates (eq. 1), m/s
    T omega_gyro{};  // yaw rate from the gyro, rad/s (skid makes eq. 2 unreliable)
};

template <class T>
class StateEstimator {
public:
    const StateEstimate<T>& update(const StepInputs<T>& in, const InputHealth& health, const Params<T>& p,
                                   T period) {
        if (health.imu_ok) {
            attitude_.update(in.imu.value, p.attitude, period);
        } else if (!health.imu_fresh) {
            attitude_.reset();
        }
        e_.attitude_ready = attitude_.initialized();
        const JointFeedback<T>& jf = in.joints.value;
        if (!health.joints_fresh) {
            for (LegState<T>& leg : e_.legs) leg = LegState<T>{};
            e_.posture = PostureEstimate<T>{};
        } else {  // every leg and the posture written below: nothing to clear first
            for (int i = 0; i < kLegCount; ++i) {
                const LegAngles<T> q{jf.angle[joint_index(leg_of(i), JointKind::Hip)],
                                     jf.angle[joint_index(leg_of(i), JointKind::Knee)]};
                e_.legs[i] = leg_state(p.geometry.leg, q);
            }
            const AttitudeTrig<T>& trig = attitude_.trig();
            e_.posture = estimate_posture(p.geometry, attitude_.pitch(), attitude_.roll(), trig.pitch,
                                          trig.roll, e_.legs);
        }
        // A wheel's rolling rate is its joint rate less the leg's rotation (conventions.hpp).
        T rolling[kLegCount]{};
        for (int i = 0; i < kLegCount; ++i) {
            const int hip = joint_index(leg_of(i), JointKind::Hip);
            rolling[i] = jf.rate[hip + 2] - jf.rate[hip] - jf.rate[hip + 1];
        }
        const T half = num<T>(0.5);
        const WheelRates<T> measured{(rolling[0] + rolling[2]) * half, (rolling[1] + rolling[3]) * half};
        const DiffDriveParams<T> geometry{p.geometry.wheel_radius, p.geometry.half_track};
        e_.v_odometry = body_rates_from_wheels(geometry, measured).v;
        e_.omega_gyro = in.imu.value.gyro[2];
        return e_;
    }

    const StateEstimate<T>& output() const { return e_; }

private:
    AttitudeFilter<T> attitude_{};
    StateEstimate<T> e_{};
};

}  // namespace mht
