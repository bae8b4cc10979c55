#include "hal/k64f/flexcan.hpp"

#include "hal/k64f/clock.hpp"
#include "hal/k64f/k64f_registers.hpp"

namespace mht::k64f {
namespace {

constexpr uint32_t kBitRate = 1'000'000;
constexpr uint32_t kPrescaler = 4;
constexpr uint32_t kPropSegTq = 6;
constexpr uint32_t kPhaseSeg1Tq = 5;
constexpr uint32_t kPhaseSeg2Tq = 3;
constexpr uint32_t kResyncJumpTq = 3;
constexpr uint32_t kQuantaPerBit = 1 + kPropSegTq + kPhaseSeg1Tq + kPhaseSeg2Tq;
static_assert(kBusClockHz / kPrescaler / kQuantaPerBit == kBitRate, "1 Mbit/s exactly");
static_assert(kBusClockHz % (kPrescaler * kQuantaPerBit) == 0, "no bit-rate error");
static_assert(kResyncJumpTq <= kPhaseSeg2Tq, "RJW <= PSEG2 (CAN 2.0)");

constexpr uint32_t kFirstTxMailbox = 8;  // MB0..7 belong to the Rx FIFO with 8 filters
constexpr uint32_t kLastMailbox = 15;
constexpr uint32_t kTxPin = 18;  // PTB18
constexpr uint32_t kRxPin = 19;  // PTB19
constexpr uint32_t kCanAlt = 2;
constexpr uint32_t kWaitIterations = 100'000;  // ~1 ms at 120 MHz; mode changes take bits

CanCounters counters;

template <class Done>
bool wait_until(Done done) {
    for (uint32_t i = 0; i < kWaitIterations; ++i) {
        if (done()) return true;
    }
    return false;
}

uint32_t pack(const uint8_t* b) {
    return (uint32_t{b[0]} << 24) | (uint32_t{b[1]} << 16) | (uint32_t{b[2]} << 8) | b[3];
}

void unpack(uint32_t word, uint8_t* b) {
    b[0] = static_cast<uint8_t>(word >> 24);
    b[1] = static_cast<uint8_t>(word >> 16);
    b[2] = static_cast<uint8_t>(word >> 8);
    b[3] = static_cast<uint8_t>(word);
}

// A TX mailbox may take a frame: inactive (sent, or never used), or its frame was aborted.
bool tx_mailbox_free(uint32_t code) { return code == kCanCodeTxInactive || code == kCanCodeTxAbort; }

void abort_pending_tx(FlexCan& c) {
    for (uint32_t mb = kFirstTxMailbox; mb <= kLastMailbox; ++mb) {
        if (can_cs_code_of(c.MB[mb].CS) != kCanCodeTxData) continue;
        // With MCR.AEN the controller aborts it (CODE reads ABORT) or, if it was already on
        // the wire and got through, completes it (TX_INACTIVE); either way the MB is free.
        c.MB[mb].CS = can_cs_code(kCanCodeTxAbort);
        ++counters.tx_aborted;
    }
}

}  // namespace

bool can_init() {
    sim().SCGC6 = sim().SCGC6 | kScgc6FlexCan0;
    sim().SCGC5 = sim().SCGC5 | kScgc5PortB;
    port_b().PCR[kTxPin] = port_pcr_mux(kCanAlt);
    // Pull-up on RX: without a transceiver (or with it unpowered) the input floats, and a
    // floating RX is read as traffic and errors; pulled up it reads recessive (idle bus).
    port_b().PCR[kRxPin] = port_pcr_mux(kCanAlt) | kPortPcrPe | kPortPcrPs;

    FlexCan& c = can0();
    // The clock source may only change in disable mode, which the module has entered only
    // once it acknowledges (LPMACK); writing CLKSRC before that is ignored or corrupts it.
    c.MCR = c.MCR | kCanMcrMdis;
    if (!wait_until([&] { return (c.MCR & kCanMcrLpmAck) != 0; })) return false;
    c.CTRL1 = kCanCtrl1ClkSrcBus;
    c.MCR = c.MCR & ~kCanMcrMdis;
    if (!wait_until([&] { return (c.MCR & kCanMcrLpmAck) == 0; })) return false;

    c.MCR = c.MCR | kCanMcrSoftRst;
    if (!wait_until([&] { return (c.MCR & kCanMcrSoftRst) == 0; })) return false;

    c.MCR = c.MCR | kCanMcrFrz | kCanMcrHalt;
    if (!wait_until([&] { return (c.MCR & kCanMcrFrzAck) != 0; })) return false;

    // Rx FIFO, no self reception, 16 mailboxes, filter format A, legacy (global) masks, and
    // transmit abort (can_bus_off() aborts frames a dead bus left pending).
    c.MCR = kCanMcrFrz | kCanMcrHalt | kCanMcrRfen | kCanMcrSrxDis | kCanMcrSupv | kCanMcrAen |
            can_mcr_maxmb(kLastMailbox);
    c.CTRL1 = can_ctrl1_presdiv(kPrescaler - 1) | can_ctrl1_rjw(kResyncJumpTq - 1) |
              can_ctrl1_pseg1(kPhaseSeg1Tq - 1) | can_ctrl1_pseg2(kPhaseSeg2Tq - 1) |
              kCanCtrl1ClkSrcBus | can_ctrl1_propseg(kPropSegTq - 1);
    // CTRL1.BOFFREC (kCanCtrl1BoffRec) left 0: automatic bus-off recovery, reported by
    // can_bus_off().
    c.CTRL2 = 0;  // RFFN = 0: 8 filter elements

    // Accept every standard data frame: filters say RTR = 0, IDE = 0; the mask compares only
    // those two bits, so every 11-bit ID passes.
    Reg32* filters = can0_fifo_filters();
    for (uint32_t i = 0; i < 8; ++i) filters[i] = 0;
    // The mask registers are RAM-backed: undefined after power-up, untouched by soft reset.
    // Which one applies to which FIFO filter element depends on the configuration, so every
    // one gets the same "compare RTR and IDE only" mask (in the MB format those are not ID
    // bits either: an Rx MB would accept every ID too).
    constexpr uint32_t kAcceptAllStandard = kCanFifoFilterRtr | kCanFifoFilterIde;
    c.RXMGMASK = kAcceptAllStandard;
    c.RX14MASK = kAcceptAllStandard;
    c.RX15MASK = kAcceptAllStandard;
    c.RXFGMASK = kAcceptAllStandard;

    for (uint32_t mb = kFirstTxMailbox; mb <= kLastMailbox; ++mb) {
        c.MB[mb].CS = can_cs_code(kCanCodeTxInactive);
        c.MB[mb].ID = 0;
        c.MB[mb].WORD0 = 0;
        c.MB[mb].WORD1 = 0;
    }
    c.IMASK1 = 0;
    c.IFLAG1 = 0xFFFFFFFFu;

    c.MCR = c.MCR & ~(kCanMcrFrz | kCanMcrHalt);
    if (!wait_until([&] { return (c.MCR & kCanMcrFrzAck) == 0; })) return false;
    counters = CanCounters{};
    return true;
}

bool can_receive(CanFrame& frame) {
    FlexCan& c = can0();
    if ((c.IFLAG1 & kCanIflag1FifoOverflow) != 0) {
        ++counters.rx_fifo_overflows;
        c.IFLAG1 = kCanIflag1FifoOverflow;
    }
    if ((c.IFLAG1 & kCanIflag1FifoAvailable) == 0) return false;
    // The FIFO output is MB0: reading CS locks it, reading TIMER unlocks it, and writing the
    // "frame available" flag pops the FIFO.
    const uint32_t cs = c.MB[0].CS;
    frame.id = can_id_std_of(c.MB[0].ID);
    const uint32_t dlc = can_cs_dlc_of(cs);
    frame.dlc = static_cast<uint8_t>(dlc > 8 ? 8 : dlc);
    unpack(c.MB[0].WORD0, &frame.data[0]);
    unpack(c.MB[0].WORD1, &frame.data[4]);
    touch(c.TIMER);
    c.IFLAG1 = kCanIflag1FifoAvailable | kCanIflag1FifoWarning;
    ++counters.received;
    return true;
}

bool can_send(const CanFrame& frame) {
    if (frame.id > can::kMaxStandardId || frame.dlc > can::kMaxDlc) {
        ++counters.tx_invalid;
        return false;
    }
    FlexCan& c = can0();
    for (uint32_t mb = kFirstTxMailbox; mb <= kLastMailbox; ++mb) {
        CanMessageBuffer& box = c.MB[mb];
        if (!tx_mailbox_free(can_cs_code_of(box.CS))) continue;
        c.IFLAG1 = 1u << mb;
        box.ID = can_id_std(frame.id);
        box.WORD0 = pack(&frame.data[0]);
        box.WORD1 = pack(&frame.data[4]);
        box.CS = can_cs_code(kCanCodeTxData) | can_cs_dlc(frame.dlc);
        ++counters.sent;
        return true;
    }
    ++counters.tx_no_mailbox;
    return false;
}

bool can_bus_off() {
    FlexCan& c = can0();
    const uint32_t esr1 = c.ESR1;  // also clears ACKERR
    const bool entered = (esr1 & kCanEsr1BoffInt) != 0;
    if (entered) {
        c.ESR1 = kCanEsr1BoffInt;  // write 1 to clear; the other flags are not touched
        ++counters.bus_off_events;
    }
    const bool bus_off = entered || (esr1 & kCanEsr1FltConfBusOffBit) != 0;
    // Frames still pending from an earlier tick while nobody ACKs (or the node is error
    // passive or bus-off) are stale: abort them, so this tick's fresh frames get the
    // mailboxes instead of queueing behind old ones.
    if (bus_off || (esr1 & (kCanEsr1AckErr | kCanEsr1FltConfMask)) != 0) abort_pending_tx(c);
    return bus_off;
}

CanCounters can_counters() { return counters; }

}  // namespace mht::k64f
