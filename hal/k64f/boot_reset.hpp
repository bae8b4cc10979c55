// Why the K64F reset: the reset controller's status (RCM SRS0/SRS1, read once at boot) and
// the fault handlers' record (toolchain/fault_record.hpp), as FirmwareBootReport's
// reset_reason. Power-on wins (RAM, and so the record, is garbage then); a valid record
// names the fault behind a software reset; then lockup, watchdog, software, pin.
#pragma once

#include <cstdint>

#include "firmware/app/boot_report.hpp"
#include "toolchain/fault_record.hpp"

namespace mht::k64f {

BootReset boot_reset(uint8_t srs0, uint8_t srs1, const runtime::FaultRecord& fault);

}  // namespace mht::k64f
