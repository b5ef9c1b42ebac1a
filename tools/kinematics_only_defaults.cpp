// kinematics_only_defaults BTK_C3D: issue 30's two kinematics-only defaults measured on every
// corpus leg with the lab's moments (docs/subject_model.md, "The two defaults on the corpus"):
// the HAT COM calibration (core/hat_com_calibration) on and off, and the heel and toe floor
// points from the foot markers (analysis/foot_floor_points) against Winter's foot shape. Only the
// corpus's C3D stride (BTK_C3D, data/corpus/sources/) carries foot markers: its floor points are
// measured by analysing the trial as a request sends it and put into its corpus body; the other
// strides' corpus form has joint angles only, so the floor-point choice cannot apply to them.
// Prints the Markdown table: per leg, single-support RMS (model - lab, N m/kg, ankle / knee /
// hip), foot7, kinematics only (the analysis's default support policy) and bottom-up where the
// stride has a centre of pressure; then per lab the mean change each switch makes.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/moment_uncertainty.hpp"
#include "analysis/pipeline.hpp"
#include "api/request_json.hpp"
#include "formats/base64.hpp"
#include "validation/force_plate_sets.hpp"
#include "validation/support_validation.hpp"

namespace {

using namespace og;
using namespace og::api;

constexpr const char* kBtkSet = "btk_pig_flatfoot_full";
using Ss = std::array<double, 3>;         // single-support RMS, ankle / knee / hip
using Key = std::pair<std::string, int>;  // data set, side

// The foot's floor points as the request path measures them on the trial's markers (the default
// processing by name, as the corpus strides are derived: tools/derive_c3d_stride).
Foot measured_foot(const char* path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  if (!in) throw std::runtime_error(std::string("cannot read ") + path);
  const nlohmann::json body = {
      {"kinematics", {{"format", "c3d"}, {"data_base64", encode_base64(bytes.str())}}},
      {"grf", {{"format", "c3d"}}},
      {"options", {{"fit", {{"method", "none"}}}, {"processing", "default"}}}};
  const AnalysisResult r = analyze(parse_request(body));
  if (r.foot_geometry.source != "recording")
    throw std::runtime_error("the trial's floor points were not measured");
  return r.body.foot;
}

Ss single_support(const LegResiduals& leg) {
  return phase_rms_nm_per_kg(leg, LegPhase::kSingleSupport);
}

std::map<Key, Ss> figures(const std::vector<ForcePlateSet>& sets, bool bottom_up, bool calibrate) {
  const AnalysisOptions d;
  SupportPolicy p = bottom_up ? SupportPolicy{d.double_support, false, true}
                              : SupportPolicy{d.double_support, d.cop_prior, false};
  p.calibrate_hat_com = calibrate;
  std::map<Key, Ss> out;
  for (const LegResiduals& leg : leg_residuals(sets, Preset::kFoot7, p))
    out[{leg.data_set, static_cast<int>(leg.side)}] = single_support(leg);
  return out;
}

std::string triple(const Ss& s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f / %.3f / %.3f", s[0], s[1], s[2]);
  return buf;
}

struct Runs {
  std::map<Key, Ss> on, off, feet_on, feet_off;  // calibration on/off; measured feet on/off
};

Runs runs(const std::vector<ForcePlateSet>& winter_feet, const std::vector<ForcePlateSet>& feet,
          bool bottom_up) {
  return {figures(winter_feet, bottom_up, true), figures(winter_feet, bottom_up, false),
          figures(feet, bottom_up, true), figures(feet, bottom_up, false)};
}

void print_rows(const Runs& k, const Runs& b, const std::map<std::string, std::string>& lab_of) {
  std::cout
      << "| stride (lab) | leg | kinematics only: calibrated vs not | kinematics only, measured "
         "floor points: calibrated vs not | bottom-up: calibrated vs not "
         "|\n|---|---|---|---|---|\n";
  for (const auto& [key, on] : k.on) {
    const bool btk = key.first == kBtkSet;
    const auto bu = b.on.find(key);
    std::cout << "| " << key.first << " (" << lab_of.at(key.first) << ") | "
              << (key.second == 0 ? "right" : "left") << " | " << triple(on) << " vs "
              << triple(k.off.at(key)) << " | "
              << (btk ? triple(k.feet_on.at(key)) + " vs " + triple(k.feet_off.at(key))
                      : std::string("cannot apply (no foot markers)"))
              << " | "
              << (bu == b.on.end() ? std::string("no CoP")
                                   : triple(bu->second) + " vs " + triple(b.off.at(key)))
              << " |\n";
  }
}

// Per lab, the mean over its legs of (switched - default) single-support RMS per joint.
void print_lab_means(const std::map<Key, Ss>& base, const std::map<Key, Ss>& switched,
                     const std::map<std::string, std::string>& lab_of, const char* what,
                     const char* only = nullptr) {
  std::map<std::string, std::pair<Ss, int>> sum;
  for (const auto& [key, b] : base) {
    const auto s = switched.find(key);
    if (s == switched.end() || (only && key.first != only)) continue;
    auto& [acc, n] = sum[lab_of.at(key.first)];
    for (int j = 0; j < 3; ++j) acc[j] += s->second[j] - b[j];
    ++n;
  }
  for (const auto& [lab, an] : sum) {
    Ss m{};
    for (int j = 0; j < 3; ++j) m[j] = an.first[j] / an.second;
    char buf[96];
    std::snprintf(buf, sizeof buf, "%+.3f / %+.3f / %+.3f", m[0], m[1], m[2]);
    std::cout << "| " << what << " | " << lab << " (" << an.second << ") | " << buf << " |\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: kinematics_only_defaults BTK_C3D\n";
    return 2;
  }
  try {
    // Every switch on the corpus form, on and off alike: a C3D stride's markers-only request
    // moments (which leg_residuals takes under the default policy only) would set the request
    // path's calibrated figure against the corpus form's uncalibrated one.
    std::vector<ForcePlateSet> sets = corpus_sets();
    for (auto& s : sets) s.request_moment_nm = {};
    std::vector<ForcePlateSet> feet = sets;
    std::map<std::string, std::string> lab_of;
    for (auto& s : feet) {
      lab_of[s.name] = s.lab;
      if (s.name == kBtkSet) {
        const Foot f = measured_foot(argv[1]);
        std::fprintf(
            stderr,
            "%s: heel (%.4f, %.4f) toe (%.4f, %.4f) m, Winter's shape (%.4f, %.4f) (%.4f, %.4f)\n",
            kBtkSet, f.heel_m.x(), f.heel_m.y(), f.toe_m.x(), f.toe_m.y(), s.body.foot.heel_m.x(),
            s.body.foot.heel_m.y(), s.body.foot.toe_m.x(), s.body.foot.toe_m.y());
        s.body.foot.heel_m = f.heel_m, s.body.foot.toe_m = f.toe_m;
      }
    }
    const Runs k = runs(sets, feet, false), b = runs(sets, feet, true);
    print_rows(k, b, lab_of);
    std::cout
        << "\n| switch (single support, mean over the lab's legs of switched - default) | lab "
           "(legs) | ankle / knee / hip |\n|---|---|---|\n";
    print_lab_means(k.on, k.off, lab_of, "calibration off, kinematics only");
    print_lab_means(b.on, b.off, lab_of, "calibration off, bottom-up");
    print_lab_means(k.on, k.feet_on, lab_of, "measured floor points, kinematics only", kBtkSet);
    print_lab_means(b.on, b.feet_on, lab_of, "measured floor points, bottom-up", kBtkSet);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
