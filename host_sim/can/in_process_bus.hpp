// The in-process run's data path (mht_sim's HAL, host_sim/sim/sim_hal.cpp): the session's
// sensor and operator values become frames through the plant's CAN node (plant_node.hpp),
// cross an in-memory bus, and reach the step through the firmware's CanIo; the step's outputs
// go back the same way. It is the lockstep HIL computation (mht_plant + mht_fw_host over vcan)
// in one process: the same codec, the same quantisation, the same frame order, so both runs
// give the same metrics for the same seed.
//
// Injected faults on the bus (--fault): frame-loss drops sensor frames on their way to the
// firmware; bus-off@T+D moves no frame either way in [T, T+D) and tells the firmware's CanIo
// (set_bus_off), as a CAN controller's error state would; heartbeat-loss silences the
// operator's frames at the plant node. The plant's actuator nodes zero a leg's voltages 50 ms
// after its last JointVoltageCmd (PlantNode::expire_voltages).
#pragma once

#include <cstdint>

#include "firmware/app/can_io.hpp"
#include "firmware/core/step_io.hpp"
#include "host_sim/can/memory_bus.hpp"
#include "host_sim/can/plant_node.hpp"
#include "host_sim/faults/frame_loss.hpp"
#include "host_sim/sim/sim_session.hpp"

namespace mht::hostcan {

class InProcessBus {
public:
    // The step whose parameters the firmware side serves (app_control_step()); may be null.
    InProcessBus(sim::SimSession& session, ControlStep<Q16>* step);

    // hal::read_inputs: the plant's frames of this tick, decoded by the firmware side.
    void read_inputs(StepInputs<Q16>& in);
    // hal::write_outputs: the firmware's frames of this tick, decoded by the plant side.
    void write_outputs(const StepOutputs<Q16>& out);

    uint64_t frames_moved() const { return frames_; }
    uint64_t sensor_frames_lost() const { return loss_.dropped(); }

private:
    sim::SimSession& session_;
    ControlStep<Q16>* step_;
    PlantNode plant_;
    CanIo firmware_;
    MemoryBus bus_;  // a = plant side, b = firmware side
    int64_t tick_ = 0;
    uint64_t frames_ = 0;
    StepInputs<Q16> plant_values_{};
    // Injected faults on the bus (host_sim/faults/): frame-loss on the sensor frames, and
    // bus-off, in which no frame moves either way and the firmware's controller says so.
    sim::SensorFrameLoss loss_;
    bool bus_off_ = false;
};

}  // namespace mht::hostcan
