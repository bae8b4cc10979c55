// Models of the K64F peripherals the board's FlexCAN and PIT drivers touch, behind the
// register cells of hal/k64f/register_cell.hpp (MHT_K64F_REGISTER_MODEL), so hal/k64f/flexcan.cpp
// and pit_timer.cpp run unchanged on the host. Written from the K64 reference manual
// (K64P144M120SF5RM ch. 40 PIT, ch. 50 FlexCAN) and the mask-set errata. What is modelled:
//   FlexCAN MCR: LPMACK follows MDIS and FRZACK follows FRZ + HALT only after a few MCR reads
//     (the module takes bit times to change mode); SOFTRST clears itself; the ack bits are
//     read-only. CTRL1.CLKSRC changes only in disable mode with LPMACK set (a write at any
//     other time is counted and ignored).
//   The mask registers (RXMGMASK, RX14MASK, RX15MASK, RXFGMASK) start as garbage: they are
//     RAM-backed and undefined after power-up.
//   TX mailboxes: CODE = DATA queues a frame; on an ACKing bus it goes out at once (CODE back
//     to INACTIVE, IFLAG set, recorded in `sent`); with no ACK it stays pending and ESR1 gets
//     ACKERR (cleared by reading ESR1) and FLTCONF = error passive; bus-off: FLTCONF = 1x and
//     BOFFINT. CODE = ABORT on a pending mailbox with MCR.AEN aborts it (CODE reads ABORT,
//     IFLAG set); without AEN it is ignored.
//   PIT: errata e7914 - a write to PIT_MCR as the first PIT_MCR access after SIM_SCGC6[PIT]
//     is set is ignored (MDIS stays 1, its reset value).
// Not modelled: reception, bit timing, interrupts.
#pragma once

#include <cstdint>
#include <vector>

#include "hal/k64f/k64f_registers.hpp"

namespace mht::k64f::test {

enum class Bus : uint8_t { Acked, NoAck, BusOff };

struct BoardModel {
    Sim sim{};
    Pit pit{};
    Port port_b{}, port_c{}, port_e{};
    Gpio gpio_b{}, gpio_c{}, gpio_e{};
    FlexCan can{};

    Bus bus = Bus::Acked;
    uint32_t mode_change_reads = 3;  // MCR reads before an ack bit follows its request
    uint32_t clksrc_writes_outside_disable = 0;
    uint32_t mask_writes_outside_freeze = 0;
    std::vector<uint32_t> sent;  // IDs of frames that went out, in order
    uint32_t aborted = 0;
    bool pit_gate_fresh = false;
    uint32_t pit_mcr_writes_ignored = 0;

    RegisterHooks hooks{this, &BoardModel::on_read, &BoardModel::on_write};

    BoardModel() {
        can.MCR.raw() = 0;  // enabled, running: a warm start (left enabled before a reset of the core)
        can.CTRL1.raw() = 0;  // CLKSRC = oscillator
        for (Reg32* m : {&can.RXMGMASK, &can.RX14MASK, &can.RX15MASK, &can.RXFGMASK}) {
            m->raw() = 0x5A5A5A5Au;
        }
        pit.MCR.raw() = kPitMcrMdis;  // reset value: disabled
        g_register_hooks = &hooks;
    }
    ~BoardModel() { g_register_hooks = nullptr; }
    BoardModel(const BoardModel&) = delete;
    BoardModel& operator=(const BoardModel&) = delete;

    uint32_t code(uint32_t mb) { return can_cs_code_of(can.MB[mb].CS.raw()); }

    // The bus comes back: every pending frame goes out, lowest ID first.
    void deliver_pending() {
        bus = Bus::Acked;
        can.ESR1.raw() &= ~(kCanEsr1FltConfMask | kCanEsr1AckErr);
        for (;;) {
            int best = -1;
            for (uint32_t mb = 8; mb < 16; ++mb) {
                if (code(mb) != kCanCodeTxData) continue;
                if (best < 0 || can.MB[mb].ID.raw() < can.MB[best].ID.raw()) best = static_cast<int>(mb);
            }
            if (best < 0) return;
            transmit(static_cast<uint32_t>(best));
        }
    }

private:
    uint32_t mcr_reads_ = 0;

    bool in_disable() { return (can.MCR.raw() & kCanMcrMdis) && (can.MCR.raw() & kCanMcrLpmAck); }
    bool in_freeze() { return (can.MCR.raw() & kCanMcrFrzAck) != 0; }

    void transmit(uint32_t mb) {
        sent.push_back(can_id_std_of(can.MB[mb].ID.raw()));
        uint32_t& cs = can.MB[mb].CS.raw();
        cs = (cs & ~can_cs_code(0xF)) | can_cs_code(kCanCodeTxInactive);
        can.IFLAG1.raw() |= 1u << mb;
    }

    void queue(uint32_t mb) {
        switch (bus) {
            case Bus::Acked:
                transmit(mb);
                break;
            case Bus::NoAck:
                can.ESR1.raw() = (can.ESR1.raw() & ~kCanEsr1FltConfMask) | kCanEsr1AckErr |
                                 kCanEsr1FltConfPassive;
                break;
            case Bus::BusOff:
                can.ESR1.raw() = (can.ESR1.raw() & ~kCanEsr1FltConfMask) |
                                 kCanEsr1FltConfBusOffBit | kCanEsr1BoffInt;
                break;
        }
    }

    // MCR read: the ack bits move towards what is requested, one step per few reads.
    uint32_t mcr_read(uint32_t& v) {
        const bool want_lpm = (v & kCanMcrMdis) != 0;
        const bool want_frz = !want_lpm && (v & kCanMcrFrz) && (v & kCanMcrHalt);
        const bool lpm = (v & kCanMcrLpmAck) != 0;
        const bool frz = (v & kCanMcrFrzAck) != 0;
        if (want_lpm != lpm || want_frz != frz) {
            if (++mcr_reads_ >= mode_change_reads) {
                mcr_reads_ = 0;
                v = want_lpm ? (v | kCanMcrLpmAck) : (v & ~kCanMcrLpmAck);
                v = want_frz ? (v | kCanMcrFrzAck) : (v & ~kCanMcrFrzAck);
            }
        }
        const uint32_t out = v;
        v &= ~kCanMcrSoftRst;  // soft reset completes
        return out;
    }

    static uint32_t on_read(void* ctx, const void* cell, uint32_t& stored) {
        auto& m = *static_cast<BoardModel*>(ctx);
        if (cell == &m.can.MCR) return m.mcr_read(stored);
        if (cell == &m.can.ESR1) {
            const uint32_t out = stored;
            stored &= ~kCanEsr1AckErr;  // the error bits clear on read
            return out;
        }
        if (cell == &m.pit.MCR) m.pit_gate_fresh = false;
        return stored;
    }

    static void on_write(void* ctx, const void* cell, uint32_t value, uint32_t& stored) {
        auto& m = *static_cast<BoardModel*>(ctx);
        FlexCan& c = m.can;
        constexpr uint32_t kAckBits = kCanMcrLpmAck | kCanMcrFrzAck | kCanMcrNotRdy;
        if (cell == &c.MCR) {
            stored = (value & ~kAckBits) | (stored & kAckBits);
        } else if (cell == &c.CTRL1) {
            if (((value ^ stored) & kCanCtrl1ClkSrcBus) != 0 && !m.in_disable()) {
                ++m.clksrc_writes_outside_disable;
                value = (value & ~kCanCtrl1ClkSrcBus) | (stored & kCanCtrl1ClkSrcBus);
            }
            stored = value;
        } else if (cell == &c.RXMGMASK || cell == &c.RX14MASK || cell == &c.RX15MASK ||
                   cell == &c.RXFGMASK) {
            if (!m.in_freeze()) {
                ++m.mask_writes_outside_freeze;
                return;  // writable only in freeze mode
            }
            stored = value;
        } else if (cell == &c.ESR1) {
            stored &= ~(value & (kCanEsr1BoffInt | 0x3u | (0x3u << 16)));  // w1c flags
        } else if (cell == &c.IFLAG1) {
            stored &= ~value;
        } else if (m.pit_or_sim(cell, value, stored)) {
        } else {
            for (uint32_t mb = 8; mb < 16; ++mb) {
                if (cell != &c.MB[mb].CS) continue;
                const uint32_t code = can_cs_code_of(value);
                if (code == kCanCodeTxAbort) {
                    if (can_cs_code_of(stored) == kCanCodeTxData && (c.MCR.raw() & kCanMcrAen)) {
                        stored = (stored & ~can_cs_code(0xF)) | can_cs_code(kCanCodeTxAbort);
                        c.IFLAG1.raw() |= 1u << mb;
                        ++m.aborted;
                    }
                    return;
                }
                stored = value;
                if (code == kCanCodeTxData) m.queue(mb);
                return;
            }
            stored = value;
        }
    }

    bool pit_or_sim(const void* cell, uint32_t value, uint32_t& stored) {
        if (cell == &sim.SCGC6) {
            if ((value & kScgc6Pit) && !(stored & kScgc6Pit)) pit_gate_fresh = true;
            stored = value;
            return true;
        }
        if (cell == &pit.MCR) {
            if (pit_gate_fresh) {
                pit_gate_fresh = false;
                ++pit_mcr_writes_ignored;
                return true;
            }
            stored = value;
            return true;
        }
        return false;
    }
};

}  // namespace mht::k64f::test
