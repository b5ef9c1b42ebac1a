// OpenSim model families in kinematics .mot files: the same motion written in gait2392's signs and
// in Rajagopal's gives the same analysis; how the family was decided; knees that contradict it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/hip_centres.hpp"
#include "analysis/pipeline.hpp"
#include "api/response_json.hpp"
#include "request_helpers.hpp"

namespace {

using nlohmann::json;
using og::api::RequestError;

std::string shipped_mot() { return og::test::sample("winter_gait.mot"); }

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, sep);) out.push_back(part);
  return out;
}

std::string joined(const std::vector<std::string>& v, char sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? std::string(1, sep) : "") + v[i];
  return out;
}

// The shipped gait2392 sample rewritten as a Rajagopal-family file: knee angles negated (flexion
// positive) and, with `beta`, each knee's second coordinate knee_angle_*_beta after it (Rajagopal
// couples it to the knee angle); the pelvis origin moved to where a Rajagopal pelvis holds the same
// hip centres (the families' generic hip offsets differ: analysis/hip_centres.hpp), so that the
// motion is the same. `header_line` is added to the header.
std::string negated(const std::string& cell) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.8f", -std::stod(cell));
  return buf;
}

std::string as_rajagopal(bool beta, const std::string& header_line = "") {
  std::vector<std::string> out;
  std::vector<std::size_t> knees;
  bool in_header = true;
  for (const auto& line : split(shipped_mot(), '\n')) {
    if (in_header) {
      in_header = line != "endheader";
      if (!in_header && !header_line.empty()) out.push_back(header_line);
      out.push_back(line);
      continue;
    }
    auto cells = split(line, '\t');
    const bool labels = !cells.empty() && cells[0] == "time";
    if (labels)
      for (std::size_t c = 0; c < cells.size(); ++c)
        if (cells[c] == "knee_angle_r" || cells[c] == "knee_angle_l") knees.push_back(c);
    if (!labels && cells.size() > 5) {  // time, tilt, list, rotation, tx, ty (make_samples.py)
      const double height_m = 1.62;     // request()'s
      const Eigen::Vector3d shift = og::api::family_hip_offset("gait2392", height_m).right_m -
                                    og::api::family_hip_offset("rajagopal", height_m).right_m;
      const double tilt = og::rad(std::stod(cells[1]));
      char x[64], y[64];
      std::snprintf(x, sizeof x, "%.15g",
                    std::stod(cells[4]) + std::cos(tilt) * shift.x() - std::sin(tilt) * shift.y());
      std::snprintf(y, sizeof y, "%.15g",
                    std::stod(cells[5]) + std::sin(tilt) * shift.x() + std::cos(tilt) * shift.y());
      cells[4] = x, cells[5] = y;
    }
    std::vector<std::string> row;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const bool knee = std::find(knees.begin(), knees.end(), c) != knees.end();
      row.push_back(knee && !labels ? negated(cells[c]) : cells[c]);
      if (knee && beta) row.push_back(labels ? cells[c] + "_beta" : row.back());
    }
    out.push_back(joined(row, '\t'));
  }
  return joined(out, '\n');
}

json request(const std::string& text, const std::optional<std::string>& convention = {}) {
  json k = {{"format", "mot"}, {"text", text}};
  if (convention) k["convention"] = *convention;
  return {{"subject", {{"height_m", 1.62}, {"mass_kg", 56.7}}},
          {"kinematics", k},
          {"options", {{"fit", {{"method", "none"}}}}}};
}

using og::test::analysed;
using og::test::error_of;

bool has_warning(const og::api::AnalysisResult& r, const std::string& code) {
  return std::any_of(r.warnings.begin(), r.warnings.end(),
                     [&](const og::api::Warning& w) { return w.code == code; });
}

TEST(OpenSimConvention, RajagopalAndGait2392FilesOfOneMotionGiveTheSameMoments) {
  const auto gait2392 = analysed(request(shipped_mot()));
  const auto rajagopal = analysed(request(as_rajagopal(true)));
  EXPECT_EQ(gait2392.stride.convention_used, "gait2392");
  EXPECT_EQ(gait2392.stride.convention_decided_by, "knee_sign");
  EXPECT_EQ(rajagopal.stride.convention_used, "rajagopal");
  EXPECT_EQ(rajagopal.stride.convention_decided_by, "coordinate_set");
  double worst = 0;
  for (int j = 0; j < og::kJointCount; ++j) {
    ASSERT_EQ(gait2392.moments_nm[j].size(), rajagopal.moments_nm[j].size());
    for (std::size_t i = 0; i < gait2392.moments_nm[j].size(); ++i)
      worst = std::max(worst, std::abs(gait2392.moments_nm[j][i] - rajagopal.moments_nm[j][i]));
  }
  std::printf("gait2392 vs rajagopal .mot: max moment difference %.3g N m\n", worst);
  EXPECT_LT(worst, 1e-6);
  // Read with the wrong family's signs, the same file would be another gait entirely.
  const auto e = error_of(request(as_rajagopal(true), "gait2392"));
  EXPECT_EQ(e.field, "kinematics.convention");
  EXPECT_EQ(e.kind, og::api::ErrorKind::kUnprocessable);
  EXPECT_NE(std::string(e.what()).find("knee_angle_r (column"), std::string::npos) << e.what();
}

TEST(OpenSimConvention, TheHeaderTheCoordinatesOrTheKneesDecide) {
  const auto by_knees = analysed(request(as_rajagopal(false)));
  EXPECT_EQ(by_knees.stride.convention_used, "rajagopal");
  EXPECT_EQ(by_knees.stride.convention_decided_by, "knee_sign");
  const auto by_header = analysed(request(as_rajagopal(false, "model=Rajagopal2015.osim")));
  EXPECT_EQ(by_header.stride.convention_decided_by, "header");
  EXPECT_NE(by_header.stride.convention_evidence.find("Rajagopal2015"), std::string::npos);
  const auto given = analysed(request(shipped_mot(), "gait2392"));
  EXPECT_EQ(given.stride.convention_decided_by, "given");
  const json response = og::api::to_json(given);
  EXPECT_EQ(response["kinematics"]["convention_used"], "gait2392");
  EXPECT_EQ(response["kinematics"]["convention_decided_by"], "given");
}

// gait2392's legs with arms (Hamner 2010's full-body model and the lab models built on it, e.g.
// lsboers/gait_simulation_package's fullbody7.osim IK): knee flexion negative. The arms were taken
// as Rajagopal's and every such walk refused as convention_mismatch; the knees decide.
TEST(OpenSimConvention, ArmsDoNotMakeAFileRajagopals) {
  std::vector<std::string> out;
  bool data = false;
  for (const auto& line : split(shipped_mot(), '\n')) {
    if (line.rfind("time\t", 0) == 0) {
      out.push_back(line +
                    "\tarm_flex_r\telbow_flex_r\tpro_sup_r\tarm_flex_l\telbow_flex_l\tpro_sup_l");
      data = true;
    } else if (data && !line.empty()) {
      out.push_back(line + "\t-20\t30\t80\t20\t30\t80");
    } else {
      out.push_back(line);
    }
  }
  const auto r = analysed(request(joined(out, '\n')));
  EXPECT_EQ(r.stride.convention_used, "gait2392");
  EXPECT_EQ(r.stride.convention_decided_by, "knee_sign");
}

TEST(OpenSimConvention, AKneeThatFlexesTheOtherWayIsRefused) {
  // A header naming gait2392 over Rajagopal-signed knees: 422 on the file, naming the column.
  const auto e = error_of(request(as_rajagopal(false, "model=gait2392_simbody.osim")));
  EXPECT_EQ(e.code, "convention_mismatch");
  EXPECT_EQ(e.field, "kinematics.text");
  EXPECT_NE(std::string(e.what()).find("header"), std::string::npos) << e.what();
  EXPECT_EQ(error_of(request(shipped_mot(), "rajagopal")).field, "kinematics.convention");
  EXPECT_EQ(error_of(request(shipped_mot(), "opensim")).kind, og::api::ErrorKind::kBadRequest);
}

TEST(OpenSimConvention, KneesThatHardlyFlexAreAWarning) {
  // Every knee value scaled to a tenth: a knee that flexes 6 deg at most tells no family apart.
  auto lines = split(shipped_mot(), '\n');
  std::vector<std::size_t> knees;
  bool data = false;
  for (auto& line : lines) {
    auto cells = split(line, '\t');
    if (!data && cells.size() > 1 && cells[0] == "time") {
      for (std::size_t c = 0; c < cells.size(); ++c)
        if (cells[c].rfind("knee_angle", 0) == 0) knees.push_back(c);
      data = true;
      continue;
    }
    if (!data || cells.size() < 2) continue;
    for (std::size_t c : knees) cells[c] = std::to_string(std::stod(cells[c]) / 10);
    line = joined(cells, '\t');
  }
  const json req = request(joined(lines, '\n'));
  json with_events = req;
  const double T = 0.986371;
  with_events["kinematics"]["events"] = {{"heel_strike_r_s", T},
                                         {"toe_off_l_s", T + 0.107214},
                                         {"heel_strike_l_s", T + 0.493186},
                                         {"toe_off_r_s", T + 0.600400},
                                         {"stride_time_s", T}};
  const auto r = analysed(with_events);
  EXPECT_EQ(r.stride.convention_decided_by, "default");
  EXPECT_TRUE(has_warning(r, "convention_assumed"));
  json given = with_events;
  given["kinematics"]["convention"] = "gait2392";
  EXPECT_TRUE(has_warning(analysed(given), "knee_flexes_little"));
}

}  // namespace
