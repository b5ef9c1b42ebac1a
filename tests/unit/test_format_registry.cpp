// The format registry (formats/registry): one table that the request's JSON mapping, the command
// line and the page (GET /api/v1/formats) all decide file formats from.
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "api/request_json.hpp"
#include "api/response_json.hpp"
#include "formats/registry.hpp"
#include "request_helpers.hpp"

namespace {

using nlohmann::json;
using og::api::FileFormat;

TEST(FormatRegistry, EveryExtensionNamesOneFormatInAnyCase) {
  std::set<std::string> names, extensions;
  for (const FileFormat& f : og::api::file_formats()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name << " twice";
    EXPECT_EQ(og::api::find_format(f.name), &f);
    EXPECT_TRUE(f.holds_kinematics() || f.holds_grf()) << f.name << " reads nothing";
    for (const auto& ext : f.extensions) {
      EXPECT_TRUE(extensions.insert(ext).second) << "." << ext << " names two formats";
      EXPECT_EQ(og::api::format_for_extension(ext), &f);
      std::string upper = ext;
      for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      EXPECT_EQ(og::api::format_for_extension(upper), &f);
    }
  }
  EXPECT_EQ(og::api::format_for_extension("bvh"), nullptr);
  EXPECT_EQ(og::api::find_format("segment_angles"), nullptr);  // an array form, not a file
  // The drift this table ended: a .sto was "sto" on the command line and "mot" on the page.
  ASSERT_NE(og::api::format_for_extension("sto"), nullptr);
  EXPECT_STREQ(og::api::format_for_extension("sto")->name, "sto");
}

TEST(FormatRegistry, ServedListHasEveryFormatAndWhatItHolds) {
  const json served = og::api::formats_json();
  ASSERT_EQ(served["formats"].size(), og::api::file_formats().size());
  for (const json& row : served["formats"]) {
    const FileFormat* f = og::api::find_format(row["name"].get<std::string>());
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(row["extensions"].get<std::vector<std::string>>(), f->extensions);
    EXPECT_EQ(row["kinematics"].get<bool>(), f->holds_kinematics());
    EXPECT_EQ(row["grf_file"].get<bool>() || row["grf_from_kinematics"].get<bool>(),
              f->holds_grf());
    const bool binary = f->content == og::api::FileContent::kBinary;
    EXPECT_EQ(row["content"], binary ? "binary" : "text");
    EXPECT_EQ(row["request_field"], binary ? "data_base64" : "text");
    EXPECT_FALSE(row["description"].get<std::string>().empty());
  }
}

TEST(FormatRegistry, UnknownFormatErrorListsTheRegistrysFormats) {
  json req = {{"subject", {{"height_m", 1.62}, {"mass_kg", 56.7}}},
              {"kinematics", {{"format", "bvh"}, {"text", "x"}}}};
  const auto e = og::test::error_of(req);
  EXPECT_EQ(e.field, "kinematics.format");
  const std::string kinematics_message = e.what();
  for (const FileFormat& f : og::api::file_formats()) {
    if (!f.holds_kinematics()) continue;
    EXPECT_NE(kinematics_message.find(f.name), std::string::npos) << f.name;
  }
  req["kinematics"] = {{"format", "mot"}, {"text", og::test::sample("winter_gait.mot")}};
  req["grf"] = {{"format", "csv"}, {"text", "x"}};
  const auto g = og::test::error_of(req);
  EXPECT_EQ(g.field, "grf.format");
  const std::string grf_message = g.what();
  for (const FileFormat& f : og::api::file_formats()) {
    std::string word = " ";
    word += f.name;
    EXPECT_EQ(grf_message.find(word) != std::string::npos, f.holds_grf()) << f.name;
  }
}

// The command line hands a C3D trial's bytes to the reader (RequestFiles), not base64 inside the
// JSON: the same trial either way is the same request.
TEST(FormatRegistry, BinaryFileBesideTheBodyReadsAsItsBase64) {
  const std::string bytes = og::test::sample("winter_gait.c3d");
  const json subject = {{"height_m", 1.62}, {"mass_kg", 56.7}};
  const json inside = {
      {"subject", subject},
      {"kinematics", {{"format", "c3d"}, {"data_base64", og::test::base64(bytes)}}},
      {"grf", {{"format", "c3d"}}}};
  const json beside = {
      {"subject", subject}, {"kinematics", {{"format", "c3d"}}}, {"grf", {{"format", "c3d"}}}};
  const auto a = og::api::parse_request(inside);
  const auto b = og::api::parse_request(beside, og::api::RequestFiles{bytes});
  ASSERT_TRUE(a.kinematics && b.kinematics && a.grf_plates && b.grf_plates);
  EXPECT_EQ(a.kinematics->time_s, b.kinematics->time_s);
  EXPECT_EQ(a.kinematics->angles_deg, b.kinematics->angles_deg);
  EXPECT_EQ(a.kinematics->hip_x_m, b.kinematics->hip_x_m);
  EXPECT_EQ(a.grf_plates->plates.size(), b.grf_plates->plates.size());
  // Both at once is refused, naming the field.
  json both = inside;
  try {
    og::api::parse_request(both, og::api::RequestFiles{bytes});
    ADD_FAILURE() << "accepted the file twice";
  } catch (const og::api::RequestError& e) {
    EXPECT_EQ(e.field, "kinematics.data_base64");
  }
  // Without either, the field is named as missing.
  json none = beside;
  try {
    og::api::parse_request(none);
    ADD_FAILURE() << "accepted a C3D format without its file";
  } catch (const og::api::RequestError& e) {
    EXPECT_EQ(e.field, "kinematics.data_base64");
    EXPECT_EQ(e.code, "missing_field");
  }
}

// The CSV sample's text without its hip path (the last two columns, hip_x_m and hip_y_m).
std::string csv_without_hip_path() {
  std::istringstream in(og::test::sample("winter_gait.csv"));
  std::string out, line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#')
      for (int drop = 0; drop < 2; ++drop) line.resize(line.rfind(','));
    out += line + "\n";
  }
  return out;
}

// Visual3D's ASCII export (formats/visual3d_text.cpp), added through the registry: the CSV
// sample's gait in Visual3D's layout reads into the same kinematics as the CSV sample, and
// analyses to the same moments.
TEST(FormatRegistry, Visual3dExportReadsAsTheCsvSample) {
  const FileFormat* v3d = og::api::format_for_extension("txt");
  ASSERT_NE(v3d, nullptr);
  EXPECT_STREQ(v3d->name, "visual3d");
  const og::api::KinematicsReadOptions at_text{"kinematics.text", std::nullopt, std::nullopt, {}};
  const auto a =
      og::api::read_kinematics(*v3d, og::test::sample("winter_gait_visual3d.txt"), at_text);
  const auto b = og::api::read_kinematics(*og::api::find_format("csv"),
                                          og::test::sample("winter_gait.csv"), at_text);
  EXPECT_EQ(a.kinematics.format, og::api::AngleFormat::kJointAngles);
  EXPECT_EQ(a.kinematics.format, b.kinematics.format);
  EXPECT_TRUE(a.kinematics.recording);
  EXPECT_EQ(a.kinematics.time_s, b.kinematics.time_s);
  EXPECT_EQ(a.kinematics.angles_deg, b.kinematics.angles_deg);
  EXPECT_EQ(a.kinematics.ignored_columns.size(), 14u);  // each angle's Y and Z
  const json subject = {{"height_m", 1.62}, {"mass_kg", 56.7}};
  const json events = og::test::second_stride_events();
  const auto from_v3d =
      og::api::to_json(og::test::analysed({{"subject", subject},
                                           {"kinematics",
                                            {{"format", "visual3d"},
                                             {"text", og::test::sample("winter_gait_visual3d.txt")},
                                             {"events", events}}}}));
  const auto from_csv = og::api::to_json(og::test::analysed(
      {{"subject", subject},
       {"kinematics", {{"format", "csv"}, {"text", csv_without_hip_path()}, {"events", events}}}}));
  EXPECT_EQ(from_v3d["moments"], from_csv["moments"]);
  // The same kinematics, but for the columns each file had that the analysis does not use.
  EXPECT_EQ(from_v3d["kinematics"]["ignored_columns"].size(), 14u);
  json v3d_kinematics = from_v3d["kinematics"], csv_kinematics = from_csv["kinematics"];
  v3d_kinematics.erase("ignored_columns");
  csv_kinematics.erase("ignored_columns");
  EXPECT_EQ(v3d_kinematics, csv_kinematics);
}

// Without a TIME signal the rows are one normalised stride; the stride's duration is then
// required, and every joint's angle signal must be there.
TEST(FormatRegistry, Visual3dNormalisedStrideAndItsErrors) {
  std::string text =
      "\tf.c3d\tf.c3d\tf.c3d\tf.c3d\tf.c3d\tf.c3d\tf.c3d\n"
      "\tTrunk Angle\tRHipAngles\tRKneeAngles\tRAnkleAngles\tLHipAngles\tLKneeAngles\t"
      "LAnkleAngles\n"
      "\tLINK_MODEL_BASED\tLINK_MODEL_BASED\tLINK_MODEL_BASED\tLINK_MODEL_BASED\t"
      "LINK_MODEL_BASED\tLINK_MODEL_BASED\tLINK_MODEL_BASED\n"
      "\tPROCESSED\tPROCESSED\tPROCESSED\tPROCESSED\tPROCESSED\tPROCESSED\tPROCESSED\n"
      "ITEM\tX\tX\tX\tX\tX\tX\tX\n";
  for (int i = 1; i <= 21; ++i) text += std::to_string(i) + "\t1\t2\t3\t4\t5\t6\t7\n";
  const FileFormat& v3d = *og::api::find_format("visual3d");
  const auto one_stride =
      og::api::read_kinematics(v3d, text, {"kinematics.text", 1.2, std::nullopt, {}});
  EXPECT_FALSE(one_stride.kinematics.recording);
  ASSERT_EQ(one_stride.kinematics.time_s.size(), 21u);
  EXPECT_DOUBLE_EQ(one_stride.kinematics.time_s.front(), 0.0);
  EXPECT_DOUBLE_EQ(one_stride.kinematics.time_s.back(), 1.2);
  EXPECT_EQ(one_stride.kinematics.angles_deg.at("knee_r"), std::vector<double>(21, 3.0));
  try {
    og::api::read_kinematics(v3d, text, {"kinematics.text", std::nullopt, std::nullopt, {}});
    ADD_FAILURE() << "a normalised stride without its duration";
  } catch (const og::api::RequestError& e) {
    EXPECT_EQ(e.field, "kinematics.stride_time_s");
  }
  std::string no_left_knee = text;
  no_left_knee.replace(no_left_knee.find("LKneeAngles"), 11, "LKneeForce");
  try {
    og::api::read_kinematics(v3d, no_left_knee, {"kinematics.text", 1.2, std::nullopt, {}});
    ADD_FAILURE() << "a file without the left knee's angle";
  } catch (const og::api::RequestError& e) {
    EXPECT_EQ(e.field, "kinematics.text");
    EXPECT_NE(std::string(e.what()).find("knee_l"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

}  // namespace
