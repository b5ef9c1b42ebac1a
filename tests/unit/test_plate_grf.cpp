// Force-plate files (OpenSim external loads in the lab frame) against the per-foot array form:
// the shipped sample pair (kinematics .mot + GRF .mot) gives the analysis that Winter's force
// plate gives as arrays relative to his ankle marker, within what filtering and the model's own
// ankle (rigid segments) change; plates go to the right foot; bad pairs are refused by field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/default_gait.hpp"
#include "analysis/pipeline.hpp"
#include "analysis/plate_contacts.hpp"
#include "api/response_json.hpp"
#include "formats/grf_text.hpp"
#include "request_helpers.hpp"

namespace {

using nlohmann::json;
using og::api::RequestError;

using og::test::sample;

const og::api::DefaultGait& winter() { return og::api::default_gait(); }

using og::test::second_stride_events;

json request(const json& grf, bool events = true) {
  json kin = {{"format", "mot"}, {"text", sample("winter_gait.mot")}};
  if (events) kin["events"] = second_stride_events();
  json r = {{"subject", {{"height_m", winter().height_m}, {"mass_kg", winter().mass_kg}}},
            {"kinematics", kin},
            {"options", {{"fit", {{"method", "none"}}}}}};
  if (!grf.is_null()) r["grf"] = grf;
  return r;
}

json plate_file(const json& extra = json::object()) {
  json g = {{"format", "mot"}, {"text", sample("winter_gait_grf.mot")}};
  g.update(extra);
  return g;
}

// Winter's force plate as the array form: relative to his ankle marker, NaN (null) off the floor.
json winter_arrays() {
  const auto& g = winter();
  json right;
  const auto series = [](const std::vector<double>& v) {
    json a = json::array();
    for (double x : v) a.push_back(std::isfinite(x) ? json(x) : json(nullptr));
    return a;
  };
  json pct = json::array();
  for (double t : g.angles.time_s) pct.push_back(100 * t / g.events.stride_time_s);
  return {{"right",
           {{"percent_gait_cycle", pct},
            {"fx_n", series(g.ref_fx_n)},
            {"fy_n", series(g.ref_fy_n)},
            {"cop_rel_ankle_x_m", series(g.ref_cop_x_m)},
            {"cop_rel_ankle_y_m", series(g.ref_cop_y_m)}}}};
}

using og::test::analysed;
using og::test::error_of;

double rms(const std::vector<double>& a, const std::vector<double>& b, double scale,
           const std::vector<bool>& where) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (where[i] && std::isfinite(a[i]) && std::isfinite(b[i]))
      sum += std::pow((a[i] - b[i]) / scale, 2), ++n;
  return n ? std::sqrt(sum / n) : 0.0;
}

TEST(PlateGrf, SampleFilesGiveTheAnalysisOfTheArrays) {
  const auto arrays = analysed(request(winter_arrays()));
  const auto file = analysed(request(plate_file()));
  const auto none = analysed(request(nullptr));
  ASSERT_EQ(file.plates.size(), 1u);  // plate 1's contact is in the first stride
  EXPECT_EQ(file.plates[0].plate, "2_ground_force");
  EXPECT_EQ(file.plates[0].foot, og::Side::kRight);
  EXPECT_EQ(file.plates[0].decided_by, "nearest_foot");
  std::vector<bool> stance;
  for (double t : file.time_s) stance.push_back(t <= file.events.toe_off_r_s);
  const double kg = winter().mass_kg, bw = kg * og::kGravity;
  std::printf("right stance, RMS N m/kg (GRF: BW): file vs arrays | kinematics only vs arrays\n");
  const char* names[] = {"ankle_r", "knee_r", "hip_r"};
  double sum = 0, sum0 = 0;
  for (int j = 0; j < 3; ++j) {
    const double d = rms(file.moments_nm[j], arrays.moments_nm[j], kg, stance);
    const double d0 = rms(none.moments_nm[j], arrays.moments_nm[j], kg, stance);
    std::printf("  %-8s %.3f | %.3f\n", names[j], d, d0);
    // The arrays are Winter's GRF as published; the file's force is filtered at the kinematics'
    // cutoff beside the plate's unloaded frames before its onset, as a filter over the recording
    // is, which takes out his heel-strike transient (fx 0.067 BW at the stride's first sample).
    // The hip, the longest lever on fx, keeps that in its first samples: 0.113 measured
    // (docs/stride_edges.md), 0.085 with the cut stride filtered as periodic before.
    EXPECT_LT(d, j == 2 ? 0.12 : 0.1) << names[j];
    EXPECT_LT(d, d0) << names[j] << ": the plate must do what the arrays do";
    sum += d, sum0 += d0;
  }
  // Kinematics alone now come near the plate at the ankle (0.13), not at the knee and hip.
  EXPECT_LT(sum, 0.5 * sum0);
  const double fy = rms(file.grf_right.fy_n, arrays.grf_right.fy_n, bw, stance);
  const double fx = rms(file.grf_right.fx_n, arrays.grf_right.fx_n, bw, stance);
  std::printf("  grf_r_fx %.3f\n  grf_r_fy %.3f\n", fx, fy);
  EXPECT_LT(fy, 0.05);
  EXPECT_LT(fx, 0.03);
  EXPECT_TRUE(std::find(file.bottom_up[0].begin(), file.bottom_up[0].end(), true) !=
              file.bottom_up[0].end());
  // The .mot's pelvis path stood in for the hip centre: said, since labs' files differ there.
  EXPECT_TRUE(
      std::any_of(file.warnings.begin(), file.warnings.end(),
                  [](const og::api::Warning& w) { return w.code == "hip_from_pelvis_origin"; }));
  // The response says where each contact went.
  const json r = og::api::to_json(file);
  EXPECT_EQ(r["grf"]["plates"][0]["foot"], "right");
}

// The default gait itself as arrays in the files' clock (its second stride): both hip paths and
// the marker lengths, so that the model's ankle is Winter's ankle marker, from which the file's
// CoP was placed. What then remains between the file and the arrays is the filter.
json winter_kinematics_at_second_stride() {
  const auto& g = winter();
  const double T = g.events.stride_time_s;
  json k = {{"format", "segment_angles"}, {"events", second_stride_events()}};
  for (double t : g.angles.time_s) k["time_s"].push_back(t + T);
  k["hip_position_m"] = {{"x", g.angles.hip_x_m}, {"y", g.angles.hip_y_m}};
  k["left_hip_position_m"] = {{"x", g.angles.hip_l_x_m}, {"y", g.angles.hip_l_y_m}};
  // The file's second stride is one step further on.
  const double step = g.angles.hip_x_m.back() - g.angles.hip_x_m.front();
  for (auto* path : {&k["hip_position_m"]["x"], &k["left_hip_position_m"]["x"]})
    for (auto& x : *path) x = x.get<double>() + step;
  for (int s = 0; s < og::kSegmentCount; ++s) {
    for (double a : g.angles.angle_rad[s])
      k["angles_deg"][og::kSegmentNames[s]].push_back(og::deg(a));
    if (!g.angles.marker_length_m[s].empty())
      k["marker_lengths_m"][og::kSegmentNames[s]] = g.angles.marker_length_m[s];
  }
  return k;
}

// docs/files.md's table: the file against the arrays, for the kinematics forms of the same stride.
TEST(PlateGrf, WhatSeparatesTheFileFromTheArrays) {
  const double kg = winter().mass_kg;
  json measured_lengths = request(nullptr);
  measured_lengths["subject"]["segment_lengths_m"] = {{"shank", *winter().lengths.shank_m},
                                                      {"thigh", *winter().lengths.thigh_m}};
  json markers = measured_lengths;
  markers["kinematics"] = winter_kinematics_at_second_stride();
  // The same markers as a .trc with the GRF .mot, and as one C3D trial with its plates.
  json trc = measured_lengths;
  trc["kinematics"] = {
      {"format", "trc"}, {"text", sample("winter_gait.trc")}, {"events", second_stride_events()}};
  json c3d = measured_lengths;
  c3d["kinematics"] = {{"format", "c3d"},
                       {"data_base64", og::test::base64(sample("winter_gait.c3d"))},
                       {"events", second_stride_events()}};
  const struct {
    const char* name;
    json base, file;
  } cases[] = {{".mot, lengths from height", request(nullptr), plate_file()},
               {".mot, Winter's segment lengths", measured_lengths, plate_file()},
               {"arrays with marker lengths", markers, plate_file()},
               {".trc markers, Winter's segment lengths", trc, plate_file()},
               {".c3d markers and plates, Winter's segment lengths", c3d, {{"format", "c3d"}}}};
  std::printf("| kinematics | ankle_r | knee_r | hip_r | fx_r | fy_r |\n");
  std::vector<double> worst;
  for (const auto& [name, base, file] : cases) {
    json with_arrays = base, with_file = base;
    with_arrays["grf"] = winter_arrays();
    with_file["grf"] = file;
    const auto a = analysed(with_arrays), f = analysed(with_file);
    std::vector<bool> stance;
    for (double t : f.time_s) stance.push_back(t <= f.events.toe_off_r_s);
    std::printf("| %s |", name);
    double w = 0;
    for (int j = 0; j < 3; ++j) {
      const double d = rms(f.moments_nm[j], a.moments_nm[j], kg, stance);
      std::printf(" %.3f |", d);
      w = std::max(w, d);
    }
    const double bw = kg * og::kGravity;
    std::printf(" %.3f | %.3f |\n", rms(f.grf_right.fx_n, a.grf_right.fx_n, bw, stance),
                rms(f.grf_right.fy_n, a.grf_right.fy_n, bw, stance));
    worst.push_back(w);
  }
  // The model's own ankle on Winter's marker leaves the filter alone: the smallest difference.
  EXPECT_LT(worst[2], worst[0]);
  EXPECT_LT(worst[2], 0.1);
  // The C3D trial is the .trc and the GRF .mot in one file: the same row.
  EXPECT_NEAR(worst[4], worst[3], 1e-3);
  EXPECT_LT(worst[4], 0.1);
}

TEST(PlateGrf, ADetectedStrideCutsThePlatesByTime) {
  const auto file = analysed(request(plate_file(), false));
  ASSERT_EQ(file.plates.size(), 1u);
  EXPECT_EQ(file.plates[0].plate, "2_ground_force");
  // The detected heel strike comes before the plate's first load: the contact starts after 0.
  EXPECT_GT(file.plates[0].start_s, 0.0);
  EXPECT_LT(file.plates[0].start_s, 0.1);
}

TEST(PlateGrf, AWrongMappingOrAMissingLabFrameIsRefused) {
  // The right foot's plate given to the left foot: its CoP lies far off the left foot.
  const auto wrong = error_of(request(
      plate_file({{"plate_to_foot", {{"1_ground_force", "none"}, {"2_ground_force", "left"}}}})));
  EXPECT_EQ(wrong.field, "grf.plate_to_foot");
  EXPECT_NE(std::string(wrong.what()).find("plate '2_ground_force' (left foot, given)"),
            std::string::npos)
      << wrong.what();
  EXPECT_EQ(wrong.kind, og::api::ErrorKind::kUnprocessable);
  const auto unmapped =
      error_of(request(plate_file({{"plate_to_foot", {{"2_ground_force", "right"}}}})));
  EXPECT_EQ(unmapped.field, "grf.plate_to_foot");
  EXPECT_NE(std::string(unmapped.what()).find("1_ground_force"), std::string::npos);
  const auto unknown = error_of(request(plate_file(
      {{"plate_to_foot",
        {{"1_ground_force", "right"}, {"2_ground_force", "right"}, {"3_ground_force", "left"}}}})));
  EXPECT_EQ(unknown.field, "grf.plate_to_foot.3_ground_force");
  // Without kinematics, or without a hip path, the lab frame is unknown.
  json alone = request(plate_file());
  alone.erase("kinematics");
  EXPECT_EQ(error_of(alone).field, "grf.format");
  json arrays = request(plate_file());
  arrays["kinematics"] = {{"format", "csv"}, {"text", sample("winter_gait.csv")}};
  EXPECT_EQ(error_of(arrays).code, "accepted");  // the CSV carries hip_x_m, hip_y_m
  std::string no_hip = sample("winter_gait.mot");
  for (const char* label : {"\tpelvis_tx", "\tpelvis_ty"})
    no_hip.replace(no_hip.find(label), std::string(label).size(), "\tpelvis_xx");
  json without = request(plate_file());
  without["kinematics"]["text"] = no_hip;
  EXPECT_EQ(error_of(without).code, "grf_needs_hip_path");
}

// A plate that never unloads (here plate 1 with 30 N added to every row, as an unremoved zero
// offset gives) carries no foot's stance, which ends within every stride: not put under the
// nearest foot, but left out, the warning naming the plate and its least force (the analysis
// as with it mapped to none). Mapped to a foot by the request, it is refused.
TEST(PlateGrf, APlateLoadedInEveryFrameIsLeftOutOrRefusedByName) {
  std::istringstream in(sample("winter_gait_grf.mot"));
  std::string text, line;
  std::size_t vy = std::string::npos;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream cut(line);
    for (std::string c; std::getline(cut, c, '\t');) cells.push_back(c);
    if (vy == std::string::npos) {
      const auto it = std::find(cells.begin(), cells.end(), "1_ground_force_vy");
      if (it != cells.end()) vy = static_cast<std::size_t>(it - cells.begin());
    } else if (cells.size() > vy) {
      cells[vy] = std::to_string(std::stod(cells[vy]) + 30.0);
      line.clear();
      for (const auto& c : cells) line += (line.empty() ? "" : "\t") + c;
    }
    text += line + "\n";
  }
  ASSERT_NE(vy, std::string::npos);
  const auto r = og::test::analysed(request(plate_file({{"text", text}})));
  const auto w = std::find_if(r.warnings.begin(), r.warnings.end(),
                              [](const auto& w) { return w.code == "plate_left_out"; });
  ASSERT_NE(w, r.warnings.end());
  EXPECT_NE(w->message.find("plate '1_ground_force' carries at least 30.000 N"), std::string::npos)
      << w->message;
  for (const auto& a : r.plates)
    if (a.plate == "1_ground_force") {
      EXPECT_EQ(a.decided_by, "left_out");
      EXPECT_FALSE(a.foot);
    }
  const auto none = og::test::analysed(request(
      plate_file({{"text", text},
                  {"plate_to_foot", {{"1_ground_force", "none"}, {"2_ground_force", "right"}}}})));
  for (std::size_t i = 0; i < r.time_s.size(); ++i)
    for (int j = 0; j < 6; ++j) ASSERT_DOUBLE_EQ(r.moments_nm[j][i], none.moments_nm[j][i]);
  const auto e = error_of(request(
      plate_file({{"text", text},
                  {"plate_to_foot", {{"1_ground_force", "left"}, {"2_ground_force", "right"}}}})));
  EXPECT_EQ(e.code, "plate_never_unloaded") << e.what();
  EXPECT_EQ(e.field, "grf.plate_to_foot");
  EXPECT_NE(std::string(e.what()).find("plate '1_ground_force' carries at least 30.000 N"),
            std::string::npos)
      << e.what();
}

// A contact whose centre of pressure lies further from the nearest foot than a foot is long is no
// foot's (gait-pig-nz's plate_3, loaded by cross-talk with no foot on it, beside the right foot's
// own plate): here plate 1 carries 60 N 1.5 m behind the right foot's plate-2 stance for 0.15 s of
// the second stride. Put under the nearest foot, it passed every check on that foot's summed
// series; now that contact alone is left out, said so, and the analysis is the one with it
// mapped to none.
// Winter's sample plate file with plate 1 (idle in the second stride) carrying fy_n from from_s
// to to_s (the file's clock, rows within), its CoP dx_m ahead of plate 2's.
std::string with_load_on_plate_1(double from_s, double to_s, double fy_n, double dx_m) {
  std::istringstream in(sample("winter_gait_grf.mot"));
  std::string text, line;
  bool data = false;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream cut(line);
    for (std::string c; std::getline(cut, c, '\t');) cells.push_back(c);
    if (data && cells.size() == 19 && std::stod(cells[0]) >= from_s &&
        std::stod(cells[0]) <= to_s) {
      cells[2] = std::to_string(fy_n), cells[4] = std::to_string(std::stod(cells[10]) + dx_m);
      line.clear();
      for (const auto& c : cells) line += (line.empty() ? "" : "\t") + c;
    }
    data = data || line.starts_with("time\t");
    text += line + "\n";
  }
  return text;
}

TEST(PlateGrf, AContactFurtherFromEveryFootThanAFootIsLongIsLeftOut) {
  const double t0 = winter().events.stride_time_s + 0.2;
  const std::string text = with_load_on_plate_1(t0, t0 + 0.15, 60, -1.5);
  const auto r = og::test::analysed(request(plate_file({{"text", text}})));
  const auto w = std::find_if(r.warnings.begin(), r.warnings.end(),
                              [](const auto& w) { return w.code == "plate_left_out"; });
  ASSERT_NE(w, r.warnings.end());
  EXPECT_NE(w->message.find("plate '1_ground_force' from"), std::string::npos) << w->message;
  EXPECT_NE(w->message.find("further than the foot is long"), std::string::npos) << w->message;
  int left_out = 0;
  for (const auto& a : r.plates)
    if (a.plate == "1_ground_force") left_out += a.decided_by == "left_out" && !a.foot;
  EXPECT_EQ(left_out, 1);
  const auto none = og::test::analysed(request(
      plate_file({{"text", text},
                  {"plate_to_foot", {{"1_ground_force", "none"}, {"2_ground_force", "right"}}}})));
  for (std::size_t i = 0; i < r.time_s.size(); ++i)
    for (int j = 0; j < 6; ++j) ASSERT_DOUBLE_EQ(r.moments_nm[j][i], none.moments_nm[j][i]);
  // Without the far load, nothing is left out.
  const auto plain = og::test::analysed(request(plate_file()));
  for (const auto& a : plain.plates) EXPECT_NE(a.decided_by, "left_out") << a.plate;
}

// A plate's load is a foot's contact only if it can be a stance (plate_contacts.hpp): MH's plate_1
// reads 20-62 N for 18 and 64 ms while the left foot swings over it. Here plate 1, mapped to the
// left foot, carries 60 N in that foot's swing of the second stride: for 0.03 s (two of the file's
// rows), shorter than any stance, it is no contact at all; for 0.15 s, longer than a stance can
// be short but wholly in the swing by the events, it is left out and said so. Either way the
// analysis is the one without that load: taken as contacts, both gave the swinging foot a
// ground force.
TEST(PlateGrf, APlateLoadInTheFootsSwingIsNoContact) {
  const auto& e = winter().events;
  const double swing_s = e.stride_time_s + 0.5 * (e.toe_off_l_s + e.heel_strike_l_s);
  const json mapping = {{"1_ground_force", "left"}, {"2_ground_force", "right"}};
  const auto plain = analysed(request(plate_file({{"plate_to_foot", mapping}})));
  for (const double length_s : {0.03, 0.15}) {
    SCOPED_TRACE(length_s);
    const std::string text = with_load_on_plate_1(swing_s, swing_s + length_s, 60, 0);
    const auto r = analysed(request(plate_file({{"text", text}, {"plate_to_foot", mapping}})));
    for (std::size_t i = 0; i < r.time_s.size(); ++i)
      for (int j = 0; j < 6; ++j) ASSERT_DOUBLE_EQ(r.moments_nm[j][i], plain.moments_nm[j][i]);
    int on_plate_1 = 0, left_out = 0;
    for (const auto& a : r.plates)
      if (a.plate == "1_ground_force") ++on_plate_1, left_out += a.decided_by == "left_out";
    const auto w = std::find_if(r.warnings.begin(), r.warnings.end(),
                                [](const auto& w) { return w.code == "plate_left_out"; });
    if (length_s < og::api::kShortestStanceS) {
      EXPECT_EQ(on_plate_1, 0);
      EXPECT_EQ(w, r.warnings.end());
      continue;
    }
    EXPECT_EQ(left_out, 1);
    ASSERT_NE(w, r.warnings.end());
    EXPECT_NE(w->message.find("in its swing by the events"), std::string::npos) << w->message;
  }
}

// A stated mass three times the subject's makes every plate carry a third of a body weight: that is
// the request's fault, not one plate's, so the refusal stands (it is not turned into a
// kinematics-only analysis with every plate left out).
TEST(PlateGrf, AWrongBodyMassStillRefusesWhenNoPlateWouldBeLeft) {
  json req = request(plate_file());
  req["subject"]["mass_kg"] = 3 * winter().mass_kg;
  const auto e = error_of(req);
  EXPECT_EQ(e.code, "implausible_grf") << e.what();
  EXPECT_NE(std::string(e.what()).find("is subject.mass_kg right?"), std::string::npos) << e.what();
}

TEST(PlateGrf, FileErrorsNameTheLineAndColumn) {
  const std::string head = "grf\nendheader\n";
  const auto error = [](const std::string& text) {
    try {
      og::api::parse_grf_mot(text);
    } catch (const RequestError& e) {
      EXPECT_EQ(e.field, "grf.text");
      return std::string(e.what());
    }
    return std::string("<accepted>");
  };
  std::string rows;
  for (int i = 0; i < 25; ++i) rows += std::to_string(0.01 * i) + "\t1\t2\t3\t4\n";
  EXPECT_NE(error(head + "time\tground_force_vx\tground_force_vy\tground_force_px\n" + rows)
                .find("line 3"),
            std::string::npos);
  EXPECT_NE(error(head + "time\tforce\n" + rows).find("no force plate"), std::string::npos);
  EXPECT_NE(
      error(head + "time\tground_force_vx\tground_force_vy\tground_force_px\tground_force_py\n" +
            rows + "0.3\t1\tx\t3\t4\n")
          .find("line 29, column 3 (ground_force_vy)"),
      std::string::npos);
  EXPECT_NE(error("time\tground_force_vx\n").find("endheader"), std::string::npos);
  const auto ok = og::api::parse_grf_mot(
      head +
      "time\tl_ground_force_vx\tl_ground_force_vy\tl_ground_force_px\tl_ground_force_py"
      "\tl_ground_torque_z\n" +
      [&] {
        std::string r;
        for (int i = 0; i < 25; ++i) r += std::to_string(0.01 * i) + "\t1\t2\t3\t4\t5\n";
        return r;
      }());
  ASSERT_EQ(ok.plates.size(), 1u);
  EXPECT_EQ(ok.plates[0].name, "l_ground_force");
  // Its torque about z is folded into the point (x + Tz/fy: 3 + 5/2), as OpenSim's ID applies it.
  EXPECT_TRUE(ok.ignored_columns.empty());
  EXPECT_EQ(ok.plates[0].cop_x_m[0], 5.5);
}

}  // namespace
