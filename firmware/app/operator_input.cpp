#include "firmware/app/operator_input.hpp"

namespace mht {

namespace {
using can::Kind;
// The watchdog measures the true age; the step's own timeout.command (a parameter, up to
// 60 s) decides expiry, so CommandWatchdog must not cut the age off earlier than that.
constexpr uint32_t kWatchdogAgeLimitUs = 60000000;
}  // namespace

OperatorInput::OperatorInput() : watchdog_(kWatchdogAgeLimitUs) {
    // Until the operator says otherwise: r_d = 1 m straight ahead. No Params<Q16> built here:
    // its defaults come from doubles, and a static App on the target must not pull soft-float
    // into the image.
    command_.range_d = Q16::one();
}

bool OperatorInput::on_frame(const can::RxResult& r, uint32_t now_us) {
    watchdog_.feed_if_command(r, now_us);
    switch (r.kind) {
        case Kind::Estop:
            estop_ = true;
            return true;
        case Kind::ModeRequest: {
            can::ModeRequestMsg m;
            r.read(m);
            if (m.mode == ModeRequest::Reset) estop_ = false;
            // Reset outranks any other request in the same tick.
            if (command_.mode_request != ModeRequest::Reset) command_.mode_request = m.mode;
            return true;
        }
        case Kind::FormationSetpoint: {
            can::FormationSetpointMsg m;
            r.read(m);
            command_.range_d = m.range;
            command_.bearing_d = m.bearing;
            command_.turn_override = m.turn_override;
            command_.controller = m.controller;
            return true;
        }
        case Kind::PostureSetpoint: {
            can::PostureSetpointMsg m;
            r.read(m);
            command_.posture = {m.pitch, m.roll, m.height, m.wheel_separation};
            return true;
        }
        default:  // the heartbeat only feeds the watchdog (above)
            return false;
    }
}

void OperatorInput::fill(StepInputs<Q16>& in, uint32_t now_us) {
    in.command = command_;
    in.command.estop = estop_;
    command_.mode_request = ModeRequest::None;  // an event: handed over once
    in.command_age_us = watchdog_.age_us(now_us);
}

}  // namespace mht
