// Configuration of the host firmware HAL (socketcan_hal.cpp): the bus it talks on and its
// clock. Set by mht_fw_host's main() before run_app().
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "firmware/security/siphash.hpp"
#include "host_sim/can/can_bus.hpp"
#include "host_sim/can/command_key.hpp"

namespace mht::hostcan {

enum class Clock {
    Lockstep,  // a tick begins when the plant's sensor frames of the tick have arrived
    RealTime,  // a tick begins every 10 ms of the wall clock
};

struct FwHostConfig {
    CanBus* bus = nullptr;
    Clock clock = Clock::Lockstep;
    // Lockstep: give up (running() false) after this long without the plant's tick.
    int lockstep_idle_timeout_ms = 5000;
    // 0 = forever; else running() turns false after this many ticks.
    int64_t max_ticks = 0;
    // Authenticated commands. flash_path empty: the firmware is keyed with `key` and a random
    // boot epoch (a RAM-provisioned robot). Otherwise the file is the robot's flash (a
    // FlashEmulator: key sector 0, boot-epoch banks 1 and 2, parameter banks 3 and 4) and the firmware boots as the
    // K64F would: key from the record (none: unprovisioned), epoch advanced and committed;
    // KeyProvision frames write the key there, refused over an existing one unless
    // provision_strap (the PROVISION jumper) is set.
    security::SipHashKey key = kDevelopmentKey;
    std::string flash_path;
    bool provision_strap = false;
};

void install_fw_host(const FwHostConfig& config);
// Set from a signal handler: running() turns false at the next tick.
extern std::atomic<bool> g_fw_host_stop;

}  // namespace mht::hostcan
