// A test rig for the control step: a kinematic joint plant (voltage -> rate with a first-order
// lag and the actuator gains of the host plant (host_sim/plant/calibration.hpp): ~1 rad/s at 12 V for hips and knees, 4.4 rad/s
// for wheels), a level chassis at rest (IMU reads (0, 0, g)), and a leader measurement the test
// sets. Each tick() builds the StepInputs the way a HAL would, runs the step, advances the plant.
#pragma once

#include <cmath>

#include "firmware/app/control_step.hpp"
#include "firmware/robot/leg_kinematics.hpp"

namespace mht::test {

template <class T>
double dbl(T v) {
    return NumTraits<T>::to_double(v);
}

// True when every one of the step's twelve voltages is exactly 0 (IDLE, FAULT, ESTOP, bus-off).
template <class T>
bool all_zero(const StepOutputs<T>& out) {
    for (const T& v : out.voltage) {
        if (v != zero<T>()) return false;
    }
    return true;
}

template <class T>
struct Rig {
    ControlStep<T> step{default_params<T>()};
    double angle[kJointCount]{};
    double rate[kJointCount]{};
    double lag_s = 0.05;
    int stuck_joint = -1;  // this joint never moves
    bool stuck_hard = false;  // true: it stops dead (a jam), false: it coasts down the lag
    StepInputs<T> in{};
    StepOutputs<T> out{};
    int ticks = 0;

    // Leader, as the vision computer reports it.
    double leader_range = 1.0;
    double leader_bearing = 0.0;
    uint32_t leader_sequence = 0;
    uint32_t leader_age_us = 40000;
    bool leader_present = false;
    uint8_t leader_quality = 200;

    Rig() {
        in.command = default_commands(step.params());
        set_posture(0.38, 0.60);  // start in the neutral posture, as every scenario does
        in.joints.present = true;
        in.joints.age_us = 1000;
        in.imu.present = true;
        in.imu.age_us = 1000;
        in.imu.value.accel[2] = num<T>(9.80665);
        for (bool& v : in.joints.value.valid) v = true;
    }

    void set_posture(double height, double separation) {
        const LegGeometry<double> g;
        const ChassisGeometry<double> c;
        for (int i = 0; i < kLegCount; ++i) {
            const double hip_x = is_front(static_cast<Leg>(i)) ? c.hip_x : -c.hip_x;
            const double x = (is_front(static_cast<Leg>(i)) ? 0.5 : -0.5) * separation - hip_x;
            const LegIkResult<double> ik =
                leg_inverse(g, LegPoint<double>{x, -(height - c.wheel_radius)});
            angle[3 * i] = ik.q.hip;
            angle[3 * i + 1] = ik.q.knee;
        }
    }

    // The posture the step is asked to reach.
    void command_posture(double height, double separation) {
        in.command.posture.height = num<T>(height);
        in.command.posture.wheel_separation = num<T>(separation);
    }

    static double gain(int joint) { return joint % 3 == 2 ? 4.4 / 12.0 : 1.0 / 12.0; }

    // One control period: sample the plant, run the step, apply the voltages.
    const StepOutputs<T>& tick(ModeRequest request = ModeRequest::None) {
        for (int j = 0; j < kJointCount; ++j) {
            in.joints.value.angle[j] = num<T>(angle[j]);
            in.joints.value.rate[j] = num<T>(rate[j]);
        }
        in.leader.present = leader_present;
        in.leader.age_us = leader_age_us;
        in.leader.value.range = num<T>(leader_range);
        in.leader.value.bearing = num<T>(leader_bearing);
        in.leader.value.sequence = leader_sequence;
        in.leader.value.quality = leader_quality;
        in.command.mode_request = request;
        step.run(in, out);
        const double dt = kControlPeriodS;
        for (int j = 0; j < kJointCount; ++j) {
            const double target = j == stuck_joint ? 0.0 : gain(j) * dbl(out.voltage[j]);
            rate[j] += (target - rate[j]) * dt / (lag_s + dt);
            if (j == stuck_joint && stuck_hard) rate[j] = 0.0;
            angle[j] += rate[j] * dt;
        }
        ++ticks;
        return out;
    }

    // A new camera frame every `every` ticks (30 fps ~ every 3 ticks).
    const StepOutputs<T>& tick_with_frames(int every = 3) {
        leader_present = true;
        if (ticks % every == 0) ++leader_sequence;
        return tick();
    }

    double separation() const {
        const LegGeometry<double> g;
        const ChassisGeometry<double> c;
        double x[kLegCount];
        for (int i = 0; i < kLegCount; ++i) {
            const double hip_x = is_front(static_cast<Leg>(i)) ? c.hip_x : -c.hip_x;
            x[i] = hip_x + leg_forward(g, LegAngles<double>{angle[3 * i], angle[3 * i + 1]}).x;
        }
        return (x[0] + x[1] - x[2] - x[3]) / 2;
    }
    double height() const {
        const LegGeometry<double> g;
        double z = 0;
        for (int i = 0; i < kLegCount; ++i) {
            z += leg_forward(g, LegAngles<double>{angle[3 * i], angle[3 * i + 1]}).z;
        }
        return -z / 4 + 0.10;
    }
};

}  // namespace mht::test
