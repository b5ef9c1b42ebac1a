#pragma once
// One of the force-plate recordings (validation/force_plate_sets) as a request, and a file of the
// project's own data or tests/data (tests only).
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "analysis/types.hpp"
#include "validation/force_plate_sets.hpp"

namespace og::test {

// Its kinematics (segment angles, hip paths, marker lengths, events) and the plates of the feet
// named in `plates`, as the per-foot arrays; no fit.
inline og::api::AnalysisRequest recording_request(const og::api::ForcePlateSet& s,
                                                  std::array<bool, 2> plates) {
  og::api::AnalysisRequest req;
  req.subject.height_m = s.height_m;
  req.subject.mass_kg = s.body.mass_kg;
  req.subject.lengths = s.lengths;
  req.options.fit.method = og::FitMethod::kNone;
  og::api::KinematicsInput k;
  k.time_s = s.angles.time_s;
  for (int seg = 0; seg < og::kSegmentCount; ++seg) {
    for (double a : s.angles.angle_rad[seg])
      k.angles_deg[og::kSegmentNames[seg]].push_back(og::deg(a));
    if (!s.angles.marker_length_m[seg].empty())
      k.marker_lengths_m[og::kSegmentNames[seg]] = s.angles.marker_length_m[seg];
  }
  k.hip_x_m = s.angles.hip_x_m, k.hip_y_m = s.angles.hip_y_m;
  k.hip_l_x_m = s.angles.hip_l_x_m, k.hip_l_y_m = s.angles.hip_l_y_m;
  k.events = s.events;
  req.kinematics = k;
  for (int side = 0; side < 2; ++side) {
    if (!plates[side] || s.cop_rel_ankle_x_m[side].empty()) continue;
    og::api::GrfInput g;
    for (std::size_t i = 0; i < s.angles.time_s.size(); ++i)
      g.percent_gait_cycle.push_back(100 * s.angles.time_s[i] / s.events.stride_time_s);
    g.fx_n = s.fx_n[side], g.fy_n = s.fy_n[side];
    g.cop_rel_ankle_x_m = s.cop_rel_ankle_x_m[side];
    g.cop_rel_ankle_y_m = s.cop_rel_ankle_y_m[side];
    req.grf[side] = g;
  }
  return req;
}

inline const og::api::ForcePlateSet& set_named(const std::string& name) {
  for (const auto& s : og::api::force_plate_sets())
    if (s.name == name) return s;
  throw std::runtime_error("no set " + name);
}

// A file under the source tree (e.g. "data/opensim_subject01/subject01.osim"), as bytes.
inline std::string source_file(const std::string& relative) {
  std::ifstream f(std::filesystem::path(ORTHOGAIT_SOURCE_DIR) / relative, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace og::test
