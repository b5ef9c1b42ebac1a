#include "force_plate_sets.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/default_gait.hpp"
#include "core/csv_table.hpp"
#include "core/embedded_data.hpp"

namespace og::api {
namespace {

GaitEvents events_of(const CsvTable& t) {
  return {t.meta_number("heel_strike_r_s"), t.meta_number("toe_off_l_s"),
          t.meta_number("heel_strike_l_s"), t.meta_number("toe_off_r_s"),
          t.meta_number("stride_time_s")};
}

// Segment angles from clinical joint angles (docs/model.md §1) under a given pelvis angle. With
// no lumbar angle the trunk turns with the pelvis, as the API reads an OpenSim file without
// lumbar_extension (and as the child's source model had it: its lumbar joint held at 0).
SegmentAngles segment_angles_from_joints(const CsvTable& t, const std::vector<double>& pelvis_deg) {
  SegmentAngles a;
  a.time_s = t.numbers("time_s");
  const std::size_t n = a.time_s.size();
  for (double p : pelvis_deg) a.angle_rad[kTrunk].push_back(rad(p));
  for (const Side side : {Side::kRight, Side::kLeft}) {
    const std::string s = suffix(side);
    const auto hip = t.numbers("hip_" + s + "_deg"), knee = t.numbers("knee_" + s + "_deg"),
               ankle = t.numbers("ankle_" + s + "_deg");
    const bool r = side == Side::kRight;
    for (std::size_t i = 0; i < n; ++i) {
      const double thigh = rad(pelvis_deg[i] + hip[i]), shank = thigh - rad(knee[i]);
      a.angle_rad[r ? kThighR : kThighL].push_back(thigh);
      a.angle_rad[r ? kShankR : kShankL].push_back(shank);
      a.angle_rad[r ? kFootR : kFootL].push_back(shank + rad(ankle[i]));
    }
  }
  return a;
}

ForcePlateSet winter_appendix_a() {
  const DefaultGait& g = default_gait();
  ForcePlateSet s;
  s.name = "winter_a";
  s.lab = "winter", s.condition = "healthy";
  s.body = scale_body(g.height_m, g.mass_kg, g.lengths, g.geometry);
  s.height_m = g.height_m, s.lengths = g.lengths;
  s.angles = g.angles;
  s.events = g.events;
  s.fx_n[0] = g.ref_fx_n;
  s.fy_n[0] = g.ref_fy_n;
  s.cop_rel_ankle_x_m[0] = g.ref_cop_x_m;
  s.cop_rel_ankle_y_m[0] = g.ref_cop_y_m;
  s.moment_nm[0] = g.ref_moment_nm;
  return s;
}

// Group mean: no pelvis or trunk angle (both taken upright), hip path or centre of pressure; the
// left side is the right one shifted by half a cycle in the source.
ForcePlateSet winter1991() {
  const CsvTable t = parse_csv(embedded::winter1991_csv());
  ForcePlateSet s;
  s.name = "winter1991";
  s.lab = "winter", s.condition = "healthy";
  const double mass = t.meta_number("subject_mass_kg");
  s.height_m = t.meta_number("subject_height_m");
  s.body = scale_body(s.height_m, mass);
  s.events = events_of(t);
  s.angles = segment_angles_from_joints(t, std::vector<double>(t.numbers("time_s").size(), 0.0));
  for (const Side side : {Side::kRight, Side::kLeft}) {
    const int i = static_cast<int>(side);
    const std::string p = std::string("grf_") + suffix(side) + "_f";
    s.fx_n[i] = t.numbers(p + "x_bw");
    s.fy_n[i] = t.numbers(p + "y_bw");
    for (auto* v : {&s.fx_n[i], &s.fy_n[i]})
      for (double& x : *v) x *= mass * kGravity;
  }
  return s;
}

bool all_nan(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isnan(x)) return false;
  return true;
}

// A stride in the child's form (data/td_child_gait.csv, data/corpus/*.csv): leg lengths fitted to
// its kinematics or taken from the lab's model, the height only for the other segments'
// proportions; estimated hip-centre paths; the lab CoP made relative to each ankle with the
// model's own leg geometry on that hip path.
ForcePlateSet from_stride_csv(const std::string& name, std::string_view csv) {
  const CsvTable t = parse_csv(csv);
  ForcePlateSet s;
  s.name = name;
  SegmentLengthOverrides lengths;
  lengths.thigh_m = t.meta_number("thigh_length_m");
  lengths.shank_m = t.meta_number("shank_length_m");
  s.height_m = t.meta_number("subject_height_m"), s.lengths = lengths;
  s.body = scale_body(s.height_m, t.meta_number("subject_mass_kg"), lengths);
  s.events = events_of(t);
  s.angles = segment_angles_from_joints(t, t.numbers("pelvis_tilt_deg"));
  // Where the source has a lumbar joint, the trunk turns with it too (as the .mot reader takes it).
  if (std::find(t.columns.begin(), t.columns.end(), "lumbar_extension_deg") != t.columns.end()) {
    const auto pelvis = t.numbers("pelvis_tilt_deg"), lumbar = t.numbers("lumbar_extension_deg");
    for (std::size_t k = 0; k < pelvis.size(); ++k)
      s.angles.angle_rad[kTrunk][k] = rad(pelvis[k] + lumbar[k]);
  }
  s.angles.hip_x_m = t.numbers("est_hip_r_x_m");
  s.angles.hip_y_m = t.numbers("est_hip_r_y_m");
  s.angles.hip_l_x_m = t.numbers("est_hip_l_x_m");
  s.angles.hip_l_y_m = t.numbers("est_hip_l_y_m");
  for (const Side side : {Side::kRight, Side::kLeft}) {
    const int i = static_cast<int>(side);
    const std::string sx = suffix(side);
    s.fx_n[i] = t.numbers("grf_" + sx + "_fx_n");
    s.fy_n[i] = t.numbers("grf_" + sx + "_fy_n");
    const auto cop = t.numbers("grf_" + sx + "_cop_x_m");
    const bool r = side == Side::kRight;
    const auto& hip_x = r ? s.angles.hip_x_m : s.angles.hip_l_x_m;
    const auto& hip_y = r ? s.angles.hip_y_m : s.angles.hip_l_y_m;
    const auto& thigh = s.angles.angle_rad[r ? kThighR : kThighL];
    const auto& shank = s.angles.angle_rad[r ? kShankR : kShankL];
    for (std::size_t k = 0; k < cop.size() && !all_nan(cop); ++k) {
      const double ankle_x = hip_x[k] + s.body.thigh.length_m * std::sin(thigh[k]) +
                             s.body.shank.length_m * std::sin(shank[k]);
      const double ankle_y = hip_y[k] - s.body.thigh.length_m * std::cos(thigh[k]) -
                             s.body.shank.length_m * std::cos(shank[k]);
      const bool loaded = std::isfinite(cop[k]) && s.fy_n[i][k] > 0;
      s.cop_rel_ankle_x_m[i].push_back(loaded ? cop[k] - ankle_x : std::nan(""));
      s.cop_rel_ankle_y_m[i].push_back(loaded ? -ankle_y : std::nan(""));  // plate at y = 0
    }
    int j = 0;
    for (const char* joint : {"ankle_", "knee_", "hip_"}) {
      auto m = t.numbers(joint + sx + "_moment_nm");
      if (!all_nan(m)) s.moment_nm[i][j] = std::move(m);
      ++j;
    }
  }
  return s;
}

ForcePlateSet td_child() {
  ForcePlateSet s = from_stride_csv("td_child", embedded::td_child_csv());
  s.lab = "leuven_clinical", s.condition = "healthy";
  return s;
}

ForcePlateSet corpus_stride(const std::string& name, std::string_view csv) {
  ForcePlateSet s = from_stride_csv(name, csv);
  const CsvTable t = parse_csv(csv);
  s.lab = t.meta.at("lab"), s.condition = t.meta.at("condition");
  const auto treadmill = t.meta.find("treadmill");
  if (treadmill != t.meta.end() && treadmill->second == "yes")
    s.treadmill_speed_m_s = t.meta_number("speed_m_s");
  const auto reference = t.meta.find("reference");
  if (reference != t.meta.end()) s.reference = reference->second;
  const auto has = [&t](const std::string& c) {
    return std::find(t.columns.begin(), t.columns.end(), c) != t.columns.end();
  };
  for (const Side side : {Side::kRight, Side::kLeft}) {
    int j = 0;
    for (const char* joint : {"plated_ankle_", "plated_knee_", "plated_hip_"}) {
      const std::string c = joint + std::string(suffix(side)) + "_moment_nm";
      if (has(c)) s.request_bottom_up_nm[static_cast<int>(side)][j] = t.numbers(c);
      ++j;
    }
  }
  for (const bool prior : {false, true})
    for (const Preset preset : {Preset::kPaper6, Preset::kFoot7})
      for (const Side side : {Side::kRight, Side::kLeft}) {
        int j = 0;
        for (const char* joint : {"_ankle_", "_knee_", "_hip_"}) {
          const std::string c = std::string("request_") +
                                (preset == Preset::kFoot7 ? "foot7" : "paper6") +
                                (prior ? "" : "_noprior") + joint + suffix(side) + "_moment_nm";
          if (has(c))
            s.request_moment_nm[prior][static_cast<int>(preset)][static_cast<int>(side)][j] =
                t.numbers(c);
          ++j;
        }
      }
  return s;
}

}  // namespace

const std::vector<ForcePlateSet>& force_plate_sets() {
  static const std::vector<ForcePlateSet> sets = {winter_appendix_a(), winter1991(), td_child()};
  return sets;
}

const std::vector<ForcePlateSet>& corpus_sets() {
  static const std::vector<ForcePlateSet> sets = [] {
    std::vector<ForcePlateSet> out = force_plate_sets();
    for (const auto& [name, csv] : embedded::corpus_csvs()) out.push_back(corpus_stride(name, csv));
    return out;
  }();
  return sets;
}

}  // namespace og::api
