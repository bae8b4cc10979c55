// The control step's inputs and outputs, one tick's worth. Generic over the number type T.
//
// Every sensor group is an Input<V>: the value, whether it was ever received, and its age.
// The step decides staleness from the age; it never silently reuses an old value (after
// ODrive's output ports). Ages are microseconds since the value was measured (for the leader:
// since the camera frame, so latency counts).
#pragma once

#include <cstdint>

#include "firmware/core/modes.hpp"
#include "firmware/robot/conventions.hpp"

namespace mht {

template <class V>
struct Input {
    V value{};
    uint32_t age_us = UINT32_MAX;
    bool present = false;  // false: never received (value meaningless)
};

template <class T>
struct JointFeedback {
    T angle[kJointCount]{};  // rad (wheels: wrapped to [-pi, pi), unused by the controllers)
    T rate[kJointCount]{};   // rad/s
    // Per-joint validity from the joint driver (encoder present and plausible).
    bool valid[kJointCount]{};
};

template <class T>
struct ImuSample {
    T gyro[3]{};   // rad/s about chassis x, y, z
    T accel[3]{};  // m/s^2, specific force in the chassis frame (at rest, level: (0, 0, +9.81))
};

template <class T>
struct LeaderMeasurement {
    T range{};    // m, horizontal
    T bearing{};  // rad, positive = leader to the left
    uint8_t quality = 0;  // 0 = unusable ... 255 = best; the tracker's confidence
    uint32_t sequence = 0;  // increments per camera frame: the step acts once per new frame
};

template <class T>
struct PostureSetpoint {
    T pitch{};             // rad
    T roll{};              // rad
    T height{};            // m, hip axes above ground
    T wheel_separation{};  // m, front-to-rear wheel contacts
};

enum class ModeRequest : uint8_t { None = 0, Idle, Posture, Follow, Reset };

enum class ControllerKind : uint8_t { Paper = 0, Enhanced = 1 };

template <class T>
struct OperatorCommands {
    ModeRequest mode_request = ModeRequest::None;  // an event: acted on in the tick it arrives
    bool estop = false;                            // level: true latches ESTOP
    T range_d{};                                   // formation setpoint r_d, m
    T bearing_d{};                                 // formation setpoint gamma_d, rad
    PostureSetpoint<T> posture{};
    bool turn_override = false;  // hold omega_d at 0 (the ramp manoeuvre)
    ControllerKind controller = ControllerKind::Paper;  // the leader-follower law in FOLLOW
};

template <class T>
struct StepInputs {
    Input<JointFeedback<T>> joints;
    Input<ImuSample<T>> imu;
    Input<LeaderMeasurement<T>> leader;
    OperatorCommands<T> command;
    // Age of the newest setpoint or heartbeat frame; the command watchdog reads only this.
    uint32_t command_age_us = 0;
    // The CAN controller is bus-off (CanIo::set_bus_off): no frame moves either way, so stale
    // sensor groups are the bus's doing, not the sensors', and the step holds its mode with
    // zero voltages; the command watchdog still runs and ends a bus-off that lasts too long.
    bool bus_off = false;
};

template <class T>
struct PostureEstimate {
    T pitch{};
    T roll{};
    T height{};
    T wheel_x[kLegCount]{};  // wheel centre x in the chassis frame, m
};

template <class T>
struct Telemetry {
    T e_x{}, e_y{};             // leader-follower errors, m (after the dead-zones: no)
    T v_cmd{}, omega_cmd{};     // desired v_xd (m/s), omega_d (rad/s)
    T v_est{}, omega_est{};     // from wheel rates (eqs. 1-2) and the gyro
    T joint_rate_cmd[kJointCount]{};  // summed desired joint rates, rad/s
    PostureEstimate<T> posture{};
};

struct StepStatus {
    Mode mode = Mode::Idle;
    FaultCode fault = 0;       // latched; 0 = none
    uint32_t limit_flags = 0;  // LimitFlag bits, this tick
};

template <class T>
struct StepOutputs {
    T voltage[kJointCount]{};  // V, clamped to +-V_max; all zero in IDLE, FAULT, ESTOP
    StepStatus status{};
    Telemetry<T> telemetry{};
};

}  // namespace mht
