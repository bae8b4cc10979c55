// The command watchdog: 0.5 s by default, fed only by accepted setpoint and heartbeat frames,
// latched once expired, immune to the microsecond clock's wrap.
#include "firmware/can/command_watchdog.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include "firmware/can/can_receiver.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/can/message_table.hpp"

namespace {

using namespace mht;
using namespace mht::can;

TEST(CommandWatchdog, DefaultsToHalfASecondAndReportsItsFaultCode) {
    CommandWatchdog w;
    EXPECT_EQ(w.timeout_us(), 500000u);
    EXPECT_EQ(CommandWatchdog::kFaultCode, 0x0500);
    EXPECT_EQ(fault_family(CommandWatchdog::kFaultCode), FaultFamily::CommandWatchdog);
}

TEST(CommandWatchdog, ExpiredBeforeTheFirstCommand) {
    CommandWatchdog w;
    EXPECT_TRUE(w.expired(0));
    EXPECT_TRUE(w.expired(123456));
    EXPECT_EQ(w.age_us(123456), UINT32_MAX);
}

TEST(CommandWatchdog, ExpiresExactlyAtTheTimeout) {
    CommandWatchdog w;
    const uint32_t t0 = 7000000;
    w.feed(t0);
    EXPECT_FALSE(w.expired(t0));
    EXPECT_EQ(w.age_us(t0 + 250000), 250000u);
    EXPECT_FALSE(w.expired(t0 + 499999));
    EXPECT_TRUE(w.expired(t0 + 500000));
    EXPECT_EQ(w.age_us(t0 + 500000), UINT32_MAX);
    w.feed(t0 + 600000);
    EXPECT_FALSE(w.expired(t0 + 600001));
}

TEST(CommandWatchdog, StaysExpiredWhenTheClockWrapsAround) {
    CommandWatchdog w;
    w.feed(1000);
    ASSERT_TRUE(w.expired(600000));
    // 2^32 us later the raw difference is small again; the latch keeps it expired.
    EXPECT_TRUE(w.expired(1000 + 100));
}

TEST(CommandWatchdog, AgesCorrectlyAcrossTheClockWrap) {
    CommandWatchdog w;
    const uint32_t t0 = UINT32_MAX - 100000;
    w.feed(t0);
    EXPECT_FALSE(w.expired(t0 + 399999u));
    EXPECT_EQ(w.age_us(t0 + 399999u), 399999u);
    EXPECT_TRUE(w.expired(t0 + 500000u));
}

TEST(CommandWatchdog, ACustomTimeout) {
    CommandWatchdog w(200000);
    w.feed(0);
    EXPECT_FALSE(w.expired(199999));
    EXPECT_TRUE(w.expired(200000));
}

// Frames over the codec: which ones feed it.
class WatchdogFeeding : public ::testing::Test {
protected:
    CanTransmitter tx;
    CanReceiver rx{node_bit(Node::FW)};
    CommandWatchdog w;

    template <class T>
    RxResult deliver(const T& msg, uint32_t now, int instance = 0) {
        CanFrame f;
        EXPECT_TRUE(tx.encode(msg, f, instance));
        return rx.decode(f, now);
    }
};

TEST_F(WatchdogFeeding, HeartbeatAndSetpointsFeedIt) {
    FormationSetpointMsg formation;
    formation.range = Q16::from_double(1.0);
    PostureSetpointMsg posture;
    posture.height = Q16::from_double(0.409);
    EXPECT_TRUE(w.feed_if_command(deliver(OperatorHeartbeatMsg{}, 100), 100));
    EXPECT_FALSE(w.expired(100));
    EXPECT_TRUE(w.feed_if_command(deliver(formation, 400000), 400000));
    EXPECT_FALSE(w.expired(800000));
    EXPECT_TRUE(w.feed_if_command(deliver(posture, 800000), 800000));
    EXPECT_FALSE(w.expired(1299999));
    EXPECT_TRUE(w.expired(1300000));
}

TEST_F(WatchdogFeeding, NoOtherFrameFeedsIt) {
    uint32_t now = 0;
    JointAnglesMsg angles;
    ImuGyroMsg gyro;
    LeaderMeasurementMsg leader;
    leader.range = Q16::from_double(2.0);
    ModeRequestMsg mode;
    mode.mode = ModeRequest::Follow;
    ParamWriteMsg param;
    for (int i = 0; i < 10; ++i) {
        now += 10000;
        EXPECT_FALSE(w.feed_if_command(deliver(angles, now), now));
        EXPECT_FALSE(w.feed_if_command(deliver(gyro, now), now));
        EXPECT_FALSE(w.feed_if_command(deliver(leader, now), now));
        EXPECT_FALSE(w.feed_if_command(deliver(mode, now), now));
        EXPECT_FALSE(w.feed_if_command(deliver(param, now), now));
        EXPECT_FALSE(w.feed_if_command(deliver(EstopMsg{}, now), now));
    }
    EXPECT_TRUE(w.expired(now));
}

TEST_F(WatchdogFeeding, ARejectedHeartbeatDoesNotFeedIt) {
    CanFrame f;
    ASSERT_TRUE(tx.encode(OperatorHeartbeatMsg{}, f));
    f.data[0] ^= 0x5A;  // bad CRC
    const RxResult corrupted = rx.decode(f, 1000);
    ASSERT_EQ(corrupted.status, RxStatus::BadCrc);
    EXPECT_FALSE(w.feed_if_command(corrupted, 1000));
    ASSERT_TRUE(tx.encode(OperatorHeartbeatMsg{}, f));
    ASSERT_TRUE(rx.decode(f, 2000).accepted());
    const RxResult replay = rx.decode(f, 3000);  // the same frame again
    ASSERT_EQ(replay.status, RxStatus::RepeatedCounter);
    EXPECT_FALSE(w.feed_if_command(replay, 3000));
}

// Heartbeats at 10 Hz keep it alive while joint feedback keeps flowing at 100 Hz; when the
// heartbeats stop, it expires on the first 10 ms tick at least 0.5 s after the last one.
TEST_F(WatchdogFeeding, HeartbeatLossExpiresHalfASecondLater) {
    uint32_t last_heartbeat = 0;
    uint32_t expired_at = 0;
    for (uint32_t now = 0; now <= 5000000; now += 10000) {
        const bool operator_alive = now < 3000000;
        if (operator_alive && now % 100000 == 0) {
            ASSERT_TRUE(w.feed_if_command(deliver(OperatorHeartbeatMsg{}, now), now));
            last_heartbeat = now;
        }
        (void)w.feed_if_command(deliver(JointAnglesMsg{}, now), now);
        if (w.expired(now)) {
            ASSERT_GT(now, 0u) << "fed at t = 0";
            expired_at = now;
            break;
        }
    }
    EXPECT_EQ(last_heartbeat, 2900000u);
    EXPECT_EQ(expired_at, last_heartbeat + 500000u);
}

}  // namespace
