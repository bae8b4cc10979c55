// Footprints, clearances and lines of sight of a formation's world (formation_geometry.hpp),
// against distances worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/sim/formation_geometry.hpp"

namespace {

using namespace mht::sim;
constexpr double L = kFootprintHalfLengthM, W = kFootprintHalfWidthM;

TEST(FormationGeometry, FootprintIsTheRobotModels) {
    EXPECT_DOUBLE_EQ(L, 0.40);  // hip_x 0.30 + wheel radius 0.10
    EXPECT_DOUBLE_EQ(W, 0.33);  // half track 0.28 + half a 0.10 m wheel
}

TEST(FormationGeometry, ClearanceOfAlignedAndSideBySideRobots) {
    EXPECT_NEAR(footprint_clearance_m({0, 0, 0}, {1.5, 0, 0}), 1.5 - 2 * L, 1e-12);
    EXPECT_NEAR(footprint_clearance_m({0, 0, 0}, {0, 1.0, 0}), 1.0 - 2 * W, 1e-12);
    EXPECT_NEAR(footprint_clearance_m({0, 0, 0}, {0, 1.0, M_PI}), 1.0 - 2 * W, 1e-12);
    // Corner to corner along the diagonal: the gap between the two corners.
    EXPECT_NEAR(footprint_clearance_m({0, 0, 0}, {2 * L + 0.3, 2 * W + 0.4, 0}), 0.5, 1e-12);
}

TEST(FormationGeometry, TouchingOrOverlappingIsZero) {
    EXPECT_EQ(footprint_clearance_m({0, 0, 0}, {2 * L, 0, 0}), 0.0);
    EXPECT_EQ(footprint_clearance_m({0, 0, 0}, {0.5, 0.1, 0.7}), 0.0);
    // A cross: no corner inside the other, edges cross.
    EXPECT_EQ(footprint_clearance_m({0, 0, 0}, {0, 0, M_PI / 2}), 0.0);
}

TEST(FormationGeometry, RotatedRobotCornerFirst) {
    // b turned 45 deg: its corner reaches half its diagonal towards a.
    const double half_diag = std::hypot(L, W);
    const double beta = std::atan2(W, L);  // the corner's angle in b's frame
    // Rotate b so that its corner (L, W) points at -x: heading = pi - beta.
    const double d = footprint_clearance_m({0, 0, 0}, {2.0, 0, M_PI - beta});
    EXPECT_NEAR(d, 2.0 - half_diag - L, 1e-9);
}

TEST(FormationGeometry, TheRobotStopRangeKeepsTheClearanceAtAnyHeadings) {
    double worst = INFINITY;
    for (int i = 0; i < 36; ++i)
        for (int j = 0; j < 36; ++j)
            for (int k = 0; k < 12; ++k) {
                const double a = k * M_PI / 6;
                worst = std::min(worst, footprint_clearance_m({0, 0, i * M_PI / 18},
                                                              {kRobotStopRangeM * std::cos(a), kRobotStopRangeM * std::sin(a), j * M_PI / 18}));
            }
    EXPECT_GE(worst, kFormationClearanceM);
}

TEST(FormationGeometry, LeaderDisc) {
    EXPECT_NEAR(leader_clearance_m({0, 0, 0}, 1.0, 0.0), 1.0 - L - kLeaderRadiusM, 1e-12);
    EXPECT_EQ(leader_clearance_m({0, 0, 0}, 0.5, 0.0), 0.0);
    EXPECT_NEAR(leader_clearance_m({0, 0, M_PI / 2}, 0.0, 1.0), 1.0 - L - kLeaderRadiusM, 1e-12);
}

TEST(FormationGeometry, LineOfSight) {
    const Pose2 middle{1.5, 0, 0};
    EXPECT_TRUE(segment_hits_footprint(middle, 0, 0, 3, 0));
    EXPECT_TRUE(segment_hits_footprint(middle, 0, 0.3, 3, 0.3));   // through its side
    EXPECT_FALSE(segment_hits_footprint(middle, 0, 0.4, 3, 0.4));  // passes beside it
    EXPECT_FALSE(segment_hits_footprint(middle, 0, 0, 1.0, 0));    // stops short of it
    EXPECT_TRUE(segment_hits_leader(1.5, 0.2, 0, 0, 3, 0));
    EXPECT_FALSE(segment_hits_leader(1.5, 0.3, 0, 0, 3, 0));
}

}  // namespace
