#pragma once
// The recordings with force plates that the support policy is measured on: Winter's Appendix A
// subject (right foot), Winter's 1991 group mean (both feet) and a typically developing child's
// stride (both feet, with the lab's inverse dynamics). Each is read from data/ into one form.
#include <array>
#include <string>
#include <vector>

#include "core/anthropometry.hpp"
#include "core/chain.hpp"
#include "core/gait_kinematics.hpp"

namespace og::api {

struct ForcePlateSet {
  std::string name;
  std::string lab;        // who recorded it: the unit the uncertainty is calibrated by (held out)
  std::string condition;  // healthy, cerebral_palsy, ...
  Body body;              // scaled from the set's subject, before any HAT calibration
  double height_m = 0;    // the subject's, as a request gives it
  SegmentLengthOverrides lengths;  // the lengths the body was scaled with (none: from height)
  // On a treadmill the hip path does not advance: the belt's speed (m/s) stands for the walking
  // speed; 0 overground (the speed is then the hip path's).
  double treadmill_speed_m_s = 0;
  SegmentAngles angles;
  GaitEvents events;
  // At angles.time_s, per foot [right, left]: the measured force (N) and centre of pressure
  // relative to that ankle (m), and the lab's joint moments [ankle, knee, hip] (N m, plantarflexor
  // and extensor +). Empty where the set has none; NaN where the foot is off its plate.
  std::array<std::vector<double>, 2> fx_n, fy_n, cop_rel_ankle_x_m, cop_rel_ankle_y_m;
  std::array<std::array<std::vector<double>, 3>, 2> moment_nm;
  // Where moment_nm comes from: "lab" (the lab's own inverse dynamics) or "bottom_up" (this
  // project's from the set's plates, on a file without the lab's: data/corpus/PROVENANCE.md).
  std::string reference = "lab";
  // A stride derived from a C3D file (tools/derive_c3d_stride): the moments a markers-only request
  // of that file gets under the default options (N m), [with the CoP prior: 1, without: 0]
  // [Preset][foot][ankle, knee, hip]; empty for the other strides.
  std::array<std::array<std::array<std::array<std::vector<double>, 3>, 2>, 2>, 2> request_moment_nm;
  // Such a stride with the lab's reference: the plated request's own bottom-up moments (N m) where
  // solved from a plate, nan elsewhere, [foot][ankle, knee, hip]; empty otherwise.
  std::array<std::array<std::vector<double>, 3>, 2> request_bottom_up_nm;
};

const std::vector<ForcePlateSet>& force_plate_sets();

// The validation corpus (data/corpus/, tools/derive_corpus.py): force_plate_sets() and the
// corpus's strides from other labs and pathologies. A stride whose source has no centre of
// pressure has empty cop_rel_ankle_* vectors (no bottom-up solution); a leg without the lab's
// moments (its stance not wholly on a plate) has empty moment_nm.
const std::vector<ForcePlateSet>& corpus_sets();

}  // namespace og::api
