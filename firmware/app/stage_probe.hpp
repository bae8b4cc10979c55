// Where ControlStep::run() marks the end of each stage, for a benchmark that wants the cost per
// stage (tools/pil-bench). The product uses NoStageProbe: empty inline functions, no code.
// A probe is a type with static begin() (the tick starts) and end(StageId) (the time since the
// last mark belongs to that stage).
#pragma once

#include <cstdint>

namespace mht {

enum class StageId : uint8_t {
    Inputs,     // output reset, input monitor, fault judge, leader front end, mode machine
    Estimator,  // attitude, legs, posture, odometry
    Follower,   // posture setpoint clamp, paper or enhanced follower
    Posture,    // posture law
    Mixer,      // desired joint rates
    Pid,        // joint PID, drive record, outputs
};
inline constexpr int kStageCount = 6;

struct NoStageProbe {
    static void begin() {}
    static void end(StageId) {}
};

}  // namespace mht
