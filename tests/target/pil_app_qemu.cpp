// PIL, the App itself (CAN path): replays the frames a closed-loop host run's App received
// (host file RX.bin, tests/target/pil/can_log.hpp) into the same App on the emulated
// Cortex-M4, through the QEMU board's CAN port, with each tick's recorded clock, and writes
// every frame it sends to TX.bin, to be compared byte for byte with the host's.
// Usage (QEMU command line): pil_app RX.bin TX.bin
#include "firmware/app/app.hpp"
#include "hal/qemu_m4/hal_qemu.hpp"
#include "hal/qemu_m4/semihosting.hpp"
#include "tests/target/pil/can_log.hpp"

using namespace mht::qemu_m4;
using namespace mht::pil;

namespace {

int rx_file = -1;
int tx_file = -1;
bool replaying = true;
bool io_error = false;
uint32_t tick = 0;  // ticks begun (the tx log's tick of a frame: ticks before it)
uint32_t now = 0;
uint32_t bus_off = 0;
uint32_t frames_left = 0;
uint32_t frames_sent = 0;

bool read_words(uint32_t* w, int n) {
    const size_t bytes = static_cast<size_t>(n) * 4u;
    return read_file(rx_file, w, bytes) == bytes;
}

bool begin_tick() {
    uint32_t t[kTickWords];
    if (frames_left != 0 || !read_words(t, kTickWords)) {
        io_error = io_error || frames_left != 0;
        replaying = false;
        return false;
    }
    ++tick;
    now = t[0];
    bus_off = t[1];
    frames_left = t[2];
    return true;
}

bool receive(mht::can::CanFrame& frame, uint32_t& rx_us) {
    if (!replaying || frames_left == 0) return false;
    uint32_t w[kFrameWords];
    if (!read_words(w, kFrameWords)) {
        io_error = true;
        replaying = false;
        return false;
    }
    --frames_left;
    decode_frame(w, frame);
    rx_us = w[0];
    return true;
}

void send(const mht::can::CanFrame& frame) {
    if (!replaying) return;  // the tick after the recording ended is not compared
    uint32_t w[kFrameWords];
    encode_frame(tick - 1, frame, w);
    if (write_file(tx_file, w, sizeof w) != sizeof w) io_error = true;
    ++frames_sent;
}

uint32_t clock() { return now; }
bool bus_is_off() { return bus_off != 0; }

}  // namespace

int main() {
    const char* argv[4];
    if (command_line(argv, 4) != 3) {
        write_text("usage: pil_app RX.bin TX.bin\n");
        return 2;
    }
    rx_file = open_file(argv[1], FileMode::ReadBinary);
    tx_file = open_file(argv[2], FileMode::WriteBinary);
    uint32_t h[kCanLogHeaderWords];
    if (rx_file < 0 || tx_file < 0 || !read_words(h, kCanLogHeaderWords) || h[0] != kCanLogMagic ||
        h[1] != kCanLogVersion) {
        write_text("pil_app: cannot open or read the rx log or open the tx log\n");
        return 2;
    }
    const uint32_t th[kTxHeaderWords] = {kCanLogMagic, kCanLogVersion, 0, 0};
    write_file(tx_file, th, sizeof th);
    // The host run's boot: keyed for its epoch, every report every tick (the sim board).
    mht::BoardConfig config;
    config.ram_key = true;
    config.epoch = h[2];
    for (int i = 0; i < 4; ++i) unpack4(h[4 + i], config.key.bytes + 4 * i);
    config.report_every_tick = true;
    set_board_config(config);
    CanPort port;
    port.begin_tick = begin_tick;
    port.receive = receive;
    port.send = send;
    port.now_us = clock;
    port.bus_off = bus_is_off;
    set_can_port(port);
    mht::run_app();
    close_file(rx_file);
    close_file(tx_file);
    write_text("PIL app: ticks ");
    write_u32(tick);
    write_text(", frames sent ");
    write_u32(frames_sent);
    write_text("\n");
    return io_error ? 1 : 0;
}
