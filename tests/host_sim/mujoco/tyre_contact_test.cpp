// The MuJoCo wheels' lateral friction law (host_sim/mujoco/tyre_contact.hpp): the kinematic
// plant's skid law mu_turn S(v / v_turn), S(x) = x / sqrt(1 + x^2), evaluated per contact.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/mujoco/tyre_contact.hpp"

namespace {

using mht::mujoco::TyreLaw;
using mht::mujoco::tyre_lateral_mu;

constexpr TyreLaw kLaw{1.0, 0.415, 0.088};  // the physical file's mu_turn and slide scale

TEST(TyreContact, LateralFrictionGrowsWithTheSlideSpeed) {
    // At the slide scale the law gives 1/sqrt(2) of mu_turn, far above it all of it.
    EXPECT_NEAR(tyre_lateral_mu(kLaw, 0.088), 0.415 / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(tyre_lateral_mu(kLaw, 100.0 * 0.088), 0.415, 0.415 * 1e-4);
    // Rolling round a 3 m circle at 0.28 m/s the wheels slide sideways at ~w x = 0.02 m/s:
    // a quarter of the Coulomb skid force MuJoCo's own contact would charge.
    EXPECT_LT(tyre_lateral_mu(kLaw, 0.0209), 0.26 * 0.415);
    EXPECT_GT(tyre_lateral_mu(kLaw, 0.0209), 0.2 * 0.415);
}

TEST(TyreContact, LateralFrictionIsEvenAndFloored) {
    EXPECT_DOUBLE_EQ(tyre_lateral_mu(kLaw, -0.05), tyre_lateral_mu(kLaw, 0.05));
    // No slide, (almost) no lateral force: the floor only keeps the elliptic cone well posed.
    EXPECT_GT(tyre_lateral_mu(kLaw, 0.0), 0.0);
    EXPECT_LE(tyre_lateral_mu(kLaw, 0.0), 0.01 * kLaw.mu_turn);
    for (double v = 0.0; v < 1.0; v += 0.01) EXPECT_LE(tyre_lateral_mu(kLaw, v), tyre_lateral_mu(kLaw, v + 0.01));
}

}  // namespace
