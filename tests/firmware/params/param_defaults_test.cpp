// The defaults, ranges and ids of every parameter as they were before the table moved to
// tools/params/params.py (dumped from the hand-written firmware/params/param_fields.hpp and the
// structs' initialisers at commit 053579e): the generated table must reproduce them bit for bit,
// and an id must keep its name (it is the bus address and the flash key). One deliberate
// change since: the paper law's gains and dead-zones (lf.kp_x .. lf.dead_zone_y) are the
// values tools/calibrate-twin fitted jointly with the hydraulic twin
// (host_sim/plant/calibrations/FIT_REPORT.md).
#include <gtest/gtest.h>

#include <cstring>

#include "firmware/params/param_fields.hpp"
#include "firmware/params/params.hpp"

namespace {

using mht::Q16;

struct Before {
    int id;
    const char* name;
    const char* unit;
    double default_value, min, max;  // %.17g: reads back as the same double
    int32_t default_raw, min_raw, max_raw;  // Q16
};

// clang-format off
constexpr Before kBefore[] = {
    {0, "geom.wheel_radius", "m", 0.10000000000000001, 0.02, 0.5, 6554, 1311, 32768},
    {1, "geom.half_track", "m", 0.28000000000000003, 0.050000000000000003, 1, 18350, 3277, 65536},
    {2, "geom.hip_x", "m", 0.29999999999999999, 0.050000000000000003, 1.5, 19661, 3277, 98304},
    {3, "geom.hip_y", "m", 0.28000000000000003, 0.050000000000000003, 1, 18350, 3277, 65536},
    {4, "geom.thigh", "m", 0.28000000000000003, 0.050000000000000003, 1, 18350, 3277, 65536},
    {5, "geom.shank", "m", 0.28000000000000003, 0.050000000000000003, 1, 18350, 3277, 65536},
    {6, "setpoint.pitch", "rad", 0, -0.59999999999999998, 0.59999999999999998, 0, -39322, 39322},
    {7, "setpoint.roll", "rad", 0, -0.59999999999999998, 0.59999999999999998, 0, -39322, 39322},
    {8, "setpoint.height", "m", 0.38, 0.050000000000000003, 2, 24904, 3277, 131072},
    {9, "setpoint.separation", "m", 0.59999999999999998, 0, 3, 39322, 0, 196608},
    {10, "setpoint.pitch_max", "rad", 0.26179938779914941, 0, 0.59999999999999998, 17157, 0, 39322},
    {11, "setpoint.roll_max", "rad", 0.26179938779914941, 0, 0.59999999999999998, 17157, 0, 39322},
    {12, "setpoint.height_min", "m", 0.20000000000000001, 0.050000000000000003, 2, 13107, 3277, 131072},
    {13, "setpoint.height_max", "m", 0.59999999999999998, 0.050000000000000003, 2, 39322, 3277, 131072},
    {14, "setpoint.separation_min", "m", 0, 0, 3, 0, 0, 196608},
    {15, "setpoint.separation_max", "m", 1.1000000000000001, 0, 3, 72090, 0, 196608},
    {16, "posture.k_pitch", "1/s", 3, 0, 20, 196608, 0, 1310720},
    {17, "posture.k_roll", "1/s", 2, 0, 20, 131072, 0, 1310720},
    {18, "posture.k_height", "1/s", 2, 0, 20, 131072, 0, 1310720},
    {19, "posture.k_wheel_x", "1/s", 1, 0, 20, 65536, 0, 1310720},
    {20, "posture.hip_rate_max", "rad/s", 0.59999999999999998, 0.01, 5, 39322, 655, 327680},
    {21, "posture.knee_rate_max", "rad/s", 0.59999999999999998, 0.01, 5, 39322, 655, 327680},
    {22, "posture.singular_threshold", "1", 0.20000000000000001, 0.01, 0.90000000000000002, 13107, 655, 58982},
    {23, "posture.damping_max", "1", 0.10000000000000001, 0, 1, 6554, 0, 65536},
    {24, "limits.hip_min", "rad", -1.7453292519943295, -3.1415926535897931, 3.1415926535897931, -114382, -205887, 205887},
    {25, "limits.hip_max", "rad", 1.7453292519943295, -3.1415926535897931, 3.1415926535897931, 114382, -205887, 205887},
    {26, "limits.knee_min", "rad", -2.9670597283903604, -3.1415926535897931, 0, -194449, -205887, 0},
    {27, "limits.knee_max", "rad", 0, -3.1415926535897931, 0, 0, -205887, 0},
    {28, "imu.time_constant", "s", 1, 0.01, 100, 65536, 655, 6553600},
    {29, "imu.accel_gate", "1", 0.20000000000000001, 0.01, 1, 13107, 655, 65536},
    {30, "imu.gravity", "m/s^2", 9.8066499999999994, 9, 10.5, 642689, 589824, 688128},
    {31, "lf.kp_x", "1/s", 0.98899999999999999, 0, 100, 64815, 0, 6553600},
    {32, "lf.ki_x", "1/s^2", 0.0013569999999999999, 0, 100, 89, 0, 6553600},
    {33, "lf.kd_x", "1", 0, 0, 100, 0, 0, 6553600},
    {34, "lf.kp_y", "rad/(m s)", 0.20619999999999999, 0, 100, 13514, 0, 6553600},
    {35, "lf.ki_y", "rad/(m s^2)", 0.00086229999999999998, 0, 100, 57, 0, 6553600},
    {36, "lf.kd_y", "rad/m", 0, 0, 100, 0, 0, 6553600},
    {37, "lf.dead_zone_x", "m", 0.03075, 0, 5, 2015, 0, 327680},
    {38, "lf.dead_zone_y", "m", 0.032329999999999998, 0, 5, 2119, 0, 327680},
    {39, "lf.max_speed", "m/s", 0.44, 0, 5, 28836, 0, 327680},
    {40, "lf.max_turn_rate", "rad/s", 0.31415926535897931, 0, 3, 20589, 0, 196608},
    {41, "lf.derivative_tau", "s", 0.050000000000000003, 0, 10, 3277, 0, 655360},
    {42, "stop.max_accel", "m/s^2", 0.5, 0.01, 10, 32768, 655, 655360},
    {43, "stop.max_turn_accel", "rad/s^2", 1, 0.01, 20, 65536, 655, 1310720},
    {44, "pid.hip.kp", "V/(rad/s)", 10, 0, 1000, 655360, 0, 65536000},
    {45, "pid.hip.ki", "V/rad", 50, 0, 10000, 3276800, 0, 655360000},
    {46, "pid.hip.kd", "V/(rad/s^2)", 0, 0, 100, 0, 0, 6553600},
    {47, "pid.hip.tau", "s", 0.02, 0, 10, 1311, 0, 655360},
    {48, "pid.knee.kp", "V/(rad/s)", 10, 0, 1000, 655360, 0, 65536000},
    {49, "pid.knee.ki", "V/rad", 50, 0, 10000, 3276800, 0, 655360000},
    {50, "pid.knee.kd", "V/(rad/s^2)", 0, 0, 100, 0, 0, 6553600},
    {51, "pid.knee.tau", "s", 0.02, 0, 10, 1311, 0, 655360},
    {52, "pid.wheel.kp", "V/(rad/s)", 2.5, 0, 1000, 163840, 0, 65536000},
    {53, "pid.wheel.ki", "V/rad", 12, 0, 10000, 786432, 0, 655360000},
    {54, "pid.wheel.kd", "V/(rad/s^2)", 0, 0, 100, 0, 0, 6553600},
    {55, "pid.wheel.tau", "s", 0.02, 0, 10, 1311, 0, 655360},
    {56, "pid.v_max", "V", 12, 0.10000000000000001, 48, 786432, 6554, 3145728},
    {57, "timeout.joints", "s", 0.125, 0.0050000000000000001, 1, 8192, 328, 65536},
    {58, "timeout.imu", "s", 0.125, 0.0050000000000000001, 1, 8192, 328, 65536},
    {59, "timeout.leader", "s", 0.29999999999999999, 0.02, 10, 19661, 1311, 655360},
    {60, "timeout.command", "s", 0.5, 0.02, 60, 32768, 1311, 3932160},
    {61, "stuck.rate", "rad/s", 0.050000000000000003, 0, 10, 3277, 0, 655360},
    {62, "stuck.time", "s", 0.10000000000000001, 0.02, 10, 6554, 1311, 655360},
    {63, "enh.est.alpha", "1", 0.34999999999999998, 0.01, 1, 22938, 655, 65536},
    {64, "enh.est.beta", "1", 0.029999999999999999, 0, 1, 1966, 0, 65536},
    {65, "enh.est.gate", "m", 0.34999999999999998, 0.050000000000000003, 10, 22938, 3277, 655360},
    {66, "enh.est.max_speed", "m/s", 3, 0, 10, 196608, 0, 655360},
    {67, "enh.kp_x", "1/s", 3, 0, 20, 196608, 0, 1310720},
    {68, "enh.brake_decel", "m/s^2", 0.59999999999999998, 0, 10, 39322, 0, 655360},
    {69, "enh.kp_y", "1/s", 3.5, 0, 20, 229376, 0, 1310720},
    {70, "enh.dead_zone_x", "m", 0.02, 0, 1, 1311, 0, 65536},
    {71, "enh.dead_zone_y", "m", 0.02, 0, 1, 1311, 0, 65536},
    {72, "enh.lever_min", "m", 0.29999999999999999, 0.050000000000000003, 5, 19661, 3277, 327680},
    {73, "enh.ff_speed_min", "m/s", 0.050000000000000003, 0, 2, 3277, 0, 131072},
    {74, "enh.ff_speed_full", "m/s", 0.10000000000000001, 0, 2, 6554, 0, 131072},
    {75, "enh.still_time", "s", 0.29999999999999999, 0, 10, 19661, 0, 655360},
    {76, "enh.skid_per_separation", "1/m", 1, 0, 10, 65536, 0, 655360},
    {77, "enh.separation_ref", "m", 0.59999999999999998, 0, 3, 39322, 0, 196608},
    {78, "enh.turn_kp", "1", 1, 0, 20, 65536, 0, 1310720},
    {79, "enh.turn_ki", "1/s", 2, 0, 100, 131072, 0, 6553600},
    {80, "enh.turn_cmd_max", "rad/s", 1, 0, 5, 65536, 0, 327680},
    {81, "enh.integral_bleed_tau", "s", 0.5, 0.01, 100, 32768, 655, 6553600},
    {82, "enh.max_speed", "m/s", 0.44, 0, 5, 28836, 0, 327680},
    {83, "enh.max_turn_rate", "rad/s", 0.31415926535897931, 0, 3, 20589, 0, 196608},
    {84, "enh.max_accel", "m/s^2", 2, 0.01, 20, 131072, 655, 1310720},
    {85, "enh.max_brake", "m/s^2", 3, 0.01, 20, 196608, 655, 1310720},
    {86, "enh.max_jerk", "m/s^3", 40, 0.10000000000000001, 1000, 2621440, 6554, 65536000},
    {87, "enh.max_turn_accel", "rad/s^2", 8, 0.01, 50, 524288, 655, 3276800},
    {88, "enh.max_turn_brake", "rad/s^2", 12, 0.01, 50, 786432, 655, 3276800},
    {89, "enh.max_turn_jerk", "rad/s^3", 200, 0.10000000000000001, 1000, 13107200, 6554, 65536000},
    {90, "enh.k_track", "1/s", 15, 0.10000000000000001, 100, 983040, 6554, 6553600},
    {91, "enh.est.alpha_still", "1", 0.050000000000000003, 0.01, 1, 3277, 655, 65536},
    {92, "enh.est.beta_still", "1", 0.0050000000000000001, 0, 1, 328, 0, 65536},
    {93, "enh.turn_servo_full", "rad/s", 0.050000000000000003, 0, 1, 3277, 0, 65536},
    {94, "enh.est.manoeuvre", "m", 0.014999999999999999, 0, 1, 983, 0, 65536},
    {95, "enh.est.manoeuvre_lateral", "m", 0.0080000000000000002, 0, 1, 524, 0, 65536},
    {96, "stuck.command_rate", "rad/s", 0.10000000000000001, 0.01, 10, 6554, 655, 655360},
    {97, "stuck.voltage", "V", 2, 0.10000000000000001, 48, 131072, 6554, 3145728},
    {98, "imu.gyro_max", "rad/s", 5, 0.5, 30, 327680, 32768, 1966080},
    {99, "imu.accel_min", "m/s^2", 2, 0, 9, 131072, 0, 589824},
    {100, "imu.accel_max", "m/s^2", 40, 10.5, 100, 2621440, 688128, 6553600},
    {101, "gate.range", "m", 0.25, 0.01, 100, 16384, 655, 6553600},
    {102, "gate.bearing", "rad", 0.20000000000000001, 0.01, 10, 13107, 655, 655360},
    {103, "gate.range_rate", "m/s", 1, 0, 100, 65536, 0, 6553600},
    {104, "gate.bearing_rate", "rad/s", 2, 0, 100, 131072, 0, 6553600},
    {105, "enh.lateral_first", "m", 0.070000000000000007, 0, 1, 4588, 0, 65536},
    {106, "enh.turn_servo_band", "rad/s", 0.01, 0, 1, 655, 0, 65536},
};
// clang-format on

// Added since the table moved: each new parameter's row, held to the same bit-for-bit check.
// clang-format off
constexpr Before kAdded[] = {
    {107, "guard.stop_range", "m", 0.75, 0, 20, 49152, 0, 1310720},
    {108, "guard.brake", "m/s^2", 1, 0.01, 10, 65536, 655, 655360},
    {109, "follow.open_voltage_leg", "V", 0.45000000000000001, 0.050000000000000003, 12, 29491, 3277, 786432},
    {110, "follow.open_voltage_wheel", "V", 0.75, 0.050000000000000003, 12, 49152, 3277, 786432},
    {111, "follow.travel", "rad", 0.00029999999999999997, 5.0000000000000002e-05, 0.10000000000000001, 20, 3, 6554},
    {112, "follow.error", "rad", 0.0030000000000000001, 0.0001, 1, 197, 7, 65536},
    {113, "follow.time", "s", 0.14999999999999999, 0.02, 10, 9830, 1311, 655360},
    {114, "posture.law", "1", 0, 0, 1, 0, 0, 65536},
};
// clang-format on

// The field with b's id has b's name, unit, range and default, bit for bit in Q16 and double.
void expect_row(const Before& b) {
    const mht::ParamField<Q16>* q = mht::param_by_id<Q16>(b.id);
    const mht::ParamField<double>* d = mht::param_by_id<double>(b.id);
    ASSERT_NE(q, nullptr) << b.name;
    ASSERT_NE(d, nullptr) << b.name;
    EXPECT_STREQ(q->name, b.name);
    EXPECT_STREQ(q->unit, b.unit) << b.name;
    EXPECT_EQ(q->default_value.raw(), b.default_raw) << b.name;
    EXPECT_EQ(q->min.raw(), b.min_raw) << b.name;
    EXPECT_EQ(q->max.raw(), b.max_raw) << b.name;
    EXPECT_EQ(std::memcmp(&d->default_value, &b.default_value, sizeof(double)), 0) << b.name;
    EXPECT_EQ(std::memcmp(&d->min, &b.min, sizeof(double)), 0) << b.name;
    EXPECT_EQ(std::memcmp(&d->max, &b.max, sizeof(double)), 0) << b.name;
}

TEST(ParamDefaults, EveryIdKeepsItsNameUnitRangeAndDefaultBitForBit) {
    for (const Before& b : kBefore) expect_row(b);
}

TEST(ParamDefaults, DefaultParamsCarryTheTableDefaults) {
    // What a board boots with: the same values through the struct, for Q16 and double.
    const mht::Params<Q16> pq = mht::default_params<Q16>();
    const mht::Params<double> pd = mht::default_params<double>();
    for (const Before& b : kBefore) {
        EXPECT_EQ(mht::param_by_id<Q16>(b.id)->get(pq).raw(), b.default_raw) << b.name;
        const double v = mht::param_by_id<double>(b.id)->get(pd);
        EXPECT_EQ(std::memcmp(&v, &b.default_value, sizeof(double)), 0) << b.name;
    }
}

TEST(ParamDefaults, EachAddedParameterHasItsIdNameRangeAndDefault) {
    for (const Before& b : kAdded) expect_row(b);
}

TEST(ParamDefaults, NoParameterWasDroppedAndNewOnesTakeNewIds) {
    constexpr int kBeforeCount = static_cast<int>(sizeof(kBefore) / sizeof(kBefore[0]));
    EXPECT_EQ(kBeforeCount, 107);
    EXPECT_GE(mht::kParamFieldCount<Q16>, kBeforeCount);
    EXPECT_GE(mht::kParamNextId, kBeforeCount);
    for (const mht::ParamField<Q16>& f : mht::kParamFields<Q16>) {
        EXPECT_LT(f.id, mht::kParamNextId) << f.name;
        if (f.id >= kBeforeCount) continue;  // added after the table moved
        EXPECT_STREQ(f.name, kBefore[f.id].name);
    }
}

}  // namespace
