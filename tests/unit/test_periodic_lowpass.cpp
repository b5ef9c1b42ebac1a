// The periodic zero-lag low-pass: known sinusoids in, known gains and exact derivatives out.
#include <gtest/gtest.h>

#include <cmath>

#include "core/periodic_lowpass.hpp"
#include "core/vec2.hpp"

namespace {

using og::kPi;

std::vector<double> sample(int n, double period, const std::function<double(double)>& f) {
  std::vector<double> x(n + 1);
  for (int k = 0; k <= n; ++k) x[k] = f(period * k / n);
  return x;
}

TEST(PeriodicLowpass, PassesLowFrequencyWithExactDerivatives) {
  const double T = 1.0, f = 2.0;  // 2 Hz, well under a 6 Hz cutoff
  const auto x = sample(70, T, [&](double t) { return 0.3 + std::sin(2 * kPi * f * t + 0.4); });
  const og::PeriodicSignal s(x, T, 6.0);
  const double gain = 1.0 / std::sqrt(1.0 + std::pow(f / 6.0, 8));
  for (double t : {0.0, 0.123, 0.5, 0.77}) {
    const auto v = s.at(t);
    const double w = 2 * kPi * f;
    EXPECT_NEAR(v.value, 0.3 + gain * std::sin(w * t + 0.4), 1e-9);
    EXPECT_NEAR(v.rate, gain * w * std::cos(w * t + 0.4), 1e-7);
    EXPECT_NEAR(v.accel, -gain * w * w * std::sin(w * t + 0.4), 1e-5);
  }
}

TEST(PeriodicLowpass, AttenuatesAboveCutoffByButterworthGain) {
  const double T = 1.0, f = 12.0;
  const auto x = sample(100, T, [&](double t) { return std::cos(2 * kPi * f * t); });
  const og::PeriodicSignal s(x, T, 6.0);
  const double gain = 1.0 / std::sqrt(1.0 + std::pow(f / 6.0, 8));  // 0.0624
  EXPECT_NEAR(s.at(0.0).value, gain, 1e-9);
  EXPECT_NEAR(s.at(0.5 / f).value, -gain, 1e-9);
}

TEST(PeriodicLowpass, KeepsALinearTrendWithoutRinging) {
  // A cycle that does not close (walking progression): x = v t + small oscillation.
  const double T = 0.98, v = 1.3;
  const auto x = sample(69, T, [&](double t) { return v * t + 0.01 * std::sin(2 * kPi * t / T); });
  const og::PeriodicSignal s(x, T, 6.0);
  for (double t : {0.0, 0.2, 0.49, 0.97}) {
    EXPECT_NEAR(s.at(t).value, v * t + 0.01 * std::sin(2 * kPi * t / T), 1e-6);
    EXPECT_NEAR(s.at(t).rate, v + 0.01 * 2 * kPi / T * std::cos(2 * kPi * t / T), 1e-5);
  }
}

TEST(PeriodicLowpass, ResamplesNonUniformTimes) {
  const std::vector<double> t = {0, 0.1, 0.3, 0.35, 1.0};
  const std::vector<double> x = {0, 1, 3, 3.5, 10};  // x = 10 t
  const auto u = og::resample_uniform(t, x, 4);
  ASSERT_EQ(u.size(), 5u);
  for (int k = 0; k <= 4; ++k) EXPECT_NEAR(u[k], 10.0 * k / 4, 1e-12);
}

}  // namespace

// The bank evaluates its signals together with the same operations as each signal alone: the
// same numbers, to the last bit.
TEST(PeriodicLowpass, BankGivesEachSignalsOwnValues) {
  const double T = 0.986;
  std::vector<og::PeriodicSignal> signals;
  for (int j = 0; j < 5; ++j)
    signals.emplace_back(sample(69, T,
                                [&](double t) {
                                  return std::sin(2 * kPi * (j + 1) * t / T + j) +
                                         0.1 * std::cos(2 * kPi * 9 * t / T) + 0.01 * j * t;
                                }),
                         T, 6.0);
  const og::PeriodicSignalBank bank(signals);
  ASSERT_EQ(bank.size(), 5);
  std::vector<og::SignalSample> out(5);
  for (double t : {0.0, 0.0123, 0.4, 0.93, 1.5}) {
    bank.at(t, out.data());
    for (int j = 0; j < 5; ++j) {
      const auto one = signals[j].at(t);
      EXPECT_EQ(out[j].value, one.value);
      EXPECT_EQ(out[j].rate, one.rate);
      EXPECT_EQ(out[j].accel, one.accel);
    }
  }
  signals.emplace_back(sample(40, T, [](double t) { return t; }), T, 6.0);
  EXPECT_THROW(og::PeriodicSignalBank{signals}, std::invalid_argument);
}
