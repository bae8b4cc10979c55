#include "host_sim/sim/run_outputs.hpp"

#include <charconv>
#include <cmath>

namespace mht::sim {

namespace {

void put(std::string& out, double v) {
    out.push_back(',');
    if (std::isnan(v)) return;  // an empty field: no value (e.g. no camera frame yet)
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 7);
    out.append(buf, res.ptr);
}

void put_int(std::string& out, unsigned long v) {
    out.push_back(',');
    char buf[24];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, res.ptr);
}

}  // namespace

std::string timeseries_header() {
    std::string out = "t,leader_x,leader_y,x,y,heading_deg,range_m,bearing_deg,range_meas_m,bearing_meas_deg,"
           "leader_age_ms,range_error_m,bearing_error_deg,v_cmd_mps,omega_cmd_dps,v_mps,omega_dps,"
           "pitch_deg,roll_deg,height_m,wheel_separation_m,pitch_cmd_deg,roll_cmd_deg,height_cmd_m,"
           "wheel_separation_cmd_m,pitch_est_deg,roll_est_deg,height_est_m,e_x_m,e_y_m,mode,fault,"
           "limit_flags,bus_off_count";
    for (const char* kind : {"rate_cmd_radps", "rate_radps", "voltage_v"})
        for (int j = 0; j < kJointCount; ++j) {
            out += ',';
            out += joint_name(j);
            out += '_';
            out += kind;
        }
    static constexpr const char* kLegNames[kLegCount] = {"FL", "FR", "RL", "RR"};
    for (const char* kind : {"slip_long", "slip_lat"})
        for (const char* leg : kLegNames) out += std::string(",") + kind + '_' + leg + "_mps";
    for (const char* kind : {"contact_x", "contact_y", "contact_z"})
        for (const char* leg : kLegNames) out += std::string(",") + kind + '_' + leg + "_m";
    out += '\n';
    return out;
}

void append_timeseries_row(std::string& out, const SampleRow& r) {
    {
        char buf[32];
        const auto res = std::to_chars(buf, buf + sizeof buf, r.t_s, std::chars_format::fixed, 2);
        out.append(buf, res.ptr);
        for (double v : {r.leader_x_m, r.leader_y_m, r.x_m, r.y_m, r.heading_deg, r.range_m,
                         r.bearing_deg, r.range_meas_m, r.bearing_meas_deg, r.leader_age_ms,
                         r.range_error_m, r.bearing_error_deg, r.v_cmd_mps, r.omega_cmd_dps,
                         r.v_mps, r.omega_dps, r.pitch_deg, r.roll_deg, r.height_m,
                         r.wheel_separation_m, r.pitch_cmd_deg, r.roll_cmd_deg, r.height_cmd_m,
                         r.wheel_separation_cmd_m, r.pitch_est_deg, r.roll_est_deg,
                         r.height_est_m, r.e_x_m, r.e_y_m})
            put(out, v);
        out += ',';
        out += mode_name(r.mode);
        put_int(out, r.fault);
        put_int(out, r.limit_flags);
        put_int(out, r.bus_off_count);
        for (double v : r.joint_rate_cmd) put(out, v);
        for (double v : r.joint_rate) put(out, v);
        for (double v : r.joint_voltage) put(out, v);
        for (const auto* per_leg : {&r.slip_long_mps, &r.slip_lat_mps, &r.contact_x_m, &r.contact_y_m, &r.contact_z_m})
            for (double v : *per_leg) put(out, v);
        out += '\n';
    }
}

std::string timeseries_csv(const std::vector<SampleRow>& rows) {
    std::string out = timeseries_header();
    out.reserve(rows.size() * 900 + 2048);
    for (const SampleRow& r : rows) append_timeseries_row(out, r);
    return out;
}

}  // namespace mht::sim
