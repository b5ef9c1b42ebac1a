#include "fit_agreement.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/joints.hpp"

namespace og::api {
namespace {

std::string fixed(double v, const char* format) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

}  // namespace

std::vector<Warning> check_fit_agreement(const AnalysisResult& r) {
  if (!r.fit || r.fit->samples.size() != r.time_s.size()) return {};
  int beyond = 0, compared = 0, worst_joint = 0;
  double worst_ratio = 0, worst_difference = 0, worst_sigma = 0, worst_pct = 0;
  for (std::size_t k = 0; k < r.time_s.size(); ++k)
    for (int j = 0; j < kJointCount; ++j) {
      if (r.bottom_up[j / 3].size() > k && r.bottom_up[j / 3][k]) continue;
      const double difference =
          std::abs(r.fit->samples[k].moment_nm[j] - r.moments_nm[j][k]) / r.body_mass_kg;
      const double sigma = r.moment_uncertainty_nm_per_kg[k][j];
      ++compared;
      if (!(difference > sigma)) continue;
      ++beyond;
      if (difference / sigma > worst_ratio) {
        worst_ratio = difference / sigma;
        worst_difference = difference, worst_sigma = sigma, worst_joint = j;
        worst_pct = r.percent_gait_cycle[k];
      }
    }
  if (beyond == 0) return {};
  return {{"fitted_moments_not_identified",
           "the fitted moments differ from inverse dynamics by more than the moments' validated "
           "uncertainty at " +
               std::to_string(beyond) + " of " + std::to_string(compared) +
               " joint-samples (at most " + fixed(worst_difference, "%.2f") + " N m/kg at " +
               kJointNames[worst_joint] + ", " + fixed(worst_pct, "%.0f") +
               " % of the cycle, against " + fixed(worst_sigma, "%.2f") +
               "), although they track the gait. With a global fit method the tracking over each "
               "short interval hardly depends on the moments, so it does not identify them; with "
               "the local one, look for an interval that holds a change of support or of a "
               "plate's load. moments.inverse_dynamics is the answer there",
           "moments.fitted"}};
}

}  // namespace og::api
