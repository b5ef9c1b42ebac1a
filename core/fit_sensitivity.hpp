#pragma once
// How much a moment fit's tracking sees each joint's moment at one sample (docs/fit_windows.md §5):
// a constant change of the joints' moments, held over the time the fit simulates from a measured
// state, moves the chain's angles by ½ q̈ T², with q̈ from the chain's mass matrix (and, with the
// loop closed, its end held). One joint's figure is with the other joints' moments refitted to the
// same angles, as a fit does (the weak directions of the whole chain count, not that joint's
// alone). Set against what the fit left of the tracking, it gives the smallest change of that
// joint's moment the tracking can tell apart.
#include <array>

#include "chain_evaluation.hpp"
#include "joints.hpp"

namespace og {

// Per clinical joint (kJointNames order): the change of the chain's angles (root sum of squares
// over its links, degrees) after interval_s of 1 N m more at that joint, the others refitted,
// from the sample's state; 0 where the tracking cannot see it, NaN for a joint the chain does not
// hold. e: scratch, overwritten.
std::array<double, kJointCount> tracking_sensitivity_deg_per_nm(const Model& model,
                                                                const KinematicSample& ks,
                                                                Side root, bool loop_closed,
                                                                double interval_s,
                                                                ChainEvaluation& e);

}  // namespace og
