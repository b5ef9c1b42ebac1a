#include "fit_sensitivity.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <vector>

namespace og {

std::array<double, kJointCount> tracking_sensitivity_deg_per_nm(const Model& model,
                                                                const KinematicSample& ks,
                                                                Side root, bool loop_closed,
                                                                double interval_s,
                                                                ChainEvaluation& e) {
  evaluate_chain(model, ks, root, e);
  const Chain& chain = *e.chain;
  const int n = chain.size();
  const Eigen::LDLT<MatN> B(e.s.B);
  // With the end held, J q'' = 0 for the change: q'' = B^-1 (Q + J^T lambda), the multipliers
  // taking what would move the end.
  const Eigen::MatrixXd BinvJt = B.solve(MatN(e.s.J.transpose()));
  const Eigen::Matrix2d JBinvJt = e.s.J * BinvJt;
  // S: the links' angle change per unit torque at each muscle joint (columns).
  std::vector<int> joints;
  for (int i = 0; i < n; ++i)
    if (chain.links[i].joint != JointKind::kGround) joints.push_back(i);
  Eigen::MatrixXd S(n, static_cast<int>(joints.size()));
  for (std::size_t c = 0; c < joints.size(); ++c) {
    VecN M = VecN::Zero(n);
    M[joints[c]] = 1.0;
    VecN qdd = B.solve(generalised_from_moments(M));
    if (loop_closed) qdd -= BinvJt * JBinvJt.ldlt().solve(e.s.J * qdd);
    S.col(static_cast<int>(c)) = deg(0.5 * interval_s * interval_s) * qdd;
  }
  // With the other joints' moments refitted to the same angles, joint c's moment moves the
  // tracking by 1 / sqrt(((S^T S)^-1)_cc). In double support torques along the loop's null space
  // move nothing (the analysis's split fixes them, not the tracking): the pseudo-inverse leaves
  // them out, so the figure is that of the part the tracking can determine.
  const Eigen::MatrixXd cov = (S.transpose() * S).completeOrthogonalDecomposition().pseudoInverse();
  std::array<double, kJointCount> out;
  out.fill(std::numeric_limits<double>::quiet_NaN());
  for (std::size_t c = 0; c < joints.size(); ++c) {
    const Link& L = chain.links[joints[c]];
    const double v = cov(static_cast<int>(c), static_cast<int>(c));
    out[joint_index(L.joint, L.joint_side)] = v > 0 ? 1 / std::sqrt(v) : 0.0;
  }
  return out;
}

}  // namespace og
