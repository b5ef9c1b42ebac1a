// derive_c3d_stride FILE.c3d LAB CONDITION SOURCE_LINE [lab|bottom_up] > data/corpus/NAME.csv: one
// corpus stride (data/corpus/PROVENANCE.md) from a clinical C3D trial with force plates, in the
// form tools/derive_corpus.py writes. The trial is read as a request sends it ({"kinematics":
// {"format": "c3d"}, "grf": {"format": "c3d"}}, fit none, the file's first stride): the marker
// path's segment angles, its hip paths (recovered from the ankles' lab positions and the segment
// lengths analysed), the plates' force and centre of pressure under each foot, and the reference
// moments where that leg's stance is on a plate: the lab's own model's (Plug-in Gait; `lab`, the
// default) or this project's bottom-up from the plates (`bottom_up`, for a file without the lab's
// inverse dynamics). A leg the response flags (tools/derive_c3d_leg_flags.hpp) has none. Beside
// them, the moments a markers-only request of the same file gets (foot7 and paper6, the default
// options): the calibration measures C3D strides on the path requests take.
// The C3D path is this project's own, so the file is re-derived by the ctest corpus_rederive_c3d.
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/moment_uncertainty.hpp"
#include "analysis/pipeline.hpp"
#include "api/request_json.hpp"
#include "formats/base64.hpp"
#include "tools/derive_c3d_leg_flags.hpp"

namespace {

using namespace og;
using namespace og::api;

constexpr double kDeg = 180.0 / 3.14159265358979323846;

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// The share of a leg's stance samples solved from a plate: the lab's own inverse dynamics had its
// force there. A stance partly on no plate (the other foot's stance crossing the stride's edge)
// leaves the lab's moments without a force on those samples.
double stance_on_plate(const AnalysisResult& r, int f) {
  const Side side = f == 0 ? Side::kRight : Side::kLeft;
  int on = 0, all = 0;
  for (std::size_t i = 0; i < r.time_s.size(); ++i)
    if (leg_phase(r.events, side, r.time_s[i]) != LegPhase::kSwing) {
      on += r.bottom_up[f][i];
      ++all;
    }
  return all ? static_cast<double>(on) / all : 0.0;
}

// A leg keeps the lab's moments when at least this share of its stance is on a plate; they are
// nan on its stance samples off the plates (the RMS skips them).
constexpr double kMinStanceOnPlate = 0.75;

struct Columns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;
  void add(const std::string& name, std::vector<double> v) {
    names.push_back(name);
    values.push_back(std::move(v));
  }
};

void add_leg(Columns& c, const AnalysisResult& r, int f) {
  const std::string s = f == 0 ? "r" : "l";
  const auto& a = r.reference_angle_rad;
  const int thigh = f == 0 ? kThighR : kThighL, shank = f == 0 ? kShankR : kShankL,
            foot = f == 0 ? kFootR : kFootL;
  const std::size_t n = r.time_s.size();
  std::vector<double> hip(n), knee(n), ankle(n), hx(n), hy(n);
  for (std::size_t i = 0; i < n; ++i) {
    hip[i] = (a[thigh][i] - a[kTrunk][i]) * kDeg;
    knee[i] = (a[thigh][i] - a[shank][i]) * kDeg;
    ankle[i] = (a[foot][i] - a[shank][i]) * kDeg;
    const Vec2 at = r.ankle_position_m[f][i];
    hx[i] = at.x() - r.body.thigh.length_m * std::sin(a[thigh][i]) -
            r.body.shank.length_m * std::sin(a[shank][i]);
    hy[i] = at.y() + r.body.thigh.length_m * std::cos(a[thigh][i]) +
            r.body.shank.length_m * std::cos(a[shank][i]);
  }
  c.add("hip_" + s + "_deg", hip);
  c.add("knee_" + s + "_deg", knee);
  c.add("ankle_" + s + "_deg", ankle);
  c.add("est_hip_" + s + "_x_m", hx);
  c.add("est_hip_" + s + "_y_m", hy);
}

void add_plates(Columns& c, const AnalysisResult& r, int f) {
  const std::string s = f == 0 ? "r" : "l";
  const ForceSeries& g = f == 0 ? r.grf_right : r.grf_left;
  std::vector<double> cop(r.time_s.size());
  for (std::size_t i = 0; i < cop.size(); ++i)
    cop[i] = r.bottom_up[f][i] ? r.ankle_position_m[f][i].x() + g.cop_rel_ankle_x_m[i] : NAN;
  std::vector<double> fx = g.fx_n, fy = g.fy_n;
  for (std::size_t i = 0; i < cop.size(); ++i)
    if (!r.bottom_up[f][i]) fx[i] = fy[i] = 0;
  c.add("grf_" + s + "_fx_n", fx);
  c.add("grf_" + s + "_fy_n", fy);
  c.add("grf_" + s + "_cop_x_m", cop);
}

// Where the reference comes from, and the legs the response flags (left out).
struct Reference {
  bool bottom_up = false;
  std::array<std::string, 2> left_out;  // per foot: the flag's code, empty when kept
};

// The share of a leg's stance samples where a reference series has a value.
double stance_with(const AnalysisResult& r, int f, const std::vector<double>& m) {
  const Side side = f == 0 ? Side::kRight : Side::kLeft;
  int with = 0, all = 0;
  for (std::size_t i = 0; i < r.time_s.size(); ++i)
    if (leg_phase(r.events, side, r.time_s[i]) != LegPhase::kSwing) {
      with += std::isfinite(m[i]);
      ++all;
    }
  return all ? static_cast<double>(with) / all : 0.0;
}

void add_moments(Columns& c, const AnalysisResult& r, int f, const Reference& ref) {
  const std::string s = f == 0 ? "r" : "l";
  const Side side = f == 0 ? Side::kRight : Side::kLeft;
  const bool keep = (ref.bottom_up || r.lab_reference) && ref.left_out[f].empty() &&
                    stance_on_plate(r, f) >= kMinStanceOnPlate;
  std::array<std::vector<double>, 3> m;
  int j = 0;
  for (const char* joint : {"ankle", "knee", "hip"}) {
    m[j].assign(r.time_s.size(), NAN);
    const std::string name = std::string(joint) + "_" + s;
    for (std::size_t i = 0; keep && i < r.time_s.size(); ++i) {
      const bool swing = leg_phase(r.events, side, r.time_s[i]) == LegPhase::kSwing;
      if (ref.bottom_up) {
        // Ours on the samples solved from a plate; in swing both sources are the same chain.
        if (r.bottom_up[f][i]) m[j][i] = r.moments_nm[3 * f + j][i];
        continue;
      }
      // The knee's and hip's like-for-like reference where the file gives it (the lab's 3-D
      // moment about our lateral axis, as the response compares); the ankle as exported.
      const auto& like = r.lab_reference->moments_about_lateral_axis_nm_per_kg;
      const auto it = like.find(name);
      const auto& lab = it != like.end() ? it->second : r.lab_reference->moments_nm_per_kg.at(name);
      if (r.bottom_up[f][i] || swing) m[j][i] = lab[i] * r.body_mass_kg;
    }
    ++j;
  }
  // The reference itself must cover as much of the stance as the plates do (a lab file can leave
  // a stance without its moments).
  const bool covered = stance_with(r, f, m[0]) >= kMinStanceOnPlate;
  j = 0;
  for (const char* joint : {"ankle", "knee", "hip"}) {
    if (!covered) m[j].assign(r.time_s.size(), NAN);
    c.add(std::string(joint) + "_" + s + "_moment_nm", m[j++]);
  }
}

// The plated request's own bottom-up moments (N m) on the samples solved from a plate (nan
// elsewhere), beside the lab's: what the corpus would compare with had our bottom-up been the
// reference (tools/bottom_up_reference).
void add_plated_moments(Columns& c, const AnalysisResult& r) {
  for (int f = 0; f < 2; ++f) {
    int j = 0;
    for (const char* joint : {"ankle_", "knee_", "hip_"}) {
      std::vector<double> m(r.time_s.size(), NAN);
      for (std::size_t i = 0; i < m.size(); ++i)
        if (r.bottom_up[f][i]) m[i] = r.moments_nm[3 * f + j][i];
      c.add(std::string("plated_") + joint + (f == 0 ? "r" : "l") + "_moment_nm", m);
      ++j;
    }
  }
}

// The moments a markers-only request gets (N m), per leg and joint.
void add_request_moments(Columns& c, const AnalysisResult& k, const std::string& model) {
  for (int f = 0; f < 2; ++f) {
    int j = 0;
    for (const char* joint : {"ankle_", "knee_", "hip_"})
      c.add("request_" + model + "_" + joint + (f == 0 ? "r" : "l") + "_moment_nm",
            k.moments_nm[3 * f + j++]);
  }
}

Columns columns(const AnalysisResult& r, const Reference& ref,
                const std::array<AnalysisResult, 4>& markers_only) {
  Columns c;
  c.add("time_s", r.time_s);
  for (int f = 0; f < 2; ++f) add_leg(c, r, f);
  c.add("pelvis_tilt_deg", {});
  for (double v : r.reference_angle_rad[kTrunk]) c.values.back().push_back(v * kDeg);
  for (int f = 0; f < 2; ++f) add_plates(c, r, f);
  for (int f = 0; f < 2; ++f) add_moments(c, r, f, ref);
  if (!ref.bottom_up) add_plated_moments(c, r);
  add_request_moments(c, markers_only[0], "foot7");
  add_request_moments(c, markers_only[1], "paper6");
  add_request_moments(c, markers_only[2], "foot7_noprior");
  add_request_moments(c, markers_only[3], "paper6_noprior");
  return c;
}

void write(const AnalysisResult& r, const Reference& ref,
           const std::array<AnalysisResult, 4>& markers_only, const std::string& lab,
           const std::string& condition, const std::string& source) {
  std::cout
      << "# One stride of a clinical C3D trial, " << source << ", by\n"
      << "# tools/derive_c3d_stride (this project's C3D path: marker set, joint centres,\n"
      << "# plates; fit none; the file's first stride). Angles: the marker path's (deg);\n"
      << "# hip paths from the ankles' lab positions and the analysed segment lengths.\n"
      << (ref.bottom_up
              ? "# Moments: this project's bottom-up from the plates, N m, on a leg with at least\n"
                "# 3/4 of its stance on a plate, on its samples solved from a plate (nan "
                "elsewhere).\n"
              : "# Moments: the lab's model (Plug-in Gait) x the body mass, N m, on a leg with at\n"
                "# least 3/4 of its stance on a plate; nan on its stance samples off the plates.\n"
                "# Knee and hip: the lab's 3-D moment resolved about our lateral axis where the\n"
                "# file gives it (X Y Z and the segment's axis points); the ankle as exported "
                "(X).\n")
      << (ref.bottom_up
              ? ""
              : "# plated_*: our bottom-up from the plates (N m), where solved from one.\n")
      << "# request_*: a markers-only request's moments (N m; foot7, paper6; default options;\n"
      << "# *_noprior: with residual_reduction none).\n"
      << "# GRF: ground on foot (N), 0 off the plates; CoP in the lab frame (m).\n";
  const GaitEvents& e = r.events;
  std::cout << "# lab: " << lab << "\n# condition: " << condition
            << "\n# reference: " << (ref.bottom_up ? "bottom_up" : "lab");
  for (int f = 0; f < 2; ++f)
    if (!ref.left_out[f].empty())
      std::cout << "\n# left_out_" << (f == 0 ? "r" : "l") << ": " << ref.left_out[f];
  std::cout << "\n# subject_mass_kg: " << r.body_mass_kg << "\n# subject_height_m: " << r.height_m
            << "\n# thigh_length_m: " << fixed(r.body.thigh.length_m, 4)
            << "\n# shank_length_m: " << fixed(r.body.shank.length_m, 4)
            << "\n# stride_time_s: " << fixed(e.stride_time_s, 6)
            << "\n# heel_strike_r_s: " << fixed(e.heel_strike_r_s, 6)
            << "\n# toe_off_l_s: " << fixed(e.toe_off_l_s, 6)
            << "\n# heel_strike_l_s: " << fixed(e.heel_strike_l_s, 6)
            << "\n# toe_off_r_s: " << fixed(e.toe_off_r_s, 6) << "\n";
  const Columns c = columns(r, ref, markers_only);
  for (std::size_t k = 0; k < c.names.size(); ++k) std::cout << (k ? "," : "") << c.names[k];
  std::cout << "\n";
  for (std::size_t i = 0; i < r.time_s.size(); ++i)
    for (std::size_t k = 0; k < c.names.size(); ++k)
      std::cout << fixed(c.values[k][i], k == 0 ? 6 : 5) << (k + 1 < c.names.size() ? "," : "\n");
}

// The trial as a request sends it: with its plates, or markers only under a model (and without
// the CoP prior: residual_reduction none). The default processing by name: with its plates, a
// file that carries the lab's moments would get the lab's (auto), and the corpus's angles, hip
// paths and plates are those of the processing its markers-only requests run and are calibrated
// at.
AnalysisResult analysed(const std::string& bytes, bool plates, const char* model,
                        bool cop_prior = true) {
  nlohmann::json body = {{"kinematics", {{"format", "c3d"}, {"data_base64", encode_base64(bytes)}}},
                         {"options",
                          {{"fit", {{"method", "none"}}},
                           {"model", model},
                           {"processing", "default"},
                           {"residual_reduction", cop_prior ? "cop_prior" : "none"}}}};
  if (plates) body["grf"] = {{"format", "c3d"}};
  return analyze(parse_request(body));
}

}  // namespace

int main(int argc, char** argv) {
  const std::string reference = argc == 6 ? argv[5] : "lab";
  if ((argc != 5 && argc != 6) || (reference != "lab" && reference != "bottom_up")) {
    std::cerr << "usage: derive_c3d_stride FILE.c3d LAB CONDITION SOURCE_LINE [lab|bottom_up]\n";
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  if (!in) {
    std::cerr << "cannot read " << argv[1] << "\n";
    return 1;
  }
  try {
    const AnalysisResult r = analysed(bytes.str(), true, "foot7");
    if (r.ankle_position_m[0].empty()) throw std::runtime_error("no hip path in the trial");
    const std::array<AnalysisResult, 4> markers_only = {
        analysed(bytes.str(), false, "foot7"), analysed(bytes.str(), false, "paper6"),
        analysed(bytes.str(), false, "foot7", false),
        analysed(bytes.str(), false, "paper6", false)};
    for (const AnalysisResult& k : markers_only)
      if (k.time_s != r.time_s) throw std::runtime_error("the markers-only stride differs");
    Reference ref{reference == "bottom_up", {}};
    for (int f = 0; f < 2; ++f) {
      ref.left_out[f] =
          tools::leg_left_out_for(r.warnings, f == 0 ? Side::kRight : Side::kLeft, !ref.bottom_up);
      if (!ref.left_out[f].empty())
        std::cerr << argv[1] << ": the " << (f == 0 ? "right" : "left") << " leg left out ("
                  << ref.left_out[f] << ")\n";
    }
    write(r, ref, markers_only, argv[2], argv[3], argv[4]);
  } catch (const std::exception& e) {
    std::cerr << argv[1] << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
