// Attitude complementary filter and posture estimate: sign conventions (pitch positive nose
// down, roll positive left up), convergence to the accelerometer's tilt, gyro tracking, the
// accelerometer gate, and the height / wheel positions of known postures.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/estimation/attitude_filter.hpp"
#include "firmware/estimation/posture_estimate.hpp"
#include "tests/firmware/reference/leg_reference.hpp"

namespace {

using mht::Q16;
constexpr double kG = 9.80665;
constexpr double kDt = 0.01;

double d(Q16 v) { return v.to_double(); }
double d(float v) { return v; }
double d(double v) { return v; }

// Specific force at rest for an attitude, from the reference rotation: R^T (0, 0, g).
template <class T>
mht::ImuSample<T> at_rest(double pitch, double roll) {
    const Eigen::Vector3d f = mht::ref::attitude(pitch, roll).transpose() * Eigen::Vector3d(0, 0, kG);
    mht::ImuSample<T> s;
    for (int i = 0; i < 3; ++i) s.accel[i] = mht::num<T>(f[i]);
    return s;
}

template <class T>
class EstimateTyped : public ::testing::Test {};
using NumberTypes = ::testing::Types<Q16, float, double>;
TYPED_TEST_SUITE(EstimateTyped, NumberTypes);

TYPED_TEST(EstimateTyped, FirstSampleSetsTheAccelerometerTilt) {
    using T = TypeParam;
    const mht::AttitudeFilterParams<T> p;
    for (double pitch : {-0.3, 0.0, 0.2}) {
        for (double roll : {-0.25, 0.1}) {
            mht::AttitudeFilter<T> f;
            EXPECT_FALSE(f.initialized());
            f.update(at_rest<T>(pitch, roll), p, mht::num<T>(kDt));
            EXPECT_TRUE(f.initialized());
            EXPECT_NEAR(d(f.pitch()), pitch, 2e-4);
            EXPECT_NEAR(d(f.roll()), roll, 2e-4);
        }
    }
}

TYPED_TEST(EstimateTyped, NoseDownIsPositivePitchLeftUpIsPositiveRoll) {
    using T = TypeParam;
    // Nose down: the specific force (pointing up in the world) leans towards chassis -x.
    mht::ImuSample<T> s;
    s.accel[0] = mht::num<T>(-kG * std::sin(0.1));
    s.accel[2] = mht::num<T>(kG * std::cos(0.1));
    mht::AttitudeFilter<T> f;
    f.update(s, mht::AttitudeFilterParams<T>{}, mht::num<T>(kDt));
    EXPECT_GT(d(f.pitch()), 0.09);
    // Left side up: world up leans towards chassis +y.
    mht::ImuSample<T> r;
    r.accel[1] = mht::num<T>(kG * std::sin(0.1));
    r.accel[2] = mht::num<T>(kG * std::cos(0.1));
    mht::AttitudeFilter<T> g;
    g.update(r, mht::AttitudeFilterParams<T>{}, mht::num<T>(kDt));
    EXPECT_GT(d(g.roll()), 0.09);
}

TYPED_TEST(EstimateTyped, GyroTracksARotationTheAccelerometerLagsBehind) {
    using T = TypeParam;
    const mht::AttitudeFilterParams<T> p;
    mht::AttitudeFilter<T> f;
    f.update(at_rest<T>(0, 0), p, mht::num<T>(kDt));
    // Pitch at 0.2 rad/s for 1 s; the accelerometer keeps saying "level" (e.g. it is being
    // accelerated so that it cannot see the tilt): the filter follows the gyro, decaying
    // towards the accelerometer with tau = 1 s.
    mht::ImuSample<T> s = at_rest<T>(0, 0);
    s.gyro[1] = mht::num<T>(0.2);
    for (int i = 0; i < 100; ++i) f.update(s, p, mht::num<T>(kDt));
    // Exact first-order answer: theta' = 0.2 - theta / tau -> 0.2 tau (1 - e^-1) = 0.1264.
    EXPECT_NEAR(d(f.pitch()), 0.2 * (1 - std::exp(-1.0)), 3e-3);
    // Consistent accelerometer: tracks the true angle closely.
    mht::AttitudeFilter<T> g;
    g.update(at_rest<T>(0, 0), p, mht::num<T>(kDt));
    double truth = 0;
    for (int i = 0; i < 100; ++i) {
        truth += 0.2 * kDt;
        mht::ImuSample<T> m = at_rest<T>(truth, 0.0);
        m.gyro[1] = mht::num<T>(0.2);
        g.update(m, p, mht::num<T>(kDt));
    }
    EXPECT_NEAR(d(g.pitch()), truth, 3e-3);
}

TYPED_TEST(EstimateTyped, ConvergesFromAWrongStartToTheTrueTilt) {
    using T = TypeParam;
    const mht::AttitudeFilterParams<T> p;
    mht::AttitudeFilter<T> f;
    f.update(at_rest<T>(0.2, -0.1), p, mht::num<T>(kDt));
    for (int i = 0; i < 800; ++i) f.update(at_rest<T>(-0.05, 0.08), p, mht::num<T>(kDt));
    // 8 time constants: e^-8 of a 0.25 rad step is 8e-5 rad. (A Q16 filter that rounds its
    // blended correction each tick stalls at ~7.6e-4 rad instead.)
    EXPECT_NEAR(d(f.pitch()), -0.05, 1.5e-4);
    EXPECT_NEAR(d(f.roll()), 0.08, 1.5e-4);
}

TYPED_TEST(EstimateTyped, AccelerometerOutsideTheGateIsIgnored) {
    using T = TypeParam;
    const mht::AttitudeFilterParams<T> p;
    mht::AttitudeFilter<T> f;
    mht::ImuSample<T> hard_braking = at_rest<T>(0, 0);
    hard_braking.accel[0] = mht::num<T>(6.0);  // |f| = 11.5 m/s^2: 17% off g
    hard_braking.accel[2] = mht::num<T>(kG * 1.2);
    f.update(hard_braking, p, mht::num<T>(kDt));
    EXPECT_FALSE(f.initialized());  // never initialised from a sample that is not gravity
    f.update(at_rest<T>(0, 0), p, mht::num<T>(kDt));
    ASSERT_TRUE(f.initialized());
    for (int i = 0; i < 50; ++i) f.update(hard_braking, p, mht::num<T>(kDt));
    EXPECT_FALSE(f.accel_usable());
    EXPECT_NEAR(d(f.pitch()), 0.0, 1e-4);  // would be atan(6/11.8) = 0.47 rad if trusted
}

TYPED_TEST(EstimateTyped, HeightAndWheelPositionsOfThePaperPostures) {
    using T = TypeParam;
    const mht::ChassisGeometry<T> g;
    const mht::LegGeometry<double> gd;
    for (const mht::PostureSpec& spec : {mht::kNeutralPosture, mht::kSteeringPosture, mht::kRampPosture}) {
        mht::LegState<T> legs[4];
        for (int i = 0; i < 4; ++i) {
            const bool front = mht::is_front(static_cast<mht::Leg>(i));
            const double x = (front ? 0.5 : -0.5) * spec.wheel_separation_m - (front ? 0.30 : -0.30);
            const auto ik = mht::leg_inverse(gd, mht::LegPoint<double>{x, -(spec.height_m - 0.10)});
            legs[i] = mht::leg_state(g.leg, mht::LegAngles<T>{mht::num<T>(ik.q.hip), mht::num<T>(ik.q.knee)});
        }
        const mht::PostureEstimate<T> e = mht::estimate_posture(g, mht::zero<T>(), mht::zero<T>(), legs);
        EXPECT_NEAR(d(e.height), spec.height_m, 1e-4);
        EXPECT_NEAR(d(e.wheel_x[0]), spec.wheel_separation_m / 2, 1e-4);
        EXPECT_NEAR(d(e.wheel_x[3]), -spec.wheel_separation_m / 2, 1e-4);
        // Nose down with the same legs: the hips' plane stays where the legs put it on average,
        // the height changes only by the lever of the wheels' mean x (0 here) -> cos factor.
        const mht::PostureEstimate<T> tilted =
            mht::estimate_posture(g, mht::num<T>(0.1), mht::zero<T>(), legs);
        EXPECT_NEAR(d(tilted.height), 0.10 + (spec.height_m - 0.10) * std::cos(0.1), 2e-4);
    }
}

}  // namespace
