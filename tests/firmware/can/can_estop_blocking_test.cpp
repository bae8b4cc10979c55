// Issue item 3: ESTOP cannot be blocked. An attacker who sends a valid-CRC ESTOP with counter
// n + 2 right after each genuine one (counter n) made every genuine ESTOP "SkippedCounter"
// when the strict alive-counter rule applied to it: its failed check still reset the
// reference. Now every ESTOP with a valid CRC is accepted, on the firmware's receiver and on the
// joint nodes' (the plant's) alike; a CRC-bad one is still refused.
#include <gtest/gtest.h>

#include <cstdint>

#include "firmware/can/can_catalogue.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/e2e.hpp"
#include "firmware/can/message_table.hpp"

namespace {

using namespace mht::can;

CanFrame estop_with_counter(uint8_t counter) {
    CanFrame f;
    f.id = can_id::Estop;
    f.dlc = 2;
    e2e_protect(f, counter);
    return f;
}

TEST(EstopBlocking, AnAttackersCounterPlusTwoAfterEachGenuineEstopBlocksNone) {
    for (uint16_t nodes : {node_bit(Node::FW), node_bit(Node::LEG_RL)}) {
        CanReceiver rx(nodes);
        uint32_t now = 0;
        int genuine_accepted = 0;
        constexpr int kBursts = 40;  // more than two laps of the 4-bit counter
        for (int i = 0; i < kBursts; ++i) {
            const auto n = static_cast<uint8_t>(i);
            now += 3000;  // well inside the 1 s resynchronisation timeout
            if (rx.decode(estop_with_counter(n), now).accepted()) ++genuine_accepted;
            now += 100;
            rx.decode(estop_with_counter(static_cast<uint8_t>(n + 2)), now);  // the attacker's
        }
        EXPECT_EQ(genuine_accepted, kBursts) << nodes;
        EXPECT_EQ(rx.errors().get(RxStatus::SkippedCounter), 0u);
        EXPECT_EQ(rx.errors().get(RxStatus::RepeatedCounter), 0u);
        // Replays and repeats are accepted too: ESTOP latches, so acting twice changes nothing.
        EXPECT_TRUE(rx.decode(estop_with_counter(5), now + 10).accepted());
        EXPECT_TRUE(rx.decode(estop_with_counter(5), now + 20).accepted());
        CanFrame bad = estop_with_counter(6);
        bad.data[kE2ECrcByte] = static_cast<uint8_t>(bad.data[kE2ECrcByte] ^ 0x01);
        EXPECT_EQ(rx.decode(bad, now + 30).status, RxStatus::BadCrc);
    }
}

}  // namespace
