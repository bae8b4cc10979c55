// The generated MJCF: it compiles, it is the robot of robot_model.hpp with the signs of
// conventions.hpp, and its terrain is the scenario's TerrainProfile.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/mujoco/mjcf_model.hpp"
#include "host_sim/mujoco/mujoco_model.hpp"
#include "host_sim/mujoco/mujoco_plant.hpp"
#include "host_sim/plant/leg_kinematics.hpp"

namespace {

using namespace mht;
using namespace mht::sim;
using namespace mht::mujoco;

struct Compiled {
    ModelPtr model;
    DataPtr data;
};

Compiled compile(const TerrainProfile& terrain) {
    MjcfSpec spec;
    spec.calibration = mujoco_calibration(physical_calibration());
    spec.terrain = terrain;
    Compiled c;
    c.model = load_model_from_string(generate_mjcf(spec), "test model");
    c.data = make_data(c.model.get());
    return c;
}

TEST(MjcfModel, IsTheFortyKilogramRobotWithTwelveActuatedJointsInConventionOrder) {
    Compiled c = compile(TerrainProfile::flat());
    const mjModel* m = c.model.get();
    const int chassis = require_id(m, mjOBJ_BODY, kChassisBody);
    EXPECT_NEAR(m->body_subtreemass[chassis], kDefaultGeometry.mass_kg, 1e-9);
    ASSERT_EQ(m->nu, kJointCount);
    for (int j = 0; j < kJointCount; ++j) {
        EXPECT_STREQ(mj_id2name(m, mjOBJ_ACTUATOR, j), joint_name(j));
        EXPECT_EQ(m->actuator_trnid[2 * j], require_id(m, mjOBJ_JOINT, joint_name(j)));
    }
    EXPECT_EQ(m->opt.cone, mjCONE_ELLIPTIC);
    EXPECT_EQ(m->opt.integrator, mjINT_IMPLICIT);
    EXPECT_DOUBLE_EQ(m->opt.timestep, 0.001);
    EXPECT_GT(m->opt.impratio, 1.0);
    // autolimits: the given ranges are limits.
    EXPECT_TRUE(m->jnt_limited[require_id(m, mjOBJ_JOINT, "FL_knee")]);
    EXPECT_FALSE(m->jnt_limited[require_id(m, mjOBJ_JOINT, "FL_wheel")]);
    EXPECT_TRUE(m->actuator_forcelimited[2]);
}

// A positive hip or knee angle swings the wheel forward, by exactly the conventions'
// formula; the wheel's position matches the host leg kinematics for several angles.
TEST(MjcfModel, LegJointSignsAndGeometryFollowTheConventions) {
    Compiled c = compile(TerrainProfile::flat());
    const mjModel* m = c.model.get();
    mjData* d = c.data.get();
    const RobotGeometry& g = kDefaultGeometry;
    const char* legs[kLegCount] = {"FL", "FR", "RL", "RR"};
    const double angles[][2] = {{0.0, 0.0}, {0.4, 0.0}, {0.0, -0.7}, {1.0, -2.0}, {-0.6, -0.3}};
    for (int leg = 0; leg < kLegCount; ++leg) {
        const std::string n = legs[leg];
        const int hip = m->jnt_qposadr[require_id(m, mjOBJ_JOINT, (n + "_hip").c_str())];
        const int knee = m->jnt_qposadr[require_id(m, mjOBJ_JOINT, (n + "_knee").c_str())];
        const int thigh = require_id(m, mjOBJ_BODY, (n + "_thigh").c_str());
        const int wheel = require_id(m, mjOBJ_BODY, (n + "_wheel").c_str());
        for (const auto& a : angles) {
            mj_resetData(m, d);  // chassis at its model pose, unrotated
            d->qpos[hip] = a[0];
            d->qpos[knee] = a[1];
            mj_kinematics(m, d);
            const LegPoint expect = leg_forward(g, a[0], a[1]);
            EXPECT_NEAR(d->xpos[3 * wheel + 0] - d->xpos[3 * thigh + 0], expect.x_m, 1e-12) << n;
            EXPECT_NEAR(d->xpos[3 * wheel + 2] - d->xpos[3 * thigh + 2], expect.z_m, 1e-12) << n;
        }
        mj_resetData(m, d);
        mj_kinematics(m, d);
        const int chassis = require_id(m, mjOBJ_BODY, kChassisBody);
        const Leg l = static_cast<Leg>(leg);
        EXPECT_NEAR(d->xpos[3 * thigh + 0] - d->xpos[3 * chassis + 0], is_front(l) ? g.hip_x_m : -g.hip_x_m, 1e-12);
        EXPECT_NEAR(d->xpos[3 * thigh + 1] - d->xpos[3 * chassis + 1], is_left(l) ? g.hip_y_m : -g.hip_y_m, 1e-12);
    }
}

// The ramp surface MuJoCo collides with is the profile: rays cast down from above hit it at
// TerrainProfile::height_at, on the flat, the slope and the platform.
TEST(MjcfModel, RampSurfaceIsTheScenarioTerrain) {
    const TerrainProfile ramp = TerrainProfile::ramp(0.8, 10.0, 1.42);
    Compiled c = compile(ramp);
    const mjModel* m = c.model.get();
    mjData* d = c.data.get();
    mj_forward(m, d);
    for (double x : {-1.0, 0.5, 0.81, 1.2, 1.9, 2.19, 2.3, 5.0}) {
        for (double y : {-3.0, 0.0, 2.0}) {
            const mjtNum from[3] = {x, y, 3.0};
            const mjtNum down[3] = {0.0, 0.0, -1.0};
            int geom = -1;
            // Static geoms only (flg_static 1, exclude the robot's chassis body tree).
            const mjtByte groups[6] = {1, 1, 1, 1, 1, 1};
            const mjtNum dist = mj_ray(m, d, from, down, groups, 1, require_id(m, mjOBJ_BODY, kChassisBody), &geom);
            ASSERT_GE(geom, 0) << x;
            const double leader_clear = std::abs(x - 1.0) > 0.15 || std::abs(y) > 0.15;
            if (leader_clear) {
                EXPECT_NEAR(3.0 - dist, ramp.height_at(x), 1e-9) << "x " << x << " y " << y;
            }
        }
    }
}

TEST(MjcfModel, PlantSettlesInTheInitialPosture) {
    for (const PostureSpec& p : {kNeutralPosture, kSteeringPosture, kRampPosture}) {
        MujocoPlant plant(mujoco_calibration(physical_calibration()), kDefaultGeometry, TerrainProfile::flat(), p);
        EXPECT_NEAR(plant.posture_height_m(), p.height_m, 0.002);
        EXPECT_NEAR(plant.wheel_separation_m(), p.wheel_separation_m, 0.002);
        EXPECT_NEAR(plant.state().attitude.pitch_rad, 0.0, 0.002);
        EXPECT_NEAR(plant.state().attitude.roll_rad, 0.0, 1e-4);
        EXPECT_NEAR(plant.state().v_mps, 0.0, 1e-3);
        // At rest the IMU reads gravity up and no rotation.
        const ImuTruth imu = plant.imu_truth();
        EXPECT_NEAR(imu.specific_force_mps2.z, 9.81, 0.05);
        EXPECT_NEAR(imu.gyro_radps.z, 0.0, 1e-3);
    }
}

}  // namespace
