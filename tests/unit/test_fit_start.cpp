// The moment fit from a start that knows nothing (FitOptions::zero_start, all moments zero): on
// Winter's default gait, local and hybrid must reach the moments local reaches from inverse
// dynamics (issue 29: within 0.01 N m/kg). Before the local trust box was widened both stopped
// 3.7-5.2 N m/kg away (docs/fit_windows.md §4), so this can fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis/default_gait.hpp"
#include "core/moment_fit.hpp"

namespace {

using namespace og;

constexpr double kMassKg = 65.0;

struct DefaultGait {
  Body body = scale_body(1.65, kMassKg);
  api::DefaultStride d = api::default_stride_for(1.65);
  GaitKinematics kin{d.angles, d.events, 6.0};
  std::vector<double> times;
  DefaultGait() {
    for (int k = 0; k < 101; ++k) times.push_back(d.events.stride_time_s * k / 100);
  }
  FitResult fit(const Model& model, const std::vector<InverseDynamicsSample>& id, FitMethod method,
                bool zero_start) const {
    FitOptions o;
    o.method = method;
    o.zero_start = zero_start;
    o.support = &id;
    return fit_moments(model, d.events, [&](double t) { return kin.at(t); }, times, o, {});
  }
};

double worst_difference_nm_per_kg(const FitResult& a, const FitResult& b) {
  double worst = 0;
  for (std::size_t k = 0; k < a.samples.size(); ++k)
    for (int j = 0; j < kJointCount; ++j)
      worst = std::max(worst,
                       std::abs(a.samples[k].moment_nm[j] - b.samples[k].moment_nm[j]) / kMassKg);
  return worst;
}

TEST(FitStart, LocalAndHybridFromAllMomentsZeroReachLocalFromInverseDynamics) {
  const DefaultGait g;
  for (Preset preset : {Preset::kFoot7, Preset::kPaper6}) {
    const Model model = make_model(g.body, preset);
    const auto id = inverse_dynamics(model, g.kin, g.times, {});
    const FitResult from_id = g.fit(model, id, FitMethod::kLocal, false);
    ASSERT_EQ(from_id.samples.size(), g.times.size());
    for (FitMethod m : {FitMethod::kLocal, FitMethod::kHybrid}) {
      const FitResult from_zero = g.fit(model, id, m, true);
      EXPECT_LE(worst_difference_nm_per_kg(from_zero, from_id), 0.01)
          << (preset == Preset::kFoot7 ? "foot7" : "paper6") << " method " << static_cast<int>(m);
      EXPECT_LE(from_zero.rms_angle_deg, 0.01);
    }
  }
}

}  // namespace
