// The evolutionary fit (core/window_fit: multiple shooting over windows of knots) and hybrid on
// Winter's default gait, through the analysis: the figures. ga knows no inverse dynamics
// (its search starts from gravity compensation), so its agreement with it is the check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis/pipeline.hpp"
#include "core/joints.hpp"

namespace {

og::api::AnalysisRequest default_gait(og::FitMethod method, unsigned seed = 1) {
  og::api::AnalysisRequest req;
  req.subject.height_m = 1.65;
  req.subject.mass_kg = 65;
  req.options.fit.method = method;
  req.options.fit.seed = seed;
  return req;
}

double worst_difference(const og::api::AnalysisResult& a, const og::api::AnalysisResult& b) {
  double worst = 0;
  for (std::size_t k = 0; k < a.time_s.size(); ++k)
    for (int j = 0; j < og::kJointCount; ++j)
      worst = std::max(worst, std::abs(a.fit->samples[k].moment_nm[j] -
                                       b.fit->samples[k].moment_nm[j]) /
                                  a.body_mass_kg);
  return worst;
}

// From all moments zero, hybrid reaches the local fit's answer (which starts from inverse
// dynamics), and so does the local fit alone: the per-sample tracking problem is all but linear
// in the moments, so its Gauss-Newton needs no basin from a search (docs/fit.md).
TEST(WindowFit, FromAllMomentsZeroHybridAndLocalReachTheLocalFit) {
  const auto local = og::api::analyze(default_gait(og::FitMethod::kLocal));
  for (auto method : {og::FitMethod::kHybrid, og::FitMethod::kLocal}) {
    auto req = default_gait(method);
    req.options.fit.zero_start = true;
    EXPECT_LE(worst_difference(og::api::analyze(req), local), 0.01)  // issue
        << static_cast<int>(method);
  }
}

}  // namespace
