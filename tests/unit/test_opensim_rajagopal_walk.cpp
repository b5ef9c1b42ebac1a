// The project's second OpenSim recording (data/opensim_rajagopal_walk, from opensim-core's Moco
// example and tests): Rajagopal 2016's walking subject, another lab and model family than
// subject01 (walker knee, patella, arms; coordinates as /jointset/... paths in radians), sent as a
// lab sends it, against OpenSim's own inverse dynamics of it (docs/files.md, "OpenSim recordings
// from other labs").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "api/response_json.hpp"
#include "recording_request.hpp"
#include "request_helpers.hpp"

namespace {

using nlohmann::json;

std::string data_file(const char* name) {
  return og::test::source_file(std::string("data/opensim_rajagopal_walk/") + name);
}

// The scaled model's segment masses (OpenSim's ID uses them); the height is not in the source:
// the static trial's shoulder markers stand 1.57 m high, 0.818 of the stature in Winter's table.
constexpr double kMassKg = 85.27, kHeightM = 1.90;
// The compared right stance: the ID's first sample (the stance began at 0.267 s) to the right
// force falling below 20 N (grf_walk.mot).
constexpr double kStartS = 0.45, kEndS = 1.024;

struct Table {
  std::vector<std::string> header, names;  // names: the labels' last path segment but one
  std::vector<std::vector<double>> rows;
};

Table read_table(const std::string& text) {
  Table t;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line) && line.find("endheader") == std::string::npos)
    t.header.push_back(line);
  std::getline(in, line);
  std::istringstream labels(line);
  for (std::string n; labels >> n;) {
    if (n.ends_with("/value")) n = n.substr(0, n.size() - 6).substr(n.rfind('/', n.size() - 7) + 1);
    t.names.push_back(n);
  }
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::vector<double> v;
    for (double x; row >> x;) v.push_back(x);
    if (v.size() == t.names.size()) t.rows.push_back(v);
  }
  return t;
}

double at(const Table& t, std::size_t c, double time) {
  for (std::size_t i = 1; i < t.rows.size(); ++i)
    if (t.rows[i][0] >= time) {
      const auto &a = t.rows[i - 1], &b = t.rows[i];
      return a[c] + (b[c] - a[c]) * (time - a[0]) / (b[0] - a[0]);
    }
  return t.rows.back()[c];
}

// The armless IK's rows (100 Hz, degrees) with the ID's own IK (coordinates.sto, radians) put in
// over the compared stance: OpenSim's ID was computed from that IK, which on its own holds no
// complete stride (it starts at 0.45 s, after the right heel strike), while the armless IK, another
// IK of the same walk, differs from it by 0.8 deg RMS at the ankle and 4 mm at the pelvis.
std::string labs_ik_over_the_stance() {
  const Table armless = read_table(data_file("subject_walk_armless_coordinates.mot"));
  const Table lab = read_table(data_file("coordinates.sto"));
  std::string out;
  for (const auto& h : armless.header) out += h + "\n";
  out += "endheader\n";
  for (std::size_t c = 0; c < armless.names.size(); ++c) out += (c ? "\t" : "") + armless.names[c];
  out += "\n";
  for (auto row : armless.rows) {
    const double t = row[0];
    if (t >= lab.rows.front()[0] && t <= lab.rows.back()[0])
      for (std::size_t c = 1; c < armless.names.size(); ++c) {
        const auto it = std::find(lab.names.begin(), lab.names.end(), armless.names[c]);
        if (it == lab.names.end()) continue;
        const std::string& n = armless.names[c];
        const bool metres = n == "pelvis_tx" || n == "pelvis_ty" || n == "pelvis_tz";
        const bool degrees_already = n.ends_with("_beta");  // as the file has it
        const double v = at(lab, static_cast<std::size_t>(it - lab.names.begin()), t);
        row[c] = metres || degrees_already ? v : v * 180 / std::numbers::pi;
      }
    std::ostringstream r;
    r.precision(12);
    for (std::size_t c = 0; c < row.size(); ++c) r << (c ? "\t" : "") << row[c];
    out += r.str() + "\n";
  }
  return out;
}

json request(const std::string& ik, bool with_osim) {
  json r = {{"subject", {{"height_m", kHeightM}, {"mass_kg", kMassKg}}},
            {"kinematics", {{"format", "mot"}, {"text", ik}}},
            {"grf", {{"format", "mot"}, {"text", data_file("grf_walk.mot")}}},
            {"options", {{"fit", {{"method", "none"}}}}}};
  if (with_osim) r["model"] = {{"format", "osim"}, {"text", data_file("subject_walk_scaled.osim")}};
  return r;
}

// Right-stance RMS (N m/kg) against OpenSim's ID at its samples; our signs: ankle plantarflexor,
// knee extensor, hip extensor +; Rajagopal's coordinates: dorsiflexion, knee flexion, hip flexion
// +.
std::array<double, 3> right_stance_rms(const json& r) {
  const Table id = read_table(data_file("id_walk.sto"));
  const double start = r["events"]["stride_start_s"].get<double>();
  std::vector<double> t;
  for (double x : r["time_s"]) t.push_back(start + x);
  const char* ours[3] = {"ankle_r", "knee_r", "hip_r"};
  const char* theirs[3] = {"ankle_angle_r_moment", "knee_angle_r_moment", "hip_flexion_r_moment"};
  std::array<double, 3> out{};
  for (int j = 0; j < 3; ++j) {
    const auto m = r["moments"]["inverse_dynamics_nm_per_kg"][ours[j]].get<std::vector<double>>();
    const auto c = static_cast<std::size_t>(std::find(id.names.begin(), id.names.end(), theirs[j]) -
                                            id.names.begin());
    EXPECT_LT(c, id.names.size()) << theirs[j];
    double sum = 0;
    int n = 0;
    for (const auto& row : id.rows) {
      if (row[0] < kStartS || row[0] > kEndS) continue;
      std::size_t i = 1;
      while (i + 1 < t.size() && t[i] < row[0]) ++i;
      const double w = (row[0] - t[i - 1]) / (t[i] - t[i - 1]);
      const double d = m[i - 1] + w * (m[i] - m[i - 1]) + row[c] / kMassKg;
      sum += d * d, ++n;
    }
    out[j] = std::sqrt(sum / n);
  }
  return out;
}

TEST(OpenSimRajagopalWalk, TheLabsIkAndModelGiveTheLabsInverseDynamics) {
  const json r = og::api::to_json(og::test::analysed(request(labs_ik_over_the_stance(), true)));
  const auto rms = right_stance_rms(r);
  std::printf("the lab's IK with the .osim: right stance RMS %.3f / %.3f / %.3f N m/kg\n", rms[0],
              rms[1], rms[2]);
  EXPECT_EQ(r["kinematics"]["convention_used"], "rajagopal");
  EXPECT_EQ(r["model"]["hip_joint_centres"]["source"], "osim");
  for (const auto& w : r["warnings"]) EXPECT_NE(w["code"], "osim_pose_not_used") << w;
  EXPECT_LT(rms[0], 0.03);
  EXPECT_LT(rms[1], 0.10);
  EXPECT_LT(rms[2], 0.10);
}

// Without the model the family's hip offset scaled by height: the model's hip centre lies 7.0 cm
// behind the pelvis origin, the family's scaled 5.8 cm, so the plates' CoP lands 1.2 cm further
// forward of the ankle, about 0.12 N m/kg at the ankle over stance (1.2 cm x one body weight).
// The issue's bound is met, narrowly.
TEST(OpenSimRajagopalWalk, WithoutTheModelTheIssuesBoundHolds) {
  const json r = og::api::to_json(og::test::analysed(request(labs_ik_over_the_stance(), false)));
  const auto rms = right_stance_rms(r);
  std::printf("the lab's IK without the .osim: right stance RMS %.3f / %.3f / %.3f N m/kg\n",
              rms[0], rms[1], rms[2]);
  EXPECT_EQ(r["model"]["hip_joint_centres"]["source"], "rajagopal_scaled");
  for (double x : rms) EXPECT_LT(x, 0.15);
}

// The armless IK straight in (the whole file as the lab exported it): read as Rajagopal's by its
// knee_angle_*_beta columns and posed by the model; its figures carry the two IKs' difference.
TEST(OpenSimRajagopalWalk, TheOtherIkStraightInIsReadAndPosed) {
  const json r = og::api::to_json(
      og::test::analysed(request(data_file("subject_walk_armless_coordinates.mot"), true)));
  const auto rms = right_stance_rms(r);
  std::printf("the armless IK with the .osim: right stance RMS %.3f / %.3f / %.3f N m/kg\n", rms[0],
              rms[1], rms[2]);
  EXPECT_EQ(r["kinematics"]["convention_decided_by"], "coordinate_set");
  EXPECT_EQ(r["model"]["segment_lengths_m"]["thigh"]["source"], "osim");
  for (const auto& w : r["warnings"]) EXPECT_NE(w["code"], "osim_pose_not_used") << w;
}

}  // namespace
