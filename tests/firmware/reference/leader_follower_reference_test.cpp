// The leader-follower law (eqs. 5-8 with dead-zones, saturation, anti-windup, filtered
// derivative, override, reset): the firmware's Q16, float and double instances against the
// independent Eigen model, over 10^5 random sequences of 10-80 ticks each.
//
// Both sides see the same quantised inputs: every input and parameter is converted to Q16
// first and the model gets the double of that Q16 value. Tolerance on e_x, e_y, v_xd and
// omega_d at every tick: |a - b| <= 1e-3 |b| + 1e-4.
//
// Where that holds, honestly: the Q16 errors e_x, e_y carry the rounding of sin/cos (about
// 0.6 LSB measured, 2 LSB by contract) times the ranges, up to 4 LSB at 5 m. The law passes
// that on multiplied by K_P, and by about 2 K_D / (tau + dt) through the derivative: 1e-4 is
// only 6.5 LSB. So the tolerance is asserted over the envelope the robot uses (ranges <= 4 m,
// K_P <= 1.2, K_I <= 1 and 2 in wind-up runs, K_D <= 0.1, tau >= 0.05 s, 100 Hz; the paper's
// manoeuvres use 1-3.5 m), which a test asserts holds the parameter table's defaults (K_Px
// 0.989, K_Py 0.2062), and over sequences run on exactly those defaults. Over a wider domain (8 m, K_P 3, K_D 0.5, tau 0, dt 2-50 ms) the
// test counts the ticks beyond the tolerance and asserts instead that every deviation is
// within the error propagated from that rounding: no worse than the arithmetic explains.
//
// One more exception is counted and reported, not hidden: eq. 8 is discontinuous where the
// (dead-zoned) e_y crosses zero, its integral term jumping from -K_Iy Int to +K_Iy Int. When
// e_y is within rounding of that point the Q16 law may see the other side, and no numeric
// tolerance covers a jump. On such a tick (the test checks |e_y| really is within 1e-4 m of
// the switch) the model is re-run using the firmware's sign for that tick; all else is its
// own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>

#include "firmware/control/leader_follower.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/params/params.hpp"
#include "tests/firmware/reference/reference_models.hpp"

namespace {

using mht::Q16;

constexpr double kRelTol = 1e-3;
constexpr double kAbsTol = 1e-4;
constexpr int kSequences = 100000;
constexpr double kPi = 3.141592653589793;

double quantise(double v) { return Q16::from_double(v).to_double(); }

template <class T>
double to_d(T v) {
    return mht::NumTraits<T>::to_double(v);
}

struct Deviation {
    double max_abs = 0.0;
    double max_ratio = 0.0;
    long failures = 0;              // beyond the tolerance
    double max_propagated = 0.0;    // |a - b| / (tolerance + propagated rounding)
    long beyond_propagated = 0;
    void add(double got, double want, double propagated = 0.0) {
        const double d = std::abs(got - want);
        const double tolerance = kRelTol * std::abs(want) + kAbsTol;
        max_abs = std::max(max_abs, d);
        max_ratio = std::max(max_ratio, d / tolerance);
        max_propagated = std::max(max_propagated, d / (tolerance + propagated));
        if (d > tolerance) ++failures;
        if (d > tolerance + propagated) ++beyond_propagated;
    }
};

constexpr double kLsb = 1.0 / 65536.0;
constexpr double kTrigLsb = 2.0;  // fixed_math.hpp's contract for sin/cos

struct Report {
    Deviation e_x, e_y, v, omega;
    long ticks = 0, sign_switch_ticks = 0, bad_sign_switch = 0;
    long saturated_v = 0, saturated_omega = 0, dead_zone = 0, override_ticks = 0, resets = 0;
    long windup_sequences = 0;
};

// A random sequence: parameters, a leader that drifts, jumps, hovers around the setpoint (so
// the dead-zones act) or holds still far away (so the integrators wind up against the limits,
// then the error flips sign), setpoint steps, the override toggling, and resets.
struct Scenario {
    mht_ref::LawParams params;
    int ticks = 0;
    bool windup = false;
};

double pick(std::mt19937_64& rng, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}
bool chance(std::mt19937_64& rng, double p) { return pick(rng, 0.0, 1.0) < p; }

// The envelope a test draws from.
struct Domain {
    double max_range;  // m, leader range and jumps
    double kp_max, ki_max, kd_max;
    double tau_min;      // s, derivative low-pass
    bool vary_dt;        // else the firmware's fixed 100 Hz
    bool firmware_defaults = false;  // every sequence on the parameter table's defaults
};

// The parameter table's defaults (tools/params/params.py), as the law sees them.
mht_ref::LawParams default_law_params() {
    const mht::LeaderFollowerParams<double> f = mht::default_params<double>().lf;
    mht_ref::LawParams p;
    p.kp = {quantise(f.kp_x), quantise(f.kp_y)};
    p.ki = {quantise(f.ki_x), quantise(f.ki_y)};
    p.kd = {quantise(f.kd_x), quantise(f.kd_y)};
    p.dead_zone = {quantise(f.dead_zone_x), quantise(f.dead_zone_y)};
    p.limit = {quantise(f.max_speed), quantise(f.max_turn_rate)};
    p.tau = quantise(f.derivative_tau);
    p.dt = quantise(mht::kControlPeriodS);
    return p;
}

Scenario draw_scenario(std::mt19937_64& rng, const Domain& d) {
    Scenario s;
    mht_ref::LawParams& p = s.params;
    auto gain = [&](double hi) { return chance(rng, 0.15) ? 0.0 : quantise(pick(rng, 0.0, hi)); };
    p.kp = {gain(d.kp_max), gain(d.kp_max)};
    p.ki = {gain(d.ki_max), gain(d.ki_max)};
    p.kd = {gain(d.kd_max), gain(d.kd_max)};
    auto width = [&](double hi) { return chance(rng, 0.4) ? 0.0 : quantise(pick(rng, 0.0, hi)); };
    p.dead_zone = {width(0.2), width(0.2)};
    p.limit = {quantise(pick(rng, 0.1, 1.5)), quantise(pick(rng, 0.1, 1.0))};
    p.tau = d.tau_min <= 0.0 && chance(rng, 0.2) ? 0.0 : quantise(pick(rng, d.tau_min, 0.2));
    p.dt = !d.vary_dt || chance(rng, 0.7) ? quantise(0.01) : quantise(pick(rng, 0.002, 0.05));
    s.windup = chance(rng, 0.2);
    if (s.windup) p.ki = {quantise(pick(rng, 0.5, 2.0)), quantise(pick(rng, 0.5, 2.0))};
    s.ticks = static_cast<int>(10 + rng() % 71);
    if (d.firmware_defaults) p = default_law_params();
    return s;
}

constexpr Domain kEnvelope{4.0, 1.2, 1.0, 0.1, 0.05, false};
constexpr Domain kDefaults{4.0, 1.2, 1.0, 0.1, 0.05, false, true};
constexpr Domain kWide{8.0, 3.0, 1.0, 0.5, 0.0, true};

template <class T>
mht::LeaderFollowerParams<T> firmware_params(const mht_ref::LawParams& p) {
    auto t = [](double v) { return mht::num<T>(v); };
    mht::LeaderFollowerParams<T> f;
    f.kp_x = t(p.kp(0));
    f.ki_x = t(p.ki(0));
    f.kd_x = t(p.kd(0));
    f.kp_y = t(p.kp(1));
    f.ki_y = t(p.ki(1));
    f.kd_y = t(p.kd(1));
    f.dead_zone_x = t(p.dead_zone(0));
    f.dead_zone_y = t(p.dead_zone(1));
    f.max_speed = t(p.limit(0));
    f.max_turn_rate = t(p.limit(1));
    f.derivative_tau = t(p.tau);
    f.dt = t(p.dt);
    return f;
}

template <class T>
Report run(int sequences, const Domain& d) {
    std::mt19937_64 rng(0x4d4854);  // "MHT"
    Report rep;
    for (int seq = 0; seq < sequences; ++seq) {
        const Scenario sc = draw_scenario(rng, d);
        rep.windup_sequences += sc.windup ? 1 : 0;
        const mht::LeaderFollowerParams<T> fp = firmware_params<T>(sc.params);
        mht::LeaderFollowerLaw<T> law;
        mht_ref::LeaderFollowerRef model;

        double range_d = pick(rng, 0.5, 3.0), bearing_d = pick(rng, -0.5, 0.5);
        double range = pick(rng, 0.0, d.max_range), bearing = pick(rng, -kPi, kPi);
        bool turn_override = chance(rng, 0.2);
        double largest_ranges = 0.0;  // max r_a + r_d so far this sequence
        double since_reset = 0.0;     // s
        const int flip_tick = sc.ticks / 2;
        for (int k = 0; k < sc.ticks; ++k) {
            if (sc.windup) {
                // Hold a large error, then mirror it about the setpoint: wind-up, then release.
                if (k == 0) {
                    range = range_d + pick(rng, 1.0, d.max_range - range_d);
                    bearing = bearing_d + pick(rng, 0.3, 1.2);
                }
                if (k == flip_tick) {
                    range = std::max(0.0, 2.0 * range_d - range);
                    bearing = 2.0 * bearing_d - bearing;
                }
            } else if (chance(rng, 0.08)) {
                range = pick(rng, 0.0, d.max_range);
                bearing = pick(rng, -kPi, kPi);
            } else if (chance(rng, 0.1)) {
                // Hover at the setpoint, within a few dead-zone widths.
                const double spread = 2.0 * std::max(0.01, sc.params.dead_zone.maxCoeff());
                const double dx = pick(rng, -spread, spread), dy = pick(rng, -spread, spread);
                const double x = range_d * std::cos(bearing_d) + dx;
                const double y = range_d * std::sin(bearing_d) + dy;
                range = std::hypot(x, y);
                bearing = std::atan2(y, x);
            } else {
                range = std::clamp(range + pick(rng, -0.05, 0.05), 0.0, d.max_range);
                bearing += pick(rng, -0.05, 0.05);
            }
            if (chance(rng, 0.03)) {
                range_d = pick(rng, 0.5, 3.0);
                bearing_d = pick(rng, -0.5, 0.5);
            }
            if (chance(rng, 0.05)) turn_override = !turn_override;
            if (chance(rng, 0.02)) {
                law.reset();
                model.reset();
                ++rep.resets;
                since_reset = 0.0;
            }

            mht_ref::LawInput in{quantise(range), quantise(bearing), quantise(range_d),
                                 quantise(bearing_d), turn_override};
            const mht::LeaderFollowerOutput<T> got = law.step(
                fp, mht::LeaderFollowerInput<T>{mht::num<T>(in.range), mht::num<T>(in.bearing),
                                                mht::num<T>(in.range_d),
                                                mht::num<T>(in.bearing_d), in.turn_override});
            const mht_ref::LeaderFollowerRef before = model;
            mht_ref::LawOutput want = model.step(sc.params, in);

            // The sign the firmware used in eq. 8: that of its own dead-zoned e_y.
            const T e_y_used = mht::dead_zone(got.e_y, fp.dead_zone_y);
            const double firmware_sign = to_d(mht::sign_of(e_y_used));
            if (!turn_override && firmware_sign != mht_ref::sgn(want.error_used(1))) {
                ++rep.sign_switch_ticks;
                if (std::abs(want.error_used(1)) > 1e-4) ++rep.bad_sign_switch;
                model = before;
                want = model.step(sc.params, in, firmware_sign);
            }

            // Rounding propagated through the law: e carries (r_a + r_d) trig errors plus one
            // rounding; P passes it times K_P, the filtered derivative at most twice it over
            // (tau + dt), the integral K_I times it per second; twice each for the unwinding,
            // which can hand P and D errors to the integral; a few LSB of the law's own.
            since_reset += sc.params.dt;
            largest_ranges = std::max(largest_ranges, in.range + in.range_d);
            const double e_error = (largest_ranges * kTrigLsb + 1.0) * kLsb;
            auto propagated = [&](int axis) {
                const mht_ref::LawParams& p = sc.params;
                return 2.0 * (p.kp(axis) + 2.0 * p.kd(axis) / (p.tau + p.dt)) * e_error +
                       p.ki(axis) * e_error * since_reset + 4.0 * kLsb;
            };
            rep.e_x.add(to_d(got.e_x), want.error(0), e_error);
            rep.e_y.add(to_d(got.e_y), want.error(1), e_error);
            rep.v.add(to_d(got.v_xd), want.command(0), propagated(0));
            rep.omega.add(to_d(got.omega_d), want.command(1), propagated(1));
            ++rep.ticks;
            rep.saturated_v += (got.limit_flags & mht::kLimitSpeed) ? 1 : 0;
            rep.saturated_omega += (got.limit_flags & mht::kLimitTurnRate) ? 1 : 0;
            rep.dead_zone += (got.limit_flags & mht::kLimitDeadZone) ? 1 : 0;
            rep.override_ticks += turn_override ? 1 : 0;
        }
    }
    return rep;
}

void print(const char* type, const char* domain, const Report& r) {
    std::printf(
        "[%s, %s] %d sequences, %ld ticks (v saturated %ld, omega saturated %ld, dead-zone "
        "%ld, override %ld, resets %ld, wind-up sequences %ld)\n"
        "  max |dev|: e_x %.3g m, e_y %.3g m, v %.3g m/s, omega %.3g rad/s\n"
        "  worst dev/tolerance: e_x %.3g, e_y %.3g, v %.3g, omega %.3g\n"
        "  ticks beyond tolerance: e_x %ld, e_y %ld, v %ld, omega %ld\n"
        "  worst dev/(tolerance + propagated rounding): v %.3g, omega %.3g\n"
        "  eq. 8 sign-switch ticks %ld\n",
        type, domain, kSequences, r.ticks, r.saturated_v, r.saturated_omega, r.dead_zone,
        r.override_ticks, r.resets, r.windup_sequences, r.e_x.max_abs, r.e_y.max_abs,
        r.v.max_abs, r.omega.max_abs, r.e_x.max_ratio, r.e_y.max_ratio, r.v.max_ratio,
        r.omega.max_ratio, r.e_x.failures, r.e_y.failures, r.v.failures, r.omega.failures,
        r.v.max_propagated, r.omega.max_propagated, r.sign_switch_ticks);
}

// The cases the sequences are meant to cover really occurred.
void expect_coverage(const Report& r) {
    EXPECT_GT(r.saturated_v, r.ticks / 100);
    EXPECT_GT(r.saturated_omega, r.ticks / 100);
    EXPECT_GT(r.dead_zone, r.ticks / 1000);
    EXPECT_GT(r.override_ticks, r.ticks / 20);
    EXPECT_GT(r.resets, 1000);
    EXPECT_GT(r.windup_sequences, kSequences / 10);
    EXPECT_EQ(r.bad_sign_switch, 0) << "a sign disagreement away from the switch is a bug";
}

void expect_within_tolerance(const Report& r) {
    EXPECT_EQ(r.e_x.failures, 0);
    EXPECT_EQ(r.e_y.failures, 0);
    EXPECT_EQ(r.v.failures, 0);
    EXPECT_EQ(r.omega.failures, 0);
}

}  // namespace

TEST(LeaderFollowerReference, Q16MatchesEigenModelInTheEnvelope) {
    const Report r = run<Q16>(kSequences, kEnvelope);
    print("Q16", "envelope", r);
    expect_coverage(r);
    expect_within_tolerance(r);
}

// The envelope where the strict tolerance is asserted must hold what the robot runs: the
// parameter table's defaults (a retune beyond it fails here, not silently outside the test).
TEST(LeaderFollowerReference, TheStrictEnvelopeHoldsTheFirmwareDefaults) {
    const mht_ref::LawParams p = default_law_params();
    for (int axis = 0; axis < 2; ++axis) {
        EXPECT_LE(p.kp(axis), kEnvelope.kp_max) << "axis " << axis;
        EXPECT_LE(p.ki(axis), kEnvelope.ki_max) << "axis " << axis;
        EXPECT_LE(p.kd(axis), kEnvelope.kd_max) << "axis " << axis;
        EXPECT_LE(p.dead_zone(axis), 0.2) << "axis " << axis;  // draw_scenario's widths
    }
    EXPECT_GE(p.limit(0), 0.1);
    EXPECT_LE(p.limit(0), 1.5);
    EXPECT_GE(p.limit(1), 0.1);
    EXPECT_LE(p.limit(1), 1.0);
    EXPECT_GE(p.tau, kEnvelope.tau_min);
    EXPECT_LE(p.tau, 0.2);
    EXPECT_EQ(p.dt, quantise(0.01));
}

// And the defaults themselves, not only random gains around them, meet the tolerance.
TEST(LeaderFollowerReference, Q16MatchesEigenModelOnTheFirmwareDefaults) {
    const Report r = run<Q16>(kSequences, kDefaults);
    print("Q16", "defaults", r);
    EXPECT_GT(r.saturated_v, r.ticks / 100);
    EXPECT_GT(r.dead_zone, r.ticks / 1000);
    EXPECT_EQ(r.bad_sign_switch, 0);
    expect_within_tolerance(r);
}

TEST(LeaderFollowerReference, Q16DeviationsOutsideTheEnvelopeAreOnlyPropagatedRounding) {
    const Report r = run<Q16>(kSequences, kWide);
    print("Q16", "wide", r);
    expect_coverage(r);
    EXPECT_EQ(r.e_x.failures + r.e_y.failures, 0) << "e_x, e_y meet the tolerance everywhere";
    EXPECT_EQ(r.v.beyond_propagated, 0);
    EXPECT_EQ(r.omega.beyond_propagated, 0);
}

TEST(LeaderFollowerReference, FloatMatchesEigenModel) {
    const Report r = run<float>(kSequences, kWide);
    print("float", "wide", r);
    expect_coverage(r);
    expect_within_tolerance(r);
}

// The double instance is the same law as the model, so it must agree to rounding; this is
// what shows the model and the template implement one specification.
TEST(LeaderFollowerReference, DoubleMatchesEigenModelToRounding) {
    const Report r = run<double>(kSequences, kWide);
    print("double", "wide", r);
    EXPECT_EQ(r.sign_switch_ticks, 0);
    EXPECT_LT(std::max({r.e_x.max_abs, r.e_y.max_abs, r.v.max_abs, r.omega.max_abs}), 1e-9);
}
