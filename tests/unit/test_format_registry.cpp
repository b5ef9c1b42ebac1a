// The format registry (formats/registry): one table that the request's JSON mapping, the command
// line and the page (GET /api/v1/formats) all decide file formats from.
#include <gtest/gtest.h>

#include <set>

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

}  // namespace
