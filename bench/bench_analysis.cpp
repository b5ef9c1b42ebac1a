// Times the whole default analysis (paper subject, Winter gait) and its stiffness study, one
// thread, and prints JSON (median, p95 and min of repeated runs).
#include <algorithm>
#include <chrono>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/default_gait.hpp"
#include "analysis/moment_uncertainty.hpp"
#include "analysis/pipeline.hpp"
#include "api/request_json.hpp"
#include "api/response_json.hpp"
#include "core/stiffness.hpp"

namespace {

nlohmann::json time_it(int runs, const std::function<void()>& f) {
  f();  // warm-up (one-off tables)
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return {{"runs", runs},
          {"median_ms", ms[ms.size() / 2]},
          {"p95_ms", ms[ms.size() * 95 / 100]},
          {"min_ms", ms.front()}};
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 50;
  nlohmann::json out = nlohmann::json::object();
  for (const char* model : {"foot7", "paper6"}) {
    for (const char* method : {"local", "none"}) {
      const nlohmann::json req = {{"subject", {{"height_m", 1.65}, {"mass_kg", 65.0}}},
                                  {"options", {{"model", model}, {"fit", {{"method", method}}}}}};
      out[std::string(model) + "_fit_" + method] = time_it(runs, [&] {
        const auto r = og::api::to_json(og::api::analyze(og::api::parse_request(req)));
        if (r.empty()) std::abort();
      });
    }
  }
  // The stiffness study alone, on the default analysis's inverse dynamics.
  const og::api::DefaultStride d = og::api::default_stride_for(1.65);
  const og::GaitKinematics kin(d.angles, d.events, 6.0);
  std::vector<double> times;
  for (int k = 0; k < 101; ++k) times.push_back(d.events.stride_time_s * k / 100);
  const og::Model model = og::make_model(og::scale_body(1.65, 65.0), og::Preset::kFoot7);
  const auto id = og::inverse_dynamics(model, kin, times, {});
  og::StiffnessOptions bilateral, dorsiflexion, optimise;
  dorsiflexion.element.engagement = og::Engagement::kPositiveOnly;
  optimise.optimise_rest_angle = true;
  out["stiffness_study_bilateral"] = time_it(runs * 4, [&] { og::stiffness_study(id, bilateral); });
  // The study with its map and the interval from the moments' uncertainty, as the analysis runs it.
  const og::api::MomentProvenance provenance{og::Preset::kFoot7, d.events, times, {}};
  const auto patterns = og::api::moment_error_patterns_nm(provenance, 65.0);
  out["stiffness_study_with_interval"] = time_it(runs * 4, [&] {
    const auto st = og::stiffness_study(id, bilateral);
    og::k_star_spread(id, bilateral, st.rest_angle_rad, patterns);
  });
  out["stiffness_study_dorsiflexion"] =
      time_it(runs * 4, [&] { og::stiffness_study(id, dorsiflexion); });
  out["stiffness_study_rest_angle_optimised"] =
      time_it(runs, [&] { og::stiffness_study(id, optimise); });
  std::cout << nlohmann::json({{"benchmark",
                                "default analysis (Winter gait, 1.65 m / 65 kg): parse, "
                                "inverse dynamics, fit, stiffness, JSON; one thread"},
                               {"results", out}})
                   .dump(1)
            << "\n";
}
