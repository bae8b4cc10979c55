// The App: the firmware, the same on every board. It owns the control step and the CAN I/O
// services and is the only thing a board runs:
//
//   App& app = the_app();  app.boot();  while (hal::running()) app.tick();   (run_app())
//
// boot(): the board's peripherals (hal::init), the command key and boot epoch and the saved
// parameters from the board's flash (or a RAM key), then the boot announcement.
// tick(), once per control period:
//   wait for the tick -> receive every frame (gate, decoder, services) -> bus-off state ->
//   parameter requests applied (between ticks: never in the receive path) -> StepInputs ->
//   ControlStep::run -> frames sent -> watchdog -> indicator.
#pragma once

#include <cstdint>

#include "firmware/app/app_loop.hpp"
#include "firmware/app/board.hpp"
#include "firmware/app/can_io.hpp"
#include "firmware/app/control_step.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/math/q16.hpp"

namespace mht {

class App {
public:
    App();

    void boot();
    void tick();

    // What the step saw and answered in the last tick (PIL recording, tests).
    const StepInputs<Q16>& inputs() const { return inputs_; }
    const StepOutputs<Q16>& outputs() const { return outputs_; }
    const CanIo& io() const { return io_; }
    Mode mode() const { return step_.mode(); }
    uint32_t tx_failures() const { return tx_failures_; }

private:
    void send(const can::CanFrame* frames, int n);

    ControlStep<Q16> step_;
    CanIo io_;
    StepInputs<Q16> inputs_;
    StepOutputs<Q16> outputs_;
    can::CanFrame frames_[CanIo::kMaxTxFrames];
    uint32_t tx_failures_ = 0;
};

// The one App (static storage: the step's state and a tick's I/O are a few KiB, and the main
// stack on the target is small).
App& the_app();

}  // namespace mht
