#include "host_sim/can/in_process_bus.hpp"

#include <cmath>

#include "firmware/core/time_units.hpp"

namespace mht::hostcan {

InProcessBus::InProcessBus(sim::SimSession& session, ControlStep<Q16>* step)
    : session_(session),
      step_(step),
      plant_(static_cast<int>(std::lround(session.config().heartbeat_period_s / kControlPeriodS))),
      loss_(session.faults().frame_loss(), session.config().seed) {
    if (step_ != nullptr) firmware_.use_posture_default(step_->params().posture_default);
    firmware_.set_report_every_tick(true);  // as mht_fw_host in lockstep
    // One boot, keyed before the first frame: the simulated operator signs its commands as
    // mht_plant's does over vcan (the key never leaves this process: the development key).
    firmware_.set_auth_key(kDevelopmentKey, kInProcessEpoch);
    plant_.set_command_key(kDevelopmentKey);
    plant_.set_auth_session(kInProcessEpoch, 0);
}

void InProcessBus::read_inputs(StepInputs<Q16>& in) {
    ++tick_;
    session_.fill_inputs(plant_values_);
    plant_.begin_tick();
    const uint32_t now = session_.now_us();
    if (session_.bus_off() != bus_off_) {
        bus_off_ = !bus_off_;
        firmware_.set_bus_off(bus_off_, now);
    }
    can::CanFrame frames[PlantNode::kMaxFramesPerTick];
    const int n = plant_.sensor_frames(plant_values_, tick_, session_.operator_alive(), frames);
    for (int i = 0; i < n; ++i)
        if (!bus_off_ && !loss_.drops(frames[i])) bus_.a.send(frames[i]);
    can::CanFrame f;
    while (bus_.b.receive(f, 0)) {
        firmware_.receive(f, now);
        ++frames_;
    }
    if (step_ != nullptr) firmware_.serve_params(*step_);
    firmware_.fill_inputs(in, now);
}

void InProcessBus::write_outputs(const StepOutputs<Q16>& out) {
    can::CanFrame frames[CanIo::kMaxTxFrames];
    const int n = firmware_.make_frames(out, 0, frames, CanIo::kMaxTxFrames);
    for (int i = 0; i < n; ++i)
        if (!bus_off_) bus_.b.send(frames[i]);
    can::CanFrame f;
    const uint32_t now = session_.now_us();
    while (bus_.a.receive(f, 0)) {
        plant_.receive(f, now);
        ++frames_;
    }
    plant_.expire_voltages(now);
    session_.take_outputs(plant_.outputs(), plant_.firmware_bus_off_count());
}

}  // namespace mht::hostcan
