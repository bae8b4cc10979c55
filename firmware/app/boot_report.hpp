// FirmwareBootReport (0x408, every 1 s on a board with flash): how this boot began (the last
// reset's reason, toolchain/fault_record.hpp and the board's reset controller) and which
// command key the robot runs with (state and fingerprint, never the key), so an operator sees
// a fault reset and can check the key they provisioned. Values as of the boot.
#pragma once

#include <cstdint>

#include "firmware/app/command_auth_boot.hpp"
#include "firmware/can/can_catalogue.hpp"

namespace mht {

// What the board knows about the reset that started this boot.
struct BootReset {
    can::ResetReason reason = can::ResetReason::PowerOn;
    uint32_t fault_pc = 0;  // Nmi/HardFault: the faulting instruction
};

can::FirmwareBootReportMsg make_boot_report(const BootReset& reset, const CommandAuthBoot& auth,
                                            bool provision_strap);

}  // namespace mht
