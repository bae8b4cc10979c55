// The plant's ground truth (host_sim/plant/ground_truth.hpp, terrain_distance.hpp,
// kinematic_ground_truth.hpp): the nearest terrain point against exact geometry on profiles and
// general height fields, the slip decomposition, and the kinematic plant's truth on flat ground,
// on a slope, with a jammed wheel and turning in place.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "host_sim/plant/calibration.hpp"
#include "host_sim/plant/ground_truth.hpp"
#include "host_sim/plant/height_field.hpp"
#include "host_sim/plant/kinematic_ground_truth.hpp"
#include "host_sim/plant/skid_steer_plant.hpp"
#include "host_sim/plant/terrain_distance.hpp"

namespace {

using namespace mht;
using namespace mht::sim;

constexpr double kDeg = M_PI / 180.0;

// Exact distance from (x, z) to a profile in its own plane: to every segment, the two flat
// half-lines at the ends and every vertex.
double exact_profile_distance(const TerrainProfile& t, double x, double z) {
    const auto& v = t.vertices();
    double best = std::min(std::abs(z - v.front().z_m) + (x < v.front().x_m ? 0.0 : 1e9),
                           std::abs(z - v.back().z_m) + (x > v.back().x_m ? 0.0 : 1e9));
    for (size_t i = 0; i + 1 < v.size(); ++i) {
        const double dx = v[i + 1].x_m - v[i].x_m, dz = v[i + 1].z_m - v[i].z_m;
        const double s = std::clamp(((x - v[i].x_m) * dx + (z - v[i].z_m) * dz) / (dx * dx + dz * dz), 0.0, 1.0);
        best = std::min(best, std::hypot(x - v[i].x_m - s * dx, z - v[i].z_m - s * dz));
    }
    for (const TerrainVertex& p : v) best = std::min(best, std::hypot(x - p.x_m, z - p.z_m));
    return best;
}

TEST(TerrainDistance, FlatGroundIsTheHeightStraightDown) {
    const TerrainProfile flat;
    const ProfileHeightField field(flat);
    for (const TerrainFoot& f : {field.nearest_point({1.0, -2.0, 0.409}),
                                 search_nearest_terrain_point(field, {1.0, -2.0, 0.409})}) {
        EXPECT_NEAR(f.distance_m, 0.409, 1e-9);
        EXPECT_NEAR(f.point.x, 1.0, 1e-5);
        EXPECT_NEAR(f.point.y, -2.0, 1e-5);
        EXPECT_NEAR(f.normal.z, 1.0, 1e-9);
    }
}

// The paper's ramp, and a 5 cm bump 20 cm wide: concave and convex edges, short segments.
const TerrainProfile kRamp = TerrainProfile::ramp(0.8, 10.0, 1.42);
const TerrainProfile kBump({{1.0, 0.0}, {1.1, 0.05}, {1.2, 0.0}});

TEST(TerrainDistance, TheProfilesClosedFormIsTheExactDistance) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ux(0.0, 3.0), uz(0.05, 0.6);
    for (const TerrainProfile* t : {&kRamp, &kBump}) {
        const ProfileHeightField field(*t);
        for (int i = 0; i < 400; ++i) {
            const double x = ux(rng), z = t->height_at(x) + uz(rng);
            const TerrainFoot f = field.nearest_point({x, 0.3, z});
            EXPECT_NEAR(f.distance_m, exact_profile_distance(*t, x, z), 1e-12);
            // The foot is on the terrain and the normal points from it at the query point.
            EXPECT_NEAR(f.point.z, t->height_at(f.point.x), 1e-12);
            EXPECT_NEAR(f.point.y, 0.3, 0.0);
            EXPECT_NEAR(f.point.x + f.distance_m * f.normal.x, x, 1e-12);
            EXPECT_NEAR(f.point.z + f.distance_m * f.normal.z, z, 1e-12);
        }
    }
}

TEST(TerrainDistance, TheNumericSearchMeetsItsStatedBoundOnTheRampAndTheBump) {
    // terrain_distance.hpp: < 0.1 mm even where a concave edge hides the nearest basin.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> ux(0.0, 3.0), uz(0.05, 0.6);
    for (const TerrainProfile* t : {&kRamp, &kBump}) {
        const ProfileHeightField field(*t);
        double worst = 0.0;
        for (int i = 0; i < 300; ++i) {
            const double x = ux(rng), z = t->height_at(x) + uz(rng);
            const TerrainFoot f = search_nearest_terrain_point(field, {x, 0.3, z});
            worst = std::max(worst, f.distance_m - exact_profile_distance(*t, x, z));
            EXPECT_GE(f.distance_m, exact_profile_distance(*t, x, z) - 1e-12) << "a terrain point closer than the nearest";
        }
        EXPECT_LT(worst, 1e-4);
    }
}

TEST(TerrainDistance, OnASlopeItIsThePerpendicularDistance) {
    const TerrainProfile slope = TerrainProfile::ramp(-10.0, 10.0, 30.0);
    const double vertical = 0.4;
    const Vec3 p{0.0, 0.0, slope.height_at(0.0) + vertical};
    const ProfileHeightField field(slope);
    const TerrainFoot exact = field.nearest_point(p), searched = search_nearest_terrain_point(field, p);
    EXPECT_NEAR(exact.distance_m, vertical * std::cos(10.0 * kDeg), 1e-12);
    EXPECT_NEAR(exact.normal.x, -std::sin(10.0 * kDeg), 1e-12);  // leans back, away from the rise
    EXPECT_NEAR(searched.distance_m, vertical * std::cos(10.0 * kDeg), 1e-9);
    EXPECT_NEAR(searched.normal.x, -std::sin(10.0 * kDeg), 1e-4);  // 10 um steps at 0.4 m
}

TEST(TerrainDistance, ContinuousAcrossTheRampsEdges) {
    // A point 0.4 m above the ground slides over the foot and the top of the ramp: the distance
    // is 1-Lipschitz in the point, and the point rises by at most 0.18 mm per 1 mm step, so a
    // step moves the height by < 1.1 mm (straight below along its normal would jump ~6 mm).
    const ProfileHeightField field(kRamp);
    double previous = field.nearest_point({0.5, 0.0, 0.4}).distance_m;
    double worst = 0.0;
    for (double x = 0.501; x < 2.6; x += 0.001) {
        const double d = field.nearest_point({x, 0.0, kRamp.height_at(x) + 0.4}).distance_m;
        worst = std::max(worst, std::abs(d - previous));
        previous = d;
    }
    EXPECT_LT(worst, 0.0011);
}

// General fields: a plane tilted in both X and Y, and a narrow spike.
struct TiltedPlane final : HeightField {
    double height_at(double x, double y) const override { return 0.1 * x + 0.2 * y; }
    double feature_size_m() const override { return 1e9; }
};
struct Spike final : HeightField {
    // A 2 cm square pyramid, 35 cm tall, centred at (0.1, 0): closer to (0, 0, 0.4) than the floor.
    double height_at(double x, double y) const override {
        const double r = std::max(std::abs(x - 0.1), std::abs(y));
        return r < 0.01 ? 0.35 * (1.0 - r / 0.01) : 0.0;
    }
    double feature_size_m() const override { return 0.01; }
};

TEST(TerrainDistance, WorksOnAGeneralHeightField) {
    const TerrainFoot f = TiltedPlane().nearest_point({0.3, -0.2, 0.5});
    const double below = 0.5 - (0.03 - 0.04);
    EXPECT_NEAR(f.distance_m, below / std::sqrt(1.0 + 0.01 + 0.04), 1e-9);
    EXPECT_NEAR(f.normal.x, -0.1 / std::sqrt(1.05), 1e-4);
    EXPECT_NEAR(f.normal.y, -0.2 / std::sqrt(1.05), 1e-4);
    const TerrainFoot s = Spike().nearest_point({0.0, 0.0, 0.4});
    EXPECT_NEAR(s.distance_m, std::hypot(0.1, 0.05), 1e-4) << "the tip, not the floor 0.4 m down";
}

TEST(TerrainDistance, BelowTheTerrainIsNegative) {
    const TerrainProfile flat;
    EXPECT_NEAR(ProfileHeightField(flat).nearest_point({0.0, 0.0, -0.01}).distance_m, -0.01, 1e-12);
    EXPECT_NEAR(TiltedPlane().nearest_point({1.0, 0.0, 0.05}).distance_m, -0.05, 1e-12);
}

TEST(ContactSlip, SplitsTheContactVelocityAlongTheRollingDirectionAndTheAxle) {
    const Vec3 up{0, 0, 1}, left{0, 1, 0};
    const ContactSlip slide = contact_slip({0.3, -0.1, 0.0}, up, left);
    EXPECT_NEAR(slide.long_mps, 0.3, 1e-12);
    EXPECT_NEAR(slide.lat_mps, -0.1, 1e-12);
    // A cambered axle on flat ground rolls the same way.
    const ContactSlip cambered = contact_slip({0.3, -0.1, 0.0}, up, {0, std::cos(5 * kDeg), std::sin(5 * kDeg)});
    EXPECT_NEAR(cambered.long_mps, 0.3, 1e-12);
    EXPECT_NEAR(cambered.lat_mps, -0.1, 1e-12);
    // On a 10 deg slope the rolling direction climbs with it.
    const Vec3 n{-std::sin(10 * kDeg), 0, std::cos(10 * kDeg)};
    const Vec3 along{std::cos(10 * kDeg), 0, std::sin(10 * kDeg)};
    const ContactSlip climb = contact_slip({0.2 * along.x, 0.05, 0.2 * along.z}, n, left);
    EXPECT_NEAR(climb.long_mps, 0.2, 1e-12);
    EXPECT_NEAR(climb.lat_mps, 0.05, 1e-12);
}

SkidSteerPlant plant_on(const TerrainProfile& t, const PostureSpec& posture = kNeutralPosture) {
    return SkidSteerPlant(physical_calibration(), kDefaultGeometry, t, posture);
}

TEST(KinematicGroundTruth, FlatGroundAtRest) {
    const SkidSteerPlant plant = plant_on(TerrainProfile::flat());
    const GroundTruth t = kinematic_ground_truth(plant);
    EXPECT_NEAR(t.height_m, 0.38, 1e-6);
    EXPECT_NEAR(t.pitch_rad, 0.0, 1e-9);
    EXPECT_NEAR(t.roll_rad, 0.0, 1e-9);
    for (int leg = 0; leg < kLegCount; ++leg) {
        const WheelTruth& w = t.wheels[static_cast<size_t>(leg)];
        EXPECT_TRUE(w.in_contact);
        EXPECT_NEAR(w.contact_world.x, (is_front(static_cast<Leg>(leg)) ? 0.3 : -0.3), 1e-5);
        EXPECT_NEAR(w.contact_world.y, is_left(static_cast<Leg>(leg)) ? kDefaultGeometry.hip_y_m : -kDefaultGeometry.hip_y_m, 1e-5);
        EXPECT_NEAR(w.contact_world.z, 0.0, 1e-12);
        EXPECT_NEAR(w.slip_long_mps, 0.0, 1e-12);
        EXPECT_NEAR(w.slip_lat_mps, 0.0, 1e-12);
    }
}

TEST(KinematicGroundTruth, OnASlopeTheHeightIsAlongTheNormalNotTheLegs) {
    // The whole robot on a 10 deg slope: the chassis lies parallel to it, nose up, the legs
    // along its normal, so the truth is the posture's 0.38 m, while the legs' vertical depth
    // (posture_height_m, the firmware's definition) reads less.
    const SkidSteerPlant plant = plant_on(TerrainProfile::ramp(-10.0, 10.0, 30.0));
    const GroundTruth t = kinematic_ground_truth(plant);
    EXPECT_NEAR(t.pitch_rad, -10.0 * kDeg, 1e-6);
    EXPECT_NEAR(t.height_m, 0.38, 1e-6);
    const double r = kDefaultGeometry.wheel_radius_m;
    EXPECT_NEAR(plant.posture_height_m(), (0.38 - r) * std::cos(10.0 * kDeg) + r, 1e-6);
    for (const WheelTruth& w : t.wheels) EXPECT_NEAR(w.normal.x, -std::sin(10.0 * kDeg), 1e-5);
}

TEST(KinematicGroundTruth, AJammedWheelSlidesAtTheChassisSpeed) {
    SkidSteerPlant plant = plant_on(TerrainProfile::flat(), kSteeringPosture);
    JointArray volts{};
    for (int leg = 0; leg < kLegCount; ++leg) volts[static_cast<size_t>(3 * leg + 2)] = 12.0;
    plant.set_voltages(volts);
    plant.jam_joint(joint_index(Leg::RL, JointKind::Wheel));
    for (int k = 0; k < 200; ++k) plant.advance(0.01);
    const GroundTruth t = kinematic_ground_truth(plant);
    const double v = plant.state().v_mps;
    ASSERT_GT(v, 0.1);
    // The jammed wheel's contact slides at its centre's speed (the chassis', less the yaw its
    // drag causes times its lateral offset); the driven ones carry their traction in the
    // tread's deflection (tyre_traction.hpp, below the static share), so they hardly slide.
    const WheelTruth& jammed = t.wheels[static_cast<size_t>(Leg::RL)];
    const double centre_speed = v - plant.state().omega_radps * kDefaultGeometry.hip_y_m;
    EXPECT_NEAR(jammed.slip_long_mps, centre_speed, 0.02 * v);
    for (Leg l : {Leg::FL, Leg::FR, Leg::RR}) {
        const double s = t.wheels[static_cast<size_t>(l)].slip_long_mps;
        EXPECT_LT(std::abs(s), 0.1 * v);
    }
}

TEST(KinematicGroundTruth, TurningInPlaceSlidesFrontAndRearWheelsSidewaysOppositely) {
    SkidSteerPlant plant = plant_on(TerrainProfile::flat(), kSteeringPosture);
    JointArray volts{};
    for (int leg = 0; leg < kLegCount; ++leg)
        volts[static_cast<size_t>(3 * leg + 2)] = is_left(static_cast<Leg>(leg)) ? -12.0 : 12.0;
    plant.set_voltages(volts);
    for (int k = 0; k < 200; ++k) plant.advance(0.01);
    const GroundTruth t = kinematic_ground_truth(plant);
    const double omega = plant.state().omega_radps;  // left turn
    ASSERT_GT(omega, 0.1);
    const double half_sep = 0.5 * kSteeringPosture.wheel_separation_m;
    for (int leg = 0; leg < kLegCount; ++leg) {
        const double lat = t.wheels[static_cast<size_t>(leg)].slip_lat_mps;
        // Front wheels slide left (+), rear wheels right, at omega x the half separation.
        EXPECT_NEAR(lat, (is_front(static_cast<Leg>(leg)) ? 1.0 : -1.0) * omega * half_sep, 0.01 * omega * half_sep);
    }
}

}  // namespace
