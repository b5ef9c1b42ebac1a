// Marker names as labs export them (issue 27): the same landmark under another case, a subject
// prefix or padding is the same marker; a name two recorded points answer to is refused naming
// both; a trial whose legs carry no knee or ankle says what it carries instead.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "analysis/default_gait.hpp"
#include "c3d_writer.hpp"
#include "formats/c3d_file.hpp"
#include "formats/c3d_input.hpp"
#include "formats/c3d_points.hpp"
#include "formats/marker_set.hpp"
#include "request_helpers.hpp"

namespace {

using nlohmann::json;

std::string real_trial(const char* name) { return og::test::real_c3d(name); }

json trial_request(const std::string& bytes) {
  return {{"kinematics", {{"format", "c3d"}, {"data_base64", og::test::base64(bytes)}}},
          {"grf", {{"format", "c3d"}}},
          {"options", {{"fit", {{"method", "none"}}}}}};
}

// The file with its POINT:LABELS rewritten in place: rename(index, label) gives each point's new
// label (at most the parameter's width). The labels are the parameter's consecutive fixed-width
// slots, found from the first label padded to that width.
template <class F>
std::string relabelled(std::string bytes, F rename) {
  const og::api::C3dFile f = og::api::read_c3d(bytes, "kinematics.data_base64");
  const og::api::C3dParameter* p = f.parameter("POINT:LABELS");
  const std::size_t width = static_cast<std::size_t>(p->dims.at(0));
  const auto slot = [&](const std::string& s) { return s + std::string(width - s.size(), ' '); };
  std::size_t at = bytes.find(slot(f.point_labels[0]) + slot(f.point_labels[1]));
  EXPECT_NE(at, std::string::npos);
  for (std::size_t i = 0; i < f.point_labels.size() && i < p->strings.size(); ++i, at += width) {
    EXPECT_EQ(bytes.substr(at, width), slot(f.point_labels[i])) << "slot " << i;
    const std::string name = rename(i, f.point_labels[i]);
    EXPECT_LE(name.size(), width);
    bytes.replace(at, width, slot(name));
  }
  return bytes;
}

TEST(MarkerNames, KeysDropCaseSpacesAndASubjectPrefixButNeverAQualisysSide) {
  using og::api::marker_key;
  using og::api::marker_keys;
  EXPECT_EQ(marker_key("AbcdeFghijk:RHee "), "RHEE");
  EXPECT_EQ(marker_key("  lank"), "LANK");
  const auto prefixed = marker_keys({"Jo_Bloggs_RASI", "Jo_Bloggs_LASI", "Jo_Bloggs_rhee",
                                     "Jo_Bloggs_LHEE", "Jo_Bloggs_R_FLE", "C7"});
  EXPECT_EQ(prefixed, (std::vector<std::string>{"RASI", "LASI", "RHEE", "LHEE", "RFLE", "C7"}));
  // Qualisys' sides: "R_" on four of five labels is one character, not a subject; and the
  // separators between side and name go (R ASIS, R.ASIS, R_ASIS are RASIS).
  EXPECT_EQ(marker_keys({"R_IAS", "R_FLE", "R_FAL", "R_FCC", "L_IAS"}),
            (std::vector<std::string>{"RIAS", "RFLE", "RFAL", "RFCC", "LIAS"}));
  EXPECT_EQ(marker_key("r asis"), marker_key("R.ASIS"));
  // A prefix on fewer than three quarters of the labels is part of their names.
  const std::vector<std::string> few = {"Walk_A1", "Walk_A2", "RASI", "LASI"};
  EXPECT_EQ(marker_keys(few), (std::vector<std::string>{"WALKA1", "WALKA2", "RASI", "LASI"}));
}

// The shipped Plug-in Gait trial with every point relabelled as other labs' software writes
// them: a subject prefix joined by '_' and the markers in mixed case (RHee, lkne, RKneeMoment as
// rkneemoment). It reads as the original does: the same set, the same centres from the file,
// the same lab moments beside ours and the same moments to the last bit.
TEST(MarkerNames, APrefixedMixedCaseTrialIsAnalysedAsTheOriginal) {
  const std::string original = real_trial("btk_pig_motion3_ff.c3d");
  const std::string renamed = relabelled(original, [](std::size_t i, std::string s) {
    for (std::size_t c = i % 2 ? 0 : 1; c < s.size(); ++c)
      s[c] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[c])));
    return s.size() + 4 <= 21 ? "P07_" + s : s;
  });
  const auto a = og::test::analysed(trial_request(original));
  const auto b = og::test::analysed(trial_request(renamed));
  ASSERT_TRUE(a.marker_set && b.marker_set);
  EXPECT_EQ(b.marker_set->recognised, a.marker_set->recognised);
  ASSERT_EQ(b.marker_set->landmarks.size(), a.marker_set->landmarks.size());
  for (std::size_t i = 0; i < a.marker_set->landmarks.size(); ++i)
    EXPECT_EQ(b.marker_set->landmarks[i].source, a.marker_set->landmarks[i].source);
  ASSERT_TRUE(a.lab_reference && b.lab_reference);
  EXPECT_EQ(b.lab_reference->rms_difference_nm_per_kg, a.lab_reference->rms_difference_nm_per_kg);
  for (int j = 0; j < og::kJointCount; ++j) EXPECT_EQ(b.moments_nm[j], a.moments_nm[j]) << j;
  EXPECT_FALSE(a.moments_nm[0].empty());
}

// Vicon Nexus writes a model run under its own name with that name's suffix on every output
// (tsalemink/C3D-parser's QCMAS trial: RAnkleMoment_M, RKneeAngles_M, the femur's axis points
// RFE_MO / RFE_MP). The shipped Plug-in Gait trial so relabelled reads as the original: the lab's
// centres from the file, the same lab moments and our moments to the last bit.
TEST(MarkerNames, AModelsOutputsUnderASuffixReadAsTheBareOnes) {
  const std::string original = real_trial("btk_pig_motion3_ff.c3d");
  int outputs = 0, axes = 0;
  const std::string renamed = relabelled(original, [&](std::size_t, std::string s) {
    const bool joint = s.size() + 2 <= 21 && (s.find("Moment") != std::string::npos ||
                                              s.find("Angles") != std::string::npos);
    const bool axis_point = s.size() == 4 && std::string("OALP").find(s[3]) != std::string::npos &&
                            (s.compare(1, 2, "FE") == 0 || s.compare(1, 2, "TI") == 0);
    outputs += joint;
    axes += axis_point;
    return joint ? s + "_M" : axis_point ? s.substr(0, 3) + "_M" + s.substr(3) : s;
  });
  EXPECT_GE(outputs, 6);
  EXPECT_GE(axes, 8);
  const auto a = og::test::analysed(trial_request(original));
  const auto b = og::test::analysed(trial_request(renamed));
  ASSERT_TRUE(a.marker_set && b.marker_set);
  ASSERT_EQ(b.marker_set->landmarks.size(), a.marker_set->landmarks.size());
  for (std::size_t i = 0; i < a.marker_set->landmarks.size(); ++i)
    EXPECT_EQ(b.marker_set->landmarks[i].source, a.marker_set->landmarks[i].source);
  ASSERT_TRUE(a.lab_reference);
  ASSERT_TRUE(b.lab_reference);
  EXPECT_FALSE(a.lab_reference->rms_difference_nm_per_kg.empty());
  EXPECT_EQ(b.lab_reference->rms_difference_nm_per_kg, a.lab_reference->rms_difference_nm_per_kg);
  for (int j = 0; j < og::kJointCount; ++j) EXPECT_EQ(b.moments_nm[j], a.moments_nm[j]) << j;
  // Beside a bare output of the same name the suffixed one keeps its suffix.
  EXPECT_EQ(og::api::marker_keys({"RKneeMoment", "RKneeMoment_M", "RAnkleMoment_M", "RHipAngles_M",
                                  "LHipAngles_M", "RFE_MO"}),
            (std::vector<std::string>{"RKNEEMOMENT", "RKNEEMOMENTM", "RANKLEMOMENT", "RHIPANGLES",
                                      "LHIPANGLES", "RFEO"}));
}

// A file where two recorded points answer to one name (RHEE and a second point relabelled
// "rhee") is refused naming both, not read from whichever comes first.
TEST(MarkerNames, ANameTwoRecordedPointsAnswerToIsRefusedNamingBoth) {
  const std::string bytes =
      relabelled(real_trial("btk_pig_motion3_ff.c3d"),
                 [](std::size_t, const std::string& s) { return s == "RFOO" ? "rhee" : s; });
  const auto e = og::test::error_of(trial_request(bytes));
  EXPECT_EQ(e.code, "ambiguous_marker") << e.what();
  const std::string m = e.what();
  EXPECT_NE(m.find("'RHEE'"), std::string::npos) << m;
  EXPECT_NE(m.find("'rhee'"), std::string::npos) << m;
}

// A .trc's markers match the same way: the shipped sample with its names in lower case and
// padded (" rhee ") gives the same moments to the last bit.
TEST(MarkerNames, ATrcsMarkersMatchWhateverTheirCase) {
  std::string text = og::test::sample("winter_gait.trc");
  std::size_t line = 0;
  for (int i = 0; i < 3; ++i) line = text.find('\n', line) + 1;
  const std::size_t end = text.find('\n', line);
  std::string names = text.substr(line, end - line);
  for (const char* n :
       {"RSHO", "RGT", "RKNE", "RANK", "RHEE", "RTOE", "LGT", "LKNE", "LANK", "LHEE", "LTOE"}) {
    const std::size_t at = names.find(std::string("\t") + n + "\t");
    ASSERT_NE(at, std::string::npos) << n;
    std::string lower = n;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    names.replace(at + 1, lower.size(), lower);
  }
  const std::string renamed = text.substr(0, line) + names + text.substr(end);
  ASSERT_NE(renamed, text);
  const auto& e = og::api::default_gait().events;
  const auto request = [&](const std::string& trc) {
    return json{{"subject", {{"height_m", 1.8}, {"mass_kg", 80}}},
                {"options", {{"fit", {{"method", "none"}}}}},
                {"kinematics",
                 {{"format", "trc"},
                  {"text", trc},
                  {"events",
                   {{"heel_strike_r_s", 0},
                    {"toe_off_l_s", e.toe_off_l_s},
                    {"heel_strike_l_s", e.heel_strike_l_s},
                    {"toe_off_r_s", e.toe_off_r_s},
                    {"stride_time_s", e.stride_time_s}}}}}};
  };
  const auto a = og::test::analysed(request(text));
  const auto b = og::test::analysed(request(renamed));
  for (int j = 0; j < og::kJointCount; ++j) EXPECT_EQ(b.moments_nm[j], a.moments_nm[j]) << j;
  EXPECT_FALSE(a.moments_nm[0].empty());
}

// A label the file repeats with the same positions in every frame (c3d.org sample 28 writes
// its markers twice) is one marker; the same name on two points that differ is refused naming
// both.
TEST(MarkerNames, ARepeatedLabelIsOneMarkerOnlyWhereItsPositionsAreTheSame) {
  og::api::C3dFile f;
  f.frames = 30;
  f.point_labels = {"sacrum", "SACRUM", "r asis", "R_ASIS"};
  for (std::size_t i = 0; i < f.frames; ++i) {
    const double x = 10.0 * static_cast<double>(i);
    f.points.push_back({x, 1, 900});      // sacrum
    f.points.push_back({x, 1, 900});      // SACRUM: the same positions
    f.points.push_back({x + 5, 2, 950});  // r asis
    f.points.push_back({x + 6, 2, 950});  // R_ASIS: 1 mm away
  }
  og::api::C3dPoints points(f, 1e-3, 20, "kinematics.data_base64");
  const auto* sacrum = points.get("SACR UM");
  ASSERT_NE(sacrum, nullptr);
  EXPECT_DOUBLE_EQ((*sacrum)[3].x(), 0.03);
  try {
    points.get("RASIS");
    ADD_FAILURE() << "two different points named RASIS were read";
  } catch (const og::api::RequestError& e) {
    EXPECT_EQ(e.code, "ambiguous_marker");
    EXPECT_NE(std::string(e.what()).find("'r asis' (point 3) and 'R_ASIS' (point 4)"),
              std::string::npos)
        << e.what();
  }
}

// 40 frames of the given points, each walking along +X at 1 m/s from its own place.
std::string still_trial(const std::vector<std::string>& labels) {
  og::test::C3dTrial t;
  t.point_labels = labels;
  for (int i = 0; i < 40; ++i) {
    t.frames.emplace_back();
    for (std::size_t p = 0; p < labels.size(); ++p)
      t.frames.back().push_back(
          std::array<double, 3>{10.0 * i + 30.0 * p, 100.0 * (p % 3), 900.0 - 50.0 * p});
  }
  return og::test::c3d_file(t);
}

// Trials refused for what the file lacks say what it carries: an upper-body set (BTKData's
// shd01.c3d), and a cluster set whose knee and ankle only a static calibration locates
// (c3d.org sample 26's Walking_Hybrid trials). Both used to be "no marker for the ankle" or the
// forefoot, as if a name were unknown.
TEST(MarkerNames, ATrialWithoutKneeOrAnkleSaysWhatItCarries) {
  json req = trial_request(
      still_trial({"Sub:RASI", "Sub:LASI", "Sub:RPSI", "Sub:LPSI", "Sub:RSHO", "Sub:C7"}));
  req.erase("grf");
  auto e = og::test::error_of(req);
  EXPECT_EQ(e.code, "missing_column") << e.what();
  EXPECT_NE(std::string(e.what()).find("No leg marker at all"), std::string::npos) << e.what();
  req["kinematics"]["data_base64"] = og::test::base64(
      still_trial({"R_ASIS", "L_ASIS", "SACRUM", "R_THIGH_1", "R_THIGH_2", "R_THIGH_3", "R_SHANK_1",
                   "R_SHANK_2", "R_SHANK_3", "R_HEEL", "R_MT_5"}));
  e = og::test::error_of(req);
  EXPECT_EQ(e.code, "missing_column") << e.what();
  EXPECT_NE(std::string(e.what()).find("tracking clusters (R_SHANK_1..., R_THIGH_1...)"),
            std::string::npos)
      << e.what();  // Clusters named by their place on the segment (modenaxe's PS_ngait trials).
  req["kinematics"]["data_base64"] = og::test::base64(still_trial(
      {"RAsis", "LAsis", "RPsis", "LPsis", "RThighSuperior", "RThighInferior", "RThighLateral",
       "RShankSuperior", "RShankInferior", "RShankLateral", "RHeel", "RToe", "LHeel", "LToe"}));
  e = og::test::error_of(req);
  EXPECT_EQ(e.code, "missing_column") << e.what();
  EXPECT_NE(std::string(e.what()).find("tracking clusters (RShank(Superior, Inferior, Lateral), "
                                       "RThigh(Superior, Inferior, Lateral))"),
            std::string::npos)
      << e.what();
}

// A Helen Hayes set walking along +X, Z up (mm), the points as `keep` relabels them (an empty
// name drops the point), with POINT:DESCRIPTIONS where `described` gives them; a point named in
// `sparse` holds a position in 5 frames only; `extra` adds points.
using Points = std::vector<std::pair<std::string, std::array<double, 3>>>;
std::string helen_hayes_trial(const std::map<std::string, std::string>& keep,
                              const std::map<std::string, std::string>& described = {},
                              const std::string& sparse = "", const Points& extra = {}) {
  Points set = {{"RASI", {100, -120, 950}}, {"LASI", {100, 120, 950}}, {"SACR", {-50, 0, 980}},
                {"RKNE", {50, -100, 500}},  {"RANK", {0, -100, 80}},   {"RHEE", {-50, -100, 40}},
                {"RTOE", {150, -100, 30}},  {"LKNE", {50, 100, 500}},  {"LANK", {0, 100, 80}},
                {"LHEE", {-50, 100, 40}},   {"LTOE", {150, 100, 30}}};
  set.insert(set.end(), extra.begin(), extra.end());
  og::test::C3dTrial t;
  std::vector<std::array<double, 3>> at;
  std::vector<std::string> descriptions;
  for (const auto& [label, xyz] : set) {
    const auto k = keep.find(label);
    const std::string name = k == keep.end() ? label : k->second;
    if (name.empty()) continue;
    t.point_labels.push_back(name);
    at.push_back(xyz);
    const auto d = described.find(name);
    descriptions.push_back(d == described.end() ? "" : d->second);
  }
  for (int i = 0; i < 40; ++i) {
    t.frames.emplace_back();
    for (std::size_t p = 0; p < at.size(); ++p) {
      if (t.point_labels[p] == sparse && i >= 5) {
        t.frames.back().push_back(std::nullopt);
        continue;
      }
      t.frames.back().push_back(std::array<double, 3>{at[p][0] + 12.0 * i, at[p][1], at[p][2]});
    }
  }
  t.extra.push_back(
      {"DESCRIPTIONS", 1, -1, {32, static_cast<int>(descriptions.size())}, {}, descriptions});
  return og::test::c3d_file(t);
}

std::string refusal(const std::string& bytes) {
  json req = trial_request(bytes);
  req.erase("grf");
  const auto e = og::test::error_of(req);
  EXPECT_EQ(e.code, "missing_column") << e.what();
  return e.what();
}

bool says(const std::string& message, const std::string& part) {
  return message.find(part) != std::string::npos;
}

// Refusals that name what the file shows (issue 27): c3d.org's 16bitanalog.c3d holds no position
// at all (every point 0, 0, 0 in every frame: was "No leg marker at all"); a knee described
// "Right Lateral Knee" under a label of no protocol (as sample_10's TYPE-3.c3d's RLKN was before
// the table took it; was a bare "no right-side marker for knee"); sample_21 marks the right leg
// alone (was "no left-side marker for knee; ankle; heel; forefoot"); a table name the file carries
// empty says so.
TEST(MarkerNames, ARefusalNamesWhatTheFileShowsOfAMissingLandmark) {
  og::test::C3dTrial empty;
  empty.point_labels = {"SACR", "LASI", "RASI", "LKNE", "LANK", "RKNE", "RANK"};
  for (int i = 0; i < 40; ++i) empty.frames.emplace_back(empty.point_labels.size(), std::nullopt);
  std::string m = refusal(og::test::c3d_file(empty));
  EXPECT_TRUE(says(m,
                   "none of its 7 points (SACR, LASI, RASI, LKNE, LANK, RKNE, RANK) holds a "
                   "position in 20 or more of its 40 frames"))
      << m;

  m = refusal(helen_hayes_trial({{"RKNE", "RKX"}}, {{"RKX", "Right Lateral Knee"}}));
  EXPECT_TRUE(says(m,
                   "the file's own points described as missing landmarks, under labels of no "
                   "protocol the table follows: right knee: RKX ('Right Lateral Knee') (relabel"))
      << m;
  EXPECT_FALSE(says(m, "left")) << m;

  m = refusal(helen_hayes_trial({{"LKNE", ""}, {"LANK", ""}, {"LHEE", ""}, {"LTOE", ""}}));
  EXPECT_TRUE(says(m,
                   "the file marks the right leg alone: no left-side knee, ankle, heel or "
                   "forefoot marker among its 7 points"))
      << m;

  m = refusal(helen_hayes_trial({}, {}, "LANK"));
  EXPECT_TRUE(says(m,
                   "no left-side marker for the ankle: 'LANK' (point 9) holds a position in 5 "
                   "of its 40 frames"))
      << m;
  // The whole set, as it is, is read past these refusals (to the walk's own checks).
  json req = trial_request(helen_hayes_trial({}));
  req.erase("grf");
  EXPECT_NE(og::test::error_of(req).code, "missing_column");
}

// A point the file describes as medial is not the lateral landmark its label stands for: c3d.org
// sample_10's TYPE-3 labels its medial malleoli RANK/LANK ("Right Medial Ankle") and its lateral
// ones RLMA/LLMA; the ankle is read from RLMA, with a warning, where before it was RANK's.
TEST(MarkerNames, APointDescribedAsMedialIsNotTheLateralAnkle) {
  const Points lateral = {{"RLMA", {10, -140, 80}}, {"LLMA", {10, 140, 80}}};
  const auto ankle_r = [](const std::string& bytes) {
    const auto m = og::api::markers_from_c3d(og::api::read_c3d(bytes, "x"), "x");
    std::vector<std::string> from;
    for (const auto& l : m.marker_set.landmarks)
      if (l.landmark == "ankle_r") from = l.points;
    bool warned = false;
    for (const auto& w : m.warnings)
      warned = warned || (w.code == "medial_marker_set_aside" &&
                          says(w.message, "'RANK' ('Right Medial Ankle')"));
    return std::pair{from, warned};
  };
  const auto plain = ankle_r(helen_hayes_trial({}, {}, "", lateral));
  EXPECT_EQ(plain.first, std::vector<std::string>{"RANK"});  // the table takes RANK first
  EXPECT_FALSE(plain.second);
  const auto medial = ankle_r(helen_hayes_trial(
      {}, {{"RANK", "Right Medial Ankle"}, {"LANK", "Left Medial Ankle"}}, "", lateral));
  EXPECT_EQ(medial.first, std::vector<std::string>{"RLMA"});
  EXPECT_TRUE(medial.second);
}

}  // namespace

// Labs' own names for the landmarks found on the sample sets: BTS' Davis protocol ("r met", the
// 5th metatarsal head: sample_28, BTKData's 561xxa01; "r knee 1", "r mall"), a knee joint-line
// marker ("r_knjntln": sample_26) and a second-toe marker (RToe2: sample_33), each side, matched as
// a file's points are.
TEST(MarkerNames, TheSampleSetsOwnForefootAndKneeNamesAreLandmarks) {
  using og::api::Landmark;
  const auto has = [](Landmark l, og::Side side, const std::string& label) {
    for (const auto& n : og::api::marker_names(l, side))
      if (og::api::marker_key(n) == og::api::marker_key(label)) return true;
    return false;
  };
  EXPECT_TRUE(has(Landmark::kForefoot, og::Side::kRight, "r met"));
  EXPECT_TRUE(has(Landmark::kForefoot, og::Side::kLeft, "L MET"));
  EXPECT_TRUE(has(Landmark::kForefoot, og::Side::kRight, "RToe2"));
  EXPECT_TRUE(has(Landmark::kForefoot, og::Side::kLeft, "LToe2"));
  EXPECT_TRUE(has(Landmark::kKnee, og::Side::kRight, "r_knjntln"));
  EXPECT_TRUE(has(Landmark::kKnee, og::Side::kLeft, "l_knjntln"));
  // BTS' Davis protocol's lateral epicondyle and malleolus (ezc3d-testFiles' FP_Type1.c3d).
  EXPECT_TRUE(has(Landmark::kKnee, og::Side::kRight, "r knee 1"));
  EXPECT_TRUE(has(Landmark::kKnee, og::Side::kLeft, "l knee 1"));
  EXPECT_TRUE(has(Landmark::kAnkle, og::Side::kRight, "r mall"));
  EXPECT_TRUE(has(Landmark::kAnkle, og::Side::kLeft, "l mall"));
}

// Labs' own names found on the sample sets, each the landmark its file's DESCRIPTIONS say: French
// ones, side last (Biogesta Saga-3RT: GTD grand trochanter droit, CDED condyle externe, TLND talon,
// MT5D; G gauche; c3d.org sample_30's marche281) and c3d.org sample_34's points named in full
// (Xsens MVN's). The shipped .trc under each reads as
// under Plug-in Gait's names; and without a malleolus marker (marche281 has none) the refusal
// names the ankle alone, not "no leg marker at all".
TEST(MarkerNames, LabsOwnNamesAreTheLandmarksTheirDescriptionsSay) {
  const std::string text = og::test::sample("winter_gait.trc");
  std::size_t line = 0;
  for (int i = 0; i < 3; ++i) line = text.find('\n', line) + 1;
  const std::size_t end = text.find('\n', line);
  using Names = std::vector<std::pair<std::string, std::string>>;
  const auto renamed = [&](const Names& names) {
    std::string row = text.substr(line, end - line);
    for (const auto& [from, to] : names) {
      const std::size_t at = row.find("\t" + from + "\t");
      EXPECT_NE(at, std::string::npos) << from;
      row.replace(at + 1, from.size(), to);
    }
    return text.substr(0, line) + row + text.substr(end);
  };
  const Names biogesta = {{"RGT", "GTD"}, {"RKNE", "CDED"}, {"RHEE", "TLND"}, {"RTOE", "MT5D"},
                          {"LGT", "GTG"}, {"LKNE", "CDEG"}, {"LHEE", "TLNG"}, {"LTOE", "MT5G"}};
  const Names xsens = {{"RSHO", "pRightAcromion"},          {"RGT", "pRightGreaterTrochanter"},
                       {"RKNE", "pRightKneeLatEpicondyle"}, {"RANK", "pRightLatMalleolus"},
                       {"RHEE", "pRightHeelFoot"},          {"RTOE", "pRightFifthMetatarsal"},
                       {"LGT", "pLeftGreaterTrochanter"},   {"LKNE", "pLeftKneeLatEpicondyle"},
                       {"LANK", "pLeftLatMalleolus"},       {"LHEE", "pLeftHeelFoot"},
                       {"LTOE", "pLeftFifthMetatarsal"}};
  const auto request = [](const std::string& trc) {
    return json{{"subject", {{"height_m", 1.62}, {"mass_kg", 56.7}}},
                {"kinematics", {{"format", "trc"}, {"text", trc}}}};
  };
  const auto a = og::api::parse_request(request(text)).kinematics;
  for (const Names& names : {biogesta, xsens}) {
    const auto b = og::api::parse_request(request(renamed(names))).kinematics;
    EXPECT_EQ(b->angles_deg, a->angles_deg) << names[0].second;
    EXPECT_EQ(b->hip_x_m, a->hip_x_m) << names[0].second;
  }

  auto no_ankle = biogesta;
  no_ankle.insert(no_ankle.end(), {{"RANK", "TBD"}, {"LANK", "TBG"}});  // tibia markers
  const auto e = og::test::error_of(request(renamed(no_ankle)));
  const std::string message = e.what();
  EXPECT_NE(message.find("marker for ankle"), std::string::npos) << message;
  EXPECT_EQ(message.find("knee ("), std::string::npos) << message;
  EXPECT_EQ(message.find("No leg marker"), std::string::npos) << message;
}
