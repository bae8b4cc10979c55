// mht_fw_host: the firmware app (run_app(), the Q16 control step) on the host, on a CAN
// interface, as the K64F would be on the robot's bus.
//
//   mht_fw_host --can IFACE [--clock lockstep|realtime] [--ticks N] [--idle-timeout S]
//               [--key FILE | --flash FILE [--provision-strap]]
// Command key (host_sim/can/README.md): --key FILE (default: the development key) with a
// random boot epoch, or --flash FILE, the robot's emulated flash, booted as the K64F does
// (key record, committed boot epoch, KeyProvision frames written there; the parameters saved by
// ParamSave loaded before the first tick).
// Ends on SIGINT/SIGTERM, after N ticks, or (lockstep) when the plant has been silent for
// --idle-timeout seconds. Exit status: 0, 2 on bad input (no such interface, bad key file),
// 1 internal.
#include <csignal>
#include <iostream>
#include <memory>

#include "firmware/app/app_loop.hpp"
#include "host_sim/can/fw_host.hpp"
#include "host_sim/can/socketcan_bus.hpp"
#include "host_sim/cli/front_door.hpp"
#include "host_sim/cli/option_checks.hpp"

namespace {
void on_signal(int) { mht::hostcan::g_fw_host_stop = true; }
}  // namespace

int main(int argc, char** argv) {
    using namespace mht::hostcan;
    mht::cli::FrontDoor door("mht_fw_host", "mht_fw_host: the MHT firmware on the host, on a CAN interface");
    CLI::App& app = door.app();
    std::string iface, clock = "lockstep";
    int64_t ticks = 0;
    double idle_s = 5.0;
    std::string key_file, flash_file;
    bool strap = false;
    app.add_option("--can", iface, "CAN interface (vcan0, can0 ...)")->required();
    app.add_option("--clock", clock, "lockstep (the plant's tick frames) | realtime (10 ms wall clock)")
        ->check(CLI::IsMember({"lockstep", "realtime"}));
    app.add_option("--ticks", ticks, "stop after N control ticks of 10 ms (0 = never)")->check(mht::cli::unsigned_integer());
    app.add_option("--idle-timeout", idle_s, "lockstep: stop when the plant has been silent this long, s")
        ->check(mht::cli::finite_in(0.01, 86400.0, "s"));
    auto* key_opt = app.add_option("--key", key_file, "command key file, 32 hex digits (default: the development key)");
    app.add_option("--flash", flash_file, "the robot's flash image (created blank): key record, boot epoch, saved parameters")
        ->excludes(key_opt);
    app.add_flag("--provision-strap", strap, "with --flash: the PROVISION jumper is set (a key may be replaced)");
    return door.run(argc, argv, [&] {
        FwHostConfig config;
        try {
            config.key = key_or_development(key_file);
        } catch (const KeyFileError& e) {
            throw mht::cli::BadInput(std::string("--key ") + e.what());
        }
        std::unique_ptr<SocketCanBus> bus;
        try {
            bus = std::make_unique<SocketCanBus>(iface);
        } catch (const CanError& e) {
            throw mht::cli::BadInput(std::string("--can: ") + e.what());
        }
        config.bus = bus.get();
        config.clock = clock == "realtime" ? Clock::RealTime : Clock::Lockstep;
        config.lockstep_idle_timeout_ms = static_cast<int>(idle_s * 1000.0);
        config.max_ticks = ticks;
        config.flash_path = flash_file;
        config.provision_strap = strap;
        install_fw_host(config);
        struct sigaction sa{};
        sa.sa_handler = on_signal;  // no SA_RESTART: a blocked poll() returns at once
        sigaction(SIGINT, &sa, nullptr);
        sigaction(SIGTERM, &sa, nullptr);
        mht::run_app();
        return 0;
    });
}
