// C3D files as real writers make them, against the format's description (tests/unit/c3d_writer):
// force-plate types 1 to 4 and their channels' unit labels, moments labelled N·m that hold N·mm,
// a plate the request does not use, long trials past the header's 16-bit frame numbers, a first
// frame of 0, a header whose analog count disagrees with the parameters, more than 255 analog
// channels, and parameter sections longer or shorter than their declared block count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "c3d_writer.hpp"
#include "formats/c3d_file.hpp"
#include "formats/c3d_input.hpp"
#include "request_helpers.hpp"

namespace {

using og::test::C3dPlate;
using og::test::C3dProcessor;
using og::test::C3dTrial;
using Vec = std::array<double, 3>;

const std::string kField = "kinematics.data_base64";

bool has_warning(const std::vector<og::api::Warning>& w, const std::string& code) {
  return std::any_of(w.begin(), w.end(), [&](const auto& x) { return x.code == code; });
}

// A 600 x 400 mm plate, its z axis down, under a load walking along +X (lab Z up).
C3dPlate floor_plate(int type) {
  C3dPlate p;
  p.type = type;
  p.corners = {{{300, -200, 0}, {-300, -200, 0}, {-300, 200, 0}, {300, 200, 0}}};
  p.origin = type == 3 ? Vec{210, 160, -45} : Vec{1.5, -2, 38};
  const int n = type == 3 ? 8 : 6;
  for (int c = 1; c <= n; ++c) p.channels.push_back(c);
  return p;
}

Vec force_at(int s) {  // on the body, lab frame
  const double u = s / 80.0;
  return {120 * u - 40, 6, 700 * std::sin(3.1 * u) + 10};
}
Vec cop_at(int s) { return {-150 + 3.0 * s, 40 - s * 0.5, 0}; }

using Channels = std::vector<double> (*)(const Vec&, const Vec&, const C3dPlate&);

// 20 frames, four analog samples a frame, of one plate whose channels `channels` gives.
C3dTrial plate_trial(const C3dPlate& plate, Channels channels, std::vector<std::string> units) {
  C3dTrial t;
  t.point_labels = {"A"};
  t.analog_per_frame = 4;
  t.analog_units = std::move(units);
  for (std::size_t c = 0; c < t.analog_units.size(); ++c)
    t.analog_labels.push_back("ch" + std::to_string(c + 1));
  t.plates = {plate};
  for (int i = 0; i < 20; ++i) {
    t.frames.push_back({Vec{0, 0, 900}});
    for (int s = 4 * i; s < 4 * i + 4; ++s)
      t.analogs.push_back(channels(force_at(s), cop_at(s), plate));
  }
  return t;
}

og::api::PlateGrfInput plates_of(const C3dTrial& t, const std::set<std::string>& unused = {}) {
  const auto f = og::api::read_c3d(og::test::c3d_file(t), kField);
  return og::api::plates_from_c3d(f, og::api::LabAxes{}, kField, unused);
}

void expect_the_load(const og::api::PlateGrfInput& g) {
  ASSERT_EQ(g.plates.size(), 1u);
  const auto& p = g.plates[0];
  ASSERT_EQ(p.fx_n.size(), 80u);
  for (int s = 0; s < 80; ++s) {
    EXPECT_NEAR(p.fx_n[s], force_at(s)[0], 1e-3) << s;
    EXPECT_NEAR(p.fy_n[s], force_at(s)[2], 1e-3) << s;
    EXPECT_NEAR(p.cop_x_m[s], cop_at(s)[0] / 1000, 1e-6) << s;
  }
}

std::vector<double> scaled_moments(const Vec& f, const Vec& c, const C3dPlate& p) {
  auto ch = og::test::plate_channels(f, c, p);
  for (int k = 3; k < 6; ++k) ch[k] /= 1000;  // N mm -> N m
  return ch;
}

TEST(C3dVariants, PlateTypes1To4AndTheirUnitLabelsGiveTheSameLoad) {
  const std::vector<std::string> nmm = {"N", "N", "N", "Nmm", "Nmm", "Nmm"};
  {
    SCOPED_TRACE("type 1");
    expect_the_load(plates_of(plate_trial(floor_plate(1), og::test::plate_channels_type1,
                                          {"N", "N", "N", "mm", "mm", "Nmm"})));
  }
  {
    SCOPED_TRACE("type 2, nt / ntmm");
    expect_the_load(plates_of(plate_trial(floor_plate(2), og::test::plate_channels,
                                          {"nt", "nt", "nt", "ntmm", "ntmm", "ntmm"})));
  }
  {
    SCOPED_TRACE("type 2, N m");
    const auto g =
        plates_of(plate_trial(floor_plate(2), scaled_moments, {"N", "N", "N", "Nm", "Nm", "Nm"}));
    expect_the_load(g);
    EXPECT_TRUE(g.warnings.empty());
  }
  {
    SCOPED_TRACE("type 3");
    expect_the_load(plates_of(plate_trial(floor_plate(3), og::test::plate_channels_type3,
                                          std::vector<std::string>(8, "N"))));
  }
  {
    SCOPED_TRACE("type 4 (its calibration doubling the forces)");
    C3dPlate p = floor_plate(4);
    p.cal_matrix.assign(36, 0.0);
    for (int i = 0; i < 6; ++i) p.cal_matrix[7 * i] = i < 3 ? 2.0 : 1.0;
    C3dTrial t = plate_trial(p, og::test::plate_channels, nmm);
    for (auto& sample : t.analogs)
      for (int k = 0; k < 3; ++k) sample[k] /= 2;
    expect_the_load(plates_of(t));
  }
}

TEST(C3dVariants, MomentsLabelledNmThatHoldNmmAreReadAsNmmWithAWarning) {
  const auto g = plates_of(
      plate_trial(floor_plate(2), og::test::plate_channels, {"N", "N", "N", "Nm", "Nm", "Nm"}));
  expect_the_load(g);
  ASSERT_TRUE(has_warning(g.warnings, "plate_moment_units"));
  EXPECT_NE(g.warnings[0].message.find("read as N·mm"), std::string::npos) << g.warnings[0].message;
}

TEST(C3dVariants, ACentreOfPressureOffThePlateIsRefusedNamingThePlate) {
  // The channels of the real plate, its ORIGIN 50 cm off in the file: the CoP half a metre out.
  C3dTrial t =
      plate_trial(floor_plate(2), og::test::plate_channels, {"N", "N", "N", "Nmm", "Nmm", "Nmm"});
  t.plates[0].origin[0] += 500;
  try {
    plates_of(t);
    FAIL() << "accepted";
  } catch (const og::api::RequestError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.field, kField);
    EXPECT_NE(m.find("plate_1's centre of pressure lies"), std::string::npos) << m;
    EXPECT_NE(m.find("outside the plate"), std::string::npos) << m;
    EXPECT_NE(m.find("FORCE_PLATFORM:CORNERS and ORIGIN"), std::string::npos) << m;
    EXPECT_EQ(m.find("ankle"), std::string::npos) << m;
  }
}

TEST(C3dVariants, APlateOfAnUnreadTypeIsRefusedUnlessMappedToNone) {
  C3dTrial t =
      plate_trial(floor_plate(2), og::test::plate_channels, {"N", "N", "N", "Nmm", "Nmm", "Nmm"});
  C3dPlate treadmill = floor_plate(2);
  treadmill.type = 5;
  t.plates.push_back(treadmill);
  try {
    plates_of(t);
    FAIL() << "accepted";
  } catch (const og::api::RequestError& e) {
    EXPECT_NE(std::string(e.what()).find("FORCE_PLATFORM:TYPE of plate_2"), std::string::npos)
        << e.what();
  }
  const auto g = plates_of(t, {"plate_2"});
  ASSERT_EQ(g.plates.size(), 2u);
  EXPECT_EQ(g.plates[1].name, "plate_2");
  for (double v : g.plates[1].fy_n) EXPECT_EQ(v, 0);
  EXPECT_TRUE(has_warning(g.warnings, "plate_not_read"));
  og::api::PlateGrfInput first = g;
  first.plates.resize(1);
  expect_the_load(first);
}

// The whole request: the sample's plate_1 made a type the reader does not read.
TEST(C3dVariants, ARequestMappingAnUnreadablePlateToNoneIsAnalysed) {
  std::string bytes = og::test::sample("winter_gait.c3d");
  const std::size_t type = bytes.find("TYPE");  // FORCE_PLATFORM:TYPE, two 16-bit values
  ASSERT_NE(type, std::string::npos);
  bytes[type + 4 + 2 + 1 + 1 + 1] = 5;  // after the name, offset, type, ndims and dim: value 1
  nlohmann::json r = {{"subject", {{"height_m", 1.8}, {"mass_kg", 75}}},
                      {"kinematics",
                       {{"format", "c3d"},
                        {"data_base64", og::test::base64(bytes)},
                        {"events", og::test::second_stride_events()}}},
                      {"grf", {{"format", "c3d"}}},
                      {"options", {{"fit", {{"method", "none"}}}}}};
  const auto refused = og::test::error_of(r);
  EXPECT_NE(std::string(refused.what()).find("FORCE_PLATFORM:TYPE of plate_1"), std::string::npos)
      << refused.what();
  r["grf"]["plate_to_foot"] = {{"plate_1", "none"}, {"plate_2", "right"}};
  const auto a = og::test::analysed(r);
  ASSERT_EQ(a.plates.size(), 1u);
  EXPECT_EQ(a.plates[0].plate, "plate_2");
}

C3dTrial long_trial(int frames) {
  C3dTrial t;
  t.point_labels = {"A"};
  for (int i = 0; i < frames; ++i) t.frames.push_back({Vec{1.0 * i, 2, 3}});
  return t;
}

TEST(C3dVariants, ATrialPastTheHeaders65535FramesTakesItsFramesFromTheParameters) {
  const int n = 70000;
  C3dTrial t = long_trial(n);
  const std::string capped = og::test::c3d_file(t);
  EXPECT_EQ(og::api::read_c3d(capped, kField).frames, 65535u);  // the header alone can say no more
  // Vicon: TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD, each two 16-bit words (low, high).
  t.extra_groups = {"TRIAL"};
  t.extra = {{"ACTUAL_START_FIELD", 4, 2, {2}, {1, 0}, {}},
             {"ACTUAL_END_FIELD", 4, 2, {2}, {n % 65536, n / 65536}, {}}};
  auto f = og::api::read_c3d(og::test::c3d_file(t), kField);
  EXPECT_EQ(f.frames, static_cast<std::size_t>(n));
  EXPECT_DOUBLE_EQ(f.points.back()[0], n - 1.0);
  EXPECT_TRUE(has_warning(f.warnings, "c3d_frame_count"));
  // POINT:FRAMES as a float.
  t.extra_groups.clear();
  t.extra = {{"FRAMES", 1, 4, {}, {static_cast<double>(n)}, {}}};
  f = og::api::read_c3d(og::test::c3d_file(t), kField);
  EXPECT_EQ(f.frames, static_cast<std::size_t>(n));
  ASSERT_TRUE(has_warning(f.warnings, "c3d_frame_count"));
  EXPECT_EQ(f.warnings[0].field, kField);
}

TEST(C3dVariants, AHeaderFirstFrameOfZeroIsFrameOne) {
  C3dTrial t =
      plate_trial(floor_plate(2), og::test::plate_channels, {"N", "N", "N", "Nmm", "Nmm", "Nmm"});
  t.first_frame = 0;
  auto f = og::api::read_c3d(og::test::c3d_file(t), kField);
  EXPECT_EQ(f.first_frame, 1);
  EXPECT_EQ(f.frames, 20u);
  EXPECT_DOUBLE_EQ(plates_of(t).time_s[0], 0.0);
  t.first_frame = 11;
  EXPECT_NEAR(plates_of(t).time_s[0], 10 / t.rate_hz, 1e-12);
}

// Three points and two channels sampled three times a frame (test_c3d's small trial).
C3dTrial three_point_trial() {
  C3dTrial t;
  t.rate_hz = 50;
  t.point_labels = {"A", "B", "C"};
  t.analog_labels = {"ch1", "ch2"};
  t.analog_units = {"V", "V"};
  t.analog_per_frame = 3;
  for (int i = 0; i < 25; ++i) {
    t.frames.push_back({Vec{1.0 * i, 2, 3}, Vec{4, 5.0 * i, 6}, Vec{7, 8, 9.0 * i}});
    for (int s = 0; s < 3; ++s) t.analogs.push_back({1.5 * (3 * i + s), -2.0 * (3 * i + s)});
  }
  return t;
}

TEST(C3dVariants, TheAnalogLayoutComesFromAnalogUsedAndTheRateRatio) {
  std::string bytes = og::test::c3d_file(three_point_trial());
  bytes[4] = 2;  // header word 3: 2 analog values a frame, where 2 channels x 3 samples are there
  bytes[5] = 0;
  const auto f = og::api::read_c3d(bytes, kField);
  EXPECT_EQ(f.analog_per_frame, 3u);
  EXPECT_TRUE(has_warning(f.warnings, "c3d_analog_layout"));
  for (int s = 0; s < 75; ++s) EXPECT_NEAR(f.analogs[2 * s + 1], -2.0 * s, 1e-4) << s;
  EXPECT_NEAR(f.points[3 * 24 + 2][2], 9.0 * 24, 1e-4);  // the last frame's markers in place
}

TEST(C3dVariants, MoreThan255AnalogChannelsContinueInLabels2AndScale2) {
  C3dTrial t;
  t.floats = false;
  t.point_labels = {"A"};
  const int n = 300;
  for (int c = 0; c < n; ++c) {
    t.analog_labels.push_back("ch" + std::to_string(c + 1));
    t.analog_units.push_back("V");
    t.analog_scales.push_back(0.01 * (c + 1));
  }
  for (int i = 0; i < 5; ++i) {
    t.frames.push_back({Vec{1, 2, 3}});
    std::vector<double> sample;
    for (int c = 0; c < n; ++c) sample.push_back(0.01 * (c + 1) * (i + c % 7));
    t.analogs.push_back(sample);
  }
  const auto f = og::api::read_c3d(og::test::c3d_file(t), kField);
  ASSERT_EQ(f.analog_labels.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(f.analog_labels[299], "ch300");
  for (int i = 0; i < 5; ++i)
    for (int c = 0; c < n; ++c)
      EXPECT_NEAR(f.analogs[i * n + c], 0.01 * (c + 1) * (i + c % 7), 1e-5) << i << " " << c;
}

TEST(C3dVariants, AParameterSectionIsReadToTheDataWhateverItsBlockCountSays) {
  C3dTrial t = three_point_trial();
  og::test::add_points(t, 40);
  t.extra.push_back({"DESCRIPTIONS", 1, -1, {32, 40}, {}, std::vector<std::string>(40, "d")});
  const std::string bytes = og::test::c3d_file(t);
  ASSERT_GT(static_cast<unsigned char>(bytes[512 + 2]), 1);
  for (int blocks : {1, 60}) {  // fewer blocks than the records take; more than lie before data
    SCOPED_TRACE(blocks);
    std::string b = bytes;
    b[512 + 2] = static_cast<char>(blocks);
    const auto f = og::api::read_c3d(b, kField);
    EXPECT_EQ(f.point_labels.size(), 40u);
    EXPECT_NEAR(f.points[40 * 24 + 39][0], 39.0, 1e-6);
    // Either way the declared count is wrong, and said so.
    EXPECT_TRUE(has_warning(f.warnings, "c3d_parameter_blocks"));
  }
}

}  // namespace

namespace {

// A writer's POINT:FRAMES one more than the data hold (c3d.org's sample13): the header's count,
// which fits, is read.
TEST(C3dVariants, AFrameCountTheDataDoNotHoldGivesWayToOneTheyDo) {
  C3dTrial t = three_point_trial();
  t.extra = {{"FRAMES", 1, 2, {}, {26}, {}}};
  std::string bytes = og::test::c3d_file(t);
  const std::size_t frame_bytes = (3 * 4 + 2 * 3) * 4;
  const auto data = static_cast<std::size_t>(static_cast<unsigned char>(bytes[16]) - 1) * 512;
  bytes.resize(data + 25 * frame_bytes);  // exactly 25 frames: no padding for a 26th
  const auto f = og::api::read_c3d(bytes, kField);
  EXPECT_EQ(f.frames, 25u);
  EXPECT_TRUE(has_warning(f.warnings, "c3d_frame_count"));
}

// ANALOG:RATE not a whole multiple of the frame rate (EVaRT's 1000 Hz at 60 Hz): the header's
// samples per frame are what the data hold.
TEST(C3dVariants, AnAnalogRateOffTheFrameRateGivesWayToTheHeader) {
  C3dTrial t = three_point_trial();
  std::string bytes = og::test::c3d_file(t);
  const std::size_t rate = bytes.find("RATE", bytes.find("RATE") + 4);  // ANALOG:RATE's record
  ASSERT_NE(rate, std::string::npos);
  const float off = 140;  // 2.8 frame rates
  std::memcpy(&bytes[rate + 4 + 2 + 1 + 1], &off, 4);
  const auto f = og::api::read_c3d(bytes, kField);
  EXPECT_EQ(f.analog_per_frame, 3u);
  EXPECT_TRUE(has_warning(f.warnings, "c3d_analog_layout"));
  for (int s = 0; s < 75; ++s) EXPECT_NEAR(f.analogs[2 * s], 1.5 * s, 1e-4) << s;
}

TEST(C3dVariants, ForceChannelsLabelledInVoltsAreReadAsNewtonsWithAWarning) {
  const auto g = plates_of(
      plate_trial(floor_plate(2), og::test::plate_channels, {"V", "V", "V", "V", "V", "V"}));
  expect_the_load(g);
  EXPECT_TRUE(has_warning(g.warnings, "plate_channel_units"));
}

}  // namespace
