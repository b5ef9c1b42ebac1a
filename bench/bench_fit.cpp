// The moment fit on Winter's default gait (paper subject 1.65 m / 65 kg): for every method and
// optimiser, wall time (median and spread of repeated runs), evaluations, tracking RMS, and the
// fitted moments' RMS difference from inverse dynamics over single support; for the evolutionary
// search, the seed-to-seed spread over 5 seeds. `bench_fit windows` instead: the identifiability
// of the search's windows as they grow (docs/fit.md). JSON on stdout.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/default_gait.hpp"
#include "core/moment_fit.hpp"
#include "core/window_fit.hpp"

namespace {

using namespace og;

struct Case {
  std::string name;
  FitOptions opt;
  int seeds = 1;
  bool serial = false;  // the window search runs on one thread: timed once per seed, one thread
};

struct Gait {
  Body body = scale_body(1.65, 65.0);
  api::DefaultStride d = api::default_stride_for(1.65);
  GaitKinematics kin{d.angles, d.events, 6.0};
  std::vector<double> times;
  Gait() {
    for (int k = 0; k < 101; ++k) times.push_back(d.events.stride_time_s * k / 100);
  }
  bool single_support(std::size_t k) const {
    return phase_at(phases(d.events), times[k]).kind == PhaseKind::kSingleSupport;
  }
};

// Identifiability of windows from a knot in the middle of the right single support.
nlohmann::json windows(const Gait& g) {
  nlohmann::json out = nlohmann::json::array();
  const Model model = make_model(g.body, Preset::kFoot7);
  const auto id = inverse_dynamics(model, g.kin, g.times, {});
  const double mid = 0.5 * (g.d.events.toe_off_l_s + g.d.events.heel_strike_l_s);
  // The longest stretch on one chain (root, pivot, loop) in single support: its first sample.
  std::size_t first = 0, best = 0;
  for (std::size_t k = 0, start = 0; k < id.size(); ++k) {
    const auto same = [&](std::size_t a, std::size_t b) {
      return id[a].root == id[b].root && id[a].pivot == id[b].pivot &&
             id[a].loop_closed == id[b].loop_closed;
    };
    if (k > 0 && !same(k - 1, k)) start = k;
    if (g.single_support(k) && k - start + 1 > best) best = k - start + 1, first = start;
  }
  FitOptions opt;
  opt.support = &id;
  for (int knots = 1; knots <= 9; ++knots) {
    const WindowIdentifiability w = window_identifiability(
        model, g.d.events, [&](double t) { return g.kin.at(t); }, g.times, opt, first, knots);
    if (w.singular_values_deg_per_nm.empty()) break;
    const auto& sv = w.singular_values_deg_per_nm;
    out.push_back({{"knot_intervals", knots},
                   {"window_s", w.window_s},
                   {"largest_singular_value_deg_per_nm", sv.front()},
                   {"smallest_singular_value_deg_per_nm", sv.back()},
                   {"condition_number", sv.front() / sv.back()},
                   {"kept_knot_deg_per_nm", w.kept_knot_deg_per_nm}});
    std::cerr << out.back().dump() << "\n";
  }
  return {{"benchmark", "window identifiability, right single support, foot7"},
          {"phase_start_s", g.times[first]},
          {"single_support_mid_s", mid},
          {"knot_spacing_s", opt.knot_spacing_s},
          {"results", out}};
}

// BENCH_FIT_PROFILE: per sample, the seeds' largest spread and seed 1's largest difference from
// inverse dynamics (N m/kg, over the joints), to stderr: where the seeds disagree.
void print_profile(const Gait& g, const std::vector<InverseDynamicsSample>& id, const FitResult& r,
                   const std::vector<FitResult>& by_seed) {
  if (by_seed.size() < 2) return;
  std::cerr << "PROFILE";
  for (std::size_t k = 0; k < g.times.size(); ++k) {
    double w = 0, e = 0;
    for (int j = 0; j < kJointCount; ++j) {
      double lo = 1e300, hi = -1e300;
      for (const auto& s : by_seed)
        lo = std::min(lo, s.samples[k].moment_nm[j]), hi = std::max(hi, s.samples[k].moment_nm[j]);
      w = std::max(w, (hi - lo) / 65.0);
      e = std::max(e, std::abs(r.samples[k].moment_nm[j] - id[k].moment_nm[j]) / 65.0);
    }
    std::cerr << " " << k << ":" << w << "/" << e;
  }
  std::cerr << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  const Gait g;
  if (argc > 1 && std::strcmp(argv[1], "windows") == 0) {
    std::cout << windows(g).dump(1) << "\n";
    return 0;
  }
  const int runs = argc > 1 ? std::atoi(argv[1]) : 5;
  const std::string only = argc > 2 ? argv[2] : "";

  std::vector<Case> cases;
  const auto add = [&](std::string name, FitMethod m, int seeds, auto&& tweak) {
    FitOptions o;
    o.method = m;
    tweak(o);
    if (only.empty() || name.find(only) != std::string::npos)
      cases.push_back({std::move(name), o, seeds});
  };
  add("local_slsqp", FitMethod::kLocal, 1, [](FitOptions& o) { o.local = LocalAlgorithm::kSlsqp; });
  add("local_gauss_newton", FitMethod::kLocal, 1,
      [](FitOptions& o) { o.local = LocalAlgorithm::kGaussNewton; });
  add("local_gauss_newton_zero_start", FitMethod::kLocal, 1,
      [](FitOptions& o) { o.zero_start = true; });
  add("local_bobyqa", FitMethod::kLocal, 1,
      [](FitOptions& o) { o.local = LocalAlgorithm::kBobyqa; });
  add("hybrid", FitMethod::kHybrid, 5, [](FitOptions&) {});
  add("hybrid_zero_start", FitMethod::kHybrid, 5, [](FitOptions& o) { o.zero_start = true; });
  for (auto [name, alg] : {std::pair{"ga_crs2_lm", GlobalAlgorithm::kCrs2Lm},
                           std::pair{"ga_esch", GlobalAlgorithm::kEsch},
                           std::pair{"ga_isres", GlobalAlgorithm::kIsres}})
    add(name, FitMethod::kGa, 5, [alg](FitOptions& o) { o.global = alg; });
  const std::size_t first_window_case = cases.size();
  add("ga_windows_esch", FitMethod::kGa, 5, [](FitOptions& o) { o.search_in_windows = true; });
  // Windows of 0.2 s, the length from which the tracking determines the kept knot (windows()).
  for (auto [name, alg] : {std::pair{"ga_windows_0.2s_crs2_lm", GlobalAlgorithm::kCrs2Lm},
                           std::pair{"ga_windows_0.2s_esch", GlobalAlgorithm::kEsch},
                           std::pair{"ga_windows_0.2s_isres", GlobalAlgorithm::kIsres}})
    add(name, FitMethod::kGa, 5, [alg](FitOptions& o) {
      o.search_in_windows = true;
      o.window_s = 0.2;
      o.global = alg;
    });
  // The same windows searched in whitened coordinates (window_fit.cpp, Whitening).
  for (auto [name, alg] : {std::pair{"ga_windows_whitened_crs2_lm", GlobalAlgorithm::kCrs2Lm},
                           std::pair{"ga_windows_whitened_esch", GlobalAlgorithm::kEsch},
                           std::pair{"ga_windows_whitened_isres", GlobalAlgorithm::kIsres},
                           std::pair{"ga_windows_whitened_cmaes", GlobalAlgorithm::kCmaes}})
    add(name, FitMethod::kGa, 5, [alg](FitOptions& o) {
      o.search_in_windows = true;
      o.whiten_windows = true;
      o.window_s = 0.2;
      o.global = alg;
    });
  // ga's search where pagmo is built (core/window_fit.cpp, with_window_cmaes): the same, with the
  // first windows grown, new knots started from the knot before and tolerance stops.
  add("ga_windows_whitened_cmaes_adaptive", FitMethod::kGa, 5,
      [](FitOptions& o) { o = with_window_cmaes(o); });
  // The search in RK4 steps of 10 ms with a CMA-ES population of 8: under 2 s of CPU, not kept
  // (docs/fit_windows.md, "A coarser step inside the search").
  add("ga_windows_10ms_pop8_whitened_cmaes_adaptive", FitMethod::kGa, 5, [](FitOptions& o) {
    o = with_window_cmaes(o);
    o.window_step_s = 0.01;
    o.cmaes_population = 8;
  });
  add("hybrid_windows_zero_start", FitMethod::kHybrid, 1, [](FitOptions& o) {
    o.search_in_windows = true;
    o.zero_start = true;
  });
  for (std::size_t i = first_window_case; i < cases.size(); ++i) cases[i].serial = true;
  // Overrides for trying budgets and shapes without a rebuild (the tables use the defaults).
  for (auto& c : cases) {
    if (const char* v = std::getenv("BENCH_FIT_MAXEV")) c.opt.max_evaluations = std::atol(v);
    if (const char* v = std::getenv("BENCH_FIT_SEEDS")) c.seeds = std::atoi(v);
    if (const char* v = std::getenv("BENCH_FIT_WINDOW_S")) c.opt.window_s = std::atof(v);
    if (const char* v = std::getenv("BENCH_FIT_KNOT_S")) c.opt.knot_spacing_s = std::atof(v);
    if (const char* v = std::getenv("BENCH_FIT_POPULATION")) c.opt.population = std::atoi(v);
    if (const char* v = std::getenv("BENCH_FIT_SIGMA0")) c.opt.cmaes_sigma0 = std::atof(v);
    if (const char* v = std::getenv("BENCH_FIT_ROUNDS")) c.opt.whiten_rounds = std::atoi(v);
    if (const char* v = std::getenv("BENCH_FIT_WINDOW_STEP_S")) c.opt.window_step_s = std::atof(v);
    if (const char* v = std::getenv("BENCH_FIT_STALL")) c.opt.stall_fraction = std::atof(v);
  }

  nlohmann::json out = nlohmann::json::array();
  for (const auto& preset : {Preset::kFoot7, Preset::kPaper6}) {
    const Model model = make_model(g.body, preset);
    const auto id = inverse_dynamics(model, g.kin, g.times, {});
    // The reference answer: local from inverse dynamics (the default fit), one thread.
    FitOptions ref_opt;
    ref_opt.support = &id;
    const FitResult ref =
        fit_moments(model, g.d.events, [&](double t) { return g.kin.at(t); }, g.times, ref_opt, {});
    for (const auto& c : cases) {
      for (int threads : {1, 2}) {
        if (threads == 2 && c.serial) continue;
        RunControl control;
        control.threads = threads;
        std::vector<double> ms;
        std::vector<FitResult> by_seed;
        for (int seed = 1; seed <= c.seeds; ++seed) {
          FitOptions o = c.opt;
          o.seed = static_cast<unsigned>(seed);
          o.support = &id;
          for (int i = 0; i < (seed == 1 && !c.serial ? runs : 1); ++i) {
            FitResult r = fit_moments(
                model, g.d.events, [&](double t) { return g.kin.at(t); }, g.times, o, control);
            ms.push_back(r.wall_time_ms);
            if (i == 0) by_seed.push_back(std::move(r));
          }
        }
        std::sort(ms.begin(), ms.end());
        const FitResult& r = by_seed.front();
        double sq = 0, spread = 0, worst_vs_local = 0;
        int n = 0, spread_sample = -1, spread_joint = -1;
        for (std::size_t k = 0; k < g.times.size(); ++k)
          for (int j = 0; j < kJointCount; ++j)
            worst_vs_local =
                std::max(worst_vs_local,
                         std::abs(r.samples[k].moment_nm[j] - ref.samples[k].moment_nm[j]) / 65.0);
        for (std::size_t k = 0; k < g.times.size(); ++k) {
          if (!g.single_support(k)) continue;
          for (int j = 0; j < kJointCount; ++j) {
            sq += std::pow((r.samples[k].moment_nm[j] - id[k].moment_nm[j]) / 65.0, 2);
            ++n;
            double lo = 1e300, hi = -1e300;
            for (const auto& s : by_seed)
              lo = std::min(lo, s.samples[k].moment_nm[j]),
              hi = std::max(hi, s.samples[k].moment_nm[j]);
            if ((hi - lo) / 65.0 > spread)
              spread = (hi - lo) / 65.0, spread_sample = static_cast<int>(k), spread_joint = j;
          }
        }
        if (std::getenv("BENCH_FIT_PROFILE")) print_profile(g, id, r, by_seed);
        out.push_back({{"model", preset == Preset::kFoot7 ? "foot7" : "paper6"},
                       {"method", c.name},
                       {"threads", threads},
                       {"runs", static_cast<int>(ms.size())},
                       {"seeds", c.seeds},
                       {"median_ms", ms[ms.size() / 2]},
                       {"min_ms", ms.front()},
                       {"max_ms", ms.back()},
                       {"evaluations", r.evaluations},
                       {"converged", r.converged},
                       {"rms_angle_deg", r.rms_angle_deg},
                       {"rms_velocity_deg_s", r.rms_velocity_deg_s},
                       {"single_support_moment_rms_vs_id_nm_per_kg", std::sqrt(sq / n)},
                       {"seed_spread_max_nm_per_kg", spread},
                       {"seed_spread_max_at_sample", spread_sample},
                       {"seed_spread_max_at_joint", spread_joint},
                       {"worst_vs_local_from_id_nm_per_kg", worst_vs_local},
                       {"max_constraint_drift_m", r.max_constraint_drift_m}});
        std::cerr << out.back().dump() << "\n";
      }
    }
  }
  std::cout << nlohmann::json({{"benchmark", "moment fit, Winter default gait, 1.65 m / 65 kg"},
                               {"results", out}})
                   .dump(1)
            << "\n";
}
