// The derived files in data/ are what tools/derive_winter_data.py makes from shared/data/winter,
// byte for byte (skipped where ../shared is not beside the project, as in a plain clone).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(DataRegeneration, ScriptReproducesCommittedFilesByteForByte) {
  const fs::path root = ORTHOGAIT_SOURCE_DIR;
  const fs::path winter = root / ".." / "shared" / "data" / "winter";
  if (!fs::exists(winter / "winter_A3_segment_kinematics.csv"))
    GTEST_SKIP() << "no ../shared/data/winter beside the project";
  if (std::system("python3 --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  const fs::path out = fs::temp_directory_path() / ("og_regen_" + std::to_string(::getpid()));
  fs::create_directories(out);
  const std::string cmd = "python3 '" + (root / "tools" / "derive_winter_data.py").string() +
                          "' '" + winter.string() + "' '" + out.string() + "' > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  int compared = 0;
  for (const auto& f : fs::directory_iterator(out)) {
    EXPECT_EQ(slurp(f.path()), slurp(root / "data" / f.path().filename()))
        << f.path().filename() << " differs from the committed copy";
    ++compared;
  }
  EXPECT_EQ(compared, 5);
  fs::remove_all(out);
}

TEST(DataRegeneration, ChildStrideReproducesTheCommittedFile) {
  const fs::path root = ORTHOGAIT_SOURCE_DIR;
  const fs::path src = root / ".." / "shared" / "data" / "td_child_predictcpgait";
  if (!fs::exists(src / "td_child_gait.csv"))
    GTEST_SKIP() << "no ../shared/data/td_child_predictcpgait beside the project";
  if (std::system("python3 --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  const fs::path out = fs::temp_directory_path() / ("og_child_" + std::to_string(::getpid()));
  const std::string cmd = "python3 '" + (root / "tools" / "derive_child_data.py").string() + "' '" +
                          src.string() + "' '" + out.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(slurp(out), slurp(root / "data" / "td_child_gait.csv"));
  fs::remove(out);
}

// data/samples/ (the clinic formats and the C3D trial) is what tools/make_samples.py makes from
// the shipped default gait, byte for byte: the samples need nothing beside the project.
TEST(DataRegeneration, SamplesReproduceByteForByte) {
  const fs::path root = ORTHOGAIT_SOURCE_DIR;
  if (std::system("python3 --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  const fs::path out = fs::temp_directory_path() / ("og_samples_" + std::to_string(::getpid()));
  const std::string cmd = "python3 '" + (root / "tools" / "make_samples.py").string() + "' '" +
                          (root / "data" / "winter_default_gait.csv").string() + "' '" +
                          out.string() + "' > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  int compared = 0;
  for (const auto& f : fs::directory_iterator(out)) {
    EXPECT_EQ(slurp(f.path()), slurp(root / "data" / "samples" / f.path().filename()))
        << f.path().filename() << " differs from the committed copy";
    ++compared;
  }
  // Every committed sample is one the script makes (no hand-made file among them).
  int committed = 0;
  for (const auto& f : fs::directory_iterator(root / "data" / "samples"))
    committed += f.is_regular_file() ? 1 : 0;
  EXPECT_EQ(compared, committed);
  EXPECT_GE(compared, 6);
  fs::remove_all(out);
}

}  // namespace
