// A valid parameter set that differs from the defaults in a few fields, distinct for each k:
// what the parameter-store tests save and expect to load back (over the host flash emulator
// and over the FTFE driver on its model).
#pragma once

#include <gtest/gtest.h>

#include "firmware/params/param_validation.hpp"
#include "firmware/params/params.hpp"

namespace mht::test {

inline Params<Q16> param_variant(int k) {
    Params<Q16> p = default_params<Q16>();
    EXPECT_TRUE(set_param(p, "lf.kp_x", Q16::from_double(0.5 + 0.01 * k)).ok());
    EXPECT_TRUE(set_param(p, "pid.hip.kp", Q16::from_double(3.0 + 0.25 * k)).ok());
    EXPECT_TRUE(set_param(p, "timeout.command", Q16::from_double(0.1 + 0.02 * k)).ok());
    return p;
}

}  // namespace mht::test
