#pragma once
// One output sample's shooting interval for the moment fit (core/moment_fit.cpp, docs/model.md
// §5): the chain the analysis chose there, its reference states, the prescribed motion at every
// RK4 stage, the warm start, the variables' scaling and the double-support projection. The
// window fit (core/window_fit.cpp) reads the same per sample.
#include <array>
#include <functional>
#include <utility>
#include <vector>

#include "chain_evaluation.hpp"
#include "forward_dynamics.hpp"
#include "moment_fit.hpp"

namespace og {

// Centred shooting: from the reference state at the sample time t_c the chain is integrated
// forward to t_c + dt/2 and backward to t_c - dt/2 with the same constant torques, so the fitted
// torque belongs to t_c itself (a one-sided shot would lag it by about dt/4).
struct Half {
  IntervalSetup setup;
  std::vector<VecN> q_ref, qd_ref;  // at nodes 1..steps
  // The nodes the fit compares, 1..fit_nodes: those before a gait event (a change of support),
  // where the chain and its loop would no longer be the sample's; the torque ramp cannot follow
  // the moments' kink there either.
  int fit_nodes = 0;
};

struct Interval {
  Half fwd, bwd;
  VecN q0, qd0;  // reference at the centre
  std::array<double, kSegmentCount> q_start{},
      qd_start{};     // reference at t_c - dt/2 (all segments)
  TorqueRamp M0;      // inverse dynamics at the centre and its rate: the warm start
  TorqueRamp M_comp;  // gravity/Coriolis compensation at the centre (no data accelerations)
  MatN P;             // S^-1 B at the centre: M = base + P x, x in rad/s^2
  // Double support: torques that differ by S^-1 J^T lambda move nothing (the loop's null space).
  // Every candidate is replaced by its least-effort equivalent, Pi M (Pi = I in single support),
  // so the optimiser never wanders along directions the cost cannot see; then the split the
  // analysis chose is added back, (I - Pi) times its moments (zero for least effort).
  MatN Pi;
  VecN split, split_rate;      // per s
  std::vector<bool> actuated;  // links whose root joint is a muscle joint (not the ground)
  // The end link's frame velocity at t_c - dt/2, for a forward pass over [t_c - dt/2, t_c].
  Vec2 end_frame_vel_start{0, 0};
};

// A measured root foot's loads at time t (root_loads.hpp), or none.
using LoadsAt = std::function<RootLoads(double t_s)>;

// The analysis's measured root loads over an interval, linear between its sample and the
// neighbours on the same root with the root foot measured; none where its root foot is not.
LoadsAt measured_root_loads(
    const InverseDynamicsSample* support,
    std::pair<const InverseDynamicsSample*, const InverseDynamicsSample*> neighbours);

// The interval of the sample at tc (dt: the samples' spacing); support: the analysis's inverse
// dynamics there (null: least effort decides), neighbours: the samples before and after it.
Interval prepare(const Model& model, const KinematicSource& kin, const std::array<Phase, 4>& ph,
                 double stride, double tc, double dt, const FitOptions& opt,
                 const InverseDynamicsSample* support,
                 std::pair<const InverseDynamicsSample*, const InverseDynamicsSample*> neighbours,
                 ChainState& scratch);

// One forward half from tc over dt / 2 (sign +1) or backward (-1), stopping its compared nodes
// at the gait event to_event_s away.
Half make_half(const KinematicSource& kin, const Chain& chain, bool constrained, double tc,
               double dt, double sign, double to_event_s, const FitOptions& opt,
               const LoadsAt& loads_at, ChainState& scratch);

// From tc to the nearest gait event ahead (sign +1) or behind (-1), over the periodic cycle.
double time_to_event_s(const std::array<Phase, 4>& ph, double stride, double tc, double sign);

}  // namespace og
