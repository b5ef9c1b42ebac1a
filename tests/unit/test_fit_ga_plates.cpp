// The evolutionary fit alone (ga: the whitened CMA-ES window search) on every recording with
// plates that the project holds: the FitMeasuredGrf recordings (Winter's Appendix A and the child,
// each plate alone and both, on both models; Winter's OpenSim pair; OpenSim's subject01; the
// Plug-in Gait trial) and the corpus's strides with plates. Per leg, the single-support RMS of
// fitted minus inverse-dynamics moments (N m/kg) against the issue's 0.1.
//
// About 10-25 s per recording and seed on one core, so the whole is disabled in the suite (Winter's
// Appendix A stride, and 3 seeds of the Plug-in Gait trial, run in it, below); it writes
// docs/fit_windows.md's "ga on the recordings with plates" table:
//   build/bin/unit_tests --gtest_also_run_disabled_tests --gtest_filter='FitGaPlates.*'
// (OG_GA_SEEDS=N runs seeds 1..N, default 1, and then checks their spread; OG_GA_ONLY=TEXT only
// recordings whose name has it, or one of its '|'-separated parts; OG_GA_KNOT_S, OG_GA_WINDOW_S and
// OG_GA_STEP_S: the windows' knot spacing and length and the search's RK4 step, s; OG_GA_KNOT_TOL,
// OG_GA_BUDGET_FACTOR, OG_GA_STALL: the knots' test, its budget cap and the stalled-round fraction;
// OG_GA_POPULATION: CMA-ES's population; none of which the API exposes).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "analysis/pipeline.hpp"
#include "api/request_json.hpp"
#include "recording_request.hpp"
#include "request_helpers.hpp"

namespace {

using nlohmann::json;
using og::api::AnalysisResult;

constexpr double kBoundNmPerKg = 0.1;  // issue 29: ga's single-support moments vs ID

// Per leg [right, left], per joint [ankle, knee, hip]: RMS over that leg's single support.
using LegRms = std::array<std::array<double, 3>, 2>;

LegRms single_support_rms(const AnalysisResult& r) {
  LegRms out{};
  if (!r.fit) return out;
  for (const auto& ph : r.phases) {
    if (ph.kind != og::PhaseKind::kSingleSupport) continue;
    const int side = ph.leading == og::Side::kRight ? 0 : 1;
    for (int j = 0; j < 3; ++j) {
      double sq = 0;
      int n = 0;
      for (std::size_t k = 0; k < r.time_s.size(); ++k) {
        const double pct = r.percent_gait_cycle[k];
        if (pct < ph.start_pct || pct > ph.end_pct) continue;
        const int joint = 3 * side + j;
        const double d = (r.fit->samples[k].moment_nm[joint] - r.moments_nm[joint][k]);
        sq += d * d / (r.body_mass_kg * r.body_mass_kg), ++n;
      }
      out[side][j] = n ? std::sqrt(sq / n) : 0.0;
    }
  }
  return out;
}

// The seeds' largest disagreement, N m/kg: over the samples in single support (either leg's) and
// all six joints, the largest max - min of the fitted moments across the seeds' results.
bool in_single_support(const AnalysisResult& r, std::size_t k) {
  for (const auto& ph : r.phases)
    if (ph.kind == og::PhaseKind::kSingleSupport && r.percent_gait_cycle[k] >= ph.start_pct &&
        r.percent_gait_cycle[k] <= ph.end_pct)
      return true;
  return false;
}

struct Spread {
  double nm_per_kg = 0;  // the largest max - min
  std::size_t sample = 0;
  std::size_t joint = 0;
};
Spread seed_spread(const std::vector<AnalysisResult>& by_seed) {
  Spread spread;
  const AnalysisResult& r = by_seed.front();
  for (std::size_t k = 0; k < r.time_s.size(); ++k) {
    if (!in_single_support(r, k)) continue;
    for (std::size_t j = 0; j < r.fit->samples[k].moment_nm.size(); ++j) {
      double lo = 1e300, hi = -1e300;
      for (const auto& s : by_seed)
        lo = std::min(lo, s.fit->samples[k].moment_nm[j]),
        hi = std::max(hi, s.fit->samples[k].moment_nm[j]);
      if ((hi - lo) / r.body_mass_kg > spread.nm_per_kg)
        spread = {(hi - lo) / r.body_mass_kg, k, j};
    }
  }
  return spread;
}

// The seeds' disagreement as an RMS, N m/kg: over pairs of seeds and joints, the largest RMS over
// the single-support samples of the pair's difference.
double seed_rms_difference(const std::vector<AnalysisResult>& by_seed) {
  const AnalysisResult& r = by_seed.front();
  double worst = 0;
  for (std::size_t j = 0; j < r.fit->samples[0].moment_nm.size(); ++j)
    for (std::size_t a = 0; a < by_seed.size(); ++a)
      for (std::size_t b = a + 1; b < by_seed.size(); ++b) {
        double sq = 0;
        int n = 0;
        for (std::size_t k = 0; k < r.time_s.size(); ++k) {
          if (!in_single_support(r, k)) continue;
          const double d =
              by_seed[a].fit->samples[k].moment_nm[j] - by_seed[b].fit->samples[k].moment_nm[j];
          sq += d * d, ++n;
        }
        if (n) worst = std::max(worst, std::sqrt(sq / n) / r.body_mass_kg);
      }
  return worst;
}

// With OG_GA_PROFILE set: each single-support sample's largest spread over the joints.
void print_profile(const std::vector<AnalysisResult>& by_seed) {
  if (!std::getenv("OG_GA_PROFILE")) return;
  const AnalysisResult& r = by_seed.front();
  for (std::size_t k = 0; k < r.time_s.size(); ++k) {
    if (!in_single_support(r, k)) continue;
    std::printf("  sample %zu (%.1f %%):", k, r.percent_gait_cycle[k]);
    for (std::size_t j = 0; j < r.fit->samples[k].moment_nm.size(); ++j) {
      double lo = 1e300, hi = -1e300;
      for (const auto& s : by_seed)
        lo = std::min(lo, s.fit->samples[k].moment_nm[j]),
        hi = std::max(hi, s.fit->samples[k].moment_nm[j]);
      std::printf(" %.3f", (hi - lo) / r.body_mass_kg);
    }
    std::printf("\n");
  }
}

// With more than one seed: "ga-plates NAME seeds N: spread S" and the issue's 0.05 N m/kg.
void report_spread(const std::string& what, const std::vector<AnalysisResult>& by_seed) {
  if (by_seed.size() < 2) return;
  const Spread spread = seed_spread(by_seed);
  std::printf(
      "ga-plates %s seeds %zu: spread %.4f (sample %zu, %.1f %% of the cycle, joint %zu), "
      "rms %.4f\n",
      what.c_str(), by_seed.size(), spread.nm_per_kg, spread.sample,
      by_seed.front().percent_gait_cycle[spread.sample], spread.joint,
      seed_rms_difference(by_seed));
  print_profile(by_seed);
  std::fflush(stdout);
  EXPECT_LE(spread.nm_per_kg, 0.05) << what;
}

int seeds() {
  const char* v = std::getenv("OG_GA_SEEDS");
  return v ? std::max(1, std::atoi(v)) : 1;
}

// The search's options the API does not expose, from the environment (above).
void tweak(og::FitOptions& o) {
  if (const char* v = std::getenv("OG_GA_KNOT_S")) o.knot_spacing_s = std::atof(v);
  if (const char* v = std::getenv("OG_GA_WINDOW_S")) o.window_s = std::atof(v);
  if (const char* v = std::getenv("OG_GA_STEP_S")) o.window_step_s = std::atof(v);
  if (const char* v = std::getenv("OG_GA_KNOT_TOL")) o.knot_tol_nm_per_kg = std::atof(v);
  if (const char* v = std::getenv("OG_GA_BUDGET_FACTOR")) o.window_budget_factor = std::atof(v);
  if (const char* v = std::getenv("OG_GA_STALL")) o.stall_fraction = std::atof(v);
  if (const char* v = std::getenv("OG_GA_POPULATION")) o.cmaes_population = std::atoi(v);
}

bool wanted(const std::string& what) {
  const char* v = std::getenv("OG_GA_ONLY");
  if (!v) return true;
  const std::string only = v;  // names' parts separated by '|'
  for (std::size_t a = 0, b = 0; a <= only.size(); a = b + 1) {
    b = std::min(only.find('|', a), only.size());
    if (b > a && what.find(only.substr(a, b - a)) != std::string::npos) return true;
  }
  return false;
}

// One line per recording and seed: "ga-plates NAME seed S: r a/k/h l a/k/h | evals E ms T".
void report(const std::string& what, unsigned seed, const AnalysisResult& r) {
  ASSERT_TRUE(r.fit.has_value()) << what;
  const LegRms rms = single_support_rms(r);
  std::printf(
      "ga-plates %s seed %u: r %.3f/%.3f/%.3f l %.3f/%.3f/%.3f | evals %ld ms %.0f "
      "track_deg %.4f\n",
      what.c_str(), seed, rms[0][0], rms[0][1], rms[0][2], rms[1][0], rms[1][1], rms[1][2],
      r.fit->evaluations, r.fit->wall_time_ms, r.fit->rms_angle_deg);
  std::fflush(stdout);
  for (const auto& leg : rms)
    for (double v : leg) EXPECT_LE(v, kBoundNmPerKg) << what << " seed " << seed;
  EXPECT_LE(r.fit->rms_angle_deg, 1.0) << what;
}

json fit_ga(unsigned seed) { return {{"fit", {{"method", "ga"}, {"seed", seed}}}}; }

void run_set(const og::api::ForcePlateSet& set, std::array<bool, 2> plates, og::Preset model,
             const std::string& what) {
  if (!wanted(what)) return;
  std::vector<AnalysisResult> by_seed;
  for (int seed = 1; seed <= seeds(); ++seed) {
    auto req = og::test::recording_request(set, plates);
    req.options.fit.method = og::FitMethod::kGa;
    req.options.fit = og::with_window_cmaes(req.options.fit);
    req.options.fit.seed = static_cast<unsigned>(seed);
    tweak(req.options.fit);
    req.options.model = model;
    by_seed.push_back(og::api::analyze(req));
    report(what, static_cast<unsigned>(seed), by_seed.back());
  }
  report_spread(what, by_seed);
}

void run_json(json request, const std::string& what, int seed_count = seeds()) {
  if (!wanted(what)) return;
  std::vector<AnalysisResult> by_seed;
  for (int seed = 1; seed <= seed_count; ++seed) {
    request["options"] = fit_ga(static_cast<unsigned>(seed));
    auto req = og::api::parse_request(request);
    tweak(req.options.fit);
    by_seed.push_back(og::api::analyze(req));
    report(what, static_cast<unsigned>(seed), by_seed.back());
  }
  report_spread(what, by_seed);
}

// One recording in the suite: Winter's Appendix A stride with his plate, on paper6. With knots
// 0.04 s apart over 0.2 s windows (ga's layout before) the unplated left ankle was 0.42 N m/kg off
// and the plated right 0.21; with 0.03 s over 0.12 s, 0.021 and 0.012 (docs/fit_windows.md).
TEST(FitGaPlates, WintersAppendixAStrideWithHisPlateIsInverseDynamicsInSingleSupport) {
  if (!og::cmaes_available()) GTEST_SKIP() << "this build has no pagmo";
  auto req = og::test::recording_request(og::test::set_named("winter_a"), {true, false});
  req.options.fit.method = og::FitMethod::kGa;
  req.options.fit = og::with_window_cmaes(req.options.fit);
  req.options.model = og::Preset::kPaper6;
  report("winter_a plates R paper6", 1, og::api::analyze(req));
}

json plug_in_gait_request() {
  const std::string c3d = og::test::source_file("tests/data/c3d/btk_pig_motion3_ff.c3d");
  return {{"kinematics", {{"format", "c3d"}, {"data_base64", og::test::base64(c3d)}}},
          {"grf", {{"format", "c3d"}}}};
}

// The seed line where it failed worst: on the shipped Plug-in Gait trial 5 seeds differed by 0.595
// N m/kg at samples 12-13 (a run of two samples, which the tracking sees only as the knots' mean)
// before the knots' stopping test and the one-knot short runs; 0.008 after (docs/fit_windows.md).
TEST(FitGaPlates, ThePlugInGaitTrialsSeedsAgreeAtEverySingleSupportSample) {
  if (!og::cmaes_available()) GTEST_SKIP() << "this build has no pagmo";
  run_json(plug_in_gait_request(), "plug-in gait c3d", 3);
}

TEST(FitGaPlates, DISABLED_TheRecordingsWithPlates) {
  if (!og::cmaes_available()) GTEST_SKIP() << "this build has no pagmo";
  for (const char* name : {"winter_a", "td_child"})
    for (const auto plates : {std::array{true, false}, {false, true}, {true, true}})
      for (const og::Preset model : {og::Preset::kFoot7, og::Preset::kPaper6}) {
        const auto& set = og::test::set_named(name);
        if (set.cop_rel_ankle_x_m[1].empty() && plates[1]) continue;  // Winter's: right only
        run_set(set, plates, model,
                std::string(name) + " plates " + (plates[0] ? "R" : "") + (plates[1] ? "L" : "") +
                    (model == og::Preset::kFoot7 ? " foot7" : " paper6"));
      }
  run_json({{"subject", {{"height_m", 1.62}, {"mass_kg", 56.7}}},
            {"kinematics", {{"format", "mot"}, {"text", og::test::sample("winter_gait.mot")}}},
            {"grf", {{"format", "mot"}, {"text", og::test::sample("winter_gait_grf.mot")}}}},
           "winter .mot");
  const std::string os = "data/opensim_subject01/";
  run_json({{"subject", {{"height_m", 1.8034}, {"mass_kg", 72.6}}},
            {"kinematics",
             {{"format", "mot"}, {"text", og::test::source_file(os + "subject01_walk1_ik.mot")}}},
            {"grf",
             {{"format", "mot"}, {"text", og::test::source_file(os + "subject01_walk1_grf.mot")}}}},
           "opensim subject01");
  run_json(plug_in_gait_request(), "plug-in gait c3d");
}

// The corpus's strides whose feet have a centre of pressure: each with its plates, on foot7.
TEST(FitGaPlates, DISABLED_TheCorpusStridesWithPlates) {
  if (!og::cmaes_available()) GTEST_SKIP() << "this build has no pagmo";
  for (const auto& set : og::api::corpus_sets()) {
    const std::array<bool, 2> plates{!set.cop_rel_ankle_x_m[0].empty(),
                                     !set.cop_rel_ankle_x_m[1].empty()};
    if (!plates[0] && !plates[1]) continue;
    if (set.name == "winter_a" || set.name == "td_child") continue;  // the test above has them
    run_set(set, plates, og::Preset::kFoot7, "corpus " + set.name);
  }
}

}  // namespace
