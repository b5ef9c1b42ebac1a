#pragma once
// Zero-lag low-pass filtering and differentiation of one gait cycle, done in the frequency domain
// so that the cycle is treated as periodic and its ends do not ring. The gain is the magnitude of a
// 4th-order Butterworth filter, 1/sqrt(1 + (f/fc)^8) (-3 dB at the cutoff), with zero phase. The
// mismatch between the last and first sample is removed as a linear trend first, so a cycle that
// does not close exactly gives no jump.
#include <vector>

namespace og {

struct SignalSample {
  double value, rate, accel;  // x, dx/dt, d2x/dt2
};

class PeriodicSignal {
 public:
  // samples: N+1 values at t = 0, T/N, ..., T (the last one closes the cycle).
  PeriodicSignal(const std::vector<double>& samples, double period_s, double cutoff_hz);
  SignalSample at(double t_s) const;

 private:
  friend class PeriodicSignalBank;
  double period_ = 1, x0_ = 0, trend_ = 0;
  std::vector<double> cos_, sin_;  // harmonic k >= 1 amplitudes (already filtered)
  double mean_ = 0;
};

// Signals over one cycle (one period, one sample count) evaluated together: the harmonics'
// cosines and sines at t are computed once for all, and the signals run side by side in the
// innermost loop, which the compiler vectorises. Each value is the one PeriodicSignal::at gives,
// operation for operation.
class PeriodicSignalBank {
 public:
  PeriodicSignalBank() = default;
  // Throws std::invalid_argument when the signals' periods or sample counts differ.
  explicit PeriodicSignalBank(const std::vector<PeriodicSignal>& signals);
  int size() const { return count_; }
  void at(double t_s, SignalSample* out) const;  // size() samples, in the signals' order

 private:
  int count_ = 0, harmonics_ = 0;
  double period_ = 1;
  std::vector<double> x0_, trend_, mean_;
  std::vector<double> cos_, sin_;  // [harmonic][signal]
};

// Linear interpolation of (t, x) onto n+1 equally spaced times over [t.front(), t.back()].
std::vector<double> resample_uniform(const std::vector<double>& t, const std::vector<double>& x,
                                     int n);

}  // namespace og
