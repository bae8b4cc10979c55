// The codec round trip: every message of the catalogue, every signal at its min, its max, zero
// and random values, through CanTransmitter and CanReceiver; the typed API of every kind; and
// hand-computed frames that pin the bit layout and the scales independently of the tables.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "firmware/can/can_catalogue.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/can/message_table.hpp"
#include "firmware/can/signal_codec.hpp"
#include "firmware/robot/conventions.hpp"

namespace {

using namespace mht;
using namespace mht::can;

// Q16 LSBs per raw step of a Q16 signal (what "half a step" is measured in).
double step_lsb(const SignalSpec& s) {
    return std::ldexp(static_cast<double>(s.decode_mul), -s.decode_shift);
}

// The Q16 value of a raw value, computed in double: raw * step, rounded.
int32_t q16_of_raw(const SignalSpec& s, int64_t raw) {
    return static_cast<int32_t>(std::llround(static_cast<double>(raw) * step_lsb(s)) +
                                s.offset_q16);
}

int32_t lowest_value(const SignalSpec& s) {
    return s.type == SignalType::Q16 ? q16_of_raw(s, s.raw_min) : s.raw_min;
}
int32_t highest_value(const SignalSpec& s) {
    return s.type == SignalType::Q16 ? q16_of_raw(s, s.raw_max) : s.raw_max;
}

int32_t random_value(const SignalSpec& s, std::mt19937& rng) {
    // Any Q16 value in range, on the raw grid or not, so rounding is exercised.
    std::uniform_int_distribution<int64_t> pick(lowest_value(s), highest_value(s));
    return static_cast<int32_t>(pick(rng));
}

// Tolerance: half a raw step plus one Q16 LSB of arithmetic rounding; integers are exact.
void expect_close(const SignalSpec& s, int32_t sent, int32_t got, const char* what) {
    if (s.type != SignalType::Q16) {
        EXPECT_EQ(got, sent) << what << "." << s.name;
        return;
    }
    const double err = std::fabs(static_cast<double>(got) - static_cast<double>(sent));
    EXPECT_LE(err, step_lsb(s) / 2 + 1.0) << what << "." << s.name << " sent " << sent;
}

enum class Case { Min, Max, Zero, Random };

SignalValues values_for(const MessageSpec& m, Case c, std::mt19937& rng) {
    SignalValues v;
    for (int i = 0; i < m.signal_count; ++i) {
        const SignalSpec& s = kSignals[m.first_signal + i];
        switch (c) {
            case Case::Min:
                v.value[i] = lowest_value(s);
                break;
            case Case::Max:
                v.value[i] = highest_value(s);
                break;
            case Case::Zero:
                v.value[i] = lowest_value(s) <= 0 && highest_value(s) >= 0 ? 0 : lowest_value(s);
                break;
            case Case::Random:
                v.value[i] = random_value(s, rng);
                break;
        }
    }
    return v;
}

TEST(CanCodec, EveryMessageRoundTripsAtMinMaxZeroAndRandomValues) {
    std::mt19937 rng(11);
    CanTransmitter tx;
    CanReceiver rx(kAllNodes);
    uint32_t now = 0;
    for (int mi = 0; mi < kMessageCount; ++mi) {
        const MessageSpec& m = kMessages[mi];
        for (int trial = 0; trial < 3 + 200; ++trial) {
            const Case c = trial == 0   ? Case::Min
                           : trial == 1 ? Case::Max
                           : trial == 2 ? Case::Zero
                                        : Case::Random;
            const SignalValues sent = values_for(m, c, rng);
            CanFrame frame;
            ASSERT_TRUE(tx.encode_values(mi, sent, frame));
            EXPECT_EQ(frame.id, m.can_id);
            EXPECT_EQ(frame.dlc, m.dlc);
            const RxResult r = rx.decode(frame, now += 1000);
            ASSERT_EQ(r.status, RxStatus::Accepted) << m.name << " trial " << trial;
            EXPECT_EQ(r.message, mi);
            EXPECT_EQ(static_cast<int>(r.kind), m.kind);
            EXPECT_EQ(r.instance, m.instance);
            for (int i = 0; i < m.signal_count; ++i) {
                expect_close(kSignals[m.first_signal + i], sent.value[i], r.values.value[i],
                             m.name);
            }
        }
    }
    EXPECT_EQ(rx.errors().total(), 0u);
}

TEST(CanCodec, DecodedValuesAreTheNearestQ16ToRawTimesScale) {
    for (int si = 0; si < kSignalCount; ++si) {
        const SignalSpec& s = kSignals[si];
        if (s.type != SignalType::Q16) continue;
        for (int64_t raw :
             {int64_t{s.raw_min}, int64_t{s.raw_max}, int64_t{0}, int64_t{1}, int64_t{-1}}) {
            if (raw < s.raw_min || raw > s.raw_max) continue;
            const double exact = static_cast<double>(raw) * step_lsb(s) + s.offset_q16;
            EXPECT_LE(std::fabs(value_from_raw(s, static_cast<int32_t>(raw)) - exact), 0.5 + 1e-6)
                << s.name << " raw " << raw;
        }
    }
}

TEST(CanCodec, EncoderClampsToTheSignalRangeInsteadOfWrapping) {
    for (int si = 0; si < kSignalCount; ++si) {
        const SignalSpec& s = kSignals[si];
        EXPECT_EQ(raw_from_value(s, INT32_MAX), s.raw_max) << s.name;
        EXPECT_EQ(raw_from_value(s, INT32_MIN), s.raw_min) << s.name;
    }
    CanTransmitter tx;
    CanReceiver rx(kAllNodes);
    JointVoltageCmdMsg cmd;
    cmd.voltage[0] = Q16::from_double(100.0);
    cmd.voltage[1] = Q16::from_double(-100.0);
    cmd.voltage[2] = Q16::max();
    CanFrame f;
    ASSERT_TRUE(tx.encode(cmd, f));
    JointVoltageCmdMsg back;
    ASSERT_TRUE(rx.decode(f, 0).read(back));
    EXPECT_NEAR(back.voltage[0].to_double(), 20.47, 1e-4);
    EXPECT_NEAR(back.voltage[1].to_double(), -20.48, 1e-4);
    EXPECT_NEAR(back.voltage[2].to_double(), 20.47, 1e-4);
}

// The typed API of one kind: random in-range values through pack/unpack, encode, decode and
// read, for every instance.
template <class T>
void typed_round_trip(std::mt19937& rng, CanTransmitter& tx, CanReceiver& rx, uint32_t& now) {
    const Kind kind = KindOf<T>::value;
    const int k = static_cast<int>(kind);
    for (int inst = 0; inst < kKindInstanceCount[k]; ++inst) {
        const int mi = message_index(kind, inst);
        ASSERT_GE(mi, 0);
        const MessageSpec& m = kMessages[mi];
        const SignalValues sent = values_for(m, Case::Random, rng);
        T msg;
        unpack(sent, msg);
        CanFrame frame;
        ASSERT_TRUE(tx.encode(msg, frame, inst));
        EXPECT_EQ(frame.id, m.can_id);
        const RxResult r = rx.decode(frame, now += 1000);
        T back;
        ASSERT_TRUE(r.read(back)) << m.name;
        EXPECT_EQ(r.instance, inst);
        SignalValues got;
        pack(back, got);
        for (int i = 0; i < m.signal_count; ++i) {
            expect_close(kSignals[m.first_signal + i], sent.value[i], got.value[i], m.name);
        }
    }
    CanFrame untouched;
    EXPECT_FALSE(tx.encode(T{}, untouched, kKindInstanceCount[k])) << "instance out of range";
    EXPECT_FALSE(tx.encode(T{}, untouched, -1));
}

TEST(CanCodec, EveryKindRoundTripsThroughItsTypedStruct) {
    std::mt19937 rng(5);
    CanTransmitter tx;
    CanReceiver rx(kAllNodes);
    uint32_t now = 0;
    for (int repeat = 0; repeat < 20; ++repeat) {
#define MHT_TYPED_ROUND_TRIP(T) typed_round_trip<T>(rng, tx, rx, now);
        MHT_CAN_FOR_EACH_MSG(MHT_TYPED_ROUND_TRIP)
#undef MHT_TYPED_ROUND_TRIP
    }
    int kinds = 0;
#define MHT_COUNT_KIND(T) ++kinds;
    MHT_CAN_FOR_EACH_MSG(MHT_COUNT_KIND)
#undef MHT_COUNT_KIND
    EXPECT_EQ(kinds, kKindCount);
}

TEST(CanCodec, ReadingAsAnotherKindGivesNothing) {
    CanTransmitter tx;
    CanReceiver rx(kAllNodes);
    JointAnglesMsg angles;
    angles.angle[1] = Q16::from_double(-0.7);
    CanFrame f;
    ASSERT_TRUE(tx.encode(angles, f, 2));
    const RxResult r = rx.decode(f, 0);
    JointRatesMsg rates;
    EXPECT_FALSE(r.read(rates));
    JointAnglesMsg back;
    EXPECT_TRUE(r.read(back));
    EXPECT_EQ(f.id, can_id::JointAngles_RL);
    EXPECT_NEAR(back.angle[1].to_double(), -0.7, 0.5e-4 + 2e-5);
}

uint64_t frame_word(const CanFrame& f) {
    uint64_t w = 0;
    for (int i = 7; i >= 0; --i) w = (w << 8) | f.data[i];
    return w;
}

// Layout and scale written out by hand, independent of the tables.
TEST(CanCodecGolden, JointVoltageCommandIsTwelveBitTensOfMillivoltsAfterMacAndFreshness) {
    CanTransmitter tx;
    JointVoltageCmdMsg cmd;
    cmd.voltage[0] = Q16::from_double(1.234);  // 123 steps of 10 mV
    cmd.voltage[1] = Q16::from_double(-2.5);   // -250
    cmd.voltage[2] = Q16::from_double(12.0);   // 1200
    cmd.mac = 0x123456;
    cmd.freshness = 0xA;
    CanFrame f;
    ASSERT_TRUE(tx.encode(cmd, f, static_cast<int>(Leg::FR)));
    EXPECT_EQ(f.id, 0x101u);
    EXPECT_EQ(f.dlc, 8);
    const uint64_t expected = uint64_t{0x123456} | (uint64_t{0xA} << 24) | (uint64_t{123} << 28) |
                              (uint64_t{(1u << 12) - 250u} << 40) | (uint64_t{1200} << 52);
    EXPECT_EQ(frame_word(f), expected);
    CanFrame again;
    ASSERT_TRUE(tx.encode(cmd, again, static_cast<int>(Leg::FR)));
    EXPECT_EQ(frame_word(again), expected) << "no E2E: no alive counter moves";
}

TEST(CanCodecGolden, PostureSetpointPacksThirteenBitFieldsAcrossBytes) {
    CanTransmitter tx;
    PostureSetpointMsg p;
    p.pitch = Q16::from_double(-0.1);             // -500 steps of 0.2 mrad
    p.roll = Q16::from_double(0.05);              // 250
    p.height = Q16::from_double(0.409);           // 2045 steps of 0.2 mm
    p.wheel_separation = Q16::from_double(0.45);  // 2250
    CanFrame f;
    ASSERT_TRUE(tx.encode(p, f));
    const uint64_t pitch_bits = (1u << 13) - 500u;
    const uint64_t expected = (pitch_bits << 12) | (uint64_t{250} << 25) | (uint64_t{2045} << 38) |
                              (uint64_t{2250} << 51);
    EXPECT_EQ(frame_word(f) & ~uint64_t{0xFFF}, expected);
    CanReceiver rx(node_bit(Node::FW));
    PostureSetpointMsg back;
    ASSERT_TRUE(rx.decode(f, 0).read(back));
    EXPECT_NEAR(back.pitch.to_double(), -0.1, 2e-5);
    EXPECT_NEAR(back.height.to_double(), 0.409, 2e-5);
}

TEST(CanCodecGolden, FirmwareStatusBytes) {
    CanTransmitter tx;
    FirmwareStatusMsg s;
    s.mode = Mode::Estop;
    s.fault = fault_code(FaultFamily::CommandWatchdog);
    s.limit_flags = kLimitSpeed | kLimitVoltage;
    s.loop_time = 1234;
    s.sequence = 7;
    CanFrame f;
    ASSERT_TRUE(tx.encode(s, f));
    const uint8_t expected[8] = {0x05, 0x00, 0x05, 0x21, 0x00, 0xD2, 0x04, 0x07};
    EXPECT_EQ(f.id, 0x400u);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(f.data[i], expected[i]) << "byte " << i;
}

TEST(CanCodecGolden, LeaderMeasurementDecodesFromHandMadeBytes) {
    CanFrame f;
    f.id = 0x210;
    f.dlc = 8;
    // MAC 0xABCDEF, freshness 9, range 2.5 m = 625 steps of 4 mm, bearing -1.5704 rad = -1963
    // steps of 0.8 mrad, quality 12 (sixteenths), age 5 (40 ms in 8 ms steps).
    const uint64_t word = uint64_t{0xABCDEF} | (uint64_t{9} << 24) | (uint64_t{625} << 28) |
                          (uint64_t{(1u << 13) - 1963u} << 42) | (uint64_t{12} << 55) | (uint64_t{5} << 59);
    for (int i = 0; i < 8; ++i) f.data[i] = static_cast<uint8_t>(word >> (8 * i));
    CanReceiver rx(node_bit(Node::FW));
    LeaderMeasurementMsg m;
    ASSERT_TRUE(rx.decode(f, 0).read(m));
    EXPECT_EQ(m.mac, 0xABCDEFu);
    EXPECT_EQ(m.freshness, 9);
    EXPECT_NEAR(m.range.to_double(), 2.5, 1e-5);
    EXPECT_NEAR(m.bearing.to_double(), -1.5704, 1e-5);
    EXPECT_EQ(m.quality, 12);
    EXPECT_EQ(m.age, 5);
}

TEST(CanCodecGolden, ModeRequestCarriesTheStepIoEnum) {
    CanTransmitter tx;
    ModeRequestMsg req;
    req.mode = ModeRequest::Follow;
    CanFrame f;
    ASSERT_TRUE(tx.encode(req, f));
    EXPECT_EQ(f.dlc, 3);
    EXPECT_EQ(f.data[2], 3);
    CanReceiver rx(node_bit(Node::FW));
    ModeRequestMsg back;
    ASSERT_TRUE(rx.decode(f, 0).read(back));
    EXPECT_EQ(back.mode, ModeRequest::Follow);
}

}  // namespace
