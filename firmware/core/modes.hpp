// Operating modes, fault codes and "limit active" flags: what the firmware reports.
//
// A fault code is latched: it stays until an explicit reset. A limit flag is live: it says a
// limit shaped this tick's output, and clears by itself. Both are reported every tick.
#pragma once

#include <cstdint>

namespace mht {

enum class Mode : uint8_t {
    Idle = 0,        // zero output
    Posture = 1,     // reach the desired posture, wheels still
    Follow = 2,      // leader-follower and posture control together
    LeaderLost = 3,  // decelerate to a stop, hold posture, resume when the leader is seen
    Fault = 4,       // latched, zero output, left only by reset
    Estop = 5,       // latched, zero output, left only by reset
};

// "IDLE", "POSTURE", "FOLLOW", "LEADER_LOST", "FAULT", "ESTOP".
constexpr const char* mode_name(Mode m) {
    switch (m) {
        case Mode::Idle: return "IDLE";
        case Mode::Posture: return "POSTURE";
        case Mode::Follow: return "FOLLOW";
        case Mode::LeaderLost: return "LEADER_LOST";
        case Mode::Fault: return "FAULT";
        case Mode::Estop: return "ESTOP";
    }
    return "UNKNOWN";
}

// Fault codes. Codes that name a joint are a family base plus the joint index (0..11, see
// conventions.hpp), so 0x0105 is "joint FR_wheel stuck".
enum class FaultFamily : uint16_t {
    None = 0x0000,
    JointStuck = 0x0100,          // + joint index: driven towards a command, not moving
    EncoderDropout = 0x0200,      // + joint index: feedback for that joint stale or invalid
    JointFeedbackStale = 0x0300,  // the whole joint feedback group stale
    ImuDropout = 0x0400,          // IMU samples stale or invalid
    CommandWatchdog = 0x0500,     // no setpoint or heartbeat within the watchdog time
    BusOff = 0x0600,              // CAN controller bus-off
    ParameterStore = 0x0700,      // no valid parameter bank at boot
    InvalidInput = 0x0800,        // non-physical input value
};

using FaultCode = uint16_t;

constexpr FaultCode fault_code(FaultFamily family, int joint = 0) {
    return static_cast<FaultCode>(static_cast<uint16_t>(family) + static_cast<uint16_t>(joint));
}
constexpr FaultFamily fault_family(FaultCode code) {
    return static_cast<FaultFamily>(code & 0xFF00u);
}

// Limit flags: bit set = that limit shaped this tick's output.
enum LimitFlag : uint32_t {
    kLimitNone = 0,
    kLimitSpeed = 1u << 0,           // v_xd saturated
    kLimitTurnRate = 1u << 1,        // omega_d saturated
    kLimitAcceleration = 1u << 2,    // command shaping limited dv/dt or domega/dt
    kLimitJointRate = 1u << 3,       // a posture joint rate was clipped
    kLimitJointRange = 1u << 4,      // a joint at its angle limit
    kLimitVoltage = 1u << 5,         // a joint voltage clamped at +-V_max
    kLimitSingularity = 1u << 6,     // a leg near full stretch, damping active
    kLimitDeadZone = 1u << 7,        // both errors inside their dead-zones
    kLimitTurnOverride = 1u << 8,    // omega_d held at 0 by the operator
    kLimitProximity = 1u << 9,       // v_xd capped by the proximity guard (proximity_guard.hpp)
};

}  // namespace mht
