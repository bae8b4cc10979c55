#include "host_sim/sim/formation_in_process.hpp"

#include <cstring>
#include <memory>
#include <new>
#include <vector>

#include "firmware/app/app.hpp"
#include "hal/hal.hpp"

namespace mht::sim {

namespace {

// An App in zeroed storage, as a board's static one is (zero-initialised, then constructed):
// the firmware may rely on it, and a formation must run what a board runs.
struct AppDeleter {
    void operator()(App* app) const {
        app->~App();
        ::operator delete(app, std::align_val_t{alignof(App)});
    }
};
using BoardApp = std::unique_ptr<App, AppDeleter>;

BoardApp make_board_app() {
    void* storage = ::operator new(sizeof(App), std::align_val_t{alignof(App)});
    std::memset(storage, 0, sizeof(App));
    return BoardApp(new (storage) App());
}

}  // namespace

void run_formation_in_process(FormationWorld& world, const std::function<void()>& after_tick) {
    std::vector<BoardApp> apps;
    for (int k = 0; k < world.size(); ++k) apps.push_back(make_board_app());
    struct Uninstall {
        ~Uninstall() { install_session(nullptr); }
    } uninstall;
    // Each robot sees the calls run_app() makes on a board (boot, running, then tick and
    // running in turn), with its own session installed for the HAL; the App's
    // hal::wait_for_tick() advances its session through the world's tick.
    bool alive = true;
    for (int k = 0; k < world.size(); ++k) {
        install_session(&world.session(k));
        apps[static_cast<size_t>(k)]->boot();
        alive = hal::running() && alive;
    }
    while (alive) {
        world.begin_tick();
        for (int k : world.formation().order) {
            install_session(&world.session(k));
            apps[static_cast<size_t>(k)]->tick();
            world.advanced(k);
            alive = hal::running() && alive;
        }
        if (after_tick) after_tick();
    }
}

}  // namespace mht::sim
