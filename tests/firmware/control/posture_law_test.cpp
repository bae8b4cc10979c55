// The posture law's behaviour: which way each posture error moves each wheel, the joint-rate
// limit's common scaling, the joint-range limit, and zero error -> zero motion.
#include "firmware/control/posture_law.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using mht::Q16;
constexpr double kDt = 0.01;

template <class T>
struct LegsIn {
    mht::ChassisGeometry<T> g;
    mht::PostureLawParams<T> p;
    mht::LegState<T> legs[4];
    mht::PostureEstimate<T> est;

    // The legs in a posture (height, separation), the chassis level.
    LegsIn(double height, double separation) {
        const mht::LegGeometry<double> gd;
        for (int i = 0; i < 4; ++i) {
            const bool front = mht::is_front(static_cast<mht::Leg>(i));
            const double x = (front ? 0.5 : -0.5) * separation - (front ? 0.30 : -0.30);
            const auto ik = mht::leg_inverse(gd, mht::LegPoint<double>{x, -(height - 0.10)});
            set_leg(i, ik.q.hip, ik.q.knee);
        }
    }
    void set_leg(int i, double hip, double knee) {
        legs[i] = mht::leg_state(g.leg, mht::LegAngles<T>{mht::num<T>(hip), mht::num<T>(knee)});
        est = mht::estimate_posture(g, mht::zero<T>(), mht::zero<T>(), legs);
    }
    mht::PostureCommand<T> run(double pitch_d, double roll_d, double height_d, double separation_d) {
        const mht::PostureSetpoint<T> s{mht::num<T>(pitch_d), mht::num<T>(roll_d),
                                        mht::num<T>(height_d), mht::num<T>(separation_d)};
        return mht::posture_law(g, p, s, est, legs, mht::num<T>(kDt));
    }
    // The wheel-centre velocity relative to the hip that leg i's rates produce.
    double vz(const mht::PostureCommand<T>& c, int i) const {
        const auto& j = legs[i].jacobian;
        return mht::NumTraits<T>::to_double(j.dz_dhip * c.rates[i].hip + j.dz_dknee * c.rates[i].knee);
    }
    double vx(const mht::PostureCommand<T>& c, int i) const {
        return mht::NumTraits<T>::to_double(c.wheel_xdot[i]);
    }
};

TEST(PostureLaw, NoErrorNoMotion) {
    LegsIn<Q16> s(0.409, 0.450);
    const auto c = s.run(0, 0, mht::NumTraits<Q16>::to_double(s.est.height), 0.450);
    for (int i = 0; i < 4; ++i) {
        EXPECT_LE(std::abs(c.rates[i].hip.to_double()), 3e-4) << i;  // a few LSB of the estimate
        EXPECT_LE(std::abs(c.rates[i].knee.to_double()), 3e-4) << i;
    }
    EXPECT_EQ(c.limit_flags, 0u);
}

TEST(PostureLaw, TooLowExtendsEveryLegStraightDown) {
    LegsIn<double> s(0.38, 0.60);
    const auto c = s.run(0, 0, 0.40, 0.60);
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(s.vz(c, i), -s.p.k_height * 0.02, 1e-9) << i;  // k_h e_h, wheel moves down
        EXPECT_NEAR(s.vx(c, i), 0.0, 1e-9) << i;
    }
}

TEST(PostureLaw, NoseUpLowersTheFrontAndRaisesTheRear) {
    LegsIn<double> s(0.409, 0.450);
    s.est.pitch = -0.05;  // nose up (pitch positive = nose down)
    const auto c = s.run(0, 0, s.est.height, 0.450);
    for (int i = 0; i < 4; ++i) {
        const bool front = mht::is_front(static_cast<mht::Leg>(i));
        // Front wheels come up towards their hips (front of the chassis goes down).
        EXPECT_NEAR(s.vz(c, i), (front ? 1 : -1) * s.p.k_pitch * 0.05 * 0.30, 1e-9) << i;
    }
}

TEST(PostureLaw, LeftSideLowRaisesTheLeftSide) {
    LegsIn<double> s(0.409, 0.450);
    s.est.roll = -0.04;  // left side down
    const auto c = s.run(0, 0, s.est.height, 0.450);
    for (int i = 0; i < 4; ++i) {
        const bool left = mht::is_left(static_cast<mht::Leg>(i));
        EXPECT_NEAR(s.vz(c, i), (left ? -1 : 1) * s.p.k_roll * 0.04 * 0.28, 1e-9) << i;  // left extend
    }
}

TEST(PostureLaw, WheelsMoveTowardsTheirSeparation) {
    LegsIn<double> s(0.409, 0.450);
    const auto c = s.run(0, 0, s.est.height, 0.550);
    for (int i = 0; i < 4; ++i) {
        const bool front = mht::is_front(static_cast<mht::Leg>(i));
        EXPECT_NEAR(s.vx(c, i), (front ? 1 : -1) * s.p.k_wheel_x * 0.05, 1e-9) << i;
        EXPECT_NEAR(s.vz(c, i), 0.0, 1e-9) << i;
    }
}

TEST(PostureLaw, RateLimitScalesAllJointsByOneFactor) {
    LegsIn<double> loose(0.38, 0.60), tight(0.38, 0.60);
    loose.p.hip_rate_max = loose.p.knee_rate_max = 100.0;
    const auto free_run = loose.run(0.05, -0.03, 0.45, 0.93);
    const auto limited = tight.run(0.05, -0.03, 0.45, 0.93);
    EXPECT_EQ(free_run.limit_flags & mht::kLimitJointRate, 0u);
    EXPECT_NE(limited.limit_flags & mht::kLimitJointRate, 0u);
    double worst = 0, ratio = 0;
    for (int i = 0; i < 4; ++i) {
        worst = std::max({worst, std::abs(limited.rates[i].hip), std::abs(limited.rates[i].knee)});
        if (std::abs(free_run.rates[i].hip) > 1e-6) ratio = limited.rates[i].hip / free_run.rates[i].hip;
    }
    EXPECT_NEAR(worst, 0.6, 1e-12);  // the worst joint exactly at its limit
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(limited.rates[i].hip, ratio * free_run.rates[i].hip, 1e-12) << i;
        EXPECT_NEAR(limited.rates[i].knee, ratio * free_run.rates[i].knee, 1e-12) << i;
    }
    EXPECT_GT(ratio, 0.0);
    EXPECT_LT(ratio, 1.0);
}

TEST(PostureLaw, RangeLimitStopsAtTheLimitAndLetsAJointBackIn) {
    // Leg 0's hip near its +100 deg limit. Find a setpoint that drives it forward and one that
    // drives it back, from a run with the limit out of the way.
    auto with_hip = [](double hip, bool widen, double height_d, double separation_d) {
        LegsIn<double> s(0.409, 0.450);
        if (widen) s.p.limits.hip_max = 3.0;
        s.set_leg(0, hip, -1.0);
        return s.run(0, 0, height_d, separation_d);
    };
    const double hip_max = mht::PostureLawParams<double>{}.limits.hip_max;
    double fwd_h = 0, fwd_s = 0, back_h = 0, back_s = 0;
    bool have_fwd = false, have_back = false;
    for (double h : {0.25, 0.409, 0.55}) {
        for (double sep : {0.0, 0.45, 1.1}) {
            const double free_rate = with_hip(hip_max - 1e-3, true, h, sep).rates[0].hip;
            if (free_rate > 0.15 && !have_fwd) { fwd_h = h; fwd_s = sep; have_fwd = true; }
            if (free_rate < -0.15 && !have_back) { back_h = h; back_s = sep; have_back = true; }
        }
    }
    ASSERT_TRUE(have_fwd && have_back);
    // 1 mrad inside the limit, pushed forward: it may take exactly that 1 mrad this period.
    auto c = with_hip(hip_max - 1e-3, false, fwd_h, fwd_s);
    EXPECT_NEAR(c.rates[0].hip, 1e-3 / kDt, 1e-9);
    EXPECT_NE(c.limit_flags & mht::kLimitJointRange, 0u);
    // The compensation input uses the final (limited) rates.
    LegsIn<double> s(0.409, 0.450);
    s.set_leg(0, hip_max - 1e-3, -1.0);
    const auto& j = s.legs[0].jacobian;
    EXPECT_NEAR(c.wheel_xdot[0], j.dx_dhip * c.rates[0].hip + j.dx_dknee * c.rates[0].knee, 1e-12);
    // Already past the limit: not further, but back in as freely as without the limit.
    EXPECT_EQ(with_hip(hip_max + 0.01, false, fwd_h, fwd_s).rates[0].hip, 0.0);
    EXPECT_NEAR(with_hip(hip_max + 0.01, false, back_h, back_s).rates[0].hip,
                with_hip(hip_max + 0.01, true, back_h, back_s).rates[0].hip, 1e-12);
}

}  // namespace
