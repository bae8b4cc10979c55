// The enhanced leader-follower ("--controller enhanced"), beside the paper's law
// (leader_follower.hpp), which stays as it is. It runs every control tick, not once per frame:
//   1. LeaderEstimator (leader_estimator.hpp): the leader's position p = (x, y) and ground
//      velocity u = (vx, vy) in the chassis frame, predicted with the robot's own motion
//      between frames and across each frame's age, corrected by range/bearing, gated.
//   2. Feed-forward. Holding the formation point p_d = r_d (cos gamma_d, sin gamma_d) fixed in
//      the chassis frame needs dp/dt = 0 there, i.e. (leader_estimator.hpp's model)
//        omega_ff = vy / x,   v_ff = vx + omega_ff y_d.
//      The paper's law has none of this, so its integral has to carry the leader's speed.
//   3. Feedback on the estimated errors e = p - p_d (eqs. 5-6 on the estimate; dead-zoned
//      behind a standing leader):
//        v_fb     = sign(e_x) min(kp_x |e_x|, sqrt(2 a_fb |e_x|))   (a braking profile:
//                   linear near the setpoint, the speed it can still stop from when far)
//        omega_fb = (kp_y / x) e_y
//      Turning authority: omega moves e_y at -x omega (the leader's r cos gamma is the lever),
//      so dividing by x (floored at lever_min) makes the lateral loop's bandwidth kp_y at any
//      range, instead of growing with the range as eq. 8's does.
//   4. Stationary leader: the feed-forward fades in between ff_speed_min and ff_speed_full of
//      estimated leader speed, with hysteresis (the leader counts as standing once its speed
//      stayed below ff_speed_min for still_time). A standing leader with both errors inside
//      half the dead-zones parks the follower, once the chassis has stopped turning: both
//      targets are exactly 0 and the turn-rate integral bleeds, until an error leaves 1.5
//      times its dead-zone (the range 1.75 times) or the leader moves. The feedback itself has no
//      dead-zone. So the follower neither creeps on estimate noise nor hunts. (Why 1.5:
//      firmware/TUNING.md.)
//   5. Command shaping (command_shaper.hpp): acceleration, harder braking, jerk, and the
//      speed and turn-rate limits of the posture in use (the turn-rate limit falls as the
//      wheel separation grows beyond separation_ref: the skid moment grows with it).
//      Lateral first: while the leader is off the formation line the speed target is held
//      within max_speed (1 - |e_y| / lateral_first): braking and turning draw on the same
//      wheel torque, and a bearing error grows faster than the range error the turn itself
//      shrinks, so the turn goes first (the measurements: firmware/TUNING.md).
//   6. Turn-rate servo: skid makes the chassis turn at only a fraction of the kinematic rate
//      (0.65 on the robot, 0.2 in LMS; more with wider wheel separation). The wheel command is
//        omega_cmd = omega_d (1 + k_skid s) + turn_kp e + turn_ki Int(w e),
//        e = dead_zone(omega_d - gyro, turn_servo_band), w = min(|omega_d| / turn_servo_full, 1)
//      the first term the expected skid at separation s, the PI on the gyro the rest.
//      The turn override (ramp) holds omega_d = omega_cmd = 0 with the integral frozen.
#pragma once

#include <cstdint>

#include "firmware/core/modes.hpp"
#include "firmware/control/command_shaper.hpp"
#include "firmware/control/leader_estimator.hpp"
#include "firmware/control/pid_terms.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/robot_model.hpp"

namespace mht {

template <class T>
struct EnhancedFollowerParams {
    LeaderEstimatorParams<T> estimator{};
    T kp_x = num<T>(3.0);              // 1/s
    T brake_decel = num<T>(0.6);       // a_fb, m/s^2: the feedback's braking profile
    T kp_y = num<T>(3.5);              // 1/s (omega_fb = kp_y e_y / x)
    T dead_zone_x = num<T>(0.02);      // m
    T dead_zone_y = num<T>(0.02);      // m
    T lever_min = num<T>(0.3);         // m, floor of x in omega = .../x
    T ff_speed_min = num<T>(0.05);     // m/s, leader slower than this: no feed-forward
    T ff_speed_full = num<T>(0.10);    // m/s, full feed-forward
    T still_time = num<T>(0.3);        // s below ff_speed_min before the leader counts as standing
    T skid_per_separation = num<T>(1.0);  // k_skid, 1/m
    T separation_ref = num<T>(0.6);    // m, wider than this lowers the turn-rate limit
    T turn_kp = num<T>(1.0);           // 1
    T turn_ki = num<T>(2.0);           // 1/s (6 steered on camera noise: firmware/TUNING.md)
    T turn_cmd_max = num<T>(1.0);      // rad/s, the servo's output limit
    T turn_servo_full = num<T>(0.05);  // rad/s: the integral's growth fades in over |omega_d| in [0, this]
    T turn_servo_band = num<T>(0.01);  // rad/s: rate errors inside this band are not servoed
    T integral_bleed_tau = num<T>(0.5);  // s, parked: the turn integral decays with this
    T max_speed = num<T>(kPhysicalEnvelope.max_speed_mps);           // m/s
    T max_turn_rate = num<T>(kPhysicalEnvelope.max_turn_rate_radps);  // rad/s
    T max_accel = num<T>(2.0);         // m/s^2
    T max_brake = num<T>(3.0);         // m/s^2
    T max_jerk = num<T>(40.0);         // m/s^3
    T max_turn_accel = num<T>(8.0);    // rad/s^2
    T max_turn_brake = num<T>(12.0);   // rad/s^2
    T max_turn_jerk = num<T>(200.0);   // rad/s^3
    T k_track = num<T>(15.0);          // 1/s, the shapers' approach rate
    T lateral_first = num<T>(0.07);    // m, |e_y| at which the speed target reaches 0 (0: off)
};

template <class T>
struct EnhancedFollowerInput {
    bool new_frame = false;  // a leader frame not used before
    T range{};               // m
    T bearing{};             // rad
    T age{};                 // s, the frame's age now
    T frame_dt{};            // s, capture-to-capture
    T range_d{};             // m
    T bearing_d{};           // rad
    bool turn_override = false;
    T v_odometry{};          // m/s, eq. 1 of the measured wheel rates
    T gyro_z{};              // rad/s
    T wheel_separation{};    // m, of the posture in use
    T dt = num<T>(kControlPeriodS);  // s, the control period
};

template <class T>
struct EnhancedFollowerOutput {
    T v_cmd{};      // m/s, into eqs. 9-10
    T omega_cmd{};  // rad/s, into eqs. 9-10 (after the turn-rate servo)
    T omega_d{};    // rad/s, the shaped yaw rate wanted of the chassis
    T e_x{}, e_y{};  // m, estimated errors (before the dead-zones)
    bool parked = false;
    bool leader_moving = false;
    uint32_t limit_flags = kLimitNone;
};

template <class T>
class EnhancedFollower {
public:
    void reset() { *this = EnhancedFollower<T>{}; }
    EnhancedFollowerOutput<T> step(const EnhancedFollowerParams<T>& p,
                                   const EnhancedFollowerInput<T>& in);
    const LeaderEstimator<T>& estimator() const { return estimator_; }
    T turn_integral() const { return turn_integral_.value(); }

private:
    bool classify_leader(const EnhancedFollowerParams<T>& p, T speed, T dt);
    static constexpr int kFeedForwardFrames = 4;
    // rad/s (0.4 deg/s): below it the chassis counts as not turning; the gyro's noise and
    // bias (3 and 2 mrad/s sigma) sit inside it.
    static constexpr double kRestTurnRate = 0.007;
    // s: the rest test reads the gyro low-passed over this, so one quiet sample of a chassis
    // still coasting round does not park it (corner/physical seed 5 parked at 0.7 deg/s true,
    // coasted 0.5 deg on, and the estimate's noise then woke it).
    static constexpr double kRestFilterTau = 0.2;

    LeaderEstimator<T> estimator_{};
    CommandShaper<T> speed_{};
    CommandShaper<T> turn_{};
    Integrator<T> turn_integral_{};
    bool moving_ = true;  // until seen standing: the first frames already feed forward
    bool parked_ = false;
    T still_for_{};
    T rest_gyro_{};  // rad/s, the gyro low-passed over kRestFilterTau
};

template <class T>
bool EnhancedFollower<T>::classify_leader(const EnhancedFollowerParams<T>& p, T speed, T dt) {
    if (speed > p.ff_speed_full) {
        moving_ = true;
        still_for_ = zero<T>();
    } else if (speed < p.ff_speed_min) {
        still_for_ = min_of(still_for_ + dt, num<T>(100.0));
        if (still_for_ >= p.still_time) moving_ = false;
    } else {
        still_for_ = zero<T>();
    }
    return moving_;
}

template <class T>
EnhancedFollowerOutput<T> EnhancedFollower<T>::step(const EnhancedFollowerParams<T>& p,
                                                    const EnhancedFollowerInput<T>& in) {
    EnhancedFollowerOutput<T> out{};
    rest_gyro_ = rest_gyro_ + (in.gyro_z - rest_gyro_) *
                                  clamp(in.dt / num<T>(kRestFilterTau), zero<T>(), num<T>(1.0));
    const EgoMotion<T> ego{in.v_odometry, in.gyro_z};
    estimator_.predict(ego, in.dt);
    if (in.new_frame) {
        estimator_.correct(p.estimator, clamp(in.range, zero<T>(), num<T>(1000.0)),
                           in.bearing, in.age, in.frame_dt, ego, !moving_ && parked_);
    }

    T v_target = zero<T>();
    T omega_target = zero<T>();
    if (estimator_.initialized()) {
        const LeaderState<T>& s = estimator_.state();
        const T x_d = in.range_d * cos(in.bearing_d);
        const T y_d = in.range_d * sin(in.bearing_d);
        out.e_x = s.x - x_d;
        out.e_y = s.y - y_d;

        const T speed = sqrt(s.vx * s.vx + s.vy * s.vy);
        out.leader_moving = classify_leader(p, speed, in.dt);
        const T fade = p.ff_speed_full - p.ff_speed_min;
        // The first frames' velocity is mostly camera noise differenced (4.5 cm at 3.5 m over
        // 33 ms is 1.4 m/s): no feed-forward until the fourth accepted frame.
        const bool velocity_known = estimator_.frames() >= kFeedForwardFrames;
        const T ff_gain = !out.leader_moving || !velocity_known ? zero<T>()
                          : fade > zero<T>()
                              ? clamp((speed - p.ff_speed_min) / fade, zero<T>(), num<T>(1.0))
                              : num<T>(1.0);

        const T dz_x = abs_of(p.dead_zone_x);
        const T dz_y = abs_of(p.dead_zone_y);
        const T ax = abs_of(out.e_x);
        const T ay = abs_of(out.e_y);
        if (out.leader_moving) {
            parked_ = false;
        } else if (parked_) {
            // Across 1.5 (see 4. above); along 1.75: the range is the noisier measurement (1 %
            // + 1 cm against 0.5 deg). Not 2: on the ramp's crest a parked robot rolls back at
            // 2.6 cm/s, and waking at 4 cm it overshot the 5 cm settle band.
            parked_ = ax <= num<T>(1.75) * dz_x && ay <= num<T>(1.5) * dz_y;
        } else {
            // In at half the dead-zones, out at 1.5 times: a full dead-zone (2 cm) of margin
            // for the standing leader's estimate (sigma ~3 mm) before it wakes the follower.
            // (Parking at the dead-zone's edge, where a dead-zoned feedback leaves the robot,
            // left 1 cm: quarter_circle/lms seed 2 woke 8 s after parking.)
            // And only once the chassis has stopped turning: a skid-steered chassis coasts on
            // after its command is 0 (perpendicular seed 2 parked at 0.8 deg/s and yawed on by
            // 0.75 deg, most of the way to waking).
            const T half = num<T>(0.5);
            parked_ = ax <= half * dz_x && ay <= half * dz_y &&
                      abs_of(rest_gyro_) <= num<T>(kRestTurnRate);
        }
        if (ax <= dz_x && ay <= dz_y) out.limit_flags |= kLimitDeadZone;

        if (!parked_) {
            const T lever = max_of(s.x, abs_of(p.lever_min));
            const T omega_ff = ff_gain * s.vy / lever;
            const T v_ff = ff_gain * s.vx + omega_ff * y_d;
            // No dead-zone in the feedback: behind a moving leader it would only let the
            // follower drift by its width, behind a standing one it would leave the follower at
            // its edge; the park hysteresis above is what keeps it from hunting.
            const T ex = out.e_x;
            const T ey = out.e_y;
            const T ex_abs = abs_of(ex);
            const T profile = sqrt(num<T>(2.0) * abs_of(p.brake_decel) * ex_abs);
            const T v_fb = sign_of(ex) * min_of(clamp_term(p.kp_x * ex_abs), profile);
            const T omega_fb = clamp_term(p.kp_y * ey / lever);
            v_target = clamp_term(v_ff + v_fb);
            omega_target = clamp_term(omega_ff + omega_fb);
        }
    }
    out.parked = parked_;
    // Parked behind a standing leader: what velocity the estimate still holds is bias, and it
    // would walk the parked position out of the dead-zone; it bleeds with integral_bleed_tau.
    if (parked_ && !out.leader_moving) {
        estimator_.scale_velocity(num<T>(1.0) - clamp(in.dt / max_of(p.integral_bleed_tau, in.dt),
                                                      zero<T>(), num<T>(1.0)));
    }
    if (in.turn_override) {
        omega_target = zero<T>();
        out.limit_flags |= kLimitTurnOverride;
    } else if (p.lateral_first > zero<T>()) {
        // Lateral first (5.). Both operands bounded (|e_y| <= 1 m here, the scale >= 1 cm):
        // the quotient stays well inside Q16.
        // Far away |e_y| is mostly bearing noise times the range: judged at the estimator's
        // noise scale, as the gate is (a 20 m leader held the speed target at 0).
        const T scale = max_of(p.lateral_first, num<T>(0.01));
        const T lateral = estimator_.initialized()
                              ? abs_of(out.e_y) / LeaderEstimator<T>::noise_scale(estimator_.state().x)
                              : abs_of(out.e_y);
        const T share = clamp(num<T>(1.0) - min_of(lateral, num<T>(1.0)) / scale, zero<T>(), num<T>(1.0));
        const T room = abs_of(p.max_speed) * share;
        if (abs_of(v_target) > room) {
            v_target = clamp_abs(v_target, room);
            out.limit_flags |= kLimitSpeed;
        }
    }

    // The posture in use: a wider wheel separation turns slower (more skid moment).
    const T separation = max_of(in.wheel_separation, zero<T>());
    const T sep_ref = abs_of(p.separation_ref);
    const T turn_limit = separation > sep_ref && separation > zero<T>()
                             ? max_of(abs_of(p.max_turn_rate) * sep_ref / separation,
                                      abs_of(p.max_turn_rate) * num<T>(0.5))
                             : abs_of(p.max_turn_rate);
    const ShaperLimits<T> speed_limits{p.max_speed, p.max_accel, p.max_brake, p.max_jerk,
                                       p.k_track};
    const ShaperLimits<T> turn_limits{turn_limit, p.max_turn_accel, p.max_turn_brake,
                                      p.max_turn_jerk, p.k_track};
    if (speed_.step(speed_limits, v_target, in.dt)) out.limit_flags |= kLimitAcceleration;
    if (turn_.step(turn_limits, omega_target, in.dt)) out.limit_flags |= kLimitAcceleration;
    if (abs_of(v_target) > abs_of(p.max_speed)) out.limit_flags |= kLimitSpeed;
    if (abs_of(omega_target) > turn_limit) out.limit_flags |= kLimitTurnRate;
    out.v_cmd = speed_.value();
    out.omega_d = turn_.value();

    // Turning authority: expected skid by separation, the rest by the gyro.
    const T expected = out.omega_d * (num<T>(1.0) + abs_of(p.skid_per_separation) * separation);
    if (in.turn_override) {
        out.omega_cmd = zero<T>();
    } else if (parked_) {
        const T keep = num<T>(1.0) - clamp(in.dt / max_of(p.integral_bleed_tau, in.dt),
                                        zero<T>(), num<T>(1.0));
        const T bled = turn_integral_.value() * keep;
        turn_integral_.reset();
        turn_integral_.add(bled, num<T>(1.0));
        out.omega_cmd = expected;  // 0 once the shaper has brought omega_d to 0
    } else {
        // The rate error outside a band: the band keeps the gyro's bias (sigma 0.1 deg/s,
        // 1.4 deg of heading in 12 s) out of the servo. The integral only builds up with
        // |omega_d| (faded in over [0, turn_servo_full]): asked to go straight, it would wind
        // against the chassis's stiction (MuJoCo: a robot that does not turn below some
        // command, then lurches; quarter_circle seed 4 lagged 1.07 m with an unfaded integral)
        // and steer by what bias the band lets through; the position loop does that better.
        // Only its growth is faded, not the servo's output: fading the output multiplied it by
        // |omega_d| / 0.05 rad/s, so where the gyro disagreed by 1 rad/s the command moved 20
        // times as fast as omega_d and a 1 mm Q16 difference in e_y turned a wheel's voltage
        // round (the overflow property test). Now d omega_cmd / d omega_d is 1 + k_skid s +
        // turn_kp, plus what one tick adds to the integral.
        const T full = abs_of(p.turn_servo_full);
        const T weight = full > zero<T>() ? min_of(abs_of(out.omega_d) / full, num<T>(1.0))
                                          : num<T>(1.0);
        const T error = dead_zone(out.omega_d - in.gyro_z, abs_of(p.turn_servo_band));
        const T limit = abs_of(p.turn_cmd_max);
        turn_integral_.add(clamp_term(weight * p.turn_ki * error), in.dt);
        turn_integral_.clamp_to(limit);
        const T raw = expected + clamp_term(p.turn_kp * error) + turn_integral_.value();
        const ClampedValue<T> c = clamp_with_side(raw, limit);
        if (c.saturation != 0) {
            turn_integral_.unwind_by(c.value - raw);
            out.limit_flags |= kLimitTurnRate;
        }
        out.omega_cmd = c.value;
    }
    return out;
}

extern template class EnhancedFollower<Q16>;
extern template class EnhancedFollower<float>;
extern template class EnhancedFollower<double>;

}  // namespace mht
