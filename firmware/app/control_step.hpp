// The control step: one call per control period (kControlRateHz) turns the tick's inputs into
// the 12 joint voltages, the status and the telemetry. Allocation-free, no virtual calls; the
// state lives in the stages (make the step static on the target so the stack holds only the
// tick's temporaries).
//
// run() is a sequencer of stages (firmware/app/stages/), each owning its state and publishing
// one output struct, in this order:
//   1. input monitor     freshness, bus-off hold, every fault            InputHealth
//   2. state estimator   attitude, legs, posture, odometry               StateEstimate
//   3. mode machine      reset, e-stop, faults, operator request, leader (mode_machine.hpp)
//   4. leader front end  new frame, capture-to-capture dt, the gate      LeaderUpdate
//   5. follower          paper law or enhanced follower -> (v_d, omega_d) FollowerOutput
//   6. posture           clamped setpoint, posture law                   PostureCommand
//   7. mixer             desired joint rates                             Telemetry::joint_rate_cmd
//   8. joint PID         voltages                                        JointPidOutput
// IDLE, FAULT, ESTOP and a bus hold: all voltages 0, PID and followers reset (stages 5-8 skipped).
#pragma once

#include <cstdint>

#include "firmware/app/mode_machine.hpp"
#include "firmware/app/stage_probe.hpp"
#include "firmware/params/param_validation.hpp"
#include "firmware/params/params.hpp"
#include "firmware/app/stages/follower.hpp"
#include "firmware/app/stages/input_monitor.hpp"
#include "firmware/app/stages/leader_front_end.hpp"
#include "firmware/app/stages/mixer.hpp"
#include "firmware/app/stages/posture_stage.hpp"
#include "firmware/app/stages/state_estimator.hpp"
#include "firmware/control/joint_pid.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/core/time_units.hpp"
#include "firmware/math/q16.hpp"

namespace mht {

// Probe: stage_probe.hpp (the product: NoStageProbe, no code).
template <class T, class Probe = NoStageProbe>
class ControlStep {
public:
    // An invalid set is refused as set_params() would refuse it: the step then runs on
    // default_params() and init_status() says why.
    explicit ControlStep(const Params<T>& params);

    void run(const StepInputs<T>& in, StepOutputs<T>& out);

    // Validated as a whole; on failure nothing changes and the status names the field.
    ParamStatus set_params(const Params<T>& params);
    const Params<T>& params() const { return params_; }
    ParamStatus init_status() const { return init_status_; }
    Mode mode() const { return machine_.mode(); }

private:
    void apply(const Params<T>& params);
    void stop();

    Params<T> params_;
    ParamStatus init_status_{};
    InputTimeoutsUs timeouts_{};
    T period_ = num<T>(kControlPeriodS);

    InputMonitor<T> monitor_{};
    StateEstimator<T> estimator_{};
    ModeMachine machine_{};
    LeaderFrontEnd<T> leader_{};
    Follower<T> follower_{};
    JointRatePid<T> pid_{};
};

template <class T, class Probe>
ControlStep<T, Probe>::ControlStep(const Params<T>& params)
    : params_(default_params<T>()), init_status_(validate_params(params)) {
    apply(init_status_.ok() ? params : default_params<T>());
}

template <class T, class Probe>
ParamStatus ControlStep<T, Probe>::set_params(const Params<T>& params) {
    const ParamStatus s = validate_params(params);
    if (s.ok()) apply(params);
    return s;
}

template <class T, class Probe>
void ControlStep<T, Probe>::apply(const Params<T>& params) {
    params_ = params;
    params_.pid.dt = period_;  // the PID runs once per period, whatever the set said
    params_.lf.dt = period_;   // replaced per frame by the follower
    timeouts_.joints = seconds_to_us(params_.timeout.joints);
    timeouts_.imu = seconds_to_us(params_.timeout.imu);
    timeouts_.leader = seconds_to_us(params_.timeout.leader);
    timeouts_.command = seconds_to_us(params_.timeout.command);
    timeouts_.stuck = seconds_to_us(params_.stuck.time);
    timeouts_.following = seconds_to_us(params_.follow.time);
}

template <class T, class Probe>
void ControlStep<T, Probe>::stop() {
    pid_.reset();
    follower_.stop();
    monitor_.record_stop();
}

template <class T, class Probe>
void ControlStep<T, Probe>::run(const StepInputs<T>& in, StepOutputs<T>& out) {
    Probe::begin();
    // Every field of `out` is written below (the stop path clears what it does not set), so
    // it is not zeroed first.
    const Mode previous = machine_.mode();
    const InputHealth& health = monitor_.observe(in, params_, timeouts_);
    Probe::end(StageId::Inputs);
    const StateEstimate<T>& est = estimator_.update(in, health, params_, period_);
    Probe::end(StageId::Estimator);
    const ModeEvent requested = request_event(in.command.mode_request);
    const bool monitoring = is_active(previous) || requested == ModeEvent::RequestPosture ||
                            requested == ModeEvent::RequestFollow;
    const FaultCode fault = monitor_.judge(in, monitoring, est.attitude_ready, params_, timeouts_);
    out.telemetry.posture = est.posture;

    const LeaderUpdate& leader = leader_.update(in.leader, in.command.controller == ControllerKind::Paper,
                                                params_.gate, timeouts_.leader);
    const Mode mode = machine_.step(TickEvents{in.command.mode_request, in.command.estop, fault, leader.event});
    out.status.mode = mode;
    out.status.fault = machine_.fault();
    if (!is_active(mode) || health.bus_hold) {
        stop();
        for (T& v : out.voltage) v = zero<T>();
        out.status.limit_flags = 0;
        const PostureEstimate<T> posture = out.telemetry.posture;
        out.telemetry = Telemetry<T>{};
        out.telemetry.posture = posture;
        Probe::end(StageId::Inputs);
        return;
    }
    Probe::end(StageId::Inputs);

    const PostureSetpoint<T> setpoint = clamp_posture_setpoint(in.command.posture, params_.posture_limits);
    uint32_t flags = follower_.update(mode, previous, in, leader_, est, setpoint, params_, timeouts_.leader, period_);
    const FollowerOutput<T>& drive = follower_.output();
    Probe::end(StageId::Follower);
    const PostureCommand<T> posture = posture_stage(params_, setpoint, est, period_);
    flags |= posture.limit_flags;
    Probe::end(StageId::Posture);
    T (&desired)[kJointCount] = out.telemetry.joint_rate_cmd;
    mix_joint_rates(params_, posture, drive.v_cmd, drive.omega_cmd, desired);
    Probe::end(StageId::Mixer);

    const JointPidOutput<T> v = pid_.step(params_.pid, desired, in.joints.value.rate, in.joints.value.valid);
    monitor_.record_drive(desired, v.voltage);
    flags |= v.limit_flags;
    for (int j = 0; j < kJointCount; ++j) out.voltage[j] = v.voltage[j];

    Telemetry<T>& tm = out.telemetry;  // the follower's and the estimator's outputs
    tm.e_x = drive.e_x;
    tm.e_y = drive.e_y;
    tm.v_cmd = drive.v_cmd;
    tm.omega_cmd = drive.omega_cmd;
    tm.v_est = est.v_odometry;
    tm.omega_est = est.omega_gyro;
    out.status.limit_flags = flags;
    Probe::end(StageId::Pid);
}

extern template class ControlStep<Q16>;
extern template class ControlStep<float>;
extern template class ControlStep<double>;

}  // namespace mht
