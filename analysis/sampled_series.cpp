#include "sampled_series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace og::api {

double interpolate(const std::vector<double>& t, const std::vector<double>& x, double q) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (t.empty() || q < t.front() - 1e-9 || q > t.back() + 1e-9) return kNaN;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    if (q > t[i + 1] + 1e-12) continue;
    const double u = t[i + 1] > t[i] ? (q - t[i]) / (t[i + 1] - t[i]) : 0.0;
    if (u <= 1e-9) return x[i];
    if (u >= 1 - 1e-9) return x[i + 1];
    return x[i] + u * (x[i + 1] - x[i]);  // NaN propagates
  }
  return x.back();
}

double max_rate_per_s(const std::vector<double>& t, const std::vector<double>& x) {
  double r = 0;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(x[i - 1]))
      r = std::max(r, std::abs(x[i] - x[i - 1]) / (t[i] - t[i - 1]));
  return r;
}

}  // namespace og::api
