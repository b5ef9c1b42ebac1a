// A .trc with a clinical marker set (Plug-in Gait) read through the same landmarks as a C3D's:
// the shipped Plug-in Gait trial's points written out as a .trc (every value as the C3D holds it,
// 17 significant digits) give the C3D's joint centres and moments, with the lab's centres and
// with centres computed from the markers and the subject's measurements; and a .trc with
// neither trochanters nor pelvis markers is refused naming what is missing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "analysis/subject_model.hpp"
#include "formats/c3d_file.hpp"
#include "mirror_walk.hpp"
#include "request_helpers.hpp"

namespace {

using nlohmann::json;

const char* kTrial = "btk_pig_motion3_ff.c3d";

// The trial's points named in `names` (file label -> .trc name) as a .trc in mm, over the frames
// at which all of them are recorded (the C3D's own values, no gap filled).
std::string trc_of(const og::api::C3dFile& f,
                   const std::vector<std::pair<std::string, std::string>>& names) {
  std::vector<std::size_t> index;
  for (const auto& [label, _] : names) {
    std::size_t at = 0;
    while (at < f.point_labels.size() && f.point_labels[at] != label) ++at;
    EXPECT_LT(at, f.point_labels.size()) << label;
    index.push_back(at);
  }
  const std::size_t n = f.point_labels.size();
  std::vector<std::size_t> frames;
  for (std::size_t i = 0; i < f.frames; ++i) {
    bool all = true;
    for (std::size_t p : index)
      for (double v : f.points[i * n + p]) all = all && std::isfinite(v);
    if (all) frames.push_back(i);
  }
  std::string out = "PathFileType\t4\t(X/Y/Z)\ttrial.trc\n";
  out +=
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
      "OrigNumFrames\n";
  char line[256];
  std::snprintf(line, sizeof line, "%g\t%g\t%zu\t%zu\t%s\t%g\t%ld\t%zu\n", f.point_rate_hz,
                f.point_rate_hz, frames.size(), names.size(), f.point_units.c_str(),
                f.point_rate_hz, f.first_frame, f.frames);
  out += line;
  out += "Frame#\tTime";
  for (const auto& [_, name] : names) out += "\t" + name + "\t\t";
  out += "\n\t";
  for (std::size_t k = 1; k <= names.size(); ++k)
    out += "\tX" + std::to_string(k) + "\tY" + std::to_string(k) + "\tZ" + std::to_string(k);
  out += "\n\n";
  for (std::size_t i : frames) {
    std::snprintf(line, sizeof line, "%zu\t%.17g", f.first_frame + i,
                  (f.first_frame - 1 + static_cast<double>(i)) / f.point_rate_hz);
    out += line;
    for (std::size_t p : index)
      for (double v : f.points[i * n + p]) {
        std::snprintf(line, sizeof line, "\t%.17g", v);
        out += line;
      }
    out += "\n";
  }
  return out;
}

// The Plug-in Gait lower body's surface markers.
std::vector<std::pair<std::string, std::string>> surface_markers() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const char* s : {"R", "L"})
    for (const char* m : {"ASI", "PSI", "THI", "KNE", "TIB", "ANK", "HEE", "TOE"})
      out.emplace_back(std::string(s) + m, std::string(s) + m);
  return out;
}

// The C3D's bytes with its Plug-in Gait centres' labels (RFEP, RFEO, RTIO, ...) renamed, so that
// its centres are computed from the markers as the .trc's are.
std::string without_lab_centres(std::string bytes) {
  for (const char* label : {"RFEP", "RFEO", "RTIO", "LFEP", "LFEO", "LTIO"}) {
    const std::string padded = std::string(label) + "  ";
    const std::size_t at = bytes.find(padded);
    EXPECT_NE(at, std::string::npos) << label;
    EXPECT_EQ(bytes.find(padded, at + 1), std::string::npos) << label;  // the label, only once
    bytes[at + 3] = 'X';
  }
  return bytes;
}

double processing_m(const og::api::C3dFile& f, const char* name) {
  return f.parameter(std::string("PROCESSING:") + name)->numbers[0] * 1e-3;
}

// PROCESSING's measurements as the request gives them.
json measurements_of(const og::api::C3dFile& f) {
  return {{"leg_length",
           {{"right", processing_m(f, "RLEGLENGTH")}, {"left", processing_m(f, "LLEGLENGTH")}}},
          {"knee_width",
           {{"right", processing_m(f, "RKNEEWIDTH")}, {"left", processing_m(f, "LKNEEWIDTH")}}},
          {"ankle_width",
           {{"right", processing_m(f, "RANKLEWIDTH")}, {"left", processing_m(f, "LANKLEWIDTH")}}},
          {"asis_trochanter",
           {{"right", processing_m(f, "RASISTROCANTERDISTANCE")},
            {"left", processing_m(f, "LASISTROCANTERDISTANCE")}}},
          {"inter_asis", processing_m(f, "INTERASISDISTANCE")}};
  // This trial's PROCESSING gives no MARKERDIAMETER: both take Plug-in Gait's 14 mm, said so.
}

json c3d_request(const std::string& bytes) {
  return {{"kinematics", {{"format", "c3d"}, {"data_base64", og::test::base64(bytes)}}},
          {"options", {{"fit", {{"method", "none"}}}}}};
}

json trc_request(const std::string& text, const og::api::C3dFile& f) {
  return {{"subject",
           {{"height_m", processing_m(f, "HEIGHT")},
            {"mass_kg", f.parameter("PROCESSING:BODYMASS")->numbers[0]},
            {"measurements_m", measurements_of(f)}}},
          {"kinematics", {{"format", "trc"}, {"text", text}}},
          {"options", {{"fit", {{"method", "none"}}}}}};
}

// The events a result analysed, in the recording's clock, as the request gives them.
json events_of(const og::api::AnalysisResult& r) {
  const double t0 = r.stride.start_s;
  return {{"heel_strike_r_s", t0},
          {"toe_off_l_s", t0 + r.events.toe_off_l_s},
          {"heel_strike_l_s", t0 + r.events.heel_strike_l_s},
          {"toe_off_r_s", t0 + r.events.toe_off_r_s},
          {"stride_time_s", r.events.stride_time_s}};
}

struct Difference {
  double centre_m = 0, moment_nm = 0, largest_moment_nm = 0;
};

// The two requests' joint centres (as read) and moments (as analysed on the same events).
Difference compared(json c3d, json trc) {
  const auto kc = og::api::parse_request(c3d).kinematics;
  const auto kt = og::api::parse_request(trc).kinematics;
  Difference d;
  EXPECT_TRUE(kc->joint_centres && kt->joint_centres);
  EXPECT_EQ(kc->time_s.size(), kt->time_s.size());
  EXPECT_EQ(kc->lab_axes, kt->lab_axes);
  for (int k = 0; k < 2; ++k) {
    const auto &a = kc->joint_centres->legs[k], &b = kt->joint_centres->legs[k];
    for (auto m :
         {&og::api::JointCentreTracks::Leg::hip_m, &og::api::JointCentreTracks::Leg::knee_m,
          &og::api::JointCentreTracks::Leg::ankle_m}) {
      EXPECT_EQ((a.*m).size(), (b.*m).size());
      for (std::size_t i = 0; i < (a.*m).size() && i < (b.*m).size(); ++i)
        for (int c = 0; c < 3; ++c)
          d.centre_m = std::max(d.centre_m, std::abs((a.*m)[i][c] - (b.*m)[i][c]));
    }
  }
  const auto a = og::test::analysed(c3d);
  trc["kinematics"]["events"] = c3d["kinematics"]["events"] = events_of(a);
  const auto ra = og::test::analysed(c3d), rb = og::test::analysed(trc);
  for (std::size_t j = 0; j < ra.moments_nm.size(); ++j) {
    EXPECT_EQ(ra.moments_nm[j].size(), rb.moments_nm[j].size());
    for (std::size_t i = 0; i < ra.moments_nm[j].size() && i < rb.moments_nm[j].size(); ++i) {
      d.moment_nm = std::max(d.moment_nm, std::abs(ra.moments_nm[j][i] - rb.moments_nm[j][i]));
      d.largest_moment_nm = std::max(d.largest_moment_nm, std::abs(ra.moments_nm[j][i]));
    }
  }
  EXPECT_TRUE(ra.marker_set && rb.marker_set);
  EXPECT_EQ(ra.marker_set->recognised, rb.marker_set->recognised);
  EXPECT_EQ(ra.marker_set->notes, rb.marker_set->notes);
  EXPECT_EQ(ra.marker_set->landmarks.size(), rb.marker_set->landmarks.size());
  for (std::size_t l = 0;
       l < ra.marker_set->landmarks.size() && l < rb.marker_set->landmarks.size(); ++l) {
    EXPECT_EQ(ra.marker_set->landmarks[l].landmark, rb.marker_set->landmarks[l].landmark);
    EXPECT_EQ(ra.marker_set->landmarks[l].source, rb.marker_set->landmarks[l].source);
  }
  return d;
}

int sources(const og::api::AnalysisResult& r, const char* source) {
  int n = 0;
  for (const auto& l : r.marker_set->landmarks) n += l.source == source;
  return n;
}

// The surface markers alone: the .trc's hips from Davis et al. and its knees and ankles from the
// chord function, with the request's measurements, land where the C3D's (its own centres renamed
// away, PROCESSING's measurements) do.
TEST(TrcClinical, APlugInGaitTrcGivesTheC3dsComputedCentresAndMoments) {
  const std::string bytes = og::test::real_c3d(kTrial);
  ASSERT_FALSE(bytes.empty());
  const auto f = og::api::read_c3d(bytes, "x");
  const std::string trc = trc_of(f, surface_markers());
  const json c3d = c3d_request(without_lab_centres(bytes)), t = trc_request(trc, f);
  const auto r = og::test::analysed(t);
  ASSERT_TRUE(r.marker_set);
  EXPECT_NE(r.marker_set->recognised.find("Plug-in Gait"), std::string::npos);
  EXPECT_EQ(sources(r, "computed"), 7);  // hips, knees, ankles and the trunk
  for (const auto& l : r.marker_set->landmarks)
    if (l.landmark == "hip_r") {
      EXPECT_NE(l.method.find("Davis"), std::string::npos);
    }
  ASSERT_EQ(r.marker_set->notes.size(), 1u);
  EXPECT_NE(r.marker_set->notes[0].find("marker diameter 14 mm"), std::string::npos);
  const Difference d = compared(c3d, t);
  std::printf(
      ".trc vs C3D, centres computed: centres %.2g m, moments %.2g N m apart (largest %.0f)\n",
      d.centre_m, d.moment_nm, d.largest_moment_nm);
  EXPECT_LT(d.centre_m, 1e-6);
  EXPECT_LT(d.moment_nm, 1e-6);
  EXPECT_GT(d.largest_moment_nm, 20.0);
}

// The .trc's rows from the fraction `from` to `to` of its frames, its NumFrames set to match.
std::string frames_of(const std::string& trc, double from, double to) {
  std::istringstream in(trc);
  std::vector<std::string> head, rows;
  std::string line;
  for (int i = 0; i < 6 && std::getline(in, line); ++i) head.push_back(line);
  while (std::getline(in, line))
    if (!line.empty()) rows.push_back(line);
  std::istringstream values(head[2]);
  std::vector<std::string> v;
  for (std::string x; std::getline(values, x, '\t');) v.push_back(x);
  const std::size_t a = from * rows.size(), b = to * rows.size();
  v[2] = std::to_string(b - a);
  std::string out = head[0] + "\n" + head[1] + "\n";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? "\t" : "") + v[i];
  out += "\n" + head[3] + "\n" + head[4] + "\n" + head[5] + "\n";
  for (std::size_t i = a; i < b; ++i) out += rows[i] + "\n";
  return out;
}

// A static trial (.trc) with the clinical set: its landmarks are the walking trial's own
// (Davis' hips, the chord function's knees and ankles, with the request's measurements), so a
// third of the walk's frames sent as the static trial give the lengths that same third gives as a
// recording; the analysis takes them (static_trial), and its left stride is mirrored as the right
// with the static trial's legs swapped (og::test's guard).
TEST(TrcClinical, AStaticTrcWithAClinicalSetGivesTheLengthsOfItsFrames) {
  const std::string bytes = og::test::real_c3d(kTrial);
  ASSERT_FALSE(bytes.empty());
  const auto f = og::api::read_c3d(bytes, "x");
  const std::string walk = trc_of(f, surface_markers()), still = frames_of(walk, 0.33, 0.66);
  json with_static = trc_request(walk, f);
  with_static["static"] = {{"format", "trc"}, {"text", still}};
  const auto a = og::api::subject_model(og::api::parse_request(with_static));
  const auto b = og::api::subject_model(og::api::parse_request(trc_request(still, f)));
  const auto whole = og::api::subject_model(og::api::parse_request(trc_request(walk, f)));
  ASSERT_EQ(a.lengths.size(), b.lengths.size());
  for (std::size_t i = 0; i < a.lengths.size(); ++i) {
    const auto &s = a.lengths[i], &r = b.lengths[i];
    if (r.source != "recording") continue;
    std::printf(
        "%s: static third %.4f m, the same frames as a recording %.4f m, whole walk %.4f m\n",
        s.segment.c_str(), s.length_m, r.length_m, whole.lengths[i].length_m);
    EXPECT_EQ(s.source, "static_trial") << s.segment;
    EXPECT_NEAR(s.length_m, r.length_m, 1e-9) << s.segment;
  }
  EXPECT_EQ(a.lengths[0].segment, "thigh");
  EXPECT_EQ(b.lengths[0].source, "recording");  // the thigh at least: Davis' hips to the knees
  const json r = og::api::to_json(og::test::analysed(with_static));
  EXPECT_EQ(r["model"]["segment_lengths_m"]["thigh"]["source"], "static_trial");
  // The foot's length is the height's (the set's forefoot is a metatarsal head), said once though
  // both the static trial and the recording say it.
  const std::string foot = r["model"]["segment_lengths_m"]["foot"]["detail"];
  const std::size_t said = foot.find("the foot's length is not measured");
  ASSERT_NE(said, std::string::npos) << foot;
  EXPECT_EQ(foot.find("the foot's length is not measured", said + 1), std::string::npos) << foot;
  with_static["kinematics"]["stride_side"] = "left";
  og::test::expect_every_field_mirrored("Plug-in Gait .trc with a static .trc", with_static);
  const json left = og::api::to_json(og::test::analysed(with_static));
  for (const char* segment : {"thigh", "shank", "foot"})
    EXPECT_EQ(left["model"]["segment_lengths_m"][segment], r["model"]["segment_lengths_m"][segment])
        << segment;
}

// The lab's own centres in the .trc (pyCGM2's names RHJC/RKJC/RAJC for Nexus' RFEP/RFEO/RTIO) are
// read from it, as the C3D's are.
TEST(TrcClinical, TheLabsOwnCentresInATrcAreReadAsTheC3dsAre) {
  const std::string bytes = og::test::real_c3d(kTrial);
  ASSERT_FALSE(bytes.empty());
  const auto f = og::api::read_c3d(bytes, "x");
  auto names = surface_markers();
  for (const char* s : {"R", "L"})
    for (const auto& [nexus, cgm] : {std::pair{"FEP", "HJC"}, {"FEO", "KJC"}, {"TIO", "AJC"}})
      names.emplace_back(std::string(s) + nexus, std::string(s) + cgm);
  json t = trc_request(trc_of(f, names), f);
  t["subject"].erase("measurements_m");  // centres from the file need none
  const auto r = og::test::analysed(t);
  ASSERT_TRUE(r.marker_set);
  EXPECT_EQ(sources(r, "file"), 6);
  for (const auto& l : r.marker_set->landmarks)
    if (l.landmark == "knee_l") {
      EXPECT_EQ(l.points, std::vector<std::string>{"LKJC"});
    }
  const Difference d = compared(c3d_request(bytes), t);
  std::printf(".trc vs C3D, the lab's centres: centres %.2g m, moments %.2g N m apart\n",
              d.centre_m, d.moment_nm);
  EXPECT_LT(d.centre_m, 1e-6);
  EXPECT_LT(d.moment_nm, 1e-6);
}

// Without measurements the .trc's hips are Harrington's and its knees and ankles the lateral
// markers, each said as such; the lab's Z-up frame is found as a C3D's.
TEST(TrcClinical, WithoutMeasurementsTheRegressionAndTheMarkersStandInSaidAsSuch) {
  const std::string bytes = og::test::real_c3d(kTrial);
  ASSERT_FALSE(bytes.empty());
  const auto f = og::api::read_c3d(bytes, "x");
  json t = trc_request(trc_of(f, surface_markers()), f);
  t["subject"].erase("measurements_m");
  const auto k = og::api::parse_request(t).kinematics;
  ASSERT_TRUE(k->marker_set);
  for (const auto& l : k->marker_set->landmarks) {
    if (l.landmark == "hip_r") {
      EXPECT_EQ(l.source, "computed");
      EXPECT_NE(l.method.find("Harrington"), std::string::npos);
      EXPECT_NE(l.method.find("subject.measurements_m.leg_length"), std::string::npos);
    }
    if (l.landmark == "knee_r") {
      EXPECT_EQ(l.source, "marker");
    }
  }
  EXPECT_TRUE(k->marker_set->notes.empty());    // neither regression takes the marker's diameter
  EXPECT_EQ(k->lab_axes, "forward +Y, up +Z");  // the lab's frame, found as a C3D's
}

TEST(TrcClinical, MeasurementsAreCheckedFieldByField) {
  const std::string bytes = og::test::real_c3d(kTrial);
  ASSERT_FALSE(bytes.empty());
  const auto f = og::api::read_c3d(bytes, "x");
  json t = trc_request(trc_of(f, surface_markers()), f);
  t["subject"]["measurements_m"]["knee_width"]["left"] = 1.2;
  EXPECT_EQ(og::test::error_of(t).field, "subject.measurements_m.knee_width.left");
  t["subject"]["measurements_m"]["knee_width"] = {{"middle", 0.1}};
  EXPECT_EQ(og::test::error_of(t).code, "unknown_field");
  t["subject"]["measurements_m"] = {{"leg_lenght", 0.9}};
  EXPECT_EQ(og::test::error_of(t).field, "subject.measurements_m.leg_lenght");
}

// A C3D sent with subject.measurements_m: the request's value comes before the file's PROCESSING
// one, and where the two differ the response says so, naming the field; the same value as the
// file's changes nothing and is not remarked on.
TEST(TrcClinical, AC3dsRequestMeasurementComesBeforeItsProcessingAndADifferenceIsSaid) {
  const std::string bytes = without_lab_centres(og::test::real_c3d(kTrial));
  const auto f = og::api::read_c3d(bytes, "x");
  const auto warned = [](const og::api::KinematicsInput& k) {
    std::vector<std::string> fields;
    for (const auto& w : k.warnings)
      if (w.code == "measurement_differs_from_file") fields.push_back(w.field);
    return fields;
  };
  const auto plain = og::api::parse_request(c3d_request(bytes)).kinematics;
  json same = c3d_request(bytes);
  same["subject"] = {{"measurements_m", measurements_of(f)}};
  const auto k_same = og::api::parse_request(same).kinematics;
  EXPECT_TRUE(warned(*k_same).empty());
  json longer = same;
  longer["subject"]["measurements_m"]["leg_length"]["right"] = processing_m(f, "RLEGLENGTH") + 0.05;
  const auto k_longer = og::api::parse_request(longer).kinematics;
  EXPECT_EQ(warned(*k_longer), std::vector<std::string>{"subject.measurements_m.leg_length.right"});
  // Davis' hip centres both take the mean leg length (as Plug-in Gait does): both hips move, by
  // the same amount.
  double same_m = 0, right_moved_m = 0, left_moved_m = 0;
  const auto &hp = plain->joint_centres->legs, &hs = k_same->joint_centres->legs,
             &hl = k_longer->joint_centres->legs;
  const auto apart_m = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  };
  for (std::size_t i = 0; i < hp[0].hip_m.size(); ++i) {
    same_m = std::max(same_m, apart_m(hp[0].hip_m[i], hs[0].hip_m[i]));
    right_moved_m = std::max(right_moved_m, apart_m(hp[0].hip_m[i], hl[0].hip_m[i]));
    left_moved_m = std::max(left_moved_m, apart_m(hp[1].hip_m[i], hl[1].hip_m[i]));
  }
  std::printf("right leg 5 cm longer: right hip moved %.4f m, left %.4f m\n", right_moved_m,
              left_moved_m);
  EXPECT_EQ(same_m, 0.0);
  EXPECT_GT(right_moved_m, 1e-3);
  EXPECT_NEAR(left_moved_m, right_moved_m, 1e-9);
}

// Neither trochanters nor ASIS/PSIS: the refusal names the hip's missing markers, both kinds.
TEST(TrcClinical, ASetWithNeitherTrochantersNorPelvisMarkersIsRefusedNamingThem) {
  const std::string bytes = og::test::real_c3d(kTrial);
  ASSERT_FALSE(bytes.empty());
  const auto f = og::api::read_c3d(bytes, "x");
  std::vector<std::pair<std::string, std::string>> legs;
  for (const auto& m : surface_markers())
    if (m.first.find("SI") == std::string::npos) legs.push_back(m);
  const auto e = og::test::error_of(trc_request(trc_of(f, legs), f));
  std::printf("refused: %s\n", e.what());
  EXPECT_EQ(e.field, "kinematics.text");
  const std::string message = e.what();
  EXPECT_NE(message.find("RGT"), std::string::npos);   // a trochanter
  EXPECT_NE(message.find("RASI"), std::string::npos);  // and the pelvis markers
  EXPECT_NE(message.find("RPSI"), std::string::npos);
}

// The set is named for the markers only it has, not for the ASIS markers' naming style alone
// (R.ASIS is Codamotion's, Motion Analysis' and Rajagopal's walk's): the trial's surface markers
// under each set's names (Plug-in Gait's thigh and tibia wands as the set's own wands or clusters)
// give the same landmarks and angles, named as their set.
TEST(TrcClinical, EachSetIsNamedForTheMarkersOnlyItHas) {
  const std::string bytes = og::test::real_c3d(kTrial);
  ASSERT_FALSE(bytes.empty());
  const auto f = og::api::read_c3d(bytes, "x");
  // Plug-in Gait's ASI, PSI, THI, KNE, TIB, ANK, HEE, TOE under each set's names (R./L. prefixed).
  const std::vector<std::pair<std::vector<std::string>, std::string>> sets = {
      {{"ASI", "PSI", "THI", "KNE", "TIB", "ANK", "HEE", "TOE"}, "Plug-in Gait"},
      {{"ASIS", "PSIS", "Ant.Fem.", "Knee", "Ant.Tib.", "Ankle", "Heel", "Toe"}, "Codamotion"},
      {{"ASIS", "PSIS", "Thigh", "Knee", "Shank", "Ankle", "Heel", "Toe"}, "Motion Analysis"},
      {{"ASIS", "PSIS", "TH1", "Knee", "SH1", "Ankle", "Heel", "Toe"}, "Rajagopal"},
      {{"ASIS", "PSIS", "Thigh.Upper", "Knee", "Shank.Upper", "Ankle", "Heel", "Toe"},
       "R.ASIS names"},
      {{"EAS", "EPS", "CUI", "CL", "JAM", "ML", "CAL", "MT5"}, "MAC's French names"}};
  const char* pig[] = {"ASI", "PSI", "THI", "KNE", "TIB", "ANK", "HEE", "TOE"};
  std::map<std::string, std::vector<double>> first_angles;
  for (const auto& [names, expected] : sets) {
    std::vector<std::pair<std::string, std::string>> renamed;
    for (const char* s : {"R", "L"})
      for (std::size_t i = 0; i < names.size(); ++i) {
        const bool dotted = names[i] != pig[i] && names[0] == "ASIS";
        const std::string dot = dotted ? "." : "";
        renamed.emplace_back(std::string(s) + pig[i], std::string(s) + dot + names[i]);
      }
    json t = trc_request(trc_of(f, renamed), f);
    t["subject"].erase("measurements_m");
    const auto k = og::api::parse_request(t).kinematics;
    ASSERT_TRUE(k->marker_set) << expected;
    std::printf("%s: %s\n", expected.c_str(), k->marker_set->recognised.c_str());
    EXPECT_NE(k->marker_set->recognised.find(expected), std::string::npos)
        << k->marker_set->recognised;
    if (expected != "Codamotion") {
      EXPECT_EQ(k->marker_set->recognised.find("Codamotion"), std::string::npos);
    }
    for (const auto& l : k->marker_set->landmarks)
      if (l.landmark == "hip_r") {
        EXPECT_EQ(l.source, "computed") << expected;
      }
    if (first_angles.empty()) first_angles = k->angles_deg;
    EXPECT_EQ(k->angles_deg, first_angles) << expected;  // the same markers, the same landmarks
  }
}

}  // namespace

namespace {

// The .trc's rows and cells, and back.
std::vector<std::vector<std::string>> rows_of(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) {
    rows.emplace_back();
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, '\t');) rows.back().push_back(c);
    if (!line.empty() && line.back() == '\t') rows.back().push_back("");
  }
  return rows;
}

std::string text_of(const std::vector<std::vector<std::string>>& rows) {
  std::string out;
  for (const auto& r : rows) {
    for (std::size_t c = 0; c < r.size(); ++c) out += (c ? "\t" : "") + r[c];
    out += "\n";
  }
  return out;
}

// Reader variants of real exports: a marker no landmark uses may have gaps (BTKData's and
// OpenSim's files leave them empty or NaN); a used marker's gap at the start leaves those rows
// out with a warning, as a C3D's frames are, and so does 0, 0, 0; names two tabs apart (a MATLAB
// writer's) and header values spread over empty cells read as OpenSim reads them.
TEST(TrcClinical, RealExportsVariantsReadAsTheCleanFile) {
  const std::string bytes = og::test::real_c3d(kTrial);
  ASSERT_FALSE(bytes.empty());
  const auto f = og::api::read_c3d(bytes, "x");
  auto names = surface_markers();
  names.emplace_back("RFEP", "XTRA");  // a marker no landmark takes
  const std::string clean = trc_of(f, names);
  const auto clean_k = og::api::parse_request(trc_request(clean, f)).kinematics;
  auto rows = rows_of(clean);
  const std::size_t extra = 2 + 3 * (names.size() - 1), knee = 2 + 3 * 3;  // XTRA, RKNE
  for (std::size_t i = 6; i < rows.size(); i += 7) rows[i][extra] = rows[i][extra + 1] = "";
  rows[10][extra + 2] = "NaN";
  const auto unused_gaps = og::api::parse_request(trc_request(text_of(rows), f)).kinematics;
  EXPECT_EQ(unused_gaps->hip_x_m, clean_k->hip_x_m);
  EXPECT_EQ(unused_gaps->angles_deg, clean_k->angles_deg);

  for (std::size_t i = 6; i < 11; ++i) rows[i][knee] = "NaN";  // RKNE's first 5 rows
  const auto left_out = og::api::parse_request(trc_request(text_of(rows), f)).kinematics;
  EXPECT_EQ(left_out->time_s.size() + 5, clean_k->time_s.size());
  EXPECT_EQ(left_out->time_s.front(), clean_k->time_s[5]);
  bool warned = false;
  for (const auto& w : left_out->warnings)
    warned = warned || (w.code == "frames_left_out" &&
                        w.message.find("marker 'RKNE' has no position") != std::string::npos);
  EXPECT_TRUE(warned);

  // 0, 0, 0 (a marker not seen, as exporters from C3D write it) on RHEE's last 4 rows
  auto zeros = rows_of(clean);
  const std::size_t heel = 2 + 3 * 6;
  for (std::size_t i = zeros.size() - 4; i < zeros.size(); ++i)
    zeros[i][heel] = zeros[i][heel + 1] = zeros[i][heel + 2] = "0";
  const auto unseen = og::api::parse_request(trc_request(text_of(zeros), f)).kinematics;
  EXPECT_EQ(unseen->time_s.size() + 4, clean_k->time_s.size());
  EXPECT_EQ(unseen->time_s.front(), clean_k->time_s.front());

  auto spread = rows_of(clean);
  for (std::size_t r : {1u, 2u}) {  // DataRate\t\tCameraRate... and its values the same way
    std::vector<std::string> wide;
    for (const auto& c : spread[r]) wide.insert(wide.end(), {c, ""});
    spread[r] = wide;
  }
  spread[1] = rows_of(clean)[1];  // the names stay one a cell, the values spread
  std::vector<std::string> names_row = {"Frame#", "Time", ""};
  for (const auto& [_, n] : names) names_row.insert(names_row.end(), {n, ""});
  spread[3] = names_row;  // two tabs after each name, one more after Time
  const auto variant = og::api::parse_request(trc_request(text_of(spread), f)).kinematics;
  EXPECT_EQ(variant->hip_x_m, clean_k->hip_x_m);
  EXPECT_EQ(variant->angles_deg, clean_k->angles_deg);
}

// The shipped trial's surface markers as a .trc, and that file read (text empty without the trial).
struct CleanTrc {
  og::api::C3dFile f;
  std::string text;
  og::api::KinematicsInput k;
};

CleanTrc clean_trc() {
  CleanTrc c;
  const std::string bytes = og::test::real_c3d(kTrial);
  EXPECT_FALSE(bytes.empty());
  if (bytes.empty()) return c;
  c.f = og::api::read_c3d(bytes, "x");
  c.text = trc_of(c.f, surface_markers());
  c.k = *og::api::parse_request(trc_request(c.text, c.f)).kinematics;
  return c;
}

bool has_warning(const og::api::KinematicsInput& k, const char* code, const std::string& words) {
  for (const auto& w : k.warnings)
    if (w.code == code && w.message.find(words) != std::string::npos) return true;
  return false;
}

// Cells after the named markers' columns in whole X, Y, Z triples (unnamed markers, as Motion
// Analysis' EVaRT writes them: BTKData's Gait.trc) are left out as BTK reads them, with a warning;
// extra cells that are not whole triples (a row shifted) are still refused naming the line.
TEST(TrcClinical, UnnamedMarkersAfterTheNamedOnesAreLeftOutAsBtkReadsThem) {
  const CleanTrc c = clean_trc();
  ASSERT_FALSE(c.text.empty());
  auto rows = rows_of(c.text);
  for (std::size_t i = 6; i < rows.size(); i += 3)
    rows[i].insert(rows[i].end(), {"12.5", "-3", "800", "", "", "", "1", "2", "3", ""});
  const auto unnamed = og::api::parse_request(trc_request(text_of(rows), c.f)).kinematics;
  EXPECT_EQ(unnamed->hip_x_m, c.k.hip_x_m);
  EXPECT_EQ(unnamed->angles_deg, c.k.angles_deg);
  EXPECT_TRUE(has_warning(*unnamed, "unnamed_markers_ignored", "up to 3 markers"));
  EXPECT_FALSE(has_warning(c.k, "unnamed_markers_ignored", ""));

  rows[9].push_back("7");  // line 10: 4 cells past the named markers, not whole triples
  const auto e = og::test::error_of(trc_request(text_of(rows), c.f));
  EXPECT_EQ(e.field, "kinematics.text");
  EXPECT_NE(std::string(e.what()).find("line 10"), std::string::npos) << e.what();
}

// A landmark marker's short gap within the rows (up to 10) is filled as a C3D's is (a cubic
// through the two recorded rows either side), with a warning naming it; before, the rows analysed
// were the longest run without it. A longer gap is not filled.
TEST(TrcClinical, AShortGapOnALandmarkMarkerIsFilledAsAC3dsIs) {
  const CleanTrc c = clean_trc();
  ASSERT_FALSE(c.text.empty());
  auto rows = rows_of(c.text);
  const std::size_t knee = 2 + 3 * 3, heel = 2 + 3 * 6, mid = rows.size() / 2;  // RKNE, RHEE
  for (std::size_t k = 0; k < 3; ++k) rows[mid][knee + k] = "";
  for (std::size_t i = mid + 20; i < mid + 23; ++i) rows[i][heel] = rows[i][heel + 1] = "NaN";
  const auto filled = og::api::parse_request(trc_request(text_of(rows), c.f)).kinematics;
  ASSERT_EQ(filled->time_s, c.k.time_s);  // no row left out
  EXPECT_TRUE(has_warning(*filled, "marker_gaps_filled", "'RKNE' "));
  EXPECT_TRUE(has_warning(*filled, "marker_gaps_filled", "(3 rows)"));
  double worst_deg = 0;
  for (const auto& [segment, angles] : c.k.angles_deg)
    for (std::size_t i = 0; i < angles.size(); ++i)
      worst_deg = std::max(worst_deg, std::abs(filled->angles_deg.at(segment)[i] - angles[i]));
  std::printf("a 1-row and a 3-row gap filled: segment angles within %.3g deg of the file's\n",
              worst_deg);
  EXPECT_GT(worst_deg, 0.0);  // the filled rows are the cubic's, not the file's
  EXPECT_LT(worst_deg, 0.5);

  for (std::size_t i = mid; i < mid + 11; ++i) rows[i][knee] = "";  // 11 rows: not filled
  const auto long_gap = og::api::parse_request(trc_request(text_of(rows), c.f)).kinematics;
  EXPECT_LT(long_gap->time_s.size(), c.k.time_s.size());
  EXPECT_TRUE(has_warning(*long_gap, "frames_left_out", "RKNE"));
}

}  // namespace
