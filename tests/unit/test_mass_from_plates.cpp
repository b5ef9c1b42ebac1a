// The plates' body mass against the mass used (analysis/mass_from_plates): on a shipped C3D
// whose plates carry both windows whole (C3D-parser's Sydney S4-AMGait04, 53.5 kg in PROCESSING,
// tools/mass_from_plates.py's 53.9 / 52.9 kg), twice the mass warns and names the mass, its source,
// the window and the plates' figure; the file's own mass, or the true one sent, does not. The same
// plates sent as per-foot arrays are checked alike.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "analysis/mass_from_plates.hpp"
#include "api/response_json.hpp"
#include "request_helpers.hpp"

namespace {

using nlohmann::json;

json sydney_request(const json& subject) {
  const std::string c3d =
      og::test::file_bytes(std::filesystem::path(ORTHOGAIT_SOURCE_DIR) / "data" / "corpus" /
                           "sources" / "c3dparser_sydney_s4_amgait04.c3d");
  json req = {{"kinematics", {{"format", "c3d"}, {"data_base64", og::test::base64(c3d)}}},
              {"grf", {{"format", "c3d"}}},
              {"options", {{"fit", {{"method", "none"}}}}}};
  if (!subject.empty()) req["subject"] = subject;
  return req;
}

json sydney_response(const json& subject) {
  return og::api::to_json(og::test::analysed(sydney_request(subject)));
}

// The mass_disagrees_with_plates warning's message, or "" without one.
std::string mass_warning(const json& r) {
  for (const json& w : r["warnings"])
    if (w["code"] == "mass_disagrees_with_plates") return w["message"];
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(MassFromPlates, TwiceTheMassWarnsOnAPlatedTrialTheTrueMassDoesNot) {
  EXPECT_EQ(mass_warning(sydney_response(json::object())), "");  // the file's 53.5 kg
  EXPECT_EQ(mass_warning(sydney_response({{"mass_kg", 53.5}})), "");
  const std::string m = mass_warning(sydney_response({{"mass_kg", 107}}));
  ASSERT_NE(m, "");
  EXPECT_TRUE(contains(m, "107.0 kg (subject.mass_kg)")) << m;
  // The window nearest 107 kg: LTO-RTO, 53.9 kg by the tool's measurement too.
  EXPECT_TRUE(contains(m, "LTO-RTO") && contains(m, "53.9 kg")) << m;
  // An adult's default for this 53.5 kg subject (x1.31) warns; 10 % off does not.
  EXPECT_NE(mass_warning(sydney_response({{"mass_kg", 70}})), "");
  EXPECT_EQ(mass_warning(sydney_response({{"mass_kg", 58.85}})), "");
}

TEST(MassFromPlates, TheFileMassIsNamedAsTheSource) {
  // The nearest window decides, and the file's parameter is named where the mass came from it.
  const std::vector<og::api::PlateMassWindow> windows = {{"LTO-RTO", 0.1, 0.6, 30.0},
                                                         {"LHS-RHS", 0.6, 1.1, 60.0}};
  EXPECT_FALSE(og::api::mass_plates_warning(windows, 62, "subject.mass_kg"));
  const auto w =
      og::api::mass_plates_warning(windows, 80, "not given: the C3D file's PROCESSING:BODYMASS");
  ASSERT_TRUE(w);
  EXPECT_EQ(w->code, "mass_disagrees_with_plates");
  EXPECT_EQ(w->field, "subject.mass_kg");
  EXPECT_TRUE(contains(w->message, "PROCESSING:BODYMASS") && contains(w->message, "LHS-RHS") &&
              contains(w->message, "-25 %"))
      << w->message;
  EXPECT_FALSE(og::api::mass_plates_warning({}, 80, "subject.mass_kg"));  // no window: no finding
}

// The Sydney trial's plates sent as per-foot arrays with its kinematics, no force-plate file: each
// foot's force where the plated run solved it from its plate, a measured zero elsewhere, on the
// response's samples. The response has no CoP height: the ankle's height over the floor, 0.08 m,
// stands in (the mass check reads only the vertical force).
json sydney_arrays_request(const json& subject) {
  const json plated = sydney_response({{"mass_kg", 53.5}});
  json req = sydney_request(subject);
  req["grf"] = json::object();
  for (const char* side : {"right", "left"}) {
    const json& f = plated["grf"][side];
    const json& source = plated["moments"]["source"][std::string(side) + "_leg"];
    json a = {{"percent_gait_cycle", plated["percent_gait_cycle"]},
              {"fx_n", json::array()},
              {"fy_n", json::array()},
              {"cop_rel_ankle_x_m", json::array()},
              {"cop_rel_ankle_y_m", json::array()}};
    for (std::size_t k = 0; k < source.size(); ++k) {
      const bool loaded = source[k] == "measured_grf" && !f["cop_x_m"][k].is_null();
      a["fx_n"].push_back(loaded ? f["fx_n"][k] : json(0.0));
      a["fy_n"].push_back(loaded ? f["fy_n"][k] : json(0.0));
      a["cop_rel_ankle_x_m"].push_back(loaded ? f["cop_x_m"][k] : json(nullptr));
      a["cop_rel_ankle_y_m"].push_back(loaded ? json(-0.08) : json(nullptr));
    }
    req["grf"][side] = a;
  }
  return req;
}

TEST(MassFromPlates, PerFootArraysAreCheckedWhereTheyCarryAWindowWhole) {
  const auto warning = [](const json& subject) {
    return mass_warning(og::api::to_json(og::test::analysed(sydney_arrays_request(subject))));
  };
  EXPECT_EQ(warning({{"mass_kg", 53.5}}), "");
  EXPECT_EQ(warning({{"mass_kg", 58.85}}), "");
  const std::string m = warning({{"mass_kg", 107}});
  ASSERT_NE(m, "");
  EXPECT_TRUE(contains(m, "107.0 kg (subject.mass_kg)")) << m;
  EXPECT_TRUE(contains(m, "LTO-RTO") && contains(m, "53.9 kg")) << m;
}

TEST(MassFromPlates, TheSourceIsTheRequestsMassFromFileNotItsWarnings) {
  // The file's mass, taken where the request gives none, is marked on the request's subject.
  EXPECT_EQ(og::api::parse_request(sydney_request(json::object())).subject.mass_from_file,
            "PROCESSING:BODYMASS");
  og::api::AnalysisRequest req = og::api::parse_request(sydney_request({{"mass_kg", 107}}));
  EXPECT_EQ(req.subject.mass_from_file, "");
  // Marked so with no subject_from_file warning in the request, the mark alone names the source.
  req.subject.mass_from_file = "PROCESSING:BODYMASS";
  const std::string m = mass_warning(og::api::to_json(og::api::analyze(req)));
  EXPECT_TRUE(contains(m, "107.0 kg (not given: the C3D file's PROCESSING:BODYMASS)")) << m;
}

}  // namespace
