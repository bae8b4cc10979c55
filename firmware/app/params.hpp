// The firmware's one parameter set, with the defaults of DESIGN.md section 4.
//
// Every change goes through validation (param_validation.hpp): a set that fails is rejected
// whole with an error naming the first offending field, and the old set stays in force.
// Fields are addressed by name ("lf.kp_x") through the table in param_fields.hpp, which the
// CAN parameter protocol and the CLI use.
//
// All durations are seconds; ControlStep converts them to microseconds once, when set.
#pragma once

#include "firmware/estimation/fault_monitor.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/control/enhanced_follower.hpp"
#include "firmware/control/joint_pid.hpp"
#include "firmware/control/leader_follower.hpp"
#include "firmware/control/leader_measurement_gate.hpp"
#include "firmware/control/posture_law.hpp"
#include "firmware/estimation/attitude_filter.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/chassis_geometry.hpp"
#include "firmware/robot/robot_model.hpp"

namespace mht {

// Bounds the operator's posture setpoint is clamped into (a setpoint outside them is not an
// error: it is a request the robot cannot meet, and the clamp says what it will do instead).
template <class T>
struct PostureSetpointLimits {
    T pitch_max = num<T>(15.0 * kDegToRad);  // |pitch_d|, rad
    T roll_max = num<T>(15.0 * kDegToRad);   // |roll_d|, rad
    T height_min = num<T>(0.20);             // m
    T height_max = num<T>(0.60);             // m: hip to wheel centre 0.50 < L1 + L2 = 0.56
    T separation_min = num<T>(0.0);          // m
    T separation_max = num<T>(1.10);         // m
};

// Sensor timeouts: 0.125 s (12 lost frames in a row are tolerated, the 13th is a fault).
// Why so long: the bus may lose sensor frames (fault injection frame-loss=0.2 drops each CAN
// frame independently with p = 0.2). A group goes stale when one of its frame streams loses
// k >= 13 frames in a row (age k x 10 ms > 125 ms). A run of >= k losses starts after a
// received frame with probability (1 - p) p^k per tick and stream, so over a 60 s run
// (N = 6000 ticks):
//   expected stale events = S x N x (1 - p) x p^13 = S x 6000 x 0.8 x 8.2e-10 = S x 3.9e-6
//   joints: 8 streams (angles + rates per leg) -> 3.1e-5; IMU: 2 streams -> 7.9e-6;
// i.e. a false fault in about one 60 s run in 25000 (P = 1 - exp(-3.9e-5)). With 0.03 s
// (k >= 4) it was 8 x 6000 x 0.8 x 1.6e-3 = 61 stale events per run: certain. The price is
// detection time: an IMU whose frames stop is stale 130 ms after its last frame, so FAULT is
// latched 130-140 ms after the failure (required: 200 ms). 0.125 s is exact in Q16.
// This needs a lost frame to cost only itself: the E2E alive-counter check accepts a counter
// jump on measurement frames (e2e.hpp). Under the strict +1 rule the frame after each loss was
// refused too, and the same 60 s run would see ~4 stale events at 0.12 s, ~0.04 even at 0.19 s.
// Tested: tests/firmware/app/control_step_fault_detection_test.cpp (10 runs of 60 s at p = 0.2).
template <class T>
struct TimeoutParams {
    T joints = num<T>(0.125);  // s: joint feedback older than this is stale -> FAULT
    T imu = num<T>(0.125);     // s: IMU older than this -> FAULT
    // s: a leader measurement older than this is not acted on, and FOLLOW becomes LEADER_LOST
    // when no usable one has arrived for this long.
    T leader = num<T>(0.3);
    T command = num<T>(0.5);  // s: no setpoint/heartbeat for this long in an active mode -> FAULT
};

// A joint commanded at |rate| >= command_rate and driven towards it with >= voltage whose
// measured |rate| stays below rate_threshold for stuck time is stuck
// (FaultFamily::JointStuck + joint; fault_monitor.hpp says why these numbers).
template <class T>
struct StuckJointParams {
    T rate_threshold = num<T>(0.05);  // rad/s
    T time = num<T>(0.1);             // s
    T command_rate = num<T>(0.1);     // rad/s: smaller commands are not judged
    T voltage = num<T>(2.0);          // V
};

// How LEADER_LOST brings the chassis to a stop: v and omega ramp to zero at these rates.
template <class T>
struct StopRampParams {
    T max_accel = num<T>(0.5);       // m/s^2
    T max_turn_accel = num<T>(1.0);  // rad/s^2
};

template <class T>
constexpr PostureSetpoint<T> posture_setpoint_from(const PostureSpec& s) {
    return PostureSetpoint<T>{num<T>(s.pitch_rad), num<T>(s.roll_rad), num<T>(s.height_m),
                              num<T>(s.wheel_separation_m)};
}

// Folded at compile time (a constexpr variable), so building a Params<Q16> on the target does
// no double arithmetic.
template <class T>
inline constexpr PostureSetpoint<T> kNeutralSetpoint = posture_setpoint_from<T>(kNeutralPosture);

// Joint PID defaults, for the actuator model of the plant: a hip or knee turns ~1 rad/s at
// 12 V (gain K ~ 1/12 (rad/s)/V), a wheel ~4.4 rad/s (K ~ 0.37), each with a first-order lag
// of order 0.1 s. K_P K ~ 0.8 gives a crisp loop without chasing noise; K_I = K_P / 0.2 s
// removes the steady-state error (a rate loop needs the integral to hold any speed).
template <class T>
JointPidParams<T> default_joint_pid() {
    JointPidParams<T> p;
    p.hip = JointPidGains<T>{num<T>(10.0), num<T>(50.0), num<T>(0.0), num<T>(0.02)};
    p.knee = JointPidGains<T>{num<T>(10.0), num<T>(50.0), num<T>(0.0), num<T>(0.02)};
    p.wheel = JointPidGains<T>{num<T>(2.5), num<T>(12.0), num<T>(0.0), num<T>(0.02)};
    p.max_voltage = num<T>(12.0);
    p.dt = num<T>(kControlPeriodS);
    return p;
}

template <class T>
struct Params {
    ChassisGeometry<T> geometry{};
    // The setpoint a board uses until the operator sends one (default_commands()).
    PostureSetpoint<T> posture_default = kNeutralSetpoint<T>;
    PostureSetpointLimits<T> posture_limits{};
    PostureLawParams<T> posture{};  // gains, joint-rate limits, damping, joint-range limits
    AttitudeFilterParams<T> attitude{};
    LeaderFollowerParams<T> lf{};  // lf.dt is set per measurement by the step
    EnhancedFollowerParams<T> enh{};  // the enhanced follower (OperatorCommands::controller)
    StopRampParams<T> stop{};
    JointPidParams<T> pid = default_joint_pid<T>();  // pid.dt is the control period
    TimeoutParams<T> timeout{};
    StuckJointParams<T> stuck{};
    ImuPlausibilityParams<T> imu_check{};
    LeaderGateParams<T> gate{};  // in front of the paper's law
};

template <class T>
Params<T> default_params() {
    return Params<T>{};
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
