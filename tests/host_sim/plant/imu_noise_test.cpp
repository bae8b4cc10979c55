// The simulated IMU's noise model (host_sim/sensors/imu_sensor.hpp): per axis a bias drawn once
// per run and white Gaussian noise per sample. Checked on all six channels at rest, N = 20000
// samples each:
//   - level: the sample sigma within 5% of the stated sigma (its standard error is 0.5%);
//   - whiteness: the normalised autocorrelation at lags 1-20 inside the white-noise band,
//     every lag within 4/sqrt(N) and at most 12 of the 120 lags beyond 2/sqrt(N) (5% expected);
//   - bias constancy: the four quarter-run means agree within 4 standard errors of a
//     difference of means (sigma sqrt(2 / (N/4))), and the bias is per run: it stays when the
//     truth changes, and over 400 seeds its spread is the stated bias sigma within 15%.
// The same checks reject coloured noise (AR(1), phi = 0.1) and a bias that drifts by one noise
// sigma over the run, so they are not vacuous.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "host_sim/sensors/imu_sensor.hpp"

namespace {

using namespace mht::sim;

constexpr int kN = 20000;
constexpr int kLags = 20;

double mean_of(const std::vector<double>& x, size_t from, size_t to) {
    double s = 0;
    for (size_t i = from; i < to; ++i) s += x[i];
    return s / static_cast<double>(to - from);
}

// Normalised autocorrelation rho_k, k = 1..kLags.
std::array<double, kLags> autocorrelation(const std::vector<double>& x) {
    const double m = mean_of(x, 0, x.size());
    double c0 = 0;
    for (double v : x) c0 += (v - m) * (v - m);
    std::array<double, kLags> rho{};
    for (int k = 1; k <= kLags; ++k) {
        double c = 0;
        for (size_t i = static_cast<size_t>(k); i < x.size(); ++i) c += (x[i] - m) * (x[i - static_cast<size_t>(k)] - m);
        rho[static_cast<size_t>(k - 1)] = c / c0;
    }
    return rho;
}

struct Verdict {
    int beyond_2 = 0;      // lags with |rho| > 2/sqrt(N)
    double worst_rho = 0;  // max |rho| over the lags
    double worst_quarter_z = 0;  // largest quarter-mean difference in standard errors
};

Verdict judge(const std::vector<double>& x, double sigma) {
    Verdict v;
    const double band = 1.0 / std::sqrt(static_cast<double>(x.size()));
    for (double r : autocorrelation(x)) {
        v.worst_rho = std::max(v.worst_rho, std::abs(r));
        if (std::abs(r) > 2 * band) ++v.beyond_2;
    }
    const size_t q = x.size() / 4;
    const double se = sigma * std::sqrt(2.0 / static_cast<double>(q));
    for (size_t a = 0; a < 4; ++a)
        for (size_t b = a + 1; b < 4; ++b) {
            const double d = mean_of(x, a * q, (a + 1) * q) - mean_of(x, b * q, (b + 1) * q);
            v.worst_quarter_z = std::max(v.worst_quarter_z, std::abs(d) / se);
        }
    return v;
}

constexpr ImuTruth kStill{{0, 0, 0}, {0, 0, 9.81}};

// Channel c: 0-2 gyro x, y, z; 3-5 accel x, y, z.
double channel(const ImuReading& r, int c) { return c < 3 ? r.gyro_radps[static_cast<size_t>(c)] : r.accel_mps2[static_cast<size_t>(c - 3)]; }
double sigma_of(const ImuNoiseParams& p, int c) { return c < 3 ? p.gyro_noise_radps : p.accel_noise_mps2; }
double bias_sigma_of(const ImuNoiseParams& p, int c) { return c < 3 ? p.gyro_bias_sigma_radps : p.accel_bias_sigma_mps2; }

TEST(ImuNoise, WhiteAtTheStatedLevelWithAConstantPerRunBias) {
    const ImuNoiseParams p;
    ImuSensor imu(3);
    std::vector<std::vector<double>> x(6, std::vector<double>(kN));
    for (int i = 0; i < kN; ++i) {
        const ImuReading r = imu.measure(kStill);
        for (int c = 0; c < 6; ++c) x[static_cast<size_t>(c)][static_cast<size_t>(i)] = channel(r, c);
    }
    int beyond_2 = 0;
    for (int c = 0; c < 6; ++c) {
        const std::vector<double>& v = x[static_cast<size_t>(c)];
        const double m = mean_of(v, 0, v.size());
        double var = 0;
        for (double s : v) var += (s - m) * (s - m);
        const double sigma = sigma_of(p, c);
        EXPECT_NEAR(std::sqrt(var / kN), sigma, 0.05 * sigma) << "channel " << c;
        const Verdict verdict = judge(v, sigma);
        std::printf("channel %d: sigma %.5f (stated %.5f), max |rho_1..20| %.4f (2/sqrt(N) = %.4f), "
                    "quarter means within %.2f standard errors\n",
                    c, std::sqrt(var / kN), sigma, verdict.worst_rho, 2 / std::sqrt(double{kN}),
                    verdict.worst_quarter_z);
        EXPECT_LE(verdict.worst_rho, 4 / std::sqrt(double{kN})) << "channel " << c;
        EXPECT_LE(verdict.worst_quarter_z, 4.0) << "channel " << c << ": the bias moved within the run";
        beyond_2 += verdict.beyond_2;
    }
    EXPECT_LE(beyond_2, 12) << "of " << 6 * kLags << " lags beyond 2/sqrt(N) (5% expected)";
}

TEST(ImuNoise, TheBiasIsPerRunAndIndependentOfTheTruth) {
    const ImuNoiseParams p;
    // The same run: the bias seen at rest is seen on a turning, tilted robot too.
    ImuSensor imu(7);
    const ImuTruth moving{{0.2, -0.1, 0.4}, {1.5, -0.7, 9.6}};
    const double truth_moving[6] = {0.2, -0.1, 0.4, 1.5, -0.7, 9.6}, truth_still[6] = {0, 0, 0, 0, 0, 9.81};
    double still[6] = {}, turning[6] = {};
    constexpr int kHalf = 10000;
    for (int i = 0; i < kHalf; ++i) {
        const ImuReading a = imu.measure(kStill), b = imu.measure(moving);
        for (int c = 0; c < 6; ++c) {
            still[c] += channel(a, c) / kHalf;
            turning[c] += channel(b, c) / kHalf;
        }
    }
    for (int c = 0; c < 6; ++c) {
        const double se = sigma_of(p, c) * std::sqrt(2.0 / kHalf);
        EXPECT_NEAR(turning[c] - truth_moving[c], still[c] - truth_still[c], 4 * se) << "channel " << c;
    }
    // Across runs the bias is drawn: its spread over 400 seeds is the stated bias sigma.
    constexpr int kRuns = 400;
    double sum2[6] = {};
    for (int seed = 1; seed <= kRuns; ++seed) {
        ImuSensor run(static_cast<uint64_t>(seed));
        double m[6] = {};
        for (int i = 0; i < 100; ++i) {
            const ImuReading r = run.measure(kStill);
            for (int c = 0; c < 6; ++c) m[c] += (channel(r, c) - truth_still[c]) / 100;
        }
        for (int c = 0; c < 6; ++c) sum2[c] += m[c] * m[c];
    }
    for (int c = 0; c < 6; ++c) {
        // Each run's mean carries sigma / 10 of noise besides its bias.
        const double expected = std::sqrt(std::pow(bias_sigma_of(p, c), 2) + std::pow(sigma_of(p, c) / 10, 2));
        EXPECT_NEAR(std::sqrt(sum2[c] / kRuns), expected, 0.15 * expected) << "channel " << c;
    }
}

// The checks above have teeth: coloured noise and a drifting bias fail them.
TEST(ImuNoise, TheChecksRejectColouredNoiseAndADriftingBias) {
    std::mt19937_64 rng(11);
    std::normal_distribution<double> unit(0.0, 1.0);
    std::vector<double> ar(kN), drift(kN);
    double prev = 0;
    for (int i = 0; i < kN; ++i) {
        prev = 0.1 * prev + unit(rng);
        ar[static_cast<size_t>(i)] = prev;
        drift[static_cast<size_t>(i)] = unit(rng) + static_cast<double>(i) / kN;  // +1 sigma over the run
    }
    EXPECT_GT(judge(ar, 1.0).worst_rho, 4 / std::sqrt(double{kN}));
    EXPECT_GT(judge(drift, 1.0).worst_quarter_z, 4.0);
}

}  // namespace
