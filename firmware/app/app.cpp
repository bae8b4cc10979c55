#include "firmware/app/app.hpp"

#include "firmware/params/params.hpp"
#include "hal/hal.hpp"

namespace mht {

namespace {
// The storage window's sectors (hal.hpp flash()): the same on every board.
constexpr uint32_t kKeySector = 0;
constexpr storage::ParamStoreLayout kParamLayout{{3, 4}};

// Namespace scope, not a function-local static, so no initialisation guard (__cxa_guard_*) is
// needed; every member is trivially destructible, so no destructor is registered either.
App g_app;
}  // namespace

App& the_app() { return g_app; }

App::App() : step_(default_params<Q16>()) {}

void App::boot() {
    hal::init();
    const BoardConfig config = board_config();
    io_.use_posture_default(step_.params().posture_default);
    io_.set_report_every_tick(config.report_every_tick);
    AppBootReport report;
    const storage::FlashDevice* flash = hal::flash();
    if (flash != nullptr) {
        // Key and epoch before the first frame is received, so no command is checked against
        // a stale epoch; then the saved parameters, before the first control step.
        report.flash = true;
        const CommandAuthStore store{*flash, kKeySector, {1, 2}};
        report.auth = boot_command_auth(io_, store, config.provisioning);
        report.params = io_.boot_param_store(*flash, kParamLayout, step_);
    } else if (config.ram_key) {
        io_.set_auth_key(config.key, config.epoch);
    }
    report.store = io_.param_store_state();
    if (config.announce_boot) {
        io_.make_boot_status(frames_[0]);
        io_.make_auth_session(frames_[1]);
        send(frames_, 2);
    }
    board_booted(report);
}

void App::tick() {
    hal::wait_for_tick();
    const uint32_t start_us = hal::now_us();
    can::CanFrame frame;
    uint32_t rx_us = 0;
    while (hal::can_receive(frame, rx_us)) io_.receive(frame, rx_us);
    io_.set_bus_off(hal::can_bus_off(), hal::now_us());
    io_.serve_params(step_);
    io_.fill_inputs(inputs_, hal::now_us());
    step_.run(inputs_, outputs_);
    const int n = io_.make_frames(outputs_, hal::now_us() - start_us, frames_, CanIo::kMaxTxFrames);
    send(frames_, n);
    hal::watchdog_refresh();
    hal::indicate_mode(static_cast<uint8_t>(outputs_.status.mode));
}

void App::send(const can::CanFrame* frames, int n) {
    for (int i = 0; i < n; ++i)
        if (!hal::can_send(frames[i]) && tx_failures_ < UINT32_MAX) ++tx_failures_;
}

void run_app() {
    g_app.boot();
    while (hal::running()) g_app.tick();
}

}  // namespace mht
