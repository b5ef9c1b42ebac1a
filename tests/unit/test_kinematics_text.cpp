// Clinic files (CSV, OpenSim .mot/.sto) in the request: formats, OpenSim signs, stride choice,
// every error with its field, and the shipped samples through the whole analysis.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/default_gait.hpp"
#include "analysis/pipeline.hpp"
#include "api/request_json.hpp"
#include "api/response_json.hpp"
#include "core/gait_events.hpp"
#include "core/vec2.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using og::api::RequestError;

const og::api::DefaultGait& winter() { return og::api::default_gait(); }
json subject() { return {{"height_m", 1.65}, {"mass_kg", 65.0}}; }
json no_fit() { return {{"fit", {{"method", "none"}}}}; }

json request(const json& kinematics) {
  return {{"subject", subject()}, {"kinematics", kinematics}, {"options", no_fit()}};
}
json file(const std::string& format, const std::string& text) {
  return {{"format", format}, {"text", text}};
}
og::api::KinematicsInput parsed(const json& kinematics) {
  return *og::api::parse_request(request(kinematics)).kinematics;
}
json analyze(const json& kinematics) {
  return og::api::to_json(og::api::analyze(og::api::parse_request(request(kinematics))));
}

// The error a request gets, from parsing or from the analysis.
RequestError error_of(const json& kinematics) {
  try {
    og::api::analyze(og::api::parse_request(request(kinematics)));
  } catch (const RequestError& e) {
    return e;
  }
  return RequestError("accepted", "<accepted>", "");
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string fixed(double v, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Winter's stride `strides` times as a segment-angle CSV with a time_s column.
std::string segment_csv(int strides, const std::string& suffix = "_deg") {
  const og::SegmentAngles a = og::repeat_stride(winter().angles, strides);
  std::string out = "time_s";
  for (const char* n : og::kSegmentNames) out += std::string(",") + n + suffix;
  out += "\n";
  for (std::size_t i = 0; i < a.time_s.size(); ++i) {
    out += fixed(a.time_s[i]);
    for (int s = 0; s < og::kSegmentCount; ++s)
      out.append(",").append(fixed(og::deg(a.angle_rad[s][i])));
    out += "\n";
  }
  return out;
}

// A small CSV of `rows` rows: header, then rows of `value`, the time column first.
std::string small_csv(const std::string& header, int rows, const std::string& row_tail) {
  std::string out = header + "\n";
  for (int i = 0; i < rows; ++i) out += fixed(0.01 * i, 2) + row_tail + "\n";
  return out;
}
const std::string kJointHeader = "time_s,trunk,hip_r,knee_r,ankle_r,hip_l,knee_l,ankle_l";
const std::string kJointRow = ",5,10,20,3,-10,5,2";

// An OpenSim file of constant coordinates (25 rows), with the given header lines and labels.
std::string mot(const std::string& header, const std::string& labels, const std::string& values,
                int rows = 25) {
  std::string out = header + "endheader\n" + labels + "\n";
  for (int i = 0; i < rows; ++i) out += fixed(0.01 * i, 3) + "\t" + values + "\n";
  return out;
}
const std::string kMotHeader = "Coordinates\nversion=1\ninDegrees=yes\n";
const std::string kMotLabels =
    "time\tpelvis_tilt\tpelvis_list\thip_flexion_r\thip_adduction_r\tknee_angle_r\tankle_angle_r"
    "\thip_flexion_l\tknee_angle_l\tankle_angle_l\tlumbar_extension\tsubtalar_angle_r";

double value_at(const og::api::KinematicsInput& k, const std::string& name, std::size_t i = 0) {
  return k.angles_deg.at(name).at(i);
}

TEST(KinematicsText, CsvOfSegmentAnglesIsARecording) {
  const auto k = parsed(file("csv", "# a comment\n" + segment_csv(2, "")));
  EXPECT_TRUE(k.recording);
  EXPECT_EQ(k.format, og::api::AngleFormat::kSegmentAngles);
  ASSERT_EQ(k.time_s.size(), 2 * (winter().angles.time_s.size() - 1) + 1);
  EXPECT_NEAR(value_at(k, "thigh_r"), og::deg(winter().angles.angle_rad[og::kThighR][0]), 1e-5);
  EXPECT_FALSE(k.events.has_value());
  // The "_deg" suffix is the same column.
  const auto d = parsed(file("csv", segment_csv(2, "_deg")));
  EXPECT_EQ(d.angles_deg.at("foot_l"), k.angles_deg.at("foot_l"));
}

TEST(KinematicsText, CsvOfJointAnglesInPercentIsOneStride) {
  std::string text =
      "percent_gait_cycle,trunk_deg,hip_r,knee_r,ankle_r,hip_l,knee_l,ankle_l,"
      "hip_x_m,hip_y_m\r\n";  // Windows line ends too
  for (int i = 0; i <= 20; ++i) text += std::to_string(5 * i) + ",5,10,20,3,-10,5,2,0.1,0.9\r\n";
  json kin = file("csv", text);
  kin["stride_time_s"] = 1.2;
  const auto k = parsed(kin);
  EXPECT_FALSE(k.recording);
  EXPECT_EQ(k.format, og::api::AngleFormat::kJointAngles);
  EXPECT_DOUBLE_EQ(k.time_s.back(), 1.2);
  EXPECT_DOUBLE_EQ(k.time_s[10], 0.6);
  EXPECT_EQ(k.hip_y_m.size(), 21u);
  EXPECT_DOUBLE_EQ(value_at(k, "knee_r", 3), 20.0);
}

TEST(KinematicsText, CsvCarriesMarkerLengths) {
  const auto table = [](const std::string& shank_value) {
    std::string text =
        "percent_gait_cycle,trunk,hip_r,knee_r,ankle_r,hip_l,knee_l,ankle_l,"
        "shank_r_marker_length_m,thigh_l_marker_length_m\n";
    for (int i = 0; i <= 20; ++i)
      text += std::to_string(5 * i) + ",5,10,20,3,-10,5,2," + shank_value + ",0.39\n";
    json kin = file("csv", text);
    kin["stride_time_s"] = 1.2;
    return kin;
  };
  const auto k = parsed(table("0.41"));
  ASSERT_EQ(k.marker_lengths_m.size(), 2u);
  EXPECT_EQ(k.marker_lengths_m.at("shank_r"), std::vector<double>(21, 0.41));
  EXPECT_EQ(k.marker_lengths_m.at("thigh_l"), std::vector<double>(21, 0.39));
  const RequestError e = error_of(table("0.01"));
  EXPECT_EQ(e.field, "kinematics.text");
  EXPECT_NE(std::string(e.what()).find("shank_r_marker_length_m"), std::string::npos) << e.what();
}

// OpenSim: every rotation about +z, counter-clockwise + in our sagittal view, as our angles.
TEST(KinematicsText, MotConvertsOpenSimSignsToSegmentAngles) {
  // Pelvis tilted 10 deg forward, lumbar extended 5; right hip flexed 30, knee flexed 20 (OpenSim
  // -20), ankle dorsiflexed 10; left hip extended 10, knee flexed 5, ankle plantarflexed 15.
  const std::string values = "-10\t2\t30\t4\t-20\t10\t-10\t-5\t-15\t5\t7";
  const auto k = parsed(file("mot", mot(kMotHeader, kMotLabels, values)));
  EXPECT_TRUE(k.recording);
  EXPECT_EQ(k.format, og::api::AngleFormat::kSegmentAngles);
  EXPECT_DOUBLE_EQ(value_at(k, "trunk"), -5.0);     // -10 + 5: leaning forward 5 deg
  EXPECT_DOUBLE_EQ(value_at(k, "thigh_r"), 20.0);   // -10 + 30: knee in front of the hip
  EXPECT_DOUBLE_EQ(value_at(k, "shank_r"), 0.0);    // 20 - 20: shank vertical
  EXPECT_DOUBLE_EQ(value_at(k, "foot_r"), 10.0);    // 0 + 10: toes up
  EXPECT_DOUBLE_EQ(value_at(k, "thigh_l"), -20.0);  // -10 - 10: knee behind the hip
  EXPECT_DOUBLE_EQ(value_at(k, "shank_l"), -25.0);
  EXPECT_DOUBLE_EQ(value_at(k, "foot_l"), -40.0);
  EXPECT_TRUE(k.hip_x_m.empty());
  EXPECT_EQ(k.ignored_columns,
            (std::vector<std::string>{"pelvis_list", "hip_adduction_r", "subtalar_angle_r"}));
  // The same in radians ("sto" is the same format), translations in m whatever inDegrees says.
  std::string rad_values;
  for (double v : {-10, 2, 30, 4, -20, 10, -10, -5, -15, 5, 7})
    rad_values += fixed(og::rad(v), 12) + "\t";
  const auto r =
      parsed(file("sto", mot("Coordinates\ninDegrees=no\n", kMotLabels + "\tpelvis_tx\tpelvis_ty",
                             rad_values + "1.5\t0.9")));
  for (const char* n : og::kSegmentNames) EXPECT_NEAR(value_at(r, n), value_at(k, n), 1e-9) << n;
  EXPECT_DOUBLE_EQ(r.hip_x_m[0], 1.5);
  EXPECT_DOUBLE_EQ(r.hip_y_m[0], 0.9);
}

TEST(KinematicsText, MotReadsOpenSim4CoordinatePaths) {
  const std::string labels =
      "time\t/jointset/ground_pelvis/pelvis_tilt/value\t/jointset/hip_r/hip_flexion_r/value\t"
      "/jointset/hip_r/hip_flexion_r/speed\t/jointset/knee_r/knee_angle_r/value\t"
      "/jointset/ankle_r/ankle_angle_r/value\t/jointset/hip_l/hip_flexion_l/value\t"
      "/jointset/knee_l/knee_angle_l/value\t/jointset/ankle_l/ankle_angle_l/value";
  const auto k = parsed(file("sto", mot(kMotHeader, labels, "-10\t30\t99\t-20\t10\t0\t0\t0")));
  EXPECT_DOUBLE_EQ(value_at(k, "thigh_r"), 20.0);
  EXPECT_EQ(k.ignored_columns, (std::vector<std::string>{"/jointset/hip_r/hip_flexion_r/speed"}));
}

// OpenSim 4 reads a file whose header's nRows disagrees with its rows: so do we, with a warning
// naming both counts; a header that agrees gives none.
TEST(KinematicsText, MotWhoseNRowsDisagreesIsReadWithAWarning) {
  const std::string values = "0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0";
  const auto count_warnings = [](const og::api::KinematicsInput& k) {
    return std::ranges::count_if(k.warnings,
                                 [](const auto& w) { return w.code == "n_rows_mismatch"; });
  };
  for (const int n_rows : {30, 22}) {
    const auto k = parsed(file(
        "mot", mot(kMotHeader + "nRows=" + std::to_string(n_rows) + "\n", kMotLabels, values)));
    EXPECT_EQ(k.time_s.size(), 25u);
    ASSERT_EQ(count_warnings(k), 1) << n_rows;
    const auto& w = *std::ranges::find_if(
        k.warnings, [](const auto& w) { return w.code == "n_rows_mismatch"; });
    EXPECT_NE(w.message.find("nRows=" + std::to_string(n_rows) + " but the file has 25 data rows"),
              std::string::npos)
        << w.message;
    EXPECT_EQ(w.field, "kinematics.text");
  }
  EXPECT_EQ(count_warnings(parsed(file("mot", mot(kMotHeader + "nRows=25\n", kMotLabels, values)))),
            0);
}

TEST(KinematicsText, EveryErrorNamesItsFieldLineAndColumn) {
  struct Case {
    const char* what;
    json kinematics;
    std::string field, code, message_part;
    int http_status;  // as server/ maps the kind: 400 bad request, 422 unprocessable
  };
  const auto csv = [](const std::string& text) { return file("csv", text); };
  std::string not_number = small_csv(kJointHeader, 25, kJointRow);
  not_number.replace(not_number.find(",10,20", not_number.find("0.02")), 3, ",1o");
  std::string not_increasing = small_csv(kJointHeader, 25, kJointRow);
  not_increasing.replace(not_increasing.find("0.05"), 4, "0.03");
  std::string bad_cells = small_csv(kJointHeader, 25, kJointRow);
  bad_cells.replace(bad_cells.find(",2\n0.08"), 2, "");
  const json events = {{"heel_strike_r_s", 0.0},
                       {"toe_off_l_s", 0.1},
                       {"heel_strike_l_s", 0.5},
                       {"toe_off_r_s", 0.6}};
  const json one_stride = file("csv", segment_csv(1));  // a recording of less than two strides
  json arrays = {{"format", "segment_angles"}, {"time_s", winter().angles.time_s}};
  for (int s = 0; s < og::kSegmentCount; ++s)
    arrays["angles_deg"][og::kSegmentNames[s]] =
        std::vector<double>(winter().angles.time_s.size(), 0.0);
  json with_index = file("csv", segment_csv(3));
  with_index["stride_index"] = 5;
  json negative_index = file("csv", segment_csv(3));
  negative_index["stride_index"] = -1;
  json index_and_events = file("csv", segment_csv(3));
  index_and_events["stride_index"] = 0;
  index_and_events["events"] = events;
  json array_index = arrays;
  array_index["stride_index"] = 0;
  json text_with_arrays = arrays;
  text_with_arrays["text"] = "time_s";
  json time_with_csv = file("csv", segment_csv(2));
  time_with_csv["time_s"] = json::array({0, 1});
  json events_without_stride = file("csv", segment_csv(2));
  events_without_stride["events"] = events;
  const json percent_without_stride = file(
      "csv", small_csv("percent_gait_cycle,trunk,thigh_r,shank_r,foot_r,thigh_l,shank_l,foot_l", 25,
                       ",1,2,3,4,5,6,7"));
  const Case cases[] = {
      {"unknown column", csv("time_s,trunk,hip_r,knee_rr,ankle_r\n"), "kinematics.text",
       "unknown_column", "line 1, column 4 (knee_rr): unknown column 'knee_rr'", 400},
      {"unknown column after comments", csv("# lab export\n\ntime_s,trunk,elbow\n"),
       "kinematics.text", "unknown_column", "line 3, column 3 (elbow)", 400},
      {"two angle sets", csv("time_s,trunk,hip_r,thigh_r\n"), "kinematics.text", "unknown_column",
       "line 1, column 4 (thigh_r): 'thigh_r' is a segment angle", 400},
      {"duplicate column", csv("time_s,trunk,hip_r,hip_r_deg\n"), "kinematics.text",
       "invalid_value", "column 4 (hip_r_deg): 'hip_r' appears twice", 400},
      {"missing time column", csv("trunk,hip_r,knee_r,ankle_r,hip_l,knee_l,ankle_l\n1,2,3,4,5,6,7"),
       "kinematics.text", "missing_column", "line 1: no time column", 400},
      {"missing angle column", csv("time_s,trunk,hip_r,knee_r,ankle_r,hip_l,knee_l\n"),
       "kinematics.text", "missing_column", "missing column 'ankle_l'", 400},
      {"hip path half given", csv(kJointHeader + ",hip_x_m\n"), "kinematics.text", "missing_column",
       "missing column 'hip_y_m'", 400},
      {"non-numeric cell", csv(not_number), "kinematics.text", "invalid_value",
       "line 4, column 3 (hip_r): '1o' is not a number", 400},
      {"empty cell", csv(kJointHeader + "\n0,1,2,3,,5,6,7\n"), "kinematics.text", "invalid_value",
       "line 2, column 5 (ankle_r): the cell is empty", 400},
      {"wrong cell count", csv(bad_cells), "kinematics.text", "invalid_value",
       "line 9: 7 cells, but the header has 8 columns", 400},
      {"time not increasing", csv(not_increasing), "kinematics.text", "invalid_value",
       "line 7, column 1 (time_s): time must be strictly increasing: 0.03 follows 0.04", 400},
      {"angle out of range", csv(small_csv(kJointHeader, 25, ",5,10,20,3,-10,5,700")),
       "kinematics.text", "invalid_value",
       "line 2, column 8 (ankle_l): 700 deg is outside -360 to 360", 400},
      {"empty file", csv("# nothing\n"), "kinematics.text", "missing_column", "no header row", 400},
      {"percent without stride time", percent_without_stride, "kinematics.stride_time_s",
       "missing_field", "required with a percent_gait_cycle column", 400},
      {"no endheader", file("mot", "inDegrees=yes\ntime\tpelvis_tilt\n"), "kinematics.text",
       "missing_column", "no 'endheader' line", 400},
      {"no inDegrees", file("mot", mot("Coordinates\n", kMotLabels, "0")), "kinematics.text",
       "missing_column", "no inDegrees=yes or inDegrees=no line", 400},
      {"missing coordinate",
       file("mot", mot(kMotHeader, "time\tpelvis_tilt\thip_flexion_r", "0\t0")), "kinematics.text",
       "missing_column", "line 5: missing column 'knee_angle_r'", 400},
      {"mot non-numeric",
       file("mot",
            kMotHeader + "endheader\n" + kMotLabels + "\n0\tx\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\n"),
       "kinematics.text", "invalid_value", "line 6, column 2 (pelvis_tilt): 'x' is not a number",
       400},
      {"unknown format", file("xls", "x"), "kinematics.format", "invalid_value", "csv or mot", 400},
      {"text missing", json{{"format", "csv"}}, "kinematics.text", "missing_field", "required",
       400},
      {"text with arrays", text_with_arrays, "kinematics.text", "invalid_value", "goes with", 400},
      {"arrays with csv", time_with_csv, "kinematics.time_s", "invalid_value", "array formats",
       400},
      {"stride_index with arrays", array_index, "kinematics.stride_index", "invalid_value",
       "one stride", 400},
      {"negative stride_index", negative_index, "kinematics.stride_index", "invalid_value",
       "between 0", 400},
      {"stride_index and events", index_and_events, "kinematics.stride_index", "invalid_value",
       "not both", 400},
      {"recording events without stride time", events_without_stride,
       "kinematics.events.stride_time_s", "missing_field", "required", 400},
      // Valid files whose gait cannot be analysed: 422.
      {"too few rows", csv(small_csv(kJointHeader, 19, kJointRow)), "kinematics.text",
       "too_few_samples", "19 data rows; at least 20 are needed", 422},
      {"no complete stride", one_stride, "kinematics", "no_complete_stride", "no complete stride",
       422},
      {"stride_index past the end", with_index, "kinematics.stride_index", "no_complete_stride",
       "has 2 complete strides", 422},
      {"arrays without detectable events", arrays, "kinematics", "events_not_detected",
       "give 'kinematics.events'", 422},
  };
  for (const auto& c : cases) {
    const RequestError e = error_of(c.kinematics);
    EXPECT_EQ(e.field, c.field) << c.what << ": " << e.what();
    EXPECT_EQ(e.code, c.code) << c.what << ": " << e.what();
    const auto kind =
        c.http_status == 422 ? og::api::ErrorKind::kUnprocessable : og::api::ErrorKind::kBadRequest;
    EXPECT_EQ(e.kind, kind) << c.what;
    EXPECT_NE(std::string(e.what()).find(c.message_part), std::string::npos)
        << c.what << ": '" << e.what() << "' lacks '" << c.message_part << "'";
  }
}

double rms_difference(const json& a, const json& b, const char* joint) {
  const auto& x = a["moments"]["inverse_dynamics_nm_per_kg"][joint];
  const auto& y = b["moments"]["inverse_dynamics_nm_per_kg"][joint];
  double sum = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sum += std::pow(x[i].get<double>() - y[i].get<double>(), 2);
  return std::sqrt(sum / static_cast<double>(x.size()));
}

constexpr const char* kJoints[] = {"ankle_r", "knee_r", "hip_r", "ankle_l", "knee_l", "hip_l"};

TEST(KinematicsText, StrideIndexPicksTheStride) {
  const double T = winter().events.stride_time_s;
  json kin = file("csv", segment_csv(3));
  const json first = analyze(kin);
  kin["stride_index"] = 1;
  const json second = analyze(kin);
  for (const json* r : {&first, &second}) {
    EXPECT_EQ((*r)["events"]["source"], "detected");
    EXPECT_EQ((*r)["events"]["complete_strides"], 2);
    EXPECT_NEAR((*r)["events"]["stride_time_s"].get<double>(), T, 1e-6);
  }
  EXPECT_EQ(first["events"]["stride_index"], 0);
  EXPECT_EQ(second["events"]["stride_index"], 1);
  // Heel strikes 0.04 s before T and 2T (see core/gait_events.hpp).
  EXPECT_NEAR(first["events"]["stride_start_s"].get<double>(), T - 0.038, 0.005);
  EXPECT_NEAR(second["events"]["stride_start_s"].get<double>() -
                  first["events"]["stride_start_s"].get<double>(),
              T, 1e-6);
  // The series repeat, so the two strides give the same moments.
  for (const char* j : kJoints) EXPECT_LT(rms_difference(first, second, j), 1e-3) << j;
}

// Winter's stride as segment-angle arrays without events, and his events as a response gives them.
json winter_segment_angles() {
  const auto& g = winter();
  json kin = {{"format", "segment_angles"}, {"time_s", g.angles.time_s}};
  for (int s = 0; s < og::kSegmentCount; ++s) {
    std::vector<double> v;
    for (double x : g.angles.angle_rad[s]) v.push_back(og::deg(x));
    kin["angles_deg"][og::kSegmentNames[s]] = v;
  }
  return kin;
}
json winter_events() {
  const auto& e = winter().events;
  return {{"heel_strike_r_s", e.heel_strike_r_s},
          {"toe_off_l_s", e.toe_off_l_s},
          {"heel_strike_l_s", e.heel_strike_l_s},
          {"toe_off_r_s", e.toe_off_r_s},
          {"stride_time_s", e.stride_time_s}};
}

TEST(KinematicsText, ArraysWithoutEventsAreDetected) {
  const auto& g = winter();
  json kin = winter_segment_angles();
  const json detected = analyze(kin);
  EXPECT_EQ(detected["events"]["source"], "detected");
  EXPECT_EQ(detected["events"]["heel_strike_r_s"], 0.0);
  EXPECT_NEAR(detected["events"]["toe_off_l_s"].get<double>(), g.events.toe_off_l_s, 0.03);
  EXPECT_NEAR(detected["events"]["heel_strike_l_s"].get<double>(), g.events.heel_strike_l_s, 0.045);
  EXPECT_NEAR(detected["events"]["toe_off_r_s"].get<double>(), g.events.toe_off_r_s, 0.03);
  kin["events"] = winter_events();  // as a response gives them
  const json given = analyze(kin);
  EXPECT_EQ(given["events"]["source"], "given");
  EXPECT_DOUBLE_EQ(given["events"]["toe_off_r_s"].get<double>(), g.events.toe_off_r_s);
}

// The default gait as segment-angle arrays with its true events, hip paths scaled by hip_scale
// (the left one too when asked) and its clock by time_scale.
json default_gait_arrays(double hip_scale, bool left_hip, double time_scale = 1.0) {
  const auto& g = winter();
  const auto scaled_by = [](const std::vector<double>& v, double scale) {
    std::vector<double> out;
    for (double x : v) out.push_back(x * scale);
    return out;
  };
  const auto scaled = [&](const std::vector<double>& v) { return scaled_by(v, hip_scale); };
  json arrays = {
      {"format", "segment_angles"},
      {"time_s", scaled_by(g.angles.time_s, time_scale)},
      {"hip_position_m", {{"x", scaled(g.angles.hip_x_m)}, {"y", scaled(g.angles.hip_y_m)}}},
      {"events",
       {{"heel_strike_r_s", 0.0},
        {"toe_off_l_s", g.events.toe_off_l_s * time_scale},
        {"heel_strike_l_s", g.events.heel_strike_l_s * time_scale},
        {"toe_off_r_s", g.events.toe_off_r_s * time_scale}}}};
  if (left_hip)
    arrays["left_hip_position_m"] = {{"x", scaled(g.angles.hip_l_x_m)},
                                     {"y", scaled(g.angles.hip_l_y_m)}};
  for (int s = 0; s < og::kSegmentCount; ++s) {
    std::vector<double> v;
    for (double x : g.angles.angle_rad[s]) v.push_back(og::deg(x));
    arrays["angles_deg"][og::kSegmentNames[s]] = v;
  }
  return arrays;
}

// The shipped samples (data/samples/, two strides of the default gait) against the same gait sent
// as segment-angle arrays with the true events.
TEST(KinematicsText, SampleFilesGiveTheMomentsOfTheArrays) {
  const auto& g = winter();
  const double T = g.events.stride_time_s;
  const json arrays = default_gait_arrays(1.0, false);
  const json reference = analyze(arrays);
  const fs::path samples = fs::path(ORTHOGAIT_SOURCE_DIR) / "data" / "samples";
  // The second stride of each file is the default gait's own samples; its events, in file time.
  const json events = {{"heel_strike_r_s", T},
                       {"toe_off_l_s", T + g.events.toe_off_l_s},
                       {"heel_strike_l_s", T + g.events.heel_strike_l_s},
                       {"toe_off_r_s", T + g.events.toe_off_r_s},
                       {"stride_time_s", T}};
  for (const char* name : {"winter_gait.csv", "winter_gait.mot"}) {
    const std::string text = slurp(samples / name);
    ASSERT_FALSE(text.empty()) << name;
    json kin = file(fs::path(name).extension() == ".csv" ? "csv" : "mot", text);
    kin["events"] = events;
    const json r = analyze(kin);
    EXPECT_EQ(r["events"]["source"], "given") << name;
    EXPECT_NEAR(r["events"]["stride_start_s"].get<double>(), T, 1e-9) << name;
    for (const char* j : kJoints) {
      const double rms = rms_difference(r, reference, j);
      std::printf("%s %s: RMS %.2e N m/kg against the arrays\n", name, j, rms);
      EXPECT_LT(rms, 0.02) << name << " " << j;
    }
    // Without events: detected, one complete stride (heel strikes 0.04 s before T and 2T).
    kin.erase("events");
    const json d = analyze(kin);
    EXPECT_EQ(d["events"]["source"], "detected") << name;
    EXPECT_EQ(d["events"]["complete_strides"], 1) << name;
    EXPECT_NEAR(d["events"]["stride_time_s"].get<double>(), T, 0.02) << name;
  }
  const json mot = analyze(file("mot", slurp(samples / "winter_gait.mot")));
  EXPECT_EQ(mot["kinematics"]["ignored_columns"].size(), 13u);  // list, rotation, tz, adduction...
}

// The default gait sent as arrays with both hip paths (scaled to the subject as the default
// analysis scales them: lengths by height, time by its square root) is the default analysis;
// with the right path only, the left stance changes (the left leg then hangs from the right
// hip's path).
TEST(KinematicsText, BothHipPathsGiveTheDefaultAnalysis) {
  // With the marker lengths too, the arrays are the default gait; without them, its rigid twin.
  const double length_scale = 1.65 / winter().height_m;
  json arrays = default_gait_arrays(length_scale, true, std::sqrt(length_scale));
  for (int s : {og::kThighR, og::kShankR, og::kThighL, og::kShankL})
    arrays["marker_lengths_m"][og::kSegmentNames[s]] = winter().angles.marker_length_m[s];
  const auto defaults_with = [&](const char* lengths) {
    json options = no_fit();
    options["segment_lengths"] = lengths;
    return og::api::to_json(
        og::api::analyze(og::api::parse_request({{"subject", subject()}, {"options", options}})));
  };
  const json defaults = defaults_with("markers");
  EXPECT_EQ(defaults["model"]["segment_lengths"], "markers");
  for (const char* j : kJoints) EXPECT_LT(rms_difference(analyze(arrays), defaults, j), 1e-6) << j;
  arrays.erase("marker_lengths_m");
  const json both = analyze(arrays);
  EXPECT_EQ(both["model"]["segment_lengths"], "rigid");
  const json rigid = defaults_with("rigid");
  for (const char* j : kJoints) EXPECT_LT(rms_difference(both, rigid, j), 1e-6) << j;
  arrays.erase("left_hip_position_m");
  const json right_only = analyze(arrays);
  EXPECT_GT(rms_difference(right_only, rigid, "ankle_l"), 0.05);
}

TEST(KinematicsText, SamplesAreWhatTheScriptMakes) {
  if (std::system("python3 --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  const fs::path root = ORTHOGAIT_SOURCE_DIR;
  const fs::path out = fs::temp_directory_path() / ("og_samples_" + std::to_string(::getpid()));
  const std::string cmd = "python3 '" + (root / "tools" / "make_samples.py").string() + "' '" +
                          (root / "data" / "winter_default_gait.csv").string() + "' '" +
                          out.string() + "' > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (const char* name :
       {"winter_gait.csv", "winter_gait.mot", "winter_gait_grf.mot", "winter_gait.trc"})
    EXPECT_EQ(slurp(out / name), slurp(root / "data" / "samples" / name))
        << name << " differs from what tools/make_samples.py makes";
  fs::remove_all(out);
}

}  // namespace

// Detected events move the stride's phases by a few samples (heel strikes 0.04 s early on
// Winter's gait). The recommendation may move with them, but not outside what the moments'
// uncertainty allows: each answer lies within the other's interval.
TEST(KinematicsText, DetectedEventsGiveTheGivenEventsAnswerWithinItsUncertainty) {
  json kin = winter_segment_angles();
  const json detected = analyze(kin)["stiffness"];
  kin["events"] = winter_events();
  const json given = analyze(kin)["stiffness"];
  const auto within = [](const json& k, const json& of) {
    const double x = k["recommended_k_nm_per_rad"].get<double>();
    return x >= of["interval_nm_per_rad"][0].get<double>() &&
           x <= of["interval_nm_per_rad"][1].get<double>();
  };
  EXPECT_TRUE(within(detected, given))
      << detected["recommended_k_nm_per_rad"] << " " << given["interval_nm_per_rad"];
  EXPECT_TRUE(within(given, detected))
      << given["recommended_k_nm_per_rad"] << " " << detected["interval_nm_per_rad"];
}
