// The in-process run's CAN bus (mht_sim's HAL, host_sim/sim/sim_hal.cpp): the session's
// sensor and operator values become frames through the plant's CAN node (plant_node.hpp) and
// cross an in-memory bus to the firmware's App, whose frames go back the same way. It is the
// lockstep HIL computation (mht_plant + mht_fw_host over vcan) in one process: the same
// codec, the same quantisation, the same frame order, so both runs give the same metrics for
// the same seed.
//
// Injected faults on the bus (--fault): frame-loss drops sensor frames on their way to the
// firmware; bus-off@T+D moves no frame either way in [T, T+D) and the firmware's controller
// says so (hal::can_bus_off); heartbeat-loss silences the operator's frames at the plant node.
// The plant's actuator nodes zero a leg's voltages 50 ms after its last JointVoltageCmd
// (PlantNode::expire_voltages), and all of them on an ESTOP frame until a Reset request.
#pragma once

#include <cstdint>

#include "firmware/can/can_frame.hpp"
#include "firmware/core/step_io.hpp"
#include "host_sim/can/memory_bus.hpp"
#include "host_sim/can/plant_node.hpp"
#include "host_sim/faults/frame_loss.hpp"
#include "host_sim/sim/sim_session.hpp"

namespace mht::hostcan {

class InProcessBus {
public:
    explicit InProcessBus(sim::SimSession& session);

    // hal::wait_for_tick, after the session's time advanced: the plant's frames of this tick
    // set off towards the firmware.
    void begin_tick();
    // The firmware's side (hal::can_receive, can_send, can_bus_off).
    bool receive(can::CanFrame& frame, uint32_t& rx_us);
    bool send(const can::CanFrame& frame);
    bool bus_off() const { return bus_off_; }
    // hal::running, before the session is asked: the firmware's frames of the last tick reach
    // the plant and the session takes the plant's outputs. Once per tick.
    void end_tick();

    uint64_t frames_moved() const { return frames_; }
    uint64_t sensor_frames_lost() const { return loss_.dropped(); }

private:
    sim::SimSession& session_;
    PlantNode plant_;
    MemoryBus bus_;  // a = plant side, b = firmware side
    int64_t tick_ = 0;
    bool tick_open_ = false;
    uint64_t frames_ = 0;
    StepInputs<Q16> plant_values_{};
    // Injected faults on the bus (host_sim/faults/): frame-loss on the sensor frames, and
    // bus-off, in which no frame moves either way and the firmware's controller says so.
    sim::SensorFrameLoss loss_;
    bool bus_off_ = false;
};

}  // namespace mht::hostcan
