// What a board tells the App at boot beyond its peripherals (hal/hal.hpp), and what the App
// tells it back. Each board defines both functions, chosen at link time like the HAL.
#pragma once

#include <cstdint>

#include "firmware/app/command_auth_boot.hpp"
#include "firmware/security/key_provisioning.hpp"
#include "firmware/security/siphash.hpp"
#include "firmware/params/param_store.hpp"

namespace mht {

struct BoardConfig {
    // Without flash (hal::flash() == nullptr) the command gate is keyed with this key for this
    // boot's epoch when ram_key is set (a RAM-provisioned robot); otherwise nothing is
    // authenticated. With flash the key and epoch come from it (command_auth_boot.hpp).
    bool ram_key = false;
    security::SipHashKey key{};
    uint32_t epoch = 0;
    // KeyProvision over an existing key (the PROVISION strap).
    security::ProvisioningCondition provisioning{false};
    // Every report every tick (lockstep HIL: the plant records mode and telemetry per tick).
    bool report_every_tick = false;
    // Send FirmwareStatus (IDLE) and FirmwareAuthSession at boot: "I am listening", and what
    // a console needs to sign for this boot (host boards; a lockstep plant waits for it).
    bool announce_boot = false;
};

// How the boot went (also reported on CAN), for the board to log or keep for a debugger.
struct AppBootReport {
    bool flash = false;  // the board has a storage window
    CommandAuthBoot auth{};
    storage::ParamLoadReport params{};
    can::ParamStoreState store = can::ParamStoreState::NoStore;
};

BoardConfig board_config();
void board_booted(const AppBootReport& report);

}  // namespace mht
