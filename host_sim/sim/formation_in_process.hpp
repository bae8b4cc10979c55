// mht_sim's way of running a formation's world (formation_world.hpp): every robot's firmware is
// an App of its own in this process, ticked through the in-process HAL (sim_hal.cpp) with its
// own session installed, so each robot has its own in-memory CAN bus, as each real robot has
// its own. mht_plant runs the same world with each firmware in its own mht_fw_host instead.
#pragma once

#include <functional>

#include "host_sim/sim/formation_world.hpp"

namespace mht::sim {

// Boots every robot's firmware and runs the world to the end (or FormationWorld::stop());
// after_tick is called once per world tick.
void run_formation_in_process(FormationWorld& world, const std::function<void()>& after_tick = {});

}  // namespace mht::sim
