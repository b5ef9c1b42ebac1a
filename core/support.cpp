#include "support.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace og {
namespace {

constexpr double kFriction = 0.8;  // shoe on floor; walking needs about 0.2-0.3

// The six clinical moments as a function of the end force f: M(f) = M0 - G f.
struct EffortLine {
  VecN M0, w;
  Eigen::Matrix<double, Eigen::Dynamic, 2, 0, kMaxLinks, 2> G;
};

EffortLine effort_line(const ChainEvaluation& e, const VecN& Q) {
  const int n = e.chain->size();
  EffortLine l;
  l.M0 = moments_from_generalised(Q);
  l.G.resize(n, 2);
  for (int k = 0; k < 2; ++k) l.G.col(k) = moments_from_generalised(e.s.J.row(k).transpose());
  l.w.resize(n);
  for (int j = 0; j < n; ++j) l.w[j] = e.chain->links[j].joint == JointKind::kGround ? 0.0 : 1.0;
  return l;
}

}  // namespace

std::optional<Eigen::Vector2d> minimise_on_polygon(const Eigen::Matrix2d& A,
                                                   const Eigen::Vector2d& b,
                                                   const std::vector<HalfPlane>& constraints) {
  const Eigen::Matrix2d A_inv = A.inverse();
  const auto cost = [&](const Eigen::Vector2d& f) { return f.dot(A * f) - 2 * b.dot(f); };
  const auto feasible = [&](const Eigen::Vector2d& f) {
    for (const auto& h : constraints)
      if (h.c.dot(f) > h.d + 1e-7 * (1 + std::abs(h.d))) return false;
    return true;
  };
  std::vector<Eigen::Vector2d> candidates;
  const Eigen::Vector2d free = A_inv * b;
  candidates.push_back(free);
  for (const auto& h : constraints) {
    const double s = h.c.dot(A_inv * h.c);
    if (s > 0) candidates.push_back(free - A_inv * h.c * ((h.c.dot(free) - h.d) / s));
  }
  for (std::size_t i = 0; i < constraints.size(); ++i)
    for (std::size_t j = i + 1; j < constraints.size(); ++j) {
      Eigen::Matrix2d C;
      C << constraints[i].c.transpose(), constraints[j].c.transpose();
      const double scale = constraints[i].c.norm() * constraints[j].c.norm();
      if (std::abs(C.determinant()) <= 1e-12 * scale) continue;
      candidates.push_back(C.inverse() * Eigen::Vector2d(constraints[i].d, constraints[j].d));
    }
  std::optional<Eigen::Vector2d> best;
  for (const auto& f : candidates)
    if (feasible(f) && (!best || cost(f) < cost(*best))) best = f;
  return best;
}

std::optional<MeasuredContact> plate_reading(Vec2 force_n, Vec2 cop_rel_ankle_m) {
  if (!force_n.allFinite()) return std::nullopt;
  if (cop_rel_ankle_m.allFinite()) return MeasuredContact{force_n, cop_rel_ankle_m};
  if (force_n.y() <= 0) return MeasuredContact{Vec2(0, 0), Vec2(0, 0)};
  return std::nullopt;
}

double root_cop_rel_ankle_m(const Model& model, const ChainEvaluation& e, double foot_angle_rad,
                            const Vec2& f_root_n, double root_moment_nm, double min_load_n) {
  if (!(f_root_n.y() > min_load_n)) return std::numeric_limits<double>::quiet_NaN();
  if (model.preset == Preset::kFoot7) return -e.s.joint_pos[1].x() + root_moment_nm / f_root_n.y();
  const double floor_y = model.body.foot.contacts_at(foot_angle_rad).lowest_y_m();
  return (root_moment_nm + floor_y * f_root_n.x()) / f_root_n.y();
}

std::array<double, 2> contact_interval_rel_ankle_m(const Foot& foot, double foot_angle_rad) {
  const FootContacts p = foot.contacts_at(foot_angle_rad);
  const double heel = p.heel_m.x(), toe = p.toe_m.x();
  if (foot_angle_rad >= 0) {
    const double s = std::min(foot_angle_rad / kFlatFootToleranceRad, 1.0);
    return {heel, heel + (toe - heel) * std::max(kHeelRegionFraction, 1 - s)};
  }
  const double heel_raised_m = p.heel_m.y() - p.toe_m.y();
  const double on_floor_from =
      heel_raised_m > kSoleOnFloorM ? 1 - kSoleOnFloorM / heel_raised_m : 0;
  return {heel + (toe - heel) * on_floor_from, toe};
}

Vec2 min_effort_end_force(const ChainEvaluation& e, const VecN& Q, bool keep_feet_on_floor,
                          bool* unloaded) {
  const EffortLine l = effort_line(e, Q);
  const Eigen::Matrix2d A = l.G.transpose() * l.w.asDiagonal() * l.G;
  const Eigen::Vector2d b = l.G.transpose() * l.w.asDiagonal() * l.M0;
  const Vec2 f = A.ldlt().solve(b);
  if (unloaded) *unloaded = false;
  if (!keep_feet_on_floor || (f.y() >= 0 && f.y() <= e.total.y())) return f;
  // A foot would pull on the floor: it carries nothing (no friction without a normal force), the
  // other one everything.
  if (unloaded) *unloaded = true;
  return f.y() < 0 ? Vec2(0, 0) : e.total;
}

MatN least_effort_projection(const ChainEvaluation& e) {
  const int n = e.chain->size();
  const EffortLine l = effort_line(e, VecN::Zero(n));
  const Eigen::Matrix2d A = l.G.transpose() * l.w.asDiagonal() * l.G;
  return MatN::Identity(n, n) - l.G * A.ldlt().solve(l.G.transpose() * l.w.asDiagonal());
}

namespace {

// The root foot's contact as a least-effort problem in the leading foot's force f: minimise
// f' A f - 2 b' f over the floor's and friction's half-planes, and where asked a window on the
// leading foot's CoP (two more half-planes).
struct ContactForceProblem {
  Eigen::Matrix2d A;
  Eigen::Vector2d b;
  // The leading foot's CoP x its vertical force, linear in f: N(f) = n0 - nvec . f.
  double n0;
  Eigen::Vector2d nvec;
  double total_fy;
  double lo, hi;  // the contact's interval relative to the ankle
  std::vector<HalfPlane> floor, without_cop;

  // lo <= CoP <= hi as two half-planes in f: N(f) >= lo (F_y - f_y) and N(f) <= hi (F_y - f_y).
  std::vector<HalfPlane> with_cop(double lo_m, double hi_m) const {
    std::vector<HalfPlane> set = without_cop;
    set.push_back({nvec - Eigen::Vector2d(0, lo_m), n0 - lo_m * total_fy});
    set.push_back({-nvec + Eigen::Vector2d(0, hi_m), hi_m * total_fy - n0});
    return set;
  }
};

ContactForceProblem contact_force_problem(const Model& model, const ChainEvaluation& e,
                                          const VecN& Q, const KinematicSample& ks) {
  const EffortLine l = effort_line(e, Q);
  ContactForceProblem p;
  p.A = l.G.transpose() * l.w.asDiagonal() * l.G +
        1e-12 * Eigen::Matrix2d::Identity();  // never singular
  p.b = l.G.transpose() * l.w.asDiagonal() * l.M0;
  const Vec2 F = e.total;
  // N(f) comes from the root torque M_0(f) about foot7's pivot (CoP = pivot + M_0 / F_root,y) or
  // paper6's pinned ankle (CoP = (M_0 + floor_y F_root,x) / F_root,y).
  const double th = ks.q[foot_of(e.chain->root)];
  const Foot& foot = model.body.foot;
  double h = 0, pivot = 0;
  if (model.preset == Preset::kFoot7) {
    pivot = e.s.joint_pos[1].x();  // ankle relative to the pivot
  } else {
    h = foot.contacts_at(th).lowest_y_m();
  }
  p.n0 = l.M0[0] + h * F.x() - pivot * F.y();
  p.nvec = l.G.row(0).transpose() + Eigen::Vector2d(h, -pivot);
  p.total_fy = F.y();
  const std::array<double, 2> contact = contact_interval_rel_ankle_m(foot, th);
  p.lo = contact[0];
  p.hi = contact[1];
  p.floor = {{{0, -1}, 0}, {{0, 1}, F.y()}};
  p.without_cop = p.floor;
  p.without_cop.insert(p.without_cop.end(), {{{1, -kFriction}, 0},
                                             {{-1, -kFriction}, 0},
                                             {{-1, kFriction}, kFriction * F.y() - F.x()},
                                             {{1, kFriction}, kFriction * F.y() + F.x()}});
  return p;
}

// A constraint set the feet can reach and the least-effort force on it.
struct ReachedSet {
  std::vector<HalfPlane> set;
  Eigen::Vector2d f;
};

std::optional<ReachedSet> reached(const ContactForceProblem& p, std::vector<HalfPlane> set) {
  const auto f = minimise_on_polygon(p.A, p.b, set);
  if (!f) return std::nullopt;
  return ReachedSet{std::move(set), *f};
}

// The narrowest CoP window(delta), 0 <= delta <= delta_max, that the feet can reach (bisection:
// what is reachable only grows with delta); nullopt when delta_max is out of reach.
template <class Window>
std::optional<ReachedSet> narrowest_reachable_window(const ContactForceProblem& p, Window window,
                                                     double delta_max) {
  const auto at = [&](double delta) {
    const auto [w_lo, w_hi] = window(delta);
    return reached(p, p.with_cop(w_lo, w_hi));
  };
  std::optional<ReachedSet> best = at(delta_max);
  if (!best) return best;
  double reachable = delta_max, out_of_reach = 0;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (reachable + out_of_reach);
    if (auto r = at(mid)) {
      reachable = mid;
      best = std::move(r);
    } else {
      out_of_reach = mid;
    }
  }
  return best;
}

// The constraint set the foot-contact split ends with, after its relaxations, and its force;
// nullopt where no vertical load is left to share.
std::optional<ReachedSet> contact_constraints(const ContactForceProblem& p,
                                              std::optional<double> leading_cop_rel_ankle_m) {
  const double lo = p.lo, hi = p.hi;
  if (leading_cop_rel_ankle_m) {
    // Where the held CoP is out of reach, the CoP nearest it that is not: it then moves on with
    // the kinematics instead of jumping to wherever least effort alone would put it. The widest
    // window around it is the whole contact.
    const double held = std::clamp(*leading_cop_rel_ankle_m, lo, hi);
    const auto around_held = [&](double d) {
      return std::pair{std::max(lo, held - d), std::min(hi, held + d)};
    };
    const auto past_contact = [&](double d) { return std::pair{lo - d, hi + d}; };
    if (auto r = reached(p, p.with_cop(held, held))) return r;
    if (auto r = narrowest_reachable_window(p, around_held, std::max(held - lo, hi - held)))
      return r;
    if (auto r = narrowest_reachable_window(p, past_contact, kContactReachM)) return r;
  }
  std::vector<std::vector<HalfPlane>> sets;
  if (!leading_cop_rel_ankle_m) sets.push_back(p.with_cop(lo, hi));
  sets.push_back(p.without_cop);
  sets.push_back(p.floor);
  for (auto& set : sets)
    if (auto r = reached(p, std::move(set))) return r;
  return std::nullopt;  // no vertical load at all
}

}  // namespace

std::vector<HalfPlane> foot_contact_constraints(const Model& model, const ChainEvaluation& e,
                                                const VecN& Q, const KinematicSample& ks,
                                                std::optional<double> leading_cop_rel_ankle_m) {
  auto r = contact_constraints(contact_force_problem(model, e, Q, ks), leading_cop_rel_ankle_m);
  return r ? std::move(r->set) : std::vector<HalfPlane>{};
}

Vec2 foot_contact_end_force(const Model& model, const ChainEvaluation& e, const VecN& Q,
                            const KinematicSample& ks,
                            std::optional<double> leading_cop_rel_ankle_m) {
  const auto r =
      contact_constraints(contact_force_problem(model, e, Q, ks), leading_cop_rel_ankle_m);
  return r ? Vec2(r->f.x(), r->f.y()) : Vec2(0, 0);
}

Vec2 linear_handover_end_force(const Model& model, const ChainEvaluation& e, const VecN& Q,
                               const KinematicSample& ks, double trailing_share) {
  const ContactForceProblem p = contact_force_problem(model, e, Q, ks);
  const double share = std::clamp(trailing_share, 0.0, 1.0);
  const double fy = share * e.total.y();
  std::vector<HalfPlane> set = p.without_cop;  // the floor and friction
  set.push_back({{0, 1}, fy});
  set.push_back({{0, -1}, -fy});
  if (const auto f = minimise_on_polygon(p.A, p.b, set)) return Vec2(f->x(), f->y());
  return share * e.total;
}

namespace {

// One foot carries (almost) nothing: the loop is open, rooted at the foot that carries the load.
void open_loop_if_one_foot_unloaded(const Model& model, const KinematicSample& ks,
                                    ChainEvaluation& e, SupportChoice& c) {
  const Side end = other(c.root);
  const double tiny_n = 1e-9 * std::max(1.0, e.total.y());
  if (c.end_force_n.y() <= tiny_n) {
    c.loop_closed = false;
    c.end_force_n.setZero();
  } else if (c.end_force_n.y() >= e.total.y() - tiny_n) {
    c.loop_closed = false;
    c.split_free = false;
    c.end_force_n.setZero();
    c.root = end;
    evaluate_chain(model, ks, c.root, e);
  }
}

// Double support with a foot on a plate: the load the plates give, and true; false where
// neither foot is measured (the split decides).
bool support_from_plates(const Model& model, const KinematicSample& ks, const MeasuredGrf& measured,
                         ChainEvaluation& e, SupportChoice& c) {
  const Side end = other(c.root);
  const auto& on_end = measured[static_cast<int>(end)];
  const auto& on_root = measured[static_cast<int>(c.root)];
  if (on_root && on_root->not_landed && !(on_root->force_n.y() > 0)) {
    // The leading foot has not landed on its plate yet: the chain is not pinned there (it would
    // stop the foot's late-swing motion) but rooted at the other foot, which carries the load.
    c.loop_closed = false;
    c.root = end;
    evaluate_chain(model, ks, c.root, e);
    return true;
  }
  if (on_end) {
    c.end_force_n = on_end->force_n;
    c.end_point_m = on_end->cop_rel_ankle_m;
    return true;
  }
  if (on_root) {
    c.end_force_n = e.total - on_root->force_n;
    return true;
  }
  return false;
}

}  // namespace

SupportChoice choose_support(const Model& model, const KinematicSample& ks, const Phase& phase,
                             double t, DoubleSupportSplit split, const MeasuredGrf& measured,
                             const KinematicSource& kin, ChainEvaluation& e,
                             const CopPrior* cop_prior) {
  SupportChoice c;
  c.root = phase.root;
  evaluate_chain(model, ks, c.root, e);
  if (phase.kind != PhaseKind::kDoubleSupport) return c;
  const int n = e.chain->size();
  const Side end = other(c.root);
  c.loop_closed = true;
  c.end_point_m = e.s.W[n - 1];  // the end foot's link vector: toe, from the end ankle
  if (support_from_plates(model, ks, measured, e, c)) return c;
  const VecN Q = e.s.B * e.qdd - e.s.c;
  switch (split) {
    case DoubleSupportSplit::kSmoothTransition: {
      ChainEvaluation before;  // just before the heel strike the trailing foot carried everything
      evaluate_chain(model, kin(phase.start_s), end, before);
      const double tau = (t - phase.start_s) / (phase.end_s - phase.start_s);
      c.end_force_n = before.total * std::exp(-(tau / 0.4) * (tau / 0.4));
      return c;
    }
    case DoubleSupportSplit::kMinEffort: {
      bool unloaded = false;
      c.end_force_n = min_effort_end_force(e, Q, true, &unloaded);
      c.split_free = !unloaded;
      break;
    }
    case DoubleSupportSplit::kFootContact: {
      std::optional<double> held;
      if (cop_prior) held = cop_prior->rel_ankle_m(c.root, t, ks.q[foot_of(c.root)]);
      c.end_force_n = foot_contact_end_force(model, e, Q, ks, held);
      break;
    }
    case DoubleSupportSplit::kLinearHandover: {
      const double tau = (t - phase.start_s) / (phase.end_s - phase.start_s);
      c.end_force_n = linear_handover_end_force(model, e, Q, ks, 1 - tau);
      break;
    }
  }
  open_loop_if_one_foot_unloaded(model, ks, e, c);
  return c;
}

}  // namespace og
