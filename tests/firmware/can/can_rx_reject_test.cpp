// Every rejection reason: the frame yields nothing to act on, and exactly its reason's counter
// moves; the counts reach the FirmwareRxErrors report, saturated at its 10-bit fields.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "firmware/can/can_catalogue.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/can/e2e.hpp"
#include "firmware/can/message_table.hpp"
#include "firmware/robot/conventions.hpp"

namespace {

using namespace mht;
using namespace mht::can;

constexpr RxStatus kReasons[] = {RxStatus::UnknownId,      RxStatus::BadLength,
                                 RxStatus::BadCrc,         RxStatus::RepeatedCounter,
                                 RxStatus::SkippedCounter, RxStatus::OutOfRange};

// The firmware's receiver, a valid joint-angles frame for it, and a checker that a rejection
// moved exactly one counter by one.
class RxReject : public ::testing::Test {
protected:
    CanReceiver rx{node_bit(Node::FW)};
    CanTransmitter tx;
    uint32_t now = 0;

    CanFrame angles_frame(int leg = 0) {
        JointAnglesMsg m;
        m.valid[0] = m.valid[1] = m.valid[2] = true;
        m.angle[0] = Q16::from_double(0.3);
        CanFrame f;
        EXPECT_TRUE(tx.encode(m, f, leg));
        return f;
    }

    void expect_rejected(const CanFrame& f, RxStatus reason) {
        uint32_t before[kRxRejectReasonCount];
        for (int i = 0; i < kRxRejectReasonCount; ++i) before[i] = rx.errors().get(kReasons[i]);
        const RxResult r = rx.decode(f, now += 10000);
        EXPECT_EQ(r.status, reason) << rx_status_name(r.status);
        EXPECT_FALSE(r.accepted());
        JointAnglesMsg angles;
        EXPECT_FALSE(r.read(angles)) << "a rejected frame must give nothing to act on";
        for (int i = 0; i < kRxRejectReasonCount; ++i) {
            const uint32_t want = before[i] + (kReasons[i] == reason ? 1u : 0u);
            EXPECT_EQ(rx.errors().get(kReasons[i]), want) << rx_status_name(kReasons[i]);
        }
    }

    void expect_accepted(const CanFrame& f) {
        const uint32_t total = rx.errors().total();
        const RxResult r = rx.decode(f, now += 10000);
        EXPECT_EQ(r.status, RxStatus::Accepted) << rx_status_name(r.status);
        EXPECT_EQ(rx.errors().total(), total);
    }
};

TEST_F(RxReject, IdNotInTheCatalogue) {
    CanFrame f = angles_frame();
    f.id = 0x7FE;
    expect_rejected(f, RxStatus::UnknownId);
    f.id = 0x1110;  // not an 11-bit ID, though its low bits are JointAngles_FL's
    expect_rejected(f, RxStatus::UnknownId);
}

TEST_F(RxReject, IdNotAddressedToThisNode) {
    // The firmware sends voltage commands; one arriving from the bus is not for it.
    JointVoltageCmdMsg cmd;
    CanFrame f;
    ASSERT_TRUE(tx.encode(cmd, f));
    expect_rejected(f, RxStatus::UnknownId);
    CanReceiver leg_fl(node_bit(Node::LEG_FL));
    EXPECT_TRUE(leg_fl.decode(f, 0).accepted());
}

TEST_F(RxReject, WrongLengthShorterLongerAndInvalid) {
    const CanFrame good = angles_frame();
    for (uint8_t dlc : {uint8_t{0}, uint8_t{2}, uint8_t{7}, uint8_t{9}, uint8_t{15}}) {
        CanFrame f = good;
        f.dlc = dlc;
        expect_rejected(f, RxStatus::BadLength);
    }
    // A DLC-6 formation setpoint padded to 8 bytes is wrong too.
    FormationSetpointMsg sp;
    sp.range = Q16::from_double(1.0);
    CanFrame f;
    ASSERT_TRUE(tx.encode(sp, f));
    f.dlc = 8;
    expect_rejected(f, RxStatus::BadLength);
}

TEST_F(RxReject, CorruptedCrcOrPayload) {
    CanFrame f = angles_frame();
    f.data[0] ^= 0x01;
    expect_rejected(f, RxStatus::BadCrc);
    CanFrame g = angles_frame();
    g.data[5] ^= 0x40;  // a payload bit: the CRC no longer matches
    expect_rejected(g, RxStatus::BadCrc);
}

TEST_F(RxReject, AValidFrameReplayedUnderAnotherIdFailsItsCrc) {
    CanFrame f = angles_frame(static_cast<int>(Leg::FL));
    f.id = can_id::JointAngles_RR;  // same kind, same DLC, another leg
    expect_rejected(f, RxStatus::BadCrc);
    CanFrame g = angles_frame();
    g.id = can_id::JointRates_FL;
    expect_rejected(g, RxStatus::BadCrc);
}

TEST_F(RxReject, RepeatedCounterThenTheNextOneIsAccepted) {
    const CanFrame first = angles_frame();
    expect_accepted(first);
    expect_rejected(first, RxStatus::RepeatedCounter);  // the same frame again: stale
    expect_accepted(angles_frame());
}

TEST_F(RxReject, ASkippedCommandCounterIsRejectedAndResynchronises) {
    auto param_read = [this] {
        ParamReadMsg m;
        m.param_id = 3;
        CanFrame f;
        EXPECT_TRUE(tx.encode(m, f));
        return f;
    };
    expect_accepted(param_read());
    (void)param_read();  // lost on the bus
    (void)param_read();
    expect_rejected(param_read(), RxStatus::SkippedCounter);
    expect_accepted(param_read());
}

TEST_F(RxReject, LostMeasurementFramesDoNotCostTheNextOne) {
    // A measurement superseded by the next: after 1..14 lost frames the next is taken.
    for (int lost = 1; lost <= 14; ++lost) {
        expect_accepted(angles_frame());
        for (int k = 0; k < lost; ++k) (void)angles_frame();  // lost on the bus
        expect_accepted(angles_frame());
    }
    // 15 lost: the counter is back where it was, which reads as a frozen sender.
    expect_accepted(angles_frame());
    for (int k = 0; k < 15; ++k) (void)angles_frame();
    expect_rejected(angles_frame(), RxStatus::RepeatedCounter);
    expect_accepted(angles_frame());
}

TEST_F(RxReject, OutOfRangeValueInAnOtherwiseValidFrame) {
    CanFrame f = angles_frame();
    // angle_hip raw 31417 (3.1417 rad) is above the catalogue's max 3.1416.
    const uint16_t raw = 31417;
    f.data[2] = static_cast<uint8_t>(raw & 0xFF);
    f.data[3] = static_cast<uint8_t>(raw >> 8);
    f.data[0] = e2e_crc(f);
    expect_rejected(f, RxStatus::OutOfRange);
    // The counter of that frame was genuine, so the sequence goes on from it.
    expect_accepted(angles_frame());
}

TEST_F(RxReject, ModeRequestOutsideTheEnum) {
    for (uint8_t value : {uint8_t{0}, uint8_t{5}, uint8_t{255}}) {  // 0 = None is never sent
        ModeRequestMsg m;
        m.mode = ModeRequest::Idle;
        CanFrame f;
        ASSERT_TRUE(tx.encode(m, f));
        f.data[2] = value;
        f.data[0] = e2e_crc(f);
        expect_rejected(f, RxStatus::OutOfRange);
    }
}

TEST_F(RxReject, UnprotectedStatusFramesAreRangeCheckedToo) {
    CanReceiver console(node_bit(Node::OPERATOR));
    FirmwareStatusMsg s;
    CanFrame f;
    ASSERT_TRUE(tx.encode(s, f));
    f.data[0] = 0x07;  // mode 7 does not exist
    EXPECT_EQ(console.decode(f, 0).status, RxStatus::OutOfRange);
    EXPECT_EQ(console.errors().get(RxStatus::OutOfRange), 1u);
}

TEST_F(RxReject, ReportFieldsFollowRxStatusOrderAndNames) {
    const MessageSpec& m = kMessages[message_index(Kind::FirmwareRxErrors)];
    ASSERT_EQ(m.signal_count, kRxRejectReasonCount);
    for (int i = 0; i < kRxRejectReasonCount; ++i) {
        EXPECT_STREQ(kSignals[m.first_signal + i].name, rx_status_name(kReasons[i]));
    }
}

TEST_F(RxReject, CountsReachTheStatusReportAndSaturateAtItsFields) {
    CanFrame unknown = angles_frame();
    unknown.id = 0x555;
    for (int i = 0; i < 1100; ++i) (void)rx.decode(unknown, now += 10);
    CanFrame bad_len = angles_frame();
    bad_len.dlc = 4;
    for (int i = 0; i < 3; ++i) (void)rx.decode(bad_len, now += 10);
    CanFrame bad_crc = angles_frame();
    bad_crc.data[0] ^= 0xFF;
    for (int i = 0; i < 2; ++i) (void)rx.decode(bad_crc, now += 10);
    EXPECT_EQ(rx.errors().get(RxStatus::UnknownId), 1100u);
    EXPECT_EQ(rx.errors().total(), 1105u);

    const FirmwareRxErrorsMsg report = rx.errors().report();
    EXPECT_EQ(report.unknown_id, 1023);  // 10-bit field, saturated, not wrapped to 76
    EXPECT_EQ(report.bad_length, 3);
    EXPECT_EQ(report.bad_crc, 2);
    EXPECT_EQ(report.repeated_counter, 0);
    EXPECT_EQ(report.skipped_counter, 0);
    EXPECT_EQ(report.out_of_range, 0);

    // And through the bus to the console.
    CanFrame f;
    ASSERT_TRUE(tx.encode(report, f));
    CanReceiver console(node_bit(Node::OPERATOR));
    FirmwareRxErrorsMsg seen;
    ASSERT_TRUE(console.decode(f, 0).read(seen));
    EXPECT_EQ(seen.unknown_id, 1023);
    EXPECT_EQ(seen.bad_length, 3);
    EXPECT_EQ(seen.bad_crc, 2);
}

}  // namespace
