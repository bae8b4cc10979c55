// Parses `--fault SPEC` (fault_spec.hpp). A bad SPEC throws FaultSpecError whose message names
// the SPEC and what is wrong with it ("--fault 'frame-loss=1.5': P must be in [0, 1]"); the
// programs exit 2 with it.
//
//   occlusion@T+D  frame-loss=P  outliers=P  latency=S  stuck-joint=NAME@T
//   encoder-dropout=NAME@T  imu-dropout@T  heartbeat-loss@T  bus-off@T+D
// T: manoeuvre time, s (may be negative: the set-up); D, S >= 0 (D > 0); P in [0, 1];
// NAME: FL_hip ... RR_wheel (firmware/robot/conventions.hpp).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "host_sim/cli/errors.hpp"
#include "host_sim/faults/fault_spec.hpp"

namespace mht::sim {

class FaultSpecError : public cli::BadInput {
public:
    using cli::BadInput::BadInput;
};

FaultSpec parse_fault_spec(const std::string& text);

// Every SPEC of a run; also refuses a rate fault given twice (frame-loss twice: which P?).
std::vector<FaultSpec> parse_fault_specs(const std::vector<std::string>& texts);

}  // namespace mht::sim
