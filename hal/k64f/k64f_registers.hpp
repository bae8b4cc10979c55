// Kinetis K64 (MK64FN1M0VLL12 on the FRDM-K64F) peripheral registers used by the board HAL
// and the startup code, written from the K64 Sub-Family Reference Manual (K64P144M120SF5RM).
// The one place register addresses and bit fields live; every layout is checked by
// static_assert against the manual's offsets. Core (ARMv7-M) registers: toolchain/armv7m.hpp.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/k64f/register_cell.hpp"

namespace mht::k64f {

// ---- SIM: system integration module, 0x40047000 (RM ch. 12) ----
struct Sim {
    Reg32 SOPT1;  // 0x0000
    Reg32 SOPT1CFG;
    uint32_t reserved_0[1023];
    Reg32 SOPT2;  // 0x1004
    uint32_t reserved_1;
    Reg32 SOPT4;  // 0x100C
    Reg32 SOPT5;
    uint32_t reserved_2;
    Reg32 SOPT7;  // 0x1018
    uint32_t reserved_3[2];
    Reg32 SDID;   // 0x1024
    Reg32 SCGC1;  // 0x1028
    Reg32 SCGC2;
    Reg32 SCGC3;
    Reg32 SCGC4;  // 0x1034
    Reg32 SCGC5;  // 0x1038: port clock gates
    Reg32 SCGC6;  // 0x103C: FlexCAN0, PIT, FTF clock gates
    Reg32 SCGC7;
    Reg32 CLKDIV1;  // 0x1044: core/bus/FlexBus/flash dividers
};
static_assert(offsetof(Sim, SOPT2) == 0x1004, "SIM layout");
static_assert(offsetof(Sim, SCGC5) == 0x1038, "SIM layout");
static_assert(offsetof(Sim, SCGC6) == 0x103C, "SIM layout");
static_assert(offsetof(Sim, CLKDIV1) == 0x1044, "SIM layout");

constexpr uint32_t kScgc5PortB = 1u << 10;
constexpr uint32_t kScgc5PortC = 1u << 11;
constexpr uint32_t kScgc5PortE = 1u << 13;
constexpr uint32_t kScgc6FlexCan0 = 1u << 4;
constexpr uint32_t kScgc6Pit = 1u << 23;

// CLKDIV1: OUTDIV1 core/system [31:28], OUTDIV2 bus [27:24], OUTDIV3 FlexBus [23:20],
// OUTDIV4 flash [19:16]; each divides MCGOUTCLK by (value + 1).
constexpr uint32_t clkdiv1(uint32_t core, uint32_t bus, uint32_t flexbus, uint32_t flash) {
    return ((core - 1u) << 28) | ((bus - 1u) << 24) | ((flexbus - 1u) << 20) |
           ((flash - 1u) << 16);
}

// ---- MCG: multipurpose clock generator, 0x40064000 (RM ch. 25) ----
struct Mcg {
    volatile uint8_t C1;  // 0x0 CLKS [7:6], FRDIV [5:3], IREFS [2]
    volatile uint8_t C2;  // 0x1 RANGE0 [5:4], HGO0 [3], EREFS0 [2]
    volatile uint8_t C3;
    volatile uint8_t C4;
    volatile uint8_t C5;  // 0x4 PLLCLKEN0 [6], PRDIV0 [4:0]: divide by PRDIV0 + 1
    volatile uint8_t C6;  // 0x5 PLLS [6], VDIV0 [4:0]: multiply by VDIV0 + 24
    volatile uint8_t S;   // 0x6 LOCK0 [6], PLLST [5], IREFST [4], CLKST [3:2], OSCINIT0 [1]
    uint8_t reserved_0;
    volatile uint8_t SC;
    uint8_t reserved_1;
    volatile uint8_t ATCVH;
    volatile uint8_t ATCVL;
    volatile uint8_t C7;  // 0xC OSCSEL [1:0]: 0 = OSCCLK0 (the 50 MHz EXTAL0 input)
    volatile uint8_t C8;
};
static_assert(offsetof(Mcg, S) == 0x6, "MCG layout");
static_assert(offsetof(Mcg, C7) == 0xC, "MCG layout");

constexpr uint8_t mcg_c1_clks(uint8_t v) { return static_cast<uint8_t>(v << 6); }
constexpr uint8_t mcg_c1_frdiv(uint8_t v) { return static_cast<uint8_t>(v << 3); }
constexpr uint8_t kMcgC1Irefs = 1u << 2;
constexpr uint8_t mcg_c2_range(uint8_t v) { return static_cast<uint8_t>(v << 4); }
constexpr uint8_t kMcgC2Erefs = 1u << 2;  // 1 = crystal oscillator, 0 = external clock in
constexpr uint8_t kMcgC2Fcftrim = 1u << 6;  // factory trim of the fast IRC: preserve
constexpr uint8_t kMcgC6Plls = 1u << 6;
constexpr uint8_t kMcgSLock0 = 1u << 6;
constexpr uint8_t kMcgSPllst = 1u << 5;
constexpr uint8_t kMcgSIrefst = 1u << 4;
constexpr uint8_t kMcgSClkstMask = 3u << 2;
constexpr uint8_t kMcgSClkstExternal = 2u << 2;
constexpr uint8_t kMcgSClkstPll = 3u << 2;

// ---- WDOG: watchdog, 0x40052000 (RM ch. 23); 16-bit registers, 16-bit accesses only ----
struct Wdog {
    volatile uint16_t STCTRLH;  // 0x00
    volatile uint16_t STCTRLL;  // 0x02
    volatile uint16_t TOVALH;   // 0x04 timeout, high half
    volatile uint16_t TOVALL;   // 0x06 timeout, low half
    volatile uint16_t WINH;
    volatile uint16_t WINL;
    volatile uint16_t REFRESH;  // 0x0C 0xA602 then 0xB480
    volatile uint16_t UNLOCK;   // 0x0E 0xC520 then 0xD928
    volatile uint16_t TMROUTH;
    volatile uint16_t TMROUTL;
    volatile uint16_t RSTCNT;   // 0x14 count of watchdog resets (write 1s to clear)
    volatile uint16_t PRESC;    // 0x16 PRESCVAL [10:8]: clock / (PRESCVAL + 1); reset 0x0400
};
static_assert(offsetof(Wdog, REFRESH) == 0x0C, "WDOG layout");
static_assert(offsetof(Wdog, UNLOCK) == 0x0E, "WDOG layout");
static_assert(offsetof(Wdog, PRESC) == 0x16, "WDOG layout");

constexpr uint16_t kWdogStctrlhWdogen = 1u << 0;
constexpr uint16_t kWdogStctrlhClksrcAlt = 1u << 1;  // 0 = LPO 1 kHz, 1 = bus clock
constexpr uint16_t kWdogStctrlhAllowUpdate = 1u << 4;
constexpr uint16_t kWdogStctrlhDbgen = 1u << 5;
constexpr uint16_t kWdogStctrlhStopen = 1u << 6;
constexpr uint16_t kWdogStctrlhWaiten = 1u << 7;
constexpr uint16_t kWdogStctrlhReserved8 = 1u << 8;  // reads 1; written 1 as at reset
constexpr uint16_t kWdogUnlockKey1 = 0xC520u;
constexpr uint16_t kWdogUnlockKey2 = 0xD928u;
constexpr uint16_t kWdogRefreshKey1 = 0xA602u;
constexpr uint16_t kWdogRefreshKey2 = 0xB480u;

// ---- RCM: reset control module, 0x4007F000 (RM ch. 14); 8-bit registers ----
struct Rcm {
    volatile uint8_t SRS0;  // 0x00 system reset status 0 (the sources of the last reset)
    volatile uint8_t SRS1;  // 0x01 system reset status 1
};
static_assert(offsetof(Rcm, SRS1) == 0x01, "RCM layout");
constexpr uint8_t kRcmSrs0Lvd = 1u << 1;   // low-voltage detect (also set at power-on)
constexpr uint8_t kRcmSrs0Wdog = 1u << 5;  // watchdog timeout
constexpr uint8_t kRcmSrs0Pin = 1u << 6;   // the RESET pin (the board's reset button)
constexpr uint8_t kRcmSrs0Por = 1u << 7;   // power-on
constexpr uint8_t kRcmSrs1Lockup = 1u << 1;  // the core locked up (a fault while faulting)
constexpr uint8_t kRcmSrs1Sw = 1u << 2;      // AIRCR.SYSRESETREQ (the fault handlers' reset)

// ---- PIT: periodic interrupt timer, 0x40037000 (RM ch. 40); clocked by the bus clock ----
struct PitChannel {
    Reg32 LDVAL;  // reload
    Reg32 CVAL;   // counts down
    Reg32 TCTRL;  // TEN [0], TIE [1], CHN [2] (chain to the previous channel)
    Reg32 TFLG;   // TIF [0], write 1 to clear
};
struct Pit {
    Reg32 MCR;  // MDIS [1], FRZ [0]
    uint32_t reserved_0[63];
    PitChannel CH[4];       // 0x100 + 0x10 n
};
static_assert(offsetof(Pit, CH) == 0x100, "PIT layout");
static_assert(sizeof(PitChannel) == 0x10, "PIT layout");

constexpr uint32_t kPitMcrFrz = 1u << 0;  // timers stop while the debugger halts the core
constexpr uint32_t kPitMcrMdis = 1u << 1;
constexpr uint32_t kPitTctrlTen = 1u << 0;
constexpr uint32_t kPitTctrlChn = 1u << 2;
constexpr uint32_t kPitTflgTif = 1u << 0;

// ---- PORT: pin control, PORTA 0x40049000 + 0x1000 n (RM ch. 11) ----
struct Port {
    Reg32 PCR[32];  // MUX [10:8]
    Reg32 GPCLR;
    Reg32 GPCHR;
    uint32_t reserved_0[6];
    Reg32 ISFR;  // 0xA0
};
static_assert(offsetof(Port, ISFR) == 0xA0, "PORT layout");

constexpr uint32_t port_pcr_mux(uint32_t alt) { return (alt & 7u) << 8; }
constexpr uint32_t kPortPcrPe = 1u << 1;  // pull enable
constexpr uint32_t kPortPcrPs = 1u << 0;  // pull select: 1 = pull-up

// ---- GPIO, PTA 0x400FF000 + 0x40 n (RM ch. 55) ----
struct Gpio {
    Reg32 PDOR;
    Reg32 PSOR;  // set
    Reg32 PCOR;  // clear
    Reg32 PTOR;  // toggle
    Reg32 PDIR;
    Reg32 PDDR;  // 1 = output
};
static_assert(offsetof(Gpio, PDDR) == 0x14, "GPIO layout");

// ---- FlexCAN0, 0x40024000 (RM ch. 50); 16 message buffers ----
struct CanMessageBuffer {
    Reg32 CS;     // CODE [27:24], SRR [22], IDE [21], RTR [20], DLC [19:16], TIME [15:0]
    Reg32 ID;     // standard ID in [28:18]
    Reg32 WORD0;  // data bytes 0..3, byte 0 in [31:24]
    Reg32 WORD1;  // data bytes 4..7
};
struct FlexCan {
    Reg32 MCR;       // 0x00
    Reg32 CTRL1;     // 0x04
    Reg32 TIMER;     // 0x08
    uint32_t reserved_0;
    Reg32 RXMGMASK;  // 0x10
    Reg32 RX14MASK;
    Reg32 RX15MASK;
    Reg32 ECR;       // 0x1C error counters
    Reg32 ESR1;      // 0x20 FLTCONF [5:4]
    uint32_t reserved_1;
    Reg32 IMASK1;    // 0x28
    uint32_t reserved_2;
    Reg32 IFLAG1;    // 0x30 write 1 to clear
    Reg32 CTRL2;     // 0x34 RFFN [27:24]
    Reg32 ESR2;
    uint32_t reserved_3[2];
    Reg32 CRCR;      // 0x44
    Reg32 RXFGMASK;  // 0x48 Rx FIFO global mask
    Reg32 RXFIR;     // 0x4C
    uint32_t reserved_4[12];
    CanMessageBuffer MB[16];     // 0x80
    uint32_t reserved_5[448];
    Reg32 RXIMR[16];  // 0x880
};
static_assert(offsetof(FlexCan, ESR1) == 0x20, "FlexCAN layout");
static_assert(offsetof(FlexCan, IFLAG1) == 0x30, "FlexCAN layout");
static_assert(offsetof(FlexCan, RXFGMASK) == 0x48, "FlexCAN layout");
static_assert(offsetof(FlexCan, MB) == 0x80, "FlexCAN layout");
static_assert(offsetof(FlexCan, RXIMR) == 0x880, "FlexCAN layout");

constexpr uint32_t kCanMcrMdis = 1u << 31;
constexpr uint32_t kCanMcrFrz = 1u << 30;
constexpr uint32_t kCanMcrRfen = 1u << 29;  // Rx FIFO in MB0..5, ID filters in MB6..7
constexpr uint32_t kCanMcrHalt = 1u << 28;
constexpr uint32_t kCanMcrNotRdy = 1u << 27;
constexpr uint32_t kCanMcrSoftRst = 1u << 25;
constexpr uint32_t kCanMcrFrzAck = 1u << 24;
constexpr uint32_t kCanMcrSupv = 1u << 23;
constexpr uint32_t kCanMcrLpmAck = 1u << 20;
constexpr uint32_t kCanMcrSrxDis = 1u << 17;  // do not receive our own frames
constexpr uint32_t kCanMcrAen = 1u << 12;     // abort enable: CODE = ABORT aborts a pending TX
constexpr uint32_t can_mcr_maxmb(uint32_t last) { return last & 0x7Fu; }

constexpr uint32_t can_ctrl1_presdiv(uint32_t v) { return v << 24; }
constexpr uint32_t can_ctrl1_rjw(uint32_t v) { return v << 22; }
constexpr uint32_t can_ctrl1_pseg1(uint32_t v) { return v << 19; }
constexpr uint32_t can_ctrl1_pseg2(uint32_t v) { return v << 16; }
constexpr uint32_t kCanCtrl1ClkSrcBus = 1u << 13;  // 1 = peripheral (bus) clock
constexpr uint32_t can_ctrl1_propseg(uint32_t v) { return v; }

constexpr uint32_t kCanEsr1FltConfMask = 3u << 4;  // 00 active, 01 passive, 1x bus off
constexpr uint32_t kCanEsr1FltConfBusOffBit = 2u << 4;
constexpr uint32_t kCanEsr1BoffInt = 1u << 2;  // entered bus-off since cleared (write 1 to clear)
constexpr uint32_t kCanEsr1FltConfPassive = 1u << 4;  // error passive (FLTCONF = 01)
constexpr uint32_t kCanEsr1AckErr = 1u << 13;  // a transmitted frame got no ACK (cleared by the read)
constexpr uint32_t kCanCtrl1BoffRec = 1u << 6;  // 1 = automatic bus-off recovery disabled

constexpr uint32_t kCanIflag1FifoAvailable = 1u << 5;
constexpr uint32_t kCanIflag1FifoWarning = 1u << 6;
constexpr uint32_t kCanIflag1FifoOverflow = 1u << 7;

constexpr uint32_t can_cs_code(uint32_t v) { return (v & 0xFu) << 24; }
constexpr uint32_t can_cs_code_of(uint32_t cs) { return (cs >> 24) & 0xFu; }
constexpr uint32_t can_cs_dlc(uint32_t v) { return (v & 0xFu) << 16; }
constexpr uint32_t can_cs_dlc_of(uint32_t cs) { return (cs >> 16) & 0xFu; }
constexpr uint32_t kCanCsIde = 1u << 21;
constexpr uint32_t kCanCsRtr = 1u << 20;
constexpr uint32_t can_id_std(uint32_t id) { return (id & 0x7FFu) << 18; }
constexpr uint32_t can_id_std_of(uint32_t reg) { return (reg >> 18) & 0x7FFu; }

constexpr uint32_t kCanCodeRxInactive = 0x0u;
constexpr uint32_t kCanCodeTxInactive = 0x8u;
constexpr uint32_t kCanCodeTxData = 0xCu;  // transmit once, then back to TxInactive
constexpr uint32_t kCanCodeTxAbort = 0x9u;  // written: abort the pending frame; read: aborted

// Rx FIFO ID filter table (format A, one ID per element) in the MB6..7 area: RTR [31],
// IDE [30], standard ID [29:19].
constexpr uint32_t kCanFifoFilterRtr = 1u << 31;
constexpr uint32_t kCanFifoFilterIde = 1u << 30;

// ---- Peripheral instances ----
#ifdef MHT_K64F_REGISTER_MODEL
// Host tests of the drivers define these over their models (register_cell.hpp).
Sim& sim();
Pit& pit();
Port& port_b();
Port& port_c();
Port& port_e();
Gpio& gpio_b();
Gpio& gpio_c();
Gpio& gpio_e();
FlexCan& can0();
Mcg& mcg();
Wdog& wdog();
Rcm& rcm();
#else
inline Rcm& rcm() { return *reinterpret_cast<Rcm*>(0x4007F000u); }
inline Sim& sim() { return *reinterpret_cast<Sim*>(0x40047000u); }
inline Mcg& mcg() { return *reinterpret_cast<Mcg*>(0x40064000u); }
inline Wdog& wdog() { return *reinterpret_cast<Wdog*>(0x40052000u); }
inline Pit& pit() { return *reinterpret_cast<Pit*>(0x40037000u); }
inline Port& port_b() { return *reinterpret_cast<Port*>(0x4004A000u); }
inline Port& port_c() { return *reinterpret_cast<Port*>(0x4004B000u); }
inline Port& port_e() { return *reinterpret_cast<Port*>(0x4004D000u); }
inline Gpio& gpio_b() { return *reinterpret_cast<Gpio*>(0x400FF040u); }
inline Gpio& gpio_c() { return *reinterpret_cast<Gpio*>(0x400FF080u); }
inline Gpio& gpio_e() { return *reinterpret_cast<Gpio*>(0x400FF100u); }
inline FlexCan& can0() { return *reinterpret_cast<FlexCan*>(0x40024000u); }
#endif

// Rx FIFO filter table: 8 elements in the MB6..7 area (CAN0 base + 0xE0).
inline Reg32* can0_fifo_filters() { return &can0().MB[6].CS; }
static_assert(offsetof(FlexCan, MB) + 6 * sizeof(CanMessageBuffer) == 0xE0, "filter table at 0xE0");

// ---- Flash configuration field, 0x400..0x40F (RM 29.3.1) ----
// Loaded by the flash controller at every reset. FSEC = 0xFE is "unsecured, mass erase
// enabled, backdoor key disabled, factory access granted"; FSEC[1:0] = 0b10 is the only
// unsecured code. A secured chip with mass erase disabled can never be reprogrammed.
struct FlashConfigField {
    uint8_t backdoor_key[8];  // 0x400..0x407
    uint8_t fprot[4];         // 0x408..0x40B FPROT3..FPROT0; 1 bits = region unprotected
    uint8_t fsec;             // 0x40C
    uint8_t fopt;             // 0x40D 0xFF: normal boot, NMI pin and EzPort enabled
    uint8_t feprot;           // 0x40E
    uint8_t fdprot;           // 0x40F
};
static_assert(sizeof(FlashConfigField) == 16, "the flash configuration field is 16 bytes");
static_assert(offsetof(FlashConfigField, fsec) == 0xC, "FSEC at 0x40C");

constexpr uint8_t kFsecUnsecured = 0xFE;

// ---- FTFE flash memory module, 0x40020000 (RM ch. 29) ----
// The FCCOB bytes are big-endian within each 32-bit word: FCCOB3 is at the lowest address of
// the first word and FCCOB0 (the command) at its highest, so they are declared byte by byte
// in address order. FCCOB0 = command, FCCOB1..3 = flash address [23:16], [15:8], [7:0],
// FCCOB4..B = the phrase's bytes for Program Phrase (byte 4 is programmed to address + 3,
// see ftfe_flash.cpp).
struct Ftfe {
    volatile uint8_t FSTAT;   // 0x00
    volatile uint8_t FCNFG;   // 0x01
    volatile uint8_t FSEC;    // 0x02
    volatile uint8_t FOPT;    // 0x03
    volatile uint8_t FCCOB3;  // 0x04
    volatile uint8_t FCCOB2;  // 0x05
    volatile uint8_t FCCOB1;  // 0x06
    volatile uint8_t FCCOB0;  // 0x07
    volatile uint8_t FCCOB7;  // 0x08
    volatile uint8_t FCCOB6;  // 0x09
    volatile uint8_t FCCOB5;  // 0x0A
    volatile uint8_t FCCOB4;  // 0x0B
    volatile uint8_t FCCOBB;  // 0x0C
    volatile uint8_t FCCOBA;  // 0x0D
    volatile uint8_t FCCOB9;  // 0x0E
    volatile uint8_t FCCOB8;  // 0x0F
};
static_assert(offsetof(Ftfe, FCCOB3) == 0x04, "FTFE layout");
static_assert(offsetof(Ftfe, FCCOB0) == 0x07, "FTFE layout");
static_assert(offsetof(Ftfe, FCCOB4) == 0x0B, "FTFE layout");
static_assert(offsetof(Ftfe, FCCOB8) == 0x0F, "FTFE layout");
static_assert(sizeof(Ftfe) == 0x10, "FTFE layout");

constexpr uint8_t kFstatCcif = 1u << 7;     // command complete (write 1 to launch)
constexpr uint8_t kFstatRdcolerr = 1u << 6; // a read collided with a running command
constexpr uint8_t kFstatAccerr = 1u << 5;   // access error (write 1 to clear)
constexpr uint8_t kFstatFpviol = 1u << 4;   // protection violation (write 1 to clear)
constexpr uint8_t kFstatMgstat0 = 1u << 0;  // the command's verify failed
constexpr uint8_t kFtfeCmdProgramPhrase = 0x07;
constexpr uint8_t kFtfeCmdEraseSector = 0x09;

inline Ftfe& ftfe() { return *reinterpret_cast<Ftfe*>(0x40020000u); }
// The persisted-records window of program flash (toolchain/k64f.ld FLASH_STORAGE), read
// through the memory map at its own address; hal/k64f/ftfe_flash.cpp checks it against
// kStorageBase.
constexpr uint32_t kFlashStorageAddress = 0x000FB000u;
inline const volatile uint8_t* flash_storage() {
    return reinterpret_cast<const volatile uint8_t*>(0x000FB000u);
}

// ---- FMC flash memory controller, 0x4001F000 (RM ch. 28) ----
// Its cache and prefetch buffers may hold flash contents from before an erase or a program:
// invalidated after every FTFE command so reads see the new bytes.
struct Fmc {
    Reg32 PFAPR;   // 0x00
    Reg32 PFB0CR;  // 0x04
    Reg32 PFB1CR;  // 0x08
};
static_assert(offsetof(Fmc, PFB0CR) == 0x04, "FMC layout");
constexpr uint32_t kFmcPfb0crCinvWay = 0xFu << 20;  // invalidate all four cache ways
constexpr uint32_t kFmcPfb0crSBInv = 1u << 19;      // invalidate the prefetch buffers
inline Fmc& fmc() { return *reinterpret_cast<Fmc*>(0x4001F000u); }

}  // namespace mht::k64f
