// hal.hpp for the PIL recorder: the in-process simulator's board (as host_sim/sim/sim_hal.cpp:
// every frame crosses the in-memory bus to the plant's nodes) plus a tap that writes every
// tick's StepInputs and StepOutputs as word records (tests/target/pil/step_words.hpp). The
// firmware's App runs unchanged, so the recording is exactly what the control step saw and
// answered in a closed-loop run.
#include "tests/target/host_reference/recording_hal.hpp"

#include <cstdio>
#include <cstdlib>
#include <optional>

#include "firmware/app/app.hpp"
#include "firmware/app/board.hpp"
#include "hal/hal.hpp"
#include "host_sim/can/command_key.hpp"
#include "host_sim/can/in_process_bus.hpp"
#include "host_sim/sim/sim_session.hpp"
#include "tests/target/pil/step_words.hpp"

namespace mht::pil {
namespace {

std::FILE* inputs_file = nullptr;
std::FILE* outputs_file = nullptr;
uint32_t recorded_ticks = 0;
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
bool can_receive(can::CanFrame& frame, uint32_t& rx_us) { return pil::bus->receive(frame, rx_us); }
bool can_send(const can::CanFrame& frame) { return pil::bus->send(frame); }
bool can_bus_off() { return pil::bus->bus_off(); }
const storage::FlashDevice* flash() { return nullptr; }
void watchdog_refresh() {}
void indicate_mode(uint8_t) {}

}  // namespace mht::hal
