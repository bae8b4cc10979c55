// mht_plant: the plant and sensors of mht_sim as CAN nodes (joint drivers, IMU, vision
// computer, scripted operator), closed over a CAN interface around the firmware (mht_fw_host
// or a real K64F). Writes DIR/timeseries.csv and DIR/metrics.json as mht_sim does, and every
// frame on the bus to DIR/can.log in candump -L format.
//
//   mht_plant --can IFACE --scenario NAME|FILE.json [mht_sim's options]
//             [--clock lockstep|realtime] [--log FILE] [--operator-silent-after S]
//             [--firmware-timeout S] [--key FILE]
// --key FILE: the robot's command key (default: the development key); the scripted operator
//   signs its setpoints and mode requests with it for the epoch the firmware reports, and the
//   plant waits (--firmware-timeout) for that FirmwareAuthSession frame before its first tick.
// --plant kinematic|mujoco builds the plant as mht_sim does (host_sim/mujoco/plant_selection.hpp).
// --fault SPEC as mht_sim (host_sim/faults/); imu-dropout, frame-loss and bus-off need
//   --clock realtime. bus-off: vcan has no bus-off state, so the plant stops sending and
//   ignores what it receives for D (the firmware's controller is not told).
// lockstep: each tick the plant sends its sensor frames, then waits for the firmware's four
//   voltage frames before it steps (deterministic, as fast as both processes go);
//   log times are simulated time.
// realtime: the plant steps every 10 ms of the wall clock with the voltages it has (a real
//   MCU on can0); log times are wall time since the start.
// Exit status: 0 success (also after SIGINT/SIGTERM: metrics.json says "interrupted": true),
// 2 bad input, 1 a failed write, a firmware that stopped answering or an internal error.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include "firmware/core/time_units.hpp"
#include "host_sim/can/candump_log.hpp"
#include "host_sim/can/plant_node.hpp"
#include "host_sim/can/socketcan_bus.hpp"
#include "host_sim/cli/front_door.hpp"
#include "host_sim/cli/progress.hpp"
#include "host_sim/cli/stop_signals.hpp"
#include "host_sim/faults/frame_loss.hpp"
#include "host_sim/mujoco/plant_selection.hpp"
#include "host_sim/scenario/input_error.hpp"
#include "host_sim/app/run_options.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/metrics.hpp"
#include "host_sim/sim/run_output_writer.hpp"
#include "host_sim/sim/sim_session.hpp"

namespace {

// The four legs' JointVoltageCmd verdicts together (plant_node.hpp).
mht::security::FrameAuthCounts voltage_counts(const mht::hostcan::PlantNode& node) {
    mht::security::FrameAuthCounts sum;
    for (int leg = 0; leg < mht::kLegCount; ++leg) {
        const mht::security::FrameAuthCounts& c = node.voltage_auth_counts(leg);
        sum.accepted += c.accepted;
        sum.no_key += c.no_key;
        sum.not_synced += c.not_synced;
        sum.forged += c.forged;
        sum.replayed += c.replayed;
    }
    return sum;
}


using namespace mht;
using namespace mht::sim;
using namespace mht::hostcan;
using Clock = std::chrono::steady_clock;

// mht_sim's options (run_options.hpp) plus the bus, the clock and the HIL-only knobs.
struct Options : RunOptions {
    std::string can, clock = "lockstep", log;
    std::optional<double> operator_silent_after_s;
    double firmware_timeout_s = 10.0;
    std::string key;
};

int run(cli::FrontDoor& door, const Options& o) {
    auto bad_input = [&door](const std::string& m) { return door.refuse(m); };
    std::string note;
    SimConfig config = build_run_config(o, &note);
    if (const std::string e = select_plant(o.plant, config); !e.empty()) return bad_input(e);
    if (!note.empty() && door.verbosity() != cli::Verbosity::Quiet) door.err() << "mht_plant: " << note << "\n";
    const Scenario& scenario = config.scenario;
    // In lockstep the firmware's tick waits for the plant's ImuAccel frame (fw_host.hpp) and
    // its clock is the tick count: a lost IMU frame stalls it and a silent bus stops its time.
    for (const FaultSpec& f : config.faults)
        if (o.clock == "lockstep" && (f.kind == FaultKind::ImuDropout || f.kind == FaultKind::FrameLoss ||
                                      f.kind == FaultKind::BusOff))
            return bad_input("--fault '" + f.text + "': needs --clock realtime (in lockstep the firmware ticks on the "
                             "plant's ImuAccel frame)");

    std::unique_ptr<SocketCanBus> bus;
    try {
        bus = std::make_unique<SocketCanBus>(o.can);
    } catch (const CanError& e) {
        return bad_input(std::string("--can: ") + e.what());
    }
    const double total_s = config.scenario.setup_duration_s + config.scenario.duration_s;
    std::unique_ptr<RunOutputWriter> writer;
    if (!o.out.empty()) writer = std::make_unique<RunOutputWriter>(o.out, static_cast<size_t>(total_s / 0.01) + 1);
    const std::string log_path = !o.log.empty() ? o.log : (o.out.empty() ? "" : o.out + "/can.log");
    std::optional<CandumpLog> log;
    if (!log_path.empty()) log.emplace(log_path, o.can);

    SimSession session(config);
    cli::Progress progress(door.err(), "mht_plant",
                           door.verbosity() != cli::Verbosity::Quiet && cli::stderr_is_terminal(), total_s);
    session.set_row_hook([&](const SampleRow& row) {
        if (writer) writer->append(row);
        progress.update(session.session_time_s());
        if (cli::stop_requested()) session.stop();
    });
    cli::install_stop_signals();
    const bool lockstep = o.clock == "lockstep";
    PlantNode node(static_cast<int>(std::lround(config.heartbeat_period_s / kControlPeriodS)));
    try {
        node.set_command_key(key_or_development(o.key));
    } catch (const KeyFileError& e) {
        return bad_input(std::string("--key ") + e.what());
    }
    node.set_operator_last(!lockstep);
    for (const auto& [id, value] : config.param_writes) node.queue_param_write(id, value);
    const auto start = Clock::now();
    auto wall_s = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    auto log_time = [&] { return lockstep ? session.session_time_s() : wall_s(); };
    can::CanFrame f;
    // bus-off@T+D: vcan has no bus-off state (it never faults), so the plant plays it: in
    // [T, T+D) it sends nothing and ignores what it receives (still logged: it was on the bus).
    auto take = [&](int timeout_ms) {
        if (!bus->receive(f, timeout_ms)) return false;
        if (log) log->write(log_time(), f);
        if (!session.bus_off()) node.receive(f, session.now_us());
        return true;
    };
    SensorFrameLoss loss(session.faults().frame_loss(), config.seed);

    {  // the firmware announces itself with a status frame when it starts, then says which boot
       // epoch to sign for (real time: its periodic reports)
        const auto give_up = start + std::chrono::duration<double>(o.firmware_timeout_s);
        auto next_challenge = start;
        while ((lockstep && !node.firmware_seen()) || !node.auth_session_known()) {
            // Real time: the firmware answers at its next tick. Lockstep: its boot
            // announcement (nonce 0) is the session; a challenge waits for the first tick.
            can::CanFrame challenge;
            if (!lockstep && Clock::now() >= next_challenge && node.auth_challenge(challenge)) {
                bus->send(challenge);
                next_challenge = Clock::now() + std::chrono::milliseconds(200);
            }
            if (Clock::now() > give_up) {
                std::cerr << "mht_plant: no firmware status and FirmwareAuthSession on " << o.can << " within "
                          << o.firmware_timeout_s << " s\n";
                return 1;
            }
            take(100);
        }
    }

    const auto run_start = Clock::now();
    auto deadline = run_start;
    StepInputs<Q16> in;
    can::CanFrame frames[PlantNode::kMaxFramesPerTick];
    int64_t tick = 0;
    while (session.running()) {
        session.advance_tick();
        ++tick;
        session.fill_inputs(in);
        const bool alive = session.operator_alive() &&
                           (!o.operator_silent_after_s || session.manoeuvre_time_s() < *o.operator_silent_after_s);
        node.begin_tick();
        const int n = node.sensor_frames(in, tick, alive, frames);
        for (int i = 0; i < n; ++i) {
            if (session.bus_off() || loss.drops(frames[i])) continue;
            if (!bus->send(frames[i])) std::cerr << "mht_plant: CAN send failed\n";
            if (log) log->write(log_time(), frames[i]);
        }
        if (lockstep) {
            const auto give_up = Clock::now() + std::chrono::duration<double>(o.firmware_timeout_s);
            while (!node.tick_complete()) {
                if (Clock::now() > give_up) {
                    std::cerr << "mht_plant: the firmware sent no voltages for tick " << tick << " within "
                              << o.firmware_timeout_s << " s\n";
                    return 1;
                }
                take(100);
            }
        } else {
            deadline += std::chrono::microseconds(kControlPeriodUs);
            for (;;) {
                const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
                if (left <= 0) break;
                take(static_cast<int>(left));
            }
            std::this_thread::sleep_until(deadline);
        }
        node.expire_voltages(session.now_us());
        session.take_outputs(node.outputs(), node.firmware_bus_off_count());
    }
    const double wall = std::chrono::duration<double>(Clock::now() - run_start).count();
    progress.finish();

    RunMetrics m = compute_metrics(session.rows(), {scenario.leader.last_stop_time_s()});
    m.sim_time_s = session.session_time_s();
    m.wall_time_s = wall;
    m.injected_faults = injected_faults(config);
    const nlohmann::json run_info = run_info_json(o, scenario);
    nlohmann::json metrics = metrics_json(m, run_info);
    metrics["interrupted"] = cli::stop_requested();
    if (writer) writer->finish(metrics);
    if (door.verbosity() == cli::Verbosity::Quiet) return 0;
    std::printf("%s over %s (%s) seed %llu: max range err %.3f m, max bearing err %.1f deg, final %.3f m, "
                "%lld ticks in %.2f s = %.1fx real time, plant rx rejected %u, voltage frames accepted %u "
                "refused %u (forged %u replayed %u unsynced %u)\n",
                scenario.name.c_str(), o.can.c_str(), o.clock.c_str(), static_cast<unsigned long long>(o.seed),
                m.max_range_error_m, m.max_bearing_error_deg, m.final_range_error_m, static_cast<long long>(tick), wall,
                wall > 0 ? m.sim_time_s / wall : 0.0, node.rx_errors().total(), voltage_counts(node).accepted,
                voltage_counts(node).forged + voltage_counts(node).replayed + voltage_counts(node).not_synced +
                    voltage_counts(node).no_key,
                voltage_counts(node).forged, voltage_counts(node).replayed, voltage_counts(node).not_synced);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    cli::FrontDoor door("mht_plant", "mht_plant: the virtual plant and sensors as CAN nodes around the MHT firmware");
    CLI::App& app = door.app();
    Options o;
    app.add_option("--can", o.can, "CAN interface (vcan0, can0 ...)")->required();
    app.add_option("--clock", o.clock, "lockstep|realtime")->check(CLI::IsMember({"lockstep", "realtime"}));
    app.add_option("--log", o.log, "candump -L log of every frame (default DIR/can.log with --out)");
    app.add_option("--operator-silent-after", o.operator_silent_after_s,
                   "the operator's setpoints stop at this manoeuvre time, s (heartbeat loss)");
    app.add_option("--firmware-timeout", o.firmware_timeout_s, "give up when the firmware is silent this long, s")
        ->check(finite_above(0.0, 3600.0, "s"));
    app.add_option("--key", o.key, "the robot's command key file, 32 hex digits (default: the development key)");
    add_run_options(app, o, "write DIR/timeseries.csv, DIR/metrics.json and DIR/can.log");
    door.add_verbosity_flags();
    return door.run(argc, argv, [&] {
#ifdef MHT_WITH_MUJOCO
        try {
            return run(door, o);
        } catch (const mht::mujoco::MujocoError& e) {
            throw cli::BadInput(std::string("--plant mujoco: ") + e.what());
        }
#else
        return run(door, o);
#endif
    });
}
