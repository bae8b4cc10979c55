// Behaviour of the joint-rate PID (firmware/control/joint_pid.hpp) in each number type: sign,
// per-kind gains, derivative on the measurement (no kick on a demand step, none after reset
// or a dropout), the clamp and its flags, anti-windup release, validity gating, reset, and the
// Q16 integrator's lack of a dead band.
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>

#include "firmware/control/joint_pid.hpp"
#include "firmware/math/q16.hpp"

namespace {

using mht::JointKind;
using mht::JointPidOutput;
using mht::JointPidParams;
using mht::JointRatePid;
using mht::kJointCount;
using mht::Leg;
using mht::Q16;

template <class T>
T n(double v) {
    return mht::num<T>(v);
}
template <class T>
double d(T v) {
    return mht::NumTraits<T>::to_double(v);
}
template <class T>
double tol() {
    return std::is_same<T, Q16>::value ? 1e-4 : 1e-6;
}

// Twelve joints with the same demand, measurement and validity.
template <class T>
struct Joints {
    T desired[kJointCount]{};
    T measured[kJointCount]{};
    bool valid[kJointCount]{};
    Joints(double want, double have) {
        for (int j = 0; j < kJointCount; ++j) {
            desired[j] = n<T>(want);
            measured[j] = n<T>(have);
            valid[j] = true;
        }
    }
};

// Every field set, so retuning the defaults cannot change what these tests check.
template <class T>
JointPidParams<T> gains(double kp, double ki, double kd, double tau = 0.0) {
    JointPidParams<T> p;
    p.hip = p.knee = p.wheel = mht::JointPidGains<T>{n<T>(kp), n<T>(ki), n<T>(kd), n<T>(tau)};
    p.max_voltage = n<T>(12.0);
    p.dt = n<T>(0.01);
    return p;
}

template <class T>
JointPidOutput<T> step(JointRatePid<T>& pid, const JointPidParams<T>& p, const Joints<T>& j) {
    return pid.step(p, j.desired, j.measured, j.valid);
}

template <class T>
class JointPidTest : public ::testing::Test {};
using NumberTypes = ::testing::Types<Q16, float, double>;
TYPED_TEST_SUITE(JointPidTest, NumberTypes);

TYPED_TEST(JointPidTest, VoltagePushesTheRateTowardsTheDemand) {
    using T = TypeParam;
    JointRatePid<T> pid;
    const JointPidParams<T> p = gains<T>(2.0, 0.0, 0.0);
    const JointPidOutput<T> faster = step(pid, p, Joints<T>(1.0, 0.25));
    for (int j = 0; j < kJointCount; ++j) EXPECT_NEAR(d(faster.voltage[j]), 1.5, tol<T>());
    const JointPidOutput<T> slower = step(pid, p, Joints<T>(-1.0, 0.5));
    for (int j = 0; j < kJointCount; ++j) EXPECT_NEAR(d(slower.voltage[j]), -3.0, tol<T>());
    EXPECT_EQ(slower.limit_flags, mht::kLimitNone);
    EXPECT_EQ(slower.clamped_mask, 0);
}

TYPED_TEST(JointPidTest, EachJointKindUsesItsOwnGains) {
    using T = TypeParam;
    JointPidParams<T> p = gains<T>(0.0, 0.0, 0.0);
    p.hip.kp = n<T>(1.0);
    p.knee.kp = n<T>(2.0);
    p.wheel.kp = n<T>(3.0);
    JointRatePid<T> pid;
    const JointPidOutput<T> out = step(pid, p, Joints<T>(1.0, 0.0));
    for (int leg = 0; leg < mht::kLegCount; ++leg) {
        const Leg l = static_cast<Leg>(leg);
        EXPECT_NEAR(d(out.voltage[mht::joint_index(l, JointKind::Hip)]), 1.0, tol<T>());
        EXPECT_NEAR(d(out.voltage[mht::joint_index(l, JointKind::Knee)]), 2.0, tol<T>());
        EXPECT_NEAR(d(out.voltage[mht::joint_index(l, JointKind::Wheel)]), 3.0, tol<T>());
    }
}

TYPED_TEST(JointPidTest, IntegralAccumulatesErrorTimesGain) {
    using T = TypeParam;
    JointRatePid<T> pid;
    const JointPidParams<T> p = gains<T>(0.0, 5.0, 0.0);
    JointPidOutput<T> out{};
    for (int k = 0; k < 100; ++k) out = step(pid, p, Joints<T>(0.5, 0.3));  // 1 s at 0.2 rad/s
    EXPECT_NEAR(d(out.voltage[0]), 5.0 * 0.2 * 100 * d(p.dt), 10 * tol<T>());
    EXPECT_NEAR(d(pid.integral(0)), d(out.voltage[0]), tol<T>());
}

// A step of the demand moves only P and I: the derivative acts on the measurement.
TYPED_TEST(JointPidTest, DemandStepGivesNoDerivativeKick) {
    using T = TypeParam;
    const JointPidParams<T> p = gains<T>(1.0, 0.0, 0.5);
    JointRatePid<T> pid;
    for (int k = 0; k < 10; ++k) step(pid, p, Joints<T>(0.0, 0.2));
    const JointPidOutput<T> out = step(pid, p, Joints<T>(3.0, 0.2));
    EXPECT_NEAR(d(out.voltage[4]), 2.8, tol<T>());
}

// A rising measurement is braked: -K_D d(rate)/dt.
TYPED_TEST(JointPidTest, RisingMeasurementIsDamped) {
    using T = TypeParam;
    const JointPidParams<T> p = gains<T>(0.0, 0.0, 0.05);
    JointRatePid<T> pid;
    step(pid, p, Joints<T>(0.0, 1.0));
    const JointPidOutput<T> out = step(pid, p, Joints<T>(0.0, 1.1));  // 10 rad/s^2
    EXPECT_NEAR(d(out.voltage[7]), -0.05 * 0.1 / d(p.dt), 20 * tol<T>());
}

TYPED_TEST(JointPidTest, NoDerivativeKickOnTheFirstTickOrAfterReset) {
    using T = TypeParam;
    const JointPidParams<T> p = gains<T>(1.0, 0.0, 0.5);
    JointRatePid<T> pid;
    EXPECT_NEAR(d(step(pid, p, Joints<T>(2.0, 1.5)).voltage[0]), 0.5, tol<T>());
    for (int k = 0; k < 5; ++k) step(pid, p, Joints<T>(2.0, 1.5 + 0.1 * k));
    pid.reset();
    EXPECT_EQ(d(pid.integral(0)), 0.0);
    EXPECT_NEAR(d(step(pid, p, Joints<T>(-2.0, 4.0)).voltage[0]), -6.0, tol<T>());
}

TYPED_TEST(JointPidTest, VoltageIsClampedAndFlaggedPerJoint) {
    using T = TypeParam;
    const JointPidParams<T> p = gains<T>(10.0, 0.0, 0.0);
    JointRatePid<T> pid;
    Joints<T> j(0.0, 0.0);
    j.desired[3] = n<T>(5.0);    // FR_hip: 50 V wanted
    j.desired[8] = n<T>(-2.0);   // RL_wheel: -20 V wanted
    j.desired[11] = n<T>(1.0);   // RR_wheel: 10 V, inside
    const JointPidOutput<T> out = step(pid, p, j);
    EXPECT_EQ(d(out.voltage[3]), 12.0);
    EXPECT_EQ(d(out.voltage[8]), -12.0);
    EXPECT_NEAR(d(out.voltage[11]), 10.0, tol<T>());
    EXPECT_EQ(out.clamped_mask, (1u << 3) | (1u << 8));
    EXPECT_TRUE(out.limit_flags & mht::kLimitVoltage);
    EXPECT_EQ(d(pid.clamped_output(3)), 12.0);
}

// A stuck joint held against the clamp for 10 s keeps only the integral the clamp lets through
// (V_max - P), and the tick the demand reverses the voltage leaves the clamp.
TYPED_TEST(JointPidTest, AntiWindupReleasesTheTickTheErrorChangesSign) {
    using T = TypeParam;
    const JointPidParams<T> p = gains<T>(4.0, 20.0, 0.0);
    JointRatePid<T> pid;
    for (int k = 0; k < 1000; ++k) {
        const JointPidOutput<T> out = step(pid, p, Joints<T>(1.0, 0.0));
        if (k > 100) ASSERT_EQ(out.clamped_mask, 0x0FFF) << k;
    }
    EXPECT_NEAR(d(pid.integral(5)), 12.0 - 4.0, tol<T>());
    const JointPidOutput<T> reversed = step(pid, p, Joints<T>(-1.0, 0.0));
    EXPECT_NEAR(d(reversed.voltage[5]), -4.0 + 8.0 - 20.0 * d(p.dt), tol<T>());
    EXPECT_EQ(reversed.clamped_mask, 0);
    // Without anti-windup the integral would be 20 V/rad * 10 s * 1 rad/s = 200 V.
}

TYPED_TEST(JointPidTest, ProportionalOnlyControllerNeverAcquiresAnIntegral) {
    using T = TypeParam;
    const JointPidParams<T> p = gains<T>(50.0, 0.0, 0.0);
    JointRatePid<T> pid;
    for (int k = 0; k < 100; ++k) step(pid, p, Joints<T>(1.0, 0.0));
    EXPECT_EQ(d(pid.integral(0)), 0.0);
    EXPECT_NEAR(d(step(pid, p, Joints<T>(0.1, 0.0)).voltage[0]), 50.0 * d(n<T>(0.1)), tol<T>());
}

// Invalid feedback: 0 V, the integral held, the derivative restarted; other joints unaffected.
TYPED_TEST(JointPidTest, InvalidJointOutputsZeroAndHoldsItsState) {
    using T = TypeParam;
    const JointPidParams<T> p = gains<T>(1.0, 5.0, 0.5);
    JointRatePid<T> pid;
    for (int k = 0; k < 50; ++k) step(pid, p, Joints<T>(1.0, 0.5));
    const double held = d(pid.integral(2));
    Joints<T> dropout(1.0, 0.5);
    dropout.valid[2] = false;
    dropout.measured[2] = n<T>(100.0);  // garbage while invalid
    for (int k = 0; k < 20; ++k) {
        const JointPidOutput<T> out = step(pid, p, dropout);
        ASSERT_EQ(d(out.voltage[2]), 0.0);
        ASSERT_GT(d(out.voltage[1]), 0.5);
    }
    EXPECT_EQ(d(pid.integral(2)), held);
    // Back with a very different rate: no derivative kick from the jump over the dropout.
    Joints<T> back(1.0, 0.5);
    back.measured[2] = n<T>(-0.5);
    const JointPidOutput<T> out = step(pid, p, back);
    const double expected = 1.0 * 1.5 + held + 5.0 * 1.5 * d(p.dt);
    // The derivative state decayed to ~0 while the rate was steady before the dropout.
    EXPECT_NEAR(d(out.voltage[2]), expected, 10 * tol<T>());
}

// Q16: an error whose integral step K_I e dt is far below one LSB still integrates.
TEST(JointPidQ16, TinyErrorsIntegrateWithoutADeadBand) {
    const JointPidParams<Q16> p = gains<Q16>(0.0, 0.1, 0.0);
    JointRatePid<Q16> pid;
    const Joints<Q16> j(0.001, 0.0);  // 0.1 * 0.001 * 0.01 = 1e-6 V per tick = 0.07 LSB
    for (int k = 0; k < 10000; ++k) pid.step(p, j.desired, j.measured, j.valid);
    const double exact = d(p.wheel.ki * j.desired[0]) * d(p.dt) * 10000;  // 0.01 V
    EXPECT_NEAR(pid.integral(2).to_double(), exact, 1.0 / 65536.0);
    EXPECT_GT(pid.integral(2).to_double(), 0.009);
}

// Extreme inputs: enormous rates and gains stay clamped at +-V_max with the error's sign (a
// fresh controller each time, so no derivative is involved).
TEST(JointPidQ16, ExtremesStayClampedWithTheErrorsSign) {
    const JointPidParams<Q16> p = gains<Q16>(30000.0, 30000.0, 30000.0);
    const double rates[] = {32000.0, -32000.0, 0.0, 1e-3, -30000.0};
    int cases = 0;
    for (double want : rates) {
        for (double have : rates) {
            JointRatePid<Q16> pid;
            const Joints<Q16> j(want, have);
            const JointPidOutput<Q16> out = pid.step(p, j.desired, j.measured, j.valid);
            const double expected = want > have ? 12.0 : (want < have ? -12.0 : 0.0);
            for (int k = 0; k < kJointCount; ++k) {
                ASSERT_EQ(out.voltage[k].to_double(), expected) << want << " " << have;
            }
            ++cases;
        }
    }
    EXPECT_EQ(cases, 25);
}

}  // namespace
