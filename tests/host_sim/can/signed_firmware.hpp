// The firmware's own transmit path (CanIo, keyed with the development key) as a test's source of
// genuine JointVoltageCmd frames: each tick() is one make_frames(), so the frames carry the
// firmware's FreshnessSync, MACs and counters (firmware/app/frame_auth.hpp) exactly.
#pragma once

#include <cstdint>
#include <vector>

#include "firmware/app/can_io.hpp"
#include "firmware/can/can_frame.hpp"
#include "firmware/core/step_io.hpp"
#include "host_sim/can/command_key.hpp"

namespace mht::hostcan::test {

class SignedFirmware {
public:
    explicit SignedFirmware(uint32_t epoch = 7) { io_.set_auth_key(kDevelopmentKey, epoch); }

    // One tick's frames, every joint commanded `volts`.
    std::vector<can::CanFrame> tick(double volts, uint32_t now_us) {
        StepOutputs<Q16> out{};
        for (Q16& v : out.voltage) v = Q16::from_double(volts);
        can::CanFrame frames[CanIo::kMaxTxFrames];
        const int n = io_.make_frames(out, 0, frames, CanIo::kMaxTxFrames, now_us);
        return std::vector<can::CanFrame>(frames, frames + n);
    }

    CanIo& io() { return io_; }

private:
    CanIo io_;
};

}  // namespace mht::hostcan::test
