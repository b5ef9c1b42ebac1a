// options.plate_filter_cutoff_hz: a force-plate file's own low-pass, or its forces raw at the
// kinematics' frames as Plug-in Gait and OpenSim's inverse dynamics take them. A synthetic
// heel-strike step on a 1000 Hz plate: raw, the measured force and the ankle moment carry the
// step as the lever says (the moment of the added force about the model's ankle); with the
// default the step is smoothed away. A spike between two frames is not seen raw (each frame's
// own sample). On the shipped Plug-in Gait trial, raw plates reproduce the lab's hip. The
// request's field is validated by name, and the response says what ran.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/processing_choice.hpp"
#include "api/response_json.hpp"
#include "request_helpers.hpp"

namespace {

using nlohmann::json;
using og::test::analysed;
using og::test::error_of;
using og::test::sample;

// A .mot table: the header up to endheader, the column labels, the rows.
struct MotTable {
  std::string header;
  std::vector<std::string> labels;
  std::vector<std::vector<double>> rows;

  std::size_t column(const std::string& name) const {
    return static_cast<std::size_t>(std::find(labels.begin(), labels.end(), name) - labels.begin());
  }
  std::string text() const {
    std::ostringstream out;
    std::istringstream h(header);
    for (std::string line; std::getline(h, line);)
      out << (line.starts_with("nRows=") ? "nRows=" + std::to_string(rows.size()) : line) << "\n";
    for (std::size_t i = 0; i < labels.size(); ++i) out << (i ? "\t" : "") << labels[i];
    out << "\n";
    out.precision(10);
    for (const auto& r : rows) {
      for (std::size_t i = 0; i < r.size(); ++i) out << (i ? "\t" : "") << r[i];
      out << "\n";
    }
    return out.str();
  }
};

MotTable read_mot(const std::string& text) {
  MotTable t;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    t.header += line + "\n";
    if (line == "endheader") break;
  }
  std::getline(in, line);
  std::istringstream labels(line);
  for (std::string l; labels >> l;) t.labels.push_back(l);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::vector<double> v;
    for (double x; row >> x;) v.push_back(x);
    if (v.size() == t.labels.size()) t.rows.push_back(v);
  }
  return t;
}

// Winter's plate file (sampled at his frames) as a 1000 Hz plate would give it: linear between
// its frames, so that at every frame the analog sample is the file's own. A point of application
// next to an unloaded frame (which holds 0 for it) is the loaded frame's.
MotTable at_1000_hz(const MotTable& frames) {
  MotTable out = frames;
  out.rows.clear();
  std::vector<std::size_t> force_of(frames.labels.size(), frames.labels.size());
  for (std::size_t c = 0; c < frames.labels.size(); ++c) {
    const std::string& l = frames.labels[c];
    if (l.ends_with("_px") || l.ends_with("_py") || l.ends_with("_pz"))
      force_of[c] = frames.column(l.substr(0, l.size() - 2) + "vy");
  }
  const double t0 = frames.rows.front()[0], t1 = frames.rows.back()[0];
  for (int k = 0; t0 + k * 1e-3 <= t1 + 1e-9; ++k) {
    const double t = t0 + k * 1e-3;
    std::size_t i = 1;
    while (i + 1 < frames.rows.size() && frames.rows[i][0] < t) ++i;
    const auto &a = frames.rows[i - 1], &b = frames.rows[i];
    const double u = std::clamp((t - a[0]) / (b[0] - a[0]), 0.0, 1.0);
    std::vector<double> r(a.size());
    for (std::size_t c = 0; c < a.size(); ++c) {
      const std::size_t f = force_of[c];
      const bool hold = f < a.size() && (a[f] <= 0 || b[f] <= 0);
      r[c] = hold ? (a[f] > 0 ? a[c] : b[c]) : a[c] + u * (b[c] - a[c]);
    }
    r[0] = t;
    out.rows.push_back(r);
  }
  return out;
}

// The right plate's (2_ground_force, the second stride's stance) vertical force column.
constexpr const char* kFy = "2_ground_force_vy";

// Where the right plate's centre of pressure is defined: above the reader's 50 N (kCopN). Below
// it Winter's file holds no CoP (0), which the 1000 Hz rows interpolate towards.
constexpr double kCopN = 50;

// The first time the right plate carries more than kCopN.
double onset_s(const MotTable& t) {
  const std::size_t fy = t.column(kFy);
  for (const auto& r : t.rows)
    if (r[fy] > kCopN) return r[0];
  return NAN;
}

json request(const std::string& grf_text, const json& options = json::object()) {
  json r = {{"subject",
             {{"height_m", og::api::default_gait().height_m},
              {"mass_kg", og::api::default_gait().mass_kg}}},
            {"kinematics",
             {{"format", "mot"},
              {"text", sample("winter_gait.mot")},
              {"events", og::test::second_stride_events()}}},
            {"grf", {{"format", "mot"}, {"text", grf_text}}},
            {"options", {{"fit", {{"method", "none"}}}, {"samples", 1001}}}};
  r["options"].update(options);
  return r;
}

const json kRaw = {{"plate_filter_cutoff_hz", "none"}};

// Adds dfy to the right plate's vertical force from `from` to `to` (file clock), where its CoP
// is defined.
MotTable with_step(MotTable t, double from, double to, double dfy) {
  const std::size_t fy = t.column(kFy);
  for (auto& r : t.rows)
    if (r[0] >= from && r[0] < to && r[fy] > kCopN) r[fy] += dfy;
  return t;
}

TEST(PlateFiltering, RawPlatesKeepAHeelStrikeStepTheDefaultSmoothsAway) {
  const MotTable plate = at_1000_hz(read_mot(sample("winter_gait_grf.mot")));
  std::vector<double> frames;  // the kinematics' frames (file clock)
  for (const auto& r : read_mot(sample("winter_gait.mot")).rows) frames.push_back(r[0]);
  const double on = onset_s(plate);
  ASSERT_TRUE(std::isfinite(on));
  // A heel-strike transient's size and length: three of Winter's frames (14.3 ms apart).
  constexpr double kStepN = 300, kStepS = 0.045;
  const MotTable stepped = with_step(plate, on, on + kStepS, kStepN);
  const auto base_raw = analysed(request(plate.text(), kRaw));
  const auto step_raw = analysed(request(stepped.text(), kRaw));
  const auto base_def = analysed(request(plate.text()));
  const auto step_def = analysed(request(stepped.text()));
  const double start = base_raw.stride.start_s;
  // What a lab reading the plate at each frame sees of the step: its value at the frames, linear
  // between them.
  const auto seen = [&](double t) {
    const auto b = std::upper_bound(frames.begin(), frames.end(), t);
    const double fa = *(b - 1), fb = *b, u = (t - fa) / (fb - fa);
    const auto step = [&](double f) { return f >= on && f < on + kStepS ? kStepN : 0.0; };
    return (1 - u) * step(fa) + u * step(fb);
  };
  int compared = 0;
  double worst_force = 0, worst_moment = 0, peak_default = 0, peak_raw = 0;
  for (std::size_t i = 0; i < base_raw.time_s.size(); ++i) {
    const double t = start + base_raw.time_s[i];
    if (t < on || t > on + kStepS + 0.03) continue;
    ++compared;
    ASSERT_TRUE(step_raw.bottom_up[0][i]) << t;
    const double dfy = step_raw.grf_right.fy_n[i] - base_raw.grf_right.fy_n[i];
    worst_force = std::max(worst_force, std::abs(dfy - seen(t)));
    peak_raw = std::max(peak_raw, dfy);
    // The step acts at the plate's CoP (unchanged: only fy moved), so the right ankle's moment
    // grows by the step times the CoP's lever forward of the model's ankle (plantarflexor +).
    const double lever = base_raw.grf_right.cop_rel_ankle_x_m[i];
    const double dm = step_raw.moments_nm[0][i] - base_raw.moments_nm[0][i];
    worst_moment = std::max(worst_moment, std::abs(dm - seen(t) * lever));
    peak_default = std::max(peak_default, step_def.grf_right.fy_n[i] - base_def.grf_right.fy_n[i]);
  }
  std::printf(
      "raw: the frames' step to %.2e N, its ankle moment to %.2e N m, peak %.0f N; "
      "default: peak %.0f of the %.0f N step (%d samples)\n",
      worst_force, worst_moment, peak_raw, peak_default, kStepN, compared);
  ASSERT_GT(compared, 50);
  // Within what the foot's series grid (some 1 ms) leaves at the frames' kinks: 4.9 N and 0.17
  // N m measured, against the step's 300 N and its moment of 10-20 N m.
  EXPECT_LT(worst_force, 0.02 * kStepN);
  EXPECT_LT(worst_moment, 0.5);
  EXPECT_NEAR(peak_raw, kStepN, 0.02 * kStepN);
  // At 6 Hz the transient is spread over some 0.1 s and its peak cut: the moments then miss the
  // impact the lab's raw forces show.
  EXPECT_LT(peak_default, 0.8 * kStepN);
}

TEST(PlateFiltering, RawPlatesTakeEachFramesOwnSample) {
  const MotTable plate = at_1000_hz(read_mot(sample("winter_gait_grf.mot")));
  const MotTable frames = read_mot(sample("winter_gait.mot"));
  const double on = onset_s(plate);
  // A 4 ms spike of 500 N midway between two kinematic frames, 0.15 s into the stance.
  std::size_t f = 0;
  while (frames.rows[f][0] < on + 0.15) ++f;
  const double mid = 0.5 * (frames.rows[f][0] + frames.rows[f + 1][0]);
  const auto base = analysed(request(plate.text(), kRaw));
  const auto spiked =
      analysed(request(with_step(plate, mid - 0.002, mid + 0.002, 500).text(), kRaw));
  double largest = 0;
  for (std::size_t i = 0; i < base.time_s.size(); ++i)
    largest = std::max(largest, std::abs(spiked.grf_right.fy_n[i] - base.grf_right.fy_n[i]));
  EXPECT_LT(largest, 1e-9) << "sampled at the frames, the spike between them is not seen";
}

TEST(PlateFiltering, RawPlatesReproduceThePlugInGaitLabsHip) {
  // The shipped Plug-in Gait trial (BTKData PiG_Motion3_FF: Vicon's own moments in the file),
  // its left stance on plate_1: the lab takes its plates raw with filtered kinematics.
  json req = {{"kinematics",
               {{"format", "c3d"},
                {"data_base64", og::test::base64(og::test::real_c3d("btk_pig_motion3_ff.c3d"))}}},
              {"grf", {{"format", "c3d"}}},
              {"options", {{"fit", {{"method", "none"}}}, {"processing", "default"}}}};
  const json def = og::api::to_json(analysed(req));
  req["options"]["plate_filter_cutoff_hz"] = 0;
  const json raw = og::api::to_json(analysed(req));
  const auto hip = [](const json& r) {
    return r["reference"]["lab"]["rms_difference_about_lateral_axis_nm_per_kg"]["hip_l"]
        .get<double>();
  };
  std::printf("left hip against the lab about our axis: default %.3f, raw plates %.3f N m/kg\n",
              hip(def), hip(raw));
  EXPECT_LT(hip(raw), 0.05);  // measured 0.029 (docs/plate_filtering.md)
  EXPECT_LT(hip(raw), 0.5 * hip(def));
  EXPECT_EQ(def["model"]["filtering"]["plates"], "with_kinematics");
  EXPECT_EQ(def["model"]["filtering"]["plate_cutoff_hz"], 6.0);
  EXPECT_EQ(raw["model"]["filtering"]["plates"], "raw_at_kinematics_frames");
  EXPECT_TRUE(raw["model"]["filtering"]["plate_cutoff_hz"].is_null());
  const auto warned = [](const json& r) {
    return std::any_of(r["warnings"].begin(), r["warnings"].end(), [](const json& w) {
      return w["code"] == "plates_filtered_unlike_kinematics" &&
             w["field"] == "options.plate_filter_cutoff_hz";
    });
  };
  EXPECT_TRUE(warned(raw));
  EXPECT_FALSE(warned(def));
}

TEST(PlateFiltering, TheKinematicsCutoffIsTheDefaultByteForByte) {
  const std::string grf = sample("winter_gait_grf.mot");
  const json a = og::api::to_json(analysed(request(grf)));
  const json b = og::api::to_json(analysed(request(grf, {{"plate_filter_cutoff_hz", 6}})));
  EXPECT_EQ(a["moments"], b["moments"]);
  EXPECT_EQ(a["grf"], b["grf"]);
  EXPECT_EQ(a["model"]["filtering"]["plates"], "with_kinematics");
  const json c = og::api::to_json(analysed(request(grf, {{"plate_filter_cutoff_hz", 20}})));
  EXPECT_EQ(c["model"]["filtering"]["plates"], "own_cutoff");
  EXPECT_EQ(c["model"]["filtering"]["plate_cutoff_hz"], 20.0);
  EXPECT_NE(a["moments"], c["moments"]);
}

TEST(PlateFiltering, TheOptionIsValidatedByName) {
  const std::string grf = sample("winter_gait_grf.mot");
  for (const json& bad : {json(0.5), json(101), json(-1), json("raw"), json(true), json(nullptr)}) {
    const auto e = error_of(request(grf, {{"plate_filter_cutoff_hz", bad}}));
    EXPECT_EQ(e.field, "options.plate_filter_cutoff_hz") << bad;
    EXPECT_NE(std::string(e.what()).find("\"none\""), std::string::npos) << e.what();
  }
  for (const json& good : {json(0), json("none"), json(1), json(100), json(12.5)})
    EXPECT_EQ(error_of(request(grf, {{"plate_filter_cutoff_hz", good}})).code, "accepted") << good;
  // Without a force-plate file the option has nothing to filter: said, not refused.
  json no_plates = request(grf, kRaw);
  no_plates.erase("grf");
  const json r = og::api::to_json(analysed(no_plates));
  EXPECT_EQ(r["model"]["filtering"]["plates"], "no_plate_file");
  EXPECT_TRUE(std::any_of(r["warnings"].begin(), r["warnings"].end(),
                          [](const json& w) { return w["code"] == "plate_filter_unused"; }));
}

}  // namespace

namespace {

// The shipped Plug-in Gait trial as exported, one of its strides, default or with a processing.
json pig_request(int stride, const json& options = json::object()) {
  json req = {{"kinematics",
               {{"format", "c3d"},
                {"data_base64", og::test::base64(og::test::real_c3d("btk_pig_motion3_ff.c3d"))},
                {"stride_index", stride}}},
              {"grf", {{"format", "c3d"}}},
              {"options", {{"fit", {{"method", "none"}}}}}};
  req["options"].update(options);
  return req;
}

TEST(PlateFiltering, PlugInGaitProcessingReproducesTheLabsHips) {
  // options.processing plug_in_gait: the file's markers at 30 Hz, the plates raw, as Nexus
  // processes them. Every hip the trial solves from a plate (stride 0's left, stride 1's both)
  // against Vicon's own, about our lateral axis: within issue 27's 0.10 with the preset, where the
  // default leaves stride 1's right hip at 0.134 (docs/plate_filtering.md).
  const json preset = {{"processing", "plug_in_gait"}};
  double worst_default = 0, worst_preset = 0;
  for (int stride : {0, 1}) {
    const json def = og::api::to_json(analysed(pig_request(stride, {{"processing", "default"}})));
    const json pig = og::api::to_json(analysed(pig_request(stride, preset)));
    const json& d = def["reference"]["lab"]["rms_difference_about_lateral_axis_nm_per_kg"];
    const json& p = pig["reference"]["lab"]["rms_difference_about_lateral_axis_nm_per_kg"];
    for (const char* hip : {"hip_r", "hip_l"}) {
      if (!d.contains(hip) || d[hip].is_null()) continue;
      std::printf("stride %d %s against Vicon: default %.3f, plug_in_gait %.3f N m/kg\n", stride,
                  hip, d[hip].get<double>(), p[hip].get<double>());
      worst_default = std::max(worst_default, d[hip].get<double>());
      worst_preset = std::max(worst_preset, p[hip].get<double>());
    }
    EXPECT_EQ(pig["model"]["filtering"]["processing"], "plug_in_gait");
    EXPECT_EQ(pig["model"]["filtering"]["kinematics_cutoff_hz"], 30.0);
    EXPECT_EQ(pig["model"]["filtering"]["plates"], "raw_at_kinematics_frames");
    EXPECT_EQ(def["model"]["filtering"]["processing"], "default");
    EXPECT_TRUE(std::any_of(pig["warnings"].begin(), pig["warnings"].end(), [](const json& w) {
      return w["code"] == "processing_reproduces_lab" && w["field"] == "options.processing";
    }));
    // The plates' own warning would name an option the request did not give: the preset's says it.
    EXPECT_TRUE(std::none_of(pig["warnings"].begin(), pig["warnings"].end(), [](const json& w) {
      return w["code"] == "plates_filtered_unlike_kinematics";
    }));
  }
  EXPECT_GT(worst_default, 0.10);  // measured 0.134
  EXPECT_LT(worst_preset, 0.08);   // measured 0.055
  // Left out, the processing is auto, which on this trial (the lab's moments, its plates) is
  // the preset, byte for byte; the response says what was asked and why it ran.
  const json left_out = og::api::to_json(analysed(pig_request(1)));
  const json named = og::api::to_json(analysed(pig_request(1, preset)));
  EXPECT_EQ(left_out["moments"], named["moments"]);
  EXPECT_EQ(left_out["model"]["filtering"]["processing"], "plug_in_gait");
  EXPECT_EQ(left_out["model"]["filtering"]["processing_requested"], "auto");
  EXPECT_EQ(left_out["model"]["filtering"]["processing_decided_by"], "lab_outputs_with_plates");
  EXPECT_EQ(named["model"]["filtering"]["processing_requested"], "plug_in_gait");
  EXPECT_EQ(named["model"]["filtering"]["processing_decided_by"], "request");
}

TEST(PlateFiltering, ThePresetSaysWhenItFiltersNothing) {
  // Winter's sample at its 70 Hz frames, and at every other frame (35 Hz, below twice the
  // preset's 30 Hz): only the latter is warned processing_unfiltered_at_frame_rate.
  std::istringstream in(sample("winter_gait.csv"));
  std::string all, halved, line;
  for (int row = 0; std::getline(in, line);) {
    all += line + "\n";
    const bool data = !line.empty() && (std::isdigit(static_cast<unsigned char>(line[0])) ||
                                        line[0] == '-' || line[0] == '.');
    if (!data || row++ % 2 == 0) halved += line + "\n";
  }
  const auto warned = [](const std::string& csv) {
    json req = {{"subject",
                 {{"height_m", og::api::default_gait().height_m},
                  {"mass_kg", og::api::default_gait().mass_kg}}},
                {"kinematics", {{"format", "csv"}, {"text", csv}}},
                {"options", {{"fit", {{"method", "none"}}}, {"processing", "plug_in_gait"}}}};
    const json r = og::api::to_json(analysed(req));
    return std::any_of(r["warnings"].begin(), r["warnings"].end(), [](const json& w) {
      return w["code"] == "processing_unfiltered_at_frame_rate" &&
             w["field"] == "options.processing";
    });
  };
  EXPECT_FALSE(warned(all));
  EXPECT_TRUE(warned(halved));
}

TEST(PlateFiltering, TheProcessingIsValidatedByName) {
  const std::string grf = sample("winter_gait_grf.mot");
  for (const json& bad : {json("plugin_gait"), json("nexus"), json(1), json(nullptr), json(true)}) {
    const auto e = error_of(request(grf, {{"processing", bad}}));
    EXPECT_EQ(e.field, "options.processing") << bad;
    if (bad.is_string()) {  // a misspelt name is told the names; another type, that it is none
      EXPECT_NE(std::string(e.what()).find("plug_in_gait"), std::string::npos) << e.what();
    }
  }
  for (const char* cutoff : {"filter_cutoff_hz", "plate_filter_cutoff_hz"}) {
    const auto e = error_of(request(grf, {{"processing", "plug_in_gait"}, {cutoff, 10}}));
    EXPECT_EQ(e.field, std::string("options.") + cutoff) << e.what();
  }
  for (const char* good : {"auto", "default", "plug_in_gait"})
    EXPECT_EQ(error_of(request(grf, {{"processing", good}})).code, "accepted") << good;
  // auto with a cut-off is ours with that cut-off (the response says why), not a refusal.
  EXPECT_EQ(error_of(request(grf, {{"processing", "auto"}, {"filter_cutoff_hz", 8}})).code,
            "accepted");
  // The default by name leaves either cut-off free.
  EXPECT_EQ(error_of(request(grf, {{"processing", "default"}, {"filter_cutoff_hz", 8}})).code,
            "accepted");
}

}  // namespace

namespace {

// A shipped Plug-in Gait trial's first stride as kept-back checks send it: the whole file with its
// plates and no options but the fit (processing auto), or with `options`; the file's subject,
// else 1.70 m / 70 kg as tools/clinical_c3d_table.py sends it.
json trial_response(const std::string& c3d, const json& options = json::object(),
                    bool plates = true) {
  json req = {{"kinematics", {{"format", "c3d"}, {"data_base64", og::test::base64(c3d)}}},
              {"options", {{"fit", {{"method", "none"}}}}}};
  req["options"].update(options);
  if (plates) req["grf"] = {{"format", "c3d"}};
  try {
    return og::api::to_json(analysed(req));
  } catch (const og::api::RequestError&) {
    req["subject"] = {{"height_m", 1.7}, {"mass_kg", 70}};
    return og::api::to_json(analysed(req));
  }
}

std::string corpus_c3d(const char* name) {
  return og::test::file_bytes(std::filesystem::path(ORTHOGAIT_SOURCE_DIR) / "data" / "corpus" /
                              "sources" / name);
}

TEST(PlateFiltering, WithNoOptionsThePlugInGaitLabsMomentsAreMetOnTheShippedTrials) {
  // Issue 27's line as kept-back checks send a file (no options): our bottom-up stance moments
  // against the lab's within 0.10 N m/kg RMS per joint (the ankle as exported, knee and hip about
  // our lateral axis), on every shipped Plug-in Gait leg the lab solved over 10 or more of our
  // samples. A file with the lab's moments and its plates gets the lab's processing (auto chooses
  // plug_in_gait, and says so naming the file's points); by default (6 Hz both) the hips were
  // 0.10-0.16 (docs/clinical_c3d.md). The left stances run across the stride's end, filtered
  // within the recording. QCMAS (Qualisys) is the exception said there: its lab's knee and hip
  // swing frame to frame, and its left ankle is not a stance the lab solved as we do; only its
  // right ankle is met.
  struct Trial {
    const char* name;
    bool corpus;
    std::vector<std::string> met;  // leg-joint keys within the line
  };
  const std::vector<std::string> all = {"ankle_r", "knee_r", "hip_r", "ankle_l", "knee_l", "hip_l"};
  const std::vector<Trial> trials = {
      {"btk_pig_motion3_ff.c3d", false, {"ankle_l", "knee_l", "hip_l"}},
      {"c3dparser_qcmas_dynamic.c3d", false, {"ankle_r"}},
      {"btk_pig_motion_flatfoot_full.c3d", true, all},
      {"c3dparser_fmc_mh0222_bp06.c3d", true, all},
      {"c3dparser_rbwh_bfnd_w1.c3d", true, all},
      {"c3dparser_sydney_s4_amgait04.c3d", true, all}};
  double worst_default_hip = 0;
  for (const Trial& t : trials) {
    const std::string c3d = t.corpus ? corpus_c3d(t.name) : og::test::real_c3d(t.name);
    const json r = trial_response(c3d);
    const json& f = r["model"]["filtering"];
    EXPECT_EQ(f["processing"], "plug_in_gait") << t.name;
    EXPECT_EQ(f["processing_requested"], "auto") << t.name;
    EXPECT_EQ(f["processing_decided_by"], "lab_outputs_with_plates") << t.name;
    // The reason and the warning name the file's points that chose it, and how to opt out.
    const std::string hip_point = r["reference"]["lab"]["points"]["moment.hip_r"];
    EXPECT_NE(f["processing_reason"].get<std::string>().find(hip_point), std::string::npos);
    EXPECT_TRUE(std::any_of(r["warnings"].begin(), r["warnings"].end(), [&](const json& w) {
      const std::string m = w["message"];
      return w["code"] == "processing_reproduces_lab" && w["field"] == "options.processing" &&
             m.find(hip_point) != std::string::npos &&
             m.find("options.processing default") != std::string::npos;
    })) << t.name;
    const json def = trial_response(c3d, {{"processing", "default"}});
    const json& lab = r["reference"]["lab"];
    for (const std::string& key : t.met) {
      const bool ankle = key.starts_with("ankle");
      const char* field =
          ankle ? "rms_difference_nm_per_kg" : "rms_difference_about_lateral_axis_nm_per_kg";
      const json& rms = lab[field];
      const json& n = lab[ankle ? "compared_samples" : "compared_samples_about_lateral_axis"];
      ASSERT_TRUE(rms.contains(key) && !rms[key].is_null()) << t.name << " " << key;
      ASSERT_GE(n[key].get<int>(), 10) << t.name << " " << key;
      const double by_default = def["reference"]["lab"][field][key].get<double>();
      std::printf("%s %s: %.3f N m/kg over %d samples (processing default %.3f)\n", t.name,
                  key.c_str(), rms[key].get<double>(), n[key].get<int>(), by_default);
      EXPECT_LT(rms[key].get<double>(), 0.10) << t.name << " " << key;
      if (key.starts_with("hip")) worst_default_hip = std::max(worst_default_hip, by_default);
    }
  }
  EXPECT_GT(worst_default_hip, 0.10);  // the default's hips are over the line: auto is the choice
}

TEST(PlateFiltering, TheLabsProcessingSolvesOnlyTheLegsOnAPlate) {
  // The shipped Plug-in Gait trial as sent with no options (auto: plug_in_gait). Its right leg
  // meets no plate in the first stride's stance and its left one only from its heel strike: those
  // legs' loads come from the kinematics' total force less the plates', which at the lab's 30 Hz
  // carries the whole body's marker noise (c3d.org gait-pig-nz's unplated left knee 24 times the
  // labs' rate at the first pair; docs/stride_edges.md). Where neither processing solves a leg
  // from a plate, its moments and its foot's load are OrthoGait's own processing's, to the bit;
  // the legs on a plate keep the lab's (they differ from the default's by the lab's impact
  // artefact). Without the rule the unplated samples are the 30 Hz ones (up to
  // 0.47 N m/kg off the default's, the right hip).
  const std::string c3d = og::test::real_c3d("btk_pig_motion3_ff.c3d");
  const json lab = trial_response(c3d);
  const json own = trial_response(c3d, {{"processing", "default"}});
  ASSERT_EQ(lab["model"]["filtering"]["processing"], "plug_in_gait");
  const json& m = lab["moments"]["inverse_dynamics_nm_per_kg"];
  const json& d = own["moments"]["inverse_dynamics_nm_per_kg"];
  const std::size_t n = lab["time_s"].size();
  ASSERT_EQ(own["time_s"].size(), n);
  int off_plate = 0, loaded_off_plate = 0;
  double on_plate_apart = 0;
  for (const char* side : {"r", "l"}) {
    const std::string leg = side[0] == 'r' ? "right_leg" : "left_leg";
    const std::string foot = side[0] == 'r' ? "right" : "left";
    for (std::size_t k = 0; k < n; ++k) {
      const bool lab_off = lab["moments"]["source"][leg][k] == "kinematics_only";
      const bool own_off = own["moments"]["source"][leg][k] == "kinematics_only";
      for (const char* joint : {"ankle_", "knee_", "hip_"}) {
        const std::string key = std::string(joint) + side;
        const double apart = std::abs(m[key][k].get<double>() - d[key][k].get<double>());
        if (lab_off && own_off)
          EXPECT_LT(apart, 1e-9) << key << " at sample " << k;
        else if (!lab_off)
          on_plate_apart = std::max(on_plate_apart, apart);
      }
      if (!(lab_off && own_off)) continue;
      ++off_plate;
      const double fy = lab["grf"][foot]["fy_n"][k].get<double>();
      if (fy > 0) ++loaded_off_plate;
      EXPECT_LT(std::abs(fy - own["grf"][foot]["fy_n"][k].get<double>()), 1e-9) << foot << k;
      EXPECT_LT(std::abs(lab["grf"][foot]["fx_n"][k].get<double>() -
                         own["grf"][foot]["fx_n"][k].get<double>()),
                1e-9)
          << foot << k;
    }
  }
  EXPECT_GT(loaded_off_plate, 50);  // 74: the right stance and the left one before its plate
  EXPECT_GT(off_plate, loaded_off_plate);
  EXPECT_GT(on_plate_apart, 0.05);  // on a plate the lab's processing still runs
  // And the response says so where it says the lab's processing ran.
  EXPECT_TRUE(std::any_of(lab["warnings"].begin(), lab["warnings"].end(), [](const json& w) {
    return w["code"] == "processing_reproduces_lab" &&
           w["message"].get<std::string>().find("samples off a plate") != std::string::npos;
  }));
}

TEST(PlateFiltering, AutoKeepsTheDefaultWhereTheLabsProcessingHasNothingToReproduce) {
  // auto's other rules, each against the default by name, byte for byte, and the reason said.
  const std::string pig = og::test::real_c3d("btk_pig_motion3_ff.c3d");
  const auto expect_default = [](const json& r, const json& named, const char* decided_by) {
    EXPECT_EQ(r["model"]["filtering"]["processing"], "default") << decided_by;
    EXPECT_EQ(r["model"]["filtering"]["processing_decided_by"], decided_by);
    EXPECT_EQ(r["moments"], named["moments"]) << decided_by;
    EXPECT_TRUE(std::none_of(r["warnings"].begin(), r["warnings"].end(), [](const json& w) {
      return w["code"] == "processing_reproduces_lab";
    })) << decided_by;
  };
  // Markers only: the kinematics-only uncertainty is calibrated at the default.
  expect_default(trial_response(pig, json::object(), false),
                 trial_response(pig, {{"processing", "default"}}, false), "no_plates");
  // A cut-off given is ours with it.
  expect_default(trial_response(pig, {{"filter_cutoff_hz", 6}}),
                 trial_response(pig, {{"processing", "default"}}), "cutoff_given");
  // No plate under a foot: nothing is solved bottom-up (the fallback after the plates are read).
  json req = {
      {"kinematics", {{"format", "c3d"}, {"data_base64", og::test::base64(pig)}}},
      {"grf",
       {{"format", "c3d"},
        {"plate_to_foot", {{"plate_1", "none"}, {"plate_2", "none"}, {"plate_3", "none"}}}}},
      {"options", {{"fit", {{"method", "none"}}}}}};
  const json unmapped = og::api::to_json(analysed(req));
  req["options"]["processing"] = "default";
  expect_default(unmapped, og::api::to_json(analysed(req)), "no_plate_under_a_foot");
  // A C3D without the lab's moments: Winter's sample with its plate.
  json winter = {
      {"subject",
       {{"height_m", og::api::default_gait().height_m},
        {"mass_kg", og::api::default_gait().mass_kg}}},
      {"kinematics",
       {{"format", "c3d"}, {"data_base64", og::test::base64(sample("winter_gait.c3d"))}}},
      {"grf", {{"format", "c3d"}}},
      {"options", {{"fit", {{"method", "none"}}}}}};
  const json plain = og::api::to_json(analysed(winter));
  winter["options"]["processing"] = "default";
  expect_default(plain, og::api::to_json(analysed(winter)), "no_lab_outputs");
}

}  // namespace

namespace {

// A C3D trial's request as auto sees it: kinematics at `rate_hz` frames over 1.2 s carrying the
// lab's Plug-in Gait moments, sent with its plates, no option given.
og::api::AnalysisRequest lab_trial_at(double rate_hz) {
  og::api::AnalysisRequest req;
  og::api::KinematicsInput k;
  const int frames = static_cast<int>(1.2 * rate_hz) + 1;
  for (int i = 0; i < frames; ++i) k.time_s.push_back(i / rate_hz);
  k.lab = og::api::LabResults{};
  k.lab->points = {{"moment.hip_r", "RHipMoment"}, {"moment.knee_r", "RKneeMoment"}};
  req.kinematics = k;
  req.grf_plates = og::api::PlateGrfInput{};
  return req;
}

TEST(PlateFiltering, AutoKeepsTheDefaultAtSixtyHertzOrFewerFrames) {
  // auto's frame-rate rule: at 2 x the preset's 30 Hz or fewer frames the lab's cut-off filters
  // nothing (Nyquist), so a file with the lab's moments and its plates keeps ours and says why;
  // above it the same request gets the lab's processing. Without the rule 50 and 60 Hz would
  // choose plug_in_gait.
  for (const double rate : {50.0, 60.0}) {
    const og::api::ProcessingChoice c = og::api::choose_processing(lab_trial_at(rate));
    EXPECT_EQ(c.requested, og::api::Processing::kAuto) << rate;
    EXPECT_EQ(c.ran, og::api::Processing::kDefault) << rate;
    EXPECT_EQ(c.decided_by, "frame_rate") << rate;
    char hz[48];
    std::snprintf(hz, sizeof hz, "%g Hz frames", rate);
    EXPECT_NE(c.reason.find(hz), std::string::npos) << c.reason;
    EXPECT_NE(c.reason.find("RHipMoment"), std::string::npos) << c.reason;
  }
  for (const double rate : {61.0, 100.0}) {
    const og::api::ProcessingChoice c = og::api::choose_processing(lab_trial_at(rate));
    EXPECT_EQ(c.ran, og::api::Processing::kPlugInGait) << rate;
    EXPECT_EQ(c.decided_by, "lab_outputs_with_plates") << rate;
  }
}

}  // namespace
