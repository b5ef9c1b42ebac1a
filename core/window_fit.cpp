#include "window_fit.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <nlopt.hpp>

#include "cmaes_module.hpp"
#include "fit_interval.hpp"

namespace og {
namespace {

// Every sample's interval (its chain, reference state, scaling, projection and split, as the
// per-sample fit prepares them) and its span forward to the next sample on that chain.
struct Problem {
  std::vector<Interval> iv;
  std::vector<Half> span;
  std::vector<double> t;
  double dt = 0;
  double mass_kg = 0;  // the body's, for the knots' stopping test in N m/kg
};

// Consecutive samples on one chain and their knots (sample indices, the first and last included).
struct Run {
  std::vector<std::size_t> knots;
  std::size_t last = 0;  // the run's last sample (its last knot, but for a run of one knot)
};

// The RK4 step of the window search's simulations (FitOptions::window_step_s).
double search_step_s(const FitOptions& opt) {
  return opt.window_step_s > 0 && opt.element.k_nm_per_rad == 0 ? opt.window_step_s : opt.step_s;
}

Problem prepare_problem(const Model& model, const GaitEvents& events, const KinematicSource& kin,
                        const std::vector<double>& times, const FitOptions& opt) {
  const auto ph = phases(events);
  const double stride = events.stride_time_s;
  const std::size_t count = times.size();
  Problem p;
  p.t = times;
  p.dt = times[1] - times[0];
  p.mass_kg = model.body.mass_kg;
  const auto support_at = [&](std::size_t i) {
    return opt.support && i < count ? &(*opt.support)[i] : nullptr;
  };
  FitOptions span_opt = opt;
  span_opt.step_s = search_step_s(opt);
  ChainState s;
  for (std::size_t k = 0; k < count; ++k) {
    const InverseDynamicsSample* before = k > 0 ? support_at(k - 1) : nullptr;
    p.iv.push_back(prepare(model, kin, ph, stride, times[k], p.dt, opt, support_at(k),
                           {before, support_at(k + 1)}, s));
    const IntervalSetup& setup = p.iv.back().fwd.setup;
    p.span.push_back(make_half(kin, *setup.chain, setup.constrained, times[k], 2 * p.dt, 1.0,
                               std::numeric_limits<double>::infinity(), span_opt,
                               measured_root_loads(support_at(k), {nullptr, support_at(k + 1)}),
                               s));
  }
  return p;
}

bool same_chain(const Interval& a, const Interval& b) {
  return a.fwd.setup.chain == b.fwd.setup.chain &&
         a.fwd.setup.constrained == b.fwd.setup.constrained;
}

// The runs over samples [0, count) with a knot every `every` samples and at each run's last. With
// one_knot_short, a run shorter than one knot interval has a single knot: its moments are constant.
// Its window is at most a span or two: the tracking there sees the knots' mean, hardly their
// difference, and the seeds' searches scattered along it (docs/fit_windows.md, "Short runs").
std::vector<Run> runs_of(const Problem& p, std::size_t count, std::size_t every,
                         bool one_knot_short = false) {
  std::vector<Run> runs;
  std::size_t first = 0;
  for (std::size_t k = 0; k < count; ++k) {
    if (k + 1 < count && same_chain(p.iv[k], p.iv[k + 1])) continue;
    Run r;
    r.last = k;
    for (std::size_t j = first; j < k; j += every) r.knots.push_back(j);
    if (!one_knot_short || k == first || k - first >= every) r.knots.push_back(k);
    runs.push_back(r);
    first = k + 1;
  }
  return runs;
}

// The chain torques at time t from the knots lo..hi (times kt, values V): a cubic Hermite curve
// whose tangents are the slopes between the neighbouring knots (one-sided at lo and hi).
VecN hermite(const std::vector<double>& kt, const std::vector<VecN>& V, int lo, int hi, double t) {
  if (hi == lo) return V[lo];
  int i = lo;
  while (i + 1 < hi && t > kt[i + 1]) ++i;
  const auto tangent = [&](int j) -> VecN {
    const int a = std::max(lo, j - 1), b = std::min(hi, j + 1);
    return (V[b] - V[a]) / (kt[b] - kt[a]);
  };
  const double h = kt[i + 1] - kt[i], s = (t - kt[i]) / h;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * V[i] + (s3 - 2 * s2 + s) * h * tangent(i) +
         (3 * s2 - 2 * s3) * V[i + 1] + (s3 - s2) * h * tangent(i + 1);
}

std::vector<double> knot_times(const Problem& p, const Run& run) {
  std::vector<double> kt;
  for (std::size_t k : run.knots) kt.push_back(p.t[k]);
  return kt;
}

// The window from knot i to knot e of a run: from the measured state at knot i, the chain under
// the Hermite torques of knots max(0, i - 1) .. e, span by span; every node's angle and rate error
// (rad, rad/s, link by link) goes to sink(value) -> keep going. A run of one sample has one span
// under a constant torque.
template <class Sink>
void window_residuals(const Problem& p, const Run& run, const std::vector<double>& kt, int i, int e,
                      const std::vector<VecN>& V, ChainState& s, Sink&& sink) {
  const int lo = std::max(0, i - 1);
  const std::size_t a = run.knots[i], b = std::max(run.knots[e], a + 1);
  VecN q = p.iv[a].q0, qd = p.iv[a].qd0;
  VecN M = hermite(kt, V, lo, e, p.t[a]);
  for (std::size_t k = a; k < b; ++k) {
    const VecN next = run.knots[e] > a ? hermite(kt, V, lo, e, p.t[k + 1]) : M;
    const Half& h = p.span[k];
    bool more = true;
    integrate_interval(h.setup, q, qd, TorqueRamp{M, (next - M) / p.dt}, s,
                       [&](int j, const VecN& qq, const VecN& vv, double) {
                         for (int l = 0; l < qq.size() && more; ++l)
                           more =
                               sink(qq[l] - h.q_ref[j - 1][l]) && sink(vv[l] - h.qd_ref[j - 1][l]);
                         if (j == h.setup.steps) q = qq, qd = vv;
                         return more;
                       });
    if (!more) return;
    M = next;
  }
}

VecN knot_value(const Interval& iv, const VecN& base, const double* x) {
  const int n = static_cast<int>(iv.P.rows());
  const VecN a = Eigen::Map<const Eigen::VectorXd>(x, n);
  return iv.Pi * (base + iv.P * a) + iv.split;
}

// One window's search: its free knots first..e from the variables.
// The search's coordinates (FitOptions::whiten_windows): x = x0 + T z with T = V S^-1 from the SVD
// J = U S V^T of the window's residuals' Jacobian at its start x0, so the cost is near-isotropic in
// z (|r(x0) + U z|^2 to first order). The linearisation is only this change of variables: the
// search still finds z. Candidates are clamped to the physical box.
struct Whitening {
  Eigen::VectorXd x0;
  Eigen::MatrixXd T;
  std::vector<double> lo, hi;
  double start_cost = 0;      // at x0
  double step_to_min = 0;     // |U^T r(x0)|: how far the linearised minimum is, in z
  Eigen::VectorXd dx_to_min;  // -T U^T r(x0): the linearised step to the minimum, in x
  void to_x(const std::vector<double>& z, std::vector<double>& x) const {
    const Eigen::VectorXd v = x0 + T * Eigen::Map<const Eigen::VectorXd>(z.data(), T.cols());
    x.resize(v.size());
    for (Eigen::Index i = 0; i < v.size(); ++i) x[i] = std::clamp(v[i], lo[i], hi[i]);
  }
};

struct WindowObjective {
  const Whitening* whitening = nullptr;  // the variables are z, not x, where set
  std::vector<double> mapped;
  const Problem* p = nullptr;
  const Run* run = nullptr;
  const std::vector<double>* kt = nullptr;
  int i = 0, first = 0, e = 0;
  std::vector<VecN>* V = nullptr;
  std::vector<VecN> base;  // per free knot
  ChainState* s = nullptr;
  long evaluations = 0;
  double best = std::numeric_limits<double>::infinity();
  double abort_factor = 2;
  const RunControl* control = nullptr;

  void set(const std::vector<double>& v) {
    const std::vector<double>* px = &v;
    if (whitening) whitening->to_x(v, mapped), px = &mapped;
    const std::vector<double>& x = *px;
    const int n = static_cast<int>(base[0].size());
    for (int j = first; j <= e; ++j)
      (*V)[j] = knot_value(p->iv[run->knots[j]], base[j - first], &x[(j - first) * n]);
  }
};

double window_objective(const std::vector<double>& x, std::vector<double>&, void* data) {
  auto& o = *static_cast<WindowObjective*>(data);
  if (o.control->stop_requested()) throw nlopt::forced_stop();
  o.set(x);
  double cost = 0;
  const double abort_at = o.abort_factor * o.best;
  window_residuals(*o.p, *o.run, *o.kt, o.i, o.e, *o.V, *o.s, [&](double r) {
    cost += r * r;
    return std::isfinite(cost) && cost <= abort_at;
  });
  ++o.evaluations;
  if (!std::isfinite(cost)) cost = 1e30;
  o.best = std::min(o.best, cost);
  return cost;
}

// The window's residual vector at x (every node's angle and rate error, rad and rad/s).
Eigen::VectorXd residual_vector(WindowObjective& o, const std::vector<double>& x) {
  const Whitening* w = o.whitening;
  o.whitening = nullptr;
  o.set(x);
  o.whitening = w;
  std::vector<double> r;
  window_residuals(*o.p, *o.run, *o.kt, o.i, o.e, *o.V, *o.s, [&](double v) {
    r.push_back(v);
    return true;
  });
  ++o.evaluations;
  return Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
}

// The whitening at x0 (forward differences, one simulation per variable) and the box in z that
// holds the physical box [lo, hi] (centred on x0): along each singular direction v_k the box
// reaches |v_k|_1 half-widths, which the scaling s_k maps to z. Directions the tracking cannot see
// (the loop's null space, s_k ~ 0) get a floor so the map stays finite; their z-range is then ~0.
Whitening whiten(WindowObjective& o, const std::vector<double>& x0, const std::vector<double>& lo,
                 const std::vector<double>& hi, std::vector<double>& zlo, std::vector<double>& zhi,
                 bool central = false) {
  constexpr double kStep = 1.0;  // rad/s^2; the residuals are close to linear in x over this
  const Eigen::VectorXd r0 = residual_vector(o, x0);
  const Eigen::Index m = static_cast<Eigen::Index>(x0.size());
  Eigen::MatrixXd J(r0.size(), m);
  std::vector<double> x = x0;
  for (Eigen::Index c = 0; c < m; ++c) {
    x[c] += kStep;
    J.col(c) = residual_vector(o, x) - r0;
    if (central) {
      // Central differences: the knots' stopping test reads the linearised step, which a
      // forward difference's curvature error biases along the weakly seen directions.
      x[c] = x0[c] - kStep;
      J.col(c) = 0.5 * (J.col(c) + r0 - residual_vector(o, x));
    }
    J.col(c) /= kStep;
    x[c] = x0[c];
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues().cwiseMax(1e-9 * svd.singularValues()[0]);
  Whitening w;
  w.x0 = Eigen::Map<const Eigen::VectorXd>(x0.data(), m);
  w.T = svd.matrixV() * s.cwiseInverse().asDiagonal();
  w.lo = lo, w.hi = hi;
  w.start_cost = r0.squaredNorm();
  const Eigen::VectorXd dz = -(J * w.T).transpose() * r0;
  w.step_to_min = dz.norm();
  // The knots' test leaves out the directions the tracking cannot see (the loop's null space in
  // double support, s ~ 1e-8 of the largest): their step is round-off, and Pi removes them anyway.
  Eigen::VectorXd dz_seen = dz;
  for (Eigen::Index k = 0; k < m; ++k)
    if (s[k] < 1e-5 * s[0]) dz_seen[k] = 0;
  w.dx_to_min = w.T * dz_seen;
  zlo.resize(m), zhi.resize(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    double reach = 0;
    for (Eigen::Index i = 0; i < m; ++i)
      reach += std::abs(svd.matrixV()(i, k)) * 0.5 * (hi[i] - lo[i]);
    zhi[k] = s[k] * reach, zlo[k] = -zhi[k];
  }
  return w;
}

// The knots' stopping test: the largest chain torque (N m/kg) by which the linearised step to the
// window's minimum would move any of its free knots. The step is only measured, never taken.
double knot_movement_nm_per_kg(const WindowObjective& o, const Whitening& w) {
  const int n = static_cast<int>(o.base[0].size());
  double worst = 0;
  for (int j = o.first; j <= o.e; ++j) {
    const Interval& iv = o.p->iv[o.run->knots[j]];
    const VecN dm = iv.Pi * (iv.P * w.dx_to_min.segment((j - o.first) * n, n));
    worst = std::max(worst, dm.cwiseAbs().maxCoeff());
  }
  return worst / o.p->mass_kg;
}

unsigned population_of(const FitOptions& opt) {
  return static_cast<unsigned>(std::max(0, opt.cmaes_population));
}

// og_cmaes's cost function: the window's cost at v. An exception (the run stopped) is kept in
// the context and stops the search: none crosses the module's C entry point.
struct CmaesCost {
  WindowObjective* o = nullptr;
  std::exception_ptr thrown;
};

int cmaes_cost(const double* v, unsigned n, void* context, double* cost) {
  auto& c = *static_cast<CmaesCost*>(context);
  try {
    std::vector<double> g;
    *cost = window_objective(std::vector<double>(v, v + n), g, c.o);
    return 0;
  } catch (...) {
    c.thrown = std::current_exception();
    return 1;
  }
}

// Where a CMA-ES search ended: the cost at its best point (as the search evaluated it) and
// whether it stopped on its tolerances before the budget.
struct CmaesEnd {
  double cost = 0;
  bool stopped = false;
};

// CMA-ES (pagmo's, in the og_cmaes module) over one window from x with step sigma0 (the variables'
// units) and a population of `population` (0: CMA-ES's default): x gets its best point. Candidates
// are ranked on whole costs (no early stop).
CmaesEnd cmaes_search(WindowObjective& o, std::vector<double>& x, const std::vector<double>& lo,
                      const std::vector<double>& hi, double sigma0, double xtol, long budget,
                      unsigned long seed, unsigned population, double ftol = 0.0) {
  const CmaesModule& module = cmaes_module();
  if (!module.search) throw std::runtime_error("fit.optimizer cmaes: " + module.why_not);
  o.abort_factor = std::numeric_limits<double>::infinity();
  const unsigned n = static_cast<unsigned>(x.size());
  const unsigned lambda =
      population > 0 ? population : 4 + static_cast<unsigned>(3 * std::log(n));  // the default
  // pagmo's steps are its sigma0 times each variable's box width. Each variable's box is
  // therefore its own, at most kReach steps sigma0 either side of x: the same step in every
  // direction, except the directions whose whole box is narrower.
  constexpr double kReach = 20;
  std::vector<double> cube_lo(x.size()), cube_hi(x.size());
  for (std::size_t c = 0; c < x.size(); ++c)
    cube_lo[c] = std::max(lo[c], x[c] - kReach * sigma0),
    cube_hi[c] = std::min(hi[c], x[c] + kReach * sigma0);
  // CMA-ES's first population: lambda copies of x, evaluated once.
  std::vector<double> g;
  const double fx = window_objective(x, g, &o);
  const unsigned gens = static_cast<unsigned>(std::max<long>(1, budget / lambda - 1));
  // Without ftol one search stopped by xtol; with it, chunks of 10 generations (pagmo's memory
  // carries the adaptation over) until a chunk after the third improves the best cost by less
  // than ftol (rad^2 and (rad/s)^2, as the cost): CMA-ES's first generations may not improve on
  // its start.
  CmaesCost cost{&o, nullptr};
  const og_cmaes_search search{.cost = cmaes_cost,
                               .context = &cost,
                               .n = n,
                               .lo = cube_lo.data(),
                               .hi = cube_hi.data(),
                               .x = x.data(),
                               .x_cost = fx,
                               .population = lambda,
                               .generations = gens,
                               .seed = static_cast<unsigned>(seed),
                               .sigma0 = 0.5 / kReach,
                               .xtol = xtol,
                               .ftol = ftol,
                               .chunk = 10,
                               .min_chunks = 3};
  og_cmaes_end end{};
  const int status = module.search(&search, &end);
  if (status == 1) std::rethrow_exception(cost.thrown);
  if (status != 0) throw std::runtime_error(std::string("fit.optimizer cmaes: ") + end.error);
  return {end.cost, end.stopped != 0};
}

// CMA-ES in whitened coordinates, in rounds: each round takes the Jacobian at the best point so
// far (the window's start in the first) as its change of variables, and its share of the budget.
// The first step is the start's residual norm per variable: with the cost isotropic in z, that is
// the distance to the linearised minimum. x (physical) gets the best point.
bool whitened_cmaes(WindowObjective& o, std::vector<double>& x, const std::vector<double>& lo,
                    const std::vector<double>& hi, const FitOptions& opt, long budget,
                    unsigned long seed) {
  const int rounds = std::max(1, opt.whiten_rounds);
  const long start = o.evaluations;
  // The tolerances of the adaptive search (docs/fit_windows.md says what they were chosen from).
  const double ftol = opt.adaptive_windows ? 1e-10 : 0.0;
  constexpr double kRoundTol = 1e-3;
  // With the knots' test the rounds go on, each with its share of the window's budget, until the
  // linearised step would move no knot by more than the tolerance, or up to the budget's cap.
  const double knot_tol = opt.adaptive_windows ? opt.knot_tol_nm_per_kg : 0.0;
  const long cap = knot_tol > 0 ? static_cast<long>(opt.window_budget_factor * budget) : budget;
  bool done = false;
  for (int r = 0; !done && (knot_tol > 0 || r < rounds); ++r) {
    std::vector<double> zlo, zhi;
    Whitening w = whiten(o, x, lo, hi, zlo, zhi, knot_tol > 0);
    if (knot_tol > 0 && knot_movement_nm_per_kg(o, w) <= knot_tol) {
      done = true;
      break;
    }
    std::vector<double> z(x.size(), 0.0);
    o.whitening = &w;
    const long left = cap - (o.evaluations - start);
    if (left <= 0) break;
    const long share = knot_tol > 0 ? std::min(left, budget / rounds) : left / (rounds - r);
    const double dist = opt.adaptive_windows ? w.step_to_min : std::sqrt(w.start_cost);
    const CmaesEnd end =
        cmaes_search(o, z, zlo, zhi, opt.cmaes_sigma0 * dist / std::sqrt(double(x.size())), 1e-6,
                     share, seed + 7919UL * r, population_of(opt), ftol);
    o.whitening = nullptr;
    w.to_x(z, x);
    const double gain = w.start_cost - end.cost;  // end.cost: the cost at x
    if (knot_tol > 0) {
      // A round that gained (almost) none of the gain the linearisation predicted ends the
      // window: its next rounds start from the same Jacobian at the same point and find nothing
      // either (docs/fit_windows.md, "Rounds that gain nothing").
      if (opt.stall_fraction > 0) done = gain < opt.stall_fraction * w.step_to_min * w.step_to_min;
      continue;
    }
    // A stopped round that gains (almost) nothing has found the window's minimum: re-taking the
    // Jacobian there would not move the search.
    done = end.stopped && (!opt.adaptive_windows || gain <= kRoundTol * w.start_cost);
  }
  return done;
}

struct Shape {
  std::size_t every = 1;  // samples between knots
  int knots = 1;          // knot intervals per window
};

Shape window_shape(const FitOptions& opt, double dt) {
  Shape sh;
  const double per_knot = opt.knot_spacing_s / dt;  // samples
  long every = std::lround(per_knot);
  // The adaptive search rounds its knots no more than 10 % closer than asked: on OpenSim's
  // subject01 stride (101 samples 12.3 ms apart) the nearest whole samples put 0.03 s knots
  // 0.025 s apart, which made 49 windows of 35 variables instead of 33 of 21 and twice the
  // evaluations (docs/fit_windows.md, "Knots rounded to whole samples").
  if (opt.adaptive_windows)
    every = std::max(every, static_cast<long>(std::ceil(0.9 * per_knot - 1e-9)));
  sh.every = std::max<std::size_t>(1, static_cast<std::size_t>(every));
  sh.knots = std::max(1, static_cast<int>(std::lround(opt.window_s / (sh.every * dt))));
  return sh;
}

// The windows' searches over a run: one per kept knot, and with growing first windows one more
// per knot the first window grows by.
int windows_in(const Run& run, int knots, bool grown) {
  const int last = static_cast<int>(run.knots.size()) - 1;
  return std::max(1, last + 1 - knots) + (grown ? std::max(0, std::min(knots, last) - 1) : 0);
}

// A window's search has ended at x (z where whitened): its knots' torques into V, their
// variables into found (the next window's start).
void finish_window(WindowObjective& o, const Whitening& w, std::vector<double>& x, int n,
                   std::vector<std::vector<double>>& found, WindowSearch& out) {
  out.evaluations += o.evaluations;
  if (o.whitening) w.to_x(std::vector<double>(x), x), o.whitening = nullptr;
  o.set(x);
  for (int j = o.first; j <= o.e; ++j)
    found[j].assign(x.begin() + (j - o.first) * n, x.begin() + (j - o.first + 1) * n);
}

// One window's NLopt search from x (in z when whitened, w then set); whether it converged
// before its budget.
bool nlopt_window_search(WindowObjective& o, Whitening& w, std::vector<double>& x,
                         std::vector<double> lo, std::vector<double> hi, const FitOptions& opt,
                         long budget, unsigned long wseed) {
  if (opt.whiten_windows) {
    std::vector<double> zlo, zhi;
    w = whiten(o, x, lo, hi, zlo, zhi);
    lo = zlo, hi = zhi;
    o.whitening = &w;
    x.assign(x.size(), 0.0);
  }
  nlopt::srand(wseed);
  nlopt::opt solver(nlopt_global(opt.global), static_cast<unsigned>(x.size()));
  solver.set_lower_bounds(lo);
  solver.set_upper_bounds(hi);
  solver.set_min_objective(window_objective, &o);
  solver.set_maxeval(static_cast<int>(std::max<long>(1, budget - o.evaluations)));
  solver.set_xtol_abs(opt.whiten_windows ? 1e-6 : 1e-3);  // z (rad, rad/s), or x (rad/s^2)
  if (opt.population > 0) solver.set_population(static_cast<unsigned>(opt.population));
  double f = 0;
  nlopt::result r = nlopt::FAILURE;
  try {
    r = solver.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    r = nlopt::SUCCESS;
  } catch (const nlopt::forced_stop&) {
    throw;
  } catch (const std::runtime_error&) {
    r = nlopt::FAILURE;  // x holds NLopt's best point
  }
  return r > 0 && r != nlopt::MAXEVAL_REACHED;
}

// The search over one run, window by window; V gets its knots' torques.
class RunSearch {
 public:
  RunSearch(const Problem& p, const Run& run, const FitOptions& opt, long budget, long windows,
            unsigned long& window_index, const RunControl& control, std::vector<VecN>& V,
            WindowSearch& out)
      : p_(p),
        run_(run),
        opt_(opt),
        kt_(knot_times(p, run)),
        n_(static_cast<int>(p.iv[run.knots[0]].P.rows())),
        budget_(budget),
        windows_(windows),
        window_index_(window_index),
        control_(control),
        V_(V),
        out_(out),
        found_(run.knots.size()) {
    V_.assign(run.knots.size(), VecN::Zero(n_));
  }

  // The run's first window (i = 0, its first knot free too) grows a knot interval at a time up to
  // its full length, each from the last (adaptive windows; else it starts at full length); then
  // the receding horizon moves on one knot per window, to the run's last knot.
  void all(int knots) {
    const int last = static_cast<int>(run_.knots.size()) - 1;
    const int full = std::min(knots, last);
    for (int e = opt_.adaptive_windows ? std::min(1, last) : full; e <= full; ++e) window(0, e);
    for (int i = 1; full < last; ++i) {
      const int e = std::min(i + knots, last);
      window(i, e);
      if (e == last) break;
    }
  }

 private:
  // The window from knot i (its measured state) to knot e: searches its free knots and keeps them
  // in V and found.
  void window(int i, int e) {
    WindowObjective o;
    o.p = &p_, o.run = &run_, o.kt = &kt_, o.i = i, o.V = &V_, o.s = &s_, o.control = &control_;
    o.first = i == 0 ? 0 : i + 1;
    o.e = e;
    o.abort_factor = opt_.abort_factor;
    std::vector<double> x, lo, hi;
    for (int j = o.first; j <= o.e; ++j) {
      const Interval& iv = p_.iv[run_.knots[j]];
      o.base.push_back(opt_.zero_start ? VecN(VecN::Zero(n_)) : iv.M_comp.at0);
      // A knot not yet searched starts where the knot before it ended (its offset from gravity
      // compensation), not at gravity compensation itself.
      const std::vector<double>* from = !found_[j].empty() ? &found_[j]
                                        : opt_.adaptive_windows && j > 0 && !found_[j - 1].empty()
                                            ? &found_[j - 1]
                                            : nullptr;
      for (int c = 0; c < n_; ++c) {
        const double centre = from ? (*from)[c] : 0.0;
        x.push_back(centre);
        lo.push_back(centre - opt_.global_bound_rad_s2);
        hi.push_back(centre + opt_.global_bound_rad_s2);
      }
    }
    const unsigned long wseed = static_cast<unsigned long>(opt_.seed) * 1000003UL + window_index_++;
    Whitening w;
    const bool done =
        opt_.global != GlobalAlgorithm::kCmaes
            ? nlopt_window_search(o, w, x, lo, hi, opt_, budget_, wseed)
        : opt_.whiten_windows
            ? whitened_cmaes(o, x, lo, hi, opt_, budget_, wseed)
            : cmaes_search(o, x, lo, hi, opt_.cmaes_sigma0 * 0.3 * opt_.global_bound_rad_s2, 1e-3,
                           budget_, wseed, population_of(opt_))
                  .stopped;
    out_.converged = out_.converged && done;
    finish_window(o, w, x, n_, found_, out_);
    // Progress by windows searched (the per-sample stage after it reports the last tenth).
    if (control_.progress)
      control_.progress(0.9 * static_cast<double>(window_index_) / static_cast<double>(windows_),
                        o.best);
  }

  const Problem& p_;
  const Run& run_;
  const FitOptions& opt_;
  const std::vector<double> kt_;
  const int n_;
  const long budget_, windows_;
  unsigned long& window_index_;
  const RunControl& control_;
  std::vector<VecN>& V_;
  WindowSearch& out_;
  std::vector<std::vector<double>> found_;  // each knot's variables, once searched
  ChainState s_;
};

}  // namespace

bool cmaes_available() { return cmaes_module().search != nullptr; }

std::string cmaes_unavailable_reason() { return cmaes_module().why_not; }

FitOptions with_window_cmaes(FitOptions o) {
  o.global = GlobalAlgorithm::kCmaes;
  o.search_in_windows = true;
  o.whiten_windows = true;
  o.adaptive_windows = true;
  // Knots every 0.03 s over 0.12 s windows (4 knot intervals): a Hermite curve through knots
  // 0.04 s apart leaves inverse dynamics between them by more than the tracking tolerates, and
  // the search's minimum then leaves it in the directions the tracking sees least (the ankle next
  // to the pivot); denser knots over a shorter window keep the variables per window as few
  // (docs/fit_windows.md, "Knots 0.03 s apart over 0.12 s windows").
  o.knot_spacing_s = 0.03;
  o.window_s = 0.12;
  // A window's rounds end once the linearised step to its minimum would move no knot by more than
  // 0.01 N m/kg, up to 3x its share of the budget: the 0.1 % gain stopped short on the weakly
  // seen windows, where 5 seeds then differed by up to 0.6 N m/kg. 0.01 is a fifth of the seeds'
  // 0.05: 5 seeds on every recording with plates agree to 0.018 with it, 0.009 with 0.005, which
  // costs 12 % more evaluations (docs/fit_windows.md, "The knots' stopping test", "at 0.01").
  o.knot_tol_nm_per_kg = 0.01;
  o.window_budget_factor = 3;
  // ...or once a round gains under 1 % of the gain its linearisation predicted: where the
  // simulation does not follow the linearised step, later rounds repeat the same point.
  o.stall_fraction = 0.01;
  // The search's own RK4 step at most 5 ms (equal steps per sample interval), CMA-ES's population
  // kept (14): its simulations only rank candidates, the reported moments and tracking come from
  // the per-sample intervals at step_s. A 10 ms step with a population of 8 put the Plug-in Gait
  // trial's right ankle 0.21 N m/kg off and its seeds 1.2 apart; 5 ms keeps both lines
  // (docs/fit_windows.md, "The 5 ms search step with the knots' test").
  o.window_step_s = 0.005;
  return o;
}

nlopt::algorithm nlopt_global(GlobalAlgorithm g) {
  switch (g) {
    case GlobalAlgorithm::kEsch:
      return nlopt::GN_ESCH;
    case GlobalAlgorithm::kIsres:
      return nlopt::GN_ISRES;
    case GlobalAlgorithm::kCmaes:  // pagmo's, in the window search only

    case GlobalAlgorithm::kCrs2Lm:
      break;
  }
  return nlopt::GN_CRS2_LM;
}

WindowSearch search_moments_in_windows(const Model& model, const GaitEvents& events,
                                       const KinematicSource& kin, const std::vector<double>& times,
                                       const FitOptions& opt, const RunControl& control) {
  const Problem p = prepare_problem(model, events, kin, times, opt);
  const std::size_t count = times.size();
  // The cycle's last sample is its first again: it takes the first's torques on the same chain.
  const bool wraps = count > 2 &&
                     std::abs(times.back() - times.front() - events.stride_time_s) < 1e-9 &&
                     same_chain(p.iv.front(), p.iv.back());
  const Shape sh = window_shape(opt, p.dt);
  const std::vector<Run> runs = runs_of(p, wraps ? count - 1 : count, sh.every,
                                        opt.adaptive_windows && opt.knot_tol_nm_per_kg > 0);
  long windows = 0;
  for (const Run& r : runs) windows += windows_in(r, sh.knots, opt.adaptive_windows);
  const long budget = std::max<long>(1, opt.max_evaluations / windows);
  WindowSearch out;
  out.start.resize(count);
  for (const Interval& iv : p.iv) out.chain.push_back(iv.fwd.setup.chain);
  unsigned long window_index = 0;
  for (const Run& run : runs) {
    std::vector<VecN> V;
    RunSearch(p, run, opt, budget, windows, window_index, control, V, out).all(sh.knots);
    const std::vector<double> kt = knot_times(p, run);
    const int last = static_cast<int>(kt.size()) - 1;
    const double h = 1e-3 * p.dt;  // the rate by central differences, one-sided at the ends
    for (std::size_t k = run.knots.front(); k <= run.last; ++k) {
      const double t0 = std::max(kt.front(), p.t[k] - h), t1 = std::min(kt.back(), p.t[k] + h);
      out.start[k].at0 = hermite(kt, V, 0, last, p.t[k]);
      out.start[k].slope =
          t1 > t0 ? VecN((hermite(kt, V, 0, last, t1) - hermite(kt, V, 0, last, t0)) / (t1 - t0))
                  : VecN(VecN::Zero(V[0].size()));
    }
  }
  if (wraps) out.start.back() = out.start.front();
  return out;
}

WindowIdentifiability window_identifiability(const Model& model, const GaitEvents& events,
                                             const KinematicSource& kin,
                                             const std::vector<double>& times,
                                             const FitOptions& opt, std::size_t first, int knots) {
  const Problem p = prepare_problem(model, events, kin, times, opt);
  const Shape sh = window_shape(opt, p.dt);
  WindowIdentifiability w;
  w.knots = knots;
  for (const Run& run : runs_of(p, times.size(), sh.every)) {
    const auto it = std::find(run.knots.begin(), run.knots.end(), first);
    if (it == run.knots.end()) continue;
    const int i = static_cast<int>(it - run.knots.begin());
    const int e = std::min(i + knots, static_cast<int>(run.knots.size()) - 1);
    if (e == i) break;
    const std::vector<double> kt = knot_times(p, run);
    std::vector<VecN> V;
    for (std::size_t k : run.knots) V.push_back(p.iv[k].M0.at0);  // at inverse dynamics
    ChainState s;
    const auto angles_deg = [&]() {
      std::vector<double> r;
      window_residuals(p, run, kt, i, e, V, s, [&](double v) {
        r.push_back(v);
        return true;
      });
      Eigen::VectorXd a(static_cast<Eigen::Index>(r.size() / 2));
      for (Eigen::Index k = 0; k < a.size(); ++k) a[k] = r[2 * k] * 180.0 / 3.14159265358979323846;
      return a;
    };
    const Eigen::VectorXd r0 = angles_deg();
    const int n = static_cast<int>(V[0].size());
    Eigen::MatrixXd J(r0.size(), (e - i) * n);
    for (int j = i + 1; j <= e; ++j)
      for (int c = 0; c < n; ++c) {
        V[j][c] += 1.0;  // N m; the residuals are linear in the torques to far better than this
        J.col((j - i - 1) * n + c) = angles_deg() - r0;
        V[j][c] -= 1.0;
      }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
    const Eigen::VectorXd sv = svd.singularValues();
    w.singular_values_deg_per_nm.assign(sv.data(), sv.data() + sv.size());
    w.window_s = p.t[run.knots[e]] - p.t[run.knots[i]];
    // (J^T J)^-1 = V S^-2 V^T: the kept knot's variance with the others refitted, per component.
    const Eigen::MatrixXd cov =
        svd.matrixV() * sv.cwiseInverse().cwiseAbs2().asDiagonal() * svd.matrixV().transpose();
    w.kept_knot_deg_per_nm = std::numeric_limits<double>::infinity();
    for (int c = 0; c < n; ++c)
      w.kept_knot_deg_per_nm = std::min(w.kept_knot_deg_per_nm, 1.0 / std::sqrt(cov(c, c)));
    break;
  }
  return w;
}

}  // namespace og
