// One simulated run: plant, sensors, scenario and operator, advanced by the in-process HAL
// (sim_hal.cpp) while the firmware's run_app() drives the loop unchanged.
//
// Time: the run starts with the posture set-up (mode POSTURE) at session time 0; the
// manoeuvre (mode FOLLOW) starts at setup_duration_s, which is manoeuvre time 0. The leader
// path, the metrics and the time series count in manoeuvre time.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "firmware/core/step_io.hpp"
#include "firmware/math/q16.hpp"
#include "host_sim/faults/fault_plan.hpp"
#include "host_sim/faults/leader_fault_filter.hpp"
#include "host_sim/plant/plant.hpp"
#include "host_sim/plant/skid_steer_plant.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sensors/imu_sensor.hpp"
#include "host_sim/sensors/joint_encoders.hpp"
#include "host_sim/sensors/leader_camera.hpp"
#include "host_sim/sensors/leader_sensor.hpp"
#include "host_sim/sim/param_overrides.hpp"
#include "host_sim/sim/sample_row.hpp"

namespace mht::sim {

// Builds the plant for a run; empty = the kinematic SkidSteerPlant ("--plant kinematic").
// mht_sim sets it to host_sim/mujoco's make_mujoco_plant for "--plant mujoco".
using PlantFactory = std::function<std::unique_ptr<Plant>(
    const PlantCalibration&, const RobotGeometry&, const TerrainProfile&, const PostureSpec& initial,
    double substep_s)>;

struct SimConfig {
    Scenario scenario;
    PlantCalibration calibration;
    uint64_t seed = 1;
    double substep_s = 0.001;
    double heartbeat_period_s = 0.05;  // operator setpoint/heartbeat frames
    PlantFactory make_plant = nullptr;
    ControllerKind controller = ControllerKind::Paper;  // --controller, sent with the setpoints
    LeaderSensorFactory make_leader_sensor = nullptr;  // --sensor; empty = the noise model
    std::vector<FaultSpec> faults{};  // --fault (host_sim/faults/)
    // Firmware parameters the operator writes first (param_overrides.hpp): the calibration's
    // controller conditions, then --params. POSTURE is requested once they are sent.
    ParamWrites param_writes{};
};

class SimSession {
public:
    explicit SimSession(SimConfig config);

    // --- the HAL's side ---
    uint32_t now_us() const;
    void advance_tick();  // one control period of plant time
    bool running() const { return tick_ < total_ticks_; }
    // Ends the run after the tick in progress (SIGINT): the rows so far are the run's.
    void stop() { total_ticks_ = tick_; }
    double total_time_s() const;  // set-up + manoeuvre, s (what stop() has not shortened)
    void fill_inputs(StepInputs<Q16>& in);
    // firmware_bus_off_count: FirmwareStatus.bus_off_count as the plant's node last read it.
    void take_outputs(const StepOutputs<Q16>& out, int firmware_bus_off_count = 0);

    // --- results ---
    // Called with each sample as it is recorded (the program streams it to --out).
    void set_row_hook(std::function<void(const SampleRow&)> hook) { row_hook_ = std::move(hook); }
    const std::vector<SampleRow>& rows() const { return rows_; }
    const SimConfig& config() const { return config_; }
    const Plant& plant() const { return *plant_; }
    double session_time_s() const;
    double manoeuvre_time_s() const { return session_time_s() - config_.scenario.setup_duration_s; }

    // --- injected faults, for the bus between the plant's nodes and the firmware ---
    const FaultPlan& faults() const { return faults_; }
    bool operator_alive() const { return !faults_.operator_silent(manoeuvre_time_s()); }
    bool bus_off() const { return faults_.bus_off(manoeuvre_time_s()); }

private:
    struct Geometry {
        double range_m, bearing_rad;
    };
    Geometry leader_geometry(double manoeuvre_t) const;
    LeaderTruth leader_truth(double manoeuvre_t) const;  // for the leader sensor

    SimConfig config_;
    std::unique_ptr<Plant> plant_;
    ImuSensor imu_;
    JointEncoders encoders_;
    std::unique_ptr<LeaderSensor> camera_;
    FaultPlan faults_;
    LeaderFaultFilter leader_faults_;
    std::array<bool, kJointCount> jammed_{};
    int64_t tick_ = 0;
    int64_t total_ticks_ = 0;
    int64_t follow_tick_ = 0;
    std::vector<SampleRow> rows_;
    std::function<void(const SampleRow&)> row_hook_;
    // What this tick's inputs held, for the record.
    double meas_range_ = 0.0, meas_bearing_ = 0.0, meas_age_ = 0.0;
    bool meas_present_ = false;
};

// The session the in-process HAL drives; set by mht_sim (or a test) before run_app().
void install_session(SimSession* session);
SimSession* installed_session();

}  // namespace mht::sim
