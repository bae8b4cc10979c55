// Records a closed-loop in-process run for PIL: the simulator (plant, sensors, scenario) and
// the firmware's run_app(), exactly as mht_sim runs them, with every tick's control-step
// inputs and outputs written to two files. The QEMU replay of INPUTS must reproduce OUTPUTS.
// With RX.bin TX.bin also the CAN path (tests/target/pil/can_log.hpp): every frame the App
// received and sent, for the QEMU replay of the App itself.
// Usage: pil_record_host SCENARIO.json INPUTS.bin OUTPUTS.bin [SEED [RX.bin TX.bin]]
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "firmware/app/app_loop.hpp"
#include "host_sim/plant/calibration.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/sim_session.hpp"
#include "tests/target/host_reference/recording_hal.hpp"

int main(int argc, char** argv) {
    if (argc < 4 || argc > 7 || argc == 6) {
        std::fputs("usage: pil_record_host SCENARIO.json INPUTS.bin OUTPUTS.bin [SEED [RX.bin TX.bin]]\n", stderr);
        return 2;
    }
    try {
        using namespace mht::sim;
        const Scenario scenario = load_scenario_file(argv[1]);
        const uint64_t seed = argc >= 5 ? std::strtoull(argv[4], nullptr, 10) : 1u;
        SimConfig config{scenario, *calibration_by_name("physical"), seed};
        SimSession session(config);
        std::FILE* inputs = std::fopen(argv[2], "wb");
        std::FILE* outputs = std::fopen(argv[3], "wb");
        if (inputs == nullptr || outputs == nullptr) {
            std::fprintf(stderr, "pil_record_host: cannot create %s or %s\n", argv[2], argv[3]);
            return 2;
        }
        mht::pil::start_recording(inputs, outputs);
        std::FILE* rx = argc == 7 ? std::fopen(argv[5], "wb") : nullptr;
        std::FILE* tx = argc == 7 ? std::fopen(argv[6], "wb") : nullptr;
        if (argc == 7 && (rx == nullptr || tx == nullptr)) {
            std::fprintf(stderr, "pil_record_host: cannot create %s or %s\n", argv[5], argv[6]);
            return 2;
        }
        if (argc == 7) mht::pil::record_can(rx, tx);
        install_session(&session);
        mht::run_app();
        install_session(nullptr);
        if (std::fclose(inputs) != 0 || std::fclose(outputs) != 0 ||
            (rx != nullptr && std::fclose(rx) != 0) || (tx != nullptr && std::fclose(tx) != 0)) {
            std::fputs("pil_record_host: write error\n", stderr);
            return 1;
        }
        std::printf("recorded %u ticks of %s (seed %llu)\n",
                    static_cast<unsigned>(mht::pil::ticks_recorded()), scenario.name.c_str(),
                    static_cast<unsigned long long>(seed));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pil_record_host: %s\n", e.what());
        return 1;
    }
    return 0;
}
