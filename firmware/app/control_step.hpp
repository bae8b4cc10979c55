// The control step: one call per control period (kControlRateHz) turns the tick's inputs into
// the 12 joint voltages, the status and the telemetry. Allocation-free, no virtual calls; the
// state lives in the object (make it static on the target so the stack holds only the tick's
// temporaries).
//
// Inside, in this order:
//   0. CAN bus-off (StepInputs::bus_off): while off, and for one sensor timeout after, stale
//      sensors are the bus's doing: no sensor fault, zero voltages, the mode held; the
//      command watchdog still ends a bus-off that outlasts it (its safe stop and code).
//   1. Staleness by age, IMU plausibility and the stuck-joint check (fault_monitor.hpp), while
//      the step drives the joints or is asked to start driving them.
//   2. Estimate: attitude filter on every fresh, plausible IMU sample (held over an
//      implausible one, reset when the IMU is stale, so a gap never integrates; InvalidInput
//      while driving if no sample has yet looked like gravity); leg FK, height, wheel
//      positions.
//   3. Mode machine (mode_machine.hpp): reset, e-stop, faults, operator request, leader.
//   4. Leader-follower (FOLLOW): the law runs once per NEW leader frame (a sequence number not
//      seen before, quality > 0, age <= timeout.leader, and for the paper's law passed by the
//      plausibility gate, leader_measurement_gate.hpp), with dt = the time between the two
//      frames' captures (from the ages). Between frames v_d and omega_d are held (zero-order
//      hold). Entering FOLLOW resets the law, so no integral or derivative spans a gap.
//      LEADER_LOST: v_d and omega_d ramp to zero within stop.max_accel / stop.max_turn_accel.
//      POSTURE: v_d = omega_d = 0.
//      OperatorCommands::controller == Enhanced replaces the paper's law by the enhanced
//      follower (enhanced_follower.hpp), which runs every tick (estimator, shaping); a change
//      of controller resets both.
//   5. Posture law (posture_law.hpp) on the operator's setpoint clamped to setpoint limits.
//   6. Mix: wheel rates = contact-slip compensation + eqs. 9-10 of (v_d, omega_d).
//   7. Joint PID -> voltages.
// IDLE, FAULT, ESTOP: all voltages 0, PID and leader-follower reset.
#pragma once

#include <cstdint>

#include "firmware/estimation/fault_monitor.hpp"
#include "firmware/app/mode_machine.hpp"
#include "firmware/app/param_validation.hpp"
#include "firmware/app/params.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/core/time_units.hpp"
#include "firmware/control/diff_drive.hpp"
#include "firmware/control/enhanced_follower.hpp"
#include "firmware/control/joint_pid.hpp"
#include "firmware/control/leader_follower.hpp"
#include "firmware/control/leader_measurement_gate.hpp"
#include "firmware/control/posture_law.hpp"
#include "firmware/control/wheel_compensation.hpp"
#include "firmware/estimation/attitude_filter.hpp"
#include "firmware/estimation/posture_estimate.hpp"
#include "firmware/math/q16.hpp"

namespace mht {

template <class T>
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
    struct LeaderUpdate {
        bool new_frame = false;
        LeaderEvent event = LeaderEvent::None;
        uint32_t frame_dt_us = 0;  // capture-to-capture time since the last acted frame
    };

    void apply(const Params<T>& params);
    LeaderUpdate track_leader(const Input<LeaderMeasurement<T>>& leader, bool gated);
    FaultCode detect_fault(const StepInputs<T>& in, bool monitoring, bool stale_excused);
    void drive_command(Mode mode, Mode previous, const StepInputs<T>& in,
                       const LeaderUpdate& leader, uint32_t& flags);
    PostureSetpoint<T> clamped_setpoint(const PostureSetpoint<T>& s) const;
    void stop_outputs();
    void enhanced_command(const StepInputs<T>& in, const LeaderUpdate& leader, bool first);

    Params<T> params_;
    ParamStatus init_status_{};
    InputTimeoutsUs timeouts_{};
    T period_ = num<T>(kControlPeriodS);

    ModeMachine machine_{};
    AttitudeFilter<T> attitude_{};
    LeaderFollowerLaw<T> lf_{};
    EnhancedFollower<T> enh_{};
    ControllerKind controller_ = ControllerKind::Paper;
    JointRatePid<T> pid_{};
    StuckJointDetector<T> stuck_{};
    T rate_cmd_last_[kJointCount]{};  // the desired joint rates of the previous tick
    T voltage_last_[kJointCount]{};   // and the voltages that drove them
    uint32_t imu_implausible_us_ = 0;  // consecutive time the IMU sample was implausible
    LeaderMeasurementGate<T> gate_{};
    uint32_t clock_us_ = 0;  // ticks x period, wraps: capture times for the gate
    bool gate_seen_ = false;
    uint32_t gated_sequence_ = 0;
    bool gate_ok_ = false;
    // Since the last tick that was bus-off. Boot counts as one (0): the firmware has just
    // joined the bus, and a sensor not heard from yet (frames lost, or it boots later) has a
    // sensor timeout to speak before its silence is a fault.
    uint32_t since_bus_off_us_ = 0;

    bool leader_seen_ = false;     // a frame has been acted on since boot
    uint32_t last_sequence_ = 0;
    uint32_t since_frame_us_ = UINT32_MAX;  // since the capture of the last usable frame
    T v_cmd_{};
    T omega_cmd_{};
    T e_x_{};
    T e_y_{};
    uint32_t lf_flags_ = 0;
};

namespace step_detail {
constexpr uint32_t saturating_add(uint32_t a, uint32_t b) {
    return a > UINT32_MAX - b ? UINT32_MAX : a + b;
}

// Moves v towards 0 by at most step (>= 0).
template <class T>
T ramp_to_zero(T v, T step) {
    if (v > step) return v - step;
    if (v < -step) return v + step;
    return zero<T>();
}
}  // namespace step_detail

template <class T>
ControlStep<T>::ControlStep(const Params<T>& params) : params_(default_params<T>()) {
    init_status_ = validate_params(params);
    apply(init_status_.ok() ? params : default_params<T>());
}

template <class T>
ParamStatus ControlStep<T>::set_params(const Params<T>& params) {
    const ParamStatus s = validate_params(params);
    if (s.ok()) apply(params);
    return s;
}

template <class T>
void ControlStep<T>::apply(const Params<T>& params) {
    params_ = params;
    params_.pid.dt = period_;  // the PID runs once per period, whatever the set said
    params_.lf.dt = period_;   // replaced per frame in drive_command()
    timeouts_.joints = seconds_to_us(params_.timeout.joints);
    timeouts_.imu = seconds_to_us(params_.timeout.imu);
    timeouts_.leader = seconds_to_us(params_.timeout.leader);
    timeouts_.command = seconds_to_us(params_.timeout.command);
    timeouts_.stuck = seconds_to_us(params_.stuck.time);
}

template <class T>
typename ControlStep<T>::LeaderUpdate ControlStep<T>::track_leader(
    const Input<LeaderMeasurement<T>>& leader, bool gated) {
    LeaderUpdate u;
    const bool usable = is_fresh(leader, timeouts_.leader) && leader.value.quality > 0;
    bool is_new = usable && (!leader_seen_ || leader.value.sequence != last_sequence_);
    if (is_new && gated) {
        // Each frame meets the gate once; a rejected one is then treated as a lost frame.
        if (!gate_seen_ || leader.value.sequence != gated_sequence_) {
            gate_seen_ = true;
            gated_sequence_ = leader.value.sequence;
            gate_ok_ = gate_.accept(leader.value.range, leader.value.bearing,
                                    clock_us_ - leader.age_us, params_.gate, timeouts_.leader);
        }
        is_new = gate_ok_;
    }
    const uint32_t since = step_detail::saturating_add(since_frame_us_, kControlPeriodUs);
    if (is_new) {
        u.new_frame = true;
        // Capture-to-capture: the old capture was `since` ago, the new one `age` ago.
        u.frame_dt_us = since > leader.age_us ? since - leader.age_us : kControlPeriodUs;
        since_frame_us_ = leader.age_us;
        leader_seen_ = true;
        last_sequence_ = leader.value.sequence;
        u.event = LeaderEvent::Fresh;
    } else {
        since_frame_us_ = since;
        if (since_frame_us_ > timeouts_.leader) u.event = LeaderEvent::Timeout;
    }
    return u;
}

template <class T>
FaultCode ControlStep<T>::detect_fault(const StepInputs<T>& in, bool monitoring,
                                       bool stale_excused) {
    if (!monitoring) {
        stuck_.reset();
        return 0;
    }
    const FaultCode f = input_fault(in, timeouts_, stale_excused);
    if (f != 0) return f;
    const StuckLimits<T> limits{params_.stuck.command_rate, params_.stuck.voltage,
                                params_.stuck.rate_threshold};
    const int stuck = stuck_.update(rate_cmd_last_, voltage_last_, in.joints.value.rate, limits,
                                    kControlPeriodUs, timeouts_.stuck);
    if (stuck >= 0) return fault_code(FaultFamily::JointStuck, stuck);
    // An IMU that keeps sending nonsense is as good as silent: the same timeout.
    return imu_implausible_us_ > timeouts_.imu ? fault_code(FaultFamily::InvalidInput)
                                               : FaultCode{0};
}

template <class T>
PostureSetpoint<T> ControlStep<T>::clamped_setpoint(const PostureSetpoint<T>& s) const {
    const PostureSetpointLimits<T>& l = params_.posture_limits;
    return PostureSetpoint<T>{clamp_abs(s.pitch, l.pitch_max), clamp_abs(s.roll, l.roll_max),
                              clamp(s.height, l.height_min, l.height_max),
                              clamp(s.wheel_separation, l.separation_min, l.separation_max)};
}

template <class T>
void ControlStep<T>::stop_outputs() {
    pid_.reset();
    lf_.reset();
    enh_.reset();
    for (T& r : rate_cmd_last_) r = zero<T>();
    for (T& v : voltage_last_) v = zero<T>();
    v_cmd_ = zero<T>();
    omega_cmd_ = zero<T>();
    e_x_ = zero<T>();
    e_y_ = zero<T>();
    lf_flags_ = 0;
}

// Every tick: the enhanced follower predicts between frames and shapes its commands.
template <class T>
void ControlStep<T>::enhanced_command(const StepInputs<T>& in, const LeaderUpdate& leader,
                                      bool first) {
    const JointFeedback<T>& jf = in.joints.value;
    T rolling[kLegCount];
    for (int i = 0; i < kLegCount; ++i) {
        const int hip = joint_index(leg_of(i), JointKind::Hip);
        rolling[i] = jf.rate[hip + 2] - jf.rate[hip] - jf.rate[hip + 1];
    }
    const T half = num<T>(0.5);
    const DiffDriveParams<T> geometry{params_.geometry.wheel_radius, params_.geometry.half_track};
    const WheelRates<T> measured{(rolling[0] + rolling[2]) * half,
                                 (rolling[1] + rolling[3]) * half};
    EnhancedFollowerInput<T> ein;
    ein.new_frame = leader.new_frame;
    ein.range = in.leader.value.range;
    ein.bearing = in.leader.value.bearing;
    ein.age = us_to_seconds<T>(in.leader.age_us < timeouts_.leader ? in.leader.age_us
                                                                   : timeouts_.leader);
    const uint32_t dt_us = first || leader.frame_dt_us < kControlPeriodUs ? kControlPeriodUs
                           : leader.frame_dt_us > timeouts_.leader        ? timeouts_.leader
                                                                          : leader.frame_dt_us;
    ein.frame_dt = us_to_seconds<T>(dt_us);
    ein.range_d = in.command.range_d;
    ein.bearing_d = in.command.bearing_d;
    ein.turn_override = in.command.turn_override;
    ein.v_odometry = body_rates_from_wheels(geometry, measured).v;
    ein.gyro_z = in.imu.value.gyro[2];
    ein.wheel_separation = clamped_setpoint(in.command.posture).wheel_separation;
    ein.dt = period_;
    const EnhancedFollowerOutput<T> o = enh_.step(params_.enh, ein);
    v_cmd_ = o.v_cmd;
    omega_cmd_ = o.omega_cmd;
    e_x_ = o.e_x;
    e_y_ = o.e_y;
    lf_flags_ = o.limit_flags;
}

template <class T>
void ControlStep<T>::drive_command(Mode mode, Mode previous, const StepInputs<T>& in,
                                   const LeaderUpdate& leader, uint32_t& flags) {
    if (mode == Mode::Follow) {
        const bool switched = in.command.controller != controller_;
        controller_ = in.command.controller;
        if (previous != Mode::Follow || switched) {
            lf_.reset();
            enh_.reset();
            lf_flags_ = 0;
        }
        if (controller_ == ControllerKind::Enhanced) {
            enhanced_command(in, leader, previous != Mode::Follow);
        } else if (leader.new_frame) {
            // The interval the law integrates and differentiates over: capture to capture,
            // at least one period, at most the leader timeout; one period for the first frame
            // after the reset (the frame before it belongs to another episode).
            const bool first = previous != Mode::Follow;
            const uint32_t dt_us = first || leader.frame_dt_us < kControlPeriodUs
                                       ? kControlPeriodUs
                                   : leader.frame_dt_us > timeouts_.leader ? timeouts_.leader
                                                                           : leader.frame_dt_us;
            LeaderFollowerParams<T> p = params_.lf;
            p.dt = us_to_seconds<T>(dt_us);
            const LeaderFollowerInput<T> lin{in.leader.value.range, in.leader.value.bearing,
                                             in.command.range_d, in.command.bearing_d,
                                             in.command.turn_override};
            const LeaderFollowerOutput<T> o = lf_.step(p, lin);
            v_cmd_ = o.v_xd;
            omega_cmd_ = o.omega_d;
            e_x_ = o.e_x;
            e_y_ = o.e_y;
            lf_flags_ = o.limit_flags;
        }
        flags |= lf_flags_;  // the held command is still shaped by the limits it met
    } else if (mode == Mode::LeaderLost) {
        const T dv = params_.stop.max_accel * period_;
        const T dw = params_.stop.max_turn_accel * period_;
        if (v_cmd_ != zero<T>() || omega_cmd_ != zero<T>()) flags |= kLimitAcceleration;
        v_cmd_ = step_detail::ramp_to_zero(v_cmd_, dv);
        omega_cmd_ = step_detail::ramp_to_zero(omega_cmd_, dw);
    } else {  // POSTURE: the wheels only compensate
        v_cmd_ = zero<T>();
        omega_cmd_ = zero<T>();
        e_x_ = zero<T>();
        e_y_ = zero<T>();
        lf_flags_ = 0;
    }
}

template <class T>
void ControlStep<T>::run(const StepInputs<T>& in, StepOutputs<T>& out) {
    out = StepOutputs<T>{};
    const Mode previous = machine_.mode();

    // 0. Bus-off: while the controller is off and for one sensor timeout after it is back
    // (the frames need that long to arrive again), stale sensors are the bus's doing. The
    // step then holds its mode with zero voltages; the command watchdog alone ends a
    // bus-off that lasts too long.
    clock_us_ += kControlPeriodUs;
    since_bus_off_us_ =
        in.bus_off ? 0 : step_detail::saturating_add(since_bus_off_us_, kControlPeriodUs);
    // IMU plausibility (fault_monitor.hpp): an implausible sample is not used; one that stays
    // implausible longer than the IMU timeout is a fault (InvalidInput).
    const bool imu_fresh = is_fresh(in.imu, timeouts_.imu);
    const bool imu_ok = imu_fresh && imu_plausible(in.imu.value, params_.imu_check);
    imu_implausible_us_ =
        imu_fresh && !imu_ok
            ? step_detail::saturating_add(imu_implausible_us_, kControlPeriodUs)
            : 0;
    const bool stale_excused =
        since_bus_off_us_ <= (timeouts_.joints > timeouts_.imu ? timeouts_.joints : timeouts_.imu);
    const bool bus_hold = in.bus_off || (stale_excused && (!is_fresh(in.joints, timeouts_.joints) ||
                                                           !is_fresh(in.imu, timeouts_.imu)));

    // 1. Faults, while driving or being asked to drive.
    const ModeEvent requested = request_event(in.command.mode_request);
    const bool monitoring = is_active(previous) || requested == ModeEvent::RequestPosture ||
                            requested == ModeEvent::RequestFollow;
    FaultCode fault = detect_fault(in, monitoring && !bus_hold, stale_excused);
    if (fault == 0 && monitoring && bus_hold && in.command_age_us > timeouts_.command) {
        fault = fault_code(FaultFamily::CommandWatchdog);
    }

    // 2. Estimate.
    if (imu_ok) {
        attitude_.update(in.imu.value, params_.attitude, period_);
    } else if (!imu_fresh) {
        attitude_.reset();
    }  // implausible: the attitude is held, as over a lost frame
    // A fresh IMU whose specific force has never been near g gives no attitude: at rest that
    // is a broken sensor, not a tilt of 0.
    if (fault == 0 && monitoring && !bus_hold && !attitude_.initialized()) {
        fault = fault_code(FaultFamily::InvalidInput);
    }
    const bool joints_fresh = is_fresh(in.joints, timeouts_.joints);
    LegState<T> legs[kLegCount];
    if (joints_fresh) {
        const JointFeedback<T>& jf = in.joints.value;
        for (int i = 0; i < kLegCount; ++i) {
            const LegAngles<T> q{jf.angle[joint_index(leg_of(i), JointKind::Hip)],
                                 jf.angle[joint_index(leg_of(i), JointKind::Knee)]};
            legs[i] = leg_state(params_.geometry.leg, q);
        }
        out.telemetry.posture =
            estimate_posture(params_.geometry, attitude_.pitch(), attitude_.roll(), legs);
    }

    // 3. Mode.
    const LeaderUpdate leader = track_leader(in.leader, in.command.controller == ControllerKind::Paper);
    TickEvents ev;
    ev.request = in.command.mode_request;
    ev.estop = in.command.estop;
    ev.fault = fault;
    ev.leader = leader.event;
    const Mode mode = machine_.step(ev);
    out.status.mode = mode;
    out.status.fault = machine_.fault();

    if (!is_active(mode) || bus_hold) {
        stop_outputs();
        return;
    }

    // 4.-6. Leader-follower, posture, mix.
    uint32_t flags = 0;
    drive_command(mode, previous, in, leader, flags);
    const PostureCommand<T> posture =
        posture_law(params_.geometry, params_.posture, clamped_setpoint(in.command.posture),
                    out.telemetry.posture, legs, period_);
    flags |= posture.limit_flags;
    const DiffDriveParams<T> drive_geometry{params_.geometry.wheel_radius,
                                            params_.geometry.half_track};
    const WheelRates<T> drive =
        wheel_rates_from_body(drive_geometry, BodyRates<T>{v_cmd_, omega_cmd_});
    T wheel_rate[kLegCount];
    mix_wheel_rates(params_.geometry.wheel_radius, posture, drive.left, drive.right, wheel_rate);
    T (&desired)[kJointCount] = out.telemetry.joint_rate_cmd;
    for (int i = 0; i < kLegCount; ++i) {
        desired[joint_index(leg_of(i), JointKind::Hip)] = posture.rates[i].hip;
        desired[joint_index(leg_of(i), JointKind::Knee)] = posture.rates[i].knee;
        desired[joint_index(leg_of(i), JointKind::Wheel)] = wheel_rate[i];
    }

    // 7. Joint PID.
    const JointFeedback<T>& jf = in.joints.value;
    const JointPidOutput<T> v = pid_.step(params_.pid, desired, jf.rate, jf.valid);
    for (int j = 0; j < kJointCount; ++j) {
        rate_cmd_last_[j] = desired[j];
        voltage_last_[j] = v.voltage[j];
    }
    flags |= v.limit_flags;
    for (int j = 0; j < kJointCount; ++j) out.voltage[j] = v.voltage[j];

    // Telemetry.
    Telemetry<T>& tm = out.telemetry;
    tm.e_x = e_x_;
    tm.e_y = e_y_;
    tm.v_cmd = v_cmd_;
    tm.omega_cmd = omega_cmd_;
    T rolling[kLegCount];
    for (int i = 0; i < kLegCount; ++i) {
        const int hip = joint_index(leg_of(i), JointKind::Hip);
        rolling[i] = jf.rate[hip + 2] - jf.rate[hip] - jf.rate[hip + 1];
    }
    const T half = num<T>(0.5);
    const WheelRates<T> measured{(rolling[0] + rolling[2]) * half, (rolling[1] + rolling[3]) * half};
    tm.v_est = body_rates_from_wheels(drive_geometry, measured).v;
    tm.omega_est = in.imu.value.gyro[2];  // skid makes eq. 2 unreliable; the gyro is not
    out.status.limit_flags = flags;
}

extern template class ControlStep<Q16>;
extern template class ControlStep<float>;
extern template class ControlStep<double>;

}  // namespace mht
