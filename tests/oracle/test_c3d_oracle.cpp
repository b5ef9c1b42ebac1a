// Every C3D file the tests hold (tests/data/c3d, data/samples), read by OrthoGait's reader and by
// ezc3d: where ezc3d reads a file, ours reads it too, with the same frames, points and channels,
// every point within 1 mm, every analog value and plate force within 1 N and every loaded
// centre of pressure within 1 mm.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "c3d_oracle.hpp"

namespace {

std::vector<std::filesystem::path> c3d_files() {
  const std::filesystem::path root(ORTHOGAIT_SOURCE_DIR);
  std::vector<std::filesystem::path> out;
  for (const auto* dir : {"tests/data/c3d", "data/samples"})
    for (const auto& e : std::filesystem::recursive_directory_iterator(root / dir))
      if (e.path().extension() == ".c3d") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(C3dOracle, EveryFileTheTestsHoldReadsAsEzc3dReadsIt) {
  const auto files = c3d_files();
  ASSERT_GE(files.size(), 4u);  // the shipped real files and the sample
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const auto c = og::oracle::compare_with_ezc3d(path.string());
    std::printf("%s\n", c.json().c_str());
    if (!c.ezc3d_error.empty()) continue;  // nothing to compare against (ours must not crash)
    ASSERT_EQ(c.ours_error, "");
    EXPECT_EQ(c.layout_difference, "");
    EXPECT_EQ(c.validity_differences, 0u);
    EXPECT_LT(c.max_point_mm, 1.0);
    EXPECT_LT(c.max_analog, 1.0);
    if (c.ezc3d_plates_error.empty() && c.ezc3d_plates > 0) {
      // A plate ours refuses (FP_Type1's second, its CORNERS all zero) is named; the others
      // must agree.
      EXPECT_LT(c.plates_refused, c.plates) << c.plates_error;
      EXPECT_EQ(c.plates, c.ezc3d_plates);
      EXPECT_LT(c.max_force_n, 1.0);
      EXPECT_LT(c.max_cop_mm, 1.0);
    }
  }
}

}  // namespace
