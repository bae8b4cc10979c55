// mht_ctl's arguments, checked before the bus is opened: a setpoint's ranges and
// combinations, a mode's name, a parameter's name and value. Each check prints the refusal
// ("mht_ctl: ...") and returns 2, or returns 0 when the command can go to the firmware.
#pragma once

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "firmware/params/param_fields.hpp"
#include "host_sim/can/ctl_replies.hpp"

namespace mht::ctl {

struct Setpoints {
    std::optional<double> range, bearing_deg, pitch_deg, roll_deg, height, separation;
    std::optional<int> turn_override;
};

// The setpoints' ranges and combinations: 0 when they can be sent, else the refusal's status.
inline int check_setpoints(const Setpoints& s) {
    auto out_of = [](const char* what, double v, double lo, double hi, const char* unit) {
        char b[160];
        std::snprintf(b, sizeof b, "%s %g: out of range [%g, %g] %s", what, v, lo, hi, unit);
        return bad_input(b);
    };
    const bool formation = s.range || s.bearing_deg || s.turn_override;
    const bool posture = s.pitch_deg || s.roll_deg || s.height || s.separation;
    if (!formation && !posture) return bad_input("set: give --range/--bearing and/or --pitch/--roll/--height/--separation");
    if (s.range && !(*s.range >= 0.2 && *s.range <= 20.0)) return out_of("--range", *s.range, 0.2, 20.0, "m");
    if (s.bearing_deg && !(std::fabs(*s.bearing_deg) <= 180.0)) return out_of("--bearing", *s.bearing_deg, -180, 180, "deg");
    if (s.pitch_deg && !(std::fabs(*s.pitch_deg) <= 45.0)) return out_of("--pitch", *s.pitch_deg, -45, 45, "deg");
    if (s.roll_deg && !(std::fabs(*s.roll_deg) <= 45.0)) return out_of("--roll", *s.roll_deg, -45, 45, "deg");
    if (s.height && !(*s.height >= 0.0 && *s.height <= 1.6)) return out_of("--height", *s.height, 0, 1.6, "m");
    if (s.separation && !(*s.separation >= 0.0 && *s.separation <= 1.6))
        return out_of("--separation", *s.separation, 0, 1.6, "m");
    if (posture && !(s.pitch_deg && s.roll_deg && s.height && s.separation))
        return bad_input("set: a posture setpoint needs all of --pitch --roll --height --separation");
    if (formation && !(s.range && s.bearing_deg)) return bad_input("set: a formation setpoint needs --range and --bearing");
    return 0;
}

// What can be refused without the firmware, refused before the bus is opened (0 = go on).
inline int check_arguments(const std::string& mode, bool set_parsed, const Setpoints& sp, bool param_parsed,
                    const std::string& op, const std::string& name, const std::optional<double>& value) {
    if (!mode.empty() && mode != "idle" && mode != "posture" && mode != "follow" && mode != "reset")
        return bad_input("mode " + mode + ": expected idle, posture, follow or reset");
    if (set_parsed) return check_setpoints(sp);
    if (param_parsed && (op == "save" || op == "store") && !name.empty())
        return bad_input("param " + op + ": takes no NAME");
    if (!param_parsed || op == "list" || op == "save" || op == "store") return 0;
    if (op != "get" && op != "set") return bad_input("param " + op + ": expected get, set, list, save or store");
    if (name.empty()) return bad_input("param " + op + ": needs a NAME (mht_ctl param list shows them)");
    const int id = find_param_field<double>(name.c_str());
    if (id < 0) return bad_input("param " + name + ": unknown parameter (mht_ctl param list shows them)");
    const ParamField<double>& field = kParamFields<double>[id];
    if (op == "set" && !value) return bad_input("param set " + name + ": needs a VALUE");
    if (op == "set" && !(*value >= field.min && *value <= field.max)) {
        char b[200];
        std::snprintf(b, sizeof b, "param %s %g: out of range [%g, %g] %s", field.name, *value, field.min, field.max,
                      field.unit);
        return bad_input(b);
    }
    return 0;
}

}  // namespace mht::ctl
