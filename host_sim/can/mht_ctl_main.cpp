// mht_ctl: the operator's command line on a CAN interface (host_sim/can/README.md).
//
//   mht_ctl --can IFACE status                     mode, fault, limits, loop time, rx errors
//   mht_ctl --can IFACE mode idle|posture|follow|reset
//   mht_ctl --can IFACE estop                      a burst of three ESTOP frames
//   mht_ctl --can IFACE set [--range M] [--bearing DEG] [--turn-override 0|1]
//                           [--pitch DEG --roll DEG --height M --separation M]
//   mht_ctl --can IFACE param get NAME | param set NAME VALUE | param load FILE | param list
//   mht_ctl --can IFACE param save | param store   save the set in force to flash | its state
//   mht_ctl --can IFACE monitor [--count N]        one line per status frame (100 ms)
//   mht_ctl --can IFACE boot                       the last reset's reason, key state and fingerprint
//   mht_ctl --can IFACE --key FILE provision       write the robot's command key (KeyProvision)
//   mht_ctl --key FILE key                         the key's fingerprint (no bus)
// --key FILE: the robot's command key (32 hex digits; default: the development key, which only
// the simulator's firmware holds). Mode requests, setpoints, parameter writes and the
// heartbeat are signed with it (host_sim/can/README.md); ESTOP needs no key.
// The operator heartbeat goes out every 100 ms while mht_ctl runs. Exit status: 0; 1 when the
// firmware did not answer or refused; 2 for bad input (unknown name, value out of range, no
// such interface). Every argument is checked before the bus is opened.
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <string>

#include "firmware/params/param_fields.hpp"
#include "firmware/security/key_provisioning.hpp"
#include "firmware/security/key_record.hpp"
#include "host_sim/can/boot_report_text.hpp"
#include "host_sim/can/command_key.hpp"
#include "host_sim/can/ctl_arguments.hpp"
#include "host_sim/can/ctl_param_commands.hpp"
#include "host_sim/can/ctl_replies.hpp"
#include "host_sim/can/operator_console.hpp"
#include "host_sim/can/socketcan_bus.hpp"
#include "host_sim/cli/front_door.hpp"

namespace {

using namespace mht;
using namespace mht::can;
using mht::hostcan::OperatorConsole;
using mht::ctl::check_arguments;
using mht::ctl::check_setpoints;
using mht::ctl::Setpoints;
using namespace mht::ctl;


std::string limit_names(uint32_t flags) {
    static const char* names[] = {"speed", "turn_rate", "accel", "joint_rate", "joint_range",
                                  "voltage", "singularity", "dead_zone", "turn_override"};
    std::string s;
    for (int i = 0; i < 9; ++i)
        if (flags & (1u << i)) s += (s.empty() ? "" : ",") + std::string(names[i]);
    return s.empty() ? "-" : s;
}

const char* auth_state_name(AuthState s) {
    switch (s) {
        case AuthState::NoKey:
            return "NO_KEY";
        case AuthState::Ready:
            return "READY";
        case AuthState::NoEpoch:
            return "NO_EPOCH";
    }
    return "?";
}

std::string auth_line(const FirmwareAuthErrorsMsg& a, const FirmwareAuthSessionMsg& s) {
    char b[256];
    std::snprintf(b, sizeof b,
                  " | auth %s epoch %u last %u refused: forged %u replayed %u stale %u no_key %u untagged %u bad_tag %u"
                  "%s%s",
                  auth_state_name(a.state), s.epoch, s.last_counter, a.forged, a.replayed, a.stale, a.no_key,
                  a.untagged, a.bad_tag, a.alarm ? " ALARM" : "", a.locked ? " LOCKED" : "");
    return b;
}

std::string status_line(const FirmwareStatusMsg& s, const FirmwareRxErrorsMsg* e) {
    char b[256];
    std::snprintf(b, sizeof b, "mode %s fault 0x%04X limits %s loop %u us seq %u", mode_name(s.mode), s.fault,
                  limit_names(s.limit_flags).c_str(), s.loop_time, s.sequence);
    std::string line = b;
    if (e != nullptr) {
        std::snprintf(b, sizeof b,
                      " | rx rejected: unknown_id %u bad_length %u bad_crc %u repeated %u skipped %u out_of_range %u",
                      e->unknown_id, e->bad_length, e->bad_crc, e->repeated_counter, e->skipped_counter,
                      e->out_of_range);
        line += b;
    }
    return line;
}

// Waits for a status frame and the rx-errors and authentication frames that follow it.
int cmd_status(OperatorConsole& c) {
    std::optional<FirmwareStatusMsg> st;
    std::optional<FirmwareRxErrorsMsg> er;
    std::optional<FirmwareAuthErrorsMsg> ae;
    FirmwareAuthSessionMsg as;
    const bool ok = c.pump(kReplyTimeoutMs, [&](const RxResult& r) {
        FirmwareStatusMsg s;
        FirmwareRxErrorsMsg e;
        FirmwareAuthErrorsMsg a;
        if (r.read(s)) {
            st = s;
            er.reset();
            ae.reset();
        }
        if (st && r.read(e)) er = e;
        if (er && r.read(a)) ae = a;
        return ae && r.read(as);
    });
    if (!ok) return no_answer("FirmwareStatus/FirmwareRxErrors/FirmwareAuthErrors/FirmwareAuthSession");
    std::cout << status_line(*st, &*er) << auth_line(*ae, as) << "\n";
    return 0;
}

// Sends the key in three KeyProvision frames, then proves it: a heartbeat signed with it must
// be accepted (FirmwareAuthSession.last_counter reaches its counter). A robot that already has
// a key refuses a new one unless its PROVISION strap was set at reset.
int cmd_provision(OperatorConsole& c, const security::SipHashKey& key) {
    can::CanFrame frames[3];
    security::KeyProvisioning::make_frames(key, frames);
    for (const can::CanFrame& f : frames) {
        if (!c.send_frame(f)) return no_answer("bus (send failed)");
    }
    std::printf("key fingerprint 0x%08X sent\n", security::key_fingerprint(key));
    std::optional<AuthState> state;
    const bool ready = c.pump(kReplyTimeoutMs, [&](const RxResult& r) {
        FirmwareAuthErrorsMsg a;
        if (r.read(a)) state = a.state;
        return state == AuthState::Ready;
    });
    if (!ready) {
        std::fprintf(stderr, "mht_ctl: provision: the firmware is not ready (%s)\n",
                     state ? auth_state_name(*state) : "no FirmwareAuthErrors");
        return 1;
    }
    if (!c.send(OperatorHeartbeatMsg{})) {
        if (!c.signer().session_refused()) return unsigned_command();
        std::fprintf(stderr, "mht_ctl: provision: the firmware does not accept this key (it holds another: "
                             "set the PROVISION strap and reset to replace it)\n");
        return 1;
    }
    const uint32_t mine = c.signer().next_counter() - 1;
    const bool accepted = c.pump(kReplyTimeoutMs, [&](const RxResult& r) {
        FirmwareAuthSessionMsg s;
        return r.read(s) && s.last_counter >= mine;
    });
    if (!accepted) {
        std::fprintf(stderr, "mht_ctl: provision: the firmware does not accept this key (it holds another: "
                             "set the PROVISION strap and reset to replace it)\n");
        return 1;
    }
    std::printf("provisioned: the firmware accepts commands signed with key 0x%08X\n", security::key_fingerprint(key));
    return 0;
}

int cmd_mode(OperatorConsole& c, const std::string& name) {
    ModeRequestMsg m;
    if (name == "idle") m.mode = ModeRequest::Idle;
    else if (name == "posture") m.mode = ModeRequest::Posture;
    else if (name == "follow") m.mode = ModeRequest::Follow;
    else if (name == "reset") m.mode = ModeRequest::Reset;
    else return bad_input("mode " + name + ": expected idle, posture, follow or reset");
    if (!c.send(m, 2)) return unsigned_command(c.signer().session_refused());
    return cmd_status(c);
}

int cmd_estop(OperatorConsole& c) {
    c.send(EstopMsg{}, 3);
    std::optional<FirmwareStatusMsg> st;
    const bool ok = c.pump(kReplyTimeoutMs, [&](const RxResult& r) {
        FirmwareStatusMsg s;
        if (r.read(s) && s.mode == Mode::Estop) st = s;
        return st.has_value();
    });
    if (!ok) return no_answer("status saying ESTOP");
    std::cout << status_line(*st, nullptr) << "\n";
    return 0;
}

int cmd_set(OperatorConsole& c, const Setpoints& s) {
    const double d2r = M_PI / 180.0;
    if (const int refused = check_setpoints(s); refused != 0) return refused;
    const bool formation = s.range || s.bearing_deg || s.turn_override;
    const bool posture = s.pitch_deg || s.roll_deg || s.height || s.separation;
    if (formation) {
        FormationSetpointMsg f;
        f.range = Q16::from_double(*s.range);
        f.bearing = Q16::from_double(*s.bearing_deg * d2r);
        f.turn_override = s.turn_override.value_or(0) != 0;
        if (!c.send(f, 2)) return unsigned_command(c.signer().session_refused());
    }
    if (posture) {
        PostureSetpointMsg p;
        p.pitch = Q16::from_double(*s.pitch_deg * d2r);
        p.roll = Q16::from_double(*s.roll_deg * d2r);
        p.height = Q16::from_double(*s.height);
        p.wheel_separation = Q16::from_double(*s.separation);
        if (!c.send(p, 2)) return unsigned_command(c.signer().session_refused());
    }
    return cmd_status(c);
}

// Every parameter by group: id, name, default, [min, max], unit, description. The format is
// tools/params/params_emit.py's LIST_*; the CTest mht_ctl_param_list_matches_table compares.
int cmd_monitor(OperatorConsole& c, int count) {
    int lines = 0;
    std::optional<FirmwareRxErrorsMsg> errors;
    TelemetryFollowMsg tf{};
    const auto start = OperatorConsole::Clock::now();
    std::optional<FirmwareStatusMsg> pending;
    c.pump(-1, [&](const RxResult& r) {
        FirmwareStatusMsg s;
        FirmwareRxErrorsMsg e;
        r.read(tf);
        if (r.read(s)) pending = s;
        if (r.read(e) && pending) {
            const double t = std::chrono::duration<double>(OperatorConsole::Clock::now() - start).count();
            std::printf("%8.3f %s | e_x %.3f e_y %.3f v %.3f omega %.3f\n", t, status_line(*pending, &e).c_str(),
                        tf.e_x.to_double(), tf.e_y.to_double(), tf.v_cmd.to_double(), tf.omega_cmd.to_double());
            std::fflush(stdout);
            pending.reset();
            ++lines;
        }
        return count > 0 && lines >= count;
    });
    return lines > 0 ? 0 : no_answer("status");
}

// Waits for the next FirmwareBootReport (sent every 1 s by a board with flash; none without).
int cmd_boot(OperatorConsole& c) {
    std::optional<FirmwareBootReportMsg> report;
    const bool ok = c.pump(kReplyTimeoutMs, [&](const RxResult& r) {
        FirmwareBootReportMsg m;
        if (r.read(m)) report = m;
        return report.has_value();
    });
    if (!ok) return no_answer("FirmwareBootReport (a board without flash sends none)");
    std::cout << mht::hostcan::boot_report_line(*report) << "\n";
    return 0;
}

void on_signal(int) { OperatorConsole::request_stop(); }

}  // namespace

int main(int argc, char** argv) {
    mht::cli::FrontDoor door("mht_ctl", "mht_ctl: operator console for the MHT firmware on a CAN interface");
    CLI::App& app = door.app();
    app.require_subcommand(1);
    std::string iface, mode_name_arg, param_op, param_name, key_file;
    std::optional<double> param_value;
    int count = 0;
    Setpoints sp;
    app.add_option("--can", iface, "CAN interface (vcan0, can0 ...)");
    app.add_option("--key", key_file, "the robot's command key file, 32 hex digits (default: the development key)");
    CLI::App* status = app.add_subcommand("status", "mode, fault, limits, loop time and rx error counters");
    CLI::App* mode = app.add_subcommand("mode", "request a mode");
    mode->add_option("MODE", mode_name_arg, "idle|posture|follow|reset")->required();
    CLI::App* estop = app.add_subcommand("estop", "emergency stop (latched until mode reset)");
    CLI::App* set = app.add_subcommand("set", "formation and/or posture setpoint");
    set->add_option("--range", sp.range, "desired range r_d, m, in [0.2, 20]");
    set->add_option("--bearing", sp.bearing_deg, "desired bearing gamma_d, deg, in [-180, 180], + = leader to the left");
    set->add_option("--turn-override", sp.turn_override, "1: hold omega_d at 0 (default 0)");
    set->add_option("--pitch", sp.pitch_deg, "posture pitch, deg, in [-45, 45]");
    set->add_option("--roll", sp.roll_deg, "posture roll, deg, in [-45, 45]");
    set->add_option("--height", sp.height, "posture height, m, in [0, 1.6]");
    set->add_option("--separation", sp.separation, "wheel separation, m, in [0, 1.6]");
    CLI::App* param = app.add_subcommand("param", "get|set NAME [VALUE], load FILE, list, save (to flash), store (its state)");
    param->add_option("OP", param_op, "get|set|load|list|save|store")->required();
    param->add_option("NAME", param_name, "parameter name, e.g. lf.kp_x (load: a JSON file of name: value)");
    param->add_option("VALUE", param_value, "new value in the parameter's SI unit");
    CLI::App* monitor = app.add_subcommand("monitor", "live status, one line per status frame");
    monitor->add_option("--count", count, "stop after N lines (0 = until Ctrl-C)");
    CLI::App* provision = app.add_subcommand("provision", "write --key FILE into the robot (unprovisioned, or PROVISION strap set)");
    CLI::App* key_cmd = app.add_subcommand("key", "print the fingerprint of --key FILE");
    CLI::App* boot = app.add_subcommand("boot", "the last reset's reason, the key state and its fingerprint (FirmwareBootReport)");
    return door.run(argc, argv, [&]() -> int {
        if (param->parsed() && param_op == "list") return cmd_param_list();
        if (const int refused = check_arguments(mode_name_arg, set->parsed(), sp, param->parsed(), param_op, param_name,
                                                param_value);
            refused != 0)
            return refused;
        std::map<std::string, double> load_values;
        if (param->parsed() && param_op == "load") {
            if (const int refused = cmd_param_load_check(param_name, load_values); refused != 0) return refused;
        }
        security::SipHashKey key{};
        try {
            key = mht::hostcan::key_or_development(key_file);
        } catch (const mht::hostcan::KeyFileError& e) {
            return bad_input(std::string("--key ") + e.what());
        }
        if (key_cmd->parsed()) {
            std::printf("key fingerprint 0x%08X%s\n", security::key_fingerprint(key), key_file.empty() ? " (development key)" : "");
            return 0;
        }
        if (provision->parsed() && key_file.empty()) return bad_input("provision: give the robot's key with --key FILE");
        if (iface.empty()) return bad_input("--can IFACE is required");
        try {
            mht::hostcan::SocketCanBus bus(iface);
            OperatorConsole console(bus, key);
            std::signal(SIGINT, on_signal);
            std::signal(SIGTERM, on_signal);
            if (status->parsed()) return cmd_status(console);
            if (mode->parsed()) return cmd_mode(console, mode_name_arg);
            if (estop->parsed()) return cmd_estop(console);
            if (set->parsed()) return cmd_set(console, sp);
            if (param->parsed() && (param_op == "save" || param_op == "store")) {
                if (!param_name.empty()) return bad_input("param " + param_op + ": takes no NAME");
                return cmd_param_save(console, param_op == "store");
            }
            if (param->parsed() && param_op == "load") return cmd_param_load(console, load_values);
            if (param->parsed()) return cmd_param(console, param_op, param_name, param_value);
            if (monitor->parsed()) return cmd_monitor(console, count);
            if (provision->parsed()) return cmd_provision(console, key);
            if (boot->parsed()) return cmd_boot(console);
            return 2;
        } catch (const mht::hostcan::CanError& e) {
            return bad_input(std::string("--can: ") + e.what());
        }
    });
}
