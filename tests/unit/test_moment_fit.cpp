// The moment fit (core/moment_fit): a synthetic round trip that cannot pass by accident, and the
// fit's contract (determinism, progress, cancellation).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/forward_dynamics.hpp"
#include "core/moment_fit.hpp"

namespace {

using namespace og;

// A motion made by integrating the chain forward (RK4, 0.1 ms) under known, state-dependent
// torques (gravity/Coriolis compensation plus sinusoidal accelerations), and in double support
// their least-effort equivalent with the toe held on the ground. Stored densely and read back with
// cubic Hermite interpolation, so the reference is exact to ~1e-12.
struct Synthetic {
  double t0 = 0.15, dt = 1e-4;
  std::vector<std::array<double, kSegmentCount>> q, qd, qdd;
  std::vector<std::array<double, kJointCount>> moments;
  std::vector<Vec2> lambda;

  KinematicSample at(double t) const {
    const double u = (t - t0) / dt;
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(u), q.size() - 2);
    const double s = u - static_cast<double>(i);
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s,
                 h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    KinematicSample k{};
    for (int g = 0; g < kSegmentCount; ++g) {
      k.q[g] = h00 * q[i][g] + h10 * dt * qd[i][g] + h01 * q[i + 1][g] + h11 * dt * qd[i + 1][g];
      k.qd[g] =
          h00 * qd[i][g] + h10 * dt * qdd[i][g] + h01 * qd[i + 1][g] + h11 * dt * qdd[i + 1][g];
      k.qdd[g] = (1 - s) * qdd[i][g] + s * qdd[i + 1][g];
    }
    return k;
  }
};

VecN known_torques(const Chain& c, const ChainState& s, double t, bool constrained) {
  const int n = c.size();
  // Torques that would give each link a 3 Hz angular acceleration of 3 rad/s^2 (phase by link).
  VecN a(n);
  for (int j = 0; j < n; ++j) a[j] = 3.0 * std::sin(2 * kPi * 3.0 * t + j);
  VecN M = moments_from_generalised(s.B * a - s.c);
  if (!constrained) return M;
  Eigen::Matrix<double, Eigen::Dynamic, 2, 0, kMaxLinks, 2> G(n, 2);
  for (int k = 0; k < 2; ++k) G.col(k) = moments_from_generalised(s.J.row(k).transpose());
  VecN w(n);
  for (int j = 0; j < n; ++j) w[j] = c.links[j].joint == JointKind::kGround ? 0.0 : 1.0;
  const Eigen::Matrix2d A = G.transpose() * w.asDiagonal() * G;
  return M - G * A.ldlt().solve(G.transpose() * w.asDiagonal() * M);
}

Synthetic simulate(const Chain& c, bool constrained) {
  Synthetic syn;
  const double init[kSegmentCount] = {0.05, 0.25, 0.1, 0.15, -0.3, -0.6, -0.5};
  VecN q = link_values(c, init), qd = VecN::Zero(c.size());
  ChainState s;
  ForwardStep f;
  const auto accel = [&](const VecN& qq, const VecN& vv, double t, VecN& a, Vec2* lam) {
    compute_eom(c, qq, vv, s);
    forward_accelerations(c, qq, vv, known_torques(c, s, t, constrained), Vec2(0, 0), nullptr,
                          constrained, Vec2(0, 0), s, f);
    a = f.qdd;
    if (lam) *lam = f.lambda_n;
  };
  const auto record = [&](double t) {
    std::array<double, kSegmentCount> a{}, b{}, d{};
    VecN qdd;
    Vec2 lam;
    accel(q, qd, t, qdd, &lam);
    compute_eom(c, q, qd, s);
    const VecN M = known_torques(c, s, t, constrained);
    std::array<double, kJointCount> m{};
    for (int i = 0; i < c.size(); ++i) {
      a[c.links[i].segment] = q[i], b[c.links[i].segment] = qd[i], d[c.links[i].segment] = qdd[i];
      if (c.links[i].joint != JointKind::kGround)
        m[joint_index(c.links[i].joint, c.links[i].joint_side)] = c.links[i].clinical_sign * M[i];
    }
    syn.q.push_back(a), syn.qd.push_back(b), syn.qdd.push_back(d);
    syn.moments.push_back(m), syn.lambda.push_back(lam);
  };
  const double h = syn.dt;
  for (int k = 0; k <= 2500; ++k) {  // 0.15 .. 0.40 s
    const double t = syn.t0 + k * h;
    record(t);
    VecN k1, k2, k3, k4;
    accel(q, qd, t, k1, nullptr);
    // Runge-Kutta-Nystrom for q'' = f(t, q, q').
    accel(q + 0.5 * h * qd + h * h / 8 * k1, qd + 0.5 * h * k1, t + h / 2, k2, nullptr);
    accel(q + 0.5 * h * qd + h * h / 8 * k1, qd + 0.5 * h * k2, t + h / 2, k3, nullptr);
    accel(q + h * qd + 0.5 * h * h * k3, qd + h * k3, t + h, k4, nullptr);
    q += h * qd + h * h / 6 * (k1 + k2 + k3);
    qd += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return syn;
}

void round_trip(bool double_support) {
  const Body body = scale_body(1.65, 65.0);
  const Model model = make_model(body, Preset::kFoot7);
  // Right foot rooted on its heel (its angle stays positive); events put t = 0.17..0.27 s in right
  // single support or in double support with the right foot leading (where the synthetic's
  // trailing foot pushes on the floor, 72-560 N: the fit unloads a foot that would pull).
  const GaitEvents ev =
      double_support ? GaitEvents{0, 0.6, 0.8, 0.9, 1.0} : GaitEvents{0, 0.05, 0.9, 0.95, 1.0};
  const Synthetic syn = simulate(model.chain(Side::kRight, Pivot::kHeel), double_support);
  std::vector<double> times;
  for (int k = 0; k <= 10; ++k) times.push_back(0.17 + 0.01 * k);
  FitOptions opt;  // the default method, warm-started from inverse dynamics of the reference
  const FitResult r = fit_moments(
      model, ev, [&](double t) { return syn.at(t); }, times, opt);
  ASSERT_EQ(r.samples.size(), times.size());
  // Every joint's RMS error within 2 % of the motion's peak joint moment.
  double peak = 0;
  for (std::size_t k = 0; k < times.size(); ++k)
    for (double m :
         syn.moments[static_cast<std::size_t>(std::lround((times[k] - syn.t0) / syn.dt))])
      peak = std::max(peak, std::abs(m));
  for (int j = 0; j < kJointCount; ++j) {
    double sq = 0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      const auto& m =
          syn.moments[static_cast<std::size_t>(std::lround((times[k] - syn.t0) / syn.dt))];
      sq += std::pow(r.samples[k].moment_nm[j] - m[j], 2);
    }
    EXPECT_LE(std::sqrt(sq / times.size()), 0.02 * peak) << kJointNames[j];
  }
  if (double_support) {
    for (std::size_t k = 0; k < times.size(); ++k) {
      const Vec2 lam =
          syn.lambda[static_cast<std::size_t>(std::lround((times[k] - syn.t0) / syn.dt))];
      EXPECT_LE((r.samples[k].grf_n[1] - lam).norm(), 0.02 * 65.0 * kGravity) << times[k];
    }
    EXPECT_LT(r.max_constraint_drift_m, 1e-6);
  }
  EXPECT_LT(r.rms_angle_deg, 0.01);
}

TEST(MomentFit, RecoversKnownMomentsInSingleSupport) { round_trip(false); }
TEST(MomentFit, RecoversKnownMomentsAndMultipliersInDoubleSupport) { round_trip(true); }

}  // namespace

namespace {

// The forward KKT solve against the inverse relation that test_chain_eom checks with
// Newton-Euler: B q'' - c - J^T lambda = Q(M), and the end point moves as asked.
TEST(ForwardDynamics, AgreesWithTheInverseRelation) {
  const Body body = scale_body(1.65, 65.0);
  for (Preset preset : {Preset::kFoot7, Preset::kPaper6}) {
    const Model model = make_model(body, preset);
    const Chain& c =
        model.chain(Side::kLeft, preset == Preset::kFoot7 ? Pivot::kToe : Pivot::kAnkle);
    const int n = c.size();
    const double seg[kSegmentCount] = {0.05, -0.3, -0.5, -0.4, 0.3, 0.1, -0.2};
    const VecN q = link_values(c, seg);
    VecN qd(n), M(n);
    for (int i = 0; i < n; ++i) qd[i] = 0.7 * std::sin(1.0 + i), M[i] = 40.0 * std::cos(2.0 * i);
    const Vec2 root_acc(0.8, -1.1), end_acc(0.3, 0.2);
    ChainState s;
    ForwardStep f;
    forward_accelerations(c, q, qd, M, root_acc, nullptr, true, end_acc, s, f);
    compute_eom(c, q, qd, s, Vec2(0, -kGravity) - root_acc);
    const VecN residual =
        s.B * f.qdd - s.c - s.J.transpose() * f.lambda_n - generalised_from_moments(M);
    EXPECT_LT(residual.norm(), 1e-9);
    EXPECT_LT((s.J * f.qdd + s.Jdot_qd + root_acc - end_acc).norm(), 1e-9);
    forward_accelerations(c, q, qd, M, root_acc, nullptr, false, Vec2(0, 0), s, f);
    compute_eom(c, q, qd, s, Vec2(0, -kGravity) - root_acc);
    EXPECT_LT((s.B * f.qdd - s.c - generalised_from_moments(M)).norm(), 1e-9);
    EXPECT_EQ(f.lambda_n, Vec2(0, 0));
  }
}

}  // namespace
