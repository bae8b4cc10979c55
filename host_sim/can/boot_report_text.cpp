#include "host_sim/can/boot_report_text.hpp"

#include <cstdint>
#include <cstdio>

namespace mht::hostcan {

const char* reset_reason_text(can::ResetReason r) {
    switch (r) {
        case can::ResetReason::PowerOn:
            return "power-on (or none known)";
        case can::ResetReason::Pin:
            return "reset pin (button)";
        case can::ResetReason::Watchdog:
            return "watchdog";
        case can::ResetReason::Lockup:
            return "lockup (a fault inside a fault handler: a stack overflow?)";
        case can::ResetReason::Software:
            return "software";
        case can::ResetReason::Nmi:
            return "NMI";
        case can::ResetReason::HardFault:
            return "hard fault";
        case can::ResetReason::Other:
            return "other";
    }
    return "unknown";
}

const char* key_state_text(can::KeyState s) {
    switch (s) {
        case can::KeyState::Absent:
            return "absent (never provisioned: authenticated commands refused)";
        case can::KeyState::Present:
            return "present";
        case can::KeyState::Corrupt:
            return "CORRUPT (provisioning needs the strap)";
        case can::KeyState::DevelopmentRefused:
            return "development key REFUSED on this board (provision a key)";
    }
    return "unknown";
}

std::string boot_report_line(const can::FirmwareBootReportMsg& m) {
    char b[256];
    std::string line = std::string("last reset: ") + reset_reason_text(m.reset_reason);
    // Only the fault handlers record where (the catalogue: else 0).
    if (m.reset_reason == can::ResetReason::Nmi || m.reset_reason == can::ResetReason::HardFault) {
        std::snprintf(b, sizeof b, " at pc 0x%06X", m.fault_pc);
        line += b;
    }
    line += std::string(" | key: ") + key_state_text(m.key_state);
    if (m.key_state == can::KeyState::Present || m.key_state == can::KeyState::DevelopmentRefused) {
        std::snprintf(b, sizeof b, ", fingerprint 0x%08X", static_cast<uint32_t>(m.key_fingerprint));
        line += b;
    }
    line += m.provision_strap ? " | provision strap: set" : " | provision strap: not set";
    return line;
}

}  // namespace mht::hostcan
