// Bus load of every periodic frame at its default rate, with worst-case bit stuffing, must stay
// at or below 40% of the 1 Mbit/s bus. Prints frames/s and load per message.
//
// Worst-case length of a classic CAN frame with an 11-bit ID and s data bytes (Davis, Burns,
// Bril, Lukkien, "Controller Area Network (CAN) schedulability analysis", 2007):
//   bits = 8s + 47 + floor((34 + 8s - 1) / 4)
// 47 = 34 stuffable bits (SOF, ID, RTR, IDE, r0, DLC, CRC-15) + 13 that are not (CRC delimiter,
// ACK slot and delimiter, 7-bit EOF, 3-bit interframe space); one stuff bit per 4 stuffable bits
// after the first is the worst case.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "firmware/can/can_catalogue.hpp"
#include "firmware/can/message_table.hpp"
#include "firmware/robot/robot_model.hpp"

namespace {

using namespace mht;
using namespace mht::can;

constexpr double kMaxLoad = 0.40;
// Event frames are not in the periodic budget; this is the rate the margin check assumes for
// each of them at once (a console sending parameters, modes and stops as fast as a person can).
constexpr double kAssumedEventRateHz = 10.0;

int worst_case_bits(int dlc) { return 8 * dlc + 47 + (34 + 8 * dlc - 1) / 4; }

TEST(CanBusLoad, WorstCaseFrameLengthsMatchTheTextbook) {
    EXPECT_EQ(worst_case_bits(0), 55);
    EXPECT_EQ(worst_case_bits(1), 65);
    EXPECT_EQ(worst_case_bits(8), 135);  // the 135-bit maximum of an 8-byte standard frame
}

TEST(CanBusLoad, PeriodicFramesAtDefaultRatesStayUnderFortyPercent) {
    double periodic_bits_per_s = 0;
    double event_bits_per_s = 0;
    double frames_per_s = 0;
    std::printf("%-6s %-22s %3s %8s %9s %5s %8s\n", "ID", "message", "DLC", "period", "frames/s",
                "bits", "load");
    // Every authenticated command is followed by one AuthTag (an event frame in the
    // catalogue): its periodic rate is the sum of the periodic authenticated commands' rates.
    double tag_rate = 0;
    for (int i = 0; i < kMessageCount; ++i) {
        if (kMessages[i].authenticated && kMessages[i].period_ms != 0) tag_rate += 1000.0 / kMessages[i].period_ms;
    }
    for (int i = 0; i < kMessageCount; ++i) {
        const MessageSpec& m = kMessages[i];
        const int bits = worst_case_bits(m.dlc);
        if (m.can_id == kMessages[message_index(Kind::AuthTag)].can_id) {
            periodic_bits_per_s += bits * tag_rate;
            frames_per_s += tag_rate;
            std::printf("0x%03X  %-22s %3d %8s %9.1f %5d %7.2f%%\n", m.can_id, m.name, m.dlc, "per cmd",
                        tag_rate, bits, 100.0 * bits * tag_rate / kBitrate);
            // ... plus one per authenticated event frame, at the assumed event rate.
            for (int j = 0; j < kMessageCount; ++j) {
                if (kMessages[j].authenticated && kMessages[j].period_ms == 0) event_bits_per_s += bits * kAssumedEventRateHz;
            }
            continue;
        }
        if (m.period_ms == 0) {
            event_bits_per_s += bits * kAssumedEventRateHz;
            std::printf("0x%03X  %-22s %3d %8s %9s %5d %8s\n", m.can_id, m.name, m.dlc, "event",
                        "-", bits, "-");
            continue;
        }
        const double rate = 1000.0 / m.period_ms;
        const double load = bits * rate / kBitrate;
        periodic_bits_per_s += bits * rate;
        frames_per_s += rate;
        std::printf("0x%03X  %-22s %3d %5u ms %9.1f %5d %7.2f%%\n", m.can_id, m.name, m.dlc,
                    m.period_ms, rate, bits, 100.0 * load);
    }
    const double periodic = periodic_bits_per_s / kBitrate;
    const double with_events = (periodic_bits_per_s + event_bits_per_s) / kBitrate;
    std::printf("periodic total: %.1f frames/s, %.0f bit/s, %.2f%% of %u bit/s\n", frames_per_s,
                periodic_bits_per_s, 100.0 * periodic, kBitrate);
    std::printf("with every event frame at %.0f Hz as well: %.2f%%\n", kAssumedEventRateHz,
                100.0 * with_events);
    EXPECT_EQ(kBitrate, 1000000u);
    EXPECT_LE(periodic, kMaxLoad);
    EXPECT_LE(with_events, kMaxLoad);
    EXPECT_GT(periodic, 0.05) << "a load this low means the periodic frames went missing";
}

TEST(CanBusLoad, TheControlLoopFramesRunAtTheControlRate) {
    const auto control_period_ms = static_cast<unsigned>(std::lround(kControlPeriodS * 1000.0));
    for (Kind kind : {Kind::JointVoltageCmd, Kind::JointAngles, Kind::JointRates, Kind::ImuGyro,
                      Kind::ImuAccel}) {
        for (int inst = 0; inst < kKindInstanceCount[static_cast<int>(kind)]; ++inst) {
            const MessageSpec& m = kMessages[message_index(kind, inst)];
            EXPECT_EQ(m.period_ms, control_period_ms) << m.name;
        }
    }
    // The watchdog's feeders come often enough that one lost frame never trips 0.5 s.
    for (Kind kind : {Kind::OperatorHeartbeat, Kind::FormationSetpoint, Kind::PostureSetpoint}) {
        EXPECT_LE(kMessages[message_index(kind)].period_ms * 3, 500u);
    }
}

TEST(CanBusLoad, OperatorCommandsThatMoveTheRobotAreAuthenticatedAndEstopIsNot) {
    for (Kind kind : {Kind::ModeRequest, Kind::OperatorHeartbeat, Kind::FormationSetpoint,
                      Kind::PostureSetpoint, Kind::ParamWrite, Kind::ParamSave}) {
        EXPECT_TRUE(kMessages[message_index(kind)].authenticated) << kMessages[message_index(kind)].name;
    }
    int authenticated = 0;
    for (const MessageSpec& m : kMessages) authenticated += m.authenticated ? 1 : 0;
    EXPECT_EQ(authenticated, 6);
    EXPECT_FALSE(kMessages[message_index(Kind::Estop)].authenticated);
    // The tag comes after its command on a busy bus: a higher ID loses arbitration.
    for (const MessageSpec& m : kMessages) {
        if (m.authenticated) EXPECT_LT(m.can_id, kMessages[message_index(Kind::AuthTag)].can_id) << m.name;
    }
}

}  // namespace
