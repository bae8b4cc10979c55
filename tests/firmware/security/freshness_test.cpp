// The truncated-freshness rebuild rules (firmware/security/freshness.hpp) at every offset and
// across the 32-bit wrap: what a joint node and the firmware do with a frame's 4 bits.
#include <gtest/gtest.h>

#include <cstdint>

#include "firmware/security/freshness.hpp"

namespace {

using namespace mht::security;

// After `last`, the rebuilt value is the one sent whenever the sender is 1..16 ahead.
TEST(Freshness, AfterRebuildsEveryValueUpToSixteenAheadAcrossTheWrap) {
    const uint32_t lasts[] = {0u, 5u, 15u, 16u, 0x7FFFFFFFu, 0xFFFFFFF0u, 0xFFFFFFF7u, 0xFFFFFFFFu};
    for (uint32_t last : lasts) {
        for (uint32_t d = 1; d <= 16; ++d) {
            const uint32_t sent = last + d;  // wraps past 0xFFFFFFFF
            EXPECT_EQ(freshness_after(last, sent & 0xFu, 4), sent) << "last " << last << " d " << d;
            EXPECT_TRUE(freshness_newer(freshness_after(last, sent & 0xFu, 4), last));
        }
        // 17 ahead aliases to 1 ahead: a gap that long needs a FreshnessSync.
        EXPECT_EQ(freshness_after(last, (last + 17u) & 0xFu, 4), last + 1u);
        // A replay of `last` itself rebuilds 16 ahead, never to `last`.
        EXPECT_EQ(freshness_after(last, last & 0xFu, 4), last + 16u);
    }
}

TEST(Freshness, NearRebuildsEightBehindToSevenAheadAcrossTheWrap) {
    const uint32_t refs[] = {0u, 3u, 8u, 0x80000000u, 0xFFFFFFF9u, 0xFFFFFFFFu};
    for (uint32_t ref : refs) {
        for (int d = -8; d <= 7; ++d) {
            const uint32_t sent = ref + static_cast<uint32_t>(d);
            EXPECT_EQ(freshness_near(ref, sent & 0xFu, 4), sent) << "ref " << ref << " d " << d;
        }
        // 9 behind looks 7 ahead (and then fails its MAC): never 9 behind.
        EXPECT_EQ(freshness_near(ref, (ref - 9u) & 0xFu, 4), ref + 7u);
    }
    // The 8-bit epoch rule of FreshnessSync: nearest to the hint.
    EXPECT_EQ(freshness_near(0x1234u, 0x30u, 8), 0x1230u);
    EXPECT_EQ(freshness_near(0x12FFu, 0x02u, 8), 0x1302u);
}

TEST(Freshness, NewerIsSerialNumberOrder) {
    EXPECT_TRUE(freshness_newer(1u, 0u));
    EXPECT_FALSE(freshness_newer(0u, 0u));
    EXPECT_FALSE(freshness_newer(0u, 1u));
    EXPECT_TRUE(freshness_newer(0u, 0xFFFFFFFFu));  // across the wrap
    EXPECT_TRUE(freshness_newer(5u, 0xFFFFFFF0u));
    EXPECT_FALSE(freshness_newer(0xFFFFFFF0u, 5u));
}

}  // namespace
