// The catalogue's rules, checked on the generated tables: priorities (ESTOP lowest ID, then
// actuation, measurement, operator, reports), E2E on everything the firmware acts on, signals
// inside their frames without overlap, per-leg frames in leg order, and the watchdog feeders.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <set>
#include <string>

#include "firmware/can/can_catalogue.hpp"
#include "firmware/can/e2e.hpp"
#include "firmware/can/message_table.hpp"
#include "firmware/robot/conventions.hpp"

namespace {

using namespace mht;
using namespace mht::can;

TEST(CanCatalogue, EstopHasTheLowestIdOfAll) {
    const MessageSpec& estop = kMessages[message_index(Kind::Estop)];
    EXPECT_EQ(estop.message_class, MessageClass::Safety);
    for (int i = 0; i < kMessageCount; ++i) {
        if (kind_of(kMessages[i]) != Kind::Estop) EXPECT_GT(kMessages[i].can_id, estop.can_id);
    }
}

TEST(CanCatalogue, IdsAreUniqueElevenBitAndPrioritisedByClass) {
    for (int i = 0; i < kMessageCount; ++i) {
        EXPECT_LE(kMessages[i].can_id, kMaxStandardId) << kMessages[i].name;
        if (i == 0) continue;
        EXPECT_LT(kMessages[i - 1].can_id, kMessages[i].can_id) << "sorted, unique";
        EXPECT_LE(kMessages[i - 1].message_class, kMessages[i].message_class)
            << kMessages[i - 1].name << " outranks " << kMessages[i].name;
    }
    // Within actuation, commands to the joints win over the joints' feedback.
    EXPECT_LT(kMessages[message_index(Kind::JointVoltageCmd, 3)].can_id,
              kMessages[message_index(Kind::JointAngles, 0)].can_id);
}

TEST(CanCatalogue, EverythingTheFirmwareActsOnAndEveryActuatorCommandIsProtected) {
    for (int i = 0; i < kMessageCount; ++i) {
        const MessageSpec& m = kMessages[i];
        const bool to_firmware = (m.receivers & node_bit(Node::FW)) != 0;
        const bool command = m.message_class != MessageClass::Report;
        // AuthTag, AuthTagExt and KeyProvision carry their own check in all 8 bytes: the MAC
        // over the command and a fresh counter, the key's fingerprint (firmware/security/README.md).
        // AuthChallenge is a random nonce: every value is valid, and the firmware only answers it.
        // JointVoltageCmd, LeaderMeasurement and FreshnessSync carry a 24-bit MAC in bits
        // 0..23 in place of E2E (firmware/security/frame_mac.hpp), the first two then their
        // 4-bit freshness in bits 24..27.
        const bool in_frame_mac = kind_of(m) == Kind::JointVoltageCmd || kind_of(m) == Kind::LeaderMeasurement ||
                                  kind_of(m) == Kind::FreshnessSync;
        const bool own_check = kind_of(m) == Kind::AuthTag || kind_of(m) == Kind::AuthTagExt ||
                               kind_of(m) == Kind::AuthChallenge || kind_of(m) == Kind::KeyProvision ||
                               in_frame_mac;
        if (own_check) EXPECT_EQ(m.dlc, 8) << m.name;
        if (in_frame_mac) {
            const SignalSpec& mac = kSignals[m.first_signal];
            EXPECT_EQ(mac.start_bit, 0) << m.name;
            EXPECT_EQ(mac.length, 24) << m.name;
            EXPECT_FALSE(m.e2e) << m.name;
            if (kind_of(m) != Kind::FreshnessSync) {
                const SignalSpec& fv = kSignals[m.first_signal + 1];
                EXPECT_EQ(fv.start_bit, 24) << m.name;
                EXPECT_EQ(fv.length, 4) << m.name;
            }
        }
        if ((to_firmware || command) && !own_check) EXPECT_TRUE(m.e2e) << m.name;
        if (m.e2e) EXPECT_GE(m.dlc, kE2EMinDlc) << m.name;
    }
}

TEST(CanCatalogue, SignalsLieInsideTheirFrameAndNeverOverlap) {
    for (int i = 0; i < kMessageCount; ++i) {
        const MessageSpec& m = kMessages[i];
        ASSERT_LE(m.dlc, kMaxDlc);
        uint64_t used = m.e2e ? 0xFFFu : 0u;  // CRC byte and counter nibble
        for (int s = 0; s < m.signal_count; ++s) {
            const SignalSpec& sig = kSignals[m.first_signal + s];
            ASSERT_GE(sig.length, 1);
            ASSERT_LE(sig.length, 32);
            EXPECT_LE(sig.start_bit + sig.length, 8 * m.dlc) << m.name << "." << sig.name;
            const uint64_t bits = ((uint64_t{1} << sig.length) - 1) << sig.start_bit;
            EXPECT_EQ(used & bits, 0u) << m.name << "." << sig.name << " overlaps";
            used |= bits;
            EXPECT_GT(std::strlen(sig.unit), 0u) << m.name << "." << sig.name << " has no unit";
            EXPECT_LE(sig.raw_min, sig.raw_max);
            if (sig.type == SignalType::Q16) {
                EXPECT_GT(sig.decode_mul, 0) << "every physical signal has a scale";
                EXPECT_LT(sig.decode_mul, 1 << 30);
                EXPECT_LT(sig.encode_mul, 1 << 30);
            }
        }
    }
}

TEST(CanCatalogue, PerLegFramesFollowTheLegOrderAtConsecutiveIds) {
    for (Kind kind : {Kind::JointVoltageCmd, Kind::JointAngles, Kind::JointRates}) {
        ASSERT_EQ(kKindInstanceCount[static_cast<int>(kind)], kLegCount);
        const char* suffix[kLegCount] = {"_FL", "_FR", "_RL", "_RR"};
        for (int leg = 0; leg < kLegCount; ++leg) {
            const MessageSpec& m = kMessages[message_index(kind, leg)];
            EXPECT_EQ(m.instance, leg);
            EXPECT_EQ(m.can_id, kMessages[message_index(kind, 0)].can_id + leg);
            const std::string name = m.name;
            EXPECT_EQ(name.substr(name.size() - 3), suffix[leg]);
            const int leg_node = static_cast<int>(Node::LEG_FL) + leg;
            const bool leg_talks = m.sender == leg_node;
            const bool leg_listens = (m.receivers & (1u << leg_node)) != 0;
            EXPECT_TRUE(leg_talks || leg_listens) << name;
        }
    }
    EXPECT_EQ(message_index(Kind::JointAngles, kLegCount), -1);
}

TEST(CanCatalogue, OnlySetpointsAndTheHeartbeatFeedTheWatchdog) {
    std::set<Kind> feeders;
    for (int i = 0; i < kMessageCount; ++i) {
        if (kMessages[i].feeds_watchdog) feeders.insert(kind_of(kMessages[i]));
    }
    EXPECT_EQ(feeders, (std::set<Kind>{Kind::OperatorHeartbeat, Kind::FormationSetpoint,
                                       Kind::PostureSetpoint}));
}

TEST(CanCatalogue, FindMessageFindsEveryIdAndNothingElse) {
    int found = 0;
    for (uint32_t id = 0; id <= kMaxStandardId + 10; ++id) {
        const int i = find_message(id);
        if (i < 0) continue;
        ++found;
        EXPECT_EQ(kMessages[i].can_id, id);
    }
    EXPECT_EQ(found, kMessageCount);
}

}  // namespace
