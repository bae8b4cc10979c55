// E2E protection: CRC-8/SAE-J1850 against its published check value and an independent
// long-division implementation, the data ID folded in, and the alive-counter rule.
#include "firmware/can/e2e.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "firmware/can/can_catalogue.hpp"

namespace {

using namespace mht::can;

// Reference CRC: the message as a polynomial over GF(2), times x^8, modulo x^8 + 0x1D, by
// long division one bit at a time. For a non-reflected 8-bit CRC an initial value I is the
// same as XORing I into the first byte.
uint8_t reference_crc8(std::vector<uint8_t> bytes) {
    if (bytes.empty()) return 0xFF ^ 0xFF;  // init then final XOR, nothing in between
    bytes[0] ^= 0xFF;
    uint32_t remainder = 0;
    for (uint8_t b : bytes) {
        for (int bit = 7; bit >= 0; --bit) {
            remainder = (remainder << 1) | ((b >> bit) & 1u);
            if (remainder & 0x100u) remainder ^= 0x11Du;
        }
    }
    for (int i = 0; i < 8; ++i) {  // the x^8 factor: eight zero bits
        remainder <<= 1;
        if (remainder & 0x100u) remainder ^= 0x11Du;
    }
    return static_cast<uint8_t>(remainder ^ 0xFF);
}

TEST(Crc8SaeJ1850, PublishedCheckValue) {
    const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    EXPECT_EQ(crc8_sae_j1850(text, 9), 0x4B);
    EXPECT_EQ(reference_crc8({text, text + 9}), 0x4B);
}

TEST(Crc8SaeJ1850, MatchesLongDivisionOnRandomMessages) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 20000; ++trial) {
        std::vector<uint8_t> msg(rng() % 11);
        for (auto& b : msg) b = static_cast<uint8_t>(rng());
        ASSERT_EQ(crc8_sae_j1850(msg.data(), static_cast<int>(msg.size())), reference_crc8(msg));
    }
}

CanFrame sample_frame(uint32_t id, uint8_t dlc, uint32_t seed) {
    CanFrame f;
    f.id = id;
    f.dlc = dlc;
    std::mt19937 rng(seed);
    for (int i = 0; i < dlc; ++i) f.data[i] = static_cast<uint8_t>(rng());
    return f;
}

TEST(E2ECrc, CoversTheCanIdThenBytesOneToDlc) {
    const CanFrame f = sample_frame(0x123, 8, 1);
    std::vector<uint8_t> covered = {0x23, 0x01};
    covered.insert(covered.end(), f.data + 1, f.data + 8);
    EXPECT_EQ(e2e_crc(f), reference_crc8(covered));
}

// A frame whose CRC is right under one catalogue ID fails under every other one. (Over all
// 11-bit IDs that cannot hold for a one-byte CRC: two IDs whose XOR is a multiple of the
// polynomial collide. It does hold for the catalogue's IDs, and for any two IDs with the same
// high byte, which is why IDs of one kind of message are neighbours.)
TEST(E2ECrc, AFrameProtectedUnderOneCatalogueIdFailsUnderEveryOther) {
    for (int a = 0; a < kMessageCount; ++a) {
        if (!kMessages[a].e2e) continue;
        for (uint32_t seed = 0; seed < 50; ++seed) {
            CanFrame f = sample_frame(kMessages[a].can_id, kMessages[a].dlc, seed);
            e2e_protect(f, static_cast<uint8_t>(seed));
            ASSERT_EQ(f.data[0], e2e_crc(f));
            for (int b = 0; b < kMessageCount; ++b) {
                if (b == a) continue;
                CanFrame moved = f;
                moved.id = kMessages[b].can_id;
                ASSERT_NE(e2e_crc(moved), f.data[0])
                    << kMessages[a].name << " as " << kMessages[b].name;
            }
            for (uint32_t lo = 0; lo < 256; ++lo) {
                CanFrame moved = f;
                moved.id = (f.id & 0x700u) | lo;
                if (moved.id == f.id) continue;
                ASSERT_NE(e2e_crc(moved), f.data[0]) << kMessages[a].name << " as " << moved.id;
            }
        }
    }
}

TEST(E2ECrc, DetectsEverySingleAndDoubleBitErrorInAnEightByteFrame) {
    CanFrame f = sample_frame(0x110, 8, 9);
    e2e_protect(f, 3);
    for (int i = 8; i < 64; ++i) {  // the covered bits: 1..7 bytes, counter included
        for (int j = i; j < 64; ++j) {
            CanFrame bad = f;
            bad.data[i / 8] ^= static_cast<uint8_t>(1u << (i % 8));
            if (j != i) bad.data[j / 8] ^= static_cast<uint8_t>(1u << (j % 8));
            ASSERT_NE(e2e_crc(bad), f.data[0]) << "bits " << i << ", " << j;
        }
    }
}

TEST(E2EProtect, WritesTheCounterNibbleAndKeepsTheHighNibble) {
    CanFrame f = sample_frame(0x310, 6, 4);
    f.data[1] = 0xA0;
    e2e_protect(f, 0x1B);  // only the low 4 bits count
    EXPECT_EQ(f.data[1], 0xAB);
    EXPECT_EQ(e2e_counter(f), 0x0B);
    EXPECT_EQ(f.data[0], e2e_crc(f));
}

TEST(AliveCounter, AcceptsPlusOneAcrossTheWrapFromFifteenToZero) {
    AliveCounterCheck c;
    uint32_t t = 1000;
    for (int i = 0; i < 40; ++i, t += 10000) {
        ASSERT_EQ(c.check(static_cast<uint8_t>((7 + i) % 16), t), CounterVerdict::Accepted) << i;
    }
}

TEST(AliveCounter, FirstFrameIsAcceptedWhateverItsCounter) {
    for (uint8_t start = 0; start < 16; ++start) {
        AliveCounterCheck c;
        EXPECT_EQ(c.check(start, 12345), CounterVerdict::Accepted);
        EXPECT_EQ(c.check(static_cast<uint8_t>((start + 1) % 16), 22345), CounterVerdict::Accepted);
    }
}

TEST(AliveCounter, RepeatedIsRejectedAndSoIsEveryJumpOtherThanOne) {
    for (uint8_t delta = 0; delta < 16; ++delta) {
        AliveCounterCheck c;
        ASSERT_EQ(c.check(4, 0), CounterVerdict::Accepted);
        const CounterVerdict v = c.check(static_cast<uint8_t>((4 + delta) % 16), 10000);
        if (delta == 1) {
            EXPECT_EQ(v, CounterVerdict::Accepted);
        } else if (delta == 0) {
            EXPECT_EQ(v, CounterVerdict::Repeated);
        } else {
            EXPECT_EQ(v, CounterVerdict::Skipped) << int(delta);
        }
    }
}

TEST(AliveCounter, ASkipResynchronisesSoTheNextFrameIsAccepted) {
    AliveCounterCheck c;
    ASSERT_EQ(c.check(0, 0), CounterVerdict::Accepted);
    ASSERT_EQ(c.check(1, 10000), CounterVerdict::Accepted);
    EXPECT_EQ(c.check(5, 20000), CounterVerdict::Skipped);  // frames 2..4 lost
    EXPECT_EQ(c.check(6, 30000), CounterVerdict::Accepted);
    EXPECT_EQ(c.check(6, 40000), CounterVerdict::Repeated);
    EXPECT_EQ(c.check(7, 50000), CounterVerdict::Accepted);
}

TEST(AliveCounter, AfterOneSecondOfSilenceAnyCounterIsAccepted) {
    AliveCounterCheck c;
    ASSERT_EQ(c.check(9, 0), CounterVerdict::Accepted);
    EXPECT_EQ(c.check(9, AliveCounterCheck::kResyncTimeoutUs - 1), CounterVerdict::Repeated);
    // That repeat was CRC-valid, so the silence is counted from it.
    const uint32_t t = 2 * AliveCounterCheck::kResyncTimeoutUs - 1;
    EXPECT_EQ(c.check(9, t), CounterVerdict::Accepted);  // a rebooted sender, same counter
    EXPECT_EQ(c.check(10, t + 10000), CounterVerdict::Accepted);
}

TEST(AliveCounter, ASenderStuckRepeatingOneFrameStaysRejected) {
    AliveCounterCheck c;
    ASSERT_EQ(c.check(3, 0), CounterVerdict::Accepted);
    for (uint32_t t = 10000; t < 10000000; t += 10000) {
        ASSERT_EQ(c.check(3, t), CounterVerdict::Repeated) << t;
    }
}

TEST(AliveCounter, TheMicrosecondClockWrapDoesNotLookLikeSilence) {
    AliveCounterCheck c;
    const uint32_t t0 = UINT32_MAX - 5000;
    ASSERT_EQ(c.check(0, t0), CounterVerdict::Accepted);
    EXPECT_EQ(c.check(0, t0 + 10000u), CounterVerdict::Repeated);  // wrapped to 4999
    EXPECT_EQ(c.check(1, t0 + 20000u), CounterVerdict::Accepted);
}

}  // namespace
