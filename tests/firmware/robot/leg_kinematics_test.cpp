// Leg kinematics: FK against the independent rigid-body reference, the Jacobian against its
// finite differences, the IK round trip over the whole workspace, the knee branch, limits.
#include "firmware/robot/leg_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/firmware/reference/leg_reference.hpp"

namespace {

using mht::LegAngles;
using mht::LegGeometry;
using mht::LegPoint;
using mht::Q16;

constexpr double kDeg = M_PI / 180.0;
const mht::ref::Geometry kRef{};

template <class T>
LegAngles<T> angles(double hip, double knee) {
    return LegAngles<T>{mht::num<T>(hip), mht::num<T>(knee)};
}

double d(Q16 v) { return v.to_double(); }
double d(double v) { return v; }
double d(float v) { return v; }

template <class T>
class LegKinematicsTyped : public ::testing::Test {};
using NumberTypes = ::testing::Types<Q16, float, double>;
TYPED_TEST_SUITE(LegKinematicsTyped, NumberTypes);

// Joint angles over the limits, on a grid that includes the corners and the stretched leg.
template <class F>
void for_each_workspace_angle(F f) {
    const mht::LegJointLimits<double> lim;
    const int n_hip = 81;
    const int n_knee = 69;
    for (int i = 0; i < n_hip; ++i) {
        for (int k = 0; k < n_knee; ++k) {
            const double hip = lim.hip_min + (lim.hip_max - lim.hip_min) * i / (n_hip - 1);
            const double knee = lim.knee_min + (lim.knee_max - lim.knee_min) * k / (n_knee - 1);
            f(hip, knee);
        }
    }
}

TYPED_TEST(LegKinematicsTyped, ForwardMatchesRigidBodyReference) {
    using T = TypeParam;
    const LegGeometry<T> g;
    double worst = 0;
    for_each_workspace_angle([&](double hip, double knee) {
        const LegPoint<T> p = mht::leg_forward(g, angles<T>(hip, knee));
        const Eigen::Vector2d r = mht::ref::wheel_xz(kRef, hip, knee);
        worst = std::max({worst, std::abs(d(p.x) - r.x()), std::abs(d(p.z) - r.y())});
    });
    std::printf("FK max |error| vs reference: %.3g m\n", worst);
    EXPECT_LT(worst, 1e-4);
}

TYPED_TEST(LegKinematicsTyped, JacobianMatchesReferenceFiniteDifferences) {
    using T = TypeParam;
    const LegGeometry<T> g;
    double worst = 0;
    double worst_det = 0;
    for_each_workspace_angle([&](double hip, double knee) {
        const mht::LegTrig<T> t = mht::leg_trig(angles<T>(hip, knee));
        const mht::LegJacobian<T> j = mht::leg_jacobian(g, t);
        const Eigen::Matrix2d r = mht::ref::jacobian_fd(kRef, hip, knee);
        worst = std::max({worst, std::abs(d(j.dx_dhip) - r(0, 0)), std::abs(d(j.dx_dknee) - r(0, 1)),
                          std::abs(d(j.dz_dhip) - r(1, 0)), std::abs(d(j.dz_dknee) - r(1, 1))});
        worst_det = std::max(worst_det,
                             std::abs(d(mht::leg_jacobian_determinant(g, t)) - r.determinant()));
    });
    std::printf("Jacobian max |error| vs reference finite differences: %.3g m/rad, det %.3g\n",
                worst, worst_det);
    EXPECT_LT(worst, 1e-4);
    EXPECT_LT(worst_det, 1e-4);
}

TYPED_TEST(LegKinematicsTyped, InverseRoundTripOverWorkspace) {
    using T = TypeParam;
    const LegGeometry<T> g;
    const mht::LegJointLimits<T> lim;
    double worst = 0;
    int count = 0;
    for_each_workspace_angle([&](double hip, double knee) {
        const Eigen::Vector2d target = mht::ref::wheel_xz(kRef, hip, knee);
        const LegPoint<T> p{mht::num<T>(target.x()), mht::num<T>(target.y())};
        const mht::LegIkResult<T> ik = mht::leg_inverse(g, p);
        EXPECT_LE(d(ik.q.knee), 0.0) << "knee-forward branch";
        // The knee-forward solution of a point reached within the limits is within them too
        // (up to rounding at the knee = 0 edge).
        EXPECT_GE(d(ik.q.knee), d(lim.knee_min) - 1e-3);
        const Eigen::Vector2d back = mht::ref::wheel_xz(kRef, d(ik.q.hip), d(ik.q.knee));
        const double err = (back - target).norm();
        worst = std::max(worst, err);
        ++count;
    });
    std::printf("IK->FK round trip over %d workspace points: max %.3g m\n", count, worst);
    EXPECT_LE(worst, 1e-3);
}

TYPED_TEST(LegKinematicsTyped, InverseRecoversTheKneeForwardAngles) {
    using T = TypeParam;
    const LegGeometry<T> g;
    // Away from the stretched leg the solution is unique on the branch: angles come back.
    for (double hip : {-80.0, -30.0, 0.0, 25.0, 90.0}) {
        for (double knee : {-160.0, -120.0, -60.0, -20.0}) {
            const Eigen::Vector2d p = mht::ref::wheel_xz(kRef, hip * kDeg, knee * kDeg);
            const mht::LegIkResult<T> ik =
                mht::leg_inverse(g, LegPoint<T>{mht::num<T>(p.x()), mht::num<T>(p.y())});
            EXPECT_TRUE(ik.reachable);
            EXPECT_NEAR(d(ik.q.hip), hip * kDeg, 2e-3) << hip << " " << knee;
            EXPECT_NEAR(d(ik.q.knee), knee * kDeg, 2e-3) << hip << " " << knee;
        }
    }
}

TYPED_TEST(LegKinematicsTyped, UnreachablePointsGiveTheNearestPointOnTheRay) {
    using T = TypeParam;
    const LegGeometry<T> g;
    // 0.70 m ahead-down: beyond L1 + L2 = 0.56 m. The leg stretches along the ray.
    const mht::LegIkResult<T> far = mht::leg_inverse(g, LegPoint<T>{mht::num<T>(0.4), mht::num<T>(-0.566)});
    EXPECT_FALSE(far.reachable);
    EXPECT_NEAR(d(far.q.knee), 0.0, 2e-2);
    EXPECT_NEAR(d(far.q.hip), std::atan2(0.4, 0.566), 1e-2);
    const mht::LegIkResult<T> near_hip = mht::leg_inverse(g, LegPoint<T>{mht::num<T>(0.0), mht::num<T>(0.0)});
    EXPECT_TRUE(near_hip.reachable);  // |L1 - L2| = 0: the hip itself is (just) reachable
}

TEST(LegKinematics, StraightDownAndKneeBendSigns) {
    const LegGeometry<double> g;
    const LegPoint<double> down = mht::leg_forward(g, LegAngles<double>{0.0, 0.0});
    EXPECT_NEAR(down.x, 0.0, 1e-12);
    EXPECT_NEAR(down.z, -0.56, 1e-12);
    // Positive hip swings the wheel forward; with the knee-forward bend (q_k < 0) the wheel
    // comes back under the knee.
    EXPECT_GT(mht::leg_forward(g, LegAngles<double>{0.3, 0.0}).x, 0.0);
    const LegPoint<double> bent = mht::leg_forward(g, LegAngles<double>{0.6, -1.2});
    EXPECT_NEAR(bent.x, 0.0, 1e-12);  // symmetric bend: wheel right under the hip
    EXPECT_LT(mht::leg_jacobian_determinant(g, mht::leg_trig(LegAngles<double>{0.6, -1.2})), 0.0);
}

TEST(LegKinematics, JointLimitsDefaultsAndCheck) {
    const mht::LegJointLimits<double> lim;
    EXPECT_NEAR(lim.hip_min, -100 * kDeg, 1e-12);
    EXPECT_NEAR(lim.hip_max, 100 * kDeg, 1e-12);
    EXPECT_NEAR(lim.knee_min, -170 * kDeg, 1e-12);
    EXPECT_EQ(lim.knee_max, 0.0);
    EXPECT_TRUE(mht::within_limits(lim, LegAngles<double>{0.5, -1.0}));
    EXPECT_FALSE(mht::within_limits(lim, LegAngles<double>{1.8, -1.0}));
    EXPECT_FALSE(mht::within_limits(lim, LegAngles<double>{0.5, 0.01}));
    EXPECT_FALSE(mht::within_limits(lim, LegAngles<double>{0.5, -3.0}));
}

}  // namespace
