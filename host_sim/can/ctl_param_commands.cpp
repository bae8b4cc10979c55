#include "host_sim/can/ctl_param_commands.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "firmware/params/param_fields.hpp"
#include "host_sim/can/ctl_replies.hpp"
#include "host_sim/scenario/input_error.hpp"
#include "host_sim/sim/param_overrides.hpp"

namespace mht::ctl {

using namespace mht::can;
using mht::hostcan::OperatorConsole;

namespace {

const char* store_state_name(ParamStoreState s) {
    switch (s) {
        case ParamStoreState::Stored:
            return "stored";
        case ParamStoreState::Older:
            return "older (the newest record failed validation)";
        case ParamStoreState::Blank:
            return "blank (never saved: defaults)";
        case ParamStoreState::Corrupt:
            return "CORRUPT (no usable record: defaults)";
        case ParamStoreState::NoStore:
            return "none (no flash)";
    }
    return "?";
}

// ParamSave (query: only the store's state), as a pair like every event frame: the firmware
// answers a second copy without writing again (flash already holds the set in force).

}  // namespace

int cmd_param_list() {
    for (int g = 0; g < static_cast<int>(std::size(kParamGroups)); ++g) {
        std::printf("%s: %s\n", kParamGroups[g].name, kParamGroups[g].what);
        for (const ParamDoc& doc : kParamDocs) {
            if (doc.group != g) continue;
            const ParamField<double>& f = *param_by_id<double>(doc.id);
            char span[64];
            std::snprintf(span, sizeof span, "[%g, %g]", f.min, f.max);
            std::printf("%4d %-28s %-10g %-18s %-12s %s\n", f.id, f.name, f.default_value, span, f.unit,
                        doc.description);
        }
    }
    return 0;
}

int cmd_param(OperatorConsole& c, const std::string& op, const std::string& name, const std::optional<double>& value) {
    if (op != "get" && op != "set") return bad_input("param " + op + ": expected get, set, list, save or store");
    const int id = find_param_field<double>(name.c_str());
    if (id < 0) return bad_input("param " + name + ": unknown parameter (mht_ctl param list shows them)");
    const ParamField<double>& field = *param_by_id<double>(id);
    if (op == "set") {
        if (!value) return bad_input("param set " + name + ": needs a VALUE");
        if (!(*value >= field.min && *value <= field.max)) {
            char b[200];
            std::snprintf(b, sizeof b, "param %s %g: out of range [%g, %g] %s", field.name, *value, field.min,
                          field.max, field.unit);
            return bad_input(b);
        }
    }
    // A read and a write of one value are idempotent, so a request whose answer does not come
    // (a frame lost on a busy bus, a starved node) is sent again, freshly signed, before giving up.
    std::optional<ParamReadbackMsg> rb;
    for (int attempt = 0; attempt < kParamAttempts && !rb; ++attempt) {
        if (op == "set") {
            ParamWriteMsg w;
            w.param_id = static_cast<uint8_t>(id);
            w.value = Q16::from_double(*value);
            if (!c.send(w, 2)) return unsigned_command(c.signer().session_refused());
        } else {
            ParamReadMsg r;
            r.param_id = static_cast<uint8_t>(id);
            c.send(r, 2);
        }
        c.pump(kReplyTimeoutMs, [&](const RxResult& r) {
            ParamReadbackMsg m;
            if (r.read(m) && m.param_id == id) rb = m;
            return rb.has_value();
        });
    }
    if (!rb) return no_answer("ParamReadback", kParamAttempts);
    const double in_force = rb->value.to_double();
    if (rb->status != ParamStatus::Ok) {
        const char* why = rb->status == ParamStatus::OutOfRange ? "refused (out of range or inconsistent with the other parameters)"
                          : rb->status == ParamStatus::ReadOnly ? "refused (read-only)" : "unknown to the firmware";
        std::fprintf(stderr, "mht_ctl: param %s: %s; in force: %.6g %s\n", field.name, why, in_force, field.unit);
        return 1;
    }
    if (op == "set" && std::fabs(in_force - Q16::from_double(*value).to_double()) > 1e-9) {
        std::fprintf(stderr, "mht_ctl: param %s: read-back %.6g differs from the value written\n", field.name, in_force);
        return 1;
    }
    std::printf("%s = %.6g %s%s\n", field.name, in_force, field.unit, op == "set" ? " (read back)" : "");
    return 0;
}

int cmd_param_load_check(const std::string& path, std::map<std::string, double>& values) {
    try {
        values = mht::sim::load_param_file(path);
    } catch (const mht::sim::InputError& e) {
        return bad_input(std::string("param load ") + e.what());
    }
    if (values.empty()) return bad_input("param load " + path + ": no parameters in the file");
    return 0;
}

int cmd_param_load(OperatorConsole& c, const std::map<std::string, double>& values) {
    for (const auto& [name, value] : values) {
        if (const int rc = cmd_param(c, "set", name, value); rc != 0) return rc;
    }
    std::printf("loaded %zu parameters (in force, not yet saved: param save)\n", values.size());
    return 0;
}

int cmd_param_save(OperatorConsole& c, bool query) {
    ParamSaveMsg m;
    m.query = query;
    if (!c.send(m, 2)) return unsigned_command(c.signer().session_refused());
    std::optional<ParamSaveResultMsg> res;
    const bool ok = c.pump(kReplyTimeoutMs, [&](const RxResult& r) {
        ParamSaveResultMsg a;
        // The boot report (Report) of a firmware that just started is not our answer.
        if (r.read(a) && (query || a.outcome != ParamSaveOutcome::Report)) res = a;
        return res.has_value();
    });
    if (!ok) return no_answer("ParamSaveResult");
    char b[200];
    std::snprintf(b, sizeof b, "parameter store: %s, sequence %u%s", store_state_name(res->store), res->sequence,
                  res->unsaved ? ", unsaved changes in force" : "");
    switch (res->outcome) {
        case ParamSaveOutcome::Saved:
        case ParamSaveOutcome::Report:
            std::printf("%s%s\n", res->outcome == ParamSaveOutcome::Saved ? "saved; " : "", b);
            return 0;
        case ParamSaveOutcome::RefusedActive:
            std::fprintf(stderr, "mht_ctl: param save: refused while driving (POSTURE/FOLLOW/LEADER_LOST): mode idle first; %s\n", b);
            return 1;
        case ParamSaveOutcome::FlashError:
            std::fprintf(stderr, "mht_ctl: param save: flash error, the previous set stays in flash; %s\n", b);
            return 1;
        case ParamSaveOutcome::NoStore:
            std::fprintf(stderr, "mht_ctl: param save: this firmware has no parameter flash\n");
            return 1;
    }
    return 1;
}

}  // namespace mht::ctl
