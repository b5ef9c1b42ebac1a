#include "default_gait.hpp"

#include <cmath>
#include <limits>

#include "core/csv_table.hpp"
#include "core/embedded_data.hpp"
#include "core/vec2.hpp"
#include "sampled_series.hpp"

namespace og::api {
namespace {

DefaultGait load() {
  const CsvTable t = parse_csv(embedded::winter_default_gait_csv());
  DefaultGait g;
  g.height_m = t.meta_number("subject_height_m");
  g.mass_kg = t.meta_number("subject_mass_kg");
  g.events = {t.meta_number("heel_strike_r_s"), t.meta_number("toe_off_l_s"),
              t.meta_number("heel_strike_l_s"), t.meta_number("toe_off_r_s"),
              t.meta_number("stride_time_s")};
  g.published_ankle_offset_rad = rad(t.meta_number("published_ankle_offset_deg"));
  g.lengths.shank_m = t.meta_number("shank_length_m");
  g.lengths.thigh_m = t.meta_number("thigh_length_m");
  const auto point = [&](const char* x, const char* y) {
    return Vec2(t.meta_number(x), t.meta_number(y));
  };
  g.geometry.hat_com_m = point("hat_com_x_m", "hat_com_y_m");
  g.geometry.foot_com_m = point("foot_com_x_m", "foot_com_y_m");
  g.geometry.foot_heel_m = point("foot_heel_x_m", "foot_heel_y_m");
  g.geometry.foot_toe_m = point("foot_toe_x_m", "foot_toe_y_m");
  g.angles.time_s = t.numbers("time_s");
  for (int s = 0; s < kSegmentCount; ++s) {
    auto deg_values = t.numbers(std::string(kSegmentNames[s]) + "_deg");
    for (double& v : deg_values) v = rad(v);
    g.angles.angle_rad[s] = std::move(deg_values);
  }
  g.angles.hip_x_m = t.numbers("hip_x_m");
  g.angles.hip_y_m = t.numbers("hip_y_m");
  g.angles.hip_l_x_m = t.numbers("hip_l_x_m");
  g.angles.hip_l_y_m = t.numbers("hip_l_y_m");
  for (int s : {kThighR, kShankR, kThighL, kShankL})
    g.angles.marker_length_m[s] = t.numbers(std::string(kSegmentNames[s]) + "_marker_length_m");
  g.ref_moment_nm = {t.numbers("ref_ankle_moment_r_nm"), t.numbers("ref_knee_moment_r_nm"),
                     t.numbers("ref_hip_moment_r_nm")};
  for (int side = 0; side < 2; ++side) {
    g.published_ankle_rad[side] =
        t.numbers(side == 0 ? "published_ankle_r_deg" : "published_ankle_l_deg");
    for (double& v : g.published_ankle_rad[side]) v = rad(v);
  }
  g.ref_fx_n = t.numbers("ref_grf_r_fx_n");
  g.ref_fy_n = t.numbers("ref_grf_r_fy_n");
  g.ref_cop_x_m = t.numbers("ref_cop_r_rel_ankle_x_m");
  g.ref_cop_y_m = t.numbers("ref_cop_r_rel_ankle_y_m");
  return g;
}

}  // namespace

const DefaultGait& default_gait() {
  static const DefaultGait g = load();
  return g;
}

DefaultStride default_stride_for(double height_m) {
  const DefaultGait& g = default_gait();
  const double length_scale = height_m / g.height_m;
  const double time_scale = std::sqrt(length_scale);
  DefaultStride d{g.angles, g.events};
  for (auto* v : {&d.angles.hip_x_m, &d.angles.hip_y_m, &d.angles.hip_l_x_m, &d.angles.hip_l_y_m})
    for (double& x : *v) x *= length_scale;
  for (double& t : d.angles.time_s) t *= time_scale;
  for (double* t : {&d.events.heel_strike_r_s, &d.events.toe_off_l_s, &d.events.heel_strike_l_s,
                    &d.events.toe_off_r_s, &d.events.stride_time_s})
    *t *= time_scale;
  return d;
}

double winter_time_s(double t, double stride_s) {
  double cycle_fraction = t / stride_s;
  if (cycle_fraction < 0 || cycle_fraction > 1) cycle_fraction -= std::floor(cycle_fraction);
  return cycle_fraction * default_gait().events.stride_time_s;
}

}  // namespace og::api
