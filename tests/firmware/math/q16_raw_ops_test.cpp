// The saturating raw operations under Q16 (firmware/math/q16_raw_ops.hpp): the named edge
// cases of their contract, in constant evaluation (static_assert) and at run time. The
// Cortex-M4 implementation (QADD, QSUB, SMULL + SSAT) is held to the same values by the PIL
// math digests (tests/target/pil/math_digests.hpp: q16_add, q16_sub, q16_neg, q16_mul over the
// same edges, compared bit for bit with this host build).
#include "firmware/math/q16_raw_ops.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include "firmware/math/q16.hpp"

namespace raw = mht::q16_raw;
using mht::Q16;

// Constant evaluation takes the portable path on every build.
static_assert(raw::add(INT32_MAX, 1) == INT32_MAX, "add saturates high");
static_assert(raw::add(INT32_MIN, -1) == INT32_MIN, "add saturates low");
static_assert(raw::sub(0, INT32_MIN) == INT32_MAX, "-INT32_MIN saturates");
static_assert(raw::mul(INT32_MIN, INT32_MIN) == INT32_MAX, "(-32768)^2 saturates high");
static_assert(raw::mul(-3 * 0x8000, 1) == -1, "-1.5 LSB rounds toward +inf: -1");
static_assert((-Q16::min()).raw() == INT32_MAX, "Q16 negation saturates");

namespace {

struct Case {
    int32_t a, b, expected;
    const char* why;
};

// a * b / 2^16, rounded to nearest with ties toward +infinity, saturated.
constexpr Case kMulCases[] = {
    {0x8000, 1, 1, "+0.5 LSB rounds up"},
    {-0x8000, 1, 0, "-0.5 LSB rounds up to 0 (ties toward +inf, not away from zero)"},
    {-0x8001, 1, -1, "just below -0.5 LSB rounds down"},
    {-3 * 0x8000, 1, -1, "-1.5 LSB rounds to -1"},
    {-5 * 0x8000, 1, -2, "-2.5 LSB rounds to -2"},
    {-1, -1, 0, "tiny positive product is 0"},
    {-1, 1, 0, "tiny negative product is 0"},
    {INT32_MIN, INT32_MIN, INT32_MAX, "largest positive product saturates"},
    {INT32_MIN, INT32_MAX, INT32_MIN, "largest negative product saturates"},
    {INT32_MIN, 0x10000, INT32_MIN, "-32768 * 1 is exact at the rail"},
    {INT32_MAX, 0x10000, INT32_MAX, "max * 1 is exact at the rail"},
    {INT32_MIN, -0x10000, INT32_MAX, "-(-32768) saturates"},
    {0x00B50000, 0x00B50000, 32761 * 0x10000, "181^2 = 32761 fits exactly"},
    {0x00B60000, 0x00B60000, INT32_MAX, "182^2 = 33124 saturates"},
    {0x7FFFFFFF, 0x7FFFFFFF, INT32_MAX, "max^2 saturates"},
    {-0x10000, 0x7FFFFFFF, -0x7FFFFFFF, "-1 * max is exact"},
    {0x7FFF8000, 0x10000, 0x7FFF8000, "high word at 2^15 - 1 fits"},
    {0x40000000, 0x20000, INT32_MAX, "16384 * 2 = 2^15 just saturates (high word 2^15)"},
    {-0x40000000, 0x20000, INT32_MIN, "-16384 * 2 = -32768 exactly: the low rail, no saturation"},
};

TEST(Q16RawOps, MultiplyEdgeCasesRoundAndSaturateAsSpecified) {
    for (const Case& c : kMulCases) {
        EXPECT_EQ(raw::mul(c.a, c.b), c.expected) << c.why;
        EXPECT_EQ(raw::mul(c.b, c.a), c.expected) << c.why << " (commuted)";
        EXPECT_EQ((Q16::from_raw(c.a) * Q16::from_raw(c.b)).raw(), c.expected) << c.why;
    }
}

TEST(Q16RawOps, AddSubSaturateAtBothRails) {
    EXPECT_EQ(raw::add(INT32_MAX, INT32_MAX), INT32_MAX);
    EXPECT_EQ(raw::add(INT32_MIN, INT32_MIN), INT32_MIN);
    EXPECT_EQ(raw::add(INT32_MAX, INT32_MIN), -1);
    EXPECT_EQ(raw::add(INT32_MAX - 1, 1), INT32_MAX);
    EXPECT_EQ(raw::sub(INT32_MIN, 1), INT32_MIN);
    EXPECT_EQ(raw::sub(INT32_MAX, -1), INT32_MAX);
    EXPECT_EQ(raw::sub(-1, INT32_MAX), INT32_MIN);
    EXPECT_EQ(raw::sub(0, INT32_MIN), INT32_MAX);
    EXPECT_EQ(raw::sub(0, INT32_MAX), -INT32_MAX);
    EXPECT_EQ((-Q16::from_raw(INT32_MIN)).raw(), INT32_MAX);
}

// The run-time path (the DSP one on the M4, the portable one here) against a 64-bit
// reference over a sweep that crosses every carry of the rounding add and both rails.
TEST(Q16RawOps, MultiplyMatchesWideReferenceAcrossCarriesAndRails) {
    auto reference = [](int32_t a, int32_t b) {
        const int64_t v = (int64_t{a} * b + 0x8000) >> 16;  // arithmetic shift = floor
        return v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : static_cast<int32_t>(v));
    };
    int64_t checked = 0;
    for (int64_t a = INT32_MIN; a <= INT32_MAX; a += 65521 * 7) {
        for (int32_t b : {-0x10001, -0x10000, -0xFFFF, -3, -1, 1, 3, 0x8000, 0xFFFF, 0x10000,
                          0x10001, 0x7FFFFFFF, INT32_MIN}) {
            const auto ia = static_cast<int32_t>(a);
            ASSERT_EQ(raw::mul(ia, b), reference(ia, b)) << ia << " * " << b;
            ++checked;
        }
    }
    EXPECT_GT(checked, 60000);
}

// round_q32: a Q32.32 value to Q16, floor((v + 2^15) / 2^16) saturated, against 128-bit
// arithmetic at the rounding ties, at the edges of the word test (bits 47..63) and at the rails.
TEST(Q16RawOps, RoundQ32RoundsTiesUpAndSaturatesExactlyAtTheRails) {
    static_assert(raw::round_q32(int64_t{3} << 15) == 2, "1.5 LSB rounds up to 2");
    static_assert(raw::round_q32(-(int64_t{3} << 15)) == -1, "-1.5 LSB rounds up to -1");
    auto reference = [](int64_t v) {
        const __int128 r = (static_cast<__int128>(v) + 0x8000) >> 16;
        return r > INT32_MAX ? INT32_MAX : (r < INT32_MIN ? INT32_MIN : static_cast<int32_t>(r));
    };
    const int64_t top = int64_t{INT32_MAX} * 65536;  // the largest value that rounds to INT32_MAX
    const int64_t bottom = int64_t{INT32_MIN} * 65536;
    const int64_t edges[] = {0, 1, -1, 0x7FFF, 0x8000, -0x8000, -0x8001, top, top + 0x7FFF, top + 0x8000,
                             bottom, bottom - 0x8000, bottom - 0x8001, int64_t{1} << 47, -(int64_t{1} << 47),
                             INT64_MAX - 0x8000, INT64_MAX, INT64_MIN, INT64_MIN + 1};
    for (int64_t v : edges) EXPECT_EQ(raw::round_q32(v), reference(v)) << v;
    EXPECT_EQ(raw::round_q32(top + 0x7FFF), INT32_MAX);
    EXPECT_EQ(raw::round_q32(top + 0x8000), INT32_MAX) << "one past the top saturates";
    EXPECT_EQ(raw::round_q32(bottom - 0x8000), INT32_MIN) << "exactly the bottom rail, rounded up";
    EXPECT_EQ(raw::round_q32(bottom - 0x8001), INT32_MIN) << "below the bottom saturates";
    uint64_t x = 0x9E3779B97F4A7C15u;  // xorshift over the whole int64 range and scaled ranges
    for (int i = 0; i < 200000; ++i) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        const auto v = static_cast<int64_t>(x) >> (i % 20);
        ASSERT_EQ(raw::round_q32(v), reference(v)) << v;
    }
}

// mul_by_fraction(a, b) = a * b exactly for b in [0, 2^32]: the two halves of b's range (its
// low word read as signed or not) and the ends.
TEST(Q16RawOps, MultiplyByFractionIsExactOverTheWholeFractionRange) {
    static_assert(raw::mul_by_fraction(-3, int64_t{1} << 32) == -(int64_t{3} << 32), "b = 1");
    const int64_t fractions[] = {0, 1, 0x7FFFFFFF, 0x80000000, 0x80000001, 0xFFFFFFFF, int64_t{1} << 32, 42949673};
    const int32_t values[] = {0, 1, -1, INT32_MAX, INT32_MIN, 0x40000000, -0x40000001, 12345, -98765};
    for (int64_t b : fractions) {
        for (int32_t a : values) EXPECT_EQ(raw::mul_by_fraction(a, b), int64_t{a} * b) << a << " * " << b;
    }
}

}  // namespace
