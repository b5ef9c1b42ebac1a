#pragma once
// The double-support split solved over a whole double support at once, with its single-support
// neighbours (docs/kinematics_only_faults.md, "The split over a whole double support"). Per sample
// k the clinical moments are linear in the trailing foot's force f_k, M_k = M0_k - G_k f_k; the
// forces of one double support minimise
//   sum_k |M_k|^2 + sum_k sum_j w_jk (M_jk - M_j,k-1)^2,
// k from the first double-support sample to one past the last, the samples just before and just
// after held at their single-support moments, each f_k within the foot-contact split's own
// constraints at that sample (foot_contact_constraints). With every w = 0 it is the foot-contact
// split sample by sample.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "cop_prior.hpp"
#include "gait_kinematics.hpp"
#include "joints.hpp"
#include "model.hpp"
#include "support.hpp"

namespace og {

using JointMomentsNm = Eigen::Matrix<double, kJointCount, 1>;

// One double-support sample: M(f) = M0 - G f (clinical, N m; f in N), and where f may lie. No
// constraints: no vertical load to share, f is zero. With fixed_nm the sample is not solved: its
// moments are those (a sample where the foot-contact split puts the whole load on the trailing
// foot and the chain is re-rooted there, choose_support).
struct SplitLine {
  JointMomentsNm moment0_nm = JointMomentsNm::Zero();
  Eigen::Matrix<double, kJointCount, 2> per_newton_m =
      Eigen::Matrix<double, kJointCount, 2>::Zero();
  std::vector<HalfPlane> constraints;
  std::optional<JointMomentsNm> fixed_nm;
  double total_fy_n = 0;  // the kinematics' vertical force: a trailing load within 1e-9 of none
                          // is none (its fore-aft force too, as choose_support opens the loop)
};

// The sample's line for a chain rooted at the leading foot with the trailing force at its toe
// point (the chain's end point), the foot-contact split's constraints with the CoP held where
// given. Where that split alone would put the whole load on the trailing foot, the line is fixed
// at fixed_where_whole_nm.
SplitLine split_line(const Model& model, const ChainEvaluation& e, const KinematicSample& ks,
                     std::optional<double> leading_cop_rel_ankle_m,
                     const JointMomentsNm& fixed_where_whole_nm);

// The jointly least cost forces of one double support. rate_weight[k] weighs the step from sample
// k-1 to k (k = 0 .. lines.size(), per joint, dimensionless); `before` is sample -1's moments and
// `after` sample lines.size()'s (nothing: that step is not counted). Block coordinate descent, each
// block the two-unknown problem on its sample's polygon: exact per block, converged when no force
// moves by more than tolerance_n in a sweep. Fixed lines' forces are returned as zero.
std::vector<Vec2> coupled_split(const std::vector<SplitLine>& lines,
                                const std::optional<JointMomentsNm>& before,
                                const std::optional<JointMomentsNm>& after,
                                const std::vector<JointMomentsNm>& rate_weight,
                                double tolerance_n = 1e-6, int max_sweeps = 2000);

struct CoupledSplitOptions {
  // Per joint kind (ankle, knee, hip): the rate at which a step costs as much as a moment of
  // moment_scale (both per kg: N m/kg/s and N m/kg); the weight of a step over dt is
  // coupling * (moment_scale / (rate * dt))^2.
  std::array<double, 3> rate_nm_per_kg_s{1, 1, 1};
  std::array<double, 3> moment_scale_nm_per_kg{1, 1, 1};
  double coupling = 1;
  bool periodic = true;  // the stride wraps: sample N-1 neighbours sample 0
  // Per sample (empty: none): no step into or out of it is counted (a sample whose kinematics
  // the split cannot be asked to smooth, e.g. where the HAT correction is at its bound).
  std::vector<bool> uncoupled;
  // false: the leading CoP anywhere on its contact (the foot-contact split's constraints without
  // the prior's hold), even where a CoP prior is given.
  bool hold_cop_at_prior = true;
};

// For a stride sampled at times_s (periodic: times_s[0] = 0, the next would be the stride time),
// the trailing foot's force at its toe point in every double-support sample as that foot's
// measured load (a reading per time for InverseDynamicsOptions::measured_at_times), jointly solved
// per double support as above. foot_contact_moments_nm: the foot-contact split's inverse dynamics
// (clinical, one per sample), read at the single-support neighbours and at the fixed samples;
// no reading elsewhere (nor at a fixed sample: the foot-contact split's choice stands).
// With a CoP prior the leading CoP is held at it as the foot-contact split holds it.
std::vector<MeasuredGrf> coupled_trailing_loads(
    const Model& model, const GaitKinematics& kin, const std::vector<double>& times_s,
    const std::vector<KinematicSample>& samples,
    const std::vector<std::array<double, kJointCount>>& foot_contact_moments_nm,
    const CopPrior* cop_prior, const CoupledSplitOptions& options);

}  // namespace og
