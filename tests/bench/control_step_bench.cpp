// Host ns per control step for the product (Q16) and the float/double comparison builds.
// Prints; never passes or fails. Run: build/<preset>/bin/control_step_bench
//
// The step runs in FOLLOW in the middle of a large posture change (the deepest path: estimate,
// posture law with its limits, mix, joint PID). "NewFrame" hands it a new leader frame on
// every call (the leader-follower law runs each time: the worst case); "Frame1of3" a new frame
// every third call (30 fps camera, 100 Hz loop: two calls of three hold the last command).
#include <benchmark/benchmark.h>

#include "firmware/app/control_step.hpp"
#include "firmware/math/q16.hpp"
#include "tests/firmware/app/control_step_rig.hpp"

namespace {

template <class T>
void prepare(mht::test::Rig<T>& rig) {
    rig.command_posture(0.409, 0.930);
    rig.leader_range = 2.0;
    rig.leader_bearing = 0.3;
    rig.tick_with_frames();
    rig.tick(mht::ModeRequest::Follow);
    for (int i = 0; i < 30; ++i) rig.tick_with_frames();
}

template <class T, int kFrameEvery>
void BM_ControlStep(benchmark::State& state) {
    static mht::test::Rig<T> rig;  // static: large, and built once
    prepare(rig);
    uint32_t sequence = rig.in.leader.value.sequence;
    int call = 0;
    for (auto _ : state) {
        if (++call % kFrameEvery == 0) rig.in.leader.value.sequence = ++sequence;
        rig.step.run(rig.in, rig.out);
        benchmark::DoNotOptimize(rig.out);
        benchmark::ClobberMemory();
    }
    // 2 = FOLLOW: the measured path is the one named.
    state.counters["mode"] = static_cast<double>(rig.out.status.mode);
}

BENCHMARK_TEMPLATE(BM_ControlStep, mht::Q16, 1)->Name("ControlStep/Q16/NewFrame");
BENCHMARK_TEMPLATE(BM_ControlStep, mht::Q16, 3)->Name("ControlStep/Q16/Frame1of3");
BENCHMARK_TEMPLATE(BM_ControlStep, float, 1)->Name("ControlStep/float/NewFrame");
BENCHMARK_TEMPLATE(BM_ControlStep, float, 3)->Name("ControlStep/float/Frame1of3");
BENCHMARK_TEMPLATE(BM_ControlStep, double, 1)->Name("ControlStep/double/NewFrame");
BENCHMARK_TEMPLATE(BM_ControlStep, double, 3)->Name("ControlStep/double/Frame1of3");

}  // namespace

BENCHMARK_MAIN();
