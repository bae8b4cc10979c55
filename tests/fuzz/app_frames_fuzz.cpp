// Fuzz target: frames through the whole firmware app, CanIo (firmware/app/can_io.hpp) and
// ControlStep<Q16>, as a board runs them: frames arrive in continuous time and every 10 ms
// the app fills the step's inputs, runs the step and sends its frames.
//
// Input: start time (4 bytes), then frame records (frame_script.hpp); the delay of each frame
// advances the clock, and every control period crossed runs one tick (at most kMaxTicks per
// input, so one input stays fast; at most kMaxQuietTicks in a row without a frame). After
// every tick:
//   - the step's invariants (step_invariants.hpp): voltages within +-V_max, zero unless the
//     mode drives the joints, a latched e-stop gives ESTOP, only a reset leaves FAULT/ESTOP;
//   - every frame the firmware sends is one a bus monitor accepts (in range, right CRC and
//     counter), and the four voltage frames carry this tick's voltages;
//   - a mode request reaches the step only in a tick in which an authenticated command was
//     accepted (no unsigned, forged or replayed frame is ever acted on).
// The firmware is keyed with kFuzzKey (a provisioned robot), and the harness signs for the
// fuzzer, which cannot compute a MAC: a catalogue frame of an authenticated message whose
// record's raw-ID bytes (frame_script.hpp) have bit 0 set is followed by its AuthTag, counter =
// the previous tag's + bits 1-14 (0: a replay, above 10000: stale, not kept), bit 15: MAC
// corrupted.
// Raw AuthTag frames (message 23) and unsigned commands are the fuzzer's own.
#include <cstddef>
#include <cstdint>

#include "firmware/app/can_io.hpp"
#include "firmware/app/control_step.hpp"
#include "firmware/params/params.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/message_table.hpp"
#include "firmware/robot/robot_model.hpp"
#include "firmware/security/command_auth.hpp"
#include "tests/fuzz/frame_script.hpp"
#include "tests/fuzz/fuzz_bytes.hpp"
#include "tests/fuzz/step_invariants.hpp"

namespace {

using namespace mht;
using fuzz::FuzzBytes;

constexpr int kMaxTicks = 1000;      // 10 s of control time
constexpr int kMaxQuietTicks = 120;  // 1.2 s: past every timeout and the 1 s counter resync
// One step of the voltage signal (0.001 V) plus Q16 rounding.
constexpr int32_t kVoltageTolerance = 70;
constexpr security::SipHashKey kFuzzKey{{0x66, 0x75, 0x7A, 0x7A, 0x2D, 0x6B, 0x65, 0x79, 0x2D, 0x61,
                                         0x70, 0x70, 0x2D, 0x30, 0x30, 0x31}};
constexpr uint32_t kFuzzEpoch = 1;

void check_frames(const can::CanFrame* frames, int n, const StepOutputs<Q16>& out,
                  can::CanReceiver& monitor, uint32_t now_us) {
    MHT_FUZZ_CHECK(n >= 4 && n <= CanIo::kMaxTxFrames);
    for (int i = 0; i < n; ++i) {
        const can::RxResult r = monitor.decode(frames[i], now_us);
        MHT_FUZZ_CHECK(r.accepted());
        const int leg = i - (n - kLegCount);
        if (leg >= 0) {  // the last four: JointVoltageCmd FL..RR
            can::JointVoltageCmdMsg cmd;
            MHT_FUZZ_CHECK(r.read(cmd) && r.instance == leg);
            for (int k = 0; k < kJointsPerLeg; ++k) {
                const int32_t sent = cmd.voltage[k].raw();
                const int32_t want = out.voltage[leg * kJointsPerLeg + k].raw();
                const int32_t diff = sent > want ? sent - want : want - sent;
                MHT_FUZZ_CHECK(diff <= kVoltageTolerance);
            }
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    FuzzBytes in(data, size);
    uint32_t now_us = in.u32();
    ControlStep<Q16> step(default_params<Q16>());
    CanIo io;
    io.use_posture_default(step.params().posture_default);
    io.set_auth_key(kFuzzKey, kFuzzEpoch);
    uint32_t tag_counter = 0;
    uint32_t accepted_at_last_tick = 0;
    can::CanReceiver monitor(can::kAllNodes);
    fuzz::FrameScript script;
    uint32_t next_tick_us = now_us + kControlPeriodUs;
    int ticks = 0;

    auto tick = [&] {
        StepInputs<Q16> inputs;
        io.serve_params(step);  // between ticks, as the App does
        io.fill_inputs(inputs, next_tick_us);
        const uint32_t accepted = io.auth_counts().accepted;
        MHT_FUZZ_CHECK(inputs.command.mode_request == ModeRequest::None || accepted > accepted_at_last_tick);
        accepted_at_last_tick = accepted;
        const Mode previous = step.mode();
        StepOutputs<Q16> out;
        step.run(inputs, out);
        fuzz::check_step(previous, inputs, out, step);
        can::CanFrame frames[CanIo::kMaxTxFrames];
        const int n = io.make_frames(out, 100, frames, CanIo::kMaxTxFrames);
        check_frames(frames, n, out, monitor, next_tick_us);
        next_tick_us += kControlPeriodUs;
        ++ticks;
    };

    while (!in.empty() && ticks < kMaxTicks) {
        const fuzz::ScriptedFrame s = script.next(in);
        const uint32_t arrival = now_us + s.delay_us;
        // Ticks due before this frame (unsigned differences: right across the clock wrap). A
        // long silence runs kMaxQuietTicks, past every timeout, then the loop skips to the
        // frame, as after an overrun: more idle ticks would only repeat the same stale tick.
        for (int quiet = 0; ticks < kMaxTicks && arrival - next_tick_us < 0x80000000u; ++quiet) {
            if (quiet == kMaxQuietTicks) {
                next_tick_us = arrival + kControlPeriodUs;
                break;
            }
            tick();
        }
        now_us = arrival;
        io.receive(s.frame, now_us);
        if (s.message >= 0 && can::kMessages[s.message].authenticated && (s.raw_id & 1u) != 0) {
            // A stale counter is sent once, not kept: the next signed frames are fresh again.
            const uint32_t counter = tag_counter + ((s.raw_id >> 1) & 0x3FFFu);
            if (counter - tag_counter <= security::kFreshnessWindow) tag_counter = counter;
            can::CanFrame tag = security::make_auth_tag(kFuzzKey, kFuzzEpoch, s.frame, counter);
            if ((s.raw_id & 0x8000u) != 0) tag.data[4] ^= 0x01;
            io.receive(tag, now_us);
        }
    }
    for (int i = 0; i < 3 && ticks < kMaxTicks; ++i) tick();
    return 0;
}
