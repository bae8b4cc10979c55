// The board's FlexCAN, PIT and PROVISION-strap drivers (hal/k64f/flexcan.cpp, pit_timer.cpp,
// provision_strap.cpp, compiled for the register model) against the peripheral models of
// register_model.hpp: issue 18 items 12 (stale transmit buffers aborted after a no-ACK or
// bus-off period), 15 (RX pull-up, LPMACK before CLKSRC, every Rx mask register set, PIT_MCR
// per errata e7914), 9 (the strap read at boot) and 14 (the reset reason, boot_reset.cpp).
#include <gtest/gtest.h>

#include "hal/k64f/boot_reset.hpp"
#include "hal/k64f/flexcan.hpp"
#include "hal/k64f/k64f_registers.hpp"
#include "hal/k64f/pit_timer.hpp"
#include "hal/k64f/provision_strap.hpp"
#include "tests/hal/k64f/register_model.hpp"

namespace mht::k64f {

namespace {
test::BoardModel* g_model = nullptr;
}  // namespace

Sim& sim() { return g_model->sim; }
Pit& pit() { return g_model->pit; }
Port& port_b() { return g_model->port_b; }
Port& port_c() { return g_model->port_c; }
Port& port_e() { return g_model->port_e; }
Gpio& gpio_b() { return g_model->gpio_b; }
Gpio& gpio_c() { return g_model->gpio_c; }
Gpio& gpio_e() { return g_model->gpio_e; }
FlexCan& can0() { return g_model->can; }

namespace {

class BoardDrivers : public testing::Test {
protected:
    BoardDrivers() { g_model = &model; }
    ~BoardDrivers() override { g_model = nullptr; }
    test::BoardModel model;
};

CanFrame frame(uint32_t id) {
    CanFrame f{};
    f.id = id;
    f.dlc = 8;
    return f;
}

constexpr uint32_t kTxMailboxes = 8;  // MB8..15 (flexcan.hpp)

// Item 15: the RX input is pulled up, so without a transceiver it reads recessive.
TEST_F(BoardDrivers, CanRxPinHasThePullUpEnabled) {
    ASSERT_TRUE(can_init());
    const uint32_t pcr = model.port_b.PCR[19].raw();
    EXPECT_EQ((pcr >> 8) & 7u, 2u);  // ALT2: CAN0_RX
    EXPECT_NE(pcr & kPortPcrPe, 0u);
    EXPECT_NE(pcr & kPortPcrPs, 0u);
    EXPECT_EQ((model.port_b.PCR[18].raw() >> 8) & 7u, 2u);  // CAN0_TX
}

// Item 15: CTRL1.CLKSRC is written only once the module acknowledges disable mode (LPMACK);
// from a module left enabled, the old sequence wrote it too early and the write was lost.
TEST_F(BoardDrivers, CanClockSourceWrittenOnlyInAcknowledgedDisableMode) {
    ASSERT_TRUE(can_init());
    EXPECT_EQ(model.clksrc_writes_outside_disable, 0u);
    EXPECT_NE(model.can.CTRL1.raw() & kCanCtrl1ClkSrcBus, 0u);  // the bus clock, as 1 Mbit/s needs
}

// Item 15: every Rx mask register is set (in freeze mode), not only RXFGMASK: they are
// RAM-backed and power up as garbage.
TEST_F(BoardDrivers, CanEveryRxMaskRegisterIsSet) {
    ASSERT_TRUE(can_init());
    constexpr uint32_t kAcceptAll = kCanFifoFilterRtr | kCanFifoFilterIde;
    EXPECT_EQ(model.can.RXMGMASK.raw(), kAcceptAll);
    EXPECT_EQ(model.can.RX14MASK.raw(), kAcceptAll);
    EXPECT_EQ(model.can.RX15MASK.raw(), kAcceptAll);
    EXPECT_EQ(model.can.RXFGMASK.raw(), kAcceptAll);
    EXPECT_EQ(model.mask_writes_outside_freeze, 0u);
}

// Item 12: eight frames queued while nobody ACKs fill every mailbox. At the next tick
// (can_bus_off() before the tick's frames) they are aborted, the tick's fresh frames get the
// mailboxes, and when the bus comes back only the fresh ones go out.
void stale_frames_give_way_to_fresh(test::BoardModel& model, test::Bus dead) {
    ASSERT_TRUE(can_init());
    model.bus = dead;
    for (uint32_t i = 0; i < kTxMailboxes; ++i) ASSERT_TRUE(can_send(frame(0x100 + i)));
    EXPECT_FALSE(can_send(frame(0x1FF)));  // all busy
    const bool off = can_bus_off();  // the next tick
    EXPECT_EQ(off, dead == test::Bus::BusOff);
    EXPECT_EQ(model.aborted, kTxMailboxes);
    for (uint32_t mb = 8; mb < 16; ++mb) EXPECT_EQ(model.code(mb), kCanCodeTxAbort) << mb;
    EXPECT_EQ(can_counters().tx_aborted, kTxMailboxes);
    for (uint32_t i = 0; i < kTxMailboxes; ++i) {
        EXPECT_TRUE(can_send(frame(0x200 + i))) << "fresh frame " << i << " dropped";
    }
    model.deliver_pending();
    ASSERT_EQ(model.sent.size(), kTxMailboxes);
    for (uint32_t i = 0; i < kTxMailboxes; ++i) EXPECT_EQ(model.sent[i], 0x200 + i);
}

TEST_F(BoardDrivers, CanStaleFramesAbortedAfterANoAckPeriod) {
    stale_frames_give_way_to_fresh(model, test::Bus::NoAck);
}

TEST_F(BoardDrivers, CanStaleFramesAbortedAfterBusOff) {
    stale_frames_give_way_to_fresh(model, test::Bus::BusOff);
}

// On a healthy bus nothing is aborted: frames sent are frames delivered.
TEST_F(BoardDrivers, CanNothingAbortedOnAnAckingBus) {
    ASSERT_TRUE(can_init());
    for (int tick = 0; tick < 3; ++tick) {
        EXPECT_FALSE(can_bus_off());
        for (uint32_t i = 0; i < 20; ++i) ASSERT_TRUE(can_send(frame(0x300 + i)));
    }
    EXPECT_EQ(model.aborted, 0u);
    EXPECT_EQ(model.sent.size(), 60u);
}

// Item 15: errata e7914 - the first PIT_MCR write after ungating the clock is ignored; the
// driver reads PIT_MCR first, so the module is enabled (MDIS = 0) and frozen under debug.
TEST_F(BoardDrivers, PitEnabledDespiteErrata7914) {
    pit_init(100);
    EXPECT_EQ(model.pit_mcr_writes_ignored, 0u);
    EXPECT_EQ(model.pit.MCR.raw() & kPitMcrMdis, 0u);
    EXPECT_NE(model.pit.MCR.raw() & kPitMcrFrz, 0u);
    EXPECT_EQ(model.pit.CH[0].LDVAL.raw(), 60'000'000u / 100u - 1u);
}

// Item 9: the strap is SW2 (PTC6, active low) with its pull-up: set only when held low.
TEST_F(BoardDrivers, ProvisionStrapReadsSw2ActiveLowWithItsPullUp) {
    model.gpio_c.PDIR.raw() = 0xFFFFFFFFu;  // released: pulled up
    EXPECT_FALSE(provision_strap_set());
    const uint32_t pcr = model.port_c.PCR[6].raw();
    EXPECT_EQ((pcr >> 8) & 7u, 1u);  // GPIO
    EXPECT_NE(pcr & kPortPcrPe, 0u);
    EXPECT_NE(pcr & kPortPcrPs, 0u);
    EXPECT_EQ(model.gpio_c.PDDR.raw() & (1u << 6), 0u);  // input
    EXPECT_NE(model.sim.SCGC5.raw() & kScgc5PortC, 0u);
    model.gpio_c.PDIR.raw() = ~(1u << 6);  // SW2 held
    EXPECT_TRUE(provision_strap_set());
}

// Item 14: the reason reported at boot, from the RCM and the fault record.
TEST(BootReset, FaultRecordNamesTheSoftwareResetAndPowerOnWins) {
    using can::ResetReason;
    const runtime::FaultRecord none{};
    const runtime::FaultRecord hard{runtime::FaultKind::HardFault, 0x1234};
    const runtime::FaultRecord nmi{runtime::FaultKind::Nmi, 0x0ABC};
    EXPECT_EQ(boot_reset(0, kRcmSrs1Sw, hard).reason, ResetReason::HardFault);
    EXPECT_EQ(boot_reset(0, kRcmSrs1Sw, hard).fault_pc, 0x1234u);
    EXPECT_EQ(boot_reset(0, kRcmSrs1Sw, nmi).reason, ResetReason::Nmi);
    EXPECT_EQ(boot_reset(kRcmSrs0Por | kRcmSrs0Lvd, 0, hard).reason, ResetReason::PowerOn);
    EXPECT_EQ(boot_reset(0, kRcmSrs1Lockup, none).reason, ResetReason::Lockup);
    EXPECT_EQ(boot_reset(kRcmSrs0Wdog, 0, none).reason, ResetReason::Watchdog);
    EXPECT_EQ(boot_reset(0, kRcmSrs1Sw, none).reason, ResetReason::Software);
    EXPECT_EQ(boot_reset(kRcmSrs0Pin, 0, none).reason, ResetReason::Pin);
    EXPECT_EQ(boot_reset(0, 0, none).reason, ResetReason::Other);
}

}  // namespace
}  // namespace mht::k64f
