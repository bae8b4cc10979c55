// Fixed-point sqrt: exhaustive over all 2^32 inputs. The contract is <= 1 LSB; the
// implementation promises the exactly-rounded result, so that is what is asserted:
//   r = round(sqrt(raw * 2^16))  <=>  (2r - 1)^2 <= 4 raw 2^16 < (2r + 1)^2   (integers, exact)
// plus the error against double std::sqrt for the report. Negative inputs give 0.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "firmware/math/fixed_math.hpp"
#include "tests/firmware/math/fixed_math_error_stats.hpp"

using mht::Q16;
using mht_test::ErrorStats;

namespace {
constexpr uint32_t kShards = 8;
constexpr uint32_t kPerShard = (1u << 31) / kShards;

bool is_rounded_root(int32_t raw, int32_t root) {
    const uint64_t four_n = uint64_t{static_cast<uint32_t>(raw)} << 18;
    const auto r = static_cast<uint64_t>(root);
    const uint64_t below = 2 * r - 1;  // r >= 1 whenever raw >= 1
    const uint64_t above = 2 * r + 1;
    return below * below <= four_n && four_n < above * above;
}
}  // namespace

class SqrtExhaustive : public ::testing::TestWithParam<uint32_t> {};

// Shard i: non-negative raw [i, i+1) * 2^28 and their mirror images -raw - 1 (all negatives).
TEST_P(SqrtExhaustive, ExactlyRoundedAndZeroForNegatives) {
    const uint32_t first = GetParam() * kPerShard;
    ErrorStats stats;
    uint64_t not_rounded = 0, negative_nonzero = 0;
    int64_t first_bad = 0;
    for (uint32_t i = 0; i < kPerShard; i += mht_test::kExhaustiveStride) {
        const auto raw = static_cast<int32_t>(first + i);
        const int32_t root = mht::sqrt(Q16::from_raw(raw)).raw();
        stats.add(root, std::sqrt(static_cast<double>(raw) * 65536.0), raw);
        if (raw > 0 && !is_rounded_root(raw, root) && not_rounded++ == 0) first_bad = raw;
        if (raw == 0 && root != 0 && not_rounded++ == 0) first_bad = raw;
        if (mht::sqrt(Q16::from_raw(-raw - 1)).raw() != 0) ++negative_nonzero;
    }
    stats.report("sqrt shard");
    EXPECT_EQ(not_rounded, 0u) << "first at raw " << first_bad;
    EXPECT_LE(stats.max_rounded, 1) << "at raw " << stats.worst_rounded.a;
    EXPECT_EQ(negative_nonzero, 0u);
}

INSTANTIATE_TEST_SUITE_P(Shards, SqrtExhaustive, ::testing::Range(0u, kShards));

TEST(Sqrt, EdgeValues) {
    EXPECT_EQ(mht::sqrt(Q16::zero()).raw(), 0);
    EXPECT_EQ(mht::sqrt(Q16::one()).raw(), 65536);
    EXPECT_EQ(mht::sqrt(Q16::from_int(4)).raw(), 2 * 65536);
    EXPECT_EQ(mht::sqrt(Q16::from_raw(1)).raw(), 256);  // sqrt(2^-16) = 2^-8
    EXPECT_EQ(mht::sqrt(Q16::min()).raw(), 0);
    EXPECT_EQ(mht::sqrt(Q16::from_raw(-1)).raw(), 0);
    // sqrt(32768 - 2^-16) * 2^16 = 11863283.2: the largest result.
    EXPECT_EQ(mht::sqrt(Q16::max()).raw(),
              std::lround(std::sqrt(static_cast<double>(INT32_MAX) * 65536.0)));
}
