// The whole analysis: shapes, conventions and consistency between input formats.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

#include "analysis/default_gait.hpp"
#include "analysis/pipeline.hpp"
#include "api/request_json.hpp"
#include "api/response_json.hpp"
#include "core/vec2.hpp"

namespace {

using nlohmann::json;

json analyze(const json& body) {
  return og::api::to_json(og::api::analyze(og::api::parse_request(body)));
}

json subject() { return {{"height_m", 1.65}, {"mass_kg", 65.0}}; }

TEST(Pipeline, DefaultAnalysisHasTheContractShape) {
  const json r = analyze({{"subject", subject()}});
  ASSERT_EQ(r["percent_gait_cycle"].size(), 101u);
  for (const char* j : {"ankle_r", "knee_r", "hip_r", "ankle_l", "knee_l", "hip_l"}) {
    ASSERT_EQ(r["moments"]["inverse_dynamics"][j].size(), 101u) << j;
    ASSERT_EQ(r["moments"]["inverse_dynamics_nm_per_kg"][j].size(), 101u) << j;
  }
  EXPECT_EQ(r["phases"].size(), 4u);
  EXPECT_EQ(r["model"]["segment_lengths"], "markers");  // Winter's gait carries them
  EXPECT_EQ(r["reference"]["moments_nm_per_kg"]["ankle_r"].size(), 101u);
  // Winter's plantarflexor peak is positive in our convention (docs/model.md §1): about 1.6 N m/kg.
  double peak = 0;
  for (const auto& v : r["reference"]["moments_nm_per_kg"]["ankle_r"])
    if (v.is_number()) peak = std::max(peak, v.get<double>());
  EXPECT_NEAR(peak, 1.58, 0.05);
}

// The default gait at another height is Winter's walking dynamically similar: lengths scaled by
// the height ratio, time by its square root, so the hip's acceleration stays his in g and the
// events stay at their share of the cycle.
TEST(Pipeline, TheDefaultGaitScalesAsDynamicallySimilarWalking) {
  const auto& g = og::api::default_gait();
  const double ratio = 1.90 / g.height_m;
  const og::api::DefaultStride d = og::api::default_stride_for(1.90);
  EXPECT_NEAR(d.events.stride_time_s, g.events.stride_time_s * std::sqrt(ratio), 1e-12);
  EXPECT_NEAR(d.events.heel_strike_l_s / d.events.stride_time_s,
              g.events.heel_strike_l_s / g.events.stride_time_s, 1e-12);
  const auto acceleration = [](const std::vector<double>& t, const std::vector<double>& y,
                               std::size_t i) {
    return 2 * ((y[i + 1] - y[i]) / (t[i + 1] - t[i]) - (y[i] - y[i - 1]) / (t[i] - t[i - 1])) /
           (t[i + 1] - t[i - 1]);
  };
  for (std::size_t i = 1; i + 1 < g.angles.time_s.size(); i += 7)
    EXPECT_NEAR(acceleration(d.angles.time_s, d.angles.hip_y_m, i),
                acceleration(g.angles.time_s, g.angles.hip_y_m, i), 1e-9)
        << i;
  // Winter's measured reference stays at its share of the cycle: his plantarflexor peak.
  const json r = analyze({{"subject", {{"height_m", 1.90}, {"mass_kg", 95.0}}},
                          {"options", {{"fit", {{"method", "none"}}}}}});
  double peak = 0;
  for (const auto& v : r["reference"]["moments_nm_per_kg"]["ankle_r"])
    if (v.is_number()) peak = std::max(peak, v.get<double>());
  EXPECT_NEAR(peak, 1.58, 0.05);
}

// Kinematics-only moments of the default gait change about as fast at every height (scaled by
// length alone, the 1.90 m subject's ankle moved at 106 N m/kg/s between samples, its hip at 82):
// within 1.25x the labs' fastest (40 / 17 / 40 N m/kg/s; the knee within 2x).
TEST(Pipeline, DefaultMomentsAtEveryHeightChangeAtAboutTheLabsRates) {
  for (const auto& [height_m, mass_kg] :
       {std::pair{1.50, 45.0}, {1.65, 65.0}, {1.78, 82.0}, {1.90, 95.0}}) {
    og::api::AnalysisRequest req;
    req.subject.height_m = height_m;
    req.subject.mass_kg = mass_kg;
    req.options.fit.method = og::FitMethod::kNone;
    const og::api::AnalysisResult r = og::api::analyze(req);
    std::array<double, 3> fastest{};
    for (int j = 0; j < og::kJointCount; ++j)
      for (std::size_t i = 1; i < r.time_s.size(); ++i)
        fastest[j % 3] =
            std::max(fastest[j % 3], std::abs(r.moments_nm[j][i] - r.moments_nm[j][i - 1]) /
                                         mass_kg / (r.time_s[i] - r.time_s[i - 1]));
    std::printf("%.2f m: fastest ankle / knee / hip %.1f / %.1f / %.1f N m/kg/s\n", height_m,
                fastest[0], fastest[1], fastest[2]);
    EXPECT_LE(fastest[0], 1.25 * 40) << height_m;
    EXPECT_LE(fastest[1], 2.0 * 17) << height_m;
    EXPECT_LE(fastest[2], 1.25 * 40) << height_m;
  }
}

TEST(Pipeline, FeetShareTheTotalGroundReaction) {
  const json r = analyze({{"subject", subject()}});
  for (int k = 0; k < 101; ++k)
    for (const char* c : {"fy_n", "fx_n"})
      EXPECT_NEAR(r["grf"]["right"][c][k].get<double>() + r["grf"]["left"][c][k].get<double>(),
                  r["grf"]["total"][c][k].get<double>(), 1e-6);
}

// The default split never has a foot pull on the floor, and the fit, which takes the same support,
// gives the inverse-dynamics moments over the whole cycle (within 0.07 N m/kg in the intervals
// that hold a change of support, 0.05 elsewhere: FitPipeline.FittedMomentsFollowTheSplitCriterion).
TEST(Pipeline, NoFootPullsOnTheFloorAndTheFitAgrees) {
  const json r = analyze({{"subject", subject()}});
  for (const char* side : {"right", "left"})
    for (const auto& f : r["grf"][side]["fy_n"]) EXPECT_GE(f.get<double>(), -1e-9) << side;
  for (const char* j : {"ankle_r", "knee_r", "hip_r", "ankle_l", "knee_l", "hip_l"})
    for (int k = 0; k < 101; ++k)
      EXPECT_NEAR(r["moments"]["fitted_nm_per_kg"][j][k].get<double>(),
                  r["moments"]["inverse_dynamics_nm_per_kg"][j][k].get<double>(), 0.07)
          << j << " " << k;
}

TEST(Pipeline, JointAnglesAndSegmentAnglesGiveTheSameMoments) {
  const auto& g = og::api::default_gait();
  json seg = {{"format", "segment_angles"}, {"time_s", g.angles.time_s}};
  json joint = {{"format", "joint_angles"}, {"time_s", g.angles.time_s}};
  const auto deg = [&](int s) {
    std::vector<double> v;
    for (double x : g.angles.angle_rad[s]) v.push_back(og::deg(x));
    return v;
  };
  for (int s = 0; s < og::kSegmentCount; ++s) seg["angles_deg"][og::kSegmentNames[s]] = deg(s);
  joint["angles_deg"]["trunk"] = deg(og::kTrunk);
  for (int side = 0; side < 2; ++side) {
    const int t = side ? og::kThighL : og::kThighR, sh = t + 1, f = t + 2;
    std::vector<double> hip, knee, ankle;
    for (std::size_t i = 0; i < g.angles.time_s.size(); ++i) {
      hip.push_back(og::deg(g.angles.angle_rad[t][i] - g.angles.angle_rad[og::kTrunk][i]));
      knee.push_back(og::deg(g.angles.angle_rad[t][i] - g.angles.angle_rad[sh][i]));
      ankle.push_back(og::deg(g.angles.angle_rad[f][i] - g.angles.angle_rad[sh][i]));
    }
    const std::string sfx = side ? "_l" : "_r";
    joint["angles_deg"]["hip" + sfx] = hip;
    joint["angles_deg"]["knee" + sfx] = knee;
    joint["angles_deg"]["ankle" + sfx] = ankle;
  }
  const json events = {{"heel_strike_r_s", g.events.heel_strike_r_s},
                       {"toe_off_l_s", g.events.toe_off_l_s},
                       {"heel_strike_l_s", g.events.heel_strike_l_s},
                       {"toe_off_r_s", g.events.toe_off_r_s}};
  seg["events"] = events;
  joint["events"] = events;
  const json a = analyze({{"subject", subject()}, {"kinematics", seg}});
  const json b = analyze({{"subject", subject()}, {"kinematics", joint}});
  for (const char* j : {"ankle_r", "knee_r", "hip_l"})
    for (int k = 0; k < 101; ++k)
      EXPECT_NEAR(a["moments"]["inverse_dynamics"][j][k].get<double>(),
                  b["moments"]["inverse_dynamics"][j][k].get<double>(), 1e-6);
  EXPECT_EQ(a["model"]["kinematics"], "request");
}

TEST(Pipeline, MeasuredGrfSwitchesThatLegToBottomUp) {
  const auto& g = og::api::default_gait();
  std::vector<double> pct;
  for (double t : g.angles.time_s) pct.push_back(100 * t / g.events.stride_time_s);
  json right = {{"percent_gait_cycle", pct},
                {"fx_n", json::array()},
                {"fy_n", json::array()},
                {"cop_rel_ankle_x_m", json::array()},
                {"cop_rel_ankle_y_m", json::array()}};
  const auto put = [](json& a, double v) {
    a.push_back(std::isfinite(v) ? json(v) : json(nullptr));
  };
  for (std::size_t i = 0; i < pct.size(); ++i) {
    put(right["fx_n"], g.ref_fx_n[i]);
    put(right["fy_n"], g.ref_fy_n[i]);
    put(right["cop_rel_ankle_x_m"], g.ref_cop_x_m[i]);
    put(right["cop_rel_ankle_y_m"], g.ref_cop_y_m[i]);
  }
  const json r = analyze({{"subject", subject()}, {"grf", {{"right", right}}}});
  EXPECT_EQ(r["moments"]["source"]["right_leg"][30], "measured_grf");
  EXPECT_EQ(r["moments"]["source"]["right_leg"][80], "kinematics_only");
  EXPECT_EQ(r["moments"]["source"]["left_leg"][30], "kinematics_only");

  // A plate that reads no load writes no centre of pressure: a measured zero, not a gap. Here the
  // right foot leaves its plate early in the second double support (57 % of the cycle), which the
  // kinematics-only split would still load; in swing (80 %) it changes nothing.
  for (std::size_t i = 0; i < pct.size(); ++i)
    if ((pct[i] > 55 && pct[i] < 59) || (pct[i] > 78 && pct[i] < 82)) {
      right["fx_n"][i] = 0.0;
      right["fy_n"][i] = 0.0;
      right["cop_rel_ankle_x_m"][i] = nullptr;
      right["cop_rel_ankle_y_m"][i] = nullptr;
    }
  const json off = analyze({{"subject", subject()}, {"grf", {{"right", right}}}});
  EXPECT_GT(r["grf"]["right"]["fy_n"][57].get<double>(), 50.0);  // the split's share
  EXPECT_EQ(off["moments"]["source"]["right_leg"][57], "measured_grf");
  EXPECT_NEAR(off["grf"]["right"]["fy_n"][57].get<double>(), 0.0, 1e-9);
  EXPECT_EQ(off["moments"]["source"]["right_leg"][80], "measured_grf");
  for (const char* j : {"ankle_r", "knee_r", "hip_r"})
    EXPECT_NEAR(off["moments"]["inverse_dynamics"][j][80].get<double>(),
                r["moments"]["inverse_dynamics"][j][80].get<double>(), 1e-9)
        << j;
}

}  // namespace
