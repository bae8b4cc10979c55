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

}  // namespace
