// Marker files (.trc): Winter's Appendix A raw marker coordinates (A.1) give his published joint
// angles (A.4), and bad files are refused naming the line, the column and the marker.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "analysis/default_gait.hpp"
#include "c3d_writer.hpp"
#include "core/periodic_lowpass.hpp"
#include "formats/c3d_input.hpp"
#include "formats/marker_kinematics.hpp"
#include "request_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using og::api::RequestError;

const fs::path kWinter = fs::path(ORTHOGAIT_SOURCE_DIR) / ".." / "shared" / "data" / "winter";

std::vector<std::vector<std::string>> csv_rows(const fs::path& p) {
  std::ifstream f(p);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(f, line);) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

// Winter's A.1 (cm, x forward, y up) as a .trc in mm with his marker names.
std::string winter_trc() {
  const auto rows = csv_rows(kWinter / "winter_A1_raw_coordinates.csv");
  const char* markers[] = {"rib", "hip", "knee", "fibula", "ankle", "heel", "mt5", "toe"};
  std::string out =
      "PathFileType\t4\t(X/Y/"
      "Z)\twinter_a1.trc\nDataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
      "69.9\t69.9\t";
  out.append(std::to_string(rows.size() - 1)).append("\t8\tmm\nFrame#\tTime");
  for (const char* m : markers) out.append("\t").append(m).append("\t\t");
  out += "\n\t";
  for (int i = 1; i <= 8; ++i)
    for (const char* axis : {"\tX", "\tY", "\tZ"}) out.append(axis).append(std::to_string(i));
  out += "\n\n";
  for (std::size_t r = 1; r < rows.size(); ++r) {
    out.append(rows[r][0]).append("\t").append(rows[r][1]);
    for (int m = 0; m < 8; ++m)
      out.append("\t")
          .append(std::to_string(10 * std::stod(rows[r][2 + 2 * m])))
          .append("\t")
          .append(std::to_string(10 * std::stod(rows[r][3 + 2 * m])))
          .append("\t0");
    out += "\n";
  }
  return out;
}

TEST(MarkerKinematics, WinterA1MarkersGiveHisA4JointAngles) {
  if (!fs::exists(kWinter / "winter_A1_raw_coordinates.csv"))
    GTEST_SKIP() << "no ../shared/data/winter beside the project";
  const auto markers = og::api::parse_trc(winter_trc());
  const auto mk = og::api::kinematics_from_markers(markers, false);
  ASSERT_EQ(mk.sides, std::vector<std::string>{"right"});
  const auto& a = mk.kinematics.angles_deg;
  // One stride, right heel contact (frame 28) to the next (97), filtered as the analysis filters
  // (periodic, 6 Hz), against A.4 on the same frames.
  const std::size_t first = 27, last = 96;
  const double period = markers.time_s[last] - markers.time_s[first];
  const auto filtered = [&](const std::string& name, std::size_t i) {
    const std::vector<double> cycle(a.at(name).begin() + first, a.at(name).begin() + last + 1);
    return og::PeriodicSignal(cycle, period, 6.0)
        .at(markers.time_s[i] - markers.time_s[first])
        .value;
  };
  const auto a4 = csv_rows(kWinter / "winter_A4_joint_angles.csv");
  double sum[3] = {0, 0, 0};
  for (std::size_t i = first; i <= last; ++i) {
    const double thigh = filtered("thigh_r", i), shank = filtered("shank_r", i);
    const double ours[3] = {filtered("foot_r", i) + mk.foot_zero_deg[0] - shank, thigh - shank,
                            thigh - filtered("trunk", i)};
    for (int j = 0; j < 3; ++j)  // A.4 columns: ankle 3, knee 6, hip 9
      sum[j] += std::pow(ours[j] - std::stod(a4[i + 1][3 + 3 * j]), 2);
  }
  const char* names[] = {"ankle", "knee", "hip"};
  for (int j = 0; j < 3; ++j) {
    const double rms = std::sqrt(sum[j] / static_cast<double>(last - first + 1));
    std::printf("A.1 markers -> A.4 %s: RMS %.2f deg\n", names[j], rms);
    EXPECT_LE(rms, 1.0) << names[j];
  }
}

// Winter's A.1 as a C3D trial (mm, Z up, walking along +X, 16-bit integers at 0.1 mm as old
// systems stored them, the MIPS byte order) reads as the same markers: the same segment angles
// as the .trc to within the integers' 0.1 mm.
TEST(MarkerKinematics, WinterA1AsC3dGivesTheAnglesOfTheTrc) {
  if (!fs::exists(kWinter / "winter_A1_raw_coordinates.csv"))
    GTEST_SKIP() << "no ../shared/data/winter beside the project";
  const auto rows = csv_rows(kWinter / "winter_A1_raw_coordinates.csv");
  og::test::C3dTrial t;
  t.processor = og::test::C3dProcessor::kMips;
  t.floats = false;
  t.point_scale = 0.1;
  t.rate_hz = 69.9;
  t.point_labels = {"rib", "hip", "knee", "fibula", "ankle", "heel", "mt5", "toe"};
  for (std::size_t r = 1; r < rows.size(); ++r) {
    std::vector<std::optional<std::array<double, 3>>> frame;
    for (int m = 0; m < 8; ++m)
      frame.push_back(std::array<double, 3>{10 * std::stod(rows[r][2 + 2 * m]), 150,
                                            10 * std::stod(rows[r][3 + 2 * m])});
    t.frames.push_back(frame);
  }
  const std::string field = "kinematics.data_base64";
  const auto c3d =
      og::api::markers_from_c3d(og::api::read_c3d(og::test::c3d_file(t), field), field);
  EXPECT_EQ(c3d.axes.text(), "forward +X, up +Z");
  const auto from_c3d =
      og::api::kinematics_from_landmarks(c3d.time_s, c3d.landmarks, false, "kinematics.text");
  const auto from_trc = og::api::kinematics_from_markers(og::api::parse_trc(winter_trc()), false);
  double worst = 0;
  for (const auto& [name, angles] : from_trc.kinematics.angles_deg) {
    const auto& other = from_c3d.kinematics.angles_deg.at(name);
    ASSERT_EQ(other.size(), angles.size());
    for (std::size_t i = 0; i < angles.size(); ++i)
      worst = std::max(worst, std::abs(other[i] - angles[i]));
  }
  std::printf("Winter A.1 as C3D vs .trc: segment angles within %.1e deg\n", worst);
  EXPECT_LT(worst, 0.05);
}

// The shipped .trc (the default gait's markers, two strides) analysed with its second stride's
// events is the default analysis: the markers carry its angles, both hip paths and the lengths.
TEST(MarkerKinematics, TheSampleTrcGivesTheDefaultAnalysis) {
  const auto& e = og::api::default_gait().events;
  const double T = e.stride_time_s;
  const nlohmann::json subject = {{"height_m", og::api::default_gait().height_m},
                                  {"mass_kg", og::api::default_gait().mass_kg}};
  const nlohmann::json options = {{"fit", {{"method", "none"}}}};
  // The default analysis's lengths are the height's: the .trc's twin keeps them (markers: the
  // height's lengths, stretched as the markers), not its own measured ones (recording).
  nlohmann::json trc_options = options;
  trc_options["segment_lengths"] = "markers";
  const nlohmann::json trc = {{"subject", subject},
                              {"options", trc_options},
                              {"kinematics",
                               {{"format", "trc"},
                                {"text", og::test::sample("winter_gait.trc")},
                                {"events",
                                 {{"heel_strike_r_s", T},
                                  {"toe_off_l_s", T + e.toe_off_l_s},
                                  {"heel_strike_l_s", T + e.heel_strike_l_s},
                                  {"toe_off_r_s", T + e.toe_off_r_s},
                                  {"stride_time_s", T}}}}}};
  const auto from_markers = og::test::analysed(trc);
  const auto reference = og::test::analysed({{"subject", subject}, {"options", options}});
  EXPECT_TRUE(from_markers.segments_follow_markers);
  double sum = 0;
  int n = 0;
  for (int j = 0; j < og::kJointCount; ++j)
    for (std::size_t i = 0; i < reference.time_s.size(); ++i, ++n)
      sum += std::pow((from_markers.moments_nm[j][i] - reference.moments_nm[j][i]) /
                          og::api::default_gait().mass_kg,
                      2);
  const double rms = std::sqrt(sum / n);
  std::printf("winter_gait.trc vs the default analysis: moments RMS %.4f N m/kg\n", rms);
  EXPECT_LT(rms, 0.02);
}

TEST(MarkerKinematics, BadFilesNameTheLineColumnAndMarker) {
  const std::string head =
      "PathFileType\t4\t(X/Y/Z)\tx.trc\nDataRate\tUnits\n100\tmm\nFrame#\tTime\tRHEE\t\t\n"
      "\t\tX1\tY1\tZ1\n\n";
  std::string rows;
  for (int i = 0; i < 25; ++i)
    rows += std::to_string(i + 1) + "\t" + std::to_string(0.01 * i) + "\t1\t2\t3\n";
  const auto error = [](const std::string& text) {
    try {
      og::api::kinematics_from_markers(og::api::parse_trc(text));
    } catch (const RequestError& e) {
      EXPECT_EQ(e.field, "kinematics.text");
      return std::string(e.what());
    }
    return std::string("<accepted>");
  };
  EXPECT_NE(error(head + rows).find("no right-side marker for trunk_top"), std::string::npos);
  EXPECT_NE(error(head + rows + "26\t0.3\t\t2\t3\n").find("line 32, column 3 (RHEE)"),
            std::string::npos);
  EXPECT_NE(error("Frame#\tTime\n").find("PathFileType"), std::string::npos);
  std::string metres = head;
  metres.replace(metres.find("\tmm"), 3, "\tft");
  EXPECT_NE(error(metres + rows).find("Units must be mm, cm or m"), std::string::npos);
  // Through a request: the format is trc.
  const nlohmann::json req = {{"subject", {{"height_m", 1.6}, {"mass_kg", 60}}},
                              {"kinematics", {{"format", "trc"}, {"text", head + rows}}}};
  EXPECT_EQ(og::test::error_of(req).code, "missing_column");
}

}  // namespace

namespace {

// A tab-separated file's numeric cells in the columns `negate` (0-based) of every row after the
// first `header` lines, negated: the shipped files walked the other way.
std::string with_columns_negated(const std::string& text, std::size_t header,
                                 const std::function<bool(std::size_t)>& negate) {
  std::istringstream in(text);
  std::string line, out;
  for (std::size_t n = 0; std::getline(in, line); ++n) {
    if (n >= header && !line.empty()) {
      std::string row;
      std::size_t c = 0, start = 0;
      for (std::size_t end;; start = end + 1, ++c) {
        end = line.find('\t', start);
        std::string cell = line.substr(start, end == std::string::npos ? end : end - start);
        if (negate(c) && !cell.empty()) cell = cell[0] == '-' ? cell.substr(1) : "-" + cell;
        row += (c ? "\t" : "") + cell;
        if (end == std::string::npos) break;
      }
      line = row;
    }
    out += line + "\n";
  }
  return out;
}

nlohmann::json trc_with_plates(const std::string& trc, const std::string& grf) {
  return {{"subject", {{"height_m", 1.73}, {"mass_kg", 56.7}}},
          {"options", {{"fit", {{"method", "none"}}}}},
          {"kinematics", {{"format", "trc"}, {"text", trc}}},
          {"grf", {{"format", "mot"}, {"text", grf}}}};
}

}  // namespace

// Labs walk both ways. The shipped .trc and its plates turned 180 deg about up (every X, the
// plates' vx and px negated) walk towards -X: read with the lab frame turned back, they give the
// same moments, and the warning says so (before, the trial was refused: "the right hip moves
// towards -X").
TEST(MarkerKinematics, AWalkTowardsMinusXGivesTheSameMomentsAsTowardsPlusX) {
  const std::string trc = og::test::sample("winter_gait.trc");
  const std::string grf = og::test::sample("winter_gait_grf.mot");
  // .trc: Frame#, Time, then X, Y, Z per marker; data from line 6 (after the blank line 6).
  const std::string trc_turned =
      with_columns_negated(trc, 6, [](std::size_t c) { return c >= 2 && (c - 2) % 3 == 0; });
  std::size_t header = 0;
  {
    std::istringstream in(grf);
    std::string line;
    while (std::getline(in, line) && line != "endheader") ++header;
    header += 2;  // endheader and the column names
  }
  // time, then per plate vx vy vz px py pz (plates 1 and 2), then torques
  const std::string grf_turned = with_columns_negated(
      grf, header, [](std::size_t c) { return c == 1 || c == 4 || c == 7 || c == 10; });
  const auto plus = og::test::analysed(trc_with_plates(trc, grf));
  const auto minus = og::test::analysed(trc_with_plates(trc_turned, grf_turned));
  EXPECT_TRUE(std::any_of(minus.warnings.begin(), minus.warnings.end(),
                          [](const auto& w) { return w.code == "walking_towards_minus_x"; }));
  ASSERT_EQ(minus.plates.size(), plus.plates.size());
  double worst = 0;
  for (int j = 0; j < og::kJointCount; ++j)
    for (std::size_t i = 0; i < plus.time_s.size(); ++i)
      worst = std::max(worst, std::abs(minus.moments_nm[j][i] - plus.moments_nm[j][i]));
  std::printf("winter_gait walked towards -X against +X: largest moment difference %.2e N m\n",
              worst);
  EXPECT_LT(worst, 1e-6);
}

// A trial in which the subject stands (every frame the shipped .trc's first) is refused as
// one that does not walk, with the hip's travel: not as walking the wrong way.
TEST(MarkerKinematics, AStandingTrialIsRefusedAsNotWalking) {
  og::api::MarkerTrajectories m = og::api::parse_trc(og::test::sample("winter_gait.trc"));
  for (auto& [name, path] : m.xy_m)
    for (std::size_t i = 0; i < path.size(); ++i)
      path[i] = path[0] + og::Vec2(-0.0001 * static_cast<double>(i), 0);
  try {
    og::api::kinematics_from_markers(m);
    ADD_FAILURE() << "accepted";
  } catch (const RequestError& e) {
    EXPECT_EQ(e.code, "not_walking");
    EXPECT_NE(std::string(e.what()).find("does not walk"), std::string::npos) << e.what();
  }
}

namespace {

// A tab-separated file's numeric cells in the columns `shift` of every row after the first
// `header` lines, less `per_second` times the row's time (column `time`): the recording seen from
// a frame moving forward at that speed, as a treadmill's lab sees the walk.
std::string with_columns_moving(const std::string& text, std::size_t header, std::size_t time,
                                const std::function<bool(std::size_t)>& shift, double per_second) {
  std::istringstream in(text);
  std::string line, out;
  for (std::size_t n = 0; std::getline(in, line); ++n) {
    if (n >= header && !line.empty()) {
      std::vector<std::string> cells;
      for (std::size_t start = 0, end;; start = end + 1) {
        end = line.find('\t', start);
        cells.push_back(line.substr(start, end == std::string::npos ? end : end - start));
        if (end == std::string::npos) break;
      }
      const double t = std::stod(cells[time]);
      line.clear();
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if (shift(c) && !cells[c].empty()) {
          char buf[64];
          std::snprintf(buf, sizeof buf, "%.9f", std::stod(cells[c]) - per_second * t);
          cells[c] = buf;
        }
        line += (c ? "\t" : "") + cells[c];
      }
    }
    out += line + "\n";
  }
  return out;
}

// The largest moment difference, N m, between two analyses of one stride.
double largest_difference_nm(const og::api::AnalysisResult& a, const og::api::AnalysisResult& b) {
  double worst = 0;
  for (int j = 0; j < og::kJointCount; ++j)
    for (std::size_t i = 0; i < a.time_s.size() && i < b.time_s.size(); ++i)
      worst = std::max(worst, std::abs(a.moments_nm[j][i] - b.moments_nm[j][i]));
  return worst;
}

// The shipped .trc and its plates seen from a frame moving at the walk's mean speed (the right
// hip's travel over the recording): a treadmill trial, whose hip stays put while the heels swing
// fore and aft. It is analysed, with the warning treadmill_walking, and gives the overground
// moments: a frame moving at a constant speed changes no acceleration and no force. From the
// markers alone to 1e-6 N m; with the plates to 1.2 N m of 113 (measured), because on the belt
// the centre of pressure runs back through each stance at the belt's speed and its low-pass
// (docs/plate_filtering.md) then differs at the contact's edges.
TEST(MarkerKinematics, ATreadmillTrialIsAnalysedAsTheSameWalkOverTheFloor) {
  const std::string trc = og::test::sample("winter_gait.trc");
  const std::string grf = og::test::sample("winter_gait_grf.mot");
  const og::api::MarkerTrajectories m = og::api::parse_trc(trc);
  const auto& hip = m.xy_m.at("RGT");
  const double speed = (hip.back().x() - hip.front().x()) / (m.time_s.back() - m.time_s.front());
  ASSERT_GT(speed, 1.0);  // m/s: Winter's subject walks
  std::size_t header = 0;
  {
    std::istringstream in(grf);
    std::string line;
    while (std::getline(in, line) && line != "endheader") ++header;
    header += 2;
  }
  const std::string trc_belt = with_columns_moving(
      trc, 6, 1, [](std::size_t c) { return c >= 2 && (c - 2) % 3 == 0; }, speed * 1000);
  const std::string grf_belt = with_columns_moving(
      grf, header, 0, [](std::size_t c) { return c == 4 || c == 10; }, speed);
  nlohmann::json floor_req = trc_with_plates(trc, grf), belt_req = trc_with_plates(trc_belt, grf);
  floor_req.erase("grf");
  belt_req.erase("grf");
  const auto floor = og::test::analysed(floor_req), belt = og::test::analysed(belt_req);
  EXPECT_TRUE(std::any_of(belt.warnings.begin(), belt.warnings.end(),
                          [](const auto& w) { return w.code == "treadmill_walking"; }));
  ASSERT_EQ(belt.time_s.size(), floor.time_s.size());
  EXPECT_LT(largest_difference_nm(belt, floor), 1e-6);
  const auto floor_plates = og::test::analysed(trc_with_plates(trc, grf));
  const auto belt_plates = og::test::analysed(trc_with_plates(trc_belt, grf_belt));
  double largest = 0;
  for (int j = 0; j < og::kJointCount; ++j)
    for (double v : floor_plates.moments_nm[j]) largest = std::max(largest, std::abs(v));
  const double worst = largest_difference_nm(belt_plates, floor_plates);
  std::printf(
      "winter_gait on a treadmill at %.2f m/s against over the floor, with its plates: "
      "moments differ by %.2f N m at most (largest %.0f N m)\n",
      speed, worst, largest);
  EXPECT_GT(largest, 50.0);
  EXPECT_LT(worst, 2.0);
}

// A trial that stands still is refused as not walking, and the refusal says the heels do not
// swing as on a treadmill.
TEST(MarkerKinematics, StandingIsNotTakenForATreadmill) {
  og::api::MarkerTrajectories m = og::api::parse_trc(og::test::sample("winter_gait.trc"));
  for (auto& [name, path] : m.xy_m)
    for (std::size_t i = 0; i < path.size(); ++i) path[i] = path[0];
  try {
    og::api::kinematics_from_markers(m);
    ADD_FAILURE() << "accepted";
  } catch (const RequestError& e) {
    EXPECT_EQ(e.code, "not_walking");
    EXPECT_NE(std::string(e.what()).find("do not swing"), std::string::npos) << e.what();
  }
}

}  // namespace
