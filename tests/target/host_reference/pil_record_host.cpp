// Records a closed-loop in-process run for PIL: the simulator (plant, sensors, scenario) and
// the firmware's run_app(), exactly as mht_sim runs them, with every tick's control-step
// inputs and outputs written to two files. The QEMU replay of INPUTS must reproduce OUTPUTS.
// With RX.bin TX.bin also the CAN path (tests/target/pil/can_log.hpp): every frame the App
// received and sent, for the QEMU replay of the App itself.
// Usage: pil_record_host SCENARIO.json INPUTS.bin OUTPUTS.bin [SEED [RX.bin TX.bin]]
//                        [--controller paper|enhanced] [--fault SPEC]... [--duration S]
// The options mean what they mean to mht_sim (the controller is sent with the setpoints and
// recorded in the input words; SPEC as in README "Faults"; S the manoeuvre after the set-up).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "firmware/app/app_loop.hpp"
#include "host_sim/faults/fault_spec_parser.hpp"
#include "host_sim/plant/calibration.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/sim_session.hpp"
#include "tests/target/host_reference/recording_hal.hpp"

namespace {

constexpr const char* kUsage =
    "usage: pil_record_host SCENARIO.json INPUTS.bin OUTPUTS.bin [SEED [RX.bin TX.bin]]\n"
    "                       [--controller paper|enhanced] [--fault SPEC]... [--duration S]\n";

struct RecordOptions {
    std::vector<const char*> positional;
    std::string controller = "paper";
    std::vector<std::string> faults;
    double duration_s = -1.0;  // < 0: the scenario's own
};

// Exit status 2 with a message naming the bad argument.
[[noreturn]] void bad_argument(const std::string& what) {
    std::fprintf(stderr, "pil_record_host: %s\n%s", what.c_str(), kUsage);
    std::exit(2);
}

RecordOptions parse_options(int argc, char** argv) {
    RecordOptions o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--controller" || a == "--fault" || a == "--duration") {
            if (i + 1 >= argc) bad_argument(a + " needs a value");
            const std::string v = argv[++i];
            if (a == "--controller") {
                if (v != "paper" && v != "enhanced") bad_argument("--controller: '" + v + "' is not paper|enhanced");
                o.controller = v;
            } else if (a == "--fault") {
                o.faults.push_back(v);
            } else {
                char* end = nullptr;
                o.duration_s = std::strtod(v.c_str(), &end);
                if (end == v.c_str() || *end != '\0' || !(o.duration_s > 0.0)) {
                    bad_argument("--duration: '" + v + "' is not a positive number of seconds");
                }
            }
        } else if (a.rfind("--", 0) == 0) {
            bad_argument("unknown option " + a);
        } else {
            o.positional.push_back(argv[i]);
        }
    }
    const size_t n = o.positional.size();
    if (n < 3 || n > 6 || n == 5) bad_argument("wrong number of arguments");
    return o;
}

}  // namespace

int main(int argc, char** argv) {
    const RecordOptions options = parse_options(argc, argv);
    std::vector<const char*> args{argv[0]};  // args[1] = SCENARIO.json, ... as positional
    args.insert(args.end(), options.positional.begin(), options.positional.end());
    argc = static_cast<int>(args.size());
    try {
        using namespace mht::sim;
        Scenario scenario = load_scenario_file(args[1]);
        if (options.duration_s > 0.0) scenario.duration_s = options.duration_s;
        const uint64_t seed = argc >= 5 ? std::strtoull(args[4], nullptr, 10) : 1u;
        SimConfig config{scenario, *calibration_by_name("physical"), seed};
        config.controller = options.controller == "enhanced" ? mht::ControllerKind::Enhanced
                                                              : mht::ControllerKind::Paper;
        try {
            config.faults = parse_fault_specs(options.faults);
        } catch (const FaultSpecError& e) {
            bad_argument(std::string("--fault: ") + e.what());
        }
        SimSession session(config);
        std::FILE* inputs = std::fopen(args[2], "wb");
        std::FILE* outputs = std::fopen(args[3], "wb");
        if (inputs == nullptr || outputs == nullptr) {
            std::fprintf(stderr, "pil_record_host: cannot create %s or %s\n", args[2], args[3]);
            return 2;
        }
        mht::pil::start_recording(inputs, outputs);
        std::FILE* rx = argc == 7 ? std::fopen(args[5], "wb") : nullptr;
        std::FILE* tx = argc == 7 ? std::fopen(args[6], "wb") : nullptr;
        if (argc == 7 && (rx == nullptr || tx == nullptr)) {
            std::fprintf(stderr, "pil_record_host: cannot create %s or %s\n", args[5], args[6]);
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
        std::string faults;
        for (const std::string& f : options.faults) faults += " fault " + f;
        std::printf("recorded %u ticks of %s (seed %llu, controller %s%s)\n",
                    static_cast<unsigned>(mht::pil::ticks_recorded()), scenario.name.c_str(),
                    static_cast<unsigned long long>(seed), options.controller.c_str(), faults.c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pil_record_host: %s\n", e.what());
        return 1;
    }
    return 0;
}
