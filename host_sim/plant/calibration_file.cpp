// Calibration JSON -> PlantCalibration, with errors that name file, line and field.
//
//   {"name": "physical", "description": "...",
//    "targets": {"speed_mps": 0.44, "turn_rate_dps": 18.0},
//    "parameters": {"NAME": {"value": V, "unit": "...", "min": A, "max": B,
//                            "meaning": "...", "source": "..."}, ...},
//    "controller_conditions": {"lf.dead_zone_x": 0.0, ...}}
// Every parameter the model needs must be there (kFields), none other; each value within its
// own [min, max], and those bounds within the model's hard limits (kFields again), so a file
// cannot declare a non-physical range.
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "host_sim/plant/calibration.hpp"
#include "host_sim/plant/calibration_file.hpp"
#include "host_sim/scenario/input_error.hpp"
#include "host_sim/scenario/json_locate.hpp"

namespace mht::sim {

namespace {

using nlohmann::json;
constexpr double kDeg = M_PI / 180.0;

struct Field {
    const char* name;
    double hard_min, hard_max;  // what the model can represent at all
    double scale;               // file unit -> model unit
    void (*set)(PlantCalibration&, double);
};

#define MHT_CAL_FIELD(NAME, LO, HI, SCALE, MEMBER) \
    Field { NAME, LO, HI, SCALE, [](PlantCalibration& c, double v) { c.MEMBER = v; } }

const Field kFields[] = {
    MHT_CAL_FIELD("mass_kg", 10.0, 200.0, 1.0, mass_kg),
    MHT_CAL_FIELD("yaw_inertia_kgm2", 0.1, 50.0, 1.0, yaw_inertia_kgm2),
    MHT_CAL_FIELD("setup_yaw_deg", -10.0, 10.0, kDeg, setup_yaw_rad),
    MHT_CAL_FIELD("ground.mu_long", 0.05, 2.0, 1.0, ground.mu_long),
    MHT_CAL_FIELD("ground.long_slip_scale_mps", 1e-3, 1.0, 1.0, ground.long_slip_scale_mps),
    MHT_CAL_FIELD("ground.static_share", 0.0, 1.0, 1.0, ground.static_share),
    MHT_CAL_FIELD("ground.tread_stiffness_per_m", 10.0, 1e5, 1.0, ground.tread_stiffness_per_m),
    MHT_CAL_FIELD("ground.tread_damping_s_per_m", 0.0, 1e3, 1.0, ground.tread_damping_s_per_m),
    MHT_CAL_FIELD("ground.mu_turn", 0.01, 2.0, 1.0, ground.mu_turn),
    MHT_CAL_FIELD("ground.turn_slide_scale_mps", 1e-3, 1.0, 1.0, ground.turn_slide_scale_mps),
    MHT_CAL_FIELD("ground.rolling_coeff", 0.0, 0.3, 1.0, ground.rolling_coeff),
    MHT_CAL_FIELD("ground.rolling_scale_mps", 1e-4, 0.5, 1.0, ground.rolling_scale_mps),
    MHT_CAL_FIELD("wheel.inertia_kgm2", 1e-3, 1.0, 1.0, wheel.inertia_kgm2),
    MHT_CAL_FIELD("wheel.valve.dead_band_v", 0.0, 6.0, 1.0, wheel.hydraulic.valve.dead_band_v),
    MHT_CAL_FIELD("wheel.valve.bandwidth_hz", 0.5, 500.0, 1.0, wheel.hydraulic.valve.bandwidth_hz),
    MHT_CAL_FIELD("wheel.leak_rate_radps", 0.0, 1.0, 1.0, wheel.hydraulic.leak_rate_radps),
    MHT_CAL_FIELD("leg.valve.dead_band_v", 0.0, 6.0, 1.0, leg.hydraulic.valve.dead_band_v),
    MHT_CAL_FIELD("leg.valve.bandwidth_hz", 0.5, 500.0, 1.0, leg.hydraulic.valve.bandwidth_hz),
    MHT_CAL_FIELD("leg.no_load_rate_radps", 0.05, 10.0, 1.0, leg.hydraulic.no_load_rate_radps),
    MHT_CAL_FIELD("leg.stall_torque_nm", 5.0, 2000.0, 1.0, leg.hydraulic.stall_torque_nm),
    MHT_CAL_FIELD("leg.leak_rate_radps", 0.0, 1.0, 1.0, leg.hydraulic.leak_rate_radps),
};
#undef MHT_CAL_FIELD

class Reader {
public:
    Reader(const std::string& text, const std::string& file) : text_(text), file_(file) {}
    [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
        throw InputError(file_, json_line_of(text_, pointer), pointer, what);
    }
    const json& member(const json& parent, const std::string& at, const char* key) const {
        if (!parent.contains(key)) fail(at + "/" + key, "missing");
        return parent.at(key);
    }
    double number(const json& parent, const std::string& at, const char* key) const {
        const json& v = member(parent, at, key);
        if (!v.is_number() || !std::isfinite(v.get<double>())) fail(at + "/" + key, "expected a finite number");
        return v.get<double>();
    }
    std::string string(const json& parent, const std::string& at, const char* key) const {
        const json& v = member(parent, at, key);
        if (!v.is_string()) fail(at + "/" + key, "expected a string");
        return v.get<std::string>();
    }

private:
    const std::string& text_;
    const std::string& file_;
};

}  // namespace

PlantCalibration parse_calibration(const std::string& text, const std::string& file) {
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(file, 0, "(document)", std::string("not valid JSON: ") + e.what());
    }
    const Reader r(text, file);
    if (!doc.is_object()) r.fail("", "expected an object");
    for (const auto& [key, value] : doc.items())
        if (std::set<std::string>{"name", "description", "targets", "parameters", "controller_conditions"}.count(key) == 0)
            r.fail("/" + key, "unknown field");

    PlantCalibration c{};
    c.source_file = file;
    c.name = r.string(doc, "", "name");
    const json& targets = r.member(doc, "", "targets");
    c.target_speed_mps = r.number(targets, "/targets", "speed_mps");
    c.target_turn_rate_radps = r.number(targets, "/targets", "turn_rate_dps") * kDeg;
    if (!(c.target_speed_mps > 0.0 && c.target_speed_mps < 5.0)) r.fail("/targets/speed_mps", "must be in (0, 5) m/s");
    if (!(c.target_turn_rate_radps > 0.0 && c.target_turn_rate_radps < 3.0))
        r.fail("/targets/turn_rate_dps", "must be in (0, 172) deg/s");

    const json& params = r.member(doc, "", "parameters");
    if (!params.is_object()) r.fail("/parameters", "expected an object");
    for (const auto& [key, value] : params.items()) {
        bool known = false;
        for (const Field& f : kFields) known = known || key == f.name;
        if (!known) r.fail("/parameters/" + key, "unknown parameter");
    }
    for (const Field& f : kFields) {
        const std::string at = std::string("/parameters/") + f.name;
        const json& p = r.member(params, "/parameters", f.name);
        CalibrationEntry e{f.name, r.string(p, at, "unit"), r.string(p, at, "meaning"), r.string(p, at, "source"),
                           r.number(p, at, "value"), r.number(p, at, "min"), r.number(p, at, "max")};
        if (!(e.min >= f.hard_min && e.max <= f.hard_max && e.min <= e.max)) {
            std::ostringstream m;
            m << "bounds [" << e.min << ", " << e.max << "] must lie within [" << f.hard_min << ", " << f.hard_max << "]";
            r.fail(at + "/min", m.str());
        }
        if (!(e.value >= e.min && e.value <= e.max)) {
            std::ostringstream m;
            m << e.value << " is outside its bounds [" << e.min << ", " << e.max << "]";
            r.fail(at + "/value", m.str());
        }
        f.set(c, e.value * f.scale);
        c.entries.push_back(std::move(e));
    }
    if (doc.contains("controller_conditions")) {
        const json& cc = doc.at("controller_conditions");
        if (!cc.is_object()) r.fail("/controller_conditions", "expected an object");
        for (const auto& [key, value] : cc.items()) {
            if (!value.is_number()) r.fail("/controller_conditions/" + key, "expected a number");
            c.controller_conditions[key] = value.get<double>();
        }
    }
    // Rails and joint limits are the robot's, not a calibration's.
    c.wheel.hydraulic.valve.rail_v = 12.0;
    c.leg.hydraulic.valve.rail_v = 12.0;
    c.leg.hip_min_rad = -100.0 * kDeg;
    c.leg.hip_max_rad = 100.0 * kDeg;
    c.leg.knee_min_rad = -170.0 * kDeg;
    c.leg.knee_max_rad = -5.0 * kDeg;
    if (!(c.wheel.hydraulic.valve.dead_band_v < c.wheel.hydraulic.valve.rail_v))
        r.fail("/parameters/wheel.valve.dead_band_v", "must be below the 12 V rail");
    try {
        derive_drive_limits(c, kDefaultGeometry);
    } catch (const std::logic_error& e) {
        // The parameters are each plausible but cannot meet the open-loop targets together.
        r.fail("/targets", std::string(e.what()) + " (the ground and drive parameters cannot meet the targets)");
    }
    return c;
}

PlantCalibration load_calibration_file(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "(file)", "cannot open the calibration file");
    std::stringstream text;
    text << in.rdbuf();
    return parse_calibration(text.str(), path);
}

}  // namespace mht::sim
