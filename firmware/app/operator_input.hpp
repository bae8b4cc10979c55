// The operator input service: e-stop, mode requests, formation and posture setpoints, and the
// command watchdog. ESTOP latches the e-stop level until an accepted Reset request; a mode
// request is an event handed to the step once; setpoints are held; command_age_us is the
// watchdog's age, fed only by accepted setpoint and heartbeat frames.
#pragma once

#include <cstdint>

#include "firmware/can/can_receiver.hpp"
#include "firmware/can/command_watchdog.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/math/q16.hpp"

namespace mht {

class OperatorInput {
public:
    OperatorInput();

    // The posture setpoint in force until the operator sends one (Params::posture_default).
    void use_posture_default(const PostureSetpoint<Q16>& posture) { command_.posture = posture; }

    // Every accepted frame (a command feeds the watchdog); false when it was not an operator
    // message this service acts on.
    bool on_frame(const can::RxResult& r, uint32_t now_us);

    // This tick's commands and command age; consumes the pending mode request.
    void fill(StepInputs<Q16>& in, uint32_t now_us);

    bool estop_latched() const { return estop_; }

private:
    can::CommandWatchdog watchdog_;
    OperatorCommands<Q16> command_{};
    bool estop_ = false;
};

}  // namespace mht
