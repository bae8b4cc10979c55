// Tick stage 5, the follower: (v_d, omega_d) for the mode, from the paper's leader-follower
// law or the enhanced follower (OperatorCommands::controller) behind one output.
//   FOLLOW, paper: the law runs once per new leader frame (leader_front_end.hpp) and its
//     command is held between frames (zero-order hold).
//   FOLLOW, enhanced: runs every tick (it predicts between frames and shapes its command).
//   Entering FOLLOW or changing controller resets both, so no integral or derivative spans
//   a gap. LEADER_LOST: v_d and omega_d ramp to zero at stop.max_accel / max_turn_accel.
//   POSTURE: zero (the wheels only compensate).
#pragma once

#include <cstdint>

#include "firmware/params/params.hpp"
#include "firmware/app/stages/leader_front_end.hpp"
#include "firmware/app/stages/state_estimator.hpp"
#include "firmware/control/enhanced_follower.hpp"
#include "firmware/control/leader_follower.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/core/time_units.hpp"

namespace mht {

template <class T>
struct FollowerOutput {
    T v_cmd{}, omega_cmd{};  // m/s, rad/s: into eqs. 9-10
    T e_x{}, e_y{};          // m, the follower's errors (telemetry)
    uint32_t limit_flags = 0;  // the limits the follower's command met (held with it)
};

template <class T>
class Follower {
public:
    // Returns this tick's limit flags. setpoint: the clamped posture setpoint in use.
    uint32_t update(Mode mode, Mode previous, const StepInputs<T>& in, const LeaderFrontEnd<T>& leader,
                    const StateEstimate<T>& est, const PostureSetpoint<T>& setpoint, const Params<T>& p,
                    uint32_t leader_timeout_us, T period) {
        if (mode == Mode::Follow) {
            const bool first = previous != Mode::Follow;
            const bool switched = in.command.controller != controller_;
            controller_ = in.command.controller;
            if (first || switched) {
                lf_.reset();
                enh_.reset();
                o_.limit_flags = 0;
            }
            const uint32_t dt_us = leader.law_dt_us(first, leader_timeout_us);
            if (controller_ == ControllerKind::Enhanced) {
                enhanced(in, leader.output(), dt_us, est, setpoint, p, leader_timeout_us, period);
            } else if (leader.output().new_frame) {
                paper(in, dt_us, p);
            }
            return o_.limit_flags;
        }
        if (mode == Mode::LeaderLost) {
            const uint32_t flags = o_.v_cmd != zero<T>() || o_.omega_cmd != zero<T>() ? uint32_t{kLimitAcceleration} : 0u;
            o_.v_cmd = ramp_to_zero(o_.v_cmd, p.stop.max_accel * period);
            o_.omega_cmd = ramp_to_zero(o_.omega_cmd, p.stop.max_turn_accel * period);
            return flags;
        }
        o_ = FollowerOutput<T>{};
        return 0;
    }

    // IDLE, FAULT, ESTOP, bus hold: both laws reset, no command.
    void stop() {
        lf_.reset();
        enh_.reset();
        o_ = FollowerOutput<T>{};
    }

    const FollowerOutput<T>& output() const { return o_; }

private:
    // Moves v towards 0 by at most step (>= 0).
    static T ramp_to_zero(T v, T step) {
        if (v > step) return v - step;
        if (v < -step) return v + step;
        return zero<T>();
    }

    void paper(const StepInputs<T>& in, uint32_t dt_us, const Params<T>& p) {
        LeaderFollowerParams<T> lp = p.lf;
        lp.dt = us_to_seconds<T>(dt_us);
        const LeaderFollowerInput<T> lin{in.leader.value.range, in.leader.value.bearing, in.command.range_d,
                                         in.command.bearing_d, in.command.turn_override};
        const LeaderFollowerOutput<T> r = lf_.step(lp, lin);
        o_ = FollowerOutput<T>{r.v_xd, r.omega_d, r.e_x, r.e_y, r.limit_flags};
    }

    void enhanced(const StepInputs<T>& in, const LeaderUpdate& leader, uint32_t dt_us, const StateEstimate<T>& est,
                  const PostureSetpoint<T>& setpoint, const Params<T>& p, uint32_t timeout_us, T period) {
        EnhancedFollowerInput<T> ein;
        ein.new_frame = leader.new_frame;
        ein.range = in.leader.value.range;
        ein.bearing = in.leader.value.bearing;
        ein.age = us_to_seconds<T>(in.leader.age_us < timeout_us ? in.leader.age_us : timeout_us);
        ein.frame_dt = us_to_seconds<T>(dt_us);
        ein.range_d = in.command.range_d;
        ein.bearing_d = in.command.bearing_d;
        ein.turn_override = in.command.turn_override;
        ein.v_odometry = est.v_odometry;
        ein.gyro_z = est.omega_gyro;
        ein.wheel_separation = setpoint.wheel_separation;
        ein.dt = period;
        const EnhancedFollowerOutput<T> r = enh_.step(p.enh, ein);
        o_ = FollowerOutput<T>{r.v_cmd, r.omega_cmd, r.e_x, r.e_y, r.limit_flags};
    }

    LeaderFollowerLaw<T> lf_{};
    EnhancedFollower<T> enh_{};
    ControllerKind controller_ = ControllerKind::Paper;
    FollowerOutput<T> o_{};
};

}  // namespace mht
