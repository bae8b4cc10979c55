// Overflow property test of the Q16.16 control step: 10^6 random input vectors (4 shards of
// 250 000, each its own ctest case), each run for a short sequence through a fresh
// ControlStep<Q16> and a fresh ControlStep<double> (the reference) fed the same values.
//
// Vectors, two classes:
//   in range  (3 in 4): every value inside what its CAN signal can carry (tools/can/messages.py:
//             joint angle +-3.1416 rad, rate +-30 rad/s, gyro +-16 rad/s, accel +-64 m/s^2,
//             leader range 0..60 m, bearing +-3.1416 rad, age 0..255 ms plus receipt time,
//             r_d 0.2..20 m, posture setpoint pitch/roll +-0.8 rad, height/separation 0..1.6 m),
//             sensor ages 0..timeout, command age 0..timeout, both controllers, POSTURE or
//             FOLLOW requested; the IMU mostly near g (so the step drives), sometimes anywhere.
//   extreme   (1 in 4): every Q16 field drawn from the rails: 0, +-1 LSB, +-max (+-32768),
//             +-(max - 1 LSB), a random raw word; ages and the command age any uint32.
// Seeds: fixed (MHT_PROPERTY_SEED overrides the base, to draw other vectors by hand).
// Sequence: three ticks with the same sensor values (the first carries the mode request,
// each carries a new leader frame), so the PID's integral, the law's derivative and the
// attitude filter all have state; fresh steps per vector keep Q16 and double comparable.
//
// Properties, every tick:
//   1. limits: |V| <= pid.v_max for all 12 voltages (Q16 and double); mode a Mode value;
//      fault 0 or a known family with a joint index < 12; limit_flags only known bits;
//      IDLE/FAULT/ESTOP -> all voltages exactly 0.
//   2. no sign flip where the reference is in range: for an in-range vector, in a tick where
//      both builds are in the same active mode, every voltage whose reference has
//      |V_ref| >= kSignMargin must have the same sign in Q16 (not 0, not opposite).
//      Asserted for both controllers. (For the enhanced follower this test once found one
//      flip in 10^6 vectors: shard 1, vector 246880, tick 2, RR_wheel, Q16 +0.003 V vs double
//      -1.46 V. Its turn servo was faded in with |omega_d| / 0.05 rad/s, which made omega_cmd
//      20 times as sensitive to omega_d as the servo's gain where the gyro disagreed by
//      1 rad/s, so a 1 mm Q16 difference in e_y moved omega_cmd from -0.467 to -0.267 rad/s.
//      The servo now works on a dead-zoned rate error instead; see enhanced_follower.hpp.
//      Drawing other vectors (MHT_PROPERTY_SEED=0x5EED7000) then found a Q16 command shaper
//      that took a reversal's rounded-to-nothing step for arrival: command_shaper.hpp.)
//      Not compared: an in-range vector with a knee folded onto its hip (knee_folded below).
//      kSignMargin = 0.5 V: the reference's own output resolution under Q16 input
//      quantisation (1 mrad/s of rate error x K_P = 10 V/(rad/s) is 0.01 V; the posture
//      law's Q16 trigonometry adds up to ~1e-3 rad/s) is two orders below it.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "firmware/app/control_step.hpp"
#include "tests/target/pil/step_words.hpp"

namespace {

using namespace mht;

constexpr int kShards = 4;
constexpr int kVectorsPerShard = 250000;
constexpr int kTicksPerVector = 3;
constexpr double kSignMargin = 0.5;
constexpr uint32_t kKnownLimitFlags = 0x1FFu;

struct Gen {
    std::mt19937_64 rng;
    explicit Gen(uint64_t seed) : rng(seed) {}
    double uni(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
    uint32_t u32() { return static_cast<uint32_t>(rng()); }
    bool coin(double p = 0.5) { return uni(0.0, 1.0) < p; }
    Q16 q(double lo, double hi) { return Q16::from_double(uni(lo, hi)); }
    // A rail of the Q16 range, or any raw word.
    Q16 extreme() {
        switch (rng() % 8) {
            case 0: return Q16{};
            case 1: return Q16::from_raw(1);
            case 2: return Q16::from_raw(-1);
            case 3: return Q16::max();
            case 4: return Q16::min();
            case 5: return Q16::from_raw(Q16::kMaxRaw - 1);
            case 6: return Q16::from_raw(Q16::kMinRaw + 1);
            default: return Q16::from_raw(static_cast<int32_t>(u32()));
        }
    }
};

StepInputs<Q16> in_range(Gen& g, const Params<double>& p) {
    StepInputs<Q16> in;
    in.joints.present = true;
    in.joints.age_us = g.u32() % (seconds_to_us(p.timeout.joints) + 1);
    for (int j = 0; j < kJointCount; ++j) {
        in.joints.value.angle[j] = g.q(-3.1416, 3.1416);
        in.joints.value.rate[j] = g.q(-30.0, 30.0);
        in.joints.value.valid[j] = true;
    }
    if (g.coin(0.5)) {
        // Near the neutral posture most of the time: the posture law's working region.
        for (int leg = 0; leg < kLegCount; ++leg) {
            in.joints.value.angle[3 * leg] = g.q(-1.5, 1.5);
            in.joints.value.angle[3 * leg + 1] = g.q(-2.8, -0.1);
            for (int k = 0; k < 3; ++k) in.joints.value.rate[3 * leg + k] = g.q(-2.0, 2.0);
        }
    }
    in.imu.present = true;
    in.imu.age_us = g.u32() % (seconds_to_us(p.timeout.imu) + 1);
    for (int i = 0; i < 3; ++i) in.imu.value.gyro[i] = g.q(-16.0, 16.0);
    if (g.coin(0.8)) {
        // Near g, tilted up to 40 deg: a usable accelerometer (the step drives).
        const double tilt = g.uni(0.0, 0.7), dir = g.uni(-M_PI, M_PI), n = 9.81 * g.uni(0.85, 1.15);
        in.imu.value.accel[0] = Q16::from_double(n * std::sin(tilt) * std::cos(dir));
        in.imu.value.accel[1] = Q16::from_double(n * std::sin(tilt) * std::sin(dir));
        in.imu.value.accel[2] = Q16::from_double(n * std::cos(tilt));
        for (int i = 0; i < 3; ++i) in.imu.value.gyro[i] = g.q(-1.0, 1.0);
    } else {
        for (int i = 0; i < 3; ++i) in.imu.value.accel[i] = g.q(-64.0, 64.0);
    }
    in.leader.present = true;
    in.leader.age_us = (g.u32() % 256u) * 1000u + g.u32() % 40000u;
    in.leader.value.range = g.q(0.0, 60.0);
    in.leader.value.bearing = g.q(-3.1416, 3.1416);
    in.leader.value.quality = static_cast<uint8_t>(1 + g.u32() % 255u);
    in.leader.value.sequence = g.u32();
    in.command.mode_request = g.coin(0.7) ? ModeRequest::Follow : ModeRequest::Posture;
    in.command.range_d = g.q(0.2, 20.0);
    in.command.bearing_d = g.q(-3.1416, 3.1416);
    in.command.posture = {g.q(-0.8, 0.8), g.q(-0.8, 0.8), g.q(0.0, 1.6), g.q(0.0, 1.6)};
    in.command.turn_override = g.coin(0.2);
    in.command.controller = g.coin(0.5) ? ControllerKind::Paper : ControllerKind::Enhanced;
    in.command_age_us = g.u32() % (seconds_to_us(p.timeout.command) + 1);
    return in;
}

StepInputs<Q16> extreme(Gen& g) {
    StepInputs<Q16> in;
    in.joints.present = g.coin(0.9);
    in.joints.age_us = g.coin(0.8) ? g.u32() % 20000u : g.u32();
    for (int j = 0; j < kJointCount; ++j) {
        in.joints.value.angle[j] = g.extreme();
        in.joints.value.rate[j] = g.extreme();
        in.joints.value.valid[j] = g.coin(0.97);
    }
    in.imu.present = g.coin(0.9);
    in.imu.age_us = g.coin(0.8) ? g.u32() % 20000u : g.u32();
    for (int i = 0; i < 3; ++i) {
        in.imu.value.gyro[i] = g.extreme();
        in.imu.value.accel[i] = g.extreme();
    }
    if (g.coin(0.5)) in.imu.value.accel[2] = Q16::from_double(9.81);  // let some reach the laws
    in.leader.present = g.coin(0.9);
    in.leader.age_us = g.coin(0.8) ? g.u32() % 300000u : g.u32();
    in.leader.value.range = g.extreme();
    in.leader.value.bearing = g.extreme();
    in.leader.value.quality = static_cast<uint8_t>(g.u32());
    in.leader.value.sequence = g.u32();
    in.command.mode_request = g.coin(0.7) ? ModeRequest::Follow : ModeRequest::Posture;
    in.command.range_d = g.extreme();
    in.command.bearing_d = g.extreme();
    in.command.posture = {g.extreme(), g.extreme(), g.extreme(), g.extreme()};
    in.command.turn_override = g.coin(0.2);
    in.command.controller = g.coin(0.5) ? ControllerKind::Paper : ControllerKind::Enhanced;
    in.command_age_us = g.coin(0.8) ? g.u32() % 400000u : g.u32();
    in.bus_off = g.coin(0.05);
    return in;
}

// The vectors are the same in every run; MHT_PROPERTY_SEED=N draws another 10^6.
uint64_t seed_base() {
    const char* env = std::getenv("MHT_PROPERTY_SEED");
    return env != nullptr ? std::strtoull(env, nullptr, 0) : 0x5EED0000u;
}

// A knee within kFoldedKnee of fully folded puts the wheel on the hip: posture_leg_inverse.hpp
// gives that leg no motion once its hip-to-wheel distance is <= 1e-3 (solve units), and the
// two builds cross that threshold at knee angles 1e-4 rad apart (seed 0x777777 shard 2 vector
// 200154: knee 3.141342 rad, Q16 0 V against double -0.51 V). No rounding can agree with a
// reference at its own decision threshold, so such a vector is not sign-compared; it is still
// held to the limits. (The knee's mechanical range ends far before: kDefaultKneeMaxRad.)
constexpr double kFoldedKnee = 1e-3;  // rad

bool knee_folded(const StepInputs<Q16>& in) {
    for (int leg = 0; leg < kLegCount; ++leg) {
        const double q = in.joints.value.angle[joint_index(leg_of(leg), JointKind::Knee)].to_double();
        if (M_PI - std::abs(q) < kFoldedKnee) return true;
    }
    return false;
}

bool known_fault(FaultCode f) {
    if (f == 0) return true;
    const uint16_t family = f & 0xFF00u, index = f & 0x00FFu;
    if (family < 0x0100u || family > 0x0800u) return false;
    const bool per_joint = family == 0x0100u || family == 0x0200u;
    return per_joint ? index < kJointCount : index == 0;
}

struct Tally {
    long ticks = 0, compared = 0, enhanced_compared = 0, active_pairs = 0;
    long limit_failures = 0, flips = 0, enhanced_flips = 0;
    long folded = 0;  // in-range vectors not sign-compared (knee_folded)
    double worst_flip_ref = 0;  // |V_ref| of the worst flip (for the failure message)
};

template <class T>
bool output_within_limits(const StepOutputs<T>& out, double v_max) {
    const double tol = 1e-9;
    const bool active = is_active(out.status.mode);
    for (const T& v : out.voltage) {
        const double d = NumTraits<T>::to_double(v);
        if (!(std::abs(d) <= v_max + tol)) return false;  // also catches NaN
        if (!active && d != 0.0) return false;
    }
    if (static_cast<uint8_t>(out.status.mode) > static_cast<uint8_t>(Mode::Estop)) return false;
    if (!known_fault(out.status.fault)) return false;
    return (out.status.limit_flags & ~kKnownLimitFlags) == 0u;
}

void run_shard(int shard) {
    const ControlStep<Q16> proto_q(default_params<Q16>());
    const ControlStep<double> proto_d(default_params<double>());
    const Params<double> pd = default_params<double>();
    const double v_max = pd.pid.max_voltage;
    Gen g(seed_base() + static_cast<uint64_t>(shard));
    Tally t;
    const auto start = std::chrono::steady_clock::now();
    // Static: two steps and their I/O are a few KiB each, copied fresh per vector.
    static ControlStep<Q16> sq(default_params<Q16>());
    static ControlStep<double> sd(default_params<double>());
    for (int n = 0; n < kVectorsPerShard; ++n) {
        const bool ranged = (n % 4) != 3;
        StepInputs<Q16> iq = ranged ? in_range(g, pd) : extreme(g);
        const bool compare = ranged && !knee_folded(iq);
        if (ranged && !compare) ++t.folded;
        sq = proto_q;
        sd = proto_d;
        StepOutputs<Q16> oq;
        StepOutputs<double> od;
        for (int k = 0; k < kTicksPerVector; ++k) {
            StepInputs<double> id = pil::convert_inputs<double>(iq);
            id.command.controller = iq.command.controller;  // not part of the PIL words
            sq.run(iq, oq);
            sd.run(id, od);
            ++t.ticks;
            if (!output_within_limits(oq, v_max) || !output_within_limits(od, v_max)) {
                if (++t.limit_failures <= 5) {
                    ADD_FAILURE() << "shard " << shard << " vector " << n << " tick " << k
                                  << ": output outside its limits (mode "
                                  << static_cast<int>(oq.status.mode) << ", fault "
                                  << oq.status.fault << ")";
                }
            }
            if (compare && is_active(oq.status.mode) && oq.status.mode == od.status.mode) {
                ++t.active_pairs;
                for (int j = 0; j < kJointCount; ++j) {
                    const double r = od.voltage[j], q = oq.voltage[j].to_double();
                    if (std::abs(r) < kSignMargin) continue;
                    ++t.compared;
                    if (iq.command.controller == ControllerKind::Enhanced) ++t.enhanced_compared;
                    if (q * r <= 0.0) {
                        ++t.flips;
                        if (iq.command.controller == ControllerKind::Enhanced) ++t.enhanced_flips;
                        if (std::abs(r) > t.worst_flip_ref) t.worst_flip_ref = std::abs(r);
                        if (t.flips <= 5) {
                            ADD_FAILURE() << "shard " << shard << " vector " << n << " tick " << k
                                          << " joint " << j << ": Q16 " << q << " V vs double "
                                          << r << " V";
                        }
                    }
                }
            }
            // Next tick: the same sensors, a new camera frame, no new request.
            iq.command.mode_request = ModeRequest::None;
            ++iq.leader.value.sequence;
        }
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("shard %d: %d vectors, %ld ticks, %ld active Q16/double tick pairs, %ld voltages "
                "sign-compared (|V_ref| >= %.1f V; %ld with the enhanced follower), %ld limit "
                "failures, %ld sign flips (worst |V_ref| %.3f V; %ld with the enhanced "
                "follower), %ld in-range vectors with a folded knee not compared, %.1f s\n",
                shard, kVectorsPerShard, t.ticks, t.active_pairs, t.compared, kSignMargin,
                t.enhanced_compared, t.limit_failures, t.flips, t.worst_flip_ref,
                t.enhanced_flips, t.folded, s);
    EXPECT_EQ(t.limit_failures, 0);
    EXPECT_EQ(t.flips, 0);
    // The property must have been exercised, not vacuously true.
    EXPECT_GT(t.active_pairs, kVectorsPerShard / 2);
    EXPECT_GT(t.compared, kVectorsPerShard);
    EXPECT_GT(t.enhanced_compared, kVectorsPerShard / 4);
}

}  // namespace

TEST(ControlStepOverflowProperty, Shard0) { run_shard(0); }
TEST(ControlStepOverflowProperty, Shard1) { run_shard(1); }
TEST(ControlStepOverflowProperty, Shard2) { run_shard(2); }
TEST(ControlStepOverflowProperty, Shard3) { run_shard(3); }
static_assert(kShards * kVectorsPerShard >= 1000000, "the property needs >= 10^6 vectors");
