#include "coupled_split.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "chain_evaluation.hpp"
#include "gait_cycle.hpp"

namespace og {

namespace {

// A trailing load within this of none, or of the whole load, is taken as that (choose_support's
// open_loop_if_one_foot_unloaded).
double tiny_n(double total_fy_n) { return 1e-9 * std::max(1.0, total_fy_n); }

}  // namespace

SplitLine split_line(const Model& model, const ChainEvaluation& e, const KinematicSample& ks,
                     std::optional<double> leading_cop_rel_ankle_m,
                     const JointMomentsNm& fixed_where_whole_nm) {
  const Chain& chain = *e.chain;
  const int n = chain.size();
  const VecN Q = e.s.B * e.qdd - e.s.c;
  SplitLine l;
  const auto clinical = [&](const VecN& q, auto&& out) {
    clinical_moments(chain, moments_from_generalised(q), out);
  };
  clinical(Q, [&](int j) -> double& { return l.moment0_nm[j]; });
  for (int k = 0; k < 2; ++k) {
    // The generalised force of a unit ground force on the end foot at its toe point.
    const Vec2 unit = k == 0 ? Vec2(1, 0) : Vec2(0, 1);
    VecN g(n);
    for (int p = 0; p < n; ++p) g[p] = perp(e.s.W[p]).dot(unit);
    clinical(g, [&](int j) -> double& { return l.per_newton_m(j, k); });
  }
  l.constraints = foot_contact_constraints(model, e, Q, ks, leading_cop_rel_ankle_m);
  l.total_fy_n = e.total.y();
  const Vec2 alone = foot_contact_end_force(model, e, Q, ks, leading_cop_rel_ankle_m);
  if (alone.y() >= l.total_fy_n - tiny_n(l.total_fy_n)) l.fixed_nm = fixed_where_whole_nm;
  return l;
}

std::vector<Vec2> coupled_split(const std::vector<SplitLine>& lines,
                                const std::optional<JointMomentsNm>& before,
                                const std::optional<JointMomentsNm>& after,
                                const std::vector<JointMomentsNm>& rate_weight, double tolerance_n,
                                int max_sweeps) {
  const int n = static_cast<int>(lines.size());
  std::vector<Vec2> f(n, Vec2(0, 0));
  std::vector<JointMomentsNm> m(n);
  const auto moments = [&](int k) -> JointMomentsNm {
    return lines[k].moment0_nm - lines[k].per_newton_m * Eigen::Vector2d(f[k].x(), f[k].y());
  };
  for (int k = 0; k < n; ++k) m[k] = lines[k].fixed_nm ? *lines[k].fixed_nm : lines[k].moment0_nm;
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    double moved_n = 0;
    for (int k = 0; k < n; ++k) {
      const SplitLine& l = lines[k];
      if (l.fixed_nm || l.constraints.empty()) continue;  // f stays zero
      // |M0 - G f|^2 + sum over the two steps w (M0 - G f - N)^2, N the neighbour's moments.
      const auto& G = l.per_newton_m;
      Eigen::Matrix2d A = G.transpose() * G + 1e-12 * Eigen::Matrix2d::Identity();
      Eigen::Vector2d b = G.transpose() * l.moment0_nm;
      const auto add_step = [&](const JointMomentsNm& w, const JointMomentsNm& neighbour) {
        A += G.transpose() * w.asDiagonal() * G;
        b += G.transpose() * w.asDiagonal() * (l.moment0_nm - neighbour);
      };
      const JointMomentsNm* prev = k > 0 ? &m[k - 1] : before ? &*before : nullptr;
      const JointMomentsNm* next = k + 1 < n ? &m[k + 1] : after ? &*after : nullptr;
      if (prev) add_step(rate_weight[k], *prev);
      if (next) add_step(rate_weight[k + 1], *next);
      const auto solved = minimise_on_polygon(A, b, l.constraints);
      if (!solved) continue;
      Vec2 fk(solved->x(), solved->y());
      if (std::abs(fk.y()) <= tiny_n(l.total_fy_n)) fk.setZero();
      moved_n = std::max(moved_n, (fk - f[k]).norm());
      f[k] = fk;
      m[k] = moments(k);
    }
    if (moved_n <= tolerance_n) break;
  }
  return f;
}

namespace {

// The double supports as runs of sample indices [first, last].
std::vector<std::pair<int, int>> double_support_runs(const std::array<Phase, 4>& ph,
                                                     const std::vector<double>& times_s) {
  std::vector<std::pair<int, int>> runs;
  for (int i = 0; i < static_cast<int>(times_s.size()); ++i) {
    const bool ds = phase_at(ph, times_s[i]).kind == PhaseKind::kDoubleSupport;
    if (!ds) continue;
    if (!runs.empty() && runs.back().second == i - 1)
      runs.back().second = i;
    else
      runs.push_back({i, i});
  }
  return runs;
}

JointMomentsNm as_vector(const std::array<double, kJointCount>& a) {
  return Eigen::Map<const JointMomentsNm>(a.data());
}

}  // namespace

std::vector<MeasuredGrf> coupled_trailing_loads(
    const Model& model, const GaitKinematics& kin, const std::vector<double>& times_s,
    const std::vector<KinematicSample>& samples,
    const std::vector<std::array<double, kJointCount>>& foot_contact_moments_nm,
    const CopPrior* cop_prior, const CoupledSplitOptions& opt) {
  const int N = static_cast<int>(times_s.size());
  std::vector<MeasuredGrf> out(N);
  if (N < 2) return out;
  const auto ph = phases(kin.events());
  const double stride_s = kin.events().stride_time_s;
  const auto dt_before = [&](int i) {  // from sample i-1 to sample i
    return i > 0 ? times_s[i] - times_s[i - 1] : times_s[0] + stride_s - times_s[N - 1];
  };
  JointMomentsNm weight_per_s2;  // coupling (scale / rate)^2, per joint
  for (int j = 0; j < kJointCount; ++j) {
    const int kind = j % 3;  // kJointNames: ankle, knee, hip per side
    const double s = opt.moment_scale_nm_per_kg[kind] / opt.rate_nm_per_kg_s[kind];
    weight_per_s2[j] = opt.coupling * s * s;
  }
  ChainEvaluation e;
  for (const auto& [first, last] : double_support_runs(ph, times_s)) {
    const Side lead = phase_at(ph, times_s[first]).root;
    std::vector<SplitLine> lines;
    std::vector<JointMomentsNm> weights;
    for (int i = first; i <= last; ++i) {
      const KinematicSample& ks = samples[i];
      evaluate_chain(model, ks, lead, e);
      std::optional<double> held;
      if (cop_prior && opt.hold_cop_at_prior)
        held = cop_prior->rel_ankle_m(lead, times_s[i], ks.q[foot_of(lead)]);
      lines.push_back(split_line(model, e, ks, held, as_vector(foot_contact_moments_nm[i])));
    }
    for (int i = first; i <= last + 1; ++i) {
      const bool wraps = i == 0 || i == N;
      const auto masked = [&](int k) {
        return !opt.uncoupled.empty() && opt.uncoupled[static_cast<std::size_t>((k + N) % N)];
      };
      if (masked(i) || masked(i - 1)) {
        weights.push_back(JointMomentsNm::Zero());
        continue;
      }
      const double dt = i == N ? times_s[0] + stride_s - times_s[N - 1] : dt_before(i);
      weights.push_back(wraps && !opt.periodic ? JointMomentsNm::Zero()
                                               : JointMomentsNm(weight_per_s2 / (dt * dt)));
    }
    std::optional<JointMomentsNm> before, after;
    if (first > 0 || opt.periodic) before = as_vector(foot_contact_moments_nm[(first - 1 + N) % N]);
    if (last + 1 < N || opt.periodic) after = as_vector(foot_contact_moments_nm[(last + 1) % N]);
    const std::vector<Vec2> f = coupled_split(lines, before, after, weights);
    for (int i = first; i <= last; ++i) {
      if (lines[i - first].fixed_nm) continue;  // the foot-contact split's own choice stands
      evaluate_chain(model, samples[i], lead, e);
      out[i][static_cast<int>(other(lead))] =
          MeasuredContact{f[i - first], e.s.W[e.chain->size() - 1]};
    }
  }
  return out;
}

}  // namespace og
