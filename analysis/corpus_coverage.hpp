#pragma once
// Whether a request lies where the validation corpus (validation/force_plate_sets.hpp,
// corpus_sets()) measured the moments' uncertainty: its speed, its stature and its stance knee
// flexion inside the corpus's ranges, a hip path given, each foot landing flat. Where one does
// not, the uncertainty is widened (moment_uncertainty.hpp) and the response says which applied.
#include <array>
#include <string>
#include <vector>

#include "core/gait_cycle.hpp"
#include "core/gait_kinematics.hpp"
#include "core/inverse_dynamics.hpp"

namespace og::api {

// The corpus's ranges (derived at build time, analysis/validated_tables.hpp).
struct CorpusRange {
  std::array<double, 2> speed_m_s{}, height_m{}, stance_knee_flexion_deg{};
};

struct CorpusCoverage {
  double speed_m_s = 0;  // mean fore-aft hip velocity; 0 without a hip path
  double height_m = 0;
  std::array<double, 2> stance_knee_flexion_deg{};  // least and largest over both stances
  bool no_hip_path = false;
  bool outside_range = false;  // speed, stature or knee outside the corpus's
  // Which widenings applied: foot_never_flat, no_hip_path, speed_outside_corpus,
  // stature_outside_corpus, knee_outside_corpus; the pipeline adds cop_off_foot
  // (grf_plausibility.hpp cop_off_foot_ankle_error_nm_per_kg).
  std::vector<std::string> widened_for;
};

CorpusCoverage corpus_coverage(const std::vector<KinematicSample>& samples,
                               const std::vector<InverseDynamicsSample>& id,
                               const GaitEvents& events, const std::vector<double>& time_s,
                               double height_m, const std::array<bool, 2>& foot_never_flat);

}  // namespace og::api
