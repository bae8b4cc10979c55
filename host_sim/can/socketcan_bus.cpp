#include "host_sim/can/socketcan_bus.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <linux/sockios.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <sys/time.h>

#include <cerrno>
#include <cstring>
#include <ctime>

namespace mht::hostcan {

namespace {
// How long ago the kernel received the frame just read (SIOCGSTAMP, CLOCK_REALTIME); 0 when the
// stamp is not available or lies in the future (a clock step).
uint32_t receive_age_us(int fd) {
    timeval stamp{};
    if (::ioctl(fd, SIOCGSTAMP, &stamp) < 0) return 0;
    timespec now{};
    ::clock_gettime(CLOCK_REALTIME, &now);
    const int64_t age = (int64_t{now.tv_sec} - stamp.tv_sec) * 1000000 + (now.tv_nsec / 1000 - stamp.tv_usec);
    return age > 0 && age < int64_t{1000000000} ? static_cast<uint32_t>(age) : 0;
}
}  // namespace

SocketCanBus::SocketCanBus(const std::string& iface) : iface_(iface) {
    fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
    if (fd_ < 0) throw CanError("CAN socket: " + std::string(std::strerror(errno)) + " (no SocketCAN in this kernel?)");
    ifreq ifr{};
    std::strncpy(ifr.ifr_name, iface.c_str(), IFNAMSIZ - 1);
    if (::ioctl(fd_, SIOCGIFINDEX, &ifr) < 0) {
        ::close(fd_);
        throw CanError("CAN interface " + iface + ": " + std::strerror(errno));
    }
    // Standard 11-bit data frames only: extended and remote frames never reach the codec.
    can_filter filter{};
    filter.can_id = 0;
    filter.can_mask = CAN_EFF_FLAG | CAN_RTR_FLAG;
    ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, &filter, sizeof filter);
    // Error frames for bus-off and its end only (vcan never sends any; a real controller
    // does, via the kernel's CAN error state machine).
    const can_err_mask_t errors = CAN_ERR_BUSOFF | CAN_ERR_RESTARTED;
    ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors);
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
        ::close(fd_);
        throw CanError("CAN interface " + iface + ": bind: " + std::strerror(errno));
    }
}

SocketCanBus::~SocketCanBus() {
    if (fd_ >= 0) ::close(fd_);
}

bool SocketCanBus::send(const can::CanFrame& frame) {
    // Bus-off: the kernel queue does not drain, so waiting for room would stall the caller.
    if (bus_off_) return false;
    can_frame f{};
    f.can_id = frame.id & CAN_SFF_MASK;
    f.can_dlc = frame.dlc > 8 ? 8 : frame.dlc;
    std::memcpy(f.data, frame.data, 8);
    for (int attempt = 0; attempt < 200; ++attempt) {
        if (::write(fd_, &f, sizeof f) == static_cast<ssize_t>(sizeof f)) return true;
        if (errno != EAGAIN && errno != ENOBUFS) return false;
        // The queue is full (a real bus slower than us): wait for room, at most ~200 ms.
        pollfd p{fd_, POLLOUT, 0};
        ::poll(&p, 1, 1);
    }
    return false;
}

bool SocketCanBus::receive(can::CanFrame& frame, int timeout_ms) {
    for (;;) {
        can_frame f{};
        const ssize_t n = ::read(fd_, &f, sizeof f);
        if (n == static_cast<ssize_t>(sizeof f) && (f.can_id & CAN_ERR_FLAG) != 0) {
            if ((f.can_id & CAN_ERR_BUSOFF) != 0) {
                if (!bus_off_) ++bus_off_events_;
                bus_off_ = true;
            }
            if ((f.can_id & CAN_ERR_RESTARTED) != 0) bus_off_ = false;
            continue;
        }
        if (n == static_cast<ssize_t>(sizeof f)) {
            bus_off_ = false;  // traffic: the controller is back on the bus
            last_age_us_ = receive_age_us(fd_);
            frame.id = f.can_id & CAN_SFF_MASK;
            frame.dlc = f.can_dlc;
            std::memcpy(frame.data, f.data, 8);
            return true;
        }
        if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return false;
        if (timeout_ms == 0) return false;
        pollfd p{fd_, POLLIN, 0};
        const int r = ::poll(&p, 1, timeout_ms);
        if (r <= 0) return false;  // timeout, or a signal (the caller checks why)
    }
}

}  // namespace mht::hostcan
