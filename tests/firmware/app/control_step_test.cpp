// The control step end to end on a kinematic joint plant: modes and their outputs, staleness
// and stuck-joint faults, e-stop, limit flags vs latched faults, posture reconfiguration, and
// "allocates nothing" (a malloc hook). FOLLOW and LEADER_LOST: control_step_follow_test.cpp.
#include "firmware/app/control_step.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "tests/firmware/app/control_step_rig.hpp"

// Counting allocator hook: every allocation in the process is seen while g_watch is set.
// Plain builds replace malloc and friends (glibc allows it; the originals stay reachable as
// __libc_*); under AddressSanitizer, which owns malloc, its own hook interface is used.
namespace {
std::atomic<bool> g_watch{false};
std::atomic<long> g_allocations{0};
void count_allocation() {
    if (g_watch.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*)(const volatile void*, size_t),
                                                         void (*)(const volatile void*));
namespace {
void on_malloc(const volatile void*, size_t) { count_allocation(); }
void on_free(const volatile void* p) {
    if (p != nullptr) count_allocation();
}
[[maybe_unused]] const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}  // namespace
#else
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void __libc_free(void*);
void* malloc(size_t n) {
    count_allocation();
    return __libc_malloc(n);
}
void* calloc(size_t n, size_t m) {
    count_allocation();
    return __libc_calloc(n, m);
}
void* realloc(void* p, size_t n) {
    count_allocation();
    return __libc_realloc(p, n);
}
void free(void* p) {
    if (p != nullptr) count_allocation();
    __libc_free(p);
}
}
#endif

namespace {

using mht::FaultFamily;
using mht::Mode;
using mht::ModeRequest;
using mht::Q16;
using mht::test::dbl;
using mht::test::all_zero;
using mht::test::Rig;

template <class T>
class ControlStepTyped : public ::testing::Test {};
using NumberTypes = ::testing::Types<Q16, float, double>;
TYPED_TEST_SUITE(ControlStepTyped, NumberTypes);

template <class T>
void run_ticks(Rig<T>& rig, int n) {
    for (int i = 0; i < n; ++i) rig.tick();
}

TYPED_TEST(ControlStepTyped, StartsIdleWithZeroOutputEvenWithoutInputs) {
    Rig<TypeParam> rig;
    rig.in.joints.present = false;
    rig.in.imu.present = false;
    for (int i = 0; i < 50; ++i) {
        const auto& out = rig.tick();
        EXPECT_EQ(out.status.mode, Mode::Idle);
        EXPECT_EQ(out.status.fault, 0);
        EXPECT_TRUE(all_zero(out));
    }
}

TYPED_TEST(ControlStepTyped, PostureModeReachesTheSteeringPostureWithWheelsCompensatingOnly) {
    Rig<TypeParam> rig;
    rig.command_posture(0.409, 0.450);
    rig.tick(ModeRequest::Posture);
    double max_voltage = 0;
    for (int i = 0; i < 700; ++i) {  // 7 s, as the paper's physical set-up
        const auto& out = rig.tick();
        ASSERT_EQ(out.status.mode, Mode::Posture) << "tick " << i;
        EXPECT_EQ(dbl(out.telemetry.v_cmd), 0.0);
        EXPECT_EQ(dbl(out.telemetry.omega_cmd), 0.0);
        for (const auto& v : out.voltage) max_voltage = std::max(max_voltage, std::abs(dbl(v)));
    }
    std::printf("posture set-up: height %.4f m, separation %.4f m after 7 s, max |V| %.1f\n",
                rig.height(), rig.separation(), max_voltage);
    EXPECT_NEAR(rig.height(), 0.409, 0.005);
    EXPECT_NEAR(rig.separation(), 0.450, 0.005);
    EXPECT_NEAR(dbl(rig.out.telemetry.posture.height), 0.409, 0.005);
    EXPECT_LE(max_voltage, 12.0 + 1e-3);
}

TYPED_TEST(ControlStepTyped, StaleOrInvalidInputsFaultWithTheirCode) {
    struct Case {
        const char* what;
        void (*spoil)(Rig<TypeParam>&);
        mht::FaultCode code;
    };
    const Case cases[] = {
        {"joints stale", [](Rig<TypeParam>& r) { r.in.joints.age_us = 130000; },
         mht::fault_code(FaultFamily::JointFeedbackStale)},
        {"joints absent", [](Rig<TypeParam>& r) { r.in.joints.present = false; },
         mht::fault_code(FaultFamily::JointFeedbackStale)},
        {"encoder 5", [](Rig<TypeParam>& r) { r.in.joints.value.valid[5] = false; },
         mht::fault_code(FaultFamily::EncoderDropout, 5)},
        {"encoder 11", [](Rig<TypeParam>& r) { r.in.joints.value.valid[11] = false; },
         mht::fault_code(FaultFamily::EncoderDropout, 11)},
        {"imu stale", [](Rig<TypeParam>& r) { r.in.imu.age_us = 126000; },
         mht::fault_code(FaultFamily::ImuDropout)},
        {"imu absent", [](Rig<TypeParam>& r) { r.in.imu.present = false; },
         mht::fault_code(FaultFamily::ImuDropout)},
        {"command watchdog", [](Rig<TypeParam>& r) { r.in.command_age_us = 600000; },
         mht::fault_code(FaultFamily::CommandWatchdog)},
    };
    // (InvalidInput, an IMU that never looked like gravity, is tested below: it cannot be
    // spoiled mid-run, the filter stays initialised.)
    for (const Case& c : cases) {
        // While driving: FAULT within the tick the input goes bad.
        Rig<TypeParam> rig;
        rig.tick(ModeRequest::Posture);
        run_ticks(rig, 20);
        ASSERT_EQ(rig.out.status.mode, Mode::Posture);
        c.spoil(rig);
        const auto& out = rig.tick();
        EXPECT_EQ(out.status.mode, Mode::Fault) << c.what;
        EXPECT_EQ(out.status.fault, c.code) << c.what;
        EXPECT_TRUE(all_zero(out)) << c.what;
        // Latched: fixing the input does not leave FAULT; a reset does.
        Rig<TypeParam> fresh;
        rig.in = fresh.in;
        run_ticks(rig, 5);
        EXPECT_EQ(rig.out.status.mode, Mode::Fault) << c.what;
        EXPECT_EQ(rig.out.status.fault, c.code) << c.what;
        rig.tick(ModeRequest::Reset);
        EXPECT_EQ(rig.out.status.mode, Mode::Idle) << c.what;
        EXPECT_EQ(rig.out.status.fault, 0) << c.what;

        // Asked to start driving with the input already bad: FAULT at once, nothing driven
        // (after the start-up grace: a sensor has one timeout after boot to be heard from).
        Rig<TypeParam> idle;
        c.spoil(idle);
        run_ticks(idle, 15);
        EXPECT_EQ(idle.out.status.mode, Mode::Idle) << c.what << ": IDLE does not watch";
        const auto& start = idle.tick(ModeRequest::Posture);
        EXPECT_EQ(start.status.mode, Mode::Fault) << c.what;
        EXPECT_EQ(start.status.fault, c.code) << c.what;
        EXPECT_TRUE(all_zero(start)) << c.what;
    }
}

TYPED_TEST(ControlStepTyped, AnImuThatNeverReadsGravityIsInvalidInput) {
    Rig<TypeParam> rig;
    rig.in.imu.value.accel[2] = mht::num<TypeParam>(0.0);  // fresh, but |f| = 0
    run_ticks(rig, 5);
    EXPECT_EQ(rig.out.status.mode, Mode::Idle);
    const auto& out = rig.tick(ModeRequest::Posture);
    EXPECT_EQ(out.status.mode, Mode::Fault);
    EXPECT_EQ(out.status.fault, mht::fault_code(FaultFamily::InvalidInput));
}

TYPED_TEST(ControlStepTyped, AJointThatDoesNotMoveUnderFullVoltageIsStuck) {
    Rig<TypeParam> rig;
    rig.stuck_joint = 4;  // FR_knee
    rig.command_posture(0.409, 0.930);
    rig.tick(ModeRequest::Posture);
    int fault_tick = -1;
    for (int i = 0; i < 500 && fault_tick < 0; ++i) {
        if (rig.tick().status.mode == Mode::Fault) fault_tick = i;
    }
    ASSERT_GE(fault_tick, 0);
    EXPECT_EQ(rig.out.status.fault, mht::fault_code(FaultFamily::JointStuck, 4));
    std::printf("stuck FR_knee detected %.2f s after the request\n", (fault_tick + 1) * 0.01);
}

TYPED_TEST(ControlStepTyped, AHealthyReconfigurationNeverLooksStuck) {
    Rig<TypeParam> rig;
    rig.command_posture(0.409, 0.930);  // the largest reconfiguration the scenarios ask for
    rig.tick(ModeRequest::Posture);
    for (int i = 0; i < 1000; ++i) ASSERT_EQ(rig.tick().status.mode, Mode::Posture) << i;
    EXPECT_NEAR(rig.separation(), 0.930, 0.01);
}

TYPED_TEST(ControlStepTyped, EstopZeroesAndLatchesUntilResetAfterRelease) {
    Rig<TypeParam> rig;
    rig.command_posture(0.409, 0.930);
    rig.tick(ModeRequest::Posture);
    run_ticks(rig, 10);
    ASSERT_FALSE(all_zero(rig.out));
    rig.in.command.estop = true;
    EXPECT_EQ(rig.tick().status.mode, Mode::Estop);
    EXPECT_TRUE(all_zero(rig.out));
    rig.in.command.estop = false;
    EXPECT_EQ(rig.tick(ModeRequest::Posture).status.mode, Mode::Estop);  // latched
    EXPECT_TRUE(all_zero(rig.out));
    EXPECT_EQ(rig.tick(ModeRequest::Reset).status.mode, Mode::Idle);
    EXPECT_EQ(rig.tick(ModeRequest::Posture).status.mode, Mode::Posture);
}

TYPED_TEST(ControlStepTyped, LimitFlagsAreLiveAndSeparateFromTheLatchedFault) {
    Rig<TypeParam> rig;
    // An aggressive wheel-position gain and joint-rate limits above what 12 V reaches
    // (~1 rad/s): both the rate limit and the voltage clamp must act.
    mht::Params<TypeParam> p = rig.step.params();
    p.posture.k_wheel_x = mht::num<TypeParam>(8.0);
    p.posture.hip_rate_max = mht::num<TypeParam>(2.0);
    p.posture.knee_rate_max = mht::num<TypeParam>(2.0);
    ASSERT_TRUE(rig.step.set_params(p).ok());
    rig.command_posture(0.409, 0.930);
    rig.tick(ModeRequest::Posture);
    bool saw_rate_limit = false, saw_voltage = false;
    for (int i = 0; i < 50; ++i) {
        const uint32_t f = rig.tick().status.limit_flags;
        saw_rate_limit |= (f & mht::kLimitJointRate) != 0;
        saw_voltage |= (f & mht::kLimitVoltage) != 0;
    }
    EXPECT_TRUE(saw_rate_limit);  // the big reconfiguration starts at the joint-rate limit
    EXPECT_TRUE(saw_voltage);
    run_ticks(rig, 1500);  // settled: the limits no longer act
    EXPECT_EQ(rig.out.status.limit_flags & (mht::kLimitJointRate | mht::kLimitVoltage), 0u);
    EXPECT_EQ(rig.out.status.fault, 0);
}

TYPED_TEST(ControlStepTyped, OutOfRangePostureSetpointsAreClampedNotObeyed) {
    Rig<TypeParam> rig;
    rig.command_posture(2.0, 0.45);  // far above setpoint.height_max = 0.60
    rig.tick(ModeRequest::Posture);
    run_ticks(rig, 800);
    EXPECT_NEAR(rig.height(), 0.60, 0.01);
}

TEST(ControlStep, RunAllocatesNothingInAnyMode) {
    Rig<Q16> rig;
    rig.command_posture(0.409, 0.930);
    g_allocations = 0;
    g_watch = true;
    rig.tick();                        // IDLE
    rig.tick(ModeRequest::Posture);    // POSTURE
    for (int i = 0; i < 100; ++i) rig.tick();
    rig.tick(ModeRequest::Follow);     // LEADER_LOST (no leader), then FOLLOW
    for (int i = 0; i < 100; ++i) rig.tick_with_frames();
    rig.in.imu.present = false;        // FAULT
    for (int i = 0; i < 5; ++i) rig.tick();
    rig.in.command.estop = true;       // ESTOP
    for (int i = 0; i < 5; ++i) rig.tick();
    g_watch = false;
    EXPECT_EQ(rig.out.status.mode, Mode::Estop);
    EXPECT_EQ(g_allocations.load(), 0);
    // The hook itself works: a heap allocation inside the watch window is seen.
    g_watch = true;
    void* volatile p = std::malloc(16);
    std::free(p);
    int* volatile q = new int(3);
    delete q;
    g_watch = false;
    EXPECT_EQ(g_allocations.load(), 4);
}

TEST(ControlStep, FixedPointFollowsTheDoubleBuildClosely) {
    // Same rig, same scenario: the Q16 product and the double comparison build agree.
    Rig<Q16> q;
    Rig<double> d;
    q.command_posture(0.409, 0.450);
    d.command_posture(0.409, 0.450);
    q.leader_range = d.leader_range = 2.0;
    q.leader_bearing = d.leader_bearing = 0.2;
    q.tick(ModeRequest::Follow);
    d.tick(ModeRequest::Follow);
    double worst = 0;
    for (int i = 0; i < 500; ++i) {
        q.tick_with_frames();
        d.tick_with_frames();
        for (int j = 0; j < mht::kJointCount; ++j) {
            worst = std::max(worst, std::abs(dbl(q.out.voltage[j]) - d.out.voltage[j]));
        }
    }
    std::printf("Q16 vs double step, 5 s closed loop: max |dV| %.3g V\n", worst);
    EXPECT_LT(worst, 0.05);
}

}  // namespace
