// MujocoPlant::ground_truth() (host_sim/plant/ground_truth.hpp): the chassis height along the
// terrain normal, every wheel's contact from MuJoCo's contact list and its slip velocity from
// the bodies' velocities, on flat ground, on a slope, driving, with one wheel braked and turning.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/host_sim/mujoco/mujoco_test_support.hpp"

namespace {

using namespace mht;
using namespace mht::sim;
using namespace mht::mujoco;
using namespace mht::mujoco::testing;

constexpr double kDeg = M_PI / 180.0;

MujocoPlant make(const TerrainProfile& terrain, const PostureSpec& posture) {
    return MujocoPlant(mujoco_calibration(physical_calibration()), kDefaultGeometry, terrain, posture);
}

TEST(MujocoGroundTruth, SettledOnFlatGround) {
    MujocoPlant plant = make(TerrainProfile::flat(), kSteeringPosture);
    const GroundTruth t = plant.ground_truth();
    // The tyres sink into the soft contact by a fraction of a millimetre.
    EXPECT_NEAR(t.height_m, kSteeringPosture.height_m, 0.002);
    EXPECT_NEAR(t.pitch_rad, 0.0, 0.002);
    EXPECT_NEAR(t.roll_rad, 0.0, 1e-4);
    const auto centres = plant.wheel_centres_chassis();
    for (size_t leg = 0; leg < t.wheels.size(); ++leg) {
        const WheelTruth& w = t.wheels[leg];
        EXPECT_TRUE(w.in_contact) << leg;
        EXPECT_NEAR(w.contact_world.z, 0.0, 1e-12);
        EXPECT_NEAR(w.contact_world.x, plant.state().x_m + centres[leg].x, 0.001);
        EXPECT_NEAR(w.contact_world.y, plant.state().y_m + centres[leg].y, 0.001);
        EXPECT_LT(std::abs(w.slip_long_mps), 0.002) << leg;
        EXPECT_LT(std::abs(w.slip_lat_mps), 0.002) << leg;
    }
}

TEST(MujocoGroundTruth, OnASlopeTheHeightIsAlongTheNormal) {
    // The whole robot on a 10 deg slope, lying parallel to it: the truth is the posture's height
    // along the slope's normal; the legs' vertical depth (the firmware's definition) reads less.
    MujocoPlant plant = make(TerrainProfile::ramp(-2.0, 10.0, 6.0), kRampPosture);
    const GroundTruth t = plant.ground_truth();
    EXPECT_NEAR(t.pitch_rad, -10.0 * kDeg, 0.003);
    EXPECT_NEAR(t.height_m, kRampPosture.height_m, 0.002);
    const double r = kDefaultGeometry.wheel_radius_m;
    EXPECT_NEAR(plant.posture_height_m(), (kRampPosture.height_m - r) * std::cos(10.0 * kDeg) + r, 0.002);
    for (const WheelTruth& w : t.wheels) {
        EXPECT_TRUE(w.in_contact);
        EXPECT_NEAR(w.normal.x, -std::sin(10.0 * kDeg), 1e-9);
    }
}

TEST(MujocoGroundTruth, DrivingStraightTheWheelsBarelySlip) {
    MujocoPlant plant = make(TerrainProfile::flat(), kSteeringPosture);
    run_open_loop(plant, wheel_volts(kFullVolts, kFullVolts), 1.5, 0.0);
    const double v = plant.state().v_mps;
    ASSERT_GT(v, 0.3);
    const GroundTruth t = plant.ground_truth();
    for (const WheelTruth& w : t.wheels) {
        std::printf("driving %.3f m/s: slip long %+.4f lat %+.4f m/s\n", v, w.slip_long_mps, w.slip_lat_mps);
        EXPECT_TRUE(w.in_contact);
        EXPECT_LT(std::abs(w.slip_long_mps), 0.1 * v);
        EXPECT_LT(std::abs(w.slip_lat_mps), 0.01);
    }
}

TEST(MujocoGroundTruth, ABrakedWheelDraggedByTheOthersTurnsThroughItsRelief) {
    // Three wheels driven, the rear-left one's valve closed: it is dragged along. Its motor's
    // relief (the stall torque, 2.25 N m on MuJoCo's tyre-law drive fit) is below what the tread
    // carries (mu_long N r_w = 0.8 x 98 N x 0.10 m, about 7.8 N m), so the closed motor gives way at its relief and the
    // wheel rolls with little slip instead of sliding; the truth must read that slip, whatever it
    // is, from the contact and not from the body velocities.
    MujocoPlant plant = make(TerrainProfile::flat(), kSteeringPosture);
    JointArray volts = wheel_volts(kFullVolts, kFullVolts);
    volts[static_cast<size_t>(joint_index(Leg::RL, JointKind::Wheel))] = 0.0;
    run_open_loop(plant, volts, 1.5, 0.0);
    // Independently of the body velocities the truth reads: from positions over one tick, the
    // wheel centre's travel along the heading less r_w x the wheel's rolling angle.
    const int body = mj_name2id(plant.model(), mjOBJ_BODY, "RL_wheel");
    const size_t hip = static_cast<size_t>(joint_index(Leg::RL, JointKind::Hip));
    auto rolling_angle = [&] {
        const PlantState& s = plant.state();
        return s.q[hip + 2] - s.q[hip] - s.q[hip + 1] - s.attitude.pitch_rad;
    };
    const double x0 = plant.data()->xpos[3 * body], y0 = plant.data()->xpos[3 * body + 1];
    const double angle0 = rolling_angle();
    plant.advance(0.01);
    const double heading = plant.state().heading_rad;
    const double centre_speed = ((plant.data()->xpos[3 * body] - x0) * std::cos(heading) +
                                 (plant.data()->xpos[3 * body + 1] - y0) * std::sin(heading)) / 0.01;
    const double rolling = kDefaultGeometry.wheel_radius_m * (rolling_angle() - angle0) / 0.01;
    const double expected = centre_speed - rolling;
    const PlantState& s = plant.state();
    const WheelTruth braked = plant.ground_truth().wheels[static_cast<size_t>(Leg::RL)];
    std::printf("braked RL: slip %.4f m/s; its centre %.4f m/s, rolling %.4f m/s (chassis %.4f m/s)\n",
                braked.slip_long_mps, centre_speed, rolling, s.v_mps);
    ASSERT_TRUE(braked.in_contact);
    // Two estimates of one mean: the truth averages the contact velocity MuJoCo computes at the
    // start of each of the last ten 1 ms steps, the positions differ over the ten steps
    // themselves, one step later; the dragged wheel's contact chatters (+-0.06 m/s at ~100 Hz),
    // so the windows' one-step offset shows. 1.5% of the sliding speed.
    EXPECT_NEAR(braked.slip_long_mps, expected, 0.015 * centre_speed);
    EXPECT_GT(rolling, 0.8 * centre_speed) << "the relief gives way: the dragged wheel mostly rolls";
    EXPECT_LT(std::abs(braked.slip_long_mps), 0.2 * centre_speed) << "the tread holds below mu N";
}

TEST(MujocoGroundTruth, TurningInPlaceSlidesFrontAndRearWheelsSidewaysOppositely) {
    MujocoPlant plant = make(TerrainProfile::flat(), kSteeringPosture);
    run_open_loop(plant, wheel_volts(-kFullVolts, kFullVolts), 1.5, 0.0);
    const double omega = plant.state().omega_radps;  // left turn
    ASSERT_GT(omega, 0.05);
    const GroundTruth t = plant.ground_truth();
    auto lat = [&](Leg l) { return t.wheels[static_cast<size_t>(l)].slip_lat_mps; };
    // Whatever the chassis' own sideways drift (MuJoCo's turning centre need not be the
    // chassis centre), the front wheels slide left relative to the rear ones at omega x the
    // wheel separation.
    const double front = 0.5 * (lat(Leg::FL) + lat(Leg::FR)), rear = 0.5 * (lat(Leg::RL) + lat(Leg::RR));
    const double expected = omega * kSteeringPosture.wheel_separation_m;
    std::printf("turning %.3f rad/s: lateral slip front %+.4f, rear %+.4f m/s; omega x separation %.4f m/s\n", omega,
                front, rear, expected);
    EXPECT_NEAR(front - rear, expected, 0.05 * expected);
    EXPECT_GT(front, 0.0);
    EXPECT_LT(rear, 0.0);
}

}  // namespace
