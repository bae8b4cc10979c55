// A firmware fault code (firmware/core/modes.hpp: family base + joint index) as a name for
// metrics.json and messages: 0x0105 -> "JOINT_STUCK FR_wheel", 0x0400 -> "IMU_DROPOUT".
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include "firmware/core/modes.hpp"
#include "firmware/robot/conventions.hpp"

namespace mht::sim {

inline std::string fault_code_hex(uint16_t code) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%04X", code);
    return buf;
}

inline std::string fault_code_name(uint16_t code) {
    const int joint = code & 0xFF;
    auto with_joint = [joint](const char* family) {
        const char* j = joint_name(joint);
        return std::string(family) + " " + (j != nullptr ? j : "joint " + std::to_string(joint));
    };
    switch (fault_family(code)) {
        case FaultFamily::None: return "NONE";
        case FaultFamily::JointStuck: return with_joint("JOINT_STUCK");
        case FaultFamily::EncoderDropout: return with_joint("ENCODER_DROPOUT");
        case FaultFamily::JointFeedbackStale: return "JOINT_FEEDBACK_STALE";
        case FaultFamily::ImuDropout: return "IMU_DROPOUT";
        case FaultFamily::CommandWatchdog: return "COMMAND_WATCHDOG";
        case FaultFamily::BusOff: return "BUS_OFF";
        case FaultFamily::ParameterStore: return "PARAMETER_STORE";
        case FaultFamily::InvalidInput: return "INVALID_INPUT";
    }
    return "UNKNOWN_" + fault_code_hex(code);
}

}  // namespace mht::sim
