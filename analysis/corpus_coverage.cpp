#include "corpus_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "moment_uncertainty.hpp"
#include "validated_tables.hpp"

namespace og::api {
namespace {

// The corpus's knee range is read off its raw angles, a request's off the filtered ones, and labs'
// knee zeros differ by a few degrees: Winter's own stride, in the corpus, reads 0.5 deg below the
// corpus's least stance flexion once filtered. Recurvatum and deep crouch are tens of degrees.
constexpr double kKneeToleranceDeg = 5.0;

bool outside(double v, const std::array<double, 2>& range, double tolerance = 0.0) {
  return v < range[0] - tolerance || v > range[1] + tolerance;
}

}  // namespace

CorpusCoverage corpus_coverage(const std::vector<KinematicSample>& samples,
                               const std::vector<InverseDynamicsSample>& id,
                               const GaitEvents& events, const std::vector<double>& time_s,
                               double height_m, const std::array<bool, 2>& foot_never_flat) {
  const CorpusRange& range = validated_tables().corpus_range;
  CorpusCoverage c;
  c.height_m = height_m;
  c.no_hip_path = samples.empty() || !samples.front().has_hip;
  if (!c.no_hip_path) {
    double sum = 0;
    for (const auto& s : samples) sum += s.hip_vel_m_s[0].x();
    c.speed_m_s = sum / static_cast<double>(samples.size());
  }
  c.stance_knee_flexion_deg = {std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < id.size() && i < time_s.size(); ++i)
    for (const Side side : {Side::kRight, Side::kLeft}) {
      if (leg_phase(events, side, time_s[i]) == LegPhase::kSwing) continue;
      const double knee_deg =
          id[i].joint_angle_rad[3 * static_cast<int>(side) + 1] * 180 / std::numbers::pi;
      c.stance_knee_flexion_deg[0] = std::min(c.stance_knee_flexion_deg[0], knee_deg);
      c.stance_knee_flexion_deg[1] = std::max(c.stance_knee_flexion_deg[1], knee_deg);
    }
  if (foot_never_flat[0] || foot_never_flat[1]) c.widened_for.push_back("foot_never_flat");
  if (c.no_hip_path) c.widened_for.push_back("no_hip_path");
  if (!c.no_hip_path && outside(c.speed_m_s, range.speed_m_s))
    c.widened_for.push_back("speed_outside_corpus");
  if (outside(height_m, range.height_m)) c.widened_for.push_back("stature_outside_corpus");
  if (std::isfinite(c.stance_knee_flexion_deg[0]) &&
      (outside(c.stance_knee_flexion_deg[0], range.stance_knee_flexion_deg, kKneeToleranceDeg) ||
       outside(c.stance_knee_flexion_deg[1], range.stance_knee_flexion_deg, kKneeToleranceDeg)))
    c.widened_for.push_back("knee_outside_corpus");
  c.outside_range = std::any_of(c.widened_for.begin(), c.widened_for.end(), [](const auto& w) {
    return w.find("outside_corpus") != std::string::npos;
  });
  return c;
}

}  // namespace og::api
