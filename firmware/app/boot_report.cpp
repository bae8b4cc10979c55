#include "firmware/app/boot_report.hpp"

namespace mht {

namespace {
can::KeyState key_state(const CommandAuthBoot& auth) {
    if (auth.development_key_refused) return can::KeyState::DevelopmentRefused;
    switch (auth.key) {
        case security::KeyStatus::Present:
            return can::KeyState::Present;
        case security::KeyStatus::Corrupt:
            return can::KeyState::Corrupt;
        case security::KeyStatus::Absent:
            break;
    }
    return can::KeyState::Absent;
}
}  // namespace

can::FirmwareBootReportMsg make_boot_report(const BootReset& reset, const CommandAuthBoot& auth,
                                            bool provision_strap) {
    can::FirmwareBootReportMsg m;
    m.reset_reason = reset.reason;
    m.key_state = key_state(auth);
    m.provision_strap = provision_strap;
    const uint32_t fp = auth.key == security::KeyStatus::Present ? auth.fingerprint : 0u;
    m.key_fingerprint = static_cast<int32_t>(fp);  // the u32 bit pattern (catalogue: signed)
    const bool fault = reset.reason == can::ResetReason::Nmi || reset.reason == can::ResetReason::HardFault;
    m.fault_pc = fault ? (reset.fault_pc & 0xFFFFFFu) : 0u;
    return m;
}

}  // namespace mht
