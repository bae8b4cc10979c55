// The FRDM-K64F firmware image: the firmware's App (firmware/app/app.hpp) on this
// board's HAL. One tick: wait for the PIT period, receive, step, send, feed the
// watchdog, show the mode, so a step that hangs or overruns for 100 ms resets the board.
#include "firmware/app/app_loop.hpp"

int main() {
    mht::run_app();
    return 0;
}
