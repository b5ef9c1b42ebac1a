// The moment fit on Winter's default gait (paper subject 1.65 m / 65 kg): for every method and
// optimiser, wall time (median and spread of repeated runs), evaluations, tracking RMS, and the
// fitted moments' RMS difference from inverse dynamics over single support. JSON on stdout.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/default_gait.hpp"
#include "core/moment_fit.hpp"

namespace {

using namespace og;

struct Case {
  std::string name;
  FitOptions opt;
};

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 5;
  const Body body = scale_body(1.65, 65.0);
  const api::DefaultStride d = api::default_stride_for(1.65);
  const GaitKinematics kin(d.angles, d.events, 6.0);
  std::vector<double> times;
  for (int k = 0; k < 101; ++k) times.push_back(d.events.stride_time_s * k / 100);
  const auto ph = phases(d.events);

  std::vector<Case> cases;
  const auto add = [&](std::string name, FitMethod m, auto&& tweak) {
    FitOptions o;
    o.method = m;
    tweak(o);
    cases.push_back({std::move(name), o});
  };
  add("local_slsqp", FitMethod::kLocal, [](FitOptions& o) { o.local = LocalAlgorithm::kSlsqp; });
  add("local_gauss_newton", FitMethod::kLocal,
      [](FitOptions& o) { o.local = LocalAlgorithm::kGaussNewton; });
  add("local_bobyqa", FitMethod::kLocal, [](FitOptions& o) { o.local = LocalAlgorithm::kBobyqa; });
  add("local_bobyqa_step5ms", FitMethod::kLocal, [](FitOptions& o) {
    o.local = LocalAlgorithm::kBobyqa;
    o.step_s = 0.005;
  });
  add("hybrid", FitMethod::kHybrid, [](FitOptions& o) { o.max_evaluations = 20000; });
  for (auto [name, alg] : {std::pair{"ga_crs2_lm", GlobalAlgorithm::kCrs2Lm},
                           std::pair{"ga_esch", GlobalAlgorithm::kEsch},
                           std::pair{"ga_isres", GlobalAlgorithm::kIsres}})
    add(name, FitMethod::kGa, [alg](FitOptions& o) { o.global = alg; });

  nlohmann::json out = nlohmann::json::array();
  for (const auto& preset : {Preset::kFoot7, Preset::kPaper6}) {
    const Model model = make_model(body, preset);
    const auto id = inverse_dynamics(model, kin, times, {});
    for (const auto& c : cases) {
      for (int threads : {1, 2}) {
        RunControl control;
        control.threads = threads;
        std::vector<double> ms;
        FitResult r;
        for (int i = 0; i < runs; ++i) {
          r = fit_moments(
              model, d.events, [&](double t) { return kin.at(t); }, times, c.opt, control);
          ms.push_back(r.wall_time_ms);
        }
        std::sort(ms.begin(), ms.end());
        double sq = 0;
        int n = 0;
        for (std::size_t k = 0; k < times.size(); ++k) {
          if (phase_at(ph, times[k]).kind != PhaseKind::kSingleSupport) continue;
          for (int j = 0; j < kJointCount; ++j) {
            sq += std::pow((r.samples[k].moment_nm[j] - id[k].moment_nm[j]) / 65.0, 2);
            ++n;
          }
        }
        out.push_back({{"model", preset == Preset::kFoot7 ? "foot7" : "paper6"},
                       {"method", c.name},
                       {"threads", threads},
                       {"runs", runs},
                       {"median_ms", ms[ms.size() / 2]},
                       {"min_ms", ms.front()},
                       {"max_ms", ms.back()},
                       {"evaluations", r.evaluations},
                       {"converged", r.converged},
                       {"rms_angle_deg", r.rms_angle_deg},
                       {"rms_velocity_deg_s", r.rms_velocity_deg_s},
                       {"single_support_moment_rms_vs_id_nm_per_kg", std::sqrt(sq / n)},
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
