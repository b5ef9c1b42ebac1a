#include "periodic_lowpass.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vec2.hpp"

namespace og {

PeriodicSignal::PeriodicSignal(const std::vector<double>& x, double period_s, double cutoff_hz)
    : period_(period_s) {
  const int n = static_cast<int>(x.size()) - 1;
  if (n < 4) throw std::invalid_argument("a cycle needs at least 5 samples");
  x0_ = x.front();
  trend_ = (x.back() - x.front()) / period_s;
  std::vector<double> y(n);
  for (int k = 0; k < n; ++k) y[k] = x[k] - x0_ - trend_ * (period_s * k / n);
  const int harmonics = (n - 1) / 2;  // below Nyquist
  cos_.assign(harmonics, 0.0);
  sin_.assign(harmonics, 0.0);
  mean_ = 0;
  for (double v : y) mean_ += v;
  mean_ /= n;
  // The DFT's angles 2 pi h k / n are the n-th roots of unity: one table of n, indexed h k mod n.
  std::vector<double> cos_root(n), sin_root(n);
  for (int m = 0; m < n; ++m) {
    cos_root[m] = std::cos(2 * kPi * m / n);
    sin_root[m] = std::sin(2 * kPi * m / n);
  }
  for (int h = 1; h <= harmonics; ++h) {
    double a = 0, b = 0;
    for (int k = 0; k < n; ++k) {
      const int m = static_cast<int>((static_cast<long>(h) * k) % n);
      a += y[k] * cos_root[m];
      b += y[k] * sin_root[m];
    }
    const double f_hz = h / period_s;
    const double gain = 1.0 / std::sqrt(1.0 + std::pow(f_hz / cutoff_hz, 8));
    // With an even n the Nyquist term is left out: it cannot be differentiated unambiguously.
    cos_[h - 1] = 2.0 * a / n * gain;
    sin_[h - 1] = 2.0 * b / n * gain;
  }
}

SignalSample PeriodicSignal::at(double t) const {
  SignalSample s{x0_ + trend_ * t + mean_, trend_, 0.0};
  const double w0 = 2 * kPi / period_;
  // cos and sin of each harmonic by the angle-addition recurrence: one pair of trig calls.
  const double c1 = std::cos(w0 * t), s1 = std::sin(w0 * t);
  double c = c1, sn = s1;
  for (std::size_t i = 0; i < cos_.size(); ++i) {
    const double w = w0 * static_cast<double>(i + 1);
    s.value += cos_[i] * c + sin_[i] * sn;
    s.rate += w * (-cos_[i] * sn + sin_[i] * c);
    s.accel += -w * w * (cos_[i] * c + sin_[i] * sn);
    const double next_c = c * c1 - sn * s1;
    sn = sn * c1 + c * s1;
    c = next_c;
  }
  return s;
}

PeriodicSignalBank::PeriodicSignalBank(const std::vector<PeriodicSignal>& signals)
    : count_(static_cast<int>(signals.size())) {
  if (signals.empty()) return;
  period_ = signals.front().period_;
  harmonics_ = static_cast<int>(signals.front().cos_.size());
  cos_.resize(static_cast<std::size_t>(harmonics_) * count_);
  sin_.resize(cos_.size());
  for (int j = 0; j < count_; ++j) {
    const PeriodicSignal& p = signals[j];
    if (p.period_ != period_ || static_cast<int>(p.cos_.size()) != harmonics_)
      throw std::invalid_argument("a signal bank needs one period and one sample count");
    x0_.push_back(p.x0_);
    trend_.push_back(p.trend_);
    mean_.push_back(p.mean_);
    for (int i = 0; i < harmonics_; ++i) {
      cos_[static_cast<std::size_t>(i) * count_ + j] = p.cos_[i];
      sin_[static_cast<std::size_t>(i) * count_ + j] = p.sin_[i];
    }
  }
}

void PeriodicSignalBank::at(double t, SignalSample* out) const {
  constexpr int kMax = 32;
  if (count_ > kMax) throw std::invalid_argument("a signal bank holds at most 32 signals");
  double value[kMax], rate[kMax], accel[kMax];
  for (int j = 0; j < count_; ++j) {
    value[j] = x0_[j] + trend_[j] * t + mean_[j];
    rate[j] = trend_[j];
    accel[j] = 0.0;
  }
  const double w0 = 2 * kPi / period_;
  const double c1 = std::cos(w0 * t), s1 = std::sin(w0 * t);
  double c = c1, sn = s1;
  for (int i = 0; i < harmonics_; ++i) {
    const double w = w0 * static_cast<double>(i + 1);
    const double ww = -w * w;
    const double* a = &cos_[static_cast<std::size_t>(i) * count_];
    const double* b = &sin_[static_cast<std::size_t>(i) * count_];
    for (int j = 0; j < count_; ++j) {
      const double u = a[j] * c + b[j] * sn;
      value[j] += u;
      rate[j] += w * (-a[j] * sn + b[j] * c);
      accel[j] += ww * u;
    }
    const double next_c = c * c1 - sn * s1;
    sn = sn * c1 + c * s1;
    c = next_c;
  }
  for (int j = 0; j < count_; ++j) out[j] = {value[j], rate[j], accel[j]};
}

std::vector<double> resample_uniform(const std::vector<double>& t, const std::vector<double>& x,
                                     int n) {
  std::vector<double> out(n + 1);
  const double t0 = t.front(), t1 = t.back();
  std::size_t j = 0;
  for (int k = 0; k <= n; ++k) {
    const double tk = t0 + (t1 - t0) * k / n;
    while (j + 2 < t.size() && t[j + 1] < tk) ++j;
    const double u = std::clamp((tk - t[j]) / (t[j + 1] - t[j]), 0.0, 1.0);
    out[k] = x[j] + u * (x[j + 1] - x[j]);
  }
  return out;
}

}  // namespace og
