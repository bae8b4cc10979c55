#include "firmware/can/can_receiver.hpp"

#include "firmware/can/message_table.hpp"
#include "firmware/can/signal_codec.hpp"

namespace mht::can {

RxResult CanReceiver::reject(RxResult r, RxStatus reason) {
    errors_.count(reason);
    r.status = reason;
    r.values = SignalValues{};
    return r;
}

RxResult CanReceiver::decode(const CanFrame& frame, uint32_t now_us) {
    RxResult r;
    r.message = frame.id <= kMaxStandardId ? find_message(frame.id) : -1;
    if (r.message < 0 || (kMessages[r.message].receivers & nodes_) == 0u) {
        return reject(r, RxStatus::UnknownId);
    }
    const MessageSpec& spec = kMessages[r.message];
    r.kind = kind_of(spec);
    r.instance = spec.instance;
    if (frame.dlc != spec.dlc) return reject(r, RxStatus::BadLength);
    if (spec.e2e) {
        if (frame.data[kE2ECrcByte] != e2e_crc(frame)) return reject(r, RxStatus::BadCrc);
        // ESTOP: a valid CRC is enough. It latches, so a repeat or replay changes nothing, and
        // no counter (an attacker's +2 frame after each genuine one) can make it be refused.
        if (r.kind == Kind::Estop) {
            r.status = RxStatus::Accepted;
            return r;
        }
        // Measurements: a lost frame is superseded by the next (e2e.hpp); commands: strict.
        const bool measurement = r.kind == Kind::JointAngles || r.kind == Kind::JointRates ||
                                 r.kind == Kind::ImuGyro || r.kind == Kind::ImuAccel ||
                                 r.kind == Kind::LeaderMeasurement;
        const uint8_t max_delta = measurement ? AliveCounterCheck::kMeasurementMaxDelta : uint8_t{1};
        switch (counters_[r.message].check(e2e_counter(frame), now_us, max_delta)) {
            case CounterVerdict::Accepted:
                break;
            case CounterVerdict::Repeated:
                return reject(r, RxStatus::RepeatedCounter);
            case CounterVerdict::Skipped:
                return reject(r, RxStatus::SkippedCounter);
        }
    }
    for (int i = 0; i < spec.signal_count; ++i) {
        const SignalSpec& s = kSignals[spec.first_signal + i];
        const int64_t raw = read_raw(s, frame.data);
        if (!raw_in_range(s, raw)) return reject(r, RxStatus::OutOfRange);
        r.values.value[i] = value_from_raw(s, static_cast<int32_t>(raw));
    }
    r.status = RxStatus::Accepted;
    return r;
}

}  // namespace mht::can
