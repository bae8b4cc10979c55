// hal.hpp for the PIL recorder: the in-process simulator's board (as host_sim/sim/sim_hal.cpp:
// every frame crosses the in-memory bus to the plant's nodes) plus a tap that writes every
// tick's StepInputs and StepOutputs as word records (tests/target/pil/step_words.hpp). The
// firmware's App runs unchanged, so the recording is exactly what the control step saw and
// answered in a closed-loop run. With record_can() it also writes the CAN path: every frame
// the App received (with its stamp and each tick's clock) and every frame it sent.
#include "tests/target/host_reference/recording_hal.hpp"

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <vector>

#include "firmware/app/app.hpp"
#include "firmware/app/board.hpp"
#include "hal/hal.hpp"
#include "host_sim/can/command_key.hpp"
#include "host_sim/can/in_process_bus.hpp"
#include "host_sim/sim/sim_session.hpp"
#include "tests/target/pil/can_log.hpp"
#include "tests/target/pil/step_words.hpp"

namespace mht::pil {
namespace {

std::FILE* inputs_file = nullptr;
std::FILE* outputs_file = nullptr;
std::FILE* rx_file = nullptr;  // the CAN path (can_log.hpp), when asked for
std::FILE* tx_file = nullptr;
uint32_t recorded_ticks = 0;
struct Rx {
    can::CanFrame frame;
    uint32_t rx_us;
};
std::vector<Rx> tick_rx;  // what the App received this tick
bool tick_open = false;
std::optional<hostcan::InProcessBus> bus;

void write_words(std::FILE* f, const uint32_t* w, int n) {
    if (std::fwrite(w, 4, static_cast<size_t>(n), f) != static_cast<size_t>(n)) {
        std::fputs("pil_record_host: write error\n", stderr);
        std::exit(1);
    }
}

void write_header(std::FILE* f, int words) {
    const uint32_t h[kHeaderWords] = {kRecordMagic, kRecordVersion, static_cast<uint32_t>(words), 0};
    write_words(f, h, kHeaderWords);
}

sim::SimSession& session() {
    sim::SimSession* s = sim::installed_session();
    if (s == nullptr) {
        std::fputs("pil_record_host: HAL called with no simulation session\n", stderr);
        std::exit(1);
    }
    return *s;
}

// After a tick: what the App's control step saw and answered.
void record_tick() {
    uint32_t in[kInputWords];
    encode_inputs(the_app().inputs(), in);
    write_words(inputs_file, in, kInputWords);
    uint32_t out[kOutputWords];
    encode_outputs(the_app().outputs(), out);
    write_words(outputs_file, out, kOutputWords);
    if (rx_file != nullptr) {
        const uint32_t t[kTickWords] = {session().now_us(), bus->bus_off() ? 1u : 0u,
                                        static_cast<uint32_t>(tick_rx.size())};
        write_words(rx_file, t, kTickWords);
        for (const Rx& r : tick_rx) {
            uint32_t w[kFrameWords];
            encode_frame(r.rx_us, r.frame, w);
            write_words(rx_file, w, kFrameWords);
        }
    }
    tick_rx.clear();
    ++recorded_ticks;
}

}  // namespace

void start_recording(std::FILE* inputs, std::FILE* outputs) {
    inputs_file = inputs;
    outputs_file = outputs;
    recorded_ticks = 0;
    write_header(inputs_file, kInputWords);
    write_header(outputs_file, kOutputWords);
}

void record_can(std::FILE* rx, std::FILE* tx) {
    rx_file = rx;
    tx_file = tx;
    const BoardConfig c = board_config();
    uint32_t h[kCanLogHeaderWords] = {kCanLogMagic, kCanLogVersion, c.epoch, 0};
    for (int i = 0; i < 4; ++i) h[4 + i] = pack4(c.key.bytes + 4 * i);
    write_words(rx_file, h, kCanLogHeaderWords);
    const uint32_t t[kTxHeaderWords] = {kCanLogMagic, kCanLogVersion, 0, 0};
    write_words(tx_file, t, kTxHeaderWords);
}

void note_rx(const can::CanFrame& frame, uint32_t rx_us) {
    if (rx_file != nullptr) tick_rx.push_back({frame, rx_us});
}

void note_tx(const can::CanFrame& frame) {
    if (tx_file == nullptr) return;
    uint32_t w[kFrameWords];
    encode_frame(recorded_ticks, frame, w);
    write_words(tx_file, w, kFrameWords);
}

uint32_t ticks_recorded() { return recorded_ticks; }

}  // namespace mht::pil

namespace mht {
BoardConfig board_config() {  // as the sim board (host_sim/sim/sim_hal.cpp)
    BoardConfig c;
    c.ram_key = true;
    c.key = hostcan::kDevelopmentKey;
    c.epoch = hostcan::kInProcessEpoch;
    c.report_every_tick = true;
    return c;
}
void board_booted(const AppBootReport&) {}
}  // namespace mht

namespace mht::hal {

void init() { pil::bus.emplace(pil::session()); }
uint32_t now_us() { return pil::session().now_us(); }
void wait_for_tick() {
    pil::session().advance_tick();
    pil::bus->begin_tick();
    pil::tick_open = true;
}
bool running() {
    if (pil::tick_open) {
        pil::tick_open = false;
        pil::record_tick();
    }
    if (pil::bus) pil::bus->end_tick();
    return pil::session().running();
}
bool can_receive(can::CanFrame& frame, uint32_t& rx_us) {
    if (!pil::bus->receive(frame, rx_us)) return false;
    pil::note_rx(frame, rx_us);
    return true;
}
bool can_send(const can::CanFrame& frame) {
    pil::note_tx(frame);  // what the App sent, whatever the bus did with it
    return pil::bus->send(frame);
}
bool can_bus_off() { return pil::bus->bus_off(); }
const storage::FlashDevice* flash() { return nullptr; }
void watchdog_refresh() {}
void indicate_mode(uint8_t) {}

}  // namespace mht::hal
