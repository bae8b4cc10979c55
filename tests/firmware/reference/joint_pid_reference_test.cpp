// Joint-rate PID (12 joints, per-kind gains, derivative on the measurement, clamp to +-V_max,
// deadbeat back-calculation on the stored clamped output, validity gating, reset): the
// firmware's Q16, float and double instances against the independent Eigen model, over 10^5
// random sequences of 10-40 ticks.
//
// Both sides see the same quantised inputs (Q16 first, the model gets the double of it).
// Tolerance on every voltage at every tick: |a - b| <= 1e-3 |b| + 1e-4 V. Unlike the
// leader-follower law there is no trigonometry here: the rate error is an exact Q16
// difference, the integral and the derivative state are held in Q32.32, so the Q16 voltages
// should sit within a few LSB of the model over the whole domain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "firmware/control/joint_pid.hpp"
#include "firmware/math/q16.hpp"
#include "tests/firmware/reference/reference_models.hpp"

namespace {

using mht::kJointCount;
using mht::Q16;

constexpr double kRelTol = 1e-3;
constexpr double kAbsTol = 1e-4;
constexpr int kSequences = 100000;

double quantise(double v) { return Q16::from_double(v).to_double(); }
double pick(std::mt19937_64& rng, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}
bool chance(std::mt19937_64& rng, double p) { return pick(rng, 0.0, 1.0) < p; }

template <class T>
double to_d(T v) {
    return mht::NumTraits<T>::to_double(v);
}

struct Report {
    double max_abs = 0.0, max_ratio = 0.0;
    long failures = 0, samples = 0, clamped = 0, clamp_mismatch = 0, invalid = 0, resets = 0;
    long windup_sequences = 0;
};

// Per-kind gains from a wide range (hip/knee rate loops, wheel speed loops), sometimes zero.
struct KindGains {
    double kp, ki, kd, tau;
};

KindGains draw_gains(std::mt19937_64& rng) {
    auto gain = [&](double hi) { return chance(rng, 0.15) ? 0.0 : quantise(pick(rng, 0.0, hi)); };
    return KindGains{gain(10.0), gain(50.0), gain(0.1),
                     chance(rng, 0.2) ? 0.0 : quantise(pick(rng, 0.002, 0.1))};
}

template <class T>
Report run() {
    std::mt19937_64 rng(0x504944);  // "PID"
    Report rep;
    for (int seq = 0; seq < kSequences; ++seq) {
        const KindGains kinds[3] = {draw_gains(rng), draw_gains(rng), draw_gains(rng)};
        const double v_max = quantise(pick(rng, 3.0, 24.0));
        const double dt = chance(rng, 0.8) ? quantise(0.01) : quantise(pick(rng, 0.002, 0.05));
        const bool windup = chance(rng, 0.2);
        const int ticks = static_cast<int>(10 + rng() % 31);

        mht::JointPidParams<T> fp;
        mht::JointPidGains<T>* firmware_kinds[3] = {&fp.hip, &fp.knee, &fp.wheel};
        mht_ref::PidGainsByJoint ref_gains;
        for (int kind = 0; kind < 3; ++kind) {
            const KindGains& g = kinds[kind];
            *firmware_kinds[kind] = mht::JointPidGains<T>{mht::num<T>(g.kp), mht::num<T>(g.ki),
                                                          mht::num<T>(g.kd), mht::num<T>(g.tau)};
        }
        for (int j = 0; j < kJointCount; ++j) {
            const KindGains& g = kinds[j % 3];
            ref_gains.kp(j) = g.kp;
            ref_gains.ki(j) = g.ki;
            ref_gains.kd(j) = g.kd;
            ref_gains.tau(j) = g.tau;
        }
        fp.max_voltage = mht::num<T>(v_max);
        fp.dt = mht::num<T>(dt);
        ref_gains.v_max = v_max;
        ref_gains.dt = dt;
        rep.windup_sequences += windup ? 1 : 0;

        mht::JointRatePid<T> pid;
        mht_ref::JointPidRef model;
        double desired[kJointCount], measured[kJointCount];
        bool valid[kJointCount];
        for (int j = 0; j < kJointCount; ++j) {
            const double span = j % 3 == 2 ? 20.0 : 3.0;  // wheels spin faster than legs
            desired[j] = pick(rng, -span, span);
            measured[j] = desired[j] + pick(rng, -0.5, 0.5);
            valid[j] = true;
        }
        for (int k = 0; k < ticks; ++k) {
            for (int j = 0; j < kJointCount; ++j) {
                const double span = j % 3 == 2 ? 20.0 : 3.0;
                if (windup) {
                    // A joint that cannot follow (stuck, or at its stop): a held error, then
                    // the demand reverses half-way through.
                    if (k == ticks / 2) desired[j] = 2.0 * measured[j] - desired[j];
                } else if (chance(rng, 0.05)) {
                    desired[j] = pick(rng, -span, span);  // a step of the demand
                } else {
                    desired[j] += pick(rng, -0.05, 0.05) * span;
                    // The measurement chases the demand with noise: a crude plant.
                    measured[j] += 0.3 * (desired[j] - measured[j]) + pick(rng, -0.02, 0.02) * span;
                }
                // Dropouts: rare, short.
                valid[j] = valid[j] ? !chance(rng, 0.01) : chance(rng, 0.3);
            }
            if (chance(rng, 0.02)) {
                pid.reset();
                model.reset();
                ++rep.resets;
            }

            T desired_t[kJointCount], measured_t[kJointCount];
            mht_ref::JointArray desired_ref, measured_ref;
            mht_ref::JointMask valid_ref;
            for (int j = 0; j < kJointCount; ++j) {
                desired_ref(j) = quantise(desired[j]);
                measured_ref(j) = quantise(measured[j]);
                valid_ref(j) = valid[j];
                desired_t[j] = mht::num<T>(desired_ref(j));
                measured_t[j] = mht::num<T>(measured_ref(j));
                rep.invalid += valid[j] ? 0 : 1;
            }
            const mht::JointPidOutput<T> got = pid.step(fp, desired_t, measured_t, valid);
            mht_ref::JointMask clamped_ref;
            const mht_ref::JointArray want =
                model.step(ref_gains, desired_ref, measured_ref, valid_ref, &clamped_ref);
            for (int j = 0; j < kJointCount; ++j) {
                const double d = std::abs(to_d(got.voltage[j]) - want(j));
                const double ratio = d / (kRelTol * std::abs(want(j)) + kAbsTol);
                rep.max_abs = std::max(rep.max_abs, d);
                rep.max_ratio = std::max(rep.max_ratio, ratio);
                rep.failures += ratio > 1.0 ? 1 : 0;
                const bool clamped = (got.clamped_mask >> j) & 1u;
                rep.clamped += clamped ? 1 : 0;
                // A clamp decision may only differ when the unclamped value is within
                // rounding of V_max, so the voltages must then agree anyway (checked above).
                rep.clamp_mismatch += clamped != clamped_ref(j) ? 1 : 0;
                ++rep.samples;
            }
            EXPECT_EQ((got.limit_flags & mht::kLimitVoltage) != 0, got.clamped_mask != 0);
        }
    }
    return rep;
}

void print(const char* type, const Report& r) {
    std::printf(
        "[%s] %d sequences, %ld joint-ticks (clamped %ld, invalid %ld, resets %ld, wind-up "
        "sequences %ld)\n  max |dev| %.3g V, worst dev/tolerance %.3g, beyond tolerance %ld, "
        "clamp decisions differing %ld\n",
        type, kSequences, r.samples, r.clamped, r.invalid, r.resets, r.windup_sequences,
        r.max_abs, r.max_ratio, r.failures, r.clamp_mismatch);
}

void expect_coverage(const Report& r) {
    EXPECT_GT(r.clamped, r.samples / 20);
    EXPECT_GT(r.invalid, r.samples / 100);
    EXPECT_GT(r.resets, 1000);
    EXPECT_GT(r.windup_sequences, kSequences / 10);
    EXPECT_LT(r.clamp_mismatch, r.samples / 10000);
}

}  // namespace

TEST(JointPidReference, Q16MatchesEigenModel) {
    const Report r = run<Q16>();
    print("Q16", r);
    expect_coverage(r);
    EXPECT_EQ(r.failures, 0);
}

TEST(JointPidReference, FloatMatchesEigenModel) {
    const Report r = run<float>();
    print("float", r);
    expect_coverage(r);
    EXPECT_EQ(r.failures, 0);
}

TEST(JointPidReference, DoubleMatchesEigenModelToRounding) {
    const Report r = run<double>();
    print("double", r);
    EXPECT_EQ(r.clamp_mismatch, 0);
    EXPECT_LT(r.max_abs, 1e-9);
}
