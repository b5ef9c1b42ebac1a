#pragma once
// Forward dynamics of the chain (docs/model.md §2-3; paper eq. 9 and 14): joint torques in,
// accelerations and the ground force on the held end out, and a fixed-step RK4 integration over a
// short interval.
//  - Single support: B q'' = c + Q.
//  - Double support: the bordered (KKT) system [B -J^T; J 0][q''; lambda] = [c + Q; a* - J'q' -
//  a0],
//    where a0 is the root's acceleration and a* the end point's wanted absolute acceleration: the
//    reference's own (zero for a foot truly at rest; measured kinematics are never quite at rest,
//    and holding the toe stiller than the data would fight the tracking), plus a Baumgarte term
//    -2 alpha v_drift - alpha^2 p_drift that pulls the end point back onto that path, so the
//    constraint's drift stays at the integrator's error.
#include <vector>

#include "chain.hpp"
#include "chain_stretch.hpp"
#include "passive_element.hpp"
#include "root_loads.hpp"

namespace og {

struct ForwardStep {
  VecN qdd;
  Vec2 lambda_n{0, 0};  // ground force on the end point (double support), else zero
  Vec2 total_grf_n{0, 0};
};

// Accelerations at one state, all passes. root_acc: the root pivot's acceleration (gravity
// becomes g - a0); offsets: the links' prescribed accelerations relative to the chain (chain.hpp;
// null: none); end_target_acc: the end point's wanted absolute acceleration (double support).
// stretch: the links' scales at this state (null: rigid).
void forward_accelerations(const Chain& chain, const VecN& q, const VecN& qd, const VecN& M,
                           const Vec2& root_acc, const LinkOffsets* offsets, bool constrained,
                           const Vec2& end_target_acc, ChainState& s, ForwardStep& out,
                           const LinkStretch* stretch = nullptr);

// The same from the kinematics already in `s` (forward_kinematics at this q, q'), as the
// integrator has them from the constraint's target: fills B and c, out.qdd and out.lambda_n, not
// out.total_grf_n.
void accelerations_from_kinematics(const Chain& chain, const VecN& qd, const VecN& M,
                                   const Vec2& root_acc, const LinkOffsets* offsets,
                                   bool constrained, const Vec2& end_target_acc, ChainState& s,
                                   ForwardStep& out);

// The prescribed motion of the root over an interval: its acceleration (and the links' offsets)
// at the RK4 stage times t0 + j h / 2, j = 0 .. 2 * steps.
struct IntervalSetup {
  const Chain* chain = nullptr;
  bool constrained = false;
  double step_s = 0;
  int steps = 0;
  std::vector<Vec2> root_acc;        // 2 * steps + 1 values
  std::vector<LinkOffsets> offsets;  // same times
  std::vector<Vec2> end_acc;         // the end point's path to follow (double support), same times
  Vec2 end_frame_vel0{0, 0};  // velocity of the frame the end link moves in (root + its offset)
  // Stretching links (chain_stretch.hpp), same times; empty: rigid. With them each stage's
  // kinematics is the stretched chain's, and end_stretch_acc, the stretch's part of the end
  // link's offset, moves the end point through the chain's own stretched positions, not the frame.
  std::vector<LinkStretch> stretch;
  std::vector<Vec2> end_stretch_acc;
  double baumgarte_per_s = 40.0;
  double ramp_t0_s = 0;  // the start's time relative to the torque ramp's reference time
  // The passive element inside the simulation: at each side it acts on (an attachment), the chain
  // torque at link `link` (whose root joint is that joint) gains sign * element.moment(phi), phi =
  // plus - minus of two links' angles from the state, or from the reference (stage values, *_ref)
  // where a segment is not a link (paper6's root foot).
  struct Attachment {
    Side side = Side::kRight;
    int link = -1, plus = -1, minus = -1;
    double sign = 1;
    std::vector<double> plus_ref, minus_ref;
    std::vector<double> zero_shift_rad;  // stage values: the element's angle zero - the model's
  };
  std::vector<Attachment> attachments;
  PassiveElement element;
  // A measured root foot's plate and the residual at the hips (root_loads.hpp), stage values;
  // empty: none.
  std::vector<RootLoads> root_loads;
};

// The chain torques of the passive element at each attachment, at a state (stage: index into the
// stage times).
VecN element_torques(const IntervalSetup& in, const VecN& q, int stage);

// Joint torques that vary linearly in time: at0 + tau * slope, tau from the ramp's reference time.
struct TorqueRamp {
  VecN at0, slope;
};

// Integrates from (q0, qd0) under the torque ramp; calls `node(j, q, qd, drift_m)` after step j
// (1-based; drift_m: how far the held end point has moved, double support only) and stops early
// when it returns false. Returns the number of steps done.
template <class NodeFn>
int integrate_interval(const IntervalSetup& in, const VecN& q0, const VecN& qd0,
                       const TorqueRamp& torque, ChainState& s, NodeFn&& node);

}  // namespace og

#include "forward_dynamics_impl.hpp"
