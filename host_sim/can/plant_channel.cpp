#include "host_sim/can/plant_channel.hpp"

#include <cmath>
#include <iostream>

#include "firmware/core/time_units.hpp"

namespace mht::hostcan {

PlantChannel::PlantChannel(sim::SimSession& session, const std::string& iface, const security::SipHashKey& key,
                           bool lockstep)
    : session_(session),
      bus_(iface),
      node_(static_cast<int>(std::lround(session.config().heartbeat_period_s / kControlPeriodS))),
      loss_(session.faults().frame_loss(), session.config().seed),
      lockstep_(lockstep) {
    node_.set_command_key(key);
    node_.set_operator_last(!lockstep);
    for (const auto& [id, value] : session.config().param_writes) node_.queue_param_write(id, value);
}

bool PlantChannel::take(int timeout_ms, double log_time_s) {
    can::CanFrame f;
    if (!bus_.receive(f, timeout_ms)) return false;
    if (log_) log_->write(log_time_s, f);
    if (!session_.bus_off()) node_.receive(f, session_.now_us());
    return true;
}

void PlantChannel::challenge_firmware() {
    // Real time: the firmware answers at its next tick. Lockstep: its boot announcement
    // (nonce 0) is the session; a challenge would wait for the first tick.
    if (lockstep_) return;
    can::CanFrame challenge;
    const auto now = std::chrono::steady_clock::now();
    if (now >= next_challenge_ && node_.auth_challenge(challenge)) {
        bus_.send(challenge);
        next_challenge_ = now + std::chrono::milliseconds(200);
    }
}

void PlantChannel::send_tick(int64_t tick, bool operator_silent, double log_time_s) {
    session_.fill_inputs(in_);
    const bool alive = session_.operator_alive() && !operator_silent;
    node_.begin_tick();
    can::CanFrame frames[PlantNode::kMaxFramesPerTick];
    const int n = node_.sensor_frames(in_, tick, alive, frames);
    for (int i = 0; i < n; ++i) {
        if (session_.bus_off() || loss_.drops(frames[i])) continue;
        if (!bus_.send(frames[i])) std::cerr << "mht_plant: CAN send failed on " << bus_.iface() << "\n";
        if (log_) log_->write(log_time_s, frames[i]);
    }
}

void PlantChannel::finish_tick() {
    node_.expire_voltages(session_.now_us());
    session_.take_outputs(node_.outputs(), node_.firmware_bus_off_count());
}

}  // namespace mht::hostcan
