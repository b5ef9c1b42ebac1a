#pragma once
// The evolutionary search of the moment fit (FitMethod::kGa, and hybrid's first stage;
// docs/fit.md): receding-horizon multiple shooting. Over one sample's 10 ms interval the tracking
// hardly depends on the moments, so the search instead shoots over windows of several knots:
//  - each run of samples on one chain (a support phase, as the analysis chose its root and loop)
//    carries a moment per chain torque as a cubic Hermite curve through knots every
//    knot_spacing_s (tangents from the neighbouring knots), continuous within the run;
//  - a window starts at a knot from the measured state there (a shooting node: the open chain,
//    an inverted pendulum, cannot diverge for longer than one window) and runs window_s forward;
//    the tracking residuals at every RK4 node, the window's end (its defect against the next
//    node's measured state) included, are its cost;
//  - the search finds the window's knots (the variables are generalised-acceleration offsets at
//    each knot, as the per-sample fit's), keeps the first of them and moves on one knot; earlier
//    knots stay fixed, so the moments are continuous and each window is a small problem.
// Its result is every sample's torques and rate in chain order, which the per-sample machinery
// (core/moment_fit.cpp) reports, checks and, for hybrid, polishes.
#include <nlopt.hpp>
#include <vector>

#include "forward_dynamics.hpp"
#include "moment_fit.hpp"

namespace og {

// NLopt's algorithm for a global one.
nlopt::algorithm nlopt_global(GlobalAlgorithm g);

struct WindowSearch {
  std::vector<TorqueRamp> start;    // per sample: chain-order torques and their rate
  std::vector<const Chain*> chain;  // per sample: the chain they are on
  long evaluations = 0;
  bool converged = true;  // every window's search stopped on its tolerance, not its budget
};

WindowSearch search_moments_in_windows(const Model& model, const GaitEvents& events,
                                       const KinematicSource& kin,
                                       const std::vector<double>& times_s,
                                       const FitOptions& options, const RunControl& control);

// How well the tracking over a window determines its knots, for the window that starts at the
// knot at sample `first` and spans `knots` knot intervals: the singular values of the Jacobian
// of its angle residuals (deg, every RK4 node and link) with respect to its knots' chain torques
// (N m), largest first, and the sensitivity to the window's first free knot alone with the others
// refitted (the knot the receding horizon keeps): its weakest component, deg per N m.
struct WindowIdentifiability {
  int knots = 0;
  double window_s = 0;
  std::vector<double> singular_values_deg_per_nm;
  double kept_knot_deg_per_nm = 0;
};
WindowIdentifiability window_identifiability(const Model& model, const GaitEvents& events,
                                             const KinematicSource& kin,
                                             const std::vector<double>& times_s,
                                             const FitOptions& options, std::size_t first,
                                             int knots);

}  // namespace og
