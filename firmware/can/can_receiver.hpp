// The receiving side of the codec: a frame in, a typed message or a rejection reason out.
//
//   CanReceiver rx(node_bit(Node::FW));
//   const RxResult r = rx.decode(frame, hal::now_us());
//   JointAnglesMsg angles;
//   if (r.read(angles)) { ... use angles for leg r.instance ... }
//
// Checks, in order (the first failure names the rejection and is counted): ID known and
// addressed to this node, DLC, E2E CRC, E2E alive counter, every signal inside [min, max].
// ESTOP is accepted on its CRC alone (no counter check): it latches, so a replay is harmless,
// and a counter rule would let anyone with a valid-CRC frame make the next genuine one fail.
// A rejected frame yields nothing to read, so it cannot be acted on.
#pragma once

#include <cstdint>

#include "firmware/can/can_catalogue.hpp"
#include "firmware/can/can_frame.hpp"
#include "firmware/can/e2e.hpp"
#include "firmware/can/rx_errors.hpp"

namespace mht::can {

struct RxResult {
    RxStatus status = RxStatus::UnknownId;
    int message = -1;         // index in kMessages; -1 for an unknown ID
    Kind kind = Kind::Estop;  // meaningful only when accepted
    uint8_t instance = 0;     // leg index for per-leg frames
    SignalValues values{};    // meaningful only when accepted

    bool accepted() const { return status == RxStatus::Accepted; }

    // True and fills `out` when the frame was accepted and is of T's kind.
    template <class T>
    bool read(T& out) const {
        if (!accepted() || kind != KindOf<T>::value) return false;
        unpack(values, out);
        return true;
    }
};

class CanReceiver {
public:
    // nodes: the node_bit()s this receiver stands for (the plant stands for several nodes, a
    // bus monitor for kAllNodes). Frames addressed to none of them are UnknownId.
    explicit CanReceiver(uint16_t nodes) : nodes_(nodes) {}

    RxResult decode(const CanFrame& frame, uint32_t now_us);

    const RxErrorCounters& errors() const { return errors_; }

private:
    RxResult reject(RxResult r, RxStatus reason);

    uint16_t nodes_;
    AliveCounterCheck counters_[kMessageCount];
    RxErrorCounters errors_;
};

}  // namespace mht::can
