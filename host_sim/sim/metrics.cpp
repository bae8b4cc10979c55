#include "host_sim/sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "host_sim/faults/fault_code_name.hpp"

namespace mht::sim {

RunMetrics compute_metrics(const std::vector<SampleRow>& rows, const MetricsContext& ctx) {
    RunMetrics m;
    m.leader_stop_time_s = ctx.leader_stop_time_s;
    if (rows.empty()) return m;

    m.min_range_m = rows.front().range_m;
    uint16_t fault = 0;
    bool first = true;
    Mode mode = Mode::Idle;
    double sum_r2 = 0, sum_b2 = 0;
    size_t n = 0;
    double cross = 0, cmd2 = 0, sum_cmd = 0, sum_act = 0;
    size_t n_moving = 0;
    bool stop_sampled = false;
    for (const SampleRow& r : rows) {
        m.min_range_m = std::min(m.min_range_m, r.range_m);
        if (first || r.mode != mode) m.mode_changes.push_back({r.t_s, mode, r.mode, r.fault});
        if (r.fault != fault && r.fault != 0) m.faults.push_back({r.t_s, fault_code_hex(r.fault)});
        first = false;
        mode = r.mode;
        fault = r.fault;
        if (r.t_s < 0.0) continue;

        const double er = std::abs(r.range_error_m), eb = std::abs(r.bearing_error_deg);
        if (er > m.max_range_error_m) m.max_range_error_m = er, m.max_range_error_time_s = r.t_s;
        if (eb > m.max_bearing_error_deg) m.max_bearing_error_deg = eb, m.max_bearing_error_time_s = r.t_s;
        sum_r2 += er * er;
        sum_b2 += eb * eb;
        ++n;
        if (!m.reach_time_s && er <= ctx.range_band_m) m.reach_time_s = r.t_s;
        m.max_pitch_error_deg = std::max(m.max_pitch_error_deg, std::abs(r.pitch_deg - r.pitch_cmd_deg));
        m.max_roll_error_deg = std::max(m.max_roll_error_deg, std::abs(r.roll_deg - r.roll_cmd_deg));
        m.max_height_error_m = std::max(m.max_height_error_m, std::abs(r.height_m - r.height_cmd_m));
        m.max_pitch_estimate_error_deg =
            std::max(m.max_pitch_estimate_error_deg, std::abs(r.pitch_est_deg - r.pitch_deg));
        m.max_roll_estimate_error_deg = std::max(m.max_roll_estimate_error_deg, std::abs(r.roll_est_deg - r.roll_deg));
        for (size_t w = 0; w < r.slip_long_mps.size(); ++w) {
            // NaN (a wheel off the ground) never wins a comparison: std::max keeps the first.
            m.max_slip_long_mps = std::max(m.max_slip_long_mps, std::abs(r.slip_long_mps[w]));
            m.max_slip_lat_mps = std::max(m.max_slip_lat_mps, std::abs(r.slip_lat_mps[w]));
        }
        if (!stop_sampled && r.t_s >= ctx.leader_stop_time_s) {
            m.range_error_at_leader_stop_m = r.range_error_m;
            stop_sampled = true;
        }
        if (r.t_s <= ctx.leader_stop_time_s && r.mode == Mode::Follow) {
            cross += r.omega_dps * r.omega_cmd_dps;
            cmd2 += r.omega_cmd_dps * r.omega_cmd_dps;
            sum_cmd += r.omega_cmd_dps;
            sum_act += r.omega_dps;
            ++n_moving;
        }
    }
    if (n > 0) {
        m.rms_range_error_m = std::sqrt(sum_r2 / static_cast<double>(n));
        m.rms_bearing_error_deg = std::sqrt(sum_b2 / static_cast<double>(n));
    }
    if (n_moving > 0) {
        m.mean_turn_rate_cmd_dps = sum_cmd / static_cast<double>(n_moving);
        m.mean_turn_rate_dps = sum_act / static_cast<double>(n_moving);
        if (cmd2 > 1e-9) m.turn_rate_ratio = cross / cmd2;
    }

    const SampleRow& last = rows.back();
    m.final_range_error_m = last.range_error_m;
    m.final_bearing_error_deg = last.bearing_error_deg;
    m.sim_time_s = last.t_s;

    // Settled for good: in the band from some instant after the stop to the end of the run.
    auto in_band = [&](const SampleRow& r) {
        return std::abs(r.range_error_m) <= ctx.range_band_m &&
               std::abs(r.bearing_error_deg) <= ctx.bearing_band_deg;
    };
    if (in_band(last) && last.t_s >= ctx.leader_stop_time_s) {
        double settled_from = ctx.leader_stop_time_s;
        for (size_t i = rows.size(); i-- > 0;) {
            if (rows[i].t_s < ctx.leader_stop_time_s) break;
            if (!in_band(rows[i])) {
                settled_from = rows[i + 1].t_s;
                break;
            }
        }
        m.settle_time_s = settled_from - ctx.leader_stop_time_s;
    }

    // Steady state: the last 5 s.
    double sum_h = 0, sum_est = 0;
    size_t n_h = 0;
    for (const SampleRow& r : rows)
        if (r.t_s >= last.t_s - 5.0 && r.t_s >= 0.0) {
            sum_h += std::abs(r.height_m - r.height_cmd_m);
            sum_est += std::abs(r.height_est_m - r.height_m);
            ++n_h;
        }
    if (n_h > 0) {
        m.height_error_ss_m = sum_h / static_cast<double>(n_h);
        m.height_estimate_error_ss_m = sum_est / static_cast<double>(n_h);
    }
    return m;
}

nlohmann::json metrics_json(const RunMetrics& m, const nlohmann::json& run) {
    using nlohmann::json;
    auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
    json faults = json::array(), modes = json::array();
    // faults: the injected ones (source "injected": spec, kind, t_s), then the codes the
    // firmware reported (source "firmware": t and t_s, code, name). mode_changes: t and t_s,
    // from, to (and "mode" = to), the fault code and its name when one was reported.
    for (const InjectedFault& f : m.injected_faults)
        faults.push_back({{"source", "injected"}, {"spec", f.spec}, {"kind", f.kind}, {"t_s", f.t_s}});
    for (const TimedCode& f : m.faults)
        faults.push_back({{"source", "firmware"},
                          {"t", f.t_s},
                          {"t_s", f.t_s},
                          {"code", f.value},
                          {"name", fault_code_name(static_cast<uint16_t>(std::stoul(f.value, nullptr, 16)))}});
    for (const ModeChange& c : m.mode_changes) {
        json e = {{"t", c.t_s}, {"t_s", c.t_s}, {"mode", mode_name(c.to)}, {"from", mode_name(c.from)},
                  {"to", mode_name(c.to)}};
        if (c.fault != 0) {
            e["fault"] = fault_code_hex(c.fault);
            e["fault_name"] = fault_code_name(c.fault);
        }
        modes.push_back(e);
    }
    json j = run;
    j["max_range_error_m"] = m.max_range_error_m;
    j["max_range_error_time_s"] = m.max_range_error_time_s;
    j["max_bearing_error_deg"] = m.max_bearing_error_deg;
    j["max_bearing_error_time_s"] = m.max_bearing_error_time_s;
    j["rms_range_error_m"] = m.rms_range_error_m;
    j["rms_bearing_error_deg"] = m.rms_bearing_error_deg;
    j["settle_time_s"] = opt(m.settle_time_s);
    j["reach_time_s"] = opt(m.reach_time_s);
    j["final_range_error_m"] = m.final_range_error_m;
    j["final_bearing_error_deg"] = m.final_bearing_error_deg;
    j["min_range_m"] = m.min_range_m;
    j["max_pitch_error_deg"] = m.max_pitch_error_deg;
    j["max_roll_error_deg"] = m.max_roll_error_deg;
    j["height_error_ss_m"] = m.height_error_ss_m;
    j["max_height_error_m"] = m.max_height_error_m;
    j["height_estimate_error_ss_m"] = m.height_estimate_error_ss_m;
    j["max_pitch_estimate_error_deg"] = m.max_pitch_estimate_error_deg;
    j["max_roll_estimate_error_deg"] = m.max_roll_estimate_error_deg;
    j["max_slip_long_mps"] = m.max_slip_long_mps;
    j["max_slip_lat_mps"] = m.max_slip_lat_mps;
    j["leader_stop_time_s"] = m.leader_stop_time_s;
    j["range_error_at_leader_stop_m"] = m.range_error_at_leader_stop_m;
    j["turn_rate_ratio"] = opt(m.turn_rate_ratio);
    j["mean_turn_rate_cmd_dps"] = m.mean_turn_rate_cmd_dps;
    j["mean_turn_rate_dps"] = m.mean_turn_rate_dps;
    j["faults"] = faults;
    j["mode_changes"] = modes;
    j["sim_time_s"] = m.sim_time_s;
    j["wall_time_s"] = m.wall_time_s;
    return j;
}

}  // namespace mht::sim
