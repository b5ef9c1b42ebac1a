// A plate's sign (formats/plate_sign.hpp): one reversal for both readers of force plates, the
// OpenSim external-loads file and the C3D file, judged on the samples a foot loads vertically.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "c3d_writer.hpp"
#include "formats/c3d_file.hpp"
#include "formats/c3d_input.hpp"
#include "formats/grf_text.hpp"
#include "formats/plate_sign.hpp"

namespace {

using og::api::PlateSeries;

// A stance's vertical force on the body, N: a half sine to 700 N over n samples, 10 N at its ends.
double stance_n(int i, int n) { return 10 + 690 * std::sin(M_PI * i / (n - 1)); }

bool has_warning(const std::vector<og::api::Warning>& w, const std::string& code) {
  return std::any_of(w.begin(), w.end(), [&](const auto& x) { return x.code == code; });
}

TEST(PlateSign, AForceOnTheBodyIsKeptAndAForceOnThePlateIsReversed) {
  PlateSeries up{"p", {10, 40, -30}, {5, 600, 300}, {0.1, 0.2, 0.3}, {0, 0, 0}};
  const PlateSeries as_read = up;
  EXPECT_FALSE(og::api::reverse_if_downward(up));
  EXPECT_EQ(up.fx_n, as_read.fx_n);
  EXPECT_EQ(up.fy_n, as_read.fy_n);
  PlateSeries down{"p", {-10, -40, 30}, {-5, -600, -300}, {0.1, 0.2, 0.3}, {0, 0, 0}};
  EXPECT_TRUE(og::api::reverse_if_downward(down));
  EXPECT_EQ(down.fx_n, as_read.fx_n);
  EXPECT_EQ(down.fy_n, as_read.fy_n);
  EXPECT_EQ(down.cop_x_m, as_read.cop_x_m);  // the point does not depend on the sign
}

// Only the vertical force says a foot loads the plate: a horizontal reading without it (drift,
// cross-talk: 300 N along x at 15 N vertical) is not a load. Counted by the force's planar norm,
// as the .mot reader did, those two samples' +30 N outweighed the loaded sample's -25 N and the
// plate was kept pulling down.
TEST(PlateSign, AHorizontalReadingAloneIsNotALoad) {
  PlateSeries p{"p", {300, 0, 300}, {15, -25, 15}, {0, 0, 0}, {0, 0, 0}};
  EXPECT_TRUE(og::api::reverse_if_downward(p));
  EXPECT_EQ(p.fy_n, (std::vector<double>{-15, 25, -15}));
  // An idle plate (every sample under the load) is left as read, whatever its sign.
  PlateSeries idle{"p", {0, 0}, {-19, -19}, {0, 0}, {0, 0}};
  EXPECT_FALSE(og::api::reverse_if_downward(idle));
}

// The external-loads reader: a plate written as the force on the plate comes back as the force
// on the body, with the warning.
TEST(PlateSign, TheMotReaderReversesAPlatesForceOnThePlate) {
  std::string text =
      "grf.mot\nendheader\ntime\tground_force_vx\tground_force_vy\t"
      "ground_force_px\tground_force_py\n";
  constexpr int kRows = 30;
  for (int i = 0; i < kRows; ++i)
    text += std::to_string(0.01 * i) + "\t" + std::to_string(-0.1 * stance_n(i, kRows)) + "\t" +
            std::to_string(-stance_n(i, kRows)) + "\t0.5\t0\n";
  const auto g = og::api::parse_grf_mot(text);
  ASSERT_EQ(g.plates.size(), 1u);
  for (int i = 0; i < kRows; ++i) {
    EXPECT_NEAR(g.plates[0].fy_n[i], stance_n(i, kRows), 1e-3) << i;
    EXPECT_NEAR(g.plates[0].fx_n[i], 0.1 * stance_n(i, kRows), 1e-3) << i;
  }
  EXPECT_TRUE(has_warning(g.warnings, "plate_force_reversed"));
}

// The C3D reader: a type-2 plate, Z up, walking toward +X, whose channels give the force on the
// body where they should give the force on the plate (every channel negated): read back as the
// force on the body, with the warning; the same plate as it should be has none.
og::test::C3dTrial plate_trial(double channel_sign) {
  og::test::C3dTrial t;
  t.rate_hz = 100;
  t.point_labels = {"RGT", "RHEE", "RTOE"};
  t.analog_labels = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  t.analog_units = {"N", "N", "N", "Nmm", "Nmm", "Nmm"};
  og::test::C3dPlate plate;
  plate.channels = {1, 2, 3, 4, 5, 6};
  plate.corners = {{{300, 200, 0}, {-300, 200, 0}, {-300, -200, 0}, {300, -200, 0}}};
  t.plates = {plate};
  constexpr int kFrames = 30;
  for (int i = 0; i < kFrames; ++i) {
    t.frames.push_back({std::array<double, 3>{0, 0, 900}, std::array<double, 3>{-60, 0, 50},
                        std::array<double, 3>{140, 0, 30}});
    auto ch = og::test::plate_channels({0.1 * stance_n(i, kFrames), 0, stance_n(i, kFrames)},
                                       {-50.0 + 3 * i, 10, 0}, plate);
    for (double& c : ch) c *= channel_sign;
    t.analogs.push_back(ch);
  }
  return t;
}

TEST(PlateSign, TheC3dReaderReversesAPlatesForceOnTheBody) {
  const std::string field = "grf.data_base64";
  for (const double sign : {1.0, -1.0}) {
    const auto f = og::api::read_c3d(og::test::c3d_file(plate_trial(sign)), field);
    const auto m = og::api::markers_from_c3d(f, field);
    ASSERT_EQ(m.axes.text(), "forward +X, up +Z");
    const auto g = og::api::plates_from_c3d(f, m.axes, field);
    ASSERT_EQ(g.plates.size(), 1u);
    for (std::size_t i = 0; i < g.plates[0].fy_n.size(); ++i) {
      EXPECT_NEAR(g.plates[0].fy_n[i], stance_n(static_cast<int>(i), 30), 1e-3) << i;
      EXPECT_NEAR(g.plates[0].fx_n[i], 0.1 * stance_n(static_cast<int>(i), 30), 1e-3) << i;
      EXPECT_NEAR(g.plates[0].cop_x_m[i], (-50.0 + 3 * i) / 1000, 1e-6) << i;
    }
    EXPECT_EQ(has_warning(g.warnings, "plate_force_reversed"), sign < 0) << sign;
  }
}

}  // namespace
