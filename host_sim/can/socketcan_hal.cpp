// The host firmware HAL (hal/hal.hpp) over a CAN bus: mht_fw_host runs the firmware's
// run_app() unchanged, and every input and output is a CAN frame through firmware/app/can_io.
//
// Lockstep: now_us() is tick x 10 ms; wait_for_tick() takes frames until the plant's tick
// marker (ImuAccel, sent last) has arrived, so the step runs exactly once per plant step.
// Real time: now_us() is the monotonic clock; wait_for_tick() takes frames until the next
// 10 ms boundary. In both, frames are stamped with now_us() at receipt.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <random>
#include <thread>

#include "firmware/app/app_loop.hpp"
#include "firmware/app/can_io.hpp"
#include "firmware/app/command_auth_boot.hpp"
#include "firmware/core/time_units.hpp"
#include "hal/hal.hpp"
#include "host_sim/can/fw_host.hpp"
#include "host_sim/flash_emulator/flash_emulator.hpp"

namespace mht::hostcan {

std::atomic<bool> g_fw_host_stop{false};

namespace {
FwHostConfig g_config;
CanIo g_io;
int64_t g_tick = 0;
bool g_plant_gone = false;
std::chrono::steady_clock::time_point g_start;
std::chrono::steady_clock::time_point g_deadline;
std::chrono::steady_clock::time_point g_step_start;

CanBus& bus() {
    if (g_config.bus == nullptr) {
        std::fputs("mht_fw_host: internal error: HAL called with no CAN bus\n", stderr);
        std::exit(1);
    }
    return *g_config.bus;
}

void send_all(const can::CanFrame* frames, int n) {
    for (int i = 0; i < n; ++i) {
        if (!bus().send(frames[i])) std::fprintf(stderr, "mht_fw_host: CAN send of 0x%03X failed\n", frames[i].id);
    }
}

// "I am listening", and what a console needs to sign for this boot.
void say_hello() {
    can::CanFrame hello[2];
    g_io.make_boot_status(hello[0]);
    g_io.make_auth_session(hello[1]);
    send_all(hello, 2);
}

// The robot's flash when --flash is given (lives as long as the process: CanIo keeps its
// FlashDevice for KeyProvision frames).
std::unique_ptr<sim::FlashEmulator> g_flash;

// The K64F's storage window (hal/k64f/ftfe_flash.hpp): key, two epoch banks, two parameter banks.
constexpr uint32_t kFlashSectors = 5;
constexpr uint32_t kFlashSectorsBeforeParams = 3;
constexpr storage::ParamStoreLayout kParamLayout{{3, 4}};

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

void boot_params() {
    static const char* const state[] = {"loaded", "the newest record failed validation, the older one loaded",
                                        "blank (never saved): defaults",
                                        "CORRUPT (no usable bank): defaults, reported in ParamSaveResult",
                                        "none"};
    const storage::ParamLoadReport r = g_io.boot_param_store(g_flash->device(), kParamLayout, app_control_step());
    std::fprintf(stderr, "mht_fw_host: flash %s: parameters %s, sequence %u\n", g_config.flash_path.c_str(),
                 state[static_cast<int>(g_io.param_store_state())], r.sequence);
}

void boot_auth() {
    if (g_config.flash_path.empty()) {
        // No flash to keep an epoch in: a random one per boot, so a frame recorded in an
        // earlier run fails (with probability 1 - 2^-31) as it would after a K64F reboot.
        std::random_device rd;
        const uint32_t epoch = (rd() & 0x7FFFFFFFu) | 1u;
        g_io.set_auth_key(g_config.key, epoch);
        return;
    }
    try {
        extend_old_flash_file(g_config.flash_path);
        g_flash = std::make_unique<sim::FlashEmulator>(g_config.flash_path, kFlashSectors);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "mht_fw_host: --flash %s: %s\n", g_config.flash_path.c_str(), e.what());
        std::exit(2);
    }
    const CommandAuthStore store{g_flash->device(), 0, {1, 2}};
    const CommandAuthBoot boot = boot_command_auth(g_io, store, {g_config.provision_strap});
    static const char* const key_status[] = {"present", "absent (unprovisioned: commands refused until provisioned)",
                                             "corrupt (treated as absent)"};
    std::fprintf(stderr, "mht_fw_host: flash %s: key %s, boot epoch %s%u\n", g_config.flash_path.c_str(),
                 key_status[static_cast<int>(boot.key)], boot.epoch.ok() ? "" : "NOT committed, ",
                 boot.epoch.epoch);
    boot_params();
}
}  // namespace

void install_fw_host(const FwHostConfig& config) { g_config = config; }

}  // namespace mht::hostcan

namespace mht::hal {

using namespace mht::hostcan;

void init() {
    g_io.use_posture_default(app_control_step().params().posture_default);
    g_io.set_report_every_tick(g_config.clock == Clock::Lockstep);
    boot_auth();
    g_start = std::chrono::steady_clock::now();
    g_deadline = g_start;
    // "I am listening": a lockstep plant waits for this before its first tick.
    say_hello();
}

uint32_t now_us() {
    if (g_config.clock == Clock::Lockstep) return static_cast<uint32_t>(g_tick * kControlPeriodUs);
    const auto us = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - g_start);
    return static_cast<uint32_t>(us.count());
}

void wait_for_tick() {
    can::CanFrame f;
    if (g_config.clock == Clock::Lockstep) {
        ++g_tick;
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(g_config.lockstep_idle_timeout_ms);
        while (!g_io.take_tick_marker()) {
            if (g_fw_host_stop) return;
            if (bus().receive(f, 100)) {
                g_io.receive(f, now_us());
            } else if (g_tick == 1) {
                // The plant may not have been listening yet: say "I am here" again, and wait
                // for it as long as it takes (the harness stops us).
                say_hello();
            } else if (std::chrono::steady_clock::now() > give_up) {
                g_plant_gone = true;
                return;
            }
        }
    } else {
        g_deadline += std::chrono::microseconds(kControlPeriodUs);
        for (;;) {
            const auto left = g_deadline - std::chrono::steady_clock::now();
            const int ms = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(left).count());
            if (left <= std::chrono::steady_clock::duration::zero() || g_fw_host_stop) break;
            if (bus().receive(f, ms > 0 ? ms : 0)) g_io.receive(f, now_us());
            else if (ms <= 0) std::this_thread::sleep_until(g_deadline);
        }
        // Too late by more than a period (machine stalled): restart the schedule from now.
        if (std::chrono::steady_clock::now() - g_deadline > std::chrono::microseconds(kControlPeriodUs))
            g_deadline = std::chrono::steady_clock::now();
        ++g_tick;
    }
    g_step_start = std::chrono::steady_clock::now();
}

bool running() {
    if (g_fw_host_stop || g_plant_gone) return false;
    return g_config.max_ticks <= 0 || g_tick < g_config.max_ticks;
}

void read_inputs(StepInputs<Q16>& inputs) {
    // Whatever arrived after the tick began (nothing in lockstep) belongs to this tick too.
    can::CanFrame f;
    while (bus().receive(f, 0)) g_io.receive(f, now_us());
    // After receive(): error frames and traffic of this tick have updated the bus state.
    g_io.set_bus_off(bus().bus_off(), now_us());
    g_io.serve_params(app_control_step());
    g_io.fill_inputs(inputs, now_us());
}

void write_outputs(const StepOutputs<Q16>& outputs) {
    const auto loop = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - g_step_start);
    can::CanFrame frames[CanIo::kMaxTxFrames];
    const int n = g_io.make_frames(outputs, static_cast<uint32_t>(loop.count()), frames, CanIo::kMaxTxFrames);
    send_all(frames, n);
}

void watchdog_refresh() {}
void indicate_mode(Mode) {}

}  // namespace mht::hal
