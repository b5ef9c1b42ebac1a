// Other labs' OpenSim files as their software writes them (docs/files.md, "OpenSim recordings
// from other labs"): a force-plate file's plate names (BTS's r.gr_force, AddBiomechanics'
// calcn_r_force), a plate's torque about z carrying part of its moment, and RRA/CMC's repeated
// last row.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "api/response_json.hpp"
#include "formats/grf_text.hpp"
#include "formats/text_table.hpp"
#include "recording_request.hpp"
#include "request_helpers.hpp"

namespace {

using nlohmann::json;
using og::api::RequestError;

std::string rows(int n, const std::string& cells) {
  std::string r;
  for (int i = 0; i < n; ++i) r += std::to_string(0.01 * i) + "\t" + cells + "\n";
  return r;
}

// BTS SMART's OpenSim export names its plates r.gr_force / l.gr_force (UPF_COMAK's STRATO_001
// walk), AddBiomechanics calcn_r_force: both were refused as "no force plate".
TEST(GrfText, AnyStemNamingAForceIsAPlate) {
  const std::string head = "W2_STRATO_ID_01.mot\nversion=1\nBTS OpenSim export\nendheader\n";
  const auto g = og::api::parse_grf_mot(
      head +
      "time\tr.gr_force_vx\tr.gr_force_vy\tr.gr_force_px\tr.gr_force_py\tcalcn_l_force_vx\t"
      "calcn_l_force_vy\tcalcn_l_force_px\tcalcn_l_force_py\n" +
      rows(25, "1\t2\t3\t4\t5\t6\t7\t8"));
  ASSERT_EQ(g.plates.size(), 2u);
  EXPECT_EQ(g.plates[0].name, "r.gr_force");
  EXPECT_EQ(g.plates[1].name, "calcn_l_force");
  EXPECT_EQ(g.plates[1].fy_n[3], 6);
  EXPECT_EQ(g.plates[1].cop_x_m[3], 7);
  // A label without a force in its stem is still no plate.
  try {
    og::api::parse_grf_mot(head + "time\tmarker_vx\tmarker_vy\tmarker_px\tmarker_py\n" +
                           rows(25, "1\t2\t3\t4"));
    ADD_FAILURE() << "accepted";
  } catch (const RequestError& e) {
    EXPECT_NE(std::string(e.what()).find("no force plate"), std::string::npos) << e.what();
  }
}

// A force-plate file whose header's nRows is not its row count is read as OpenSim 4 reads it: the
// rows present, with the warning naming both counts.
TEST(GrfText, APlateFileWhoseNRowsDisagreesIsReadWithAWarning) {
  const auto g = og::api::parse_grf_mot(
      "grf.mot\nversion=1\nnRows=30\nnColumns=5\nendheader\n"
      "time\tground_force_vx\tground_force_vy\tground_force_px\tground_force_py\n" +
      rows(25, "1\t600\t0.2\t0"));
  ASSERT_EQ(g.plates.size(), 1u);
  EXPECT_EQ(g.plates[0].fy_n.size(), 25u);
  ASSERT_EQ(g.warnings.size(), 1u);
  EXPECT_EQ(g.warnings[0].code, "n_rows_mismatch");
  EXPECT_EQ(g.warnings[0].field, "grf.text");
  EXPECT_NE(g.warnings[0].message.find("nRows=30 but the file has 25 data rows"), std::string::npos)
      << g.warnings[0].message;
}

// OpenSim's ID applies a plate's torque at its point with the force: a file whose point is the
// plate's centre and whose torque carries the moment is the same loading as its CoP form. Each
// stem's torque column is found by turning force into torque.
TEST(GrfText, ThePlatesTorqueAboutZMovesItsPointByTzOverFy) {
  const auto g = og::api::parse_grf_mot(
      "grf\nendheader\ntime\tground_force_r_vx\tground_force_r_vy\tground_force_r_px\t"
      "ground_force_r_py\tground_torque_r_z\tground_torque_r_y\t1_ground_force_vx\t"
      "1_ground_force_vy\t1_ground_force_px\t1_ground_force_py\t1_ground_torque_z\n" +
      rows(25, "10\t500\t0.5\t0\t50\t7\t0\t0.5\t2\t0\t3"));
  ASSERT_EQ(g.plates.size(), 2u);
  EXPECT_NEAR(g.plates[0].cop_x_m[5], 0.5 + 50.0 / 500, 1e-15);  // Tz / fy
  EXPECT_EQ(g.plates[1].cop_x_m[5], 2);                          // under 1 N: as read
  EXPECT_EQ(g.ignored_columns, std::vector<std::string>{"ground_torque_r_y"});
}

std::string data_file(const char* name) {
  return og::test::source_file(std::string("data/opensim_subject01/") + name);
}

using Row = std::function<void(const std::vector<std::string>& names, std::vector<double>& v)>;

// subject01's plate file with each data row rewritten by `edit`.
std::string rewritten_subject01_grf(const Row& edit) {
  std::istringstream in(data_file("subject01_walk1_grf.mot"));
  std::string out, line;
  std::vector<std::string> names;
  bool data = false;
  while (std::getline(in, line)) {
    if (!data) {
      out += line + "\n";
      if (line.find("endheader") != std::string::npos) {
        std::getline(in, line);
        out += line + "\n";
        std::istringstream l(line);
        for (std::string n; l >> n;) names.push_back(n);
        data = true;
      }
      continue;
    }
    std::istringstream row(line);
    std::vector<double> v;
    for (double x; row >> x;) v.push_back(x);
    if (v.size() != names.size()) continue;
    edit(names, v);
    std::ostringstream r;
    r.precision(17);
    for (std::size_t c = 0; c < v.size(); ++c) r << (c ? "\t" : "") << v[c];
    out += r.str() + "\n";
  }
  return out;
}

std::size_t column(const std::vector<std::string>& names, const std::string& n) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
}

json subject01_request(const std::string& grf) {
  return json{{"subject", {{"height_m", 1.8034}, {"mass_kg", 72.6}}},
              {"kinematics", {{"format", "mot"}, {"text", data_file("subject01_walk1_ik.mot")}}},
              {"grf", {{"format", "mot"}, {"text", grf}}},
              {"options", {{"fit", {{"method", "none"}}}}}};
}

// The largest difference between two analyses' moments (N m/kg), both legs.
double moments_apart(const json& a, const json& b) {
  double worst = 0;
  for (const char* j : {"ankle_r", "knee_r", "hip_r", "ankle_l", "knee_l", "hip_l"}) {
    const auto ma = a["moments"]["inverse_dynamics_nm_per_kg"][j].get<std::vector<double>>();
    const auto mb = b["moments"]["inverse_dynamics_nm_per_kg"][j].get<std::vector<double>>();
    EXPECT_EQ(ma.size(), mb.size());
    for (std::size_t i = 0; i < ma.size() && i < mb.size(); ++i)
      worst = std::max(worst, std::abs(ma[i] - mb[i]));
  }
  return worst;
}

// subject01's plates with every point moved to a fixed spot on the floor and the torque about z
// carrying the moment the move took away: the analysis gives the moments of the file as OpenSim
// wrote it. Ignoring the torque (the reading before) puts the CoP at that spot: metres off.
TEST(GrfText, APlateGivenByItsCentreAndTorqueIsAnalysedAsItsCopForm) {
  const std::string moved = rewritten_subject01_grf([](const auto& names, auto& v) {
    for (const std::string p : {"", "l_"}) {
      const double centre_x = p.empty() ? 0.3 : 0.9;
      const std::size_t fy = column(names, p + "ground_force_vy"),
                        px = column(names, p + "ground_force_px"),
                        tz = column(names, p + "ground_torque_z");
      v[tz] += (v[px] - centre_x) * v[fy];
      v[px] = centre_x;
    }
  });
  const json a =
      og::api::to_json(og::test::analysed(subject01_request(data_file("subject01_walk1_grf.mot"))));
  const double worst =
      moments_apart(a, og::api::to_json(og::test::analysed(subject01_request(moved))));
  std::printf("centre + torque form against the CoP form: at most %.2g N m/kg apart\n", worst);
  EXPECT_LT(worst, 0.005);
}

// The load on the plate instead of on the body (forces and torques negated; the point is the
// same): read with its sign reversed and
// a warning, as the C3D path does. Before, the plates counted as never loaded and the analysis
// ran from the kinematics alone with only grf_no_contact to say so.
TEST(GrfText, AForceOnThePlateIsReversedWithAWarning) {
  const std::string negated = rewritten_subject01_grf([](const auto& names, auto& v) {
    for (std::size_t c = 0; c < names.size(); ++c)
      if (names[c].find("_v") != std::string::npos || names[c].find("torque") != std::string::npos)
        v[c] = -v[c];
  });
  const auto r = og::test::analysed(subject01_request(negated));
  const json a =
      og::api::to_json(og::test::analysed(subject01_request(data_file("subject01_walk1_grf.mot"))));
  EXPECT_LT(moments_apart(a, og::api::to_json(r)), 1e-12);
  EXPECT_EQ(std::count_if(r.warnings.begin(), r.warnings.end(),
                          [](const auto& w) { return w.code == "plate_force_reversed"; }),
            2);
}

// A lab frame written as it is (z up): the weight in _vz, the plates' loads under no foot. It
// was analysed with every plate left out or nearly unloaded; now a 422 naming the plate and axis.
TEST(GrfText, AFileWhoseVerticalIsNotYIsRefused) {
  const std::string z_up = rewritten_subject01_grf([](const auto& names, auto& v) {
    for (const std::string p : {"", "l_"}) {
      std::swap(v[column(names, p + "ground_force_vy")], v[column(names, p + "ground_force_vz")]);
      std::swap(v[column(names, p + "ground_force_py")], v[column(names, p + "ground_force_pz")]);
    }
  });
  const auto e = og::test::error_of(subject01_request(z_up));
  EXPECT_EQ(e.code, "plate_frame");
  EXPECT_EQ(e.field, "grf.text");
  EXPECT_EQ(e.kind, og::api::ErrorKind::kUnprocessable);
  EXPECT_NE(std::string(e.what()).find("ground_force_vz"), std::string::npos) << e.what();
  // An idle plate's drift along x (30 N, no foot on it) is not taken for a frame.
  const auto idle = og::api::parse_grf_mot(
      "grf\nendheader\ntime\tground_force_vx\tground_force_vy\tground_force_vz\tground_force_px\t"
      "ground_force_py\n" +
      rows(25, "30\t2\t1\t0.5\t0"));
  EXPECT_EQ(idle.plates.size(), 1u);
}

// AddBiomechanics' names put on subject01's plates the wrong way round (its right foot's plate
// named calcn_l_force, its left's calcn_r_force): the same analysis, and both names are said to
// disagree with the feet the plates lie under. Before, only r_/l_ prefixes and _r/_l suffixes
// were read as a foot, so the names went unremarked.
TEST(GrfText, APlatesFootIsReadFromItsNameInAnyLabsWords) {
  std::string renamed = data_file("subject01_walk1_grf.mot");
  const auto label_at = renamed.find('\n', renamed.find("endheader")) + 1;
  const auto label_end = renamed.find('\n', label_at);
  std::istringstream words(renamed.substr(label_at, label_end - label_at));
  std::string labels;
  for (std::string w; words >> w;) {
    if (w.starts_with("l_ground_")) w = "calcn_r_" + w.substr(9);
    if (w.starts_with("ground_")) w = "calcn_l_" + w.substr(7);
    labels += (labels.empty() ? "" : "\t") + w;
  }
  renamed.replace(label_at, label_end - label_at, labels);
  ASSERT_NE(renamed.find("calcn_l_force_vx"), std::string::npos);
  ASSERT_NE(renamed.find("calcn_r_torque_z"), std::string::npos);
  const auto r = og::test::analysed(subject01_request(renamed));
  const json a =
      og::api::to_json(og::test::analysed(subject01_request(data_file("subject01_walk1_grf.mot"))));
  EXPECT_LT(moments_apart(a, og::api::to_json(r)), 1e-12);
  EXPECT_GE(std::count_if(r.warnings.begin(), r.warnings.end(),
                          [](const auto& w) { return w.code == "plate_name_disagrees"; }),
            2);
}

// RRA and CMC write their last state twice (opensim-core's gait10dof18musc adjusted kinematics:
// the two differ in the tenth decimal): read once, with a warning; a repeated time with other
// values is still refused, naming the line.
TEST(GrfText, ARepeatedRowIsReadOnceWithAWarning) {
  std::string mot =
      "Coordinates\nversion=1\nnRows=4\ninDegrees=yes\nendheader\ntime\tpelvis_tx\n"
      "0\t1\n0.01\t1.1\n0.02\t-15.8144892103\n0.02\t-15.8144892102\n";
  og::api::text::Table t;
  t.names = {"time", "pelvis_tx"};
  t.columns.resize(2);
  const auto lines = og::api::text::lines_of(mot);
  const auto h = og::api::text::read_opensim_header("kinematics.text", lines);
  // nRows counts the repeated row, as OpenSim does: no n_rows_mismatch.
  EXPECT_FALSE(og::api::text::read_opensim_rows("kinematics.text", lines, h, t, 0, 3));
  EXPECT_EQ(t.columns[0].size(), 3u);
  EXPECT_EQ(t.repeated_lines, std::vector<int>{10});
  const auto w = og::api::text::repeated_rows_warning("kinematics.text", t);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->code, "repeated_rows");
  EXPECT_NE(w->message.find("line 10"), std::string::npos) << w->message;
  og::api::text::Table u;
  u.names = t.names;
  u.columns.resize(2);
  const auto bad = og::api::text::lines_of(mot.substr(0, mot.size() - 15) + "-15.81\n");
  try {
    og::api::text::read_opensim_rows("kinematics.text", bad, h, u, 0, 3);
    ADD_FAILURE() << "accepted";
  } catch (const RequestError& e) {
    EXPECT_NE(std::string(e.what()).find("strictly increasing"), std::string::npos) << e.what();
  }
}

}  // namespace
