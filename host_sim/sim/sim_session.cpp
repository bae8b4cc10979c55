#include "host_sim/sim/sim_session.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "host_sim/faults/sensor_faults.hpp"
#include "host_sim/plant/kinematic_plant.hpp"

namespace mht::sim {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
SimSession* g_session = nullptr;

Q16 q(double v) { return Q16::from_double(v); }

std::unique_ptr<Plant> make_plant(const SimConfig& c) {
    if (c.make_plant)
        return c.make_plant(c.calibration, kDefaultGeometry, c.scenario.terrain, kNeutralPosture, c.substep_s);
    return std::make_unique<KinematicPlant>(c.calibration, kDefaultGeometry, c.scenario.terrain, kNeutralPosture,
                                            c.substep_s);
}

}  // namespace

void install_session(SimSession* session) { g_session = session; }
SimSession* installed_session() { return g_session; }

SimSession::SimSession(SimConfig config)
    : config_(std::move(config)),
      plant_(make_plant(config_)),
      imu_(config_.seed),
      camera_(config_.make_leader_sensor ? config_.make_leader_sensor(config_.seed)
                                         : std::make_unique<ModelLeaderSensor>(config_.seed)),
      faults_(config_.faults),
      leader_faults_(faults_, config_.seed) {
    const Scenario& s = config_.scenario;
    total_ticks_ = std::llround((s.setup_duration_s + s.duration_s) / kControlPeriodS);
    follow_tick_ = std::llround(s.setup_duration_s / kControlPeriodS);
    rows_.reserve(static_cast<size_t>(total_ticks_) + 1);
}

double SimSession::session_time_s() const { return static_cast<double>(tick_) * kControlPeriodS; }
double SimSession::total_time_s() const { return static_cast<double>(total_ticks_) * kControlPeriodS; }

uint32_t SimSession::now_us() const {
    // Wraps modulo 2^32 like a board's timer.
    return static_cast<uint32_t>(static_cast<uint64_t>(tick_) * static_cast<uint64_t>(1e6 * kControlPeriodS + 0.5));
}

SimSession::Geometry SimSession::leader_geometry(double manoeuvre_t) const {
    const LeaderPose l = config_.scenario.leader.at(manoeuvre_t);
    const PlantState& p = plant_->state();
    const double dx = l.x_m - p.x_m, dy = l.y_m - p.y_m;
    return {std::hypot(dx, dy), std::remainder(std::atan2(dy, dx) - p.heading_rad, 2.0 * M_PI)};
}

LeaderTruth SimSession::leader_truth(double manoeuvre_t) const {
    const LeaderPose l = config_.scenario.leader.at(manoeuvre_t);
    const PlantState& p = plant_->state();
    const Geometry g = leader_geometry(manoeuvre_t);
    return {p.x_m, p.y_m, p.heading_rad, p.attitude.pitch_rad, l.x_m, l.y_m, g.range_m, g.bearing_rad};
}

void SimSession::advance_tick() {
    const double setup = config_.scenario.setup_duration_s;
    const double end = static_cast<double>(tick_ + 1) * kControlPeriodS;
    double t = session_time_s();
    for (int j = 0; j < kJointCount; ++j) {
        const size_t k = static_cast<size_t>(j);
        if (!jammed_[k] && faults_.joint_jammed(j, t - setup)) {
            if (!plant_->jam_joint(j)) throw std::logic_error("stuck-joint: this plant cannot jam a joint");
            jammed_[k] = true;
        }
    }
    // The calibration's set-up rotation (the LMS model's), spread over the set-up.
    plant_->set_yaw_drift(t < setup && setup > 0.0 ? config_.calibration.setup_yaw_rad / setup : 0.0);
    const LeaderPose leader = config_.scenario.leader.at(t - setup);
    plant_->set_leader_position(leader.x_m, leader.y_m);
    // Split the period at camera captures, so each frame sees the geometry of its instant.
    while (camera_->next_capture_time() <= end + 1e-12) {
        const double capture = std::max(t, camera_->next_capture_time());
        plant_->advance(capture - t);
        t = capture;
        camera_->capture(leader_truth(t - setup));
    }
    plant_->advance(end - t);
    ++tick_;
}

void SimSession::fill_inputs(StepInputs<Q16>& in) {
    const double t = session_time_s();
    const Scenario& s = config_.scenario;

    const EncoderReading enc = encoders_.read(plant_->state().q, kControlPeriodS);
    in.joints.present = true;
    in.joints.age_us = 0;
    for (size_t j = 0; j < static_cast<size_t>(kJointCount); ++j) {
        in.joints.value.angle[j] = q(enc.angle_rad[j]);
        in.joints.value.rate[j] = q(enc.rate_radps[j]);
        in.joints.value.valid[j] = true;
    }

    const ImuReading imu = imu_.measure(plant_->imu_truth());
    in.imu.present = true;
    in.imu.age_us = 0;
    for (size_t i = 0; i < 3; ++i) {
        in.imu.value.gyro[i] = q(imu.gyro_radps[i]);
        in.imu.value.accel[i] = q(imu.accel_mps2[i]);
    }

    const std::optional<CameraFrame> frame =
        leader_faults_.apply(camera_->newest_delivered(leader_faults_.sensor_query_time(t)), t - s.setup_duration_s);
    meas_present_ = frame.has_value() && frame->quality > 0;
    if (frame) {
        const double age = t - frame->capture_time_s;
        in.leader.present = true;
        in.leader.age_us = static_cast<uint32_t>(std::llround(age * 1e6));
        in.leader.value.range = q(frame->range_m);
        in.leader.value.bearing = q(frame->bearing_rad);
        in.leader.value.quality = frame->quality;
        in.leader.value.sequence = frame->sequence;
        meas_range_ = frame->range_m;
        meas_bearing_ = frame->bearing_rad;
        meas_age_ = age;
    } else {
        in.leader = {};
    }

    apply_sensor_faults(faults_, t - s.setup_duration_s, in);

    // The operator: POSTURE at power-up, FOLLOW when the set-up time has passed; the
    // setpoints and a heartbeat all along.
    OperatorCommands<Q16>& c = in.command;
    c.mode_request = ModeRequest::None;
    // POSTURE once the parameter writes (one per tick from tick 1) are out.
    const int64_t posture_tick = 1 + static_cast<int64_t>(config_.param_writes.size());
    if (tick_ == posture_tick) c.mode_request = ModeRequest::Posture;
    if (tick_ == std::max<int64_t>(follow_tick_, posture_tick + 1)) c.mode_request = ModeRequest::Follow;
    c.estop = false;
    c.range_d = q(s.range_d_m);
    c.bearing_d = q(s.bearing_d_rad);
    c.posture = {q(s.posture.pitch_rad), q(s.posture.roll_rad), q(s.posture.height_m),
                 q(s.posture.wheel_separation_m)};
    c.turn_override = s.turn_override;
    c.controller = config_.controller;
    in.command_age_us =
        static_cast<uint32_t>(std::llround(std::fmod(t, config_.heartbeat_period_s) * 1e6));
}

void SimSession::take_outputs(const StepOutputs<Q16>& out, int firmware_bus_off_count) {
    JointArray volts{};
    for (size_t j = 0; j < static_cast<size_t>(kJointCount); ++j) volts[j] = out.voltage[j].to_double();
    plant_->set_voltages(volts);

    const Scenario& s = config_.scenario;
    const double mt = manoeuvre_time_s();
    const PlantState& p = plant_->state();
    const LeaderPose l = s.leader.at(mt);
    const Geometry g = leader_geometry(mt);
    const Telemetry<Q16>& tel = out.telemetry;
    const double nan = std::nan("");

    SampleRow r{};
    r.t_s = mt;
    r.leader_x_m = l.x_m;
    r.leader_y_m = l.y_m;
    r.x_m = p.x_m;
    r.y_m = p.y_m;
    r.heading_deg = p.heading_rad * kRadToDeg;
    r.range_m = g.range_m;
    r.bearing_deg = g.bearing_rad * kRadToDeg;
    r.range_meas_m = meas_present_ ? meas_range_ : nan;
    r.bearing_meas_deg = meas_present_ ? meas_bearing_ * kRadToDeg : nan;
    r.leader_age_ms = meas_present_ ? meas_age_ * 1e3 : nan;
    r.range_error_m = g.range_m - s.range_d_m;
    r.bearing_error_deg = std::remainder(g.bearing_rad - s.bearing_d_rad, 2.0 * M_PI) * kRadToDeg;
    r.v_cmd_mps = tel.v_cmd.to_double();
    r.omega_cmd_dps = tel.omega_cmd.to_double() * kRadToDeg;
    r.v_mps = p.v_mps;
    r.omega_dps = p.omega_radps * kRadToDeg;
    const GroundTruth truth = plant_->ground_truth();
    r.pitch_deg = truth.pitch_rad * kRadToDeg;
    r.roll_deg = truth.roll_rad * kRadToDeg;
    r.height_m = truth.height_m;
    r.wheel_separation_m = plant_->wheel_separation_m();
    r.pitch_cmd_deg = s.posture.pitch_rad * kRadToDeg;
    r.roll_cmd_deg = s.posture.roll_rad * kRadToDeg;
    r.height_cmd_m = s.posture.height_m;
    r.wheel_separation_cmd_m = s.posture.wheel_separation_m;
    r.pitch_est_deg = tel.posture.pitch.to_double() * kRadToDeg;
    r.roll_est_deg = tel.posture.roll.to_double() * kRadToDeg;
    r.height_est_m = tel.posture.height.to_double();
    r.e_x_m = tel.e_x.to_double();
    r.e_y_m = tel.e_y.to_double();
    r.mode = out.status.mode;
    r.fault = out.status.fault;
    r.limit_flags = out.status.limit_flags;
    r.bus_off_count = static_cast<uint8_t>(firmware_bus_off_count);
    for (size_t j = 0; j < static_cast<size_t>(kJointCount); ++j) {
        r.joint_rate_cmd[j] = tel.joint_rate_cmd[j].to_double();
        r.joint_rate[j] = p.qdot[j];
        r.joint_voltage[j] = volts[j];
    }
    for (size_t i = 0; i < static_cast<size_t>(kLegCount); ++i) {
        const WheelTruth& w = truth.wheels[i];
        r.slip_long_mps[i] = w.slip_long_mps;
        r.slip_lat_mps[i] = w.slip_lat_mps;
        r.contact_x_m[i] = w.contact_world.x;
        r.contact_y_m[i] = w.contact_world.y;
        r.contact_z_m[i] = w.contact_world.z;
    }
    rows_.push_back(r);
    if (row_hook_) row_hook_(rows_.back());
}

}  // namespace mht::sim
