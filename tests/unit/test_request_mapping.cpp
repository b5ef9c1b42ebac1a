// Bad requests get an error naming the field; good ones map to native types.
#include <gtest/gtest.h>

#include "api/request_json.hpp"
#include "api/response_json.hpp"

namespace {

using nlohmann::json;
using og::api::RequestError;

json base() { return {{"subject", {{"height_m", 1.65}, {"mass_kg", 65.0}}}}; }

std::string error_field(const json& body) {
  try {
    og::api::parse_request(body);
  } catch (const RequestError& e) {
    return e.field;
  }
  return "<accepted>";
}

json kinematics(int n) {
  json k = {
      {"format", "segment_angles"}, {"time_s", json::array()}, {"angles_deg", json::object()}};
  for (int i = 0; i < n; ++i) k["time_s"].push_back(i * 1.0 / (n - 1));
  for (const char* s : {"trunk", "thigh_r", "shank_r", "foot_r", "thigh_l", "shank_l", "foot_l"})
    k["angles_deg"][s] = std::vector<double>(n, 1.0);
  k["events"] = {{"heel_strike_r_s", 0.0},
                 {"toe_off_l_s", 0.1},
                 {"heel_strike_l_s", 0.5},
                 {"toe_off_r_s", 0.6}};
  return k;
}

TEST(RequestMapping, AcceptsTheMinimalRequest) {
  const auto r = og::api::parse_request(base());
  EXPECT_DOUBLE_EQ(r.subject.height_m, 1.65);
  EXPECT_FALSE(r.kinematics.has_value());
}

TEST(RequestMapping, NamesTheFieldOfEveryBadValue) {
  auto b = base();
  b["subject"]["mass_kg"] = -3;
  EXPECT_EQ(error_field(b), "subject.mass_kg");
  b = base();
  b["subject"]["height_m"] = 3.1;
  EXPECT_EQ(error_field(b), "subject.height_m");
  b = base();
  b["subject"]["height_m"] = "tall";
  EXPECT_EQ(error_field(b), "subject.height_m");
  b = base();
  b["subject"].erase("mass_kg");
  EXPECT_EQ(error_field(b), "subject.mass_kg");
  b = base();
  b["options"] = {{"modle", "foot7"}};
  EXPECT_EQ(error_field(b), "options.modle");  // a typo is never silently ignored
  b = base();
  b["options"] = {{"model", "paper7"}};
  EXPECT_EQ(error_field(b), "options.model");
  b = base();
  b["subject"]["segment_lengths_m"] = {{"shin", 0.4}};
  EXPECT_EQ(error_field(b), "subject.segment_lengths_m.shin");
}

TEST(RequestMapping, ChecksKinematics) {
  auto b = base();
  b["kinematics"] = kinematics(50);
  EXPECT_EQ(error_field(b), "<accepted>");
  const json path = {{"x", std::vector<double>(50, 1.0)}, {"y", std::vector<double>(50, 0.9)}};
  b["kinematics"]["left_hip_position_m"] = path;
  EXPECT_EQ(error_field(b), "kinematics.hip_position_m");  // the left hip needs the right one
  b["kinematics"]["hip_position_m"] = path;
  EXPECT_EQ(error_field(b), "<accepted>");
  b["kinematics"]["left_hip_position_m"]["y"] = std::vector<double>(49, 0.9);
  EXPECT_EQ(error_field(b), "kinematics.left_hip_position_m.y");
  b["options"] = {{"hat_com_calibration", "cop"}};
  b["kinematics"] = kinematics(50);
  EXPECT_EQ(error_field(b), "options.hat_com_calibration");
  b["options"] = {{"segment_lengths", "elastic"}};
  EXPECT_EQ(error_field(b), "options.segment_lengths");
  b["options"] = json::object();
  b["kinematics"]["marker_lengths_m"] = {{"shank_r", std::vector<double>(50, 0.4)}};
  EXPECT_EQ(error_field(b), "<accepted>");
  b["kinematics"]["marker_lengths_m"] = {{"foot_r", std::vector<double>(50, 0.2)}};
  EXPECT_EQ(error_field(b), "kinematics.marker_lengths_m.foot_r");
  b["kinematics"]["marker_lengths_m"] = {{"shank_l", std::vector<double>(49, 0.4)}};
  EXPECT_EQ(error_field(b), "kinematics.marker_lengths_m.shank_l");
  b["kinematics"]["marker_lengths_m"] = {{"thigh_l", std::vector<double>(50, 0.0)}};
  EXPECT_EQ(error_field(b), "kinematics.marker_lengths_m.thigh_l[0]");
  b["kinematics"] = kinematics(10);
  EXPECT_EQ(error_field(b), "kinematics.time_s");  // too few samples
  b["kinematics"] = kinematics(50);
  b["kinematics"]["time_s"][7] = 0.0;
  EXPECT_EQ(error_field(b), "kinematics.time_s[7]");  // not increasing
  b["kinematics"] = kinematics(50);
  b["kinematics"]["angles_deg"]["knee_r"] = std::vector<double>(50, 1.0);
  EXPECT_EQ(error_field(b), "kinematics.angles_deg.knee_r");  // wrong format's name
  b["kinematics"] = kinematics(50);
  b["kinematics"]["angles_deg"]["foot_l"][3] = 400.0;
  EXPECT_EQ(error_field(b), "kinematics.angles_deg.foot_l[3]");
  b["kinematics"] = kinematics(50);
  b["kinematics"]["events"]["heel_strike_l_s"] = 0.05;
  EXPECT_EQ(error_field(b), "kinematics.events");  // out of order
}

TEST(RequestMapping, ErrorJsonHasCodeMessageField) {
  const RequestError e("invalid_value", "subject.mass_kg", "bad");
  const auto j = og::api::error_json(e);
  EXPECT_EQ(j["error"]["code"], "invalid_value");
  EXPECT_EQ(j["error"]["field"], "subject.mass_kg");
  EXPECT_EQ(j["error"]["message"], "bad");
}

}  // namespace
