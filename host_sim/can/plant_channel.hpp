// One robot's side of mht_plant: its CAN interface, the plant's nodes on it (plant_node.hpp),
// its candump -L log and the bus faults injected into its run, for its session. A single run
// has one; a formation (--formation) one per robot, each on its own interface, as each real
// robot has its own bus (README.md, "Formations over vcan").
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "firmware/can/can_frame.hpp"
#include "host_sim/can/candump_log.hpp"
#include "host_sim/can/plant_node.hpp"
#include "host_sim/can/socketcan_bus.hpp"
#include "host_sim/faults/frame_loss.hpp"
#include "host_sim/sim/sim_session.hpp"

namespace mht::hostcan {

class PlantChannel {
public:
    // Throws CanError naming the interface. lockstep: the operator's frames come first in a tick.
    PlantChannel(sim::SimSession& session, const std::string& iface, const security::SipHashKey& key, bool lockstep);
    // Every frame from then on goes to a candump -L log at path; throws std::runtime_error
    // when it cannot be created.
    void open_log(const std::string& path) { log_.emplace(path, bus_.iface()); }

    const std::string& iface() const { return bus_.iface(); }
    const PlantNode& node() const { return node_; }

    // One frame from the bus within timeout_ms: logged at log_time_s and handed to the plant's
    // nodes (ignored while an injected bus-off lasts: the plant plays it, vcan has none).
    bool take(int timeout_ms, double log_time_s);

    // Before the first tick: the firmware has announced itself (lockstep) and said which boot
    // epoch to sign for. Real time: challenge_firmware() asks it (every 200 ms at most).
    bool firmware_ready() const { return (!lockstep_ || node_.firmware_seen()) && node_.auth_session_known(); }
    void challenge_firmware();

    // A tick, after the session advanced: the sensor and operator frames go out (an injected
    // frame-loss or bus-off drops them); operator_silent = --operator-silent-after has passed.
    void send_tick(int64_t tick, bool operator_silent, double log_time_s);
    bool tick_complete() const { return node_.tick_complete(); }  // lockstep: the four voltages are in
    // The tick's end: the actuator nodes' timeout, then the session takes the firmware's outputs.
    void finish_tick();

private:
    sim::SimSession& session_;
    SocketCanBus bus_;
    std::optional<CandumpLog> log_;
    PlantNode node_;
    sim::SensorFrameLoss loss_;
    bool lockstep_;
    StepInputs<Q16> in_{};
    std::chrono::steady_clock::time_point next_challenge_{};
};

}  // namespace mht::hostcan
