#include "hal/k64f/boot_reset.hpp"

#include "hal/k64f/k64f_registers.hpp"

namespace mht::k64f {

BootReset boot_reset(uint8_t srs0, uint8_t srs1, const runtime::FaultRecord& fault) {
    BootReset r;
    using can::ResetReason;
    if ((srs0 & kRcmSrs0Por) != 0) {
        r.reason = ResetReason::PowerOn;
    } else if (fault.kind != runtime::FaultKind::None) {
        r.reason = fault.kind == runtime::FaultKind::Nmi ? ResetReason::Nmi : ResetReason::HardFault;
        r.fault_pc = fault.pc;
    } else if ((srs1 & kRcmSrs1Lockup) != 0) {
        r.reason = ResetReason::Lockup;
    } else if ((srs0 & kRcmSrs0Wdog) != 0) {
        r.reason = ResetReason::Watchdog;
    } else if ((srs1 & kRcmSrs1Sw) != 0) {
        r.reason = ResetReason::Software;
    } else if ((srs0 & kRcmSrs0Pin) != 0) {
        r.reason = ResetReason::Pin;
    } else {
        r.reason = ResetReason::Other;
    }
    return r;
}

}  // namespace mht::k64f
