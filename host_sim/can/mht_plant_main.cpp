// mht_plant: the plant and sensors of mht_sim as CAN nodes (joint drivers, IMU, vision
// computer, scripted operator), closed over a CAN interface around the firmware (mht_fw_host
// or a real K64F). Writes DIR/timeseries.csv and DIR/metrics.json as mht_sim does, and every
// frame on the bus to DIR/can.log in candump -L format.
//
//   mht_plant --can IFACE --scenario NAME|FILE.json [mht_sim's options]
//             [--clock lockstep|realtime] [--log FILE] [--operator-silent-after S]
//             [--firmware-timeout S] [--key FILE]
//   mht_plant --formation FORMATION.json --can IFACE1 --can IFACE2 ... (one per follower,
//             in the file's order) --scenario NAME [the same options but --log]
// --formation: the formation's whole world (host_sim/sim/formation_world.hpp) around one
//   firmware per robot, each on its own interface; writes what mht_sim --formation writes,
//   and DIR/can_<name>.log per robot (README.md, "Formations over vcan").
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
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "firmware/core/time_units.hpp"
#include "host_sim/app/formation_setup.hpp"
#include "host_sim/app/run_options.hpp"
#include "host_sim/can/plant_channel.hpp"
#include "host_sim/cli/front_door.hpp"
#include "host_sim/cli/progress.hpp"
#include "host_sim/cli/stop_signals.hpp"
#include "host_sim/mujoco/plant_selection.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/formation_world.hpp"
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

// mht_sim's options (run_options.hpp) plus the buses, the clock and the HIL-only knobs.
struct Options : RunOptions {
    std::vector<std::string> can;
    std::string clock = "lockstep", log, formation;
    std::optional<double> operator_silent_after_s;
    double firmware_timeout_s = 10.0;
    std::string key;
};

// In lockstep the firmware's tick waits for the plant's ImuAccel frame (fw_host.hpp) and its
// clock is the tick count: a lost IMU frame stalls it and a silent bus stops its time.
void refuse_lockstep_faults(const Options& o, const SimConfig& config) {
    for (const FaultSpec& f : config.faults)
        if (o.clock == "lockstep" &&
            (f.kind == FaultKind::ImuDropout || f.kind == FaultKind::FrameLoss || f.kind == FaultKind::BusOff))
            throw cli::BadInput("--fault '" + f.text + "': needs --clock realtime (in lockstep the firmware ticks on the "
                                "plant's ImuAccel frame)");
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

// The robots the plant serves: one session (a single run) or a formation's world, and each
// robot's channel on its own interface.
struct Robots {
    std::unique_ptr<SimSession> single;
    std::unique_ptr<FormationWorld> world;
    std::vector<SimSession*> sessions;
    std::vector<int> order;  // the order the robots advance in (each after the one it follows)
    std::vector<std::unique_ptr<PlantChannel>> channels;

    bool running() const { return world ? world->running() : single->running(); }
    void stop() {
        for (SimSession* s : sessions) s->stop();
    }
    // One period of plant time for every robot, each after the one it follows.
    void advance_tick() {
        if (world) world->begin_tick();
        for (int k : order) {
            sessions[static_cast<size_t>(k)]->advance_tick();
            if (world) world->advanced(k);
        }
    }
};

int run(cli::FrontDoor& door, const Options& o) {
    auto bad_input = [&door](const std::string& m) { return door.refuse(m); };
    const bool lockstep = o.clock == "lockstep";
    const bool formation = !o.formation.empty();
    Robots robots;
    std::optional<FormationSetup> setup;
    std::vector<std::string> logs;  // per robot, empty = none
    const std::string out_log = o.out.empty() ? "" : o.out + "/can.log";
    std::unique_ptr<RunOutputWriter> writer;
    if (!formation) {
        if (o.can.size() != 1)
            return bad_input("--can: one interface for a single robot (got " + std::to_string(o.can.size()) +
                             ": " + joined(o.can) + "); several are for --formation");
        std::string note;
        SimConfig config = build_run_config(o, &note);
        if (const std::string e = select_plant(o.plant, config); !e.empty()) return bad_input(e);
        if (!note.empty() && door.verbosity() != cli::Verbosity::Quiet) door.err() << "mht_plant: " << note << "\n";
        refuse_lockstep_faults(o, config);
        robots.single = std::make_unique<SimSession>(config);
        robots.sessions = {robots.single.get()};
        robots.order = {0};
        logs = {!o.log.empty() ? o.log : out_log};
    } else {
        setup = prepare_formation(o, o.formation);
        const std::vector<FollowerSpec>& followers = setup->formation.followers;
        std::vector<std::string> names;
        for (const FollowerSpec& f : followers) names.push_back(f.name);
        if (o.can.size() != followers.size())
            return bad_input("--can: --formation " + o.formation + " has " + std::to_string(followers.size()) +
                             " followers (" + joined(names) + "): give one --can per follower, in that order (got " +
                             std::to_string(o.can.size()) + ": " + joined(o.can) + ")");
        if (std::set<std::string>(o.can.begin(), o.can.end()).size() != o.can.size())
            return bad_input("--can: each follower needs its own interface (got " + joined(o.can) + ")");
        if (!o.log.empty())
            return bad_input("--log: with --formation each robot's log is DIR/can_<name>.log (--out DIR)");
        for (const SimConfig& c : setup->configs) refuse_lockstep_faults(o, c);
        robots.world = std::make_unique<FormationWorld>(setup->formation, setup->configs);
        for (int k = 0; k < robots.world->size(); ++k) robots.sessions.push_back(&robots.world->session(k));
        robots.order = setup->formation.order;
        for (const std::string& n : names) logs.push_back(o.out.empty() ? "" : o.out + "/can_" + n + ".log");
    }
    SimSession& first = *robots.sessions.front();
    const Scenario& scenario = first.config().scenario;
    const double total_s = scenario.setup_duration_s + scenario.duration_s;
    security::SipHashKey key;
    try {
        key = key_or_development(o.key);
    } catch (const KeyFileError& e) {
        return bad_input(std::string("--key ") + e.what());
    }
    try {
        for (size_t k = 0; k < robots.sessions.size(); ++k)
            robots.channels.push_back(std::make_unique<PlantChannel>(*robots.sessions[k], o.can[k], key, lockstep));
    } catch (const CanError& e) {
        return bad_input(std::string("--can: ") + e.what());
    }
    if (formation)
        writer = formation_output_writer(o, *setup);
    else if (!o.out.empty())
        writer = std::make_unique<RunOutputWriter>(o.out, static_cast<size_t>(total_s / 0.01) + 1);
    for (size_t k = 0; k < logs.size(); ++k)
        if (!logs[k].empty()) robots.channels[k]->open_log(logs[k]);

    cli::Progress progress(door.err(), "mht_plant",
                           door.verbosity() != cli::Verbosity::Quiet && cli::stderr_is_terminal(), total_s);
    if (!formation)
        first.set_row_hook([&](const SampleRow& row) {
            if (writer) writer->append(row);
            progress.update(first.session_time_s());
            if (cli::stop_requested()) first.stop();
        });
    cli::install_stop_signals();
    const auto start = Clock::now();
    auto wall_s = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    auto log_time = [&] { return lockstep ? first.session_time_s() : wall_s(); };

    {  // every firmware announces itself with a status frame when it starts, then says which
       // boot epoch to sign for (real time: its periodic reports, when challenged)
        const auto give_up = start + std::chrono::duration<double>(o.firmware_timeout_s);
        const int wait_ms = robots.channels.size() == 1 ? 100 : 20;
        for (;;) {
            bool ready = true;
            for (auto& c : robots.channels) {
                if (c->firmware_ready()) continue;
                ready = false;
                c->challenge_firmware();
                c->take(wait_ms, log_time());
            }
            if (ready) break;
            if (Clock::now() > give_up) {
                std::string silent;
                for (auto& c : robots.channels)
                    if (!c->firmware_ready()) silent += (silent.empty() ? "" : ", ") + c->iface();
                std::cerr << "mht_plant: no firmware status and FirmwareAuthSession on " << silent << " within "
                          << o.firmware_timeout_s << " s\n";
                return 1;
            }
        }
    }

    const auto run_start = Clock::now();
    auto deadline = run_start;
    int64_t tick = 0;
    while (robots.running()) {
        robots.advance_tick();
        ++tick;
        for (size_t k = 0; k < robots.channels.size(); ++k) {
            const SimSession& s = *robots.sessions[k];
            const bool silent = o.operator_silent_after_s && s.manoeuvre_time_s() >= *o.operator_silent_after_s;
            robots.channels[k]->send_tick(tick, silent, log_time());
        }
        if (lockstep) {
            // Every firmware steps at once, each in its own process; wait for each one's voltages.
            const auto give_up = Clock::now() + std::chrono::duration<double>(o.firmware_timeout_s);
            for (auto& c : robots.channels)
                while (!c->tick_complete()) {
                    if (Clock::now() > give_up) {
                        std::cerr << "mht_plant: the firmware on " << c->iface() << " sent no voltages for tick "
                                  << tick << " within " << o.firmware_timeout_s << " s\n";
                        return 1;
                    }
                    c->take(100, log_time());
                }
        } else {
            deadline += std::chrono::microseconds(kControlPeriodUs);
            if (robots.channels.size() == 1) {
                for (;;) {
                    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
                    if (left <= 0) break;
                    robots.channels.front()->take(static_cast<int>(left), log_time());
                }
            } else {
                // Several buses: read each dry, at least once a tick (a plant running late must
                // still hear its firmwares), then wait a millisecond until the deadline.
                for (;;) {
                    bool any = false;
                    for (auto& c : robots.channels)
                        while (c->take(0, log_time())) any = true;
                    if (Clock::now() >= deadline) break;
                    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(1));
                }
            }
            std::this_thread::sleep_until(deadline);
        }
        for (auto& c : robots.channels) c->finish_tick();
        if (formation) {
            progress.update(first.session_time_s());
            if (cli::stop_requested()) robots.stop();
        }
    }
    const double wall = std::chrono::duration<double>(Clock::now() - run_start).count();
    progress.finish();

    std::string rejected;
    for (auto& c : robots.channels) rejected += (rejected.empty() ? "" : ", ") + std::to_string(c->node().rx_errors().total());
    if (formation) {
        const int status = finish_formation(door, o, *setup, *robots.world, writer.get(), wall, cli::stop_requested());
        if (status != 0 || door.verbosity() == cli::Verbosity::Quiet) return status;
        std::printf("mht_plant: %zu robots over %s (%s): %lld ticks in %.2f s = %.1fx real time, plant rx rejected %s\n",
                    robots.channels.size(), joined(o.can).c_str(), o.clock.c_str(), static_cast<long long>(tick), wall,
                    wall > 0 ? first.session_time_s() / wall : 0.0, rejected.c_str());
        return status;
    }

    RunMetrics m = compute_metrics(first.rows(), {scenario.leader.last_stop_time_s()});
    m.sim_time_s = first.session_time_s();
    m.wall_time_s = wall;
    m.injected_faults = injected_faults(first.config());
    const nlohmann::json run_info = run_info_json(o, scenario);
    nlohmann::json metrics = metrics_json(m, run_info);
    metrics["interrupted"] = cli::stop_requested();
    if (writer) writer->finish(metrics);
    if (door.verbosity() == cli::Verbosity::Quiet) return 0;
    const mht::security::FrameAuthCounts votes = voltage_counts(robots.channels.front()->node());
    std::printf("%s over %s (%s) seed %llu: max range err %.3f m, max bearing err %.1f deg, final %.3f m, "
                "%lld ticks in %.2f s = %.1fx real time, plant rx rejected %s, voltage frames accepted %u "
                "refused %u (forged %u replayed %u unsynced %u)\n",
                scenario.name.c_str(), o.can.front().c_str(), o.clock.c_str(), static_cast<unsigned long long>(o.seed),
                m.max_range_error_m, m.max_bearing_error_deg, m.final_range_error_m, static_cast<long long>(tick), wall,
                wall > 0 ? m.sim_time_s / wall : 0.0, rejected.c_str(), votes.accepted,
                votes.forged + votes.replayed + votes.not_synced + votes.no_key, votes.forged, votes.replayed,
                votes.not_synced);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    cli::FrontDoor door("mht_plant", "mht_plant: the virtual plant and sensors as CAN nodes around the MHT firmware");
    CLI::App& app = door.app();
    Options o;
    app.add_option("--can", o.can,
                   "CAN interface (vcan0, can0 ...); with --formation one per follower, in the file's order (repeat it)")
        ->required();
    app.add_option("--clock", o.clock, "lockstep|realtime")->check(CLI::IsMember({"lockstep", "realtime"}));
    app.add_option("--log", o.log, "candump -L log of every frame (default DIR/can.log with --out)");
    app.add_option("--operator-silent-after", o.operator_silent_after_s,
                   "the operator's setpoints stop at this manoeuvre time, s (heartbeat loss)");
    app.add_option("--firmware-timeout", o.firmware_timeout_s, "give up when the firmware is silent this long, s")
        ->check(finite_above(0.0, 3600.0, "s"));
    app.add_option("--key", o.key, "the robot's command key file, 32 hex digits (default: the development key)");
    app.add_option("--formation", o.formation,
                   "FORMATION.json: its followers' whole world, each robot's firmware on its own --can "
                   "(host_sim/README.md, \"Formations\"; lockstep or realtime)");
    add_run_options(app, o, "write DIR/timeseries.csv, DIR/metrics.json and DIR/can.log (--formation: "
                            "DIR/timeseries_<name>.csv and DIR/can_<name>.log per follower)");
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
