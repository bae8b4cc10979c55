// Firmware parameters a run writes before it starts: its calibration's controller conditions
// (PlantCalibration::controller_conditions) and a user's parameter file (mht_sim --params).
// The simulated operator sends them over the bus as authenticated ParamWrite frames, as
// `mht_ctl param set` would, so the firmware takes them through its own validation.
//
// Parameter file: a JSON object of name -> value, e.g. {"lf.kp_x": 0.7, "lf.kp_y": 0.4}, names
// as `mht_ctl param list` prints them; a value outside the parameter's range, an unknown name
// or a non-number exits 2 naming file, line and field.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "firmware/math/q16.hpp"

namespace mht::sim {

using ParamWrites = std::vector<std::pair<uint8_t, Q16>>;

// name -> (id, value), checked against the parameter table; `source` names the origin in
// errors. Throws InputError.
ParamWrites resolve_param_writes(const std::map<std::string, double>& values, const std::string& source);
// Reads a parameter file (format above).
std::map<std::string, double> load_param_file(const std::string& path);

}  // namespace mht::sim
