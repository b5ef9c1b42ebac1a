#include "forward_dynamics.hpp"

#include <Eigen/LU>
#include <cmath>

#include "link_count.hpp"

namespace og {
namespace {

// B = L D L^T for a mass matrix (symmetric positive definite, at most kMaxLinks): a plain
// unblocked factorisation without square roots, with D's reciprocals kept, so that the solves
// multiply; at this size the latency of the divisions is most of the cost. N: the link count
// (link_count.hpp).
template <int N>
class MassFactor {
 public:
  explicit MassFactor(const MatN& B) {
    constexpr int n = N;
    double U[kMaxLinks][kMaxLinks];  // U[j][k] = L[j][k] D[k]
#pragma GCC unroll 8
    for (int j = 0; j < n; ++j) {
      double d = B(j, j);
#pragma GCC unroll 8
      for (int k = 0; k < j; ++k) d -= L_[j][k] * U[j][k];
      inv_d_[j] = 1.0 / d;
#pragma GCC unroll 8
      for (int i = j + 1; i < n; ++i) {
        double v = B(i, j);
#pragma GCC unroll 8
        for (int k = 0; k < j; ++k) v -= L_[i][k] * U[j][k];
        U[i][j] = v;
        L_[i][j] = v * inv_d_[j];
      }
    }
  }
  // x <- B^-1 x
  template <class V>
  void solve_in_place(V& x) const {
    constexpr int n = N;
#pragma GCC unroll 8
    for (int i = 0; i < n; ++i) {
      double v = x[i];
#pragma GCC unroll 8
      for (int k = 0; k < i; ++k) v -= L_[i][k] * x[k];
      x[i] = v;
    }
#pragma GCC unroll 8
    for (int i = n - 1; i >= 0; --i) {
      double v = x[i] * inv_d_[i];
#pragma GCC unroll 8
      for (int k = i + 1; k < n; ++k) v -= L_[k][i] * x[k];
      x[i] = v;
    }
  }

 private:
  double L_[kMaxLinks][kMaxLinks];  // below the diagonal, each written before it is read
  double inv_d_[kMaxLinks]{};
};

template <int N>
void solve_with(const MassFactor<N>& B, const ChainState& s, bool constrained, const Vec2& root_acc,
                const LinkOffsets* offsets, const Vec2& end_target_acc, ForwardStep& out) {
  const int n = static_cast<int>(s.B.rows());
  B.solve_in_place(out.qdd);
  if (!constrained) {
    out.lambda_n.setZero();
    return;
  }
  // The bordered system [B -J^T; J 0][q''; lambda] = [c + Q; b] by its Schur complement:
  // q'' = z + Y lambda with z = B^-1 (c + Q), Y = B^-1 J^T, and (J Y) lambda = b - J z.
  const Vec2 end_offset = offsets ? (*offsets)[n - 1] : Vec2(0, 0);
  // absolute end acceleration = target
  const Vec2 b = end_target_acc - s.Jdot_qd - root_acc - end_offset;
  VecN y0 = s.J.row(0).transpose(), y1 = s.J.row(1).transpose();  // the columns of Y
  B.solve_in_place(y0);
  B.solve_in_place(y1);
  Eigen::Matrix2d S;
  S << s.J.row(0).dot(y0), s.J.row(0).dot(y1), s.J.row(1).dot(y0), s.J.row(1).dot(y1);
  const Vec2 r = b - s.J * out.qdd;
  out.lambda_n = S.inverse() * r;
  out.qdd += y0 * out.lambda_n.x() + y1 * out.lambda_n.y();
}

}  // namespace

void accelerations_from_kinematics(const Chain& chain, const VecN& qd, const VecN& M,
                                   const Vec2& root_acc, const LinkOffsets* offsets,
                                   bool constrained, const Vec2& end_target_acc, ChainState& s,
                                   ForwardStep& out) {
  mass_matrix(chain, s);
  bias_forces(chain, qd, s, Vec2(0, -kGravity) - root_acc, offsets);
  out.qdd = s.c + generalised_from_moments(M);
  with_link_count(chain.size(), [&](auto N) {
    solve_with(MassFactor<N()>(s.B), s, constrained, root_acc, offsets, end_target_acc, out);
  });
}

void forward_accelerations(const Chain& chain, const VecN& q, const VecN& qd, const VecN& M,
                           const Vec2& root_acc, const LinkOffsets* offsets, bool constrained,
                           const Vec2& end_target_acc, ChainState& s, ForwardStep& out,
                           const LinkStretch* stretch) {
  const int n = chain.size();
  if (stretch)
    stretched_kinematics(chain, *stretch, q, qd, s);
  else
    forward_kinematics(chain, q, qd, s);
  accelerations_from_kinematics(chain, qd, M, root_acc, offsets, constrained, end_target_acc, s,
                                out);
  const auto acc = com_accelerations(chain, s, qd, out.qdd);
  out.total_grf_n.setZero();
  for (int i = 0; i < n; ++i)
    out.total_grf_n +=
        chain.links[i].body.mass_kg *
        (acc[i] + root_acc + (offsets ? (*offsets)[i] : Vec2(0, 0)) + Vec2(0, kGravity));
}

VecN element_torques(const IntervalSetup& in, const VecN& q, int stage) {
  VecN m = VecN::Zero(q.size());
  for (const auto& sp : in.attachments) {
    const double plus = sp.plus >= 0 ? q[sp.plus] : sp.plus_ref[stage];
    const double minus = sp.minus >= 0 ? q[sp.minus] : sp.minus_ref[stage];
    const double shift = sp.zero_shift_rad.empty() ? 0.0 : sp.zero_shift_rad[stage];
    m[sp.link] += sp.sign * in.element.moment_nm(plus - minus + shift);
  }
  return m;
}

}  // namespace og
