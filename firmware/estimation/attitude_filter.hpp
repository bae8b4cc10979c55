// Pitch and roll from the IMU: a complementary filter.
//
// The gyro is integrated through the Euler-angle kinematics of R = Rz(psi) Ry(pitch) Rx(roll)
// (conventions.hpp: pitch positive nose down, roll positive left side up):
//   roll_dot  = p + tan(pitch) (sin(roll) q + cos(roll) r)
//   pitch_dot = cos(roll) q - sin(roll) r
// and pulled towards the accelerometer's tilt with time constant tau. At rest the specific
// force in the chassis frame is f = g (-sin pitch, cos pitch sin roll, cos pitch cos roll), so
//   pitch_acc = atan2(-f_x, sqrt(f_y^2 + f_z^2)),   roll_acc = atan2(f_y, f_z).
// Below tau the gyro is trusted (no accelerometer noise, no tilt from braking); above it the
// accelerometer is (no gyro drift). When |f| is further than accel_gate (relative) from g the
// chassis is accelerating and the accelerometer says nothing about tilt: the sample is gyro-only.
// The first update with a usable accelerometer sets the attitude to the accelerometer's tilt.
//
// Written as one integration per angle, angle += dt (rate + (angle_acc - angle) / (tau + dt)),
// which is the blend angle += dt / (tau + dt) (angle_acc - angle) plus the gyro step. The
// angles are held in the exact integrator of pid_terms.hpp (Q32.32 for Q16): a blended
// correction of dt / (tau + dt) ~ 1/100 of the error would otherwise round to zero below ~50
// LSB (0.04 deg) of error, and the filter would stall there.
#pragma once

#include "firmware/core/step_io.hpp"
#include "firmware/control/pid_terms.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/math/sin_cos.hpp"

namespace mht {

template <class T>
struct AttitudeFilterParams {
    T time_constant = num<T>(1.0);  // tau, s
    T accel_gate = num<T>(0.2);     // relative deviation of |f| from g that rejects a sample
    T gravity = num<T>(9.80665);    // m/s^2
};

template <class T>
struct AttitudeTrig {
    SinCos<T> pitch{};
    SinCos<T> roll{};
};

template <class T>
class AttitudeFilter {
public:
    void reset() { *this = AttitudeFilter{}; }

    // dt: seconds since the previous update.
    void update(const ImuSample<T>& imu, const AttitudeFilterParams<T>& p, T dt) {
        const T fx = imu.accel[0];
        const T fy = imu.accel[1];
        const T fz = imu.accel[2];
        const T transverse2 = fy * fy + fz * fz;
        const T norm2 = fx * fx + transverse2;
        const Constants& c = constants(p, dt);
        accel_usable_ = !(norm2 < c.norm2_min) && !(norm2 > c.norm2_max);
        if (!initialized_) {
            if (!accel_usable_) return;
            // A reset integrator plus value x 1 s holds exactly value.
            pitch_.reset();
            roll_.reset();
            pitch_.add(atan2(-fx, sqrt(transverse2)), num<T>(1.0));
            roll_.add(atan2(fy, fz), num<T>(1.0));
            initialized_ = true;
            trig_fresh_ = false;
            return;
        }
        const T pitch = pitch_.value();
        const T roll = roll_.value();
        const AttitudeTrig<T> prior = trig();  // of the angles now; computed once per change
        const T sin_roll = prior.roll.sin;
        const T cos_roll = prior.roll.cos;
        // |pitch| stays far from 90 deg on a wheeled robot; the floor only keeps tan finite.
        const T cos_pitch = max_of(prior.pitch.cos, num<T>(0.05));
        const T tan_pitch = prior.pitch.sin / cos_pitch;
        const T q = imu.gyro[1];
        const T r = imu.gyro[2];
        T roll_rate = imu.gyro[0] + tan_pitch * (sin_roll * q + cos_roll * r);
        T pitch_rate = cos_roll * q - sin_roll * r;
        if (accel_usable_) {
            const T gain = c.gain;  // 1/s
            pitch_rate = pitch_rate + gain * (atan2(-fx, sqrt(transverse2)) - pitch);
            roll_rate = roll_rate + gain * (atan2(fy, fz) - roll);
        }
        pitch_.add(pitch_rate, dt);
        roll_.add(roll_rate, dt);
        trig_fresh_ = false;
    }

    bool initialized() const { return initialized_; }
    // False when the last sample's |f| was outside the gate (the filter ran gyro-only).
    bool accel_usable() const { return accel_usable_; }
    T pitch() const { return pitch_.value(); }
    T roll() const { return roll_.value(); }
    // sin and cos of pitch() and roll(), computed the first time they are asked for after the
    // angles changed: the posture estimate uses them this tick, the next update() the same
    // values again (the attitude trig once per tick, not twice).
    const AttitudeTrig<T>& trig() {
        if (!trig_fresh_) {
            trig_ = AttitudeTrig<T>{sincos(pitch_.value()), sincos(roll_.value())};
            trig_fresh_ = true;
        }
        return trig_;
    }

private:
    // What depends on the parameters and dt only, recomputed when they change.
    struct Constants {
        bool valid = false;
        T gravity{}, accel_gate{}, time_constant{}, dt{};  // the inputs
        T norm2_min{}, norm2_max{};  // |f|^2 gate: (g (1 -+ gate))^2
        T gain{};                    // 1 / (tau + dt)
    };
    const Constants& constants(const AttitudeFilterParams<T>& p, T dt) {
        Constants& c = constants_;
        if (c.valid && c.gravity == p.gravity && c.accel_gate == p.accel_gate &&
            c.time_constant == p.time_constant && c.dt == dt) {
            return c;
        }
        const T g_lo = p.gravity * (num<T>(1.0) - p.accel_gate);
        const T g_hi = p.gravity * (num<T>(1.0) + p.accel_gate);
        c = Constants{true, p.gravity, p.accel_gate, p.time_constant, dt,
                      g_lo * g_lo, g_hi * g_hi, num<T>(1.0) / (p.time_constant + dt)};
        return c;
    }

    Constants constants_{};
    Integrator<T> pitch_{};
    Integrator<T> roll_{};
    bool initialized_ = false;
    bool accel_usable_ = false;
    bool trig_fresh_ = false;
    AttitudeTrig<T> trig_{};
};

extern template class AttitudeFilter<Q16>;

}  // namespace mht
