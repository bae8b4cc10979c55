// Fixed-point reciprocal: exhaustive over all 2^32 inputs. 1/x in raw units is 2^32 / raw;
// the result must be that exactly rounded (ties away from zero, like Q16 division),
// saturated at the rails, and 1/0 = max. Checked with integer arithmetic (exact):
//   q = round(2^32 / d) for d = |raw| >= 3  <=>  -d < 2 (q d - 2^32) <= d
// plus the error against double for the report, and agreement with Q16::one() / x.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "firmware/math/fixed_math.hpp"
#include "tests/firmware/math/fixed_math_error_stats.hpp"

using mht::Q16;
using mht_test::ErrorStats;

namespace {
constexpr uint32_t kShards = 16;
constexpr uint32_t kPerShard = 1u << 28;

int32_t to_int32(uint32_t u) {
    return u >= 0x80000000u ? static_cast<int32_t>(u - 0x80000000u) + INT32_MIN
                            : static_cast<int32_t>(u);
}

// The exactly-rounded, saturated 1/x for |raw| <= 2, where 2^32 / raw leaves the range.
int32_t expected_small(int32_t raw) {
    // 1/0 = max; 2^32 and 2^31 exceed max; -2^31 is exactly min, -2^32 saturates to it.
    return raw >= 0 ? INT32_MAX : INT32_MIN;
}

bool is_rounded_reciprocal(int32_t raw, int32_t got) {
    const bool negative = raw < 0;
    if ((got < 0) != negative) return false;
    const int64_t d = negative ? -int64_t{raw} : int64_t{raw};
    const int64_t q = negative ? -int64_t{got} : int64_t{got};
    const int64_t twice_excess = 2 * (q * d - (int64_t{1} << 32));
    return -d < twice_excess && twice_excess <= d;
}
}  // namespace

class ReciprocalExhaustive : public ::testing::TestWithParam<uint32_t> {};

TEST_P(ReciprocalExhaustive, ExactlyRoundedAndSaturated) {
    const uint32_t first = GetParam() * kPerShard;
    ErrorStats stats;
    uint64_t wrong = 0;
    int64_t first_wrong = 0;
    for (uint32_t i = 0; i < kPerShard; i += mht_test::kExhaustiveStride) {
        const int32_t raw = to_int32(first + i);
        const int32_t got = mht::reciprocal(Q16::from_raw(raw)).raw();
        const bool small = raw >= -2 && raw <= 2;
        const bool ok = small ? got == expected_small(raw) : is_rounded_reciprocal(raw, got);
        if (!ok && wrong++ == 0) first_wrong = raw;
        if (!small) stats.add(got, 4294967296.0 / static_cast<double>(raw), raw);
    }
    stats.report("reciprocal shard");
    EXPECT_EQ(wrong, 0u) << "first at raw " << first_wrong;
    EXPECT_EQ(stats.max_rounded, 0) << "at raw " << stats.worst_rounded.a;
}

INSTANTIATE_TEST_SUITE_P(Shards, ReciprocalExhaustive, ::testing::Range(0u, kShards));

TEST(Reciprocal, AgreesWithQ16Division) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int32_t> any(INT32_MIN, INT32_MAX);
    std::uniform_int_distribution<int32_t> small(-(1 << 18), 1 << 18);
    auto check = [](int32_t raw) {
        const Q16 x = Q16::from_raw(raw);
        ASSERT_EQ(mht::reciprocal(x).raw(), (Q16::one() / x).raw()) << raw;
    };
    const int32_t edges[] = {INT32_MIN, INT32_MIN + 1, -65537, -65536,   -3, -2, -1, 1, 2,
                             3,         65536,         65537,  INT32_MAX};
    for (int32_t e : edges) check(e);
    for (int i = 0; i < 1000000; ++i) {
        check(any(rng));
        check(small(rng));
    }
}

TEST(Reciprocal, EdgeValues) {
    EXPECT_EQ(mht::reciprocal(Q16::zero()), Q16::max());
    EXPECT_EQ(mht::reciprocal(Q16::one()), Q16::one());
    EXPECT_EQ(mht::reciprocal(-Q16::one()), -Q16::one());
    EXPECT_EQ(mht::reciprocal(Q16::from_int(2)).raw(), 32768);
    EXPECT_EQ(mht::reciprocal(Q16::from_raw(1)), Q16::max());
    EXPECT_EQ(mht::reciprocal(Q16::from_raw(-1)), Q16::min());
    EXPECT_EQ(mht::reciprocal(Q16::max()).raw(), 2);  // 2^32 / (2^31 - 1) = 2.000000001
    EXPECT_EQ(mht::reciprocal(Q16::min()).raw(), -2);
    EXPECT_EQ(mht::reciprocal(Q16::from_raw(3)).raw(), 1431655765);  // 2^32/3 = ...765.33
}
