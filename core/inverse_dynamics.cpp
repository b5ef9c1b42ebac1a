#include "inverse_dynamics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "chain_evaluation.hpp"
#include "newton_euler.hpp"
#include "passive_element.hpp"

namespace og {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SegmentId shank_of(Side s) { return s == Side::kRight ? kShankR : kShankL; }
SegmentId thigh_of(Side s) { return s == Side::kRight ? kThighR : kThighL; }

Vec2 joint_position(const ChainEvaluation& e, JointKind kind, Side side) {
  const int i = e.chain->link_of(kind, side);
  return i >= 0 ? e.s.joint_pos[i] : Vec2(0, 0);  // every chain has both legs' three joints
}

SegmentMotion motion_of(const Model& model, const ChainEvaluation& e, const KinematicSample& ks,
                        SegmentId seg) {
  if (const int i = e.chain->link_of(seg); i >= 0) {
    const auto& L = e.chain->links[i];
    return {L.body.mass_kg, L.body.inertia_kgm2, e.s.com_pos[i], e.acc[i], ks.qdd[seg]};
  }
  // paper6 root foot: not a link; it turns about the pinned ankle at the origin.
  const auto& f = model.body.foot.body;
  const Vec2 c = rotate(ks.q[seg], f.com_m);
  const Vec2 a = e.root_acc + perp(c) * ks.qdd[seg] - c * ks.qd[seg] * ks.qd[seg];
  return {f.mass_kg, f.inertia_kgm2, c, a, ks.qdd[seg]};
}

// Bottom-up Newton-Euler up one leg from its measured ground reaction; clinical moments.
std::array<double, 3> bottom_up_leg(const Model& model, const ChainEvaluation& e,
                                    const KinematicSample& ks, Side side,
                                    const MeasuredContact& grf) {
  const Vec2 ankle = joint_position(e, JointKind::kAnkle, side);
  const Vec2 knee = joint_position(e, JointKind::kKnee, side);
  const Vec2 hip = joint_position(e, JointKind::kHip, side);
  const Wrench on_foot = newton_euler_step(motion_of(model, e, ks, foot_of(side)),
                                           ankle + grf.cop_rel_ankle_m, {grf.force_n, 0.0}, ankle);
  const Wrench on_shank = newton_euler_step(motion_of(model, e, ks, shank_of(side)), ankle,
                                            {-on_foot.force_n, -on_foot.moment_nm}, knee);
  const Wrench on_thigh = newton_euler_step(motion_of(model, e, ks, thigh_of(side)), knee,
                                            {-on_shank.force_n, -on_shank.moment_nm}, hip);
  // plantarflexor = moment on the shank at the ankle; extensor knee = on the shank at the knee;
  // extensor hip = on the pelvis at the hip.
  return {-on_foot.moment_nm, on_shank.moment_nm, -on_thigh.moment_nm};
}

// Generalised force of a ground force f acting on the end link at world offset r from its joint.
VecN end_generalised_force(const ChainEvaluation& e, const Vec2& f, const Vec2& r) {
  const int n = e.chain->size();
  VecN g(n);
  for (int p = 0; p < n - 1; ++p) g[p] = perp(e.s.W[p]).dot(f);
  g[n - 1] = perp(r).dot(f);
  return g;
}

}  // namespace

std::vector<InverseDynamicsSample> inverse_dynamics(const Model& model, const GaitKinematics& kin,
                                                    const std::vector<double>& times,
                                                    const InverseDynamicsOptions& opt) {
  return inverse_dynamics(model, kin, times, kin.sample(times), opt);
}

std::vector<InverseDynamicsSample> inverse_dynamics(const Model& model, const GaitKinematics& kin,
                                                    const std::vector<double>& times,
                                                    const std::vector<KinematicSample>& samples,
                                                    const InverseDynamicsOptions& opt) {
  if (samples.size() != times.size())
    throw std::invalid_argument("inverse dynamics: one kinematic sample per time");
  const auto ph = phases(kin.events());
  const double min_load_n = 0.02 * model.body.mass_kg * kGravity;
  std::vector<InverseDynamicsSample> out;
  out.reserve(times.size());
  ChainEvaluation e;
  const KinematicSource source = [&kin](double t_s) { return kin.at(t_s); };
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    const Phase& phase = phase_at(ph, t);
    const KinematicSample& ks = samples[i];
    const MeasuredGrf measured = opt.measured ? opt.measured(t) : MeasuredGrf{};
    const SupportChoice support =
        choose_support(model, ks, phase, t, opt.split, measured, source, e);
    const Side root = support.root;
    const bool ds = support.loop_closed;
    const bool free_split = support.split_free;
    const Vec2 end_force = support.end_force_n;
    const Vec2 end_point = support.end_point_m;
    const Chain& chain = *e.chain;
    const int n = chain.size();
    const Side end = other(root);
    VecN Q = e.s.B * e.qdd - e.s.c;
    if (ds) Q -= end_generalised_force(e, end_force, end_point);
    const VecN M = moments_from_generalised(Q);

    InverseDynamicsSample r;
    r.time_s = t;
    r.phase = phase.kind;
    r.root = root;
    r.pivot = chain.pivot;
    r.loop_closed = ds;
    for (int j = 0; j < n; ++j) {
      const auto& L = chain.links[j];
      if (L.joint != JointKind::kGround)
        r.moment_nm[joint_index(L.joint, L.joint_side)] = L.clinical_sign * M[j];
    }
    r.total_grf_n = e.total;
    r.joint_angle_rad = clinical_joint_angles(ks.q);
    if (free_split) {
      r.split_free = true;
      for (int k = 0; k < 2; ++k) {
        const VecN dM = moments_from_generalised(-e.s.J.row(k).transpose());
        for (int j = 0; j < n; ++j) {
          const auto& L = chain.links[j];
          if (L.joint != JointKind::kGround)
            r.split_sensitivity(joint_index(L.joint, L.joint_side), k) = L.clinical_sign * dM[j];
        }
      }
    }
    r.grf_n[static_cast<int>(end)] = end_force;
    r.grf_n[static_cast<int>(root)] = e.total - end_force;

    // Centre of pressure of the root foot from the root moment (docs/model.md §4).
    const Vec2 f_root = r.grf_n[static_cast<int>(root)];
    double cop_root = kNaN;
    if (f_root.y() > min_load_n) {
      if (model.preset == Preset::kFoot7) {
        cop_root = -e.s.joint_pos[1].x() + M[0] / f_root.y();
      } else {  // massless foot about the pinned ankle: (cop - ankle) x F = M_1
        const double th = ks.q[foot_of(root)];
        const double floor_y =
            std::min(rotate(th, model.body.foot.heel_m).y(), rotate(th, model.body.foot.toe_m).y());
        cop_root = (M[0] + floor_y * f_root.x()) / f_root.y();
      }
    }
    r.cop_rel_ankle_x_m[static_cast<int>(root)] = cop_root;
    r.cop_rel_ankle_x_m[static_cast<int>(end)] =
        ds && end_force.y() > min_load_n ? end_point.x() : kNaN;

    for (Side side : {Side::kRight, Side::kLeft}) {
      const auto& m = measured[static_cast<int>(side)];
      if (!m) continue;
      const auto leg = bottom_up_leg(model, e, ks, side, *m);
      const int base = joint_index(JointKind::kAnkle, side);
      for (int k = 0; k < 3; ++k) r.moment_nm[base + k] = leg[k];
      r.bottom_up[static_cast<int>(side)] = true;
      r.grf_n[static_cast<int>(side)] = m->force_n;
      r.cop_rel_ankle_x_m[static_cast<int>(side)] = m->cop_rel_ankle_m.x();
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace og
