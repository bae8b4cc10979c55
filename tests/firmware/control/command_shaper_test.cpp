// CommandShaper: acceleration, braking and jerk limits, the value limit, no overshoot, and an
// exact landing on zero (Q16 included).
#include "firmware/control/command_shaper.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using mht::CommandShaper;
using mht::num;
using mht::Q16;
using mht::ShaperLimits;

template <class T>
double d(T v) {
    return mht::NumTraits<T>::to_double(v);
}

template <class T>
ShaperLimits<T> limits() {
    return ShaperLimits<T>{num<T>(0.44), num<T>(1.0), num<T>(2.5), num<T>(20.0), num<T>(15.0)};
}

struct Trace {
    double max_accel = 0, max_decel = 0, max_jerk = 0, max_value = -1e9, min_value = 1e9;
    double final_value = 0;
    int ticks_to_arrive = -1;
};

// Runs the shaper to `target` from where it is for `seconds`; the jerk is measured on every
// tick but the landing tick (where the shaper zeroes the acceleration by design).
template <class T>
Trace run(CommandShaper<T>& s, double target, double seconds, double start_value = 0.0) {
    const double dt = 0.01;
    Trace tr;
    double prev_v = start_value, prev_a = d(s.accel());
    for (int k = 0; k < static_cast<int>(seconds / dt); ++k) {
        s.step(limits<T>(), num<T>(target), num<T>(dt));
        const double v = d(s.value());
        const double a = (v - prev_v) / dt;
        const bool arrived = std::abs(v - target) < 1e-12 || (tr.ticks_to_arrive >= 0);
        // The tick that crosses zero is neither (part braking, part accelerating).
        const bool crossing = (v > 0 && prev_v < 0) || (v < 0 && prev_v > 0);
        const bool braking = std::abs(v) < std::abs(prev_v);
        if (crossing) {
        } else if (braking) {
            tr.max_decel = std::max(tr.max_decel, std::abs(a));
        } else {
            tr.max_accel = std::max(tr.max_accel, std::abs(a));
        }
        if (!arrived) tr.max_jerk = std::max(tr.max_jerk, std::abs(d(s.accel()) - prev_a) / dt);
        if (tr.ticks_to_arrive < 0 && std::abs(v - target) < 1e-4) tr.ticks_to_arrive = k + 1;
        tr.max_value = std::max(tr.max_value, v);
        tr.min_value = std::min(tr.min_value, v);
        prev_v = v;
        prev_a = d(s.accel());
    }
    tr.final_value = prev_v;
    return tr;
}

template <class T>
class CommandShaperTyped : public ::testing::Test {};
using NumberTypes = ::testing::Types<Q16, float, double>;
TYPED_TEST_SUITE(CommandShaperTyped, NumberTypes);

TYPED_TEST(CommandShaperTyped, AcceleratesWithinTheLimitsAndDoesNotOvershoot) {
    CommandShaper<TypeParam> s;
    const Trace tr = run(s, 0.4, 2.0);
    const double lsb = 1e-3;  // Q16 rounding of a 10 ms step, in m/s^2 and m/s^3 terms
    EXPECT_LE(tr.max_accel, 1.0 + lsb);
    EXPECT_GT(tr.max_accel, 0.9);  // the limit is used, not just respected
    EXPECT_LE(tr.max_jerk, 20.0 + 0.1);
    EXPECT_LE(tr.max_value, 0.4 + 1e-6);
    EXPECT_NEAR(tr.final_value, 0.4, 1e-4);
    // 0.4 m/s at 1 m/s^2 with the jerk ramps and the exponential tail: 0.45-0.8 s.
    EXPECT_GT(tr.ticks_to_arrive, 45);
    EXPECT_LT(tr.ticks_to_arrive, 80);
}

TYPED_TEST(CommandShaperTyped, BrakesHarderThanItAccelerates) {
    CommandShaper<TypeParam> s;
    run(s, 0.44, 2.0);
    const Trace tr = run(s, 0.0, 2.0, 0.44);
    EXPECT_GT(tr.max_decel, 1.5);  // above the 1.0 acceleration limit
    EXPECT_LE(tr.max_decel, 2.5 + 1e-3);
    EXPECT_GE(tr.min_value, 0.0);  // no reversal
    EXPECT_EQ(tr.final_value, 0.0);  // exactly
    EXPECT_EQ(s.value(), mht::zero<TypeParam>());
}

TYPED_TEST(CommandShaperTyped, ClampsTheValueAndTheReverseDirection) {
    CommandShaper<TypeParam> s;
    Trace tr = run(s, 5.0, 3.0);
    EXPECT_NEAR(tr.max_value, 0.44, 1e-4);
    tr = run(s, -5.0, 4.0, tr.final_value);
    EXPECT_NEAR(tr.min_value, -0.44, 1e-4);
    EXPECT_LE(tr.max_decel, 2.5 + 1e-3);  // through zero: braking, then accelerating
    EXPECT_LE(tr.max_accel, 1.0 + 1e-3);
}

TYPED_TEST(CommandShaperTyped, ReportsWhenALimitActs) {
    CommandShaper<TypeParam> s;
    EXPECT_TRUE(s.step(limits<TypeParam>(), num<TypeParam>(0.4), num<TypeParam>(0.01)));
    CommandShaper<TypeParam> idle;
    EXPECT_FALSE(idle.step(limits<TypeParam>(), num<TypeParam>(0.0), num<TypeParam>(0.01)));
}

}  // namespace
