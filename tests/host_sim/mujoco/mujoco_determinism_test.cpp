// Same inputs -> bit-identical MuJoCo runs (the simulator's "same seed -> same run" rests on
// it): two plants driven by the same voltage sequence end in the same state, bit for bit.
#include <gtest/gtest.h>

#include <cstring>

#include "tests/host_sim/mujoco/mujoco_test_support.hpp"

namespace {

using namespace mht;
using namespace mht::sim;
using namespace mht::mujoco;

std::vector<double> drive(uint32_t pattern_seed) {
    MujocoPlant plant(mujoco_calibration(physical_calibration()), kDefaultGeometry,
                      TerrainProfile::ramp(0.8, 10.0, 1.42), kNeutralPosture);
    uint32_t lcg = pattern_seed;
    for (int tick = 0; tick < 300; ++tick) {
        JointArray v{};
        for (double& x : v) {
            lcg = lcg * 1664525u + 1013904223u;
            x = (static_cast<double>(lcg >> 8) / 16777216.0 - 0.5) * 24.0;
        }
        plant.set_voltages(v);
        plant.advance(0.004);  // uneven splits, as camera captures make them
        plant.advance(0.006);
    }
    return plant.snapshot();
}

TEST(MujocoDeterminism, SameInputsGiveBitIdenticalStates) {
    const std::vector<double> a = drive(7), b = drive(7), c = drive(8);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
    // And the state depends on the inputs (the check could fail).
    EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);
}

}  // namespace
