#include "moment_fit.hpp"

#include <Eigen/Dense>
#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <nlopt.hpp>
#include <stdexcept>
#include <thread>

#include "chain_evaluation.hpp"
#include "fit_interval.hpp"
#include "forward_dynamics.hpp"
#include "window_fit.hpp"

namespace og {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The torques of one interval: the value at the sample, with one rate after it and one before,
// so that a kink in the moments at the sample (a correction reaching its limit, say) does not
// bias the value there.
struct SampleTorques {
  TorqueRamp after, before;  // the same at0
};

// One candidate's residuals, each passed to sink(value) -> keep going: the effort term's
// sqrt(effort_w) M_j / mass per muscle joint, then per compared node of both halves
// (Half::fit_nodes) and per link the angle and rate errors (rad, rad/s). The tracking cost
// (eq. 20) is their sum of squares.
template <class Sink>
void visit_residuals(const Interval& iv, const SampleTorques& M, double effort_w, double mass,
                     ChainState& s, Sink&& sink) {
  // The effort of the least-effort part only: the analysis's split is a given, not a choice.
  const double root_w = std::sqrt(effort_w);
  for (int j = 0; j < M.after.at0.size(); ++j)
    if (iv.actuated[j] && !sink(root_w * (M.after.at0[j] - iv.split[j]) / mass)) return;
  for (const Half* h : {&iv.fwd, &iv.bwd}) {
    if (h->fit_nodes == 0) continue;
    bool more = true;
    integrate_interval(h->setup, iv.q0, iv.qd0, h == &iv.fwd ? M.after : M.before, s,
                       [&](int j, const VecN& q, const VecN& qd, double) {
                         for (int i = 0; i < q.size() && more; ++i)
                           more =
                               sink(q[i] - h->q_ref[j - 1][i]) && sink(qd[i] - h->qd_ref[j - 1][i]);
                         return more && j < h->fit_nodes;
                       });
    if (!more) return;
  }
}

// The cost, stopping once above abort_at (hopeless candidates, as SCONE's MimicMeasure does).
double interval_cost(const Interval& iv, const SampleTorques& M, double effort_w, double mass,
                     double abort_at, ChainState& s) {
  double cost = 0;
  visit_residuals(iv, M, effort_w, mass, s, [&](double r) {
    cost += r * r;
    return std::isfinite(cost) && cost <= abort_at;
  });
  return std::isfinite(cost) ? cost : 1e30;
}

// Decision variables: generalised-acceleration offsets x (rad/s^2) for the torques at the sample
// and their rates after and before it, y+ and y- (rad/s^3): M(tau) = Pi (base + P x) +
// tau Pi (base rate + P y+-) for tau >= 0 and tau < 0. The same torques, but a cost about equally
// sensitive in every direction (a light foot and the heavy HAT would otherwise differ by three
// orders of magnitude). The rates let the torque follow the gait within the interval, so the
// value at the sample is biased neither by its curvature nor by a kink there.
struct Objective {
  const Interval* iv = nullptr;
  const TorqueRamp* base = nullptr;  // the torques at x = 0
  double effort_w = 0, mass = 0;
  ChainState* s = nullptr;
  long evaluations = 0;
  bool early_termination = false;  // stop a candidate at abort_factor x best (global stages)
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;  // where best was reached
  double abort_factor = 2;
  const RunControl* control = nullptr;
};

SampleTorques ramp(const Interval& iv, const TorqueRamp& base, const std::vector<double>& x) {
  const int n = static_cast<int>(iv.P.rows());
  VecN a(n), after(n), before(n);
  for (int i = 0; i < n; ++i) a[i] = x[i], after[i] = x[n + i], before[i] = x[2 * n + i];
  const VecN at0 = iv.Pi * (base.at0 + iv.P * a) + iv.split;
  const auto slope = [&](const VecN& y) {
    return VecN(iv.Pi * (base.slope + iv.P * y) + iv.split_rate);
  };
  return {{at0, slope(after)}, {at0, slope(before)}};
}

double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto& o = *static_cast<Objective*>(data);
  if (o.control->stop_requested()) throw nlopt::forced_stop();
  const SampleTorques M = ramp(*o.iv, *o.base, x);
  const double abort_at = o.early_termination ? o.abort_factor * o.best : 1e300;
  const double f = interval_cost(*o.iv, M, o.effort_w, o.mass, abort_at, *o.s);
  ++o.evaluations;
  if (!grad.empty()) {  // forward differences, for LD_SLSQP
    const double h = 1e-5;
    for (std::size_t i = 0; i < x.size(); ++i) {
      std::vector<double> xh = x;
      xh[i] += h;
      const SampleTorques Mh = ramp(*o.iv, *o.base, xh);
      grad[i] = (interval_cost(*o.iv, Mh, o.effort_w, o.mass, 1e300, *o.s) - f) / h;
      ++o.evaluations;
    }
  }
  if (f < o.best) o.best = f, o.best_x = x;
  return f;
}

// Runs one NLopt stage from x (updated in place); returns true if it stopped on its tolerance.
bool run_stage(nlopt::algorithm alg, Objective& o, std::vector<double>& x,
               const std::vector<double>& lo, const std::vector<double>& hi, long budget,
               const FitOptions& opt, bool global) {
  if (budget <= 0) return false;
  nlopt::opt solver(alg, static_cast<unsigned>(x.size()));
  solver.set_lower_bounds(lo);
  solver.set_upper_bounds(hi);
  solver.set_min_objective(objective, &o);
  solver.set_maxeval(static_cast<int>(budget));
  if (global) {
    if (opt.population > 0) solver.set_population(static_cast<unsigned>(opt.population));
  } else {
    solver.set_xtol_abs(1e-3);  // rad/s^2
    solver.set_ftol_abs(1e-16);
    solver.set_initial_step(0.1);
  }
  o.early_termination = global;
  double f = 0;
  nlopt::result r = nlopt::FAILURE;
  const std::vector<double> start = x;
  try {
    r = solver.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    r = nlopt::SUCCESS;  // reached the resolution of the cost
  } catch (const nlopt::forced_stop&) {
    throw;  // cancelled or past the deadline: the caller's to report
  } catch (const std::runtime_error&) {
    // NLopt's generic failure (SLSQP's iteration limit on a cost with kinks, from a jerky or
    // hostile recording): the interval keeps the best point it evaluated and is not converged.
    x = o.best_x.empty() ? start : o.best_x;
    r = nlopt::FAILURE;
  }
  o.early_termination = false;
  return r != nlopt::MAXEVAL_REACHED && r != nlopt::MAXTIME_REACHED && r > 0;
}

// The residuals at x, as the NLopt objective counts and stops them.
Eigen::VectorXd residuals_at(Objective& o, const std::vector<double>& x) {
  if (o.control->stop_requested()) throw nlopt::forced_stop();
  std::vector<double> r;
  visit_residuals(*o.iv, ramp(*o.iv, *o.base, x), o.effort_w, o.mass, *o.s, [&r](double v) {
    r.push_back(v);
    return true;
  });
  ++o.evaluations;
  return Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
}

// Per residual (visit_residuals' order), its response to a rate variable over its response to the
// acceleration variable of the same link. Over an interval this short the chain is an
// acceleration-driven double integrator to first order: an offset a gives q a tau^2 / 2 and
// q' a tau, a ramp a tau gives q a tau^3 / 6 and q' a tau^2 / 2 (tau from the centre, signed), so
// the ratios are tau / 3 and tau / 2; the effort term sees no rate, and each half only its own.
Eigen::VectorXd rate_response_factors(const Interval& iv, const Half& rated) {
  std::vector<double> f;
  for (bool actuated : iv.actuated)
    if (actuated) f.push_back(0.0);
  for (const Half* h : {&iv.fwd, &iv.bwd})
    for (int j = 1; j <= h->fit_nodes; ++j) {
      const double tau = h == &rated ? j * h->setup.step_s : 0.0;
      for (int i = 0; i < h->setup.chain->size(); ++i) {
        f.push_back(tau / 3);
        f.push_back(tau / 2);
      }
    }
  return Eigen::Map<const Eigen::VectorXd>(f.data(), static_cast<Eigen::Index>(f.size()));
}

// Gauss-Newton from x (updated in place) on the interval's residuals. They are all but linear in
// x (x enters the integration as accelerations), so one Jacobian serves the following steps (a
// chord method): forward differences in the acceleration variables, and the rate variables'
// columns from those (rate_response_factors), exact enough since the steps correct it; a step that
// does not lower the cost is retried with the Jacobian at the current point, and if that fails too
// the cost is at its resolution. The minimum-norm step leaves the double-support null space
// (directions the cost cannot see) alone. Returns true if it stopped on the x tolerance, or at the
// resolution of the cost.
bool gauss_newton_stage(Objective& o, std::vector<double>& x, const std::vector<double>& lo,
                        const std::vector<double>& hi, long budget) {
  constexpr double kXtol = 1e-3;        // rad/s^2 (and rad/s^3), as the NLopt stages
  constexpr double kDifference = 1e-4;  // forward-difference step, rad/s^2
  const std::size_t p = x.size(), n = p / 3;
  const long limit = o.evaluations + budget;
  Eigen::VectorXd r = residuals_at(o, x);
  double cost = r.squaredNorm();
  if (!std::isfinite(cost)) return false;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> jacobian;
  // The loop's null space has rounding-level singular values; a threshold of 1e-9 lets them in.
  jacobian.setThreshold(1e-6);
  const Eigen::VectorXd after = rate_response_factors(*o.iv, o.iv->fwd),
                        before = rate_response_factors(*o.iv, o.iv->bwd);
  const auto differentiate = [&]() {
    Eigen::MatrixXd J(r.size(), static_cast<Eigen::Index>(p));
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<double> xi = x;
      xi[i] += kDifference;
      const auto col = static_cast<Eigen::Index>(i);
      J.col(col) = (residuals_at(o, xi) - r) / kDifference;
      J.col(col + static_cast<Eigen::Index>(n)) = after.cwiseProduct(J.col(col));
      J.col(col + static_cast<Eigen::Index>(2 * n)) = before.cwiseProduct(J.col(col));
    }
    jacobian.compute(J);
  };
  differentiate();
  bool fresh = true;
  while (o.evaluations < limit) {
    const Eigen::VectorXd step = -jacobian.solve(r);
    if (!step.allFinite()) return false;  // a simulation blew up: the start stands, unconverged
    std::vector<double> next = x;
    double largest = 0;
    for (std::size_t i = 0; i < p; ++i) {
      next[i] = std::clamp(x[i] + step[static_cast<Eigen::Index>(i)], lo[i], hi[i]);
      largest = std::max(largest, std::abs(next[i] - x[i]));
    }
    if (largest <= kXtol) return true;
    const Eigen::VectorXd r_next = residuals_at(o, next);
    const double cost_next = r_next.squaredNorm();
    if (cost_next < cost) {
      x = next, r = r_next, cost = cost_next, fresh = false;
      continue;
    }
    if (fresh) return true;  // the model's best step gains nothing: the cost's resolution
    if (o.evaluations + static_cast<long>(p) >= limit) break;
    differentiate();
    fresh = true;
  }
  return false;
}

struct IntervalResult {
  FitSample sample;
  SampleTorques M;  // chain order
  bool converged = true;
};

void init_objective(Objective& o, const Interval& iv, const FitOptions& opt, double mass,
                    const RunControl& control, ChainState& s) {
  o.iv = &iv;
  o.base = &iv.M0;
  o.effort_w = opt.effort_weight;
  o.mass = mass;
  o.s = &s;
  o.abort_factor = opt.abort_factor;
  o.control = &control;
}

// The ground reaction of the fitted torques at0 at the interval's sample (the multipliers of
// eq. 14), per foot and in total, into out.
void fitted_ground_reaction(const Interval& iv, const VecN& at0, ChainState& s, FitSample& out) {
  const IntervalSetup& setup = iv.fwd.setup;
  const Chain& chain = *setup.chain;
  ForwardStep f;
  const LinkStretch* stretch = setup.stretch.empty() ? nullptr : &setup.stretch[0];
  VecN applied = at0 + element_torques(setup, iv.q0, 0);
  Vec2 residual_n(0, 0);  // on the hips, not the ground's
  if (!setup.root_loads.empty()) {
    if (stretch)
      stretched_kinematics(chain, *stretch, iv.q0, iv.qd0, s);
    else
      forward_kinematics(chain, iv.q0, iv.qd0, s);
    applied += root_load_torques(chain, s, setup.root_loads[0]);
    residual_n = setup.root_loads[0].residual_force_n;
  }
  forward_accelerations(chain, iv.q0, iv.qd0, applied, setup.root_acc[0], &setup.offsets[0],
                        setup.constrained, setup.constrained ? setup.end_acc[0] : Vec2(0, 0), s, f,
                        stretch);
  const int root = static_cast<int>(chain.root), end = 1 - root;
  out.total_grf_n = f.total_grf_n - residual_n;
  // The end foot's plate, where measured, is a load besides the loop's multipliers.
  const Vec2 end_n =
      f.lambda_n + (setup.root_loads.empty() ? Vec2(0, 0) : setup.root_loads[0].end_plate_force_n);
  out.grf_n[end] = end_n;
  out.grf_n[root] = out.total_grf_n - end_n;
}

IntervalResult solve_interval(const Model& model, const Interval& iv, std::size_t k,
                              const FitOptions& opt, const RunControl& control, long budget,
                              ChainState& s) {
  const Chain& chain = *iv.fwd.setup.chain;
  const int n = chain.size();
  const double mass = model.body.mass_kg;
  Objective o;
  init_objective(o, iv, opt, mass, control, s);
  std::vector<double> x(3 * n, 0.0), lo(3 * n), hi(3 * n);
  // Box half-widths: accelerations `half`, their rates `half` per half interval.
  const double rate_scale = 1.0 / (iv.fwd.setup.steps * std::abs(iv.fwd.setup.step_s));
  const auto box = [&](double half) {
    for (int i = 0; i < 3 * n; ++i) {
      const double w = i < n ? half : half * rate_scale;
      lo[i] = x[i] - w, hi[i] = x[i] + w;
    }
  };
  IntervalResult res;
  nlopt::srand(static_cast<unsigned long>(opt.seed) * 1000003UL + k);
  const auto local_stage = [&](long stage_budget) {
    if (opt.local == LocalAlgorithm::kGaussNewton)
      return gauss_newton_stage(o, x, lo, hi, stage_budget);
    const nlopt::algorithm local =
        opt.local == LocalAlgorithm::kSlsqp ? nlopt::LD_SLSQP : nlopt::LN_BOBYQA;
    return run_stage(local, o, x, lo, hi, stage_budget, opt, false);
  };
  // A trust box around the start, wide enough that a start knowing nothing (zero_start) still
  // reaches the interval's one minimum (docs/fit_windows.md §4); 100 rad/s^2 stopped it short.
  constexpr double kLocalBox = 1000.0;  // rad/s^2
  switch (opt.method) {
    case FitMethod::kNone:
      break;
    case FitMethod::kLocal:
      box(kLocalBox);
      res.converged = local_stage(budget);
      break;
    case FitMethod::kGa:
      if (opt.search_in_windows) break;  // the window search's torques (window_fit.hpp)
      o.base = &iv.M_comp;  // no inverse-dynamics information: search accelerations from rest
      box(opt.global_bound_rad_s2);
      res.converged = run_stage(nlopt_global(opt.global), o, x, lo, hi, budget, opt, true);
      break;
    case FitMethod::kHybrid:
      if (!opt.search_in_windows) {
        box(opt.hybrid_box_rad_s2);
        run_stage(nlopt_global(opt.global), o, x, lo, hi, budget / 2, opt, true);
      }
      box(kLocalBox);
      res.converged = local_stage(budget - o.evaluations);
      break;
  }
  res.M = ramp(iv, *o.base, x);
  FitSample& out = res.sample;
  out.evaluations = o.evaluations;
  out.cost = interval_cost(iv, res.M, opt.effort_weight, mass, 1e300, s);
  clinical_moments(chain, res.M.after.at0, [&](int i) -> double& { return out.moment_nm[i]; });
  fitted_ground_reaction(iv, res.M.after.at0, s, out);
  return res;
}

// The check that the fitted torques really move the chain along the gait: from the reference
// state at the previous sample, integrate forward to this sample with the previous interval's
// torques, then this interval's (relabelling the state if the support changes half way), and
// return the simulated segment angles and rates at this sample (NaN where not simulated).
void forward_check(const Interval& prev, const TorqueRamp& M_prev, const Interval& cur,
                   const TorqueRamp& M_cur, ChainState& s, FitSample& out, double& max_drift) {
  VecN q, qd;
  integrate_interval(prev.fwd.setup, prev.q0, prev.qd0, M_prev, s,
                     [&](int, const VecN& qq, const VecN& vv, double drift) {
                       q = qq, qd = vv, max_drift = std::max(max_drift, drift);
                       return true;
                     });
  // Segment state at the half-way time: simulated links, reference for the others.
  std::array<double, kSegmentCount> q7 = cur.q_start, qd7 = cur.qd_start;
  const Chain& pc = *prev.fwd.setup.chain;
  for (int i = 0; i < pc.size(); ++i)
    q7[pc.links[i].segment] = q[i], qd7[pc.links[i].segment] = qd[i];
  const Chain& cc = *cur.fwd.setup.chain;
  IntervalSetup second = cur.bwd.setup;  // the same span, walked forwards
  second.step_s = -second.step_s;
  std::reverse(second.root_acc.begin(), second.root_acc.end());
  std::reverse(second.offsets.begin(), second.offsets.end());
  std::reverse(second.end_acc.begin(), second.end_acc.end());
  std::reverse(second.root_loads.begin(), second.root_loads.end());
  std::reverse(second.stretch.begin(), second.stretch.end());
  std::reverse(second.end_stretch_acc.begin(), second.end_stretch_acc.end());
  second.end_frame_vel0 = cur.end_frame_vel_start;
  second.ramp_t0_s = -std::abs(second.step_s) * second.steps;  // starts half an interval early
  integrate_interval(second, link_values(cc, q7.data()), link_values(cc, qd7.data()), M_cur, s,
                     [&](int, const VecN& qq, const VecN& vv, double drift) {
                       q = qq, qd = vv, max_drift = std::max(max_drift, drift);
                       return true;
                     });
  out.q_sim.fill(kNaN);
  out.qd_sim.fill(kNaN);
  for (int i = 0; i < cc.size(); ++i)
    out.q_sim[cc.links[i].segment] = q[i], out.qd_sim[cc.links[i].segment] = qd[i];
}

// Where the fit starts other than from inverse dynamics: the window search's torques (ga,
// hybrid; the extra interval before the first sample takes the last sample's on the same
// chain, as it is the same time a cycle earlier), or all zero (local with zero_start).
void set_start(const FitOptions& opt, const WindowSearch* search, std::size_t k,
               std::vector<Interval>& intervals) {
  Interval& iv = intervals[k];
  const int n = static_cast<int>(iv.P.rows());
  if (!search) {
    if (opt.zero_start) iv.M0 = {VecN::Zero(n), VecN::Zero(n)};
    return;
  }
  const std::size_t count = search->start.size();
  const std::size_t from = k < count ? k : count - 2;  // the cycle's last sample is its first
  if (search->chain[from] == iv.fwd.setup.chain) iv.M0 = search->start[from];
}

// Every sample's interval prepared and solved, on the control's threads; one more interval, one
// sample before the first, at [times.size()], where the forward check starts. Throws
// FitCancelled when the control stops it.
void solve_all_intervals(const Model& model, const GaitEvents& events, const KinematicSource& kin,
                         const std::vector<double>& times, const FitOptions& opt,
                         const WindowSearch* search, const RunControl& control,
                         std::vector<Interval>& intervals, std::vector<IntervalResult>& results) {
  const auto ph = phases(events);
  const double stride = events.stride_time_s;
  const std::size_t count = times.size();
  const double dt = count > 1 ? times[1] - times[0] : stride;
  const long budget = std::max<long>(1, opt.max_evaluations / static_cast<long>(count));
  results.assign(count + 1, {});
  intervals.assign(count + 1, {});
  const auto support_at = [&](std::size_t i) {
    return opt.support && i < count ? &(*opt.support)[i] : nullptr;
  };
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stopped{false};
  std::mutex progress_mutex;
  double best_sum = 0;
  const auto worker = [&]() {
    ChainState s;
    for (std::size_t k = next++; k <= count; k = next++) {
      if (control.stop_requested()) {
        stopped = true;
        return;
      }
      try {
        const double tc = k < count ? times[k] : times[0] - dt;
        const std::pair neighbours{k > 0 ? support_at(k - 1) : nullptr, support_at(k + 1)};
        intervals[k] = prepare(model, kin, ph, stride, tc, dt, opt, support_at(k), neighbours, s);
        set_start(opt, search, k, intervals);
        results[k] = solve_interval(model, intervals[k], k, opt, control, budget, s);
      } catch (const nlopt::forced_stop&) {
        stopped = true;
        return;
      }
      const std::size_t d = ++done;
      if (control.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        best_sum += results[k].sample.cost;
        control.progress(static_cast<double>(d) / static_cast<double>(count + 1), best_sum);
      }
    }
  };
  const int threads = std::max(1, std::min<int>(control.threads, static_cast<int>(count + 1)));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (stopped) throw FitCancelled(!control.cancelled());
}

// The result with its honest tracking figures: from each sample forward to the next with the
// fitted torques (the first from the extra interval before it), RMS against the reference.
FitResult check_tracking(const KinematicSource& kin, const std::vector<double>& times,
                         const std::vector<Interval>& intervals,
                         std::vector<IntervalResult>& results) {
  const std::size_t count = times.size();
  FitResult r;
  ChainState s;
  std::array<double, kSegmentCount> sq_a{}, sq_v{};
  std::array<int, kSegmentCount> nodes{};
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t p = k == 0 ? count : k - 1;
    forward_check(intervals[p], results[p].M.after, intervals[k], results[k].M.before, s,
                  results[k].sample, r.max_constraint_drift_m);
    const KinematicSample ref = kin(times[k]);
    for (int seg = 0; seg < kSegmentCount; ++seg) {
      if (!std::isfinite(results[k].sample.q_sim[seg])) continue;
      sq_a[seg] += std::pow(deg(results[k].sample.q_sim[seg] - ref.q[seg]), 2);
      sq_v[seg] += std::pow(deg(results[k].sample.qd_sim[seg] - ref.qd[seg]), 2);
      ++nodes[seg];
    }
    r.samples.push_back(results[k].sample);
    r.evaluations += results[k].sample.evaluations;
    r.converged = r.converged && results[k].converged;
  }
  double all_a = 0, all_v = 0;
  int all_n = 0;
  for (int seg = 0; seg < kSegmentCount; ++seg) {
    r.rms_angle_deg_per_segment[seg] = nodes[seg] ? std::sqrt(sq_a[seg] / nodes[seg]) : kNaN;
    r.rms_velocity_deg_s_per_segment[seg] = nodes[seg] ? std::sqrt(sq_v[seg] / nodes[seg]) : kNaN;
    all_a += sq_a[seg];
    all_v += sq_v[seg];
    all_n += nodes[seg];
  }
  r.rms_angle_deg = all_n ? std::sqrt(all_a / all_n) : 0;
  r.rms_velocity_deg_s = all_n ? std::sqrt(all_v / all_n) : 0;
  return r;
}

}  // namespace

FitResult fit_moments(const Model& model, const GaitEvents& events, const KinematicSource& kin,
                      const std::vector<double>& times, const FitOptions& opt,
                      const RunControl& control) {
  const auto start = std::chrono::steady_clock::now();
  if (opt.global == GlobalAlgorithm::kCmaes && !opt.search_in_windows &&
      opt.method != FitMethod::kLocal && opt.method != FitMethod::kNone)
    throw std::invalid_argument("fit: CMA-ES searches windows of knots only (search_in_windows)");
  std::vector<Interval> intervals;
  std::vector<IntervalResult> results;
  WindowSearch search;
  const bool searched =
      opt.search_in_windows && (opt.method == FitMethod::kGa || opt.method == FitMethod::kHybrid);
  if (searched) try {
      search = search_moments_in_windows(model, events, kin, times, opt, control);
    } catch (const nlopt::forced_stop&) {
      throw FitCancelled(!control.cancelled());  // as the per-sample fit stops
    }
  RunControl after_search = control;
  if (searched && control.progress)
    after_search.progress = [&control](double f, double cost) {
      control.progress(0.9 + 0.1 * f, cost);
    };
  solve_all_intervals(model, events, kin, times, opt, searched ? &search : nullptr, after_search,
                      intervals, results);
  FitResult r = check_tracking(kin, times, intervals, results);
  r.evaluations += search.evaluations;
  if (searched && opt.method == FitMethod::kGa) r.converged = search.converged;
  r.wall_time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return r;
}

int minimum_population(const Model& model, GlobalAlgorithm algorithm) {
  if (algorithm != GlobalAlgorithm::kCrs2Lm) return 1;
  int links = 0;
  for (const Chain& c : model.chains) links = std::max(links, c.size());
  return 3 * links + 1;  // x holds an acceleration offset and its two rates per link
}

}  // namespace og
