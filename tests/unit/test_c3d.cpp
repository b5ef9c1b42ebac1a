// C3D trials: the reader against files written by an independent writer in every processor and
// number format, force plates against known loads, the shipped sample against the same numbers as
// .trc + GRF .mot, and bad files refused by field with what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "analysis/default_gait.hpp"
#include "api/response_json.hpp"
#include "c3d_writer.hpp"
#include "formats/c3d_file.hpp"
#include "formats/c3d_input.hpp"
#include "request_helpers.hpp"

namespace {

using nlohmann::json;
using og::test::C3dPlate;
using og::test::C3dProcessor;
using og::test::C3dTrial;

using og::test::base64;

const og::api::DefaultGait& winter() { return og::api::default_gait(); }

using og::test::second_stride_events;

json c3d_request(const std::string& bytes, bool plates = true) {
  json r = {
      {"subject", {{"height_m", winter().height_m}, {"mass_kg", winter().mass_kg}}},
      {"kinematics",
       {{"format", "c3d"}, {"data_base64", base64(bytes)}, {"events", second_stride_events()}}},
      {"options", {{"fit", {{"method", "none"}}}}}};
  if (plates) r["grf"] = {{"format", "c3d"}};
  return r;
}

std::string sample_c3d() { return og::test::sample("winter_gait.c3d"); }

// A small trial: three points and two analog channels sampled three times a frame.
C3dTrial small_trial(C3dProcessor p, bool floats) {
  C3dTrial t;
  t.processor = p;
  t.floats = floats;
  t.rate_hz = 50;
  t.first_frame = 7;
  t.point_labels = {"A", "B", "C"};
  t.analog_labels = {"ch1", "ch2"};
  t.analog_units = {"V", "V"};
  t.analog_per_frame = 3;
  t.analog_scale = 0.5;
  for (int i = 0; i < 25; ++i) {
    std::vector<std::optional<std::array<double, 3>>> f;
    for (int k = 0; k < 3; ++k)
      f.push_back(std::array<double, 3>{100.0 + i + 10 * k, 200.5 - i, -300.0 + 2 * i});
    if (i == 4) f[1] = std::nullopt;
    t.frames.push_back(f);
    for (int s = 0; s < 3; ++s) t.analogs.push_back({1.5 * (3 * i + s), -2.0 * (3 * i + s)});
  }
  return t;
}

TEST(C3d, EveryProcessorAndNumberFormatReadsTheSameTrial) {
  for (C3dProcessor p : {C3dProcessor::kIntel, C3dProcessor::kDec, C3dProcessor::kMips})
    for (bool floats : {true, false}) {
      SCOPED_TRACE(std::to_string(static_cast<int>(p)) + (floats ? " float" : " integer"));
      const C3dTrial t = small_trial(p, floats);
      const auto f = og::api::read_c3d(og::test::c3d_file(t), "kinematics.data_base64");
      ASSERT_EQ(f.frames, 25u);
      EXPECT_EQ(f.first_frame, 7);
      EXPECT_DOUBLE_EQ(f.point_rate_hz, 50);
      EXPECT_DOUBLE_EQ(f.analog_rate_hz, 150);
      EXPECT_EQ(f.point_labels, (std::vector<std::string>{"A", "B", "C"}));
      EXPECT_EQ(f.analog_labels[1], "ch2");
      for (int i = 0; i < 25; ++i)
        for (int k = 0; k < 3; ++k) {
          const auto& x = f.points[3 * i + k];
          if (i == 4 && k == 1) {
            EXPECT_TRUE(std::isnan(x[0]));  // the gap
            continue;
          }
          EXPECT_NEAR(x[0], 100.0 + i + 10 * k, 1e-4);
          EXPECT_NEAR(x[1], 200.5 - i, 1e-4);
          EXPECT_NEAR(x[2], -300.0 + 2 * i, 1e-4);
        }
      for (int s = 0; s < 75; ++s) {
        EXPECT_NEAR(f.analogs[2 * s], 1.5 * s, 1e-4);
        EXPECT_NEAR(f.analogs[2 * s + 1], -2.0 * s, 1e-4);
      }
    }
}

// Vicon Nexus writes POINT:DESCRIPTIONS as 32 characters per point: a character parameter's
// elements are 1 byte each, so 40 points' descriptions (1280 bytes) fit a 4-block section that
// they would not fit at 4 bytes an element.
TEST(C3d, LongCharacterParametersAreReadByTheByte) {
  C3dTrial t = small_trial(C3dProcessor::kIntel, true);
  og::test::add_points(t, 40);
  std::vector<std::string> descriptions;
  for (int k = 0; k < 40; ++k) descriptions.push_back("description of point " + std::to_string(k));
  t.extra.push_back({"DESCRIPTIONS", 1, -1, {32, 40}, {}, descriptions});
  // An empty one, 255 x 255 x 0 characters (Vicon writes 80 x 0): no values at all.
  t.extra.push_back({"EMPTY", 1, -1, {255, 255, 0}, {}, {}});
  const std::string bytes = og::test::c3d_file(t);
  ASSERT_LT(static_cast<std::size_t>(static_cast<unsigned char>(bytes[512 + 2])) * 512,
            32u * 40 * 4);  // the case: 4 bytes an element would overrun the section
  const auto f = og::api::read_c3d(bytes, "kinematics.data_base64");
  const auto* d = f.parameter("POINT:DESCRIPTIONS");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->strings, descriptions);
  ASSERT_NE(f.parameter("POINT:EMPTY"), nullptr);
  EXPECT_TRUE(f.parameter("POINT:EMPTY")->strings.empty());
  EXPECT_EQ(f.point_labels.size(), 40u);
  EXPECT_NEAR(f.points[25 * 40 - 1][0], 39.0, 1e-6);  // the last frame's last point
  // A character parameter whose values do overrun the section is still refused.
  std::string bad = bytes;
  const auto at = bad.find("DESCRIPTIONS");
  ASSERT_NE(at, std::string::npos);
  bad[at + 12 + 2 + 2 + 1] = static_cast<char>(255);  // 32 x 255 characters
  EXPECT_THROW(og::api::read_c3d(bad, "kinematics.data_base64"), og::api::RequestError);
}

// A still subject walking toward -X (Z up), a rotated type-4 plate sampled four times a frame:
// the force on the body and its CoP come back on the sagittal axes.
TEST(C3d, APlateGivesTheForceOnTheBodyAndItsCentreOfPressure) {
  C3dTrial t;
  t.rate_hz = 100;
  t.point_labels = {"RGT", "RHEE", "RTOE"};
  t.analog_labels = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  t.analog_units = {"N", "N", "N", "Nmm", "Nmm", "Nmm"};
  t.analog_per_frame = 4;
  C3dPlate plate;
  plate.type = 4;
  plate.channels = {1, 2, 3, 4, 5, 6};
  // Plate axes: x along +Y, y along +X, z down (a plate turned a quarter on the floor).
  plate.corners = {{{200, 300, 0}, {200, -300, 0}, {-200, -300, 0}, {-200, 300, 0}}};
  plate.origin = {2, -3, 41};
  plate.cal_matrix.assign(36, 0.0);
  for (int i = 0; i < 6; ++i) plate.cal_matrix[7 * i] = i < 3 ? 2.0 : 1.0;  // forces at half scale
  t.plates = {plate};
  const auto force_at = [](int s) {  // on the body, lab frame: backward (+X) and up
    const double u = s / 80.0;
    return std::array<double, 3>{120 * u, 5, 700 * std::sin(3.1 * u) + 10};
  };
  const auto cop_at = [](int s) { return std::array<double, 3>{-150 + 2.0 * s, 40, 0}; };
  for (int i = 0; i < 20; ++i) {
    t.frames.push_back({std::array<double, 3>{0, 0, 900}, std::array<double, 3>{60, 0, 50},
                        std::array<double, 3>{-140, 0, 30}});
    for (int s = 4 * i; s < 4 * i + 4; ++s) {
      auto ch = og::test::plate_channels(force_at(s), cop_at(s), plate);
      for (int k = 0; k < 3; ++k) ch[k] /= 2;  // what the calibration matrix scales back
      t.analogs.push_back(ch);
    }
  }
  const std::string field = "kinematics.data_base64";
  const auto f = og::api::read_c3d(og::test::c3d_file(t), field);
  const auto m = og::api::markers_from_c3d(f, field);
  EXPECT_EQ(m.axes.text(), "forward -X, up +Z");
  const auto g = og::api::plates_from_c3d(f, m.axes, field);
  ASSERT_EQ(g.plates.size(), 1u);
  EXPECT_EQ(g.plates[0].name, "plate_1");
  ASSERT_EQ(g.time_s.size(), 80u);
  EXPECT_NEAR(g.time_s[5], 0.0125, 1e-12);
  for (int s = 0; s < 80; ++s) {
    EXPECT_NEAR(g.plates[0].fx_n[s], -force_at(s)[0], 1e-3);
    EXPECT_NEAR(g.plates[0].fy_n[s], force_at(s)[2], 1e-3);
    EXPECT_NEAR(g.plates[0].cop_x_m[s], -cop_at(s)[0] / 1000, 1e-6);
    EXPECT_NEAR(g.plates[0].cop_y_m[s], 0, 1e-9);
  }
  EXPECT_TRUE(g.warnings.empty());
  // As a request the trial lacks the rest of the marker set: said of the C3D's field.
  const auto e = og::test::error_of(c3d_request(og::test::c3d_file(t), false));
  EXPECT_EQ(e.field, field);
  EXPECT_EQ(e.code, "missing_column");
  EXPECT_NE(std::string(e.what()).find("no right-side marker for trunk_top"), std::string::npos)
      << e.what();
}

double rms(const std::vector<double>& a, const std::vector<double>& b, double scale) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::isfinite(a[i]) && std::isfinite(b[i])) sum += std::pow((a[i] - b[i]) / scale, 2), ++n;
  return n ? std::sqrt(sum / n) : 0.0;
}

// The shipped C3D holds the .trc's markers and the GRF .mot's plates: the same analysis.
TEST(C3d, TheSampleGivesTheAnalysisOfTheTrcAndGrfMot) {
  const auto c3d = og::test::analysed(c3d_request(sample_c3d()));
  json trc = c3d_request("x");
  trc["kinematics"] = {{"format", "trc"},
                       {"text", og::test::sample("winter_gait.trc")},
                       {"events", second_stride_events()}};
  trc["grf"] = {{"format", "mot"}, {"text", og::test::sample("winter_gait_grf.mot")}};
  const auto text = og::test::analysed(trc);
  ASSERT_EQ(c3d.plates.size(), 1u);
  EXPECT_EQ(c3d.plates[0].plate, "plate_2");
  EXPECT_EQ(c3d.plates[0].foot, og::Side::kRight);
  const double kg = winter().mass_kg, bw = kg * og::kGravity;
  double worst = 0;
  for (int j = 0; j < og::kJointCount; ++j)
    worst = std::max(worst, rms(c3d.moments_nm[j], text.moments_nm[j], kg));
  const double fx = rms(c3d.grf_right.fx_n, text.grf_right.fx_n, bw);
  const double fy = rms(c3d.grf_right.fy_n, text.grf_right.fy_n, bw);
  std::printf(
      "winter_gait.c3d vs .trc + GRF .mot: moments RMS at most %.6f N m/kg (worst joint), "
      "GRF RMS fx %.6f fy %.6f BW\n",
      worst, fx, fy);
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(fx, 1e-4);
  EXPECT_LT(fy, 1e-4);
  const json r = og::api::to_json(c3d);
  EXPECT_EQ(r["kinematics"]["lab_axes"], "forward +Y, up +Z");
  EXPECT_EQ(r["grf"]["plates"][0]["plate"], "plate_2");
  // Without grf the markers alone: the kinematics-only analysis of the .trc.
  json trc_only = trc;
  trc_only.erase("grf");
  const auto a = og::test::analysed(c3d_request(sample_c3d(), false));
  const auto b = og::test::analysed(trc_only);
  for (int j = 0; j < og::kJointCount; ++j)
    EXPECT_LT(rms(a.moments_nm[j], b.moments_nm[j], kg), 1e-3);
}

struct Patched {
  std::string bytes;
  std::size_t data_start() const {
    const auto u16 = [&](std::size_t p) {
      return static_cast<unsigned char>(bytes[p]) | static_cast<unsigned char>(bytes[p + 1]) << 8;
    };
    return (static_cast<std::size_t>(u16(16)) - 1) * 512;
  }
  void put_u16(std::size_t pos, int v) {
    bytes[pos] = static_cast<char>(v & 0xff);
    bytes[pos + 1] = static_cast<char>(v >> 8 & 0xff);
  }
  void put_nan(std::size_t pos) {
    const float nan = std::nanf("");
    std::memcpy(&bytes[pos], &nan, 4);
  }
};

og::api::RequestError refused(const std::string& bytes, bool plates = true) {
  return og::test::error_of(c3d_request(bytes, plates));
}

TEST(C3d, BadFilesAreRefusedNamingWhatIsWrong) {
  const std::string good = sample_c3d();
  const std::string field = "kinematics.data_base64";
  const auto expect = [&](const og::api::RequestError& e, const std::string& part) {
    EXPECT_EQ(e.field, field) << e.what();
    EXPECT_EQ(e.kind, og::api::ErrorKind::kUnprocessable) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  };
  // Cut inside its first frame: not one whole frame to read (a cut later reads the whole frames:
  // C3dVariants.ATruncatedFileReadsItsWholeFramesWithAWarning).
  expect(refused(good.substr(0, Patched{good}.data_start() + 100)), "truncated?");
  expect(refused(good.substr(0, 300)), "the header block");
  Patched p{good};
  p.bytes[1] = 0x51;
  expect(refused(p.bytes), "not a C3D file");
  p = {good};
  p.bytes[0] = 5;  // the parameter section in a data block
  expect(refused(p.bytes), "wrong parameter block?");
  p = {good};
  p.put_u16(8, 65535);  // the last frame: 65535 frames announced, by POINT:FRAMES too
  p.put_u16(p.bytes.find("FRAMES") + 10, 65535);
  {  // Read as a truncated file: its 139 whole frames, the warning naming the 65535.
    const auto f = og::api::read_c3d(p.bytes, field);
    EXPECT_EQ(f.frames, 139u);
    ASSERT_FALSE(f.warnings.empty());
    EXPECT_EQ(f.warnings.back().code, "c3d_truncated");
    EXPECT_NE(f.warnings.back().message.find("65535 frames"), std::string::npos);
  }
  p = {good};
  p.put_u16(2, 60000);  // the header's point count against POINT:USED
  expect(refused(p.bytes), "POINT:USED is 11 but the header");
  p = {good};
  for (int frame = 30; frame < 30 + 11; ++frame)  // RHEE's x in frames 31-41: 11, one too many
    p.put_nan(p.data_start() + 224 * frame + 16 * 4);
  {  // The frames after the gap still hold the stride: analysed, the frames before it left out.
    const auto cut = og::test::analysed(c3d_request(p.bytes));
    const auto w = std::find_if(cut.warnings.begin(), cut.warnings.end(),
                                [](const auto& w) { return w.code == "frames_left_out"; });
    ASSERT_NE(w, cut.warnings.end());
    EXPECT_NE(w->message.find("frames 42-139 of frames 1-139"), std::string::npos) << w->message;
    EXPECT_NE(w->message.find("marker 'RHEE' (point 5) at frame 31 has no position (a gap of 11"),
              std::string::npos)
        << w->message;
  }
  for (int frame = 90; frame < 90 + 11; ++frame)  // and 91-101: the stride asked for is cut
    p.put_nan(p.data_start() + 224 * frame + 16 * 4);
  {  // refused on the stride's field, the gap that cut it named
    const auto e = refused(p.bytes);
    EXPECT_EQ(e.field, "kinematics.events.stride_time_s");
    EXPECT_NE(std::string(e.what()).find("frames 42-90 of frames 1-139"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("at frame 91 has no position (a gap of 11"),
              std::string::npos)
        << e.what();
  }
  // Ten frames are filled, and said so.
  p = {good};
  for (int frame = 30; frame < 30 + 10; ++frame) p.put_nan(p.data_start() + 224 * frame + 16 * 4);
  EXPECT_EQ(refused(p.bytes).code, "accepted");
  p = {good};
  p.put_nan(p.data_start() + 224 * 60 + 176 + 4 * 8);  // Fz2 in frame 61
  expect(refused(p.bytes), "analog channel 9 ('Fz2') of plate_2");
  // The same NaN analog is harmless when the plates are not asked for.
  EXPECT_EQ(refused(p.bytes, false).code, "accepted");
  // The base64 itself and the fields around it.
  json bad = c3d_request(good);
  bad["kinematics"]["data_base64"] = "AAAA*AAA";
  auto e = og::test::error_of(bad);
  EXPECT_EQ(e.field, field);
  EXPECT_NE(std::string(e.what()).find("character 5"), std::string::npos);
  bad = c3d_request(good);
  bad["grf"]["data_base64"] = "AAAA";
  EXPECT_EQ(og::test::error_of(bad).field, "grf.data_base64");
  bad = c3d_request(good);
  bad["kinematics"] = {{"format", "trc"}, {"text", og::test::sample("winter_gait.trc")}};
  EXPECT_EQ(og::test::error_of(bad).field, "grf.format");
  bad = c3d_request(good);
  bad["kinematics"]["text"] = "x";
  EXPECT_EQ(og::test::error_of(bad).field, "kinematics.text");
  bad = c3d_request(good);
  bad["grf"]["plate_to_foot"] = {{"plate_1", "none"}, {"plate_2", "right"}, {"plate_3", "left"}};
  EXPECT_EQ(og::test::error_of(bad).field, "grf.plate_to_foot.plate_3");
}

}  // namespace
