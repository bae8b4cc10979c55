// FlexCAN0 on the FRDM-K64F: 1 Mbit/s classic CAN, 11-bit IDs, polled (no interrupts: the
// control loop drains and fills the controller once per tick, which keeps timing
// deterministic).
//
// Pins: CAN0_TX PTB18, CAN0_RX PTB19 (ALT2), to an external transceiver (the board has none).
// Receive: the 6-deep Rx FIFO (MB0..5, filters in MB6..7) accepts every standard data frame;
//          the codec decides what a frame means. The FIFO keeps arrival order.
// Transmit: MB8..15, any one whose code is back to TX_INACTIVE (or ABORT); the controller
//          sends the lowest ID first. Pins: RX with the pull-up enabled.
// Bit timing: 60 MHz bus / 4 = 15 MHz, 15 time quanta per bit: SYNC 1 + PROP 6 + PSEG1 5
//          (sample point 12/15 = 80 %) + PSEG2 3, resync jump width 3.
#pragma once

#include <cstdint>

#include "firmware/can/can_frame.hpp"

namespace mht::k64f {

// The codec's frame type (firmware/can/can_frame.hpp), so frames go between the driver and
// the codec unchanged.
using can::CanFrame;

struct CanCounters {
    uint32_t received = 0;
    uint32_t sent = 0;
    uint32_t rx_fifo_overflows = 0;  // frames the FIFO had to drop
    uint32_t tx_no_mailbox = 0;      // can_send found every TX mailbox busy
    uint32_t tx_invalid = 0;         // can_send refused a frame (ID or DLC out of range)
    uint32_t bus_off_events = 0;     // entries into bus-off (ESR1.BOFFINT) seen by can_bus_off
    uint32_t tx_aborted = 0;         // stale frames can_bus_off aborted (no ACK, passive, bus-off)
};

// False if the controller did not reach freeze mode or leave it (no clock, stuck module).
bool can_init();
// Pops the oldest received frame; false when the FIFO is empty.
bool can_receive(CanFrame& frame);
// Queues one frame; false (and counted) when all TX mailboxes are busy. An ID above 0x7FF
// or a DLC above 8 is refused (counted as tx_invalid), never truncated onto the bus.
bool can_send(const CanFrame& frame);
// True while the controller is bus-off (ESR1.FLTCONF = 1x) and once for a bus-off that began
// and ended since the previous call (ESR1.BOFFINT, cleared here), so a short one is not missed.
// Recovery is the controller's own: CTRL1.BOFFREC stays 0, so after 128 x 11 recessive bits
// it is error-active again; the caller sees that as can_bus_off() false and traffic again.
// Called once per tick before the tick's frames are queued: when a frame went unACKed since
// the previous call (ESR1.ACKERR), or the node is error passive or bus-off, the frames still
// pending in TX mailboxes are aborted (CODE = ABORT, MCR.AEN set): they are at least a tick
// old, and the fresh ones must not be dropped for want of a mailbox.
bool can_bus_off();
CanCounters can_counters();

}  // namespace mht::k64f
