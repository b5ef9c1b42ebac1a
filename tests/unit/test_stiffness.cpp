// The stiffness study: the exact minimiser against brute force and a known spring, the split
// re-solved under a spring, and the study's findings on Winter's gait.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "api/json_mapping.hpp"
#include "api/pipeline.hpp"
#include "core/stiffness.hpp"

namespace {

using namespace og;

std::vector<InverseDynamicsSample> synthetic(double k_true, double noise) {
  std::vector<InverseDynamicsSample> s(101);
  for (int i = 0; i <= 100; ++i) {
    auto& x = s[i];
    x.time_s = i / 100.0;
    const double phi_r = 0.3 * std::sin(2 * kPi * x.time_s),
                 phi_l = 0.3 * std::sin(2 * kPi * x.time_s + kPi);
    x.ankle_angle_rad = {phi_r, phi_l};
    x.moment_nm = {k_true * phi_r + noise * std::cos(7.0 * i),
                   10 * std::sin(3.0 * i),
                   0,
                   k_true * phi_l,
                   0,
                   5};
  }
  return s;
}

TEST(Stiffness, RecoversAPureSpring) {
  StiffnessOptions o;
  const auto st = stiffness_study(synthetic(12.5, 0.0), o);
  EXPECT_NEAR(st.k_opt_nm_per_rad, 12.5, 1e-9);
  EXPECT_LT(st.j_per_joint_at_opt[0] + st.j_per_joint_at_opt[3], 1e-9);
  EXPECT_GT(st.j_without_nm_s, st.j_min_nm_s);
}

TEST(Stiffness, ExactMinimiserBeatsEveryGridPointAndJIsConvex) {
  StiffnessOptions o;
  o.points = 3001;
  const auto samples = synthetic(7.3, 4.0);
  const auto st = stiffness_study(samples, o);
  for (double j : st.j_nm_s) EXPECT_GE(j, st.j_min_nm_s - 1e-9);
  for (std::size_t i = 1; i + 1 < st.j_nm_s.size(); ++i)
    EXPECT_GE(st.j_nm_s[i - 1] - 2 * st.j_nm_s[i] + st.j_nm_s[i + 1], -1e-9);
  EXPECT_NEAR(effort_integral(samples, o, 0.0, st.k_opt_nm_per_rad), st.j_min_nm_s, 1e-9);
  // The 1 % band's ends are where J crosses 1.01 J_min.
  EXPECT_NEAR(effort_integral(samples, o, 0.0, st.k_within_1pct_hi), 1.01 * st.j_min_nm_s, 1e-6);
}

TEST(Stiffness, OneSidedSpringsEngageOnOneSideOnly) {
  EXPECT_DOUBLE_EQ(spring_lever(Engagement::kDorsiflexion, 0.2, 0.05), 0.15);
  EXPECT_DOUBLE_EQ(spring_lever(Engagement::kDorsiflexion, -0.2, 0.05), 0.0);
  EXPECT_DOUBLE_EQ(spring_lever(Engagement::kPlantarflexion, -0.2, 0.05), -0.25);
  EXPECT_DOUBLE_EQ(spring_lever(Engagement::kPlantarflexion, 0.2, 0.05), 0.0);
  EXPECT_DOUBLE_EQ(spring_lever(Engagement::kBilateral, -0.2, 0.05), -0.25);
}

TEST(Stiffness, DoubleSupportSplitIsReSolvedUnderTheSpring) {
  // One double-support sample: moments M(l) = M0 + G l for the trailing foot's force l. The fast
  // path's active moments at K must equal the least-squares split of M(l) - K d found directly.
  InverseDynamicsSample s;
  s.time_s = 0;
  s.split_free = true;
  s.split_sensitivity << 0.1, 0.02, -0.3, 0.05, 0.2, -0.1, 0.05, 0.3, 0.0, -0.2, 0.1, 0.1;
  Eigen::Matrix<double, 6, 1> M0;
  M0 << 50, -20, 30, 10, -5, 15;
  // Make M0 the least-effort moments at K = 0 (orthogonal to the split's directions).
  const auto& G = s.split_sensitivity;
  M0 -= G * (G.transpose() * G).ldlt().solve(G.transpose() * M0);
  for (int j = 0; j < 6; ++j) s.moment_nm[j] = M0[j];
  s.ankle_angle_rad = {0.2, -0.1};
  auto t = s;
  t.time_s = 1;  // a second, identical sample so the integral has a width of 1 s
  StiffnessOptions o;
  for (double k : {0.0, 15.0, 40.0}) {
    Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
    d[0] = 0.2, d[3] = -0.1;
    const Eigen::Matrix<double, 6, 1> v = M0 - k * d;
    const Eigen::Vector2d l = (G.transpose() * G).ldlt().solve(-G.transpose() * v);
    const double direct = (v + G * l).cwiseAbs().sum();
    EXPECT_NEAR(effort_integral({s, t}, o, 0.0, k), direct, 1e-9) << k;
  }
}

TEST(Stiffness, FindingsOnWinterGait) {
  const auto run = [](const nlohmann::json& stiffness) {
    const nlohmann::json body = {
        {"subject", {{"height_m", 1.65}, {"mass_kg", 65.0}}},
        {"options", {{"fit", {{"method", "none"}}}, {"stiffness", stiffness}}}};
    return api::to_json(api::analyze(api::parse_request(body)))["stiffness"];
  };
  const auto bilateral = run(nlohmann::json::object());
  const double k = bilateral["recommended_k_nm_per_rad"];
  // The paper's headline: an interior minimum, within 2-8 N m/rad (7.4 here, the paper about 4),
  // with phi0 = 0 in Winter's published ankle angle. In the model's own foot - shank zero (2.5
  // deg more dorsiflexed) it is 9.0: the recommended K moves by about 0.7 N m/rad per degree of
  // the zero (README).
  EXPECT_GE(k, 2.0);
  EXPECT_LE(k, 8.0);
  EXPECT_GT(bilateral["reduction_pct"].get<double>(), 0.0);
  const double offset = bilateral["ankle_angle_offset_deg"];
  EXPECT_NEAR(offset, -2.46, 0.01);
  const auto model_zero = run({{"rest_angle_deg", offset}});  // the model's foot - shank = 0
  EXPECT_GT(model_zero["recommended_k_nm_per_rad"].get<double>(), k + 1.0);
  const auto dorsi = run({{"engagement", "dorsiflexion"}, {"k_max_nm_per_rad", 1000}});
  EXPECT_GT(dorsi["recommended_k_nm_per_rad"].get<double>(), 5 * k);
  EXPECT_GT(dorsi["reduction_pct"].get<double>(), bilateral["reduction_pct"].get<double>());
  const auto optimised = run({{"rest_angle_deg", "optimize"}});
  EXPECT_LE(optimised["j_min_nm_s"].get<double>(), bilateral["j_min_nm_s"].get<double>() + 1e-9);
  EXPECT_EQ(bilateral["curve"]["k_nm_per_rad"].size(), 301u);
}

TEST(Stiffness, RefitWithTheSpringInsideAgreesWithTheFastPath) {
  const nlohmann::json body = {
      {"subject", {{"height_m", 1.65}, {"mass_kg", 65.0}}},
      {"options", {{"stiffness", {{"refit", true}, {"refit_points", 3}}}}}};
  const auto st = api::to_json(api::analyze(api::parse_request(body)))["stiffness"];
  ASSERT_EQ(st["refit"]["points"].size(), 4u);  // 0, 15, 30 and the recommended K
  for (const auto& p : st["refit"]["points"])
    EXPECT_LE(std::abs(p["difference_pct"].get<double>()), 2.0) << p.dump();
}

}  // namespace
