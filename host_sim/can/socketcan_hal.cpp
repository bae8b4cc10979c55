// The host board over a CAN bus (hal/hal.hpp): mht_fw_host runs the firmware's App unchanged,
// and every input and output is a CAN frame.
//
// Lockstep: now_us() is tick x 10 ms; wait_for_tick() takes frames until the plant's tick
// marker (ImuAccel, sent last of a tick's sensor frames) has arrived, so the step runs exactly
// once per plant step. Real time: now_us() is the monotonic clock; wait_for_tick() takes
// frames until the next 10 ms boundary. Frames are stamped with now_us() at receipt (real time:
// less their age since the kernel received them) and handed to the App in order by can_receive().
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include "firmware/app/app_loop.hpp"
#include "firmware/app/board.hpp"
#include "firmware/can/can_catalogue.hpp"
#include "firmware/core/time_units.hpp"
#include "hal/hal.hpp"
#include "host_sim/can/fw_host.hpp"
#include "host_sim/flash_emulator/flash_emulator.hpp"

namespace mht::hostcan {

std::atomic<bool> g_fw_host_stop{false};

namespace {
FwHostConfig g_config;
int64_t g_tick = 0;
bool g_plant_gone = false;
bool g_tick_marker = false;  // an ImuAccel arrived since the last tick began
std::chrono::steady_clock::time_point g_start;
std::chrono::steady_clock::time_point g_deadline;

struct Received {
    can::CanFrame frame;
    uint32_t rx_us;
};
std::deque<Received> g_rx;                // taken from the bus, not yet handed to the App
std::vector<can::CanFrame> g_announcement;  // what the App sent before the first tick

// The robot's flash when --flash is given (lives as long as the process: the App keeps its
// FlashDevice for KeyProvision and ParamSave).
std::unique_ptr<sim::FlashEmulator> g_flash;
storage::FlashDevice g_flash_device{};

// The K64F's storage window (hal/k64f/ftfe_flash.hpp): key, two epoch banks, two parameter banks.
constexpr uint32_t kFlashSectors = 5;
constexpr uint32_t kFlashSectorsBeforeParams = 3;

CanBus& bus() {
    if (g_config.bus == nullptr) {
        std::fputs("mht_fw_host: internal error: HAL called with no CAN bus\n", stderr);
        std::exit(1);
    }
    return *g_config.bus;
}

void send_raw(const can::CanFrame& f) {
    if (!bus().send(f)) std::fprintf(stderr, "mht_fw_host: CAN send of 0x%03X failed\n", f.id);
}

// One frame from the bus (waiting up to timeout_ms), stamped and queued for the App.
bool take(int timeout_ms) {
    can::CanFrame f;
    if (!bus().receive(f, timeout_ms)) return false;
    if (f.id == can::can_id::ImuAccel) g_tick_marker = true;
    // Real time: stamped at the kernel's arrival time, as the K64F's FIFO would be drained in
    // order, so a stall of this process between a command and its tag does not age the pair
    // apart (the gate drops a command whose tag is 20 ms late). Lockstep: the tick's time.
    const uint32_t age = g_config.clock == Clock::Lockstep ? 0 : bus().last_frame_age_us();
    g_rx.push_back({f, hal::now_us() - age});
    return true;
}

// A flash file written before the parameter banks existed (3 sectors) is extended with erased
// sectors, so its key and epoch survive (the emulator would start a file of another size blank).
void extend_old_flash_file(const std::string& path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec || size != uintmax_t{kFlashSectorsBeforeParams} * storage::kSectorBytes) return;
    FILE* f = std::fopen(path.c_str(), "ab");
    if (f == nullptr) return;  // the emulator reports the problem when it opens the file
    for (uint32_t i = 0; i < (kFlashSectors - kFlashSectorsBeforeParams) * storage::kSectorBytes; ++i) {
        std::fputc(storage::kErasedByte, f);
    }
    std::fclose(f);
}

void open_flash() {
    try {
        extend_old_flash_file(g_config.flash_path);
        g_flash = std::make_unique<sim::FlashEmulator>(g_config.flash_path, kFlashSectors);
        g_flash_device = g_flash->device();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "mht_fw_host: --flash %s: %s\n", g_config.flash_path.c_str(), e.what());
        std::exit(2);
    }
}
}  // namespace

void install_fw_host(const FwHostConfig& config) { g_config = config; }

}  // namespace mht::hostcan

namespace mht {

using namespace mht::hostcan;

BoardConfig board_config() {
    BoardConfig c;
    c.report_every_tick = g_config.clock == Clock::Lockstep;
    c.announce_boot = true;  // a lockstep plant waits for it before its first tick
    c.provisioning = security::ProvisioningCondition{g_config.provision_strap};
    if (g_config.flash_path.empty()) {
        // No flash to keep an epoch in: a random one per boot, so a frame recorded in an
        // earlier run fails (with probability 1 - 2^-31) as it would after a K64F reboot.
        std::random_device rd;
        c.ram_key = true;
        c.key = g_config.key;
        c.epoch = (rd() & 0x7FFFFFFFu) | 1u;
    }
    return c;
}

void board_booted(const AppBootReport& r) {
    if (!r.flash) return;
    static const char* const key_status[] = {"present", "absent (unprovisioned: commands refused until provisioned)",
                                             "corrupt (provisioning needs the strap)"};
    std::fprintf(stderr, "mht_fw_host: flash %s: key %s, boot epoch %s%u\n", g_config.flash_path.c_str(),
                 key_status[static_cast<int>(r.auth.key)], r.auth.epoch.ok() ? "" : "NOT committed, ",
                 r.auth.epoch.epoch);
    static const char* const state[] = {"loaded", "the newest record failed validation, the older one loaded",
                                        "blank (never saved): defaults",
                                        "CORRUPT (no usable record): defaults, reported in ParamSaveResult",
                                        "none"};
    std::fprintf(stderr, "mht_fw_host: flash %s: parameters %s, sequence %u\n", g_config.flash_path.c_str(),
                 state[static_cast<int>(r.store)], r.params.sequence);
}

}  // namespace mht

namespace mht::hal {

using namespace mht::hostcan;

void init() {
    if (!g_config.flash_path.empty()) open_flash();
    g_start = std::chrono::steady_clock::now();
    g_deadline = g_start;
}

uint32_t now_us() {
    if (g_config.clock == Clock::Lockstep) return static_cast<uint32_t>(g_tick * kControlPeriodUs);
    const auto us = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - g_start);
    return static_cast<uint32_t>(us.count());
}

void wait_for_tick() {
    if (g_config.clock == Clock::Lockstep) {
        ++g_tick;
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(g_config.lockstep_idle_timeout_ms);
        while (!g_tick_marker) {
            if (g_fw_host_stop) return;
            if (take(100)) continue;
            if (g_tick == 1) {
                // The plant may not have been listening yet: say "I am here" again, and wait
                // for it as long as it takes (the harness stops us).
                for (const can::CanFrame& f : g_announcement) send_raw(f);
            } else if (std::chrono::steady_clock::now() > give_up) {
                g_plant_gone = true;
                return;
            }
        }
        g_tick_marker = false;
    } else {
        g_deadline += std::chrono::microseconds(kControlPeriodUs);
        for (;;) {
            const auto left = g_deadline - std::chrono::steady_clock::now();
            const int ms = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(left).count());
            if (left <= std::chrono::steady_clock::duration::zero() || g_fw_host_stop) break;
            if (!take(ms > 0 ? ms : 0) && ms <= 0) std::this_thread::sleep_until(g_deadline);
        }
        // Too late by more than a period (machine stalled): restart the schedule from now.
        if (std::chrono::steady_clock::now() - g_deadline > std::chrono::microseconds(kControlPeriodUs))
            g_deadline = std::chrono::steady_clock::now();
        ++g_tick;
        g_tick_marker = false;
    }
}

bool running() {
    if (g_fw_host_stop || g_plant_gone) return false;
    return g_config.max_ticks <= 0 || g_tick < g_config.max_ticks;
}

bool can_receive(can::CanFrame& frame, uint32_t& rx_us) {
    // Whatever arrives after the tick began (nothing in lockstep) belongs to this tick too.
    if (g_rx.empty() && !take(0)) return false;
    frame = g_rx.front().frame;
    rx_us = g_rx.front().rx_us;
    g_rx.pop_front();
    return true;
}

bool can_send(const can::CanFrame& frame) {
    if (g_tick == 0) g_announcement.push_back(frame);
    const bool ok = bus().send(frame);
    if (!ok) std::fprintf(stderr, "mht_fw_host: CAN send of 0x%03X failed\n", frame.id);
    return ok;
}

bool can_bus_off() { return bus().bus_off(); }
const storage::FlashDevice* flash() { return g_flash ? &g_flash_device : nullptr; }
void watchdog_refresh() {}
void indicate_mode(uint8_t) {}

}  // namespace mht::hal
