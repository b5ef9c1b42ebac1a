// The double-support split solved over a whole double support (core/coupled_split.hpp): its
// solver against the joint problem solved directly, its limit without coupling against the
// foot-contact split, and what a strong coupling does to the moments' largest rate.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include "analysis/default_gait.hpp"
#include "core/chain_evaluation.hpp"
#include "core/cop_prior.hpp"
#include "core/coupled_split.hpp"
#include "core/inverse_dynamics.hpp"

namespace og {
namespace {

// Where no constraint binds, the jointly least cost forces solve one linear system in all 2n
// unknowns (the normal equations of the stacked moments and steps): the block solver must land
// there.
TEST(CoupledSplit, TheBlockSolverReachesTheJointOptimum) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0, 1);
  const int n = 6;
  std::vector<SplitLine> lines(n);
  for (auto& l : lines) {
    for (int j = 0; j < kJointCount; ++j) {
      l.moment0_nm[j] = 50 * g(rng);
      l.per_newton_m(j, 0) = 0.3 * g(rng);
      l.per_newton_m(j, 1) = 0.3 * g(rng);
    }
    l.total_fy_n = 1e6;
    l.constraints = {{{1, 0}, 1e6}, {{-1, 0}, 1e6}, {{0, 1}, 1e6}, {{0, -1}, 1e6}};
  }
  JointMomentsNm before, after;
  for (int j = 0; j < kJointCount; ++j) before[j] = 40 * g(rng), after[j] = 40 * g(rng);
  std::vector<JointMomentsNm> w(n + 1);
  for (auto& wk : w)
    for (int j = 0; j < kJointCount; ++j) wk[j] = 5 * std::abs(g(rng));
  const std::vector<Vec2> f = coupled_split(lines, before, after, w, 1e-10, 100000);

  // Stacked residuals r = b - A x: each sample's moments, then each step weighted by sqrt(w).
  const int rows = kJointCount * (2 * n + 1);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, 2 * n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(rows);
  int r = 0;
  for (int k = 0; k < n; ++k, r += kJointCount) {
    A.block(r, 2 * k, kJointCount, 2) = lines[k].per_newton_m;
    b.segment(r, kJointCount) = lines[k].moment0_nm;
  }
  for (int k = 0; k <= n; ++k, r += kJointCount) {
    // step k: M_k - M_{k-1}, M_n = after, M_{-1} = before
    const Eigen::VectorXd s = w[k].array().sqrt();
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(kJointCount);
    if (k < n) {
      A.block(r, 2 * k, kJointCount, 2) = s.asDiagonal() * lines[k].per_newton_m;
      rhs += lines[k].moment0_nm;
    } else {
      rhs += after;
    }
    if (k > 0) {
      A.block(r, 2 * (k - 1), kJointCount, 2) = -(s.asDiagonal() * lines[k - 1].per_newton_m);
      rhs -= lines[k - 1].moment0_nm;
    } else {
      rhs -= before;
    }
    b.segment(r, kJointCount) = s.asDiagonal() * rhs;
  }
  const Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
  for (int k = 0; k < n; ++k) {
    EXPECT_NEAR(f[k].x(), x[2 * k], 1e-5 * (1 + std::abs(x[2 * k]))) << k;
    EXPECT_NEAR(f[k].y(), x[2 * k + 1], 1e-5 * (1 + std::abs(x[2 * k + 1]))) << k;
  }
}

// Winter's gait as a request without plates runs it: the HAT correction and its CoP prior.
struct KinematicsOnly {
  Model model;
  GaitKinematics kin;
  std::vector<double> times;
  std::vector<KinematicSample> samples;
  InverseDynamicsOptions opt;
  std::vector<InverseDynamicsSample> foot_contact;
};

const KinematicsOnly& winter_kinematics_only() {
  static const KinematicsOnly w = [] {
    const auto& g = api::default_gait();
    const Model model =
        make_model(scale_body(g.height_m, g.mass_kg, g.lengths, g.geometry), Preset::kFoot7);
    GaitKinematics kin(g.angles, g.events, 6.0);
    std::vector<double> t;
    for (int k = 0; k < 100; ++k) t.push_back(g.events.stride_time_s * k / 100);
    const HatCorrection c = estimate_hat_correction(model, kin, t);
    kin = kin.with_hat_correction(c.time_s, c.ax_m_s2);
    InverseDynamicsOptions opt;
    opt.split = DoubleSupportSplit::kFootContact;
    opt.cop_prior = c.prior;
    const auto samples = kin.sample(t);
    auto id = inverse_dynamics(model, kin, t, samples, opt);
    return KinematicsOnly{model, kin, t, samples, opt, id};
  }();
  return w;
}

std::vector<InverseDynamicsSample> coupled(double coupling, bool every_sample_uncoupled = false) {
  const KinematicsOnly& w = winter_kinematics_only();
  std::vector<std::array<double, kJointCount>> m;
  for (const auto& s : w.foot_contact) m.push_back(s.moment_nm);
  CoupledSplitOptions co;
  co.rate_nm_per_kg_s = {40, 45, 108};
  co.moment_scale_nm_per_kg = {0.655, 0.914, 1.063};
  co.coupling = coupling;
  if (every_sample_uncoupled) co.uncoupled.assign(w.times.size(), true);
  InverseDynamicsOptions opt = w.opt;
  opt.measured_at_times =
      coupled_trailing_loads(w.model, w.kin, w.times, w.samples, m, &*w.opt.cop_prior, co);
  return inverse_dynamics(w.model, w.kin, w.times, w.samples, opt);
}

// Over the pairs of neighbouring samples where either is in double support (the pairs a split can
// change), the stride's wrap included: the largest change of any joint's moment (N m/s) and the
// sum of the squared changes per joint ((N m/s)^2).
struct Rates {
  double largest = 0, sum_of_squares = 0;
};

Rates ds_rates(const std::vector<InverseDynamicsSample>& id, double stride_s) {
  Rates out;
  const std::size_t n = id.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = id[i];
    const auto& b = id[(i + 1) % n];
    if (a.phase != PhaseKind::kDoubleSupport && b.phase != PhaseKind::kDoubleSupport) continue;
    const double dt = i + 1 < n ? b.time_s - a.time_s : stride_s - a.time_s;
    for (int j = 0; j < kJointCount; ++j) {
      const double rate = std::abs(b.moment_nm[j] - a.moment_nm[j]) / dt;
      out.largest = std::max(out.largest, rate);
      out.sum_of_squares += rate * rate;
    }
  }
  return out;
}

// Without coupling each sample is its own problem: the foot-contact split, sample by sample.
TEST(CoupledSplit, WithoutCouplingItIsTheFootContactSplit) {
  const KinematicsOnly& w = winter_kinematics_only();
  const auto id = coupled(0);
  int ds = 0;
  for (std::size_t i = 0; i < id.size(); ++i) {
    if (id[i].phase == PhaseKind::kDoubleSupport) ++ds;
    for (int j = 0; j < kJointCount; ++j)
      EXPECT_NEAR(id[i].moment_nm[j], w.foot_contact[i].moment_nm[j], 1e-6) << i << " " << j;
    for (int f = 0; f < 2; ++f)
      EXPECT_NEAR((id[i].grf_n[f] - w.foot_contact[i].grf_n[f]).norm(), 0, 1e-6) << i;
  }
  EXPECT_GE(ds, 20);
}

// A sample marked uncoupled has no step counted into or out of it: with every sample so marked,
// even a strong coupling is the foot-contact split.
TEST(CoupledSplit, UncoupledSamplesAreTheFootContactSplit) {
  const KinematicsOnly& w = winter_kinematics_only();
  const auto id = coupled(100, true);
  for (std::size_t i = 0; i < id.size(); ++i)
    for (int j = 0; j < kJointCount; ++j)
      EXPECT_NEAR(id[i].moment_nm[j], w.foot_contact[i].moment_nm[j], 1e-6) << i << " " << j;
}

// A strong coupling smooths the moments through the double supports and their switches (the
// heel strike at sample 0 with sample 99 included): the largest rate falls, and every trailing
// force still pushes on the floor within friction.
TEST(CoupledSplit, AStrongCouplingLowersTheLargestRate) {
  const KinematicsOnly& w = winter_kinematics_only();
  const double stride_s = w.kin.events().stride_time_s;
  const Rates free = ds_rates(coupled(0), stride_s);
  const auto id = coupled(100);
  const Rates smooth = ds_rates(id, stride_s);
  std::printf("largest rate, any joint: %.0f -> %.0f N m/s; root sum of squares %.0f -> %.0f\n",
              free.largest, smooth.largest, std::sqrt(free.sum_of_squares),
              std::sqrt(smooth.sum_of_squares));
  EXPECT_LT(smooth.largest, free.largest);
  EXPECT_LT(smooth.sum_of_squares, free.sum_of_squares);
  for (const auto& s : id) {
    if (s.phase != PhaseKind::kDoubleSupport) continue;
    for (int f = 0; f < 2; ++f) {
      const Vec2 g = s.grf_n[f];
      EXPECT_GE(g.y(), -1e-6) << s.time_s;
      EXPECT_LE(std::abs(g.x()), 0.8 * g.y() + 1e-6 * s.total_grf_n.y()) << s.time_s;
    }
  }
}

}  // namespace
}  // namespace og
