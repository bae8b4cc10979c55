// Fuzz target: the CAN receiver (firmware/can/can_receiver.hpp) over a sequence of frames.
//
// Input: start time (4 bytes; any value, so the 2^32 us clock wrap is reached), the node mask
// the receiver stands for (2 bytes; 0 = the firmware node), then frame records
// (frame_script.hpp). For every frame the verdict must be consistent:
//   - an accepted frame has a known, addressed ID, the catalogue DLC, signals inside their
//     ranges, and re-encoding its values gives a frame that decodes to the same values;
//   - a rejected frame yields nothing to read and is counted exactly once;
//   - two accepted E2E frames of one ID, with no CRC-valid frame between them and less than
//     the resync timeout apart, have counters exactly one apart (no replay gets through).
#include <cstddef>
#include <cstdint>

#include "firmware/can/can_receiver.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/can/message_table.hpp"
#include "firmware/can/signal_codec.hpp"
#include "tests/fuzz/frame_script.hpp"
#include "tests/fuzz/fuzz_bytes.hpp"

namespace {

using namespace mht::can;
using mht::fuzz::FuzzBytes;

struct CounterHistory {
    bool accepted_before = false;
    uint8_t counter = 0;
    uint32_t crc_valid_us = 0;
    bool crc_valid_since_accept = false;
};

bool crc_was_valid(RxStatus s) {
    return s == RxStatus::Accepted || s == RxStatus::RepeatedCounter ||
           s == RxStatus::SkippedCounter || s == RxStatus::OutOfRange;
}

void check_accepted(const CanFrame& frame, const RxResult& r, uint16_t nodes) {
    MHT_FUZZ_CHECK(r.message >= 0 && r.message < kMessageCount);
    const MessageSpec& spec = kMessages[r.message];
    MHT_FUZZ_CHECK(spec.can_id == frame.id);
    MHT_FUZZ_CHECK(spec.dlc == frame.dlc);
    MHT_FUZZ_CHECK((spec.receivers & nodes) != 0u);
    MHT_FUZZ_CHECK(r.kind == kind_of(spec) && r.instance == spec.instance);
    for (int i = 0; i < spec.signal_count; ++i) {
        const SignalSpec& s = kSignals[spec.first_signal + i];
        const int32_t lo = value_from_raw(s, s.raw_min);
        const int32_t hi = value_from_raw(s, s.raw_max);
        MHT_FUZZ_CHECK(r.values.value[i] >= lo && r.values.value[i] <= hi);
    }
    // What was accepted survives the sender's encoding unchanged.
    CanTransmitter tx;
    CanFrame again;
    MHT_FUZZ_CHECK(tx.encode_values(r.message, r.values, again));
    CanReceiver monitor(kAllNodes);
    const RxResult r2 = monitor.decode(again, 0);
    MHT_FUZZ_CHECK(r2.accepted() && r2.message == r.message);
    for (int i = 0; i < spec.signal_count; ++i) {
        MHT_FUZZ_CHECK(r2.values.value[i] == r.values.value[i]);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    FuzzBytes in(data, size);
    uint32_t now_us = in.u32();
    uint16_t nodes = in.u16();
    if (nodes == 0) nodes = node_bit(Node::FW);
    CanReceiver rx(nodes);
    mht::fuzz::FrameScript script;
    CounterHistory history[kMessageCount];
    uint32_t rejected = 0;

    while (!in.empty()) {
        const mht::fuzz::ScriptedFrame s = script.next(in);
        now_us += s.delay_us;
        const RxResult r = rx.decode(s.frame, now_us);
        MHT_FUZZ_CHECK(static_cast<int>(r.status) <= kRxRejectReasonCount);
        if (r.accepted()) {
            check_accepted(s.frame, r, nodes);
        } else {
            ++rejected;
            EstopMsg estop;
            MHT_FUZZ_CHECK(!r.read(estop));
            for (int32_t v : r.values.value) MHT_FUZZ_CHECK(v == 0);
        }
        MHT_FUZZ_CHECK(rx.errors().total() == rejected);

        if (r.message >= 0 && kMessages[r.message].e2e && crc_was_valid(r.status)) {
            CounterHistory& h = history[r.message];
            const uint8_t counter = e2e_counter(s.frame);
            const bool recent = now_us - h.crc_valid_us < AliveCounterCheck::kResyncTimeoutUs;
            if (r.accepted() && h.accepted_before && !h.crc_valid_since_accept && recent) {
                // Commands: exactly the next counter. Measurements: any forward jump (a lost
                // sensor frame is superseded by the next, firmware/can/e2e.hpp), never a repeat.
                const bool measurement = r.kind == Kind::JointAngles || r.kind == Kind::JointRates ||
                                         r.kind == Kind::ImuGyro || r.kind == Kind::ImuAccel ||
                                         r.kind == Kind::LeaderMeasurement;
                if (measurement) {
                    MHT_FUZZ_CHECK(counter != h.counter);
                } else if (r.kind == Kind::Estop) {
                    // ESTOP: any counter with a valid CRC (it latches; a counter rule let an
                    // attacker block it, firmware/can/can_receiver.cpp).
                } else {
                    MHT_FUZZ_CHECK(counter == ((h.counter + 1) & kE2ECounterMask));
                }
            }
            h.crc_valid_us = now_us;
            h.crc_valid_since_accept = !r.accepted();
            if (r.accepted()) {
                h.accepted_before = true;
                h.counter = counter;
            }
        }
    }
    return 0;
}
