// C3D files as real writers make them, against the format's description (tests/unit/c3d_writer):
// force-plate types 1 to 4 and their channels' unit labels, moments labelled N·m that hold N·mm,
// a plate the request does not use, long trials past the header's 16-bit frame numbers, a first
// frame of 0, a header whose analog count disagrees with the parameters, more than 255 analog
// channels, parameter sections longer or shorter than their declared block count, truncated
// files, signed and unsigned analog counts and offsets, ANALOG:SCALE shorter than the channels,
// ANALOG:GEN_SCALE, POINT:LONG_FRAMES and locked parameters, and an EVENT group that marks only
// the plates' strikes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "c3d_writer.hpp"
#include "formats/c3d_events.hpp"
#include "formats/c3d_file.hpp"
#include "formats/c3d_input.hpp"
#include "formats/c3d_subject.hpp"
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

// An ORIGIN of z 0 whose x and y point from the surface's centre to the transducer (rtosim's
// walking_1.c3d, Vicon Nexus 2.1 on a two-belt treadmill: its transducers at a corner of each
// belt) puts the CoP off the plate; negated, on it: read negated, with a warning.
TEST(C3dVariants, AnOriginOfTheOtherSignIsReadNegatedWhereItsZCannotTell) {
  // The writer's channels for a transducer 280 mm and 190 mm off the surface's centre, whose
  // ORIGIN as the format has it (the transducer to the centre) is (280, 190, 0).
  C3dPlate corner = floor_plate(2);
  corner.origin = {-280, -190, 0};
  C3dTrial t = plate_trial(corner, og::test::plate_channels, {"N", "N", "N", "Nmm", "Nmm", "Nmm"});
  t.plates[0].origin = {280, 190, 0};
  const auto right = plates_of(t);
  expect_the_load(right);
  EXPECT_FALSE(has_warning(right.warnings, "plate_origin_sign"));
  t.plates[0].origin = {-280, -190, 0};
  const auto g = plates_of(t);
  expect_the_load(g);
  ASSERT_TRUE(has_warning(g.warnings, "plate_origin_sign"));
  EXPECT_NE(g.warnings[0].message.find("(-280, -190, 0)"), std::string::npos)
      << g.warnings[0].message;
  // A z that says which way the vector points is taken at its word: off the plate, refused.
  t.plates[0].origin = {-280, -190, -40};
  EXPECT_THROW(plates_of(t), og::api::RequestError);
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
  // Qualisys: POINT:FRAMES stops at 65535 (stored -1), POINT:LONG_FRAMES a float.
  t.extra = {{"FRAMES", 1, 2, {}, {-1}, {}}, {"LONG_FRAMES", 1, 4, {}, {1.0 * n}, {}}};
  f = og::api::read_c3d(og::test::c3d_file(t), kField);
  EXPECT_EQ(f.frames, static_cast<std::size_t>(n));
  EXPECT_DOUBLE_EQ(f.points.back()[0], n - 1.0);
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

// A file cut short (ezc3d-testFiles' Optotrak.c3d: 1149 frames declared, 29 there): the whole
// frames it holds are read, and the warning names the truncation; the cut frame is not read.
TEST(C3dVariants, ATruncatedFileReadsItsWholeFramesWithAWarning) {
  std::string bytes = og::test::c3d_file(three_point_trial());
  const std::size_t frame_bytes = (3 * 4 + 2 * 3) * 4;
  const auto data = static_cast<std::size_t>(static_cast<unsigned char>(bytes[16]) - 1) * 512;
  bytes.resize(data + 10 * frame_bytes + frame_bytes / 2);  // ten frames and half the eleventh
  const auto f = og::api::read_c3d(bytes, kField);
  ASSERT_EQ(f.frames, 10u);
  ASSERT_TRUE(has_warning(f.warnings, "c3d_truncated"));
  const auto w = std::find_if(f.warnings.begin(), f.warnings.end(),
                              [](const auto& x) { return x.code == "c3d_truncated"; });
  EXPECT_NE(w->message.find("frames 1 to 10"), std::string::npos) << w->message;
  EXPECT_NE(w->message.find("other 15 are missing"), std::string::npos) << w->message;
  EXPECT_NEAR(f.points[3 * 9 + 1][1], 5.0 * 9, 1e-4);  // the last whole frame's markers
  EXPECT_NEAR(f.analogs[2 * 29 + 1], -2.0 * 29, 1e-4);
}

// Raw float counts of an unsigned 16-bit ADC, `raw[sample][channel]`, with per-channel ANALOG:
// OFFSET and more ANALOG parameters as the file gives them.
C3dTrial count_trial(std::vector<std::vector<double>> raw, std::vector<double> offsets,
                     std::vector<og::test::C3dParam> more) {
  C3dTrial t;
  t.point_labels = {"A"};
  for (std::size_t c = 0; c < offsets.size(); ++c) {
    t.analog_labels.push_back("ch" + std::to_string(c + 1));
    t.analog_units.push_back("V");
  }
  for (auto& r : raw) {
    t.frames.push_back({Vec{1, 2, 3}});
    t.analogs.push_back(r);
  }
  t.extra = {{"OFFSET", 2, 2, {static_cast<int>(offsets.size())}, offsets, {}}};
  t.extra.insert(t.extra.end(), more.begin(), more.end());
  return t;
}

// c3d.org's 16bitanalog.c3d: float counts of a 16-bit ADC, no ANALOG:FORMAT nor BITS, offsets
// 32767 (beyond any 12-bit signed ADC: the counts are unsigned) and, on its foot switches,
// -32768: the stored form of 32768, so a switch reading 32750 is -18 counts, not 65518.
TEST(C3dVariants, OffsetsBeyondTheAnalogBitsMakeTheCountsUnsigned) {
  const C3dTrial t = count_trial({{32790, 32750}, {32767, 32768}}, {32767, -32768}, {});
  const auto f = og::api::read_c3d(og::test::c3d_file(t), kField);
  EXPECT_TRUE(has_warning(f.warnings, "c3d_analog_format"));
  EXPECT_DOUBLE_EQ(f.analogs[0], 23);
  EXPECT_DOUBLE_EQ(f.analogs[1], -18);
  EXPECT_DOUBLE_EQ(f.analogs[2], 0);
  EXPECT_DOUBLE_EQ(f.analogs[3], 0);
}

// A 12-bit signed ADC's offsets (2048) and a 16-bit one's (ANALOG:BITS 16, offset -32768 with
// counts in the signed range) stay signed, integer data as float data: no warning.
TEST(C3dVariants, SignedCountsKeepTheirSignedOffsets) {
  C3dTrial t = count_trial({{-100, 100}, {2100, -30000}}, {2048, 0}, {});
  t.floats = false;
  auto f = og::api::read_c3d(og::test::c3d_file(t), kField);
  EXPECT_FALSE(has_warning(f.warnings, "c3d_analog_format"));
  EXPECT_DOUBLE_EQ(f.analogs[0], -2148);
  EXPECT_DOUBLE_EQ(f.analogs[3], -30000);
  t = count_trial({{-100, 5}, {32767, -5}}, {-32768, -32768}, {{"BITS", 2, 2, {}, {16}, {}}});
  f = og::api::read_c3d(og::test::c3d_file(t), kField);
  EXPECT_FALSE(has_warning(f.warnings, "c3d_analog_format"));
  EXPECT_DOUBLE_EQ(f.analogs[0], 32668);
  EXPECT_DOUBLE_EQ(f.analogs[2], 65535);
}

// BTKData's Analysis.c3d: ANALOG:FORMAT SIGNED, BITS 16, offsets -32768 and every EMG sample
// 32768.0, which no signed 16-bit count reaches: that channel's offset is unsigned (0 V, where
// signed it reads 65536 V); a channel whose counts stay in the signed range keeps -32768.
TEST(C3dVariants, FloatCountsAboveTheSignedRangeTakeTheirOffsetAsUnsigned) {
  const C3dTrial t =
      count_trial({{32768, 0}, {32768, 10}}, {-32768, -32768},
                  {{"BITS", 2, 2, {}, {16}, {}}, {"FORMAT", 2, -1, {6}, {}, {"SIGNED"}}});
  const auto f = og::api::read_c3d(og::test::c3d_file(t), kField);
  EXPECT_TRUE(has_warning(f.warnings, "c3d_analog_format"));
  EXPECT_DOUBLE_EQ(f.analogs[0], 0);
  EXPECT_DOUBLE_EQ(f.analogs[2], 0);
  EXPECT_DOUBLE_EQ(f.analogs[1], 32768);
  EXPECT_DOUBLE_EQ(f.analogs[3], 32778);
}

// ANALOG:FORMAT UNSIGNED with integer data: counts and offsets unsigned (c3d.org's
// 128analogchannels.c3d's offsets such as -32750, i.e. 32786).
TEST(C3dVariants, AnalogFormatUnsignedReadsCountsAndOffsetsUnsigned) {
  C3dTrial t = count_trial({{40000, 65535}, {32786, 0}}, {-32750, 0},
                           {{"FORMAT", 2, -1, {8}, {}, {"UNSIGNED"}}});
  t.floats = false;  // the writer stores each count's low 16 bits
  const auto f = og::api::read_c3d(og::test::c3d_file(t), kField);
  EXPECT_DOUBLE_EQ(f.analogs[0], 40000 - 32786);
  EXPECT_DOUBLE_EQ(f.analogs[1], 65535);
  EXPECT_DOUBLE_EQ(f.analogs[2], 0);
}

// c3d.org's EVaRT sample (sample_11): ANALOG:SCALE lists 24 values for 28 channels. The others
// are read unscaled, named in a warning; a plate using one is refused naming it.
TEST(C3dVariants, AScaleShorterThanTheChannelsReadsTheRestUnscaledWithAWarning) {
  C3dTrial t = three_point_trial();
  t.extra = {{"SCALE", 2, 4, {1}, {2.0}, {}}};
  const auto f = og::api::read_c3d(og::test::c3d_file(t), kField);
  ASSERT_TRUE(has_warning(f.warnings, "c3d_analog_scale"));
  EXPECT_EQ(f.channels_without_scale, std::vector<std::size_t>{1});
  for (int s = 0; s < 75; ++s) {
    EXPECT_NEAR(f.analogs[2 * s], 3.0 * s, 1e-4) << s;
    EXPECT_NEAR(f.analogs[2 * s + 1], -2.0 * s, 1e-4) << s;
  }
  C3dTrial p =
      plate_trial(floor_plate(2), og::test::plate_channels, {"N", "N", "N", "Nmm", "Nmm", "Nmm"});
  p.extra = {{"SCALE", 2, 4, {5}, {1, 1, 1, 1, 1}, {}}};
  try {
    plates_of(p);
    ADD_FAILURE() << "read";
  } catch (const og::api::RequestError& e) {
    EXPECT_NE(std::string(e.what()).find("analog channel 6 ('ch6')"), std::string::npos)
        << e.what();
  }
}

// ANALOG:GEN_SCALE multiplies every channel, after its own SCALE (EVaRT's 0.004882 V a count).
TEST(C3dVariants, AnalogGenScaleScalesEveryChannel) {
  C3dTrial t = three_point_trial();
  t.extra = {{"GEN_SCALE", 2, 4, {}, {0.25}, {}}, {"SCALE", 2, 4, {2}, {2.0, -1.0}, {}}};
  const auto f = og::api::read_c3d(og::test::c3d_file(t), kField);
  for (int s = 0; s < 75; ++s) {
    EXPECT_NEAR(f.analogs[2 * s], 1.5 * s * 2 * 0.25, 1e-4) << s;
    EXPECT_NEAR(f.analogs[2 * s + 1], -2.0 * s * -1 * 0.25, 1e-4) << s;
  }
}

// A locked parameter or group (a negative name length, the format's lock flag) reads as any.
TEST(C3dVariants, LockedParametersAndGroupsAreRead) {
  C3dTrial t = three_point_trial();
  t.rate_hz = 40;
  std::string bytes = og::test::c3d_file(t);
  const std::size_t point = bytes.find("POINT", 512), rate = bytes.find("RATE", 512);
  ASSERT_NE(point, std::string::npos);
  ASSERT_NE(rate, std::string::npos);
  bytes[point - 2] = static_cast<char>(-5);  // POINT's name length, locked
  bytes[rate - 2] = static_cast<char>(-4);   // POINT:RATE's, locked
  const float header_rate = 100;             // unlike POINT:RATE: the parameter must be read
  std::memcpy(&bytes[20], &header_rate, 4);
  const auto f = og::api::read_c3d(bytes, kField);
  EXPECT_DOUBLE_EQ(f.point_rate_hz, 40);
  EXPECT_EQ(f.analog_per_frame, 3u);
  EXPECT_NEAR(f.points[3 * 24][0], 24, 1e-4);
}

// A lab that marks only the strikes on its plates (biomechZoo's sample study: one right and one
// left Foot Strike and Foot Off) gives no complete stride: the events are left to detection with
// a warning saying what the file holds; a complete stride in the file, right or left, is kept.
TEST(C3dVariants, AnEventGroupWithoutACompleteStrideGivesWayToDetection) {
  C3dTrial t = long_trial(200);  // 2 s at 100 Hz, frame 1 at 0 s
  t.extra_groups = {"EVENT"};
  const auto events = [&](std::vector<std::string> sides, std::vector<std::string> labels,
                          std::vector<double> seconds) {
    std::vector<double> times;
    for (double s : seconds) times.insert(times.end(), {0.0, s});  // minutes, seconds
    const int n = static_cast<int>(sides.size());
    t.extra = {{"USED", 4, 2, {}, {1.0 * n}, {}},
               {"CONTEXTS", 4, -1, {16, n}, {}, sides},
               {"LABELS", 4, -1, {16, n}, {}, labels},
               {"TIMES", 4, 4, {2, n}, times, {}}};
    const auto f = og::api::read_c3d(og::test::c3d_file(t), kField);
    std::vector<double> time_s;
    for (std::size_t i = 0; i < f.frames; ++i) time_s.push_back(i / f.point_rate_hz);
    std::vector<og::api::Warning> w;
    auto e = og::api::usable_file_events(og::api::events_from_c3d(f), time_s, w, kField);
    return std::pair{e, w};
  };
  auto [partial, w1] =
      events({"Right", "Left", "Left", "Right"},
             {"Foot Strike", "Foot Off", "Foot Strike", "Foot Off"}, {0.2, 0.3, 0.75, 0.85});
  EXPECT_FALSE(partial);
  ASSERT_TRUE(has_warning(w1, "file_events_incomplete"));
  EXPECT_NE(w1[0].message.find("1 right and 1 left Foot Strike"), std::string::npos);
  EXPECT_EQ(w1[0].field, kField);
  // The next right strike, but after the trial's last frame (1.99 s): still no stride.
  auto [late, w2] = events({"Right", "Left", "Left", "Right", "Right"},
                           {"Foot Strike", "Foot Off", "Foot Strike", "Foot Off", "Foot Strike"},
                           {0.2, 0.3, 0.75, 0.85, 2.3});
  EXPECT_FALSE(late);
  EXPECT_TRUE(has_warning(w2, "file_events_incomplete"));
  auto [whole, w3] = events({"Right", "Left", "Left", "Right", "Right"},
                            {"Foot Strike", "Foot Off", "Foot Strike", "Foot Off", "Foot Strike"},
                            {0.2, 0.3, 0.75, 0.85, 1.3});
  ASSERT_TRUE(whole);
  EXPECT_TRUE(w3.empty());
  EXPECT_NEAR(whole->heel_strike_s[0].back(), 1.3, 1e-6);  // EVENT:TIMES are floats
  // A complete left stride (left strike, right off, right strike, left off, left strike) is kept
  // too: the analysis takes it mirrored.
  auto [left, w4] = events({"Left", "Right", "Right", "Left", "Left"},
                           {"Foot Strike", "Foot Off", "Foot Strike", "Foot Off", "Foot Strike"},
                           {0.2, 0.3, 0.75, 0.85, 1.3});
  ASSERT_TRUE(left);
  EXPECT_TRUE(w4.empty());
}

// The side in the label under a "General" context (Simu_Marche_Casadi's trials: RHS, LTO, LHS,
// RTO), and other labs' spellings, read as Nexus' Right/Left Foot Strike/Foot Off; an event of no
// side, or of another kind, is passed over.
TEST(C3dVariants, EventLabelsThatCarryTheirSideAreGaitEvents) {
  C3dTrial t = long_trial(200);
  t.extra_groups = {"EVENT"};
  const std::vector<std::string> contexts = {"General", "General", "General", "General", "General",
                                             "General", "Left",    "General", "General"};
  const std::vector<std::string> labels = {"RHS",       "LTO",      "Left Foot Strike",
                                           "R Toe Off", "Right_IC", "Foot Strike",
                                           "LHS",       "Event",    "RFO"};
  const std::vector<double> seconds = {0.2, 0.3, 0.75, 0.85, 1.3, 0.5, 1.7, 0.6, 1.4};
  std::vector<double> times;
  for (double x : seconds) times.insert(times.end(), {0.0, x});
  const int n = static_cast<int>(labels.size());
  t.extra = {{"USED", 4, 2, {}, {1.0 * n}, {}},
             {"CONTEXTS", 4, -1, {16, n}, {}, contexts},
             {"LABELS", 4, -1, {16, n}, {}, labels},
             {"TIMES", 4, 4, {2, n}, times, {}}};
  const auto e = og::api::events_from_c3d(og::api::read_c3d(og::test::c3d_file(t), kField));
  ASSERT_TRUE(e);
  const auto f = [](std::vector<double> v) {  // EVENT:TIMES are floats
    for (double& x : v) x = static_cast<float>(x);
    return v;
  };
  EXPECT_EQ(e->heel_strike_s[0], f({0.2, 1.3}));   // RHS, Right_IC
  EXPECT_EQ(e->toe_off_s[1], f({0.3}));            // LTO
  EXPECT_EQ(e->heel_strike_s[1], f({0.75, 1.7}));  // Left Foot Strike, LHS
  EXPECT_EQ(e->toe_off_s[0], f({0.85, 1.4}));      // R Toe Off, RFO
}

// Both feet give the walking direction: on a plantarflexed foot (an equinus trial) the heel ->
// 5th metatarsal line runs as far across the walk as along it, and one foot alone took the
// lateral axis for forward (leasanchez/Simu_Marche_Casadi's equincocont12: "the hip travels
// 0.015 m"); the other foot's lateral offset, the other way, cancels it.
TEST(C3dVariants, BothFeetGiveTheWalkingDirectionWhereOneFootsForefootLiesAsFarAcross) {
  C3dTrial t;  // Qualisys CAST names, walking towards -X, Z up, the right side at +Y
  const std::vector<std::pair<std::string, Vec>> set = {
      {"R_IAS", {-100, 120, 950}}, {"L_IAS", {-100, -120, 950}}, {"R_IPS", {50, 50, 980}},
      {"L_IPS", {50, -50, 980}},   {"R_FTC", {0, 170, 850}},     {"L_FTC", {0, -170, 850}},
      {"R_FLE", {-50, 150, 500}},  {"L_FLE", {-50, -150, 500}},  {"R_FAL", {0, 140, 90}},
      {"L_FAL", {0, -140, 90}},    {"R_FCC", {50, 100, 120}},    {"L_FCC", {50, -100, 120}},
      {"R_FM5", {-40, 195, 20}},   {"L_FM5", {-40, -170, 20}}};
  for (const auto& [label, at] : set) t.point_labels.push_back(label);
  for (int i = 0; i < 40; ++i) {
    t.frames.emplace_back();
    for (const auto& [label, at] : set)
      t.frames.back().push_back(Vec{at[0] - 12.0 * i, at[1], at[2]});
  }
  const auto m =
      og::api::markers_from_c3d(og::api::read_c3d(og::test::c3d_file(t), kField), kField);
  EXPECT_EQ(m.axes.forward, 0) << m.axes.text();  // the right foot alone: forward +Y
  EXPECT_EQ(m.axes.forward_sign, -1.0) << m.axes.text();
  EXPECT_EQ(m.axes.up, 2) << m.axes.text();
}

}  // namespace

// The subject where the lab entered it: PROCESSING (Vicon Nexus, pyCGM2) first, else a SUBJECT
// group as BTS and other systems write it (WEIGHT in kg, HEIGHT with no unit: m, cm or mm).
TEST(C3dVariants, TheSubjectIsReadFromProcessingOrFromASubjectGroup) {
  C3dTrial t = long_trial(30);
  const auto read = [&](std::vector<og::test::C3dParam> params) {
    t.extra = std::move(params);
    return og::api::subject_from_c3d(og::api::read_c3d(og::test::c3d_file(t), kField));
  };
  t.extra_groups = {"SUBJECT"};  // BTS SMART: integers, the height in cm
  auto s = read({{"Weight", 4, 2, {}, {30}, {}}, {"Height", 4, 2, {}, {151}, {}}});
  EXPECT_EQ(s.mass_kg, 30.0);
  EXPECT_NEAR(*s.height_m, 1.51, 1e-12);
  EXPECT_EQ(s.mass_from, "SUBJECT:WEIGHT");
  EXPECT_EQ(s.height_from, "SUBJECT:HEIGHT");
  s = read({{"WEIGHT", 4, 4, {}, {70.62}, {}}, {"HEIGHT", 4, 4, {}, {1.78}, {}}});  // in m
  EXPECT_NEAR(*s.height_m, 1.78, 1e-6);
  s = read({{"HEIGHT", 4, 4, {}, {1660}, {}}});  // in mm
  EXPECT_NEAR(*s.height_m, 1.66, 1e-9);
  EXPECT_FALSE(s.mass_kg);
  s = read({{"HEIGHT", 4, 4, {}, {9000}, {}}, {"WEIGHT", 4, 4, {}, {-1}, {}}});  // not a person's
  EXPECT_FALSE(s.height_m);
  EXPECT_FALSE(s.mass_kg);
  t.extra_groups = {"SUBJECT", "PROCESSING"};  // PROCESSING wins, its height in mm
  s = read({{"WEIGHT", 4, 4, {}, {60}, {}},
            {"HEIGHT", 4, 4, {}, {1.5}, {}},
            {"Bodymass", 5, 4, {}, {74}, {}},
            {"Height", 5, 4, {}, {1760}, {}}});
  EXPECT_EQ(s.mass_kg, 74.0);
  EXPECT_NEAR(*s.height_m, 1.76, 1e-9);
  EXPECT_EQ(s.mass_from, "PROCESSING:BODYMASS");
}

// The clinical set's measurements: PROCESSING's (mm), else BTS SMART's SUBJECT lengths (mm, no
// unit said: RIGHT LEG, RIGHT KNEE, PELVIS WIDTH, RIGHT PELVIS DEPTH, ...), each named by the
// parameter it came from; a SUBJECT value outside a person's range is not taken.
TEST(C3dVariants, TheMeasurementsAreReadFromProcessingOrFromBtsSubjectLengths) {
  C3dTrial t = long_trial(30);
  t.extra_groups = {"SUBJECT", "PROCESSING"};
  t.extra = {{"Right Leg", 4, 2, {}, {820}, {}},       {"Left Leg", 4, 2, {}, {815}, {}},
             {"Right Knee", 4, 2, {}, {85}, {}},       {"Left Ankle", 4, 2, {}, {60}, {}},
             {"Pelvis Width", 4, 2, {}, {195}, {}},    {"Right Pelvis Depth", 4, 2, {}, {55}, {}},
             {"Left Pelvis Depth", 4, 2, {}, {9}, {}},  // not a person's: not taken
             {"LLegLength", 5, 4, {}, {830}, {}}};      // PROCESSING's wins
  const auto m = og::api::measurements_from_c3d(og::api::read_c3d(og::test::c3d_file(t), kField));
  EXPECT_NEAR(*m.values.leg_length[0], 0.820, 1e-12);
  EXPECT_NEAR(*m.values.leg_length[1], 0.830, 1e-6);
  EXPECT_NEAR(*m.values.knee_width[0], 0.085, 1e-12);
  EXPECT_FALSE(m.values.knee_width[1]);
  EXPECT_NEAR(*m.values.ankle_width[1], 0.060, 1e-12);
  EXPECT_NEAR(*m.values.inter_asis, 0.195, 1e-12);
  EXPECT_NEAR(*m.values.asis_trochanter[0], 0.055, 1e-12);
  EXPECT_FALSE(m.values.asis_trochanter[1]);
  EXPECT_FALSE(m.values.marker_diameter);
  EXPECT_EQ(m.parameter.at("leg_length.right"), "SUBJECT:RIGHT LEG");
  EXPECT_EQ(m.parameter.at("leg_length.left"), "PROCESSING:LLEGLENGTH");
  EXPECT_EQ(m.parameter.at("asis_trochanter.right"), "SUBJECT:RIGHT PELVIS DEPTH");
  EXPECT_EQ(m.parameter.count("asis_trochanter.left"), 0u);
}

// A BTS Davis-protocol trial (SMART's names) whose SUBJECT group gives the right knee's width:
// the right knee centre comes from the chord function, (85 + 14) / 2 mm from its lateral
// marker, the left knee (no width) is its marker, the hips are Davis et al.'s from the leg
// lengths, and the note says what was read from SUBJECT.
TEST(C3dVariants, ABtsTrialsSubjectLengthsGiveItsJointCentres) {
  C3dTrial t;  // walking towards -X, Z up, the right side at +Y, mm
  const std::vector<std::pair<std::string, Vec>> set = {
      {"r asis", {-100, 110, 950}}, {"l asis", {-100, -110, 950}}, {"sacrum", {60, 0, 980}},
      {"r bar 1", {-80, 150, 700}}, {"l bar 1", {-80, -150, 700}}, {"r knee 1", {0, 150, 500}},
      {"l knee 1", {0, -150, 500}}, {"r bar 2", {-80, 150, 300}},  {"l bar 2", {-80, -150, 300}},
      {"r mall", {0, 150, 90}},     {"l mall", {0, -150, 90}},     {"r heel", {50, 110, 60}},
      {"l heel", {50, -110, 60}},   {"r met", {-150, 120, 20}},    {"l met", {-150, -120, 20}}};
  for (const auto& [label, at] : set) t.point_labels.push_back(label);
  for (int i = 0; i < 40; ++i) {
    t.frames.emplace_back();
    for (const auto& [label, at] : set)
      t.frames.back().push_back(Vec{at[0] - 12.0 * i, at[1], at[2]});
  }
  t.extra_groups = {"SUBJECT"};
  t.extra = {{"Right Leg", 4, 2, {}, {820}, {}},
             {"Left Leg", 4, 2, {}, {820}, {}},
             {"Right Knee", 4, 2, {}, {85}, {}},
             {"Pelvis Width", 4, 2, {}, {220}, {}}};
  const auto m =
      og::api::markers_from_c3d(og::api::read_c3d(og::test::c3d_file(t), kField), kField);
  EXPECT_NE(m.marker_set.recognised.find("BTS"), std::string::npos) << m.marker_set.recognised;
  std::map<std::string, std::string> method;
  for (const auto& l : m.marker_set.landmarks) method[l.landmark] = l.source + ": " + l.method;
  EXPECT_NE(method["hip_r"].find("computed: Davis"), std::string::npos) << method["hip_r"];
  EXPECT_NE(method["knee_r"].find("computed: Plug-in Gait's chord"), std::string::npos)
      << method["knee_r"];
  EXPECT_EQ(method["knee_l"].rfind("marker", 0), 0u) << method["knee_l"];
  // The right lateral knee marker on the output axes ([1] up): the right ankle, which no width
  // moves (its marker, r mall), 0.410 m below it.
  auto marker = m.joint_centres.legs[0].ankle_m.at(5);
  marker[1] += 0.410;
  const auto& centre = m.joint_centres.legs[0].knee_m.at(5);
  double apart_m = 0;
  for (int c = 0; c < 3; ++c) apart_m += (centre[c] - marker[c]) * (centre[c] - marker[c]);
  EXPECT_NEAR(std::sqrt(apart_m), (0.085 + 0.014) / 2, 1e-6);
  const auto& notes = m.marker_set.notes;
  const auto said = std::find_if(notes.begin(), notes.end(), [](const std::string& n) {
    return n.find("SUBJECT group") != std::string::npos;
  });
  ASSERT_NE(said, notes.end());
  EXPECT_NE(said->find("knee_width.right 0.085 m (SUBJECT:RIGHT KNEE)"), std::string::npos);
}
