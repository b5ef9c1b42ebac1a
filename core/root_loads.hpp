#pragma once
// The loads on a chain besides its root pivot and its held end, where a foot stands on a force
// plate (docs/fit_windows.md §5), each as OpenSim applies an external load: the root foot's plate
// at its centre of pressure with the residual the chain then needs at its hips (OpenSim's pelvis
// residual) so that the whole body balances with the plates alone on the ground, and in double
// support the loop's end foot's plate at its own centre of pressure. With them on the chain its
// root pivot and its held end (the end foot's toe) carry nothing, and a measured leg's joint
// torques are its bottom-up inverse dynamics; the residual is how far kinematics and plates
// disagree.
#include "chain_evaluation.hpp"
#include "support.hpp"

namespace og {

struct RootLoads {
  bool active = false;               // a load on the chain is measured (either foot's)
  bool root_measured = false;        // the root foot's: its plate and the residual (else zero)
  Vec2 plate_force_n{0, 0};          // ground on the root foot
  Vec2 plate_cop_rel_ankle_m{0, 0};  // where, from the root ankle (world axes)
  Vec2 residual_force_n{0, 0};       // on the HAT at the hips
  double residual_moment_nm = 0;     // on the HAT, counter-clockwise +
  // Double support with the end foot on a plate: ground on the end foot, and where, from the end
  // ankle (world axes); zero otherwise. Held at the toe by the loop alone, the end foot would take
  // its whole load there, not at its centre of pressure.
  Vec2 end_plate_force_n{0, 0};
  Vec2 end_plate_cop_rel_ankle_m{0, 0};
};

// The chain torques whose generalised forces equal the loads' at the state in `s`
// (forward_kinematics done): the simulation adds them to the joint torques, so that the fitted
// torques are the joints' own. The plate acts on the root foot only where that foot is a link
// (foot7); paper6's root foot is not simulated, and its ankle is the chain's root joint. The end
// plate acts on the chain's last link, the end foot.
VecN root_load_torques(const Chain& chain, const ChainState& s, const RootLoads& loads);

// The residual at the hips for a chain with its end force (zero with the loop open), the root
// foot's plate, and the chain-order torques of the top-down inverse dynamics: its force balances
// the whole body (whole_body_n, sum m (a + g) over every segment, less plate and end), its moment
// is what the top-down hip torque of the root leg has beyond the bottom-up one
// (root_hip_bottom_up_nm, chain order).
RootLoads root_residual(const Chain& chain, const Vec2& whole_body_n, const Vec2& end_force_n,
                        const MeasuredContact& root_plate, const VecN& top_down_nm,
                        double root_hip_bottom_up_nm);

// The end foot's plate on a loop (double support) whose root foot is not measured.
RootLoads end_plate_only(const MeasuredContact& end_plate);

// Linear interpolation, a + w (b - a); both must be active.
RootLoads interpolate(const RootLoads& a, const RootLoads& b, double w);

}  // namespace og
