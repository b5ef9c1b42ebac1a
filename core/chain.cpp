#include "chain.hpp"

#include <stdexcept>

#include "link_count.hpp"
#include "sin_cos.hpp"

namespace og {
namespace {

SegmentId seg(Side s, SegmentId right) {
  return s == Side::kRight ? right : static_cast<SegmentId>(right + 3);
}

}  // namespace

Chain build_chain(const Body& b, Preset preset, Side root, Pivot pivot) {
  if ((preset == Preset::kPaper6) != (pivot == Pivot::kAnkle))
    throw std::invalid_argument("paper6 pins the ankle; foot7 pivots on the heel or toe");
  const Side sw = other(root);
  Chain c{preset, root, pivot, {}};
  const Vec2 zero(0, 0);
  if (preset == Preset::kFoot7) {
    const Vec2 p = pivot == Pivot::kHeel ? b.foot.heel_m : b.foot.toe_m;
    c.links.push_back(
        {seg(root, kFootR), b.foot.body, -p, b.foot.body.com_m - p, JointKind::kGround, root, 0});
  }
  // Each leg its own thigh and shank (Body::thigh_of, shank_of).
  const Segment root_shank = b.shank_of(static_cast<int>(root));
  const Segment root_thigh = b.thigh_of(static_cast<int>(root));
  const Segment sw_thigh = b.thigh_of(static_cast<int>(sw));
  const Segment sw_shank = b.shank_of(static_cast<int>(sw));
  const Vec2 shank_len(0, root_shank.length_m), thigh_len(0, root_thigh.length_m);
  const Vec2 sw_thigh_len(0, sw_thigh.length_m), sw_shank_len(0, sw_shank.length_m);
  // Stance leg: frames run distal -> proximal, as the chain does.
  c.links.push_back(
      {seg(root, kShankR), root_shank, shank_len, root_shank.com_m, JointKind::kAnkle, root, +1});
  c.links.push_back(
      {seg(root, kThighR), root_thigh, thigh_len, root_thigh.com_m, JointKind::kKnee, root, -1});
  c.links.push_back({kTrunk, b.hat, zero, b.hat.com_m, JointKind::kHip, root, +1});
  // Swing leg: the chain runs proximal -> distal, against the body frames.
  c.links.push_back({seg(sw, kThighR), sw_thigh, -sw_thigh_len, sw_thigh.com_m - sw_thigh_len,
                     JointKind::kHip, sw, -1});
  c.links.push_back({seg(sw, kShankR), sw_shank, -sw_shank_len, sw_shank.com_m - sw_shank_len,
                     JointKind::kKnee, sw, +1});
  c.links.push_back(
      {seg(sw, kFootR), b.foot.body, b.foot.toe_m, b.foot.body.com_m, JointKind::kAnkle, sw, -1});
  const int n = c.size();
  c.segment_link.fill(-1);
  for (auto& by_side : c.joint_link) by_side.fill(-1);
  for (int p = n - 1; p >= 0; --p) {
    c.mass_outward_kg[p] = p + 1 < n ? c.mass_outward_kg[p + 1] + c.links[p + 1].body.mass_kg : 0.0;
    const Link& L = c.links[p];
    c.segment_link[L.segment] = p;
    c.joint_link[static_cast<int>(L.joint)][static_cast<int>(L.joint_side)] = p;
  }
  return c;
}

VecN link_values(const Chain& chain, const double* v) {
  VecN q(chain.size());
  for (int i = 0; i < chain.size(); ++i) q[i] = v[chain.links[i].segment];
  return q;
}

namespace {

// Stretched: each link vector scaled by its k_p where it is formed (chain_stretch.hpp), and the
// end point's stretch velocity, the sum of (k_p'/k_p) W_p, summed in the same pass; the rigid
// instantiation is the loop without either.
template <int N, bool Stretched>
Vec2 forward_kinematics_n(const Chain& chain, const VecN& q, const VecN& qd, ChainState& s,
                          const double* scale, const double* rate_1_s) {
  constexpr int n = N;
  s.J.resize(2, n);
  double sin_q[kMaxSinCos], cos_q[kMaxSinCos];
  sin_cos(q.data(), n, sin_q, cos_q);
  // Each vector is built in registers and stored once: writing its two halves to s and reading
  // them back as one vector stalled on every link (a store the load cannot forward).
  Vec2 joint(0, 0), jdot_qd(0, 0), stretch_vel(0, 0);
  s.joint_pos[0] = joint;
#pragma GCC unroll 8
  for (int p = 0; p < n; ++p) {
    const Link& L = chain.links[p];
    const double cs = cos_q[p], sn = sin_q[p];  // one pair per link, for both vectors
    // rotate(q_p, v) = cos v + sin perp(v)
    Vec2 w = cs * L.next_m + sn * perp(L.next_m);
    Vec2 c = cs * L.com_m + sn * perp(L.com_m);
    if constexpr (Stretched) {
      w = w * scale[p];
      c = c * scale[p];
      stretch_vel += (rate_1_s[p] / scale[p]) * w;
    }
    s.W[p] = w;
    s.C[p] = c;
    s.com_pos[p] = joint + c;
    joint += w;
    s.joint_pos[p + 1] = joint;
    // E_p = (mass outward of p) W_p + m_p C_p: the first moment of everything carried by link p.
    s.E[p] = chain.mass_outward_kg[p] * w + L.body.mass_kg * c;
    s.J.col(p) = perp(w);
    jdot_qd -= w * qd[p] * qd[p];
  }
  s.Jdot_qd = jdot_qd;
  return stretch_vel;
}

template <int N>
void mass_matrix_n(const Chain& chain, ChainState& s) {
  constexpr int n = N;
  s.B.resize(n, n);
#pragma GCC unroll 8
  for (int p = 0; p < n; ++p) {
    const Segment& m = chain.links[p].body;
    s.B(p, p) = chain.mass_outward_kg[p] * s.W[p].squaredNorm() + m.mass_kg * s.C[p].squaredNorm() +
                m.inertia_kgm2;
#pragma GCC unroll 8
    for (int q2 = p + 1; q2 < n; ++q2) s.B(p, q2) = s.B(q2, p) = s.W[p].dot(s.E[q2]);
  }
}

template <int N>
void bias_forces_n(const Chain& chain, const VecN& qd, ChainState& s, const Vec2& gravity,
                   const LinkOffsets* offsets) {
  constexpr int n = N;
  // Weight of each link in its field, and of everything outward of link p.
  LinkVectors weight;
#pragma GCC unroll 8
  for (int p = 0; p < n; ++p)
    weight[p] = chain.links[p].body.mass_kg * (offsets ? gravity - (*offsets)[p] : gravity);
  s.c.resize(n);
  // sum_i m_i (w_ip x w_iq) q'_q^2 over q != p (docs/model.md §2: -G_pq sin(theta_p - theta_q)
  // q'_q^2) is E_p x (sum_{q<p} W_q q'_q^2) + W_p x (sum_{q>p} E_q q'_q^2): two running sums.
  LinkVectors inner;  // sum_{q<p} W_q q'_q^2
  Vec2 sum(0, 0);
#pragma GCC unroll 8
  for (int p = 0; p < n; ++p) {
    inner[p] = sum;
    sum += s.W[p] * (qd[p] * qd[p]);
  }
  Vec2 weight_out(0, 0), outer(0, 0);  // outer: sum_{q>p} E_q q'_q^2
#pragma GCC unroll 8
  for (int p = n - 1; p >= 0; --p) {
    // -dV/dq_p (= perp(E_p).g = -g E_p.x for plain gravity)
    s.c[p] = perp(s.W[p]).dot(weight_out) + perp(s.C[p]).dot(weight[p]) + cross(s.E[p], inner[p]) +
             cross(s.W[p], outer);
    weight_out += weight[p];
    outer += s.E[p] * (qd[p] * qd[p]);
  }
}

}  // namespace

void forward_kinematics(const Chain& chain, const VecN& q, const VecN& qd, ChainState& s) {
  with_link_count(chain.size(), [&](auto N) {
    forward_kinematics_n<N(), false>(chain, q, qd, s, nullptr, nullptr);
  });
}

Vec2 forward_kinematics(const Chain& chain, const VecN& q, const VecN& qd, ChainState& s,
                        const double* link_scale, const double* link_scale_rate_1_s) {
  return with_link_count(chain.size(), [&](auto N) {
    return forward_kinematics_n<N(), true>(chain, q, qd, s, link_scale, link_scale_rate_1_s);
  });
}

void mass_matrix(const Chain& chain, ChainState& s) {
  with_link_count(chain.size(), [&](auto N) { mass_matrix_n<N()>(chain, s); });
}

void bias_forces(const Chain& chain, const VecN& qd, ChainState& s, const Vec2& gravity,
                 const LinkOffsets* offsets) {
  with_link_count(chain.size(),
                  [&](auto N) { bias_forces_n<N()>(chain, qd, s, gravity, offsets); });
}

void compute_eom(const Chain& chain, const VecN& q, const VecN& qd, ChainState& s,
                 const Vec2& gravity, const LinkOffsets* offsets) {
  forward_kinematics(chain, q, qd, s);
  mass_matrix(chain, s);
  bias_forces(chain, qd, s, gravity, offsets);
}

LinkVectors com_accelerations(const Chain& chain, const ChainState& s, const VecN& qd,
                              const VecN& qdd) {
  const int n = chain.size();
  LinkVectors a;
  Vec2 joint_acc(0, 0);
  for (int p = 0; p < n; ++p) {
    a[p] = joint_acc + perp(s.C[p]) * qdd[p] - s.C[p] * qd[p] * qd[p];
    joint_acc += perp(s.W[p]) * qdd[p] - s.W[p] * qd[p] * qd[p];
  }
  return a;
}

VecN moments_from_generalised(const VecN& Q) {
  VecN M(Q.size());
  double acc = 0;
  for (int p = static_cast<int>(Q.size()) - 1; p >= 0; --p) M[p] = acc += Q[p];
  return M;
}

VecN generalised_from_moments(const VecN& M) {
  VecN Q(M.size());
  for (int p = 0; p < M.size(); ++p) Q[p] = M[p] - (p + 1 < M.size() ? M[p + 1] : 0.0);
  return Q;
}

}  // namespace og
