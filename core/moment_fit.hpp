#pragma once
// The paper's fit (eq. 20, docs/model.md §2): joint moments are the unknowns, and a forward
// simulation of the constrained EOM must track the reference segment angles and angular velocities.
//
// Parameterisation (per-interval shooting, well posed): the cycle is cut into one short interval
// per output sample k, [t_k - dt/2, t_k + dt/2]; each starts from the reference state, lets the
// chain's joint torques ramp linearly, and is integrated with fixed-step RK4. Its cost is
//   F_k = sum over RK4 nodes and links of (q_s - q_ref)^2 + (q_s' - q_ref')^2      [rad, rad/s]
//       + effort_weight * sum over the six joints of (M_j / body mass)^2            [(N m/kg)^2]
// The double-support null space (loop torques that move nothing) is projected out of every
// candidate, so the effort term is optional (default 0: once converged it is a bias).
// Intervals are independent, so they run on all threads with per-thread workspaces.
#include <array>
#include <atomic>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "gait_kinematics.hpp"
#include "inverse_dynamics.hpp"
#include "model.hpp"
#include "passive_element.hpp"
#include "run_control.hpp"

namespace og {

enum class FitMethod { kNone, kLocal, kGa, kHybrid };
// NLopt GN_CRS2_LM, GN_ESCH, GN_ISRES; pagmo's CMA-ES (the window search only, where built with
// pagmo: ORTHOGAIT_HAVE_PAGMO).
enum class GlobalAlgorithm { kCrs2Lm, kEsch, kIsres, kCmaes };
// NLopt LN_BOBYQA, LD_SLSQP (forward-difference gradient); Gauss-Newton on the residuals.
enum class LocalAlgorithm { kBobyqa, kSlsqp, kGaussNewton };

struct FitOptions {
  FitMethod method = FitMethod::kLocal;                 // the fastest at equal quality (bench/)
  GlobalAlgorithm global = GlobalAlgorithm::kEsch;      // the best tracking of the three (bench/)
  LocalAlgorithm local = LocalAlgorithm::kGaussNewton;  // the fastest and best tracking (bench/)
  unsigned seed = 1;
  long max_evaluations = 100000;  // over the whole cycle, all intervals together
  int population = 0;             // 0: NLopt's default for the algorithm
  double step_s = 0.0025;         // RK4 step (rounded so an interval has an even number of steps)
  double effort_weight = 0.0;  // (N m/kg)^-2; the projection below already resolves the null space
  // The search runs over generalised-acceleration offsets x (rad/s^2), M = base + S^-1 B x:
  // ga starts from gravity/Coriolis compensation (base) and searches |x| < global_bound;
  // hybrid searches |x| < hybrid_box around inverse dynamics, then polishes locally.
  double global_bound_rad_s2 = 150.0;
  double hybrid_box_rad_s2 = 5.0;
  // The evolutionary search (ga, and hybrid's first stage; window_fit.hpp): knots this far
  // apart (whole samples), windows this long (whole knot intervals); docs/fit.md says why.
  // ga asked for through the API sets it with CMA-ES where pagmo is built (with_window_cmaes).
  bool search_in_windows = false;
  double knot_spacing_s = 0.04;
  double window_s = 0.16;
  // Search each window in whitened coordinates (window_fit.cpp, Whitening): a Jacobian of its
  // residuals, used only as a change of variables; with CMA-ES it is re-taken at the search's
  // best point whiten_rounds times per window (docs/fit_windows.md §3).
  bool whiten_windows = false;
  int whiten_rounds = 6;
  double cmaes_sigma0 = 1.0;  // CMA-ES's first step, as a multiple of its default (window_fit.cpp)
  int cmaes_population = 0;   // 0: CMA-ES's default, 4 + 3 ln(variables)
  // With whitened CMA-ES (docs/fit_windows.md, "The adaptive window search"): each run's first
  // window grows a knot at a time, a new knot starts where the knot before it ended, CMA-ES's
  // first step is the distance to the linearised minimum, and a round ends once 10 generations
  // gain less than 1e-10 in cost, a window's rounds once one gains less than 0.1 %.
  bool adaptive_windows = false;
  // With adaptive windows, if > 0: a window's rounds end once the linearised step to its minimum
  // (measured at the best point, never taken) would move none of its knots' chain torques by more
  // than this, N m/kg, instead of the 0.1 % gain; each round takes 1/whiten_rounds of the
  // window's share of max_evaluations, and the rounds stop at window_budget_factor times that
  // share (docs/fit_windows.md, "The knots' stopping test").
  double knot_tol_nm_per_kg = 0;
  double window_budget_factor = 1;
  // With the knots' test, if > 0: the rounds also end once one gains less than this fraction of
  // the cost its linearisation predicted it would gain (|U^T r|^2); the window then counts as
  // converged (the search's rounds no longer move it).
  double stall_fraction = 0;
  // The window search's own RK4 step (0: step_s), where no passive element acts: the search's
  // forward simulations only rank candidates, and every sample's reported tracking is still the
  // per-sample check at step_s (docs/fit_windows.md, "A coarser step inside the search"). With an
  // element the search keeps step_s: a stiff spring on the light foot would need the fine step.
  double window_step_s = 0;
  // ga was asked for without an algorithm in a build without pagmo: it ran the per-sample ESCH
  // search instead, which does not identify the moments (the response says so).
  bool cmaes_fallback = false;
  // Start from all moments zero instead (local: instead of inverse dynamics; the search: instead
  // of gravity compensation): how far each method gets from a start that knows nothing.
  bool zero_start = false;
  double abort_factor = 2.0;  // a candidate stops once its running cost exceeds this x the best
  double baumgarte_per_s = 40.0;
  // The passive element inside the simulation (none while its stiffness is 0): the fit finds the
  // active moments. Its angle is the model's joint angle plus element_zero_shift (empty: none), the
  // angle zero its rest angle is given in (e.g. a published clinical angle) at time t.
  PassiveElement element;
  std::function<double(double t_s, Side side)> element_zero_shift;
  // The analysis's inverse dynamics at the fit's times (one sample each), or null. Where given,
  // each interval takes its chain from it (root foot, loop open or closed) and, in double support,
  // the loop's internal torques, which the tracking cannot see: the fitted moments then carry the
  // analysis's split criterion and measured forces instead of least effort.
  const std::vector<InverseDynamicsSample>* support = nullptr;
};

struct FitSample {
  std::array<double, kJointCount> moment_nm{};        // active moments (the spring's excluded)
  std::array<Vec2, 2> grf_n{Vec2(0, 0), Vec2(0, 0)};  // [right, left]
  Vec2 total_grf_n{0, 0};
  // At t_k, simulated forward from the previous sample with the fitted torques; NaN where the
  // segment is not simulated (paper6's root foot).
  std::array<double, kSegmentCount> q_sim{}, qd_sim{};
  double cost = 0;
  long evaluations = 0;
};

struct FitResult {
  std::vector<FitSample> samples;
  long evaluations = 0;
  double wall_time_ms = 0;
  bool converged = true;  // every interval's optimiser stopped on its tolerance, not its budget
  double rms_angle_deg = 0, rms_velocity_deg_s = 0;  // forward check at the samples
  std::array<double, kSegmentCount> rms_angle_deg_per_segment{}, rms_velocity_deg_s_per_segment{};
  double max_constraint_drift_m = 0;  // double support: how far the held toe moved
};

struct FitCancelled : std::runtime_error {
  bool deadline;  // stopped by RunControl::deadline rather than by the cancel flag
  explicit FitCancelled(bool by_deadline)
      : std::runtime_error(by_deadline ? "fit stopped at its deadline" : "fit cancelled"),
        deadline(by_deadline) {}
};

// times_s: the output samples, equally spaced (the gait cycle's, or any stretch of it); the source
// must also cover one sample before the first (the forward check starts there). Throws
// FitCancelled when the control stops it.
FitResult fit_moments(const Model& model, const GaitEvents& events, const KinematicSource& source,
                      const std::vector<double>& times_s, const FitOptions& options,
                      const RunControl& control = {});

// `ga`'s search where this build has pagmo (cmaes_available()): whitened CMA-ES over adaptive 0.2 s
// windows (docs/fit_windows.md); o's other fields are kept.
FitOptions with_window_cmaes(FitOptions o);
// Loads pagmo's module on the first call (core/cmaes_module.hpp); where it is not there, the
// reason says why.
bool cmaes_available();
std::string cmaes_unavailable_reason();

// The smallest population the global algorithm accepts on this model's fit: CRS2 keeps a simplex
// of n + 1 points in the n-dimensional search space of the largest chain; ESCH and ISRES take any.
int minimum_population(const Model& model, GlobalAlgorithm algorithm);

}  // namespace og
