// A CAN bus as host programs see it: send a frame, receive one with a timeout. Implemented by
// SocketCAN (socketcan_bus.hpp, vcan0 or a USB adapter) and by an in-memory pair of queues
// (memory_bus.hpp) for the in-process run, so both move the same frames through the same codec.
#pragma once

#include <cstdint>

#include "firmware/can/can_frame.hpp"

namespace mht::hostcan {

class CanBus {
public:
    virtual ~CanBus() = default;
    // False when the frame could not be queued (interface down, buffer full).
    virtual bool send(const can::CanFrame& frame) = 0;
    // Waits up to timeout_ms (0: just poll, < 0: forever) for a frame; false on timeout or when
    // interrupted by a signal.
    virtual bool receive(can::CanFrame& frame, int timeout_ms) = 0;
    // The controller's bus-off state as last seen by receive() (a bus without error
    // reporting is never off).
    virtual bool bus_off() const { return false; }
    // How long before the last receive() returned its frame that frame reached the host (the
    // kernel's receive stamp for SocketCAN), so a reader that stalls between two frames still
    // sees the time between their arrivals; 0 where frames carry no stamp.
    virtual uint32_t last_frame_age_us() const { return 0; }
};

}  // namespace mht::hostcan
