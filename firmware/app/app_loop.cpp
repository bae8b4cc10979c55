#include "firmware/app/app_loop.hpp"

#include "firmware/app/control_step.hpp"
#include "firmware/app/params.hpp"
#include "firmware/core/step_io.hpp"
#include "hal/hal.hpp"

namespace mht {

namespace {
// Static storage, not the stack: the step's state and one tick's I/O are a few KiB, and the
// main stack on the target is small. Namespace scope, not a function-local static, so no
// initialisation guard (__cxa_guard_*) is needed; every member is trivially destructible, so
// no destructor is registered either.
ControlStep<Q16> g_step(default_params<Q16>());
StepInputs<Q16> g_inputs;
StepOutputs<Q16> g_outputs;
}  // namespace

ControlStep<Q16>& app_control_step() { return g_step; }

void run_app() {
    hal::init();
    while (hal::running()) {
        hal::wait_for_tick();
        hal::read_inputs(g_inputs);
        g_step.run(g_inputs, g_outputs);
        hal::write_outputs(g_outputs);
        hal::watchdog_refresh();
        hal::indicate_mode(g_outputs.status.mode);
    }
}

}  // namespace mht
