#include "host_sim/can/in_process_bus.hpp"

#include <cmath>

#include "firmware/core/time_units.hpp"
#include "host_sim/can/command_key.hpp"

namespace mht::hostcan {

InProcessBus::InProcessBus(sim::SimSession& session)
    : session_(session),
      plant_(static_cast<int>(std::lround(session.config().heartbeat_period_s / kControlPeriodS))),
      loss_(session.faults().frame_loss(), session.config().seed) {
    // The simulated operator signs its commands as mht_plant's does over vcan, for the boot
    // the firmware is keyed for (the sim board's BoardConfig: the development key).
    plant_.set_command_key(kDevelopmentKey);
    plant_.set_auth_session(kInProcessEpoch, 0);
    for (const auto& [id, value] : session.config().param_writes) plant_.queue_param_write(id, value);
}

void InProcessBus::begin_tick() {
    ++tick_;
    tick_open_ = true;
    session_.fill_inputs(plant_values_);
    plant_.begin_tick();
    bus_off_ = session_.bus_off();
    can::CanFrame frames[PlantNode::kMaxFramesPerTick];
    const int n = plant_.sensor_frames(plant_values_, tick_, session_.operator_alive(), frames);
    for (int i = 0; i < n; ++i)
        if (!bus_off_ && !loss_.drops(frames[i])) bus_.a.send(frames[i]);
}

bool InProcessBus::receive(can::CanFrame& frame, uint32_t& rx_us) {
    if (!bus_.b.receive(frame, 0)) return false;
    rx_us = session_.now_us();
    ++frames_;
    return true;
}

bool InProcessBus::send(const can::CanFrame& frame) {
    if (bus_off_) return false;
    bus_.b.send(frame);
    return true;
}

void InProcessBus::end_tick() {
    if (!tick_open_) return;
    tick_open_ = false;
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
