// What must hold after every control step, whatever the inputs: the safety promises of
// control_step.hpp and mode_machine.hpp, checked by the fuzz targets (abort on violation).
#pragma once

#include "firmware/app/control_step.hpp"
#include "firmware/app/mode_machine.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/math/q16.hpp"
#include "tests/fuzz/fuzz_bytes.hpp"

namespace mht::fuzz {

inline void check_step(Mode previous, const StepInputs<Q16>& in, const StepOutputs<Q16>& out,
                       const ControlStep<Q16>& step) {
    const Mode mode = out.status.mode;
    MHT_FUZZ_CHECK(static_cast<int>(mode) <= static_cast<int>(Mode::Estop));
    MHT_FUZZ_CHECK(mode == step.mode());
    const Q16 v_max = step.params().pid.max_voltage;
    for (int j = 0; j < kJointCount; ++j) {
        const Q16 v = out.voltage[j];
        MHT_FUZZ_CHECK(v <= v_max && v >= -v_max);
        if (!is_active(mode)) MHT_FUZZ_CHECK(v == Q16{});
        // A joint whose encoder is invalid is never driven (the step faults, the PID zeroes).
        if (!in.joints.value.valid[j]) MHT_FUZZ_CHECK(v == Q16{});
    }
    // The e-stop level always wins, and only a reset leaves a latched mode.
    if (in.command.estop) MHT_FUZZ_CHECK(mode == Mode::Estop);
    if (is_latched(previous) && in.command.mode_request != ModeRequest::Reset) {
        MHT_FUZZ_CHECK(is_latched(mode));
    }
    if (previous == Mode::Estop && in.command.mode_request != ModeRequest::Reset) {
        MHT_FUZZ_CHECK(mode == Mode::Estop);
    }
    if (mode == Mode::Fault) MHT_FUZZ_CHECK(out.status.fault != 0);
    // Nothing starts driving the joints without being asked to in this or an earlier tick.
    if (!is_active(previous) && is_active(mode)) {
        const ModeRequest r = in.command.mode_request;
        MHT_FUZZ_CHECK(r == ModeRequest::Posture || r == ModeRequest::Follow);
    }
}

}  // namespace mht::fuzz
