// SocketCAN raw socket on one interface (vcan0, can0 ...), non-blocking, classic frames only.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "host_sim/can/can_bus.hpp"

namespace mht::hostcan {

struct CanError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class SocketCanBus final : public CanBus {
public:
    // Throws CanError naming the interface when it does not exist or cannot be bound.
    explicit SocketCanBus(const std::string& iface);
    ~SocketCanBus() override;
    SocketCanBus(const SocketCanBus&) = delete;
    SocketCanBus& operator=(const SocketCanBus&) = delete;

    bool send(const can::CanFrame& frame) override;
    bool receive(can::CanFrame& frame, int timeout_ms) override;
    // From the kernel's error frames (CAN_ERR_BUSOFF sets it, CAN_ERR_RESTARTED clears it)
    // and from traffic: any data frame received means the controller is back on the bus
    // (automatic restart, `ip link set can0 type can restart-ms N`, reports no error frame).
    bool bus_off() const override { return bus_off_; }
    // From SIOCGSTAMP after each read: now less the kernel's receive stamp (both CLOCK_REALTIME).
    uint32_t last_frame_age_us() const override { return last_age_us_; }
    const std::string& iface() const { return iface_; }
    uint32_t bus_off_events() const { return bus_off_events_; }

private:
    std::string iface_;
    int fd_ = -1;
    bool bus_off_ = false;
    uint32_t bus_off_events_ = 0;
    uint32_t last_age_us_ = 0;
};

}  // namespace mht::hostcan
