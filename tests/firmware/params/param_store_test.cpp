// The parameter store's record log, its record format and CRC, and the flash emulator's contract.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "firmware/params/param_fields.hpp"
#include "firmware/params/param_validation.hpp"
#include "firmware/storage/crc32.hpp"
#include "firmware/params/param_codec.hpp"
#include "firmware/params/param_store.hpp"
#include "firmware/storage/record.hpp"
#include "host_sim/flash_emulator/flash_emulator.hpp"

namespace mht::storage {
#include "tests/firmware/params/param_variants.hpp"

namespace {

using sim::FlashEmulator;

std::string temp_flash(const char* name) {
    std::string p = testing::TempDir() + "mht_" + name + "_" + std::to_string(::getpid()) + ".bin";
    std::remove(p.c_str());
    return p;
}

constexpr ParamStoreLayout kLayout{{0, 1}};

bool same_params(const Params<Q16>& a, const Params<Q16>& b) {
    for (int i = 0; i < kParamFieldCount<Q16>; ++i) {
        if (kParamFields<Q16>[i].get(a) != kParamFields<Q16>[i].get(b)) return false;
    }
    return true;
}

Params<Q16> variant(int k) { return mht::test::param_variant(k); }

// The 4 value bytes of parameter `id` in a format-2 payload (entries: u16 id, i32 value).
uint8_t* value_bytes(uint8_t* payload, int id) {
    for (uint32_t off = 0; off < kParamPayloadBytes; off += kParamEntryBytes) {
        if ((payload[off] | (payload[off + 1] << 8)) == id) return payload + off + 2;
    }
    ADD_FAILURE() << "no entry for id " << id;
    return payload;
}

ParamStatus decode(const uint8_t* payload, uint32_t length, Params<Q16>& out) {
    return decode_params(kParamFormatVersion, payload, length, length, out);
}

uint32_t crc32_bitwise(const std::vector<uint8_t>& d) {
    uint32_t c = 0xFFFFFFFFu;
    for (uint8_t b : d) {
        c ^= b;
        for (int i = 0; i < 8; ++i) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
    }
    return ~c;
}

TEST(Crc32, CheckValueAndAgreesWithBitwiseDefinition) {
    const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    EXPECT_EQ(crc32(check, 9), 0xCBF43926u);
    std::mt19937 rng(7);
    for (int n = 0; n < 300; ++n) {
        std::vector<uint8_t> d(static_cast<size_t>(n));
        for (auto& b : d) b = static_cast<uint8_t>(rng());
        ASSERT_EQ(crc32(d.data(), static_cast<uint32_t>(d.size())), crc32_bitwise(d)) << n;
    }
}

TEST(SequenceNumbers, NewerIsWrapSafe) {
    EXPECT_TRUE(sequence_newer(2, 1));
    EXPECT_FALSE(sequence_newer(1, 2));
    EXPECT_FALSE(sequence_newer(5, 5));
    EXPECT_TRUE(sequence_newer(0, 0xFFFFFFFFu));
    EXPECT_TRUE(sequence_newer(3, 0xFFFFFFF0u));
    EXPECT_FALSE(sequence_newer(0xFFFFFFFFu, 0));
}

TEST(ParamCodec, RoundTripsEveryField) {
    const Params<Q16> p = variant(3);
    uint8_t bytes[kParamPayloadBytes];
    encode_params(p, bytes);
    Params<Q16> back = default_params<Q16>();
    ASSERT_TRUE(decode(bytes, kParamPayloadBytes, back).ok());
    EXPECT_TRUE(same_params(p, back));
    EXPECT_FALSE(same_params(default_params<Q16>(), back));
}

TEST(ParamCodec, OutOfRangeFieldIsRejectedAndNamed) {
    uint8_t bytes[kParamPayloadBytes];
    encode_params(default_params<Q16>(), bytes);
    const int kp = find_param_field<Q16>("lf.kp_x");
    const auto raw = static_cast<uint32_t>(Q16::from_double(150.0).raw());  // max is 100
    for (uint32_t i = 0; i < 4; ++i) value_bytes(bytes, kp)[i] = static_cast<uint8_t>(raw >> (8 * i));
    Params<Q16> out = variant(1);
    const ParamStatus s = decode(bytes, kParamPayloadBytes, out);
    EXPECT_EQ(s.error, ParamError::OutOfRange);
    EXPECT_EQ(s.field, kp);
    EXPECT_TRUE(same_params(out, variant(1)));  // untouched
}

TEST(ParamCodec, OlderShorterRecordKeepsDefaultsForMissingFields) {
    Params<Q16> p = default_params<Q16>();
    ASSERT_TRUE(set_param(p, "geom.wheel_radius", Q16::from_double(0.09)).ok());
    uint8_t bytes[kParamPayloadBytes];
    encode_params(p, bytes);
    Params<Q16> out = default_params<Q16>();
    ASSERT_TRUE(decode(bytes, 2 * kParamEntryBytes, out).ok());  // only the first two entries
    EXPECT_EQ(out.geometry.wheel_radius, Q16::from_double(0.09));
    EXPECT_EQ(decode(bytes, 8, out).error, ParamError::OutOfRange);  // not whole entries
}

TEST(FlashEmulator, PhraseProgramsOnceAndOnlyClearsBitsAndPersists) {
    const std::string path = temp_flash("emu");
    {
        FlashEmulator emu(path, 2);
        const FlashDevice f = emu.device();
        const uint8_t a[8] = {0x0F, 0xF0, 0x00, 0xFF, 1, 2, 3, 4};
        EXPECT_EQ(flash_program(f, 8, a), FlashResult::Ok);
        EXPECT_EQ(flash_program(f, 8, a), FlashResult::NotErased);
        EXPECT_EQ(flash_program(f, 12, a), FlashResult::Misaligned);
        EXPECT_EQ(flash_program(f, 2 * kSectorBytes, a), FlashResult::OutOfRange);
        EXPECT_EQ(flash_erase(f, 2), FlashResult::OutOfRange);
        uint8_t back[8];
        ASSERT_EQ(flash_read(f, 8, back, 8), FlashResult::Ok);
        for (int i = 0; i < 8; ++i) EXPECT_EQ(back[i], a[i]);
    }
    FlashEmulator again(path, 2);  // reopening the file is a reboot
    uint8_t back[8];
    ASSERT_EQ(again.read(8, back, 8), FlashResult::Ok);
    EXPECT_EQ(back[0], 0x0F);
    EXPECT_EQ(back[7], 4);
    ASSERT_EQ(again.erase_sector(0), FlashResult::Ok);
    ASSERT_EQ(again.read(8, back, 8), FlashResult::Ok);
    EXPECT_EQ(back[0], 0xFF);
    std::remove(path.c_str());
}

TEST(ParamStore, BlankFlashGivesDefaultsAndTheFault) {
    const std::string path = temp_flash("blank");
    FlashEmulator emu(path, 2);
    Params<Q16> out = variant(5);
    const ParamLoadReport r = load_params(emu.device(), kLayout, out);
    EXPECT_EQ(r.outcome, ParamLoadOutcome::Defaults);
    EXPECT_TRUE(r.blank);
    EXPECT_EQ(r.fault, fault_code(FaultFamily::ParameterStore));
    EXPECT_TRUE(same_params(out, default_params<Q16>()));
    std::remove(path.c_str());
}

// Issue 18 item 11: saves append inside a sector; a sector is erased only when the log moves
// into it, once per kParamSlotsPerSector saves (4 with 1 KiB slots), never at the sector the
// set in force is in.
TEST(ParamStore, SavesAppendInsideASectorAndEraseOnlyWhenFull) {
    const std::string path = temp_flash("append");
    FlashEmulator emu(path, 2);
    constexpr uint32_t kSlots = kParamSlotsPerSector;
    static_assert(kSlots == 4);
    constexpr int kSaves = 2 * static_cast<int>(kSlots) + 2;  // both sectors filled, then the first again
    for (int k = 1; k <= kSaves; ++k) {
        const ParamSaveReport s = save_params(emu.device(), kLayout, variant(k));
        ASSERT_TRUE(s.ok());
        const uint32_t n = static_cast<uint32_t>(k - 1);  // records before this one
        EXPECT_EQ(s.sector, static_cast<int>(n / kSlots % 2)) << k;
        EXPECT_EQ(s.slot, n % kSlots) << k;
        EXPECT_EQ(s.erased, n >= kSlots && n % kSlots == 0) << k;  // blank flash needs no erase
        EXPECT_EQ(s.sequence, static_cast<uint32_t>(k));
        Params<Q16> out = default_params<Q16>();
        const ParamLoadReport r = load_params(emu.device(), kLayout, out);
        EXPECT_EQ(r.outcome, ParamLoadOutcome::Newest);
        EXPECT_EQ(r.sector, s.sector);
        EXPECT_EQ(r.slot, s.slot);
        EXPECT_EQ(r.fault, fault_code(FaultFamily::None));
        EXPECT_FALSE(r.corrupt());
        EXPECT_TRUE(same_params(out, variant(k))) << k;
    }
    EXPECT_EQ(emu.erase_cycles(0), 1u);  // save 9
    EXPECT_EQ(emu.erase_cycles(1), 1u);  // save 5
    // The record's phrases per save and the two erases: the store does no hidden extra writes.
    EXPECT_EQ(emu.operations(), kSaves * (record_operation_count(kParamPayloadBytes) - 1) + 2);
    std::remove(path.c_str());
}

TEST(ParamStore, InvalidSetIsRefusedWithoutTouchingFlash) {
    const std::string path = temp_flash("refuse");
    FlashEmulator emu(path, 2);
    Params<Q16> bad = default_params<Q16>();
    bad.lf.kp_x = Q16::from_double(500.0);
    const ParamSaveReport s = save_params(emu.device(), kLayout, bad);
    EXPECT_FALSE(s.ok());
    EXPECT_EQ(s.params.error, ParamError::OutOfRange);
    EXPECT_EQ(emu.operations(), 0u);
    std::remove(path.c_str());
}

// Writes a committed record with an arbitrary payload and sequence straight into a slot of
// the log (its phrases erased).
void write_raw(FlashEmulator& emu, uint32_t sector, uint32_t slot, uint32_t sequence,
               const uint8_t* payload) {
    RecordHeader h;
    h.magic = kParamMagic;
    h.sequence = sequence;
    h.version = kParamFormatVersion;
    h.length = static_cast<uint16_t>(kParamPayloadBytes);
    ASSERT_EQ(append_record(emu.device(), sector_address(sector) + slot * kParamSlotBytes, h, payload),
              FlashResult::Ok);
}

// A committed, CRC-correct payload whose imu.gravity is out of range (~32000 m/s^2).
void encode_rejected(int k, uint8_t (&bytes)[kParamPayloadBytes]) {
    encode_params(variant(k), bytes);
    value_bytes(bytes, find_param_field<Q16>("imu.gravity"))[3] = 0x7F;
}

TEST(ParamStore, NewestRecordWithOutOfRangeValueFallsBackToThePreviousOne) {
    const std::string path = temp_flash("fallback");
    FlashEmulator emu(path, 2);
    uint8_t good[kParamPayloadBytes];
    encode_params(variant(2), good);
    write_raw(emu, 0, 0, 41, good);
    uint8_t bad[kParamPayloadBytes];
    encode_rejected(3, bad);
    write_raw(emu, 0, 1, 42, bad);
    Params<Q16> out = default_params<Q16>();
    const ParamLoadReport r = load_params(emu.device(), kLayout, out);
    EXPECT_EQ(r.outcome, ParamLoadOutcome::Older);
    EXPECT_EQ(r.sector, 0);
    EXPECT_EQ(r.slot, 0u);
    EXPECT_EQ(r.sequence, 41u);
    EXPECT_EQ(r.records, 2u);
    EXPECT_EQ(r.rejected, 1u);
    EXPECT_EQ(r.rejection.field, find_param_field<Q16>("imu.gravity"));
    EXPECT_TRUE(same_params(out, variant(2)));
    // The next save goes after the rejected record, numbered past it.
    const ParamSaveReport s = save_params(emu.device(), kLayout, variant(4));
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s.sector, 0);
    EXPECT_EQ(s.slot, 2u);
    EXPECT_FALSE(s.erased);
    EXPECT_EQ(s.sequence, 43u);
    std::remove(path.c_str());
}

TEST(ParamStore, ACorruptNewestRecordFallsBackToThePreviousOneInTheSameSector) {
    const std::string path = temp_flash("corrupt_same");
    FlashEmulator emu(path, 2);
    ASSERT_TRUE(save_params(emu.device(), kLayout, variant(1)).ok());
    ASSERT_TRUE(save_params(emu.device(), kLayout, variant(2)).ok());
    std::vector<uint8_t> img = emu.image();
    img[kParamSlotBytes + kRecordHeaderBytes + 9] ^= 0x04;  // one payload bit of slot 1
    emu.load_image(img);
    Params<Q16> out = default_params<Q16>();
    const ParamLoadReport r = load_params(emu.device(), kLayout, out);
    EXPECT_EQ(r.outcome, ParamLoadOutcome::Newest);  // the newest whose bytes are right
    EXPECT_EQ(r.sector, 0);
    EXPECT_EQ(r.slot, 0u);
    EXPECT_EQ(r.bad_crc, 1u);
    EXPECT_TRUE(r.corrupt());
    EXPECT_TRUE(same_params(out, variant(1)));
    // The next save leaves the corrupt slot alone and appends after it.
    const ParamSaveReport s = save_params(emu.device(), kLayout, variant(3));
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s.slot, 2u);
    EXPECT_FALSE(s.erased);
    ASSERT_EQ(load_params(emu.device(), kLayout, out).slot, 2u);
    EXPECT_TRUE(same_params(out, variant(3)));
    std::remove(path.c_str());
}

TEST(ParamStore, ACorruptNewestRecordFallsBackToThePreviousOneInTheOtherSector) {
    const std::string path = temp_flash("corrupt_other");
    FlashEmulator emu(path, 2);
    for (int k = 1; k <= static_cast<int>(kParamSlotsPerSector) + 1; ++k) {
        ASSERT_TRUE(save_params(emu.device(), kLayout, variant(k)).ok());
    }
    std::vector<uint8_t> img = emu.image();
    img[kSectorBytes + kRecordHeaderBytes + 30] ^= 0x80;  // sector 1 slot 0: save 5
    emu.load_image(img);
    Params<Q16> out = default_params<Q16>();
    const ParamLoadReport r = load_params(emu.device(), kLayout, out);
    EXPECT_EQ(r.outcome, ParamLoadOutcome::Newest);
    EXPECT_EQ(r.sector, 0);
    EXPECT_EQ(r.slot, kParamSlotsPerSector - 1);
    EXPECT_EQ(r.sequence, kParamSlotsPerSector);
    EXPECT_TRUE(same_params(out, variant(static_cast<int>(kParamSlotsPerSector))));
    // The set in force fills sector 0, so the next save erases sector 1 - never sector 0.
    const uint32_t erases_0 = emu.erase_cycles(0);
    const ParamSaveReport s = save_params(emu.device(), kLayout, variant(7));
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s.sector, 1);
    EXPECT_EQ(s.slot, 0u);
    EXPECT_TRUE(s.erased);
    EXPECT_EQ(emu.erase_cycles(0), erases_0);
    ASSERT_EQ(load_params(emu.device(), kLayout, out).sector, 1);
    EXPECT_TRUE(same_params(out, variant(7)));
    std::remove(path.c_str());
}

// Rejected records newer than the set in force fill the other sector: the save must go into
// the set in force's sector (the newest record's sector is full, and moving on from it would
// erase the only usable set).
TEST(ParamStore, ASaveNeverErasesTheSectorOfTheSetInForce) {
    const std::string path = temp_flash("keep");
    FlashEmulator emu(path, 2);
    uint8_t good[kParamPayloadBytes];
    encode_params(variant(1), good);
    write_raw(emu, 0, 0, 1, good);
    uint8_t bad[kParamPayloadBytes];
    encode_rejected(2, bad);
    for (uint32_t slot = 0; slot < kParamSlotsPerSector; ++slot) write_raw(emu, 1, slot, 2 + slot, bad);
    const ParamSaveReport s = save_params(emu.device(), kLayout, variant(3));
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s.sector, 0);
    EXPECT_EQ(s.slot, 1u);
    EXPECT_FALSE(s.erased);
    EXPECT_EQ(s.sequence, 2 + kParamSlotsPerSector);
    Params<Q16> out = default_params<Q16>();
    const ParamLoadReport r = load_params(emu.device(), kLayout, out);
    EXPECT_EQ(r.outcome, ParamLoadOutcome::Newest);
    EXPECT_TRUE(same_params(out, variant(3)));
    std::remove(path.c_str());
}

TEST(ParamStore, EveryRecordBadGivesDefaultsAndTheFault) {
    const std::string path = temp_flash("bothbad");
    FlashEmulator emu(path, 2);
    ASSERT_TRUE(save_params(emu.device(), kLayout, variant(1)).ok());
    ASSERT_TRUE(save_params(emu.device(), kLayout, variant(2)).ok());
    std::vector<uint8_t> img = emu.image();
    img[kRecordHeaderBytes + 5] ^= 0x10;                     // slot 0: one payload bit
    img[kParamSlotBytes + kRecordHeaderBytes + 100] ^= 0x01;  // slot 1: another
    emu.load_image(img);
    Params<Q16> out = variant(7);
    const ParamLoadReport r = load_params(emu.device(), kLayout, out);
    EXPECT_EQ(r.outcome, ParamLoadOutcome::Defaults);
    EXPECT_FALSE(r.blank);
    EXPECT_EQ(r.bad_crc, 2u);
    EXPECT_TRUE(r.corrupt());
    EXPECT_EQ(fault_family(r.fault), FaultFamily::ParameterStore);
    EXPECT_TRUE(same_params(out, default_params<Q16>()));
    std::remove(path.c_str());
}

TEST(ParamStore, SequenceWrapsFromMaxToZero) {
    const std::string path = temp_flash("wrap");
    FlashEmulator emu(path, 2);
    uint8_t older[kParamPayloadBytes];
    encode_params(variant(1), older);
    write_raw(emu, 0, 0, 0xFFFFFFFEu, older);
    uint8_t newer[kParamPayloadBytes];
    encode_params(variant(2), newer);
    write_raw(emu, 0, 1, 0xFFFFFFFFu, newer);
    ParamSaveReport s = save_params(emu.device(), kLayout, variant(3));
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s.slot, 2u);
    EXPECT_EQ(s.sequence, 0u);
    Params<Q16> out = default_params<Q16>();
    ParamLoadReport r = load_params(emu.device(), kLayout, out);
    EXPECT_EQ(r.slot, 2u);
    EXPECT_TRUE(same_params(out, variant(3)));
    s = save_params(emu.device(), kLayout, variant(4));
    EXPECT_EQ(s.slot, 3u);
    EXPECT_EQ(s.sequence, 1u);
    r = load_params(emu.device(), kLayout, out);
    EXPECT_EQ(r.slot, 3u);
    EXPECT_TRUE(same_params(out, variant(4)));
    std::remove(path.c_str());
}

// A board saved by the two-bank store (one record at each sector's base) keeps its newest set
// across the update, and the first save of the log appends next to it, erasing nothing.
TEST(ParamStore, TwoBankImageLoadsItsNewestBankAndTheNextSaveAppends) {
    const std::string path = temp_flash("twobank");
    FlashEmulator emu(path, 2);
    uint8_t bank0[kParamPayloadBytes];
    encode_params(variant(1), bank0);
    uint8_t bank1[kParamPayloadBytes];
    encode_params(variant(2), bank1);
    RecordHeader h;
    h.magic = kParamMagic;
    h.version = kParamFormatVersion;
    h.length = static_cast<uint16_t>(kParamPayloadBytes);
    h.sequence = 6;
    ASSERT_EQ(write_record(emu.device(), 0, h, bank1), FlashResult::Ok);  // bank 0 newer
    h.sequence = 5;
    ASSERT_EQ(write_record(emu.device(), 1, h, bank0), FlashResult::Ok);
    Params<Q16> out = default_params<Q16>();
    ParamLoadReport r = load_params(emu.device(), kLayout, out);
    EXPECT_EQ(r.outcome, ParamLoadOutcome::Newest);
    EXPECT_EQ(r.sector, 0);
    EXPECT_EQ(r.sequence, 6u);
    EXPECT_TRUE(same_params(out, variant(2)));
    const uint32_t erases = emu.erase_cycles(0) + emu.erase_cycles(1);
    const ParamSaveReport s = save_params(emu.device(), kLayout, variant(3));
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s.sector, 0);
    EXPECT_EQ(s.slot, 1u);
    EXPECT_EQ(s.sequence, 7u);
    EXPECT_EQ(emu.erase_cycles(0) + emu.erase_cycles(1), erases);
    r = load_params(emu.device(), kLayout, out);
    EXPECT_EQ(r.sequence, 7u);
    EXPECT_TRUE(same_params(out, variant(3)));
    std::remove(path.c_str());
}

}  // namespace
}  // namespace mht::storage
