// Stack use of one control step, measured by painting: the step runs on a stack of its own
// (ucontext) filled with a pattern; the deepest byte overwritten is the high-water mark. The
// trampoline's own use is measured the same way with an empty call and subtracted.
//
// This is the host (x86-64) figure, the product build's code at -O2/-O3; the Cortex-M4 figure
// comes from -fstack-usage (tests/stack_usage.py) and is reported beside it.
#include <gtest/gtest.h>
#include <ucontext.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "firmware/app/control_step.hpp"
#include "tests/firmware/app/control_step_rig.hpp"

namespace {

using mht::Mode;
using mht::ModeRequest;
using mht::Q16;

constexpr size_t kStackBytes = 256 * 1024;
// AddressSanitizer pads every frame with red zones: the budget scales with it there.
#if defined(__SANITIZE_ADDRESS__)
constexpr size_t kBudgetScale = 8;
#else
constexpr size_t kBudgetScale = 1;
#endif
constexpr unsigned char kPaint = 0xA5;

ucontext_t g_main_ctx;
ucontext_t g_work_ctx;
void (*g_work)() = nullptr;

void trampoline() { g_work(); }

// Runs work() on a painted stack; returns the bytes it touched.
size_t stack_used(void (*work)()) {
    std::vector<unsigned char> stack(kStackBytes, kPaint);
    g_work = work;
    getcontext(&g_work_ctx);
    g_work_ctx.uc_stack.ss_sp = stack.data();
    g_work_ctx.uc_stack.ss_size = stack.size();
    g_work_ctx.uc_link = &g_main_ctx;
    makecontext(&g_work_ctx, trampoline, 0);
    swapcontext(&g_main_ctx, &g_work_ctx);
    // The stack grows down: the lowest overwritten byte marks the depth.
    size_t untouched = 0;
    while (untouched < stack.size() && stack[untouched] == kPaint) ++untouched;
    return stack.size() - untouched;
}

// Inputs and the step live outside the painted stack, as on the target (static storage).
template <class T>
struct World {
    mht::test::Rig<T> rig;
};
World<Q16>* g_q16 = nullptr;
World<float>* g_float = nullptr;
World<double>* g_double = nullptr;

template <class T>
void one_step(World<T>* w) {
    w->rig.step.run(w->rig.in, w->rig.out);
}

__attribute__((noinline)) void empty_work() { asm volatile("" ::: "memory"); }

// Brings the rig into FOLLOW with a big posture change pending: the deepest path (estimate,
// leader-follower on a new frame, posture law with damping and limits, mix, PID).
template <class T>
void prepare(World<T>& w) {
    w.rig.command_posture(0.409, 0.930);
    w.rig.leader_range = 2.0;
    w.rig.leader_bearing = 0.3;
    w.rig.tick_with_frames();
    w.rig.tick(ModeRequest::Follow);
    for (int i = 0; i < 30; ++i) w.rig.tick_with_frames();
    ++w.rig.leader_sequence;  // the measured step acts on a new frame
    w.rig.in.leader.value.sequence = w.rig.leader_sequence;
}

TEST(ControlStepStack, HighWaterMarkOfOneStep) {
    const size_t baseline = stack_used(empty_work);

    World<Q16> q;
    World<float> f;
    World<double> d;
    prepare(q);
    prepare(f);
    prepare(d);
    ASSERT_EQ(q.rig.out.status.mode, Mode::Follow);
    g_q16 = &q;
    g_float = &f;
    g_double = &d;
    const size_t q16 = stack_used([] { one_step(g_q16); }) - baseline;
    const size_t fl = stack_used([] { one_step(g_float); }) - baseline;
    const size_t db = stack_used([] { one_step(g_double); }) - baseline;
    std::printf("control step stack high-water mark (host x86-64, painted): Q16 %zu B, float %zu B, "
                "double %zu B (trampoline %zu B subtracted)\n",
                q16, fl, db, baseline);
    EXPECT_EQ(q.rig.out.status.mode, Mode::Follow);  // the step really ran, in FOLLOW
    EXPECT_NE(q.rig.out.status.limit_flags, 0u);
    EXPECT_GT(q16, 256u);     // it did use the painted stack
    EXPECT_LT(q16, 4096u * kBudgetScale);  // budget: the K64F main stack is a few KiB
    EXPECT_LT(fl, 4096u * kBudgetScale);
    EXPECT_LT(db, 8192u * kBudgetScale);
}

}  // namespace
