// Parameters that survive power loss, end to end in the firmware's CAN I/O
// (firmware/app/param_service.hpp through CanIo: boot_param_store, ParamSave served between ticks): a ParamWrite saved with ParamSave is
// in force after a reboot on the same flash (the emulator's file reopened); saving is refused
// while the robot drives and without a verified AuthTag; a virgin flash boots the defaults
// with no fault; corrupted banks boot the defaults and are reported in ParamSaveResult.
#include <gtest/gtest.h>
#include <unistd.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "firmware/app/can_io.hpp"
#include "firmware/params/param_fields.hpp"
#include "firmware/params/params.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/can/message_table.hpp"
#include "firmware/security/command_auth.hpp"
#include "firmware/params/param_store.hpp"
#include "host_sim/flash_emulator/flash_emulator.hpp"
#include "tests/firmware/app/control_step_rig.hpp"

namespace {

using namespace mht;
using namespace mht::can;
using security::SipHashKey;

constexpr SipHashKey kKey{{0x6D, 0x68, 0x74, 0x2D, 0x70, 0x61, 0x72, 0x61, 0x6D, 0x2D, 0x73, 0x61,
                           0x76, 0x65, 0x2D, 0x31}};
constexpr SipHashKey kOtherKey{{0x10, 0x0F, 0x0E, 0x0D, 0x0C, 0x0B, 0x0A, 0x09, 0x08, 0x07, 0x06,
                                0x05, 0x04, 0x03, 0x02, 0x01}};
constexpr uint32_t kEpoch = 7;
// The K64F's window (hal/k64f/ftfe_flash.hpp): key, two epoch banks, two parameter banks.
constexpr uint32_t kSectors = 5;
constexpr storage::ParamStoreLayout kLayout{{3, 4}};

const int kKpX = find_param_field<Q16>("lf.kp_x");

// The operator console: frames through the firmware's encoder, each command with its tag.
struct Console {
    SipHashKey key = kKey;
    uint32_t counter = 0;
    CanTransmitter tx;

    template <class M>
    void command(CanIo& io, const M& m, bool tagged = true) {
        CanFrame f;
        ASSERT_TRUE(tx.encode(m, f));
        io.receive(f, 0);
        if (!tagged) return;
        CanFrame tags[2];
        const int n = security::make_auth_tags(key, kEpoch, f, ++counter, tags);
        for (int i = 0; i < n; ++i) io.receive(tags[i], 0);
    }
    void save(CanIo& io, bool query = false) {
        ParamSaveMsg m;
        m.query = query;
        command(io, m);
    }
    void write(CanIo& io, int id, double value) {
        ParamWriteMsg m;
        m.param_id = static_cast<uint8_t>(id);
        m.value = Q16::from_double(value);
        command(io, m);
    }
};

// The ParamSaveResult among one tick's frames, if any.
std::optional<ParamSaveResultMsg> save_result(CanIo& io) {
    CanFrame frames[CanIo::kMaxTxFrames];
    const int n = io.make_frames(StepOutputs<Q16>{}, 0, frames, CanIo::kMaxTxFrames);
    CanReceiver monitor(kAllNodes);
    std::optional<ParamSaveResultMsg> found;
    for (int i = 0; i < n; ++i) {
        const RxResult d = monitor.decode(frames[i], 0);
        EXPECT_TRUE(d.accepted()) << frames[i].id;
        ParamSaveResultMsg m;
        if (d.read(m)) found = m;
    }
    return found;
}

std::string temp_flash_path() {
    char path[] = "/tmp/can_io_param_save_XXXXXX";
    const int fd = mkstemp(path);
    EXPECT_GE(fd, 0);
    close(fd);
    unlink(path);  // the emulator creates it erased
    return path;
}

// One boot of the robot: its flash (the file reopened), the step and the CAN I/O.
struct Robot {
    std::unique_ptr<sim::FlashEmulator> flash;
    test::Rig<Q16> rig;
    CanIo io;
    storage::ParamLoadReport boot;

    explicit Robot(const std::string& path)
        : flash(std::make_unique<sim::FlashEmulator>(path, kSectors)) {
        io.use_posture_default(rig.step.params().posture_default);
        io.set_auth_key(kKey, kEpoch);
        boot = io.boot_param_store(flash->device(), kLayout, rig.step);
    }
    double kp_x() const { return rig.step.params().lf.kp_x.to_double(); }
};

struct CanIoParamSave : ::testing::Test {
    std::string path = temp_flash_path();
    ~CanIoParamSave() override { unlink(path.c_str()); }
};

TEST_F(CanIoParamSave, AWrittenValueSavedWithParamSaveIsInForceAfterARebootOnTheSameFlash) {
    const double kp_default = default_params<double>().lf.kp_x;
    const double kp_new = kp_default + 0.75;
    {
        Robot robot(path);
        const auto boot = save_result(robot.io);
        ASSERT_TRUE(boot.has_value());
        EXPECT_EQ(boot->outcome, ParamSaveOutcome::Report);
        EXPECT_EQ(boot->store, ParamStoreState::Blank);
        Console op;
        op.write(robot.io, kKpX, kp_new);
        robot.io.serve_params(robot.rig.step);  // between ticks
        EXPECT_NEAR(robot.kp_x(), kp_new, 1e-4);
        EXPECT_TRUE(robot.io.params_unsaved());
        save_result(robot.io);  // the read-back
        op.save(robot.io);
        robot.io.serve_params(robot.rig.step);  // between ticks
        const auto saved = save_result(robot.io);
        ASSERT_TRUE(saved.has_value());
        EXPECT_EQ(saved->outcome, ParamSaveOutcome::Saved);
        EXPECT_EQ(saved->store, ParamStoreState::Stored);
        EXPECT_FALSE(saved->unsaved);
        EXPECT_EQ(saved->sequence, 1u);
        // mht_ctl sends each event frame twice: the copy is answered without another erase.
        const uint64_t ops = robot.flash->operations();
        op.save(robot.io);
        robot.io.serve_params(robot.rig.step);  // between ticks
        const auto again = save_result(robot.io);
        ASSERT_TRUE(again.has_value());
        EXPECT_EQ(again->outcome, ParamSaveOutcome::Saved);
        EXPECT_EQ(again->sequence, 1u);
        EXPECT_EQ(robot.flash->operations(), ops);
        EXPECT_EQ(robot.io.param_saves_written(), 1u);
    }
    {
        Robot robot(path);  // power cycle: the file reopened, a fresh app
        EXPECT_EQ(robot.boot.outcome, storage::ParamLoadOutcome::Newest);
        EXPECT_NEAR(robot.kp_x(), kp_new, 1e-4);
        EXPECT_EQ(robot.io.param_store_state(), ParamStoreState::Stored);
        const auto boot = save_result(robot.io);
        ASSERT_TRUE(boot.has_value());
        EXPECT_EQ(boot->store, ParamStoreState::Stored);
        EXPECT_EQ(boot->sequence, 1u);
        // A second change and save is appended after the first with the next sequence.
        Console op;
        op.write(robot.io, kKpX, kp_default);
        robot.io.serve_params(robot.rig.step);  // between ticks
        op.save(robot.io);
        robot.io.serve_params(robot.rig.step);  // between ticks
        const auto saved = save_result(robot.io);
        ASSERT_TRUE(saved.has_value());
        EXPECT_EQ(saved->outcome, ParamSaveOutcome::Saved);
        EXPECT_EQ(saved->sequence, 2u);
    }
    Robot robot(path);
    EXPECT_EQ(robot.boot.sector, 0);
    EXPECT_EQ(robot.boot.slot, 1u);
    EXPECT_EQ(robot.boot.sequence, 2u);
    EXPECT_NEAR(robot.kp_x(), kp_default, 1e-4);
}

TEST_F(CanIoParamSave, SavingIsRefusedWhileDrivingAndFlashIsNotTouched) {
    Robot robot(path);
    save_result(robot.io);
    Console op;
    op.write(robot.io, kKpX, 1.5);
    robot.io.serve_params(robot.rig.step);  // between ticks
    save_result(robot.io);
    const uint64_t ops = robot.flash->operations();

    robot.rig.tick(ModeRequest::Posture);
    ASSERT_EQ(robot.rig.step.mode(), Mode::Posture);
    op.save(robot.io);
    robot.io.serve_params(robot.rig.step);  // between ticks
    auto r = save_result(robot.io);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->outcome, ParamSaveOutcome::RefusedActive);
    EXPECT_TRUE(r->unsaved);

    robot.rig.leader_present = true;
    robot.rig.leader_sequence = 1;
    robot.rig.tick(ModeRequest::Follow);
    ASSERT_EQ(robot.rig.step.mode(), Mode::Follow);
    op.save(robot.io);
    robot.io.serve_params(robot.rig.step);  // between ticks
    r = save_result(robot.io);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->outcome, ParamSaveOutcome::RefusedActive);
    EXPECT_EQ(robot.flash->operations(), ops);

    robot.rig.tick(ModeRequest::Idle);
    ASSERT_EQ(robot.rig.step.mode(), Mode::Idle);
    op.save(robot.io);
    robot.io.serve_params(robot.rig.step);  // between ticks
    r = save_result(robot.io);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->outcome, ParamSaveOutcome::Saved);
    EXPECT_GT(robot.flash->operations(), ops);
}

TEST_F(CanIoParamSave, UntaggedAndForgedSavesAreRefusedCountedAndWriteNothing) {
    Robot robot(path);
    save_result(robot.io);
    const uint64_t ops = robot.flash->operations();
    Console op;
    Console forger;
    forger.key = kOtherKey;

    ParamSaveMsg m;
    op.command(robot.io, m, /*tagged=*/false);  // held for its tag, which never comes
    robot.io.serve_params(robot.rig.step);  // between ticks
    forger.save(robot.io);                      // a forged one: refused
    robot.io.serve_params(robot.rig.step);  // between ticks
    EXPECT_FALSE(save_result(robot.io).has_value());
    // Both held saves expire unreleased after kHoldTimeoutUs (any frame runs the expiry).
    CanFrame unknown;
    unknown.id = 0x7FF;  // not in the catalogue
    robot.io.receive(unknown, security::kHoldTimeoutUs + 1);
    EXPECT_EQ(robot.io.auth_counts().untagged, 2u);
    EXPECT_EQ(robot.io.auth_counts().forged, 1u);
    EXPECT_EQ(robot.flash->operations(), ops);
    EXPECT_EQ(robot.io.param_saves_written(), 0u);

    // Unprovisioned (no key): refused as NoKey.
    const std::string keyless_path = temp_flash_path();
    Robot keyless(keyless_path);
    CanIo bare;
    bare.boot_param_store(keyless.flash->device(), kLayout, keyless.rig.step);
    save_result(bare);
    op.save(bare);
    bare.serve_params(keyless.rig.step);  // between ticks
    EXPECT_FALSE(save_result(bare).has_value());
    EXPECT_EQ(bare.auth_counts().no_key, 1u);
    EXPECT_EQ(bare.param_saves_written(), 0u);
    unlink(keyless_path.c_str());
}

TEST_F(CanIoParamSave, AVirginFlashBootsTheDefaultsWithoutAFault) {
    Robot robot(path);
    EXPECT_TRUE(robot.boot.blank);
    EXPECT_EQ(robot.io.param_store_state(), ParamStoreState::Blank);
    EXPECT_DOUBLE_EQ(robot.kp_x(), Q16::from_double(default_params<double>().lf.kp_x).to_double());
    robot.rig.tick(ModeRequest::Posture);
    EXPECT_EQ(robot.rig.out.status.mode, Mode::Posture);
    EXPECT_EQ(robot.rig.out.status.fault, fault_code(FaultFamily::None));
    // A query reports without writing.
    const uint64_t ops = robot.flash->operations();
    Console op;
    op.save(robot.io, /*query=*/true);
    robot.io.serve_params(robot.rig.step);  // between ticks
    const auto r = save_result(robot.io);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->outcome, ParamSaveOutcome::Report);
    EXPECT_EQ(r->store, ParamStoreState::Blank);
    EXPECT_EQ(r->sequence, 0u);
    EXPECT_EQ(robot.flash->operations(), ops);
}

TEST_F(CanIoParamSave, CorruptedBanksBootTheDefaultsAndAreReportedNotLatched) {
    {
        Robot robot(path);
        Console op;
        op.write(robot.io, kKpX, 2.5);
        robot.io.serve_params(robot.rig.step);  // between ticks
        op.save(robot.io);  // slot 0, sequence 1
        robot.io.serve_params(robot.rig.step);  // between ticks
        op.write(robot.io, kKpX, 3.5);
        robot.io.serve_params(robot.rig.step);  // between ticks
        op.save(robot.io);  // slot 1, sequence 2
        robot.io.serve_params(robot.rig.step);  // between ticks
        ASSERT_EQ(robot.io.param_store_sequence(), 2u);
        // One payload bit flipped in each committed record: both fail their CRC.
        std::vector<uint8_t> image = robot.flash->image();
        for (uint32_t slot = 0; slot < 2; ++slot) {
            image[storage::sector_address(kLayout.sector[0]) + slot * storage::kParamSlotBytes +
                  storage::kRecordHeaderBytes + 5] ^= 0x04;
        }
        robot.flash->load_image(image);
    }
    Robot robot(path);
    EXPECT_EQ(robot.boot.outcome, storage::ParamLoadOutcome::Defaults);
    EXPECT_EQ(robot.boot.bad_crc, 2u);
    EXPECT_EQ(robot.io.param_store_state(), ParamStoreState::Corrupt);
    EXPECT_DOUBLE_EQ(robot.kp_x(), Q16::from_double(default_params<double>().lf.kp_x).to_double());
    const auto boot = save_result(robot.io);
    ASSERT_TRUE(boot.has_value());
    EXPECT_EQ(boot->outcome, ParamSaveOutcome::Report);
    EXPECT_EQ(boot->store, ParamStoreState::Corrupt);
    // Reported, not latched: the defaults drive.
    robot.rig.tick(ModeRequest::Posture);
    EXPECT_EQ(robot.rig.out.status.mode, Mode::Posture);
    EXPECT_EQ(robot.rig.out.status.fault, fault_code(FaultFamily::None));
    // Re-saving repairs the store.
    robot.rig.tick(ModeRequest::Idle);
    Console op;
    op.save(robot.io);
    robot.io.serve_params(robot.rig.step);  // between ticks
    const auto saved = save_result(robot.io);
    ASSERT_TRUE(saved.has_value());
    EXPECT_EQ(saved->outcome, ParamSaveOutcome::Saved);
    EXPECT_EQ(saved->store, ParamStoreState::Stored);
    Robot repaired(path);
    EXPECT_EQ(repaired.io.param_store_state(), ParamStoreState::Stored);
}

TEST_F(CanIoParamSave, WithoutAStoreSaveIsAnsweredNoStore) {
    test::Rig<Q16> rig;
    CanIo io;
    io.use_posture_default(rig.step.params().posture_default);
    io.set_auth_key(kKey, kEpoch);
    EXPECT_FALSE(save_result(io).has_value());  // no boot report without a store
    Console op;
    op.save(io);
    io.serve_params(rig.step);  // between ticks
    const auto r = save_result(io);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->outcome, ParamSaveOutcome::NoStore);
    EXPECT_EQ(r->store, ParamStoreState::NoStore);
}

}  // namespace
