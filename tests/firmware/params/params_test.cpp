// Parameters: the documented defaults, the name table, range and consistency
// validation, and "rejected means the old set is kept".
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <string>

#include "firmware/app/control_step.hpp"
#include "firmware/params/param_fields.hpp"
#include "firmware/params/param_validation.hpp"
#include "firmware/params/params.hpp"

namespace {

using mht::ParamError;
using mht::Params;
using mht::Q16;

double d(Q16 v) { return v.to_double(); }
double d(float v) { return v; }
double d(double v) { return v; }

template <class T>
class ParamsTyped : public ::testing::Test {};
using NumberTypes = ::testing::Types<Q16, float, double>;
TYPED_TEST_SUITE(ParamsTyped, NumberTypes);

TYPED_TEST(ParamsTyped, DefaultsAreValid) {
    const mht::ParamStatus s = mht::validate_params(mht::default_params<TypeParam>());
    EXPECT_TRUE(s.ok()) << (s.field >= 0 ? mht::param_field_name<TypeParam>(s.field) : "");
}

TEST(Params, DefaultsAreDesignSection4) {
    const Params<double> p = mht::default_params<double>();
    EXPECT_DOUBLE_EQ(p.geometry.wheel_radius, 0.10);
    EXPECT_DOUBLE_EQ(p.geometry.half_track, 0.28);
    EXPECT_DOUBLE_EQ(p.geometry.hip_x, 0.30);
    EXPECT_DOUBLE_EQ(p.geometry.hip_y, 0.28);
    EXPECT_DOUBLE_EQ(p.geometry.leg.thigh, 0.28);
    EXPECT_DOUBLE_EQ(p.geometry.leg.shank, 0.28);
    EXPECT_DOUBLE_EQ(p.posture_default.height, 0.38);  // neutral posture
    EXPECT_DOUBLE_EQ(p.posture_default.wheel_separation, 0.60);
    EXPECT_DOUBLE_EQ(p.lf.max_speed, 0.44);
    EXPECT_NEAR(p.lf.max_turn_rate, 18.0 * M_PI / 180.0, 1e-12);
    EXPECT_DOUBLE_EQ(p.pid.max_voltage, 12.0);
    EXPECT_DOUBLE_EQ(p.timeout.leader, 0.3);
    // The paper's postures lie inside the setpoint limits.
    for (const mht::PostureSpec& s : {mht::kSteeringPosture, mht::kRampPosture, mht::kNeutralPosture}) {
        EXPECT_GE(s.height_m, p.posture_limits.height_min);
        EXPECT_LE(s.height_m, p.posture_limits.height_max);
        EXPECT_GE(s.wheel_separation_m, p.posture_limits.separation_min);
        EXPECT_LE(s.wheel_separation_m, p.posture_limits.separation_max);
    }
}

TEST(Params, NamesAreUniqueAndFoundAgain) {
    std::set<std::string> names;
    for (int i = 0; i < mht::kParamFieldCount<double>; ++i) {
        const char* name = mht::param_field_name<double>(i);
        ASSERT_NE(name, nullptr);
        EXPECT_TRUE(names.insert(name).second) << "duplicate " << name;
        EXPECT_EQ(mht::find_param_field<double>(name), i);
        EXPECT_STREQ(mht::param_field_name<Q16>(i), name);  // same table for every T
    }
    EXPECT_EQ(mht::find_param_field<double>("lf.kp_y"), mht::find_param_field<Q16>("lf.kp_y"));
    EXPECT_EQ(mht::find_param_field<double>("no.such"), -1);
    EXPECT_EQ(mht::find_param_field<double>("lf.kp_x2"), -1);
    EXPECT_EQ(mht::find_param_field<double>("lf.kp"), -1);
    EXPECT_EQ(mht::find_param_field<double>(nullptr), -1);
    EXPECT_EQ(mht::param_field_name<double>(mht::kParamFieldCount<double>), nullptr);
    EXPECT_GE(mht::kParamFieldCount<double>, 60);
}

TEST(Params, EachNameReachesItsOwnMember) {
    // Setting one field through the table changes that field and no other.
    const Params<double> base = mht::default_params<double>();
    const int n = mht::kParamFieldCount<double>;
    for (int i = 0; i < n; ++i) {
        Params<double> p = base;
        const auto& f = mht::kParamFields<double>[i];
        const double v = f.min + 0.37 * (f.max - f.min);
        f.ref(p) = v;
        for (int k = 0; k < n; ++k) {
            const auto& other = mht::kParamFields<double>[k];
            EXPECT_EQ(other.get(p), k == i ? v : other.get(base)) << f.name << " vs " << other.name;
        }
    }
    Params<double> p = base;
    mht::kParamFields<double>[mht::find_param_field<double>("lf.kp_x")].ref(p) = 1.25;
    EXPECT_EQ(p.lf.kp_x, 1.25);
    mht::kParamFields<double>[mht::find_param_field<double>("pid.wheel.ki")].ref(p) = 7.5;
    EXPECT_EQ(p.pid.wheel.ki, 7.5);
}

TYPED_TEST(ParamsTyped, OutOfRangeIsRejectedNamingTheFieldAndKeepsTheOldValue) {
    using T = TypeParam;
    for (int i = 0; i < mht::kParamFieldCount<T>; ++i) {
        const auto& f = mht::kParamFields<T>[i];
        Params<T> p = mht::default_params<T>();
        const T old = f.get(p);
        const double span = d(f.max) - d(f.min);
        for (const double bad : {d(f.min) - 0.01 * span - 1e-3, d(f.max) + 0.01 * span + 1e-3}) {
            const mht::ParamStatus s = mht::set_param(p, f.name, mht::num<T>(bad));
            EXPECT_EQ(s.error, ParamError::OutOfRange) << f.name << " = " << bad;
            EXPECT_EQ(s.field, i) << f.name;
            EXPECT_EQ(f.get(p), old) << f.name;
        }
    }
}

TEST(Params, AValueInsideItsRangeIsAccepted) {
    Params<Q16> p = mht::default_params<Q16>();
    EXPECT_TRUE(mht::set_param(p, "lf.kp_x", Q16::from_double(0.8)).ok());
    EXPECT_EQ(p.lf.kp_x, Q16::from_double(0.8));
    Q16 read{};
    EXPECT_TRUE(mht::get_param(p, "lf.kp_x", read));
    EXPECT_EQ(read, Q16::from_double(0.8));
    EXPECT_FALSE(mht::get_param(p, "lf.nope", read));
    EXPECT_EQ(mht::set_param(p, "lf.nope", Q16::one()).error, ParamError::UnknownName);
}

struct Inconsistency {
    const char* set;
    double value;
    const char* named;
};

TEST(Params, InconsistentSetsAreRejectedNamingTheField) {
    const Inconsistency cases[] = {
        {"limits.hip_min", 1.9, "limits.hip_max"},        // min above max
        {"limits.knee_max", -3.0, "limits.knee_max"},     // below knee_min
        {"setpoint.height_max", 0.15, "setpoint.height_max"},
        {"setpoint.separation_max", 0.0, "setpoint.separation"},  // default now outside
        {"setpoint.height", 0.7, "setpoint.height"},      // outside the setpoint limits
        {"setpoint.pitch", 0.5, "setpoint.pitch"},
        {"geom.thigh", 0.2, "setpoint.height_max"},       // 0.6 m no longer reachable
        {"setpoint.height_min", 0.08, "setpoint.height_min"},  // hips below wheel centres
    };
    for (const Inconsistency& c : cases) {
        Params<double> p = mht::default_params<double>();
        const Params<double> before = p;
        const mht::ParamStatus s = mht::set_param(p, c.set, c.value);
        EXPECT_EQ(s.error, ParamError::Inconsistent) << c.set;
        ASSERT_GE(s.field, 0) << c.set;
        EXPECT_STREQ(mht::param_field_name<double>(s.field), c.named) << c.set;
        EXPECT_EQ(std::memcmp(&p, &before, sizeof p), 0) << c.set << ": the old set is kept";
    }
}

TEST(Params, ControlStepKeepsItsSetWhenANewOneIsRejected) {
    mht::ControlStep<Q16> step(mht::default_params<Q16>());
    EXPECT_TRUE(step.init_status().ok());
    Params<Q16> good = mht::default_params<Q16>();
    good.lf.kp_x = Q16::from_double(0.9);
    EXPECT_TRUE(step.set_params(good).ok());
    EXPECT_EQ(step.params().lf.kp_x, Q16::from_double(0.9));

    Params<Q16> bad = good;
    bad.lf.kp_x = Q16::from_double(1.1);
    bad.pid.max_voltage = Q16::from_double(100.0);
    const mht::ParamStatus s = step.set_params(bad);
    EXPECT_EQ(s.error, ParamError::OutOfRange);
    EXPECT_STREQ(mht::param_field_name<Q16>(s.field), "pid.v_max");
    EXPECT_EQ(step.params().lf.kp_x, Q16::from_double(0.9));  // nothing of `bad` applied
    EXPECT_EQ(step.params().pid.max_voltage, Q16::from_double(12.0));
}

TEST(Params, ControlStepBuiltFromAnInvalidSetRunsOnDefaults) {
    Params<double> bad = mht::default_params<double>();
    bad.timeout.imu = -1.0;
    const mht::ControlStep<double> step(bad);
    EXPECT_EQ(step.init_status().error, ParamError::OutOfRange);
    EXPECT_STREQ(mht::param_field_name<double>(step.init_status().field), "timeout.imu");
    EXPECT_EQ(step.params().timeout.imu, mht::default_params<double>().timeout.imu);
}

}  // namespace
