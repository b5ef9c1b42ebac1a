// OpenSim's own walking example (data/opensim_subject01: IK .mot, GRF .mot, the scaled .osim and
// OpenSim's inverse dynamics of them, from opensim-core's tests) sent as a lab sends it: the
// right stance's bottom-up moments against OpenSim's own, with the lab's model and without it;
// the .osim reader against the model's own scale factors and against its 4.x form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <sstream>

#include "analysis/hip_centres.hpp"
#include "api/response_json.hpp"
#include "formats/kinematics_text.hpp"
#include "formats/osim_model.hpp"
#include "formats/osim_pose.hpp"
#include "formats/osim_segments.hpp"
#include "recording_request.hpp"
#include "request_helpers.hpp"

namespace {

using nlohmann::json;

std::string data_file(const char* name) {
  return og::test::source_file(std::string("data/opensim_subject01/") + name);
}

constexpr double kMassKg = 72.6, kHeightM = 1.8034;  // subject01_Setup_Scale.xml
// The right foot's stance in the files' clock: its force crossing 20 N (subject01_walk1_grf.mot).
constexpr double kStanceStartS = 0.618, kStanceEndS = 1.41;

// OpenSim's inverse dynamics (N m) per time: ankle, knee, hip in our signs (ankle plantarflexor,
// knee extensor, hip extensor +; gait2392's coordinates: ankle dorsiflexion +, knee extension +,
// hip flexion +).
struct LabId {
  std::vector<double> t;
  std::array<std::vector<double>, 3> moment_nm;
};

LabId lab_inverse_dynamics() {
  std::istringstream in(data_file("std_subject01_InverseDynamics.sto"));
  std::string line;
  while (std::getline(in, line) && line.find("endheader") == std::string::npos) {
  }
  std::getline(in, line);
  std::istringstream labels(line);
  std::vector<std::string> names;
  for (std::string n; labels >> n;) names.push_back(n);
  const auto col = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const std::array<std::pair<std::size_t, double>, 3> use = {{{col("ankle_angle_r_moment"), -1},
                                                              {col("knee_angle_r_moment"), 1},
                                                              {col("hip_flexion_r_moment"), -1}}};
  LabId id;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::vector<double> v;
    for (double x; row >> x;) v.push_back(x);
    if (v.size() != names.size()) continue;
    id.t.push_back(v[0]);
    for (int j = 0; j < 3; ++j) id.moment_nm[j].push_back(use[j].second * v[use[j].first]);
  }
  return id;
}

json request(bool with_osim) {
  json r = {{"subject", {{"height_m", kHeightM}, {"mass_kg", kMassKg}}},
            {"kinematics", {{"format", "mot"}, {"text", data_file("subject01_walk1_ik.mot")}}},
            {"grf", {{"format", "mot"}, {"text", data_file("subject01_walk1_grf.mot")}}},
            {"options", {{"fit", {{"method", "none"}}}}}};
  if (with_osim) r["model"] = {{"format", "osim"}, {"text", data_file("subject01.osim")}};
  return r;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i] >= at) return y[i - 1] + (y[i] - y[i - 1]) * (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y.back();
}

// Right-stance RMS (N m/kg) of ours against the lab's, at the lab's samples.
std::array<double, 3> right_stance_rms(const json& r) {
  const LabId lab = lab_inverse_dynamics();
  const double start = r["events"]["stride_start_s"].get<double>();
  std::vector<double> t;
  for (double x : r["time_s"]) t.push_back(start + x);
  std::array<double, 3> out{};
  const char* ours[3] = {"ankle_r", "knee_r", "hip_r"};
  for (int j = 0; j < 3; ++j) {
    const auto m = r["moments"]["inverse_dynamics_nm_per_kg"][ours[j]].get<std::vector<double>>();
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < lab.t.size(); ++i) {
      if (lab.t[i] < kStanceStartS || lab.t[i] > kStanceEndS || lab.t[i] > t.back()) continue;
      const double d = interpolate(t, m, lab.t[i]) - lab.moment_nm[j][i] / kMassKg;
      sum += d * d;
      ++n;
    }
    out[j] = std::sqrt(sum / n);
  }
  return out;
}

TEST(OpenSimSubject, WithTheLabsModelTheRightStanceIsTheLabsInverseDynamics) {
  const json r = og::api::to_json(og::test::analysed(request(true)));
  const auto rms = right_stance_rms(r);
  std::printf("with the .osim: right stance RMS %.3f / %.3f / %.3f N m/kg (ankle/knee/hip)\n",
              rms[0], rms[1], rms[2]);
  EXPECT_EQ(r["model"]["hip_joint_centres"]["source"], "osim");
  EXPECT_EQ(r["model"]["segment_lengths_m"]["thigh"]["source"], "osim");
  EXPECT_EQ(r["model"]["segments"]["source"], "osim");
  for (const auto& w : r["warnings"]) EXPECT_NE(w["code"], "osim_pose_not_used") << w;
  // The coordinates that posed the legs were used; the lumbar ones the planar HAT does not take.
  const auto ignored = r["kinematics"]["ignored_columns"].get<std::vector<std::string>>();
  EXPECT_EQ(std::count(ignored.begin(), ignored.end(), "hip_adduction_r"), 0);
  EXPECT_EQ(std::count(ignored.begin(), ignored.end(), "lumbar_bending"), 1);
  // The targets. The ankle met them once the model posed its own legs (0.039 before, on
  // the .mot's sagittal sums; docs/subject_model.md).
  EXPECT_LT(rms[0], 0.03);
  EXPECT_LT(rms[1], 0.10);
  EXPECT_LT(rms[2], 0.10);
}

// Why the hip is no better with the lab's model than without (0.095 against 0.084): all of it
// is the loading response, the first 0.1 s of stance, where the plates' forces are low-passed
// with the kinematics (6 Hz) and OpenSim's ID takes them raw (tools/osim_ankle_check.py
// --grf-cutoff-hz 6: OpenSim's own model with its forces so filtered moves 0.013 -> 0.053 at the
// hip). From 0.70 s on the model's masses do better than Winter's fractions.
TEST(OpenSimSubject, AfterTheLoadingResponseTheLabsModelDoesBetterAtTheHip) {
  const auto late_hip_rms = [](const json& r) {
    const LabId lab = lab_inverse_dynamics();
    const double start = r["events"]["stride_start_s"].get<double>();
    std::vector<double> t;
    for (double x : r["time_s"]) t.push_back(start + x);
    const auto m = r["moments"]["inverse_dynamics_nm_per_kg"]["hip_r"].get<std::vector<double>>();
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < lab.t.size(); ++i) {
      if (lab.t[i] < 0.70 || lab.t[i] > kStanceEndS || lab.t[i] > t.back()) continue;
      const double d = interpolate(t, m, lab.t[i]) - lab.moment_nm[2][i] / kMassKg;
      sum += d * d, ++n;
    }
    return std::sqrt(sum / n);
  };
  const double with = late_hip_rms(og::api::to_json(og::test::analysed(request(true))));
  const double without = late_hip_rms(og::api::to_json(og::test::analysed(request(false))));
  std::printf("hip from 0.70 s: with the .osim %.3f, without %.3f N m/kg\n", with, without);
  EXPECT_LT(with, without);
}

// The model posed by its own IK, checked against OpenSim's inverse dynamics with none of the
// planar analysis: the plate's moment about the posed ankle centre, resolved about gait2392's
// oblique ankle axis, with the foot's weight (quasi-static), is OpenSim's ankle_angle_r_moment
// within 0.01 N m/kg over the right stance (0.007 in tools/osim_ankle_check.py, whose IK is
// low-passed as OpenSim's ID does; the foot's inertia is the rest).
TEST(OpenSimSubject, ThePosedModelsAnkleIsWhereOpenSimsIs) {
  const og::api::OsimModel m = og::api::parse_osim(data_file("subject01.osim"));
  const og::api::KinematicsInput k =
      og::api::parse_kinematics_mot(data_file("subject01_walk1_ik.mot"), std::nullopt);
  std::istringstream in(data_file("subject01_walk1_grf.mot"));
  std::string line;
  while (std::getline(in, line) && line.find("endheader") == std::string::npos) {
  }
  std::getline(in, line);
  std::vector<std::array<double, 10>> grf;  // t, force, point, torque (right plate)
  for (std::vector<double> v; std::getline(in, line); v.clear()) {
    std::istringstream row(line);
    for (double x; row >> x;) v.push_back(x);
    if (v.size() == 19)
      grf.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[13], v[14], v[15]});
  }
  const LabId lab = lab_inverse_dynamics();
  const Eigen::Vector3d axis_in_tibia(-0.10501355, -0.17402245, 0.97912632);
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < lab.t.size(); ++i) {
    if (lab.t[i] < kStanceStartS || lab.t[i] > kStanceEndS) continue;
    const auto pose = og::api::osim_pose(m, [&](const std::string& c) {
      if (!k.mot_coordinates.contains(c)) return 0.0;
      const double v = interpolate(k.time_s, k.mot_coordinates.at(c), lab.t[i]);
      return og::api::osim_rotational(m, c) ? v * std::numbers::pi / 180 : v;
    });
    std::array<double, 10> g{};
    for (std::size_t r = 1; r < grf.size(); ++r)
      if (grf[r][0] >= lab.t[i]) {
        const double w = (lab.t[i] - grf[r - 1][0]) / (grf[r][0] - grf[r - 1][0]);
        for (int c = 0; c < 10; ++c) g[c] = grf[r - 1][c] + w * (grf[r][c] - grf[r - 1][c]);
        break;
      }
    const Eigen::Vector3d ankle = pose.at("talus_r").translation();
    const Eigen::Vector3d f(g[1], g[2], g[3]), p(g[4], g[5], g[6]), torque(g[7], g[8], g[9]);
    Eigen::Vector3d moment = (p - ankle).cross(f) + torque;
    for (const char* b : {"talus_r", "calcn_r", "toes_r"}) {
      const og::api::OsimBody* body = m.body(b);
      moment +=
          (pose.at(b) * body->com_m - ankle).cross(Eigen::Vector3d(0, -9.80665, 0)) * body->mass_kg;
    }
    const Eigen::Vector3d axis = pose.at("tibia_r").rotation() * axis_in_tibia;
    const double d = axis.dot(moment) - lab.moment_nm[0][i];  // both plantarflexor +
    sum += d * d, ++n;
  }
  const double rms = std::sqrt(sum / n) / kMassKg;
  std::printf("posed model, quasi-static about the ankle axis: %.4f N m/kg against OpenSim\n", rms);
  EXPECT_LT(rms, 0.01);
}

// The knee's centre follows gait2392's natural cubic splines of the knee angle: at a knot the
// tibia's origin is the knot's value in the femur's frame.
TEST(OpenSimSubject, TheKneeSlidesAlongTheModelsSplines) {
  const og::api::OsimModel m = og::api::parse_osim(data_file("subject01.osim"));
  const auto pose = og::api::osim_pose(
      m, [](const std::string& c) { return c == "knee_angle_r" ? -0.34906585 : 0.0; });
  const Eigen::Vector3d in_femur = pose.at("femur_r").inverse() * pose.at("tibia_r").translation();
  EXPECT_NEAR(in_femur.x(), -0.00114724, 1e-9);
  EXPECT_NEAR(in_femur.y(), -0.45614262, 1e-9);
}

TEST(OpenSimSubject, WithoutTheModelTheFamilysHipOffsetIsUsed) {
  const json r = og::api::to_json(og::test::analysed(request(false)));
  const auto rms = right_stance_rms(r);
  std::printf("without the .osim: right stance RMS %.3f / %.3f / %.3f N m/kg (ankle/knee/hip)\n",
              rms[0], rms[1], rms[2]);
  EXPECT_EQ(r["model"]["hip_joint_centres"]["source"], "gait2392_scaled");
  for (double v : rms) EXPECT_LT(v, 0.15);
}

// Kinematics only (no plates): the lab's model's masses and centres of mass, with the HAT
// calibration off as a lab model sets it, must not do worse than Winter's fractions at knee and
// hip, where the mass distribution acts (docs/subject_model.md has the rows).
TEST(OpenSimSubject, KinematicsOnlyTheLabsModelDoesNoWorseAtKneeAndHip) {
  json with = request(true), without = request(false);
  with.erase("grf"), without.erase("grf");
  const json rw = og::api::to_json(og::test::analysed(with));
  const auto a = right_stance_rms(rw);
  const auto b = right_stance_rms(og::api::to_json(og::test::analysed(without)));
  std::printf("kinematics only: with the .osim %.3f / %.3f / %.3f, without %.3f / %.3f / %.3f\n",
              a[0], a[1], a[2], b[0], b[1], b[2]);
  EXPECT_FALSE(rw["model"].contains("hat_com_calibration"));
  EXPECT_LT(a[1], b[1]);
  EXPECT_LT(a[2], b[2]);
}

// The model's total (72.6 kg, the Scale tool's) against the stated mass: 60 kg is 21 % off and
// warned, naming subject.mass_kg; the model's own mass is not.
TEST(OpenSimSubject, AStatedMassTheModelDisagreesWithIsWarned) {
  const auto warned = [](double mass_kg) {
    json req = request(true);
    req["subject"]["mass_kg"] = mass_kg;
    const json r = og::api::to_json(og::test::analysed(req));
    for (const auto& w : r["warnings"])
      if (w["code"] == "mass_vs_osim") return w["field"] == "subject.mass_kg";
    return false;
  };
  EXPECT_TRUE(warned(60.0));
  EXPECT_FALSE(warned(kMassKg));
}

// The reader against what the scaled file says of itself: its pelvis was scaled by 1.02457704 from
// gait2392's generic hip offset; its masses sum to the Scale tool's 72.6 kg.
TEST(OpenSimSubject, TheReaderGivesTheScaledModelsOwnGeometry) {
  const og::api::OsimModel m = og::api::parse_osim(data_file("subject01.osim"));
  EXPECT_EQ(m.bodies.size(), 12u);
  EXPECT_NEAR(m.total_mass_kg(), kMassKg, 1e-3);
  const og::api::LabModel lab = og::api::osim_segments(m);
  const double s = 1.02457704;
  EXPECT_NEAR(lab.hip_r_in_pelvis_m.x(), -0.0707 * s, 2e-5);
  EXPECT_NEAR(lab.hip_r_in_pelvis_m.y(), -0.0661 * s, 2e-5);
  EXPECT_NEAR(lab.hip_l_in_pelvis_m.z(), -0.0835 * s, 2e-5);
  EXPECT_NEAR(lab.thigh.mass_kg + lab.shank.mass_kg + lab.foot.mass_kg,
              8.98403823 + 3.58100090 + 0.09658802 + 1.20735027 + 0.20920965, 1e-6);
  EXPECT_NEAR(2 * (lab.thigh.mass_kg + lab.shank.mass_kg + lab.foot.mass_kg) + lab.hat.mass_kg,
              kMassKg, 1e-3);
  std::printf("thigh %.4f m, shank %.4f m\n", lab.thigh_length_m, lab.shank_length_m);
  EXPECT_GT(lab.thigh_length_m, 0.35);
  EXPECT_LT(lab.thigh_length_m, 0.48);
}

// One small model written in both file generations reads the same.
std::string tiny_model(bool v4) {
  struct B {
    const char *name, *parent, *joint;
    double mass, loc_y, com_y;
  };
  const B bodies[] = {{"pelvis", "ground", "ground_pelvis", 10, 0, 0.05},
                      {"femur_r", "pelvis", "hip_r", 8, -0.07, -0.17},
                      {"tibia_r", "femur_r", "knee_r", 3.5, -0.40, -0.18},
                      {"calcn_r", "tibia_r", "ankle_r", 1.2, -0.43, 0.03},
                      {"femur_l", "pelvis", "hip_l", 8, -0.07, -0.17},
                      {"tibia_l", "femur_l", "knee_l", 3.5, -0.40, -0.18},
                      {"calcn_l", "tibia_l", "ankle_l", 1.2, -0.43, 0.03},
                      {"torso", "pelvis", "back", 30, 0.1, 0.3}};
  std::ostringstream x;
  x << "<OpenSimDocument Version=\"" << (v4 ? 40000 : 20302)
    << "\"><Model name=\"tiny\"><BodySet><objects>";
  std::ostringstream joints;
  for (const B& b : bodies) {
    x << "<Body name=\"" << b.name << "\"><mass>" << b.mass << "</mass><mass_center>0.01 "
      << b.com_y << " 0</mass_center>";
    const double z = std::string(b.name).back() == 'l' ? -0.08 : 0.08;
    const double lx = std::string(b.joint).rfind("hip", 0) == 0 ? -0.06 : 0.0;
    const double lz = std::string(b.joint).rfind("hip", 0) == 0 ? z : 0.0;
    std::ostringstream loc;
    loc << lx << " " << b.loc_y << " " << lz;
    if (v4) {
      x << "<inertia>0.1 0.02 0.1 0 0 0</inertia></Body>";
      joints << "<PinJoint name=\"" << b.joint << "\"><socket_parent_frame>" << b.parent
             << "_offset</socket_parent_frame><socket_child_frame>/bodyset/" << b.name
             << "</socket_child_frame><frames><PhysicalOffsetFrame name=\"" << b.parent
             << "_offset\"><socket_parent>/bodyset/" << b.parent << "</socket_parent><translation>"
             << loc.str() << "</translation><orientation>0 0 0</orientation>"
             << "</PhysicalOffsetFrame></frames></PinJoint>";
    } else {
      x << "<inertia_xx>0.1</inertia_xx><inertia_yy>0.02</inertia_yy><inertia_zz>0.1</inertia_zz>"
        << "<Joint><PinJoint name=\"" << b.joint << "\"><parent_body>" << b.parent
        << "</parent_body><location_in_parent>" << loc.str()
        << "</location_in_parent><orientation_in_parent>0 0 0</orientation_in_parent>"
        << "<location>0 0 0</location><orientation>0 0 0</orientation></PinJoint></Joint></Body>";
    }
  }
  x << "</objects></BodySet>";
  if (v4) x << "<JointSet><objects>" << joints.str() << "</objects></JointSet>";
  x << "</Model></OpenSimDocument>";
  return x.str();
}

TEST(OpenSimSubject, BothFileGenerationsReadAlike) {
  const og::api::LabModel a = og::api::osim_segments(og::api::parse_osim(tiny_model(false)));
  const og::api::LabModel b = og::api::osim_segments(og::api::parse_osim(tiny_model(true)));
  EXPECT_NEAR(a.thigh_length_m, 0.40, 1e-12);
  EXPECT_NEAR(a.shank_length_m, 0.43, 1e-12);
  EXPECT_NEAR(b.thigh_length_m, a.thigh_length_m, 1e-12);
  EXPECT_NEAR(b.hip_r_in_pelvis_m.x(), -0.06, 1e-12);
  EXPECT_NEAR(b.hip_l_in_pelvis_m.z(), -0.08, 1e-12);
  EXPECT_NEAR(b.hat.mass_kg, 40, 1e-12);
  for (const auto* s : {&a.thigh, &a.shank, &a.foot, &a.hat}) EXPECT_GT(s->inertia_kgm2, 0);
  EXPECT_NEAR(b.thigh.com_m.y(), a.thigh.com_m.y(), 1e-12);
  EXPECT_NEAR(b.thigh.inertia_kgm2, a.thigh.inertia_kgm2, 1e-12);
  // The thigh's COM 0.17 m below the hip on a 0.40 m thigh: 0.23 m above the knee.
  EXPECT_NEAR(a.thigh.com_m.y(), 0.23, 1e-12);
}

TEST(OpenSimSubject, ABadModelIsRefusedNamingWhatIsMissing) {
  json r = request(true);
  r["model"]["text"] =
      "<OpenSimDocument><Model name=\"x\"><BodySet><objects><Body name=\"pelvis\">"
      "<mass>10</mass></Body></objects></BodySet></Model></OpenSimDocument>";
  const auto e = og::test::error_of(r);
  EXPECT_EQ(e.field, "model.text");
  EXPECT_NE(std::string(e.what()).find("femur_r"), std::string::npos) << e.what();
  r["model"]["text"] = "<not xml";
  EXPECT_EQ(og::test::error_of(r).field, "model.text");
  r["model"] = {{"format", "urdf"}, {"text", "x"}};
  EXPECT_EQ(og::test::error_of(r).field, "model.format");
}

// The hip centre of a turned pelvis: origin + Rz(tilt) Rx(list) Ry(rotation) offset.
TEST(OpenSimSubject, HipCentresTurnWithThePelvis) {
  og::api::KinematicsInput k;
  k.pelvis = og::api::PelvisPose{{1.0}, {0.9}, {0.0}, {90.0}, {0.0}, {0.0}};
  og::api::HipCentrePlacement offset{"test", {-0.07, -0.06, 0.08}, {-0.07, -0.06, -0.08}};
  og::api::place_hip_centres(k, offset);
  // Tilted 90 deg counter-clockwise: (x, y) -> (-y, x).
  EXPECT_NEAR(k.hip_x_m[0], 1.0 + 0.06, 1e-12);
  EXPECT_NEAR(k.hip_y_m[0], 0.9 - 0.07, 1e-12);
  k.pelvis = og::api::PelvisPose{{0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {90.0}};
  og::api::place_hip_centres(k, offset);  // turned about y: z -> x for the right hip
  EXPECT_NEAR(k.hip_x_m[0], 0.08, 1e-12);
  EXPECT_NEAR(k.hip_l_x_m[0], -0.08, 1e-12);
}

}  // namespace

namespace {

// The .osim's markerset carries the subject's heel and toe-tip markers on the calcaneus
// (R.Heel, R.Toe.Tip, placed by the Scale tool): posed by the IK they give the feet's floor
// points as a marker trial's do. Along the foot they are the markers' own places relative to the
// ankle (the subtalar offset plus the marker's location in calcn_r: -0.0747 and 0.2166 m), within
// the few mm the foot-flat pose turns them.
TEST(OpenSimSubject, TheModelsFootMarkersGiveTheFeetsFloorPoints) {
  const json r = og::api::to_json(og::test::analysed(request(true)));
  const json& g = r["model"]["foot_geometry"];
  EXPECT_EQ(g["source"], "recording");
  EXPECT_NE(g["detail"].get<std::string>().find("R.Toe.Tip"), std::string::npos) << g["detail"];
  EXPECT_NEAR(g["heel_m"]["x"].get<double>(), -0.05432871 - 0.02034258, 0.005);
  EXPECT_NEAR(g["toe_m"]["x"].get<double>(), -0.05432871 + 0.27090393, 0.005);
  EXPECT_EQ(r["model"]["segment_lengths_m"]["foot"]["source"], "recording");
  // A model without those markers keeps Winter's shape, as a marker trial without them does.
  json bare = request(true);
  std::string text = bare["model"]["text"];
  for (const char* name : {"R.Toe.Tip", "L.Toe.Tip", "R.Heel", "L.Heel"}) {
    const auto at = text.find(std::string("<Marker name=\"") + name + "\"");
    ASSERT_NE(at, std::string::npos) << name;
    text.replace(at, std::string("<Marker name=\"").size() + std::strlen(name) + 1,
                 std::string("<Marker name=\"x") + name + "\"");
  }
  bare["model"]["text"] = text;
  EXPECT_EQ(og::api::to_json(og::test::analysed(bare))["model"]["foot_geometry"]["source"],
            "height");
}

}  // namespace

namespace {

// A .mot without a coordinate that moves the model's legs (here hip_adduction_r, its column
// renamed) keeps the sagittal sums, and says so.
TEST(OpenSimSubject, AMotTheModelCannotBePosedByIsWarned) {
  json r = request(true);
  r.erase("grf");
  std::string mot = data_file("subject01_walk1_ik.mot");
  mot.replace(mot.find("hip_adduction_r"), 15, "hip_adductn_r_x");
  r["kinematics"]["text"] = mot;
  const json out = og::api::to_json(og::test::analysed(r));
  bool warned = false;
  for (const auto& w : out["warnings"])
    if (w["code"] == "osim_pose_not_used") warned = w["field"] == "model.text";
  EXPECT_TRUE(warned) << out["warnings"];
}

}  // namespace

namespace {

// The same IK with its pelvis turned by a heading about the vertical (pelvis_rotation + deg).
std::string turned_ik(double heading_deg) {
  std::istringstream in(data_file("subject01_walk1_ik.mot"));
  std::string out, line;
  bool rows = false;
  int column = -1;
  while (std::getline(in, line)) {
    if (rows && column >= 0) {
      std::istringstream row(line);
      std::vector<std::string> cells;
      for (std::string c; row >> c;) cells.push_back(c);
      cells[column] = std::to_string(std::stod(cells[column]) + heading_deg);
      line.clear();
      for (const auto& c : cells) line += (line.empty() ? "" : "\t") + c;
    }
    if (line.starts_with("time")) {
      std::istringstream labels(line);
      int i = 0;
      for (std::string c; labels >> c; ++i)
        if (c == "pelvis_rotation") column = i;
      rows = true;
    }
    out += line + "\n";
  }
  return out;
}

bool warns_off_axis(const og::api::KinematicsInput& k) {
  for (const auto& w : k.warnings)
    if (w.code == "walking_off_axis") return w.field == "kinematics.text";
  return false;
}

}  // namespace

// The conversion takes the ground's +x as the walking direction: a recording whose pelvis faces
// 30 deg off it is read with a warning saying so; the recording as the lab wrote it (mean
// pelvis_rotation within a few degrees of 0) gets none.
TEST(OpenSimSubject, AHeadingOffTheGroundsXIsWarned) {
  EXPECT_FALSE(warns_off_axis(og::api::parse_kinematics_mot(turned_ik(0), std::nullopt)));
  EXPECT_TRUE(warns_off_axis(og::api::parse_kinematics_mot(turned_ik(30), std::nullopt)));
  EXPECT_FALSE(warns_off_axis(og::api::parse_kinematics_mot(turned_ik(-10), std::nullopt)));
}
