#include "measured_feet.hpp"

#include <algorithm>
#include <cmath>

#include "sampled_series.hpp"

namespace og::api {

namespace {

// x at q, linear between the samples; before the first or after the last one, between the last
// and the first a period later when the series wraps.
double value_at(const MeasuredFoot& f, const std::vector<double>& x, double q) {
  const std::vector<double>& t = f.time_s;
  const bool inside = q >= t.front() - 1e-9 && q <= t.back() + 1e-9;
  if (inside || !(f.wrap_period_s > 0)) return interpolate(t, x, q);
  const double last = t.back() - f.wrap_period_s;  // the last sample, a cycle earlier
  const double from = q < t.front() ? last : t.back(), to = from + (t.front() - last);
  const double u = (q - from) / (to - from);
  return x.back() + u * (x.front() - x.back());
}

// The centre of pressure at q: as value_at, but between a sample with one and a sample without
// (a lab writes none where its plate's load falls below its threshold, at a contact's ends) the
// one it has, held as the plate reader holds a contact's CoP beyond its loaded samples; NaN
// where neither has one.
double cop_at(const MeasuredFoot& f, const std::vector<double>& x, double q) {
  const double v = value_at(f, x, q);
  if (std::isfinite(v)) return v;
  const std::vector<double>& t = f.time_s;
  const auto after = std::upper_bound(t.begin(), t.end(), q);
  if (after == t.begin() || after == t.end()) return v;
  const std::size_t i = static_cast<std::size_t>(after - t.begin());
  if (std::isfinite(x[i - 1])) return x[i - 1];
  return x[i];
}

}  // namespace

MeasuredGrf MeasuredFeet::at(double t_s) const {
  MeasuredGrf m;
  for (int side = 0; side < 2; ++side) {
    const auto& f = foot[side];
    if (!f) continue;
    const auto value = [&](const std::vector<double>& x) { return value_at(*f, x, t_s); };
    const auto cop = [&](const std::vector<double>& x) { return cop_at(*f, x, t_s); };
    m[side] = plate_reading(Vec2(value(f->fx_n), value(f->fy_n)),
                            Vec2(cop(f->cop_rel_ankle_x_m), cop(f->cop_rel_ankle_y_m)));
  }
  return m;
}

std::vector<MeasuredGrf> MeasuredFeet::at(const std::vector<double>& times_s) const {
  std::vector<MeasuredGrf> out;
  out.reserve(times_s.size());
  for (double t : times_s) out.push_back(at(t));
  return out;
}

MeasuredFeet feet_from_arrays(const std::array<std::optional<GrfInput>, 2>& grf, double stride_s) {
  MeasuredFeet feet;
  for (int side = 0; side < 2; ++side) {
    if (!grf[side]) continue;
    const GrfInput& g = *grf[side];
    const std::string field = side == 0 ? "grf.right" : "grf.left";
    MeasuredFoot f;
    f.fx_n = g.fx_n, f.fy_n = g.fy_n;
    f.cop_rel_ankle_x_m = g.cop_rel_ankle_x_m, f.cop_rel_ankle_y_m = g.cop_rel_ankle_y_m;
    f.fx_field = field + ".fx_n", f.fy_field = field + ".fy_n";
    f.cop_field = field + ".cop_rel_ankle_x_m";
    f.wrap_period_s = stride_s;
    for (double pct : g.percent_gait_cycle) f.time_s.push_back(pct / 100.0 * stride_s);
    feet.foot[side] = std::move(f);
  }
  return feet;
}

}  // namespace og::api
