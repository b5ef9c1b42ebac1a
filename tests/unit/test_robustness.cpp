// Random but plausible subjects and perturbed kinematics never give NaN or Inf in a result: either
// every number is finite or the analysis is refused as unanalysable (422).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/default_gait.hpp"
#include "analysis/pipeline.hpp"
#include "api/request_json.hpp"
#include "api/response_json.hpp"
#include "core/vec2.hpp"

namespace {

using nlohmann::json;

bool all_finite(const json& j) {
  if (j.is_number()) return std::isfinite(j.get<double>());
  if (j.is_array() || j.is_object()) {
    for (const auto& x : j)
      if (!all_finite(x)) return false;
  }
  return true;  // strings, booleans, null (a foot off the ground)
}

TEST(Robustness, RandomSubjectsAndPerturbedGaitsGiveFiniteResultsOr422) {
  std::mt19937 rng(20261212);
  std::uniform_real_distribution<double> height(1.0, 2.1), mass(20, 150), noise_deg(0, 3),
      cadence(0.6, 2.0);
  const auto& g = og::api::default_gait();
  int analysed = 0, refused = 0;
  for (int trial = 0; trial < 30; ++trial) {
    json k = {{"format", "segment_angles"}, {"angles_deg", json::object()}};
    // Extreme cadence (the stride rescaled), noise on every angle, and missing samples (every
    // third trial drops one sample in five, so the times are uneven).
    const double scale = cadence(rng) / g.events.stride_time_s;
    std::vector<double> t;
    std::normal_distribution<double> noise(0, noise_deg(rng));
    std::vector<std::size_t> keep;
    for (std::size_t i = 0; i < g.angles.time_s.size(); ++i)
      if (trial % 3 != 0 || i % 5 != 2 || i + 1 == g.angles.time_s.size()) keep.push_back(i);
    for (std::size_t i : keep) t.push_back(g.angles.time_s[i] * scale);
    k["time_s"] = t;
    for (int s = 0; s < og::kSegmentCount; ++s) {
      std::vector<double> a;
      for (std::size_t i : keep) a.push_back(og::deg(g.angles.angle_rad[s][i]) + noise(rng));
      k["angles_deg"][og::kSegmentNames[s]] = a;
    }
    k["events"] = {{"heel_strike_r_s", 0.0},
                   {"toe_off_l_s", g.events.toe_off_l_s * scale},
                   {"heel_strike_l_s", g.events.heel_strike_l_s * scale},
                   {"toe_off_r_s", g.events.toe_off_r_s * scale}};
    const json body = {{"subject", {{"height_m", height(rng)}, {"mass_kg", mass(rng)}}},
                       {"kinematics", k},
                       {"options", {{"fit", {{"method", trial % 2 ? "local" : "none"}}}}}};
    try {
      const json r = og::api::to_json(og::api::analyze(og::api::parse_request(body)));
      EXPECT_TRUE(all_finite(r)) << body["subject"].dump();
      ++analysed;
    } catch (const og::api::RequestError& e) {
      EXPECT_EQ(e.kind, og::api::ErrorKind::kUnprocessable) << e.what();
      ++refused;
    }
  }
  EXPECT_GT(analysed, 20) << refused << " refused";
}

}  // namespace
