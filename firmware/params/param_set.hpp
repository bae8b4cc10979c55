// The firmware's one parameter set: the parameter structs of the laws, gathered.
//
// The defaults, ranges, units and ids of its fields come from one table, tools/params/params.py,
// generated into param_table.hpp (params.hpp: default_params()). The structs that exist only
// here have no initialisers of their own, so that table is the only place their values live.
// All durations are seconds; ControlStep converts them to microseconds once, when set.
#pragma once

#include "firmware/estimation/fault_monitor.hpp"
#include "firmware/estimation/following_error.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/control/enhanced_follower.hpp"
#include "firmware/control/joint_pid.hpp"
#include "firmware/control/leader_follower.hpp"
#include "firmware/control/leader_measurement_gate.hpp"
#include "firmware/control/posture_law.hpp"
#include "firmware/control/proximity_guard.hpp"
#include "firmware/estimation/attitude_filter.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/chassis_geometry.hpp"

namespace mht {

// Bounds the operator's posture setpoint is clamped into (a setpoint outside them is not an
// error: it is a request the robot cannot meet, and the clamp says what it will do instead).
template <class T>
struct PostureSetpointLimits {
    T pitch_max{};  // |pitch_d|, rad
    T roll_max{};   // |roll_d|, rad
    T height_min{};  // m
    T height_max{};  // m
    T separation_min{};  // m
    T separation_max{};  // m
};

// Input staleness (tools/params/params.py says why 0.125 s for the sensors).
template <class T>
struct TimeoutParams {
    T joints{};  // s: joint feedback older than this is stale -> FAULT
    T imu{};     // s: IMU older than this -> FAULT
    // s: a leader measurement older than this is not acted on, and FOLLOW becomes LEADER_LOST
    // when no usable one has arrived for this long.
    T leader{};
    T command{};  // s: no setpoint/heartbeat for this long in an active mode -> FAULT
};

// A joint commanded at |rate| >= command_rate and driven towards it with >= voltage whose
// measured |rate| stays below rate_threshold for stuck time is stuck
// (FaultFamily::JointStuck + joint; fault_monitor.hpp says why these numbers).
template <class T>
struct StuckJointParams {
    T rate_threshold{};  // rad/s
    T time{};            // s
    T command_rate{};    // rad/s: smaller commands are not judged
    T voltage{};         // V
};

// How LEADER_LOST brings the chassis to a stop: v and omega ramp to zero at these rates.
template <class T>
struct StopRampParams {
    T max_accel{};       // m/s^2
    T max_turn_accel{};  // rad/s^2
};

// The laws' structs keep their own initialisers (their stand-alone defaults, which their unit
// tests use); every field the table names is overwritten by default_params().
template <class T>
struct Params {
    ChassisGeometry<T> geometry{};
    // The setpoint a board uses until the operator sends one (default_commands()).
    PostureSetpoint<T> posture_default{};
    PostureSetpointLimits<T> posture_limits{};
    PostureLawParams<T> posture{};  // gains, joint-rate limits, damping, joint-range limits
    AttitudeFilterParams<T> attitude{};
    LeaderFollowerParams<T> lf{};  // lf.dt is set per measurement by the step
    EnhancedFollowerParams<T> enh{};  // the enhanced follower (OperatorCommands::controller)
    StopRampParams<T> stop{};
    ProximityGuardParams<T> guard{};  // the follower's speed cap near its leader
    JointPidParams<T> pid{};  // pid.dt is the control period
    TimeoutParams<T> timeout{};
    StuckJointParams<T> stuck{};
    FollowingErrorParams<T> follow{};  // estimation/following_error.hpp
    ImuPlausibilityParams<T> imu_check{};
    LeaderGateParams<T> gate{};  // in front of the paper's law
};

}  // namespace mht
