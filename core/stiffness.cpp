#include "stiffness.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace og {
namespace {

// J(K) = sum_t w_t sum_j |m_tj - K d_tj|: the data of one rest angle.
struct Terms {
  std::vector<double> w;
  std::vector<std::array<double, kJointCount>> m, d;

  double j(double k, std::array<double, kJointCount>* per_joint = nullptr) const {
    double total = 0;
    for (std::size_t t = 0; t < w.size(); ++t)
      for (int jn = 0; jn < kJointCount; ++jn) {
        const double v = w[t] * std::abs(m[t][jn] - k * d[t][jn]);
        total += v;
        if (per_joint) (*per_joint)[jn] += v;
      }
    return total;
  }

  // Exact minimiser over [lo, hi]: the weighted median of m/d with weights w |d|.
  double argmin(double lo, double hi) const {
    std::vector<std::pair<double, double>> r;
    double total = 0;
    for (std::size_t t = 0; t < w.size(); ++t)
      for (int jn = 0; jn < kJointCount; ++jn)
        if (d[t][jn] != 0) {
          r.emplace_back(m[t][jn] / d[t][jn], w[t] * std::abs(d[t][jn]));
          total += r.back().second;
        }
    if (r.empty()) return lo;
    std::sort(r.begin(), r.end());
    double acc = 0, k = r.back().first;
    for (const auto& [ratio, weight] : r) {
      acc += weight;
      if (acc >= total / 2) {
        k = ratio;
        break;
      }
    }
    return std::clamp(k, lo, hi);
  }
};

Terms terms(const std::vector<InverseDynamicsSample>& s, const StiffnessOptions& o, double rest) {
  Terms tm;
  const std::size_t n = s.size();
  for (std::size_t t = 0; t < n; ++t) {
    const double prev = t > 0 ? s[t - 1].time_s : s[t].time_s;
    const double next = t + 1 < n ? s[t + 1].time_s : s[t].time_s;
    tm.w.push_back(0.5 * (next - prev));
    std::array<double, kJointCount> m = s[t].moment_nm, d{};
    for (Side side : {Side::kRight, Side::kLeft}) {
      if ((o.side == SpringSide::kRight && side == Side::kLeft) ||
          (o.side == SpringSide::kLeft && side == Side::kRight))
        continue;
      const int ankle = joint_index(JointKind::kAnkle, side);
      d[ankle] = spring_lever(o.engagement, s[t].ankle_angle_rad[static_cast<int>(side)], rest);
    }
    if (s[t].split_free) {  // least effort re-solved with the spring: project d off the split
      const auto& G = s[t].split_sensitivity;  // one or two free columns
      Eigen::Matrix<double, kJointCount, 1> dv;
      for (int j = 0; j < kJointCount; ++j) dv[j] = d[j];
      dv -= G * G.completeOrthogonalDecomposition().solve(dv);
      for (int j = 0; j < kJointCount; ++j) d[j] = dv[j];
    }
    tm.m.push_back(m);
    tm.d.push_back(d);
  }
  return tm;
}

// The best K for one rest angle, and its J.
std::pair<double, double> best_k(const Terms& tm, const StiffnessOptions& o) {
  const double k = tm.argmin(o.k_min_nm_per_rad, o.k_max_nm_per_rad);
  return {k, tm.j(k)};
}

double optimise_rest_angle(const std::vector<InverseDynamicsSample>& s, const StiffnessOptions& o) {
  double lo = 0, hi = 0;  // the cycle's ankle range, and neutral
  for (const auto& x : s)
    for (double phi : x.ankle_angle_rad) lo = std::min(lo, phi), hi = std::max(hi, phi);
  const auto cost = [&](double rest) { return best_k(terms(s, o, rest), o).second; };
  constexpr int kGrid = 120;
  double best = 0, best_j = cost(0.0);
  double step = (hi - lo) / kGrid;
  for (int i = 0; i <= kGrid; ++i) {
    const double r = lo + i * step, j = cost(r);
    if (j < best_j) best = r, best_j = j;
  }
  // Golden section in the grid cell around the best point.
  double a = best - step, b = best + step;
  const double g = (std::sqrt(5.0) - 1) / 2;
  double c = b - g * (b - a), d = a + g * (b - a), fc = cost(c), fd = cost(d);
  for (int it = 0; it < 40; ++it) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = cost(c);
    } else {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = cost(d);
    }
  }
  const double refined = fc < fd ? c : d;
  return std::min(fc, fd) < best_j ? refined : best;
}

}  // namespace

double effort_integral(const std::vector<InverseDynamicsSample>& s, const StiffnessOptions& o,
                       double rest, double k) {
  return terms(s, o, rest).j(k);
}

double effort_integral(const std::vector<double>& times,
                       const std::vector<std::array<double, kJointCount>>& moments) {
  std::vector<InverseDynamicsSample> s(times.size());
  for (std::size_t t = 0; t < times.size(); ++t)
    s[t].time_s = times[t], s[t].moment_nm = moments[t];
  StiffnessOptions none;
  return terms(s, none, 0.0).j(0.0);
}

StiffnessStudy stiffness_study(const std::vector<InverseDynamicsSample>& s,
                               const StiffnessOptions& o) {
  if (s.size() < 2) throw std::invalid_argument("the stiffness study needs at least two samples");
  StiffnessStudy st;
  st.rest_angle_rad = o.rest_angle_rad ? *o.rest_angle_rad : optimise_rest_angle(s, o);
  const Terms tm = terms(s, o, st.rest_angle_rad);
  std::tie(st.k_opt_nm_per_rad, st.j_min_nm_s) = best_k(tm, o);
  st.j_without_nm_s = tm.j(0.0, &st.j_per_joint_without);
  tm.j(st.k_opt_nm_per_rad, &st.j_per_joint_at_opt);
  for (int i = 0; i < o.points; ++i) {
    const double k = o.points > 1 ? o.k_min_nm_per_rad + (o.k_max_nm_per_rad - o.k_min_nm_per_rad) *
                                                             i / (o.points - 1)
                                  : o.k_min_nm_per_rad;
    st.k_nm_per_rad.push_back(k);
    st.j_nm_s.push_back(tm.j(k));
  }
  // J is convex in K: bisect for the ends of the 1 % band on either side of the minimum.
  const double limit = 1.01 * st.j_min_nm_s;
  const auto edge = [&](double inside, double outside) {
    if (tm.j(outside) <= limit) return outside;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (inside + outside);
      (tm.j(mid) <= limit ? inside : outside) = mid;
    }
    return inside;
  };
  st.k_within_1pct_lo = edge(st.k_opt_nm_per_rad, o.k_min_nm_per_rad);
  st.k_within_1pct_hi = edge(st.k_opt_nm_per_rad, o.k_max_nm_per_rad);
  return st;
}

}  // namespace og
