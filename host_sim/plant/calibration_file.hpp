// Reading a calibration file (format: calibration_file.cpp's header).
#pragma once

#include <string>

#include "host_sim/plant/calibration.hpp"

namespace mht::sim {

// `file` names the text in error messages. Throws InputError.
PlantCalibration parse_calibration(const std::string& text, const std::string& file);
PlantCalibration load_calibration_file(const std::string& path);

}  // namespace mht::sim

namespace mht::sim {

// The files in host_sim/plant/calibrations/, compiled in (builtin_calibrations.cpp.in).
struct BuiltinCalibration {
    const char* name;
    const char* text;
};
struct BuiltinCalibrationList {
    const BuiltinCalibration* first;
    int count;
    const BuiltinCalibration* begin() const { return first; }
    const BuiltinCalibration* end() const { return first + count; }
};
BuiltinCalibrationList builtin_calibrations();

}  // namespace mht::sim
