// Behaviour of the leader-follower law (firmware/control/leader_follower.hpp) in each number
// type: signs, dead-zones, the override, saturation and anti-windup, the filtered derivative
// (no kick after reset or a setpoint step), eq. 8's sign-modified integral, reset, Q16 range.
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>

#include "firmware/control/leader_follower.hpp"
#include "firmware/math/q16.hpp"

namespace {

using mht::LeaderFollowerInput;
using mht::LeaderFollowerLaw;
using mht::LeaderFollowerOutput;
using mht::LeaderFollowerParams;
using mht::Q16;

template <class T>
T n(double v) {
    return mht::num<T>(v);
}
template <class T>
double d(T v) {
    return mht::NumTraits<T>::to_double(v);
}

// Leader at (range, bearing), setpoint 1 m straight ahead.
template <class T>
LeaderFollowerInput<T> leader(double range, double bearing, bool override_turn = false,
                              double range_d = 1.0, double bearing_d = 0.0) {
    return LeaderFollowerInput<T>{n<T>(range), n<T>(bearing), n<T>(range_d), n<T>(bearing_d),
                                  override_turn};
}

// Plain gains, no dead-zone, generous limits: the unshaped law. Every field is set here, so
// retuning the defaults cannot change what these tests check.
template <class T>
LeaderFollowerParams<T> plain() {
    LeaderFollowerParams<T> p;
    p.kp_x = n<T>(0.5);
    p.ki_x = n<T>(0.05);
    p.kd_x = n<T>(0.1);
    p.kp_y = n<T>(1.0);
    p.ki_y = n<T>(0.1);
    p.kd_y = n<T>(0.05);
    p.derivative_tau = n<T>(0.05);
    p.dt = n<T>(0.01);
    p.dead_zone_x = n<T>(0.0);
    p.dead_zone_y = n<T>(0.0);
    p.max_speed = n<T>(10.0);
    p.max_turn_rate = n<T>(10.0);
    return p;
}

// Q16 results sit a few LSB from the exact value; float and double much closer.
template <class T>
double tol() {
    return std::is_same<T, Q16>::value ? 2e-4 : 1e-5;
}

template <class T>
class LeaderFollowerTest : public ::testing::Test {};
using NumberTypes = ::testing::Types<Q16, float, double>;
TYPED_TEST_SUITE(LeaderFollowerTest, NumberTypes);

TYPED_TEST(LeaderFollowerTest, LeaderToTheLeftTurnsLeftAndToTheRightTurnsRight) {
    using T = TypeParam;
    LeaderFollowerLaw<T> law;
    const LeaderFollowerOutput<T> left = law.step(plain<T>(), leader<T>(1.0, 0.3));
    EXPECT_GT(d(left.e_y), 0.0);
    EXPECT_GT(d(left.omega_d), 0.0);  // counter-clockwise
    law.reset();
    const LeaderFollowerOutput<T> right = law.step(plain<T>(), leader<T>(1.0, -0.3));
    EXPECT_LT(d(right.e_y), 0.0);
    EXPECT_LT(d(right.omega_d), 0.0);
}

TYPED_TEST(LeaderFollowerTest, LeaderTooFarDrivesForwardAndTooCloseBackward) {
    using T = TypeParam;
    LeaderFollowerLaw<T> law;
    const LeaderFollowerOutput<T> far = law.step(plain<T>(), leader<T>(1.6, 0.0));
    EXPECT_NEAR(d(far.e_x), 0.6, tol<T>());
    EXPECT_GT(d(far.v_xd), 0.0);
    EXPECT_NEAR(d(far.omega_d), 0.0, tol<T>());
    law.reset();
    const LeaderFollowerOutput<T> close = law.step(plain<T>(), leader<T>(0.5, 0.0));
    EXPECT_NEAR(d(close.e_x), -0.5, tol<T>());
    EXPECT_LT(d(close.v_xd), 0.0);
}

// Eqs. 5-6 in the follower's frame: a setpoint at 45 deg left and a leader straight ahead.
TYPED_TEST(LeaderFollowerTest, ErrorsAreEquationsFiveAndSix) {
    using T = TypeParam;
    LeaderFollowerLaw<T> law;
    const LeaderFollowerOutput<T> out =
        law.step(plain<T>(), leader<T>(2.0, 0.0, false, 1.0, 0.7853981633974483));
    EXPECT_NEAR(d(out.e_x), 2.0 - std::sqrt(0.5), tol<T>());
    EXPECT_NEAR(d(out.e_y), -std::sqrt(0.5), tol<T>());
}

TYPED_TEST(LeaderFollowerTest, FirstTickIsProportionalPlusOneIntegralStep) {
    using T = TypeParam;
    const LeaderFollowerParams<T> p = plain<T>();
    LeaderFollowerLaw<T> law;
    const LeaderFollowerOutput<T> out = law.step(p, leader<T>(1.4, 0.2));
    const double e_x = 1.4 * std::cos(0.2) - 1.0, e_y = 1.4 * std::sin(0.2);
    const double dt = d(p.dt);
    EXPECT_NEAR(d(out.v_xd), d(p.kp_x) * e_x + d(p.ki_x) * e_x * dt, tol<T>());
    EXPECT_NEAR(d(out.omega_d), d(p.kp_y) * e_y + d(p.ki_y) * e_y * dt, tol<T>());
}

TYPED_TEST(LeaderFollowerTest, InsideBothDeadZonesTheOutputIsExactlyZero) {
    using T = TypeParam;
    LeaderFollowerParams<T> p = plain<T>();
    p.ki_x = n<T>(0.0);
    p.ki_y = n<T>(0.0);
    p.dead_zone_x = n<T>(0.1);
    p.dead_zone_y = n<T>(0.1);
    LeaderFollowerLaw<T> law;
    // A leader wandering inside the zone: proportional and derivative terms must both vanish.
    for (int k = 0; k < 200; ++k) {
        const double wobble = 0.08 * std::sin(0.37 * k);
        const LeaderFollowerOutput<T> out =
            law.step(p, leader<T>(1.0 + wobble, 0.08 * std::cos(0.23 * k)));
        ASSERT_EQ(d(out.v_xd), 0.0) << k;
        ASSERT_EQ(d(out.omega_d), 0.0) << k;
        ASSERT_TRUE(out.limit_flags & mht::kLimitDeadZone) << k;
        EXPECT_NE(d(out.e_x), 0.0) << "errors are reported before the dead-zone";
    }
}

TYPED_TEST(LeaderFollowerTest, DeadZoneIsContinuousAndIntegratorsHoldInside) {
    using T = TypeParam;
    LeaderFollowerParams<T> p = plain<T>();
    p.kd_x = n<T>(0.0);
    p.dead_zone_x = n<T>(0.1);
    LeaderFollowerLaw<T> law;
    // Outside: proportional to the error beyond the zone's edge (e_x = 0.3 -> 0.2 used).
    const LeaderFollowerOutput<T> out = law.step(p, leader<T>(1.3, 0.0));
    const double dt = d(p.dt);
    EXPECT_NEAR(d(out.v_xd), d(p.kp_x) * 0.2 + d(p.ki_x) * 0.2 * dt, tol<T>());
    EXPECT_FALSE(out.limit_flags & mht::kLimitDeadZone);
    const double held = d(law.speed_integral());
    EXPECT_GT(held, 0.0);
    for (int k = 0; k < 50; ++k) law.step(p, leader<T>(1.05, 0.0));
    EXPECT_EQ(d(law.speed_integral()), held);
    // With the integral held, the output inside is exactly that integral.
    EXPECT_EQ(d(law.step(p, leader<T>(1.05, 0.0)).v_xd), held);
}

TYPED_TEST(LeaderFollowerTest, OverrideHoldsTurnRateAtZeroAndFreezesItsIntegral) {
    using T = TypeParam;
    const LeaderFollowerParams<T> p = plain<T>();
    LeaderFollowerLaw<T> law;
    LeaderFollowerLaw<T> twin;  // no override: the speed channel must not notice
    for (int k = 0; k < 20; ++k) law.step(p, leader<T>(1.5, 0.4));
    for (int k = 0; k < 20; ++k) twin.step(p, leader<T>(1.5, 0.4));
    const double frozen = d(law.turn_integral());
    ASSERT_GT(frozen, 0.0);
    for (int k = 0; k < 100; ++k) {
        const LeaderFollowerOutput<T> out = law.step(p, leader<T>(1.5, 0.4 + 0.002 * k, true));
        const LeaderFollowerOutput<T> ref = twin.step(p, leader<T>(1.5, 0.4 + 0.002 * k));
        ASSERT_EQ(d(out.omega_d), 0.0);
        ASSERT_TRUE(out.limit_flags & mht::kLimitTurnOverride);
        ASSERT_FALSE(out.limit_flags & mht::kLimitTurnRate);
        ASSERT_EQ(d(out.v_xd), d(ref.v_xd));
    }
    EXPECT_EQ(d(law.turn_integral()), frozen);
}

// While overridden the derivative keeps tracking e_y, so on release the turn rate is what a
// law without integral that was never overridden gives: no kick, no stale difference.
TYPED_TEST(LeaderFollowerTest, ReleasingTheOverrideDoesNotKick) {
    using T = TypeParam;
    LeaderFollowerParams<T> p = plain<T>();
    p.ki_y = n<T>(0.0);
    p.kd_y = n<T>(0.5);
    LeaderFollowerLaw<T> overridden, free_running;
    for (int k = 0; k < 60; ++k) {
        const double bearing = 0.005 * k;  // leader sliding left
        overridden.step(p, leader<T>(1.2, bearing, true));
        free_running.step(p, leader<T>(1.2, bearing));
    }
    const double omega_released = d(overridden.step(p, leader<T>(1.2, 0.3)).omega_d);
    const double omega_free = d(free_running.step(p, leader<T>(1.2, 0.3)).omega_d);
    EXPECT_EQ(omega_released, omega_free);
    EXPECT_GT(omega_free, 0.0);
}

TYPED_TEST(LeaderFollowerTest, OutputsSaturateAtTheLimitsAndSaySo) {
    using T = TypeParam;
    LeaderFollowerParams<T> p = plain<T>();
    p.max_speed = n<T>(0.44);  // the physical robot's envelope
    p.max_turn_rate = n<T>(0.314);
    LeaderFollowerLaw<T> law;
    const LeaderFollowerOutput<T> out = law.step(p, leader<T>(6.0, 1.2));
    EXPECT_EQ(d(out.v_xd), d(p.max_speed));
    EXPECT_EQ(d(out.omega_d), d(p.max_turn_rate));
    EXPECT_TRUE(out.limit_flags & mht::kLimitSpeed);
    EXPECT_TRUE(out.limit_flags & mht::kLimitTurnRate);
    law.reset();
    const LeaderFollowerOutput<T> back = law.step(p, leader<T>(0.0, -1.2, false, 4.0, 0.0));
    EXPECT_EQ(d(back.v_xd), -d(p.max_speed));
    law.reset();
    const LeaderFollowerOutput<T> calm = law.step(plain<T>(), leader<T>(1.2, 0.1));
    EXPECT_EQ(calm.limit_flags, mht::kLimitNone);
}

// Deadbeat back-calculation: while v_xd is held at the limit the integral keeps only what the
// output can use (limit - P), and the tick the error changes sign the output leaves the
// limit and the integral starts to unwind.
TYPED_TEST(LeaderFollowerTest, AntiWindupReleasesTheTickTheErrorChangesSign) {
    using T = TypeParam;
    LeaderFollowerParams<T> p = plain<T>();
    p.kp_x = n<T>(0.2);
    p.ki_x = n<T>(0.5);
    p.kd_x = n<T>(0.0);
    p.max_speed = n<T>(0.44);
    LeaderFollowerLaw<T> law;
    for (int k = 0; k < 2000; ++k) {  // 20 s against the limit, e_x = +1
        const LeaderFollowerOutput<T> out = law.step(p, leader<T>(2.0, 0.0, true));
        if (k > 300) ASSERT_TRUE(out.limit_flags & mht::kLimitSpeed) << k;
    }
    EXPECT_NEAR(d(law.speed_integral()), 0.44 - 0.2, tol<T>());
    const double before = d(law.speed_integral());
    const LeaderFollowerOutput<T> flipped = law.step(p, leader<T>(0.0, 0.0, true));  // e_x = -1
    EXPECT_LT(d(flipped.v_xd), 0.44 - 0.1);
    EXPECT_FALSE(flipped.limit_flags & mht::kLimitSpeed);
    EXPECT_LT(d(law.speed_integral()), before);
    // A naive integrator would have wound up to K_I * 20 s = 10 m/s and stayed saturated.
}

TYPED_TEST(LeaderFollowerTest, ProportionalOnlyLawNeverAcquiresAnIntegral) {
    using T = TypeParam;
    LeaderFollowerParams<T> p = plain<T>();
    p.ki_x = n<T>(0.0);
    p.ki_y = n<T>(0.0);
    p.max_speed = n<T>(0.2);
    p.max_turn_rate = n<T>(0.2);
    LeaderFollowerLaw<T> law;
    for (int k = 0; k < 100; ++k) law.step(p, leader<T>(3.0, 0.9));  // saturated both ways
    EXPECT_EQ(d(law.speed_integral()), 0.0);
    EXPECT_EQ(d(law.turn_integral()), 0.0);
}

// Eq. 8: the integrand is |e_y|, so the integral grows whichever side the leader is on, and
// the current sign(e_y) points the term.
TYPED_TEST(LeaderFollowerTest, TurnIntegralAccumulatesMagnitudeAndTakesTheCurrentSign) {
    using T = TypeParam;
    LeaderFollowerParams<T> p = plain<T>();
    p.kp_y = n<T>(0.0);
    p.kd_y = n<T>(0.0);
    p.ki_y = n<T>(2.0);
    LeaderFollowerLaw<T> law;
    double expected = 0.0;
    const double dt = d(p.dt);
    for (int k = 0; k < 40; ++k) {
        const double bearing = (k % 2 == 0 ? 1.0 : -1.0) * 0.25;  // leader swaps sides
        const LeaderFollowerOutput<T> out = law.step(p, leader<T>(1.0, bearing));
        expected += 2.0 * std::sin(0.25) * dt;
        ASSERT_NEAR(d(law.turn_integral()), expected, tol<T>()) << k;
        ASSERT_NEAR(d(out.omega_d), (bearing > 0 ? 1.0 : -1.0) * expected, tol<T>()) << k;
    }
}

TYPED_TEST(LeaderFollowerTest, NoDerivativeKickOnTheFirstTickOrAfterReset) {
    using T = TypeParam;
    LeaderFollowerParams<T> p = plain<T>();
    p.kd_x = n<T>(2.0);
    p.kd_y = n<T>(2.0);
    p.derivative_tau = n<T>(0.0);  // unfiltered: any difference would show in full
    LeaderFollowerParams<T> no_d = p;
    no_d.kd_x = n<T>(0.0);
    no_d.kd_y = n<T>(0.0);
    LeaderFollowerLaw<T> law, reference;
    const LeaderFollowerOutput<T> first = law.step(p, leader<T>(2.5, 0.5));
    const LeaderFollowerOutput<T> first_ref = reference.step(no_d, leader<T>(2.5, 0.5));
    EXPECT_EQ(d(first.v_xd), d(first_ref.v_xd));
    EXPECT_EQ(d(first.omega_d), d(first_ref.omega_d));
    for (int k = 0; k < 30; ++k) law.step(p, leader<T>(2.5 - 0.01 * k, 0.5));
    law.reset();
    reference.reset();
    const LeaderFollowerOutput<T> after = law.step(p, leader<T>(1.2, -0.4));
    const LeaderFollowerOutput<T> after_ref = reference.step(no_d, leader<T>(1.2, -0.4));
    EXPECT_EQ(d(after.v_xd), d(after_ref.v_xd));
    EXPECT_EQ(d(after.omega_d), d(after_ref.omega_d));
}

TYPED_TEST(LeaderFollowerTest, SetpointStepDoesNotKickButLeaderMotionIsDifferentiated) {
    using T = TypeParam;
    LeaderFollowerParams<T> p = plain<T>();
    p.ki_x = n<T>(0.0);
    p.kd_x = n<T>(1.0);
    p.derivative_tau = n<T>(0.0);
    LeaderFollowerLaw<T> law;
    for (int k = 0; k < 10; ++k) law.step(p, leader<T>(2.0, 0.0));  // leader still
    // The operator moves the setpoint from 1 m to 1.5 m: e_x drops by 0.5 in one tick.
    const LeaderFollowerOutput<T> step = law.step(p, leader<T>(2.0, 0.0, false, 1.5));
    EXPECT_NEAR(d(step.v_xd), d(p.kp_x) * 0.5, tol<T>());
    // The leader moves 1 cm in one tick: 1 m/s of de_x/dt.
    const LeaderFollowerOutput<T> moved = law.step(p, leader<T>(2.01, 0.0, false, 1.5));
    EXPECT_NEAR(d(moved.v_xd), d(p.kp_x) * 0.51 + 0.01 / d(p.dt), 20 * tol<T>());
}

// The derivative low-pass: a leader receding at a constant 0.5 m/s gives
// de_x/dt = 0.5 (1 - (1 - alpha)^k) after k differences, alpha = dt / (tau + dt).
TYPED_TEST(LeaderFollowerTest, DerivativeIsFirstOrderLowPassOfTheErrorRate) {
    using T = TypeParam;
    LeaderFollowerParams<T> p = plain<T>();
    p.kp_x = n<T>(0.0);
    p.ki_x = n<T>(0.0);
    p.kd_x = n<T>(1.0);
    p.derivative_tau = n<T>(0.05);
    const double dt = d(p.dt), alpha = dt / (d(p.derivative_tau) + dt);
    LeaderFollowerLaw<T> law;
    const double r0 = 1.5;
    law.step(p, leader<T>(r0, 0.0));
    for (int k = 1; k <= 60; ++k) {
        // Exact range steps in Q16 too: 0.005 m per tick = 0.5 m/s at the Q16 dt.
        const double range = r0 + 0.5 * dt * k;
        const LeaderFollowerOutput<T> out = law.step(p, leader<T>(range, 0.0));
        const double expected = 0.5 * (1.0 - std::pow(1.0 - alpha, k));
        const double tolerance = std::is_same<T, Q16>::value ? 5e-3 : 1e-5;
        ASSERT_NEAR(d(out.v_xd), expected, tolerance) << k;
    }
}

// Extreme inputs: ranges beyond the clamp, huge gains. Q16 must give what double gives (the
// documented clamps act the same in both), never a wrapped or rail-saturated sum.
TEST(LeaderFollowerRange, Q16ExtremesMatchDouble) {
    const double gains[] = {0.0, 1.0, 100.0, 3000.0};
    const double ranges[] = {0.0, 0.5, 999.0, 5000.0, 30000.0};
    const double bearings[] = {-3.0, -0.5, 0.0, 1.0, 3.1};
    int cases = 0;
    for (double g : gains) {
        for (double r : ranges) {
            for (double b : bearings) {
                LeaderFollowerParams<Q16> pq;
                LeaderFollowerParams<double> pd;
                pq.kp_x = pq.kp_y = pq.ki_x = pq.ki_y = pq.kd_x = pq.kd_y = Q16::from_double(g);
                pd.kp_x = pd.kp_y = pd.ki_x = pd.ki_y = pd.kd_x = pd.kd_y = g;
                pq.max_speed = pq.max_turn_rate = Q16::from_double(500.0);
                pd.max_speed = pd.max_turn_rate = 500.0;
                pq.derivative_tau = Q16::zero();
                pd.derivative_tau = 0.0;
                pd.dt = pq.dt.to_double();
                pd.dead_zone_x = pq.dead_zone_x.to_double();
                pd.dead_zone_y = pq.dead_zone_y.to_double();
                LeaderFollowerLaw<Q16> lq;
                LeaderFollowerLaw<double> ld;
                for (int k = 0; k < 5; ++k) {
                    const double range = k % 2 == 0 ? r : 1.0;  // jump back and forth
                    const auto oq = lq.step(pq, leader<Q16>(range, b, false, 2.0, 0.3));
                    const auto od = ld.step(pd, LeaderFollowerInput<double>{
                                                    Q16::from_double(range).to_double(),
                                                    Q16::from_double(b).to_double(),
                                                    2.0, Q16::from_double(0.3).to_double()});
                    const double tv = 1e-3 * std::abs(od.v_xd) + 0.05;
                    const double tw = 1e-3 * std::abs(od.omega_d) + 0.05;
                    ASSERT_NEAR(oq.v_xd.to_double(), od.v_xd, tv) << g << " " << r << " " << b;
                    ASSERT_NEAR(oq.omega_d.to_double(), od.omega_d, tw) << g << " " << r << " " << b;
                    ASSERT_LE(std::abs(oq.v_xd.to_double()), 500.0);
                    ++cases;
                }
            }
        }
    }
    EXPECT_EQ(cases, 4 * 5 * 5 * 5);
}

}  // namespace
