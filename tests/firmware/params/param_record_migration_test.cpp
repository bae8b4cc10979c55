// A parameter record written by the firmware before values were keyed by id (format 1: the
// raw Q16 of every field at position = id) still loads, and a board saved by it keeps its set
// when the new firmware saves again (format 2). Also the keyed format's own rules.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "firmware/params/param_codec.hpp"
#include "firmware/params/param_fields.hpp"
#include "firmware/params/param_store.hpp"
#include "firmware/params/param_validation.hpp"
#include "firmware/storage/record.hpp"
#include "host_sim/flash_emulator/flash_emulator.hpp"

namespace mht::storage {
namespace {

// Sector 0 as save_params wrote it at commit 053579e (format 1, sequence 1, 107 fields), from
// the defaults with lf.kp_x = 3.5, pid.hip.kp = 7.25, timeout.command = 0.75,
// enh.turn_servo_band = 0.02 (the last field), geom.wheel_radius = 0.11 (the first) and
// gate.bearing = 0.3: header, payload, CRC and commit marker.
// clang-format off
const uint8_t kFormat1Record[] = {
    0x4D, 0x48, 0x52, 0x50, 0x01, 0x00, 0x00, 0x00, 0x01, 0x00, 0xAC, 0x01, 0x00, 0x00, 0x00, 0x00,
    0x29, 0x1C, 0x00, 0x00, 0xAE, 0x47, 0x00, 0x00, 0xCD, 0x4C, 0x00, 0x00, 0xAE, 0x47, 0x00, 0x00,
    0xAE, 0x47, 0x00, 0x00, 0xAE, 0x47, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x48, 0x61, 0x00, 0x00, 0x9A, 0x99, 0x00, 0x00, 0x05, 0x43, 0x00, 0x00, 0x05, 0x43, 0x00, 0x00,
    0x33, 0x33, 0x00, 0x00, 0x9A, 0x99, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x9A, 0x19, 0x01, 0x00,
    0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x01, 0x00,
    0x9A, 0x99, 0x00, 0x00, 0x9A, 0x99, 0x00, 0x00, 0x33, 0x33, 0x00, 0x00, 0x9A, 0x19, 0x00, 0x00,
    0x32, 0x41, 0xFE, 0xFF, 0xCE, 0xBE, 0x01, 0x00, 0x6F, 0x08, 0xFD, 0xFF, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x01, 0x00, 0x33, 0x33, 0x00, 0x00, 0x81, 0xCE, 0x09, 0x00, 0x00, 0x80, 0x03, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x00, 0xCD, 0x4C, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0xAE, 0x07, 0x00, 0x00, 0xF6, 0x08, 0x00, 0x00, 0xA4, 0x70, 0x00, 0x00,
    0x6D, 0x50, 0x00, 0x00, 0xCD, 0x0C, 0x00, 0x00, 0x00, 0x80, 0x00, 0x00, 0x00, 0x00, 0x01, 0x00,
    0x00, 0x40, 0x07, 0x00, 0x00, 0x00, 0x32, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F, 0x05, 0x00, 0x00,
    0x00, 0x00, 0x0A, 0x00, 0x00, 0x00, 0x32, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F, 0x05, 0x00, 0x00,
    0x00, 0x80, 0x02, 0x00, 0x00, 0x00, 0x0C, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F, 0x05, 0x00, 0x00,
    0x00, 0x00, 0x0C, 0x00, 0x00, 0x20, 0x00, 0x00, 0x00, 0x20, 0x00, 0x00, 0xCD, 0x4C, 0x00, 0x00,
    0x00, 0xC0, 0x00, 0x00, 0xCD, 0x0C, 0x00, 0x00, 0x9A, 0x19, 0x00, 0x00, 0x9A, 0x59, 0x00, 0x00,
    0xAE, 0x07, 0x00, 0x00, 0x9A, 0x59, 0x00, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x03, 0x00,
    0x9A, 0x99, 0x00, 0x00, 0x00, 0x80, 0x03, 0x00, 0x1F, 0x05, 0x00, 0x00, 0x1F, 0x05, 0x00, 0x00,
    0xCD, 0x4C, 0x00, 0x00, 0xCD, 0x0C, 0x00, 0x00, 0x9A, 0x19, 0x00, 0x00, 0xCD, 0x4C, 0x00, 0x00,
    0x00, 0x00, 0x01, 0x00, 0x9A, 0x99, 0x00, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x00,
    0x00, 0x00, 0x01, 0x00, 0x00, 0x80, 0x00, 0x00, 0xA4, 0x70, 0x00, 0x00, 0x6D, 0x50, 0x00, 0x00,
    0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x28, 0x00, 0x00, 0x00, 0x08, 0x00,
    0x00, 0x00, 0x0C, 0x00, 0x00, 0x00, 0xC8, 0x00, 0x00, 0x00, 0x0F, 0x00, 0xCD, 0x0C, 0x00, 0x00,
    0x48, 0x01, 0x00, 0x00, 0xCD, 0x0C, 0x00, 0x00, 0xD7, 0x03, 0x00, 0x00, 0x0C, 0x02, 0x00, 0x00,
    0x9A, 0x19, 0x00, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x05, 0x00, 0x00, 0x00, 0x02, 0x00,
    0x00, 0x00, 0x28, 0x00, 0x00, 0x40, 0x00, 0x00, 0xCD, 0x4C, 0x00, 0x00, 0x00, 0x00, 0x01, 0x00,
    0x00, 0x00, 0x02, 0x00, 0xEC, 0x11, 0x00, 0x00, 0x1F, 0x05, 0x00, 0x00, 0xFF, 0xFF, 0xFF, 0xFF,
    0xF7, 0xD6, 0xB1, 0x31, 0xDE, 0xC0, 0xFE, 0x5A,
};
// clang-format on

std::string temp_flash(const char* name) {
    std::string p = testing::TempDir() + "mht_" + name + "_" + std::to_string(::getpid()) + ".bin";
    std::remove(p.c_str());
    return p;
}

constexpr ParamStoreLayout kLayout{{0, 1}};

Params<Q16> saved_by_format_1() {
    Params<Q16> p = default_params<Q16>();
    // The record holds every value 053579e had, so also the paper law's defaults of then,
    // which the twin's fit changed since (tools/params/params.py).
    p.lf.ki_x = Q16::from_double(0.0);
    p.lf.kp_y = Q16::from_double(2.0);
    p.lf.ki_y = Q16::from_double(0.3);
    p.lf.dead_zone_x = Q16::from_double(0.03);
    p.lf.dead_zone_y = Q16::from_double(0.035);
    p.lf.kp_x = Q16::from_double(3.5);
    p.pid.hip.kp = Q16::from_double(7.25);
    p.timeout.command = Q16::from_double(0.75);
    p.enh.turn_servo_band = Q16::from_double(0.02);
    p.enh.turn_ki = Q16::from_double(6.0);
    p.geometry.wheel_radius = Q16::from_double(0.11);
    p.gate.bearing_tol = Q16::from_double(0.3);
    return p;
}

bool same_params(const Params<Q16>& a, const Params<Q16>& b) {
    for (const ParamField<Q16>& f : kParamFields<Q16>) {
        if (f.get(a) != f.get(b)) return false;
    }
    return true;
}

class Format1Flash : public testing::Test {
protected:
    void SetUp() override {
        path_ = temp_flash("format1");
        emu_ = std::make_unique<sim::FlashEmulator>(path_, 2);
        std::vector<uint8_t> image(2 * kSectorBytes, kErasedByte);
        std::copy(std::begin(kFormat1Record), std::end(kFormat1Record), image.begin());
        emu_->load_image(image);
    }
    void TearDown() override { std::remove(path_.c_str()); }
    std::string path_;
    std::unique_ptr<sim::FlashEmulator> emu_;
};

TEST_F(Format1Flash, LoadsWithEveryValueItWasSavedWith) {
    Params<Q16> out = default_params<Q16>();
    const ParamLoadReport r = load_params(emu_->device(), kLayout, out);
    EXPECT_EQ(r.outcome, ParamLoadOutcome::Newest);
    EXPECT_EQ(r.sector, 0);
    EXPECT_EQ(r.slot, 0u);
    EXPECT_EQ(r.sequence, 1u);
    EXPECT_EQ(r.version, kParamFormatPositional);
    EXPECT_FALSE(r.corrupt());
    EXPECT_EQ(r.fault, fault_code(FaultFamily::None));
    EXPECT_TRUE(same_params(out, saved_by_format_1()));
    EXPECT_EQ(out.lf.kp_x, Q16::from_double(3.5));
    EXPECT_EQ(out.enh.turn_servo_band, Q16::from_double(0.02));
}

TEST_F(Format1Flash, TheNextSaveIsFormat2AppendedAfterItAndKeepsTheSet) {
    Params<Q16> loaded = default_params<Q16>();
    ASSERT_EQ(load_params(emu_->device(), kLayout, loaded).outcome, ParamLoadOutcome::Newest);
    const ParamSaveReport s = save_params(emu_->device(), kLayout, loaded);
    ASSERT_TRUE(s.ok());
    // Appended in the record log after the format-1 record (its slot 0), which stays.
    EXPECT_EQ(s.sector, 0);
    EXPECT_EQ(s.slot, 1u);
    EXPECT_FALSE(s.erased);
    EXPECT_EQ(s.sequence, 2u);
    Params<Q16> out = default_params<Q16>();
    const ParamLoadReport r = load_params(emu_->device(), kLayout, out);
    EXPECT_EQ(r.sector, 0);
    EXPECT_EQ(r.slot, 1u);
    EXPECT_EQ(r.version, kParamFormatVersion);
    EXPECT_EQ(r.records, 2u);
    EXPECT_TRUE(same_params(out, saved_by_format_1()));
}

TEST(Format1Codec, AShorterRecordKeepsDefaultsAndABrokenLengthIsRefused) {
    const uint8_t* payload = kFormat1Record + kRecordHeaderBytes;
    Params<Q16> out = default_params<Q16>();
    ASSERT_TRUE(decode_params(kParamFormatPositional, payload, 4, 4, out).ok());  // only id 0
    EXPECT_EQ(out.geometry.wheel_radius, Q16::from_double(0.11));
    EXPECT_EQ(out.lf.kp_x, default_params<Q16>().lf.kp_x);
    EXPECT_EQ(decode_params(kParamFormatPositional, payload, 6, 6, out).error, ParamError::OutOfRange);
}

// Format 2 built by hand: entries (id, raw value).
std::vector<uint8_t> keyed(const std::vector<std::pair<int, double>>& entries) {
    std::vector<uint8_t> b;
    for (const auto& [id, value] : entries) {
        const auto raw = static_cast<uint32_t>(Q16::from_double(value).raw());
        b.push_back(static_cast<uint8_t>(id));
        b.push_back(static_cast<uint8_t>(id >> 8));
        for (int i = 0; i < 4; ++i) b.push_back(static_cast<uint8_t>(raw >> (8 * i)));
    }
    return b;
}

ParamStatus decode(const std::vector<uint8_t>& b, Params<Q16>& out) {
    const auto n = static_cast<uint32_t>(b.size());
    return decode_params(kParamFormatVersion, b.data(), n, n, out);
}

TEST(KeyedCodec, ValuesFindTheirFieldByIdWhateverIsMissing) {
    const int kp = find_param_field<Q16>("lf.kp_x");
    const int wheel_ki = find_param_field<Q16>("pid.wheel.ki");
    Params<Q16> out = default_params<Q16>();
    ASSERT_TRUE(decode(keyed({{kp, 2.5}, {wheel_ki, 7.5}}), out).ok());
    EXPECT_EQ(out.lf.kp_x, Q16::from_double(2.5));
    EXPECT_EQ(out.pid.wheel.ki, Q16::from_double(7.5));
    Params<Q16> expected = default_params<Q16>();
    expected.lf.kp_x = out.lf.kp_x;
    expected.pid.wheel.ki = out.pid.wheel.ki;
    EXPECT_TRUE(same_params(out, expected));  // every other field keeps its default
}

TEST(KeyedCodec, IdsThisFirmwareDoesNotKnowAreSkipped) {
    // A newer firmware's record: an id past kParamNextId, between known ones and at the end.
    const int kp = find_param_field<Q16>("lf.kp_x");
    Params<Q16> out = default_params<Q16>();
    ASSERT_TRUE(decode(keyed({{kp, 2.5}, {kParamNextId, 99.0}, {kParamNextId + 40, -3.0}}), out).ok());
    EXPECT_EQ(out.lf.kp_x, Q16::from_double(2.5));
}

TEST(KeyedCodec, IdsOutOfOrderOrRepeatedAreRefused) {
    const int kp = find_param_field<Q16>("lf.kp_x");
    const int ky = find_param_field<Q16>("lf.kp_y");
    Params<Q16> out = default_params<Q16>();
    EXPECT_EQ(decode(keyed({{ky, 1.0}, {kp, 1.0}}), out).error, ParamError::OutOfRange);
    EXPECT_EQ(decode(keyed({{kp, 1.0}, {kp, 2.0}}), out).error, ParamError::OutOfRange);
    EXPECT_EQ(out.lf.kp_x, default_params<Q16>().lf.kp_x);  // untouched
}

TEST(KeyedCodec, AnEncodedSetHasOneEntryPerParameterInIdOrder) {
    uint8_t bytes[kParamPayloadBytes];
    encode_params(default_params<Q16>(), bytes);
    int previous = -1;
    for (uint32_t off = 0; off < kParamPayloadBytes; off += kParamEntryBytes) {
        const int id = bytes[off] | (bytes[off + 1] << 8);
        EXPECT_GT(id, previous);
        EXPECT_NE(param_by_id<Q16>(id), nullptr) << id;
        previous = id;
    }
    EXPECT_EQ(kParamPayloadBytes, static_cast<uint32_t>(kParamFieldCount<Q16>) * 6u);
}

}  // namespace
}  // namespace mht::storage
