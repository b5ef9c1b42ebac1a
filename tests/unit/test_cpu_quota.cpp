// The default compute threads from fake cgroup trees: v2's cpu.max, v1's cfs quota and period
// (under cpu/ or cpu,cpuacct/), no quota, and unreadable or malformed files.
#include <gtest/gtest.h>
#include <sched.h>

#include <filesystem>
#include <fstream>

#include "server/cpu_quota.hpp"

namespace fs = std::filesystem;
using og::server::cgroup_cpu_quota;
using og::server::default_compute_threads;

namespace {

class FakeCgroup : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("og_cgroup_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  void write(const std::string& rel, const std::string& text) {
    fs::create_directories((root_ / rel).parent_path());
    std::ofstream(root_ / rel) << text;
  }
  std::string root() const { return root_.string(); }
  fs::path root_;
};

int affinity_cpus() {
  cpu_set_t set;
  sched_getaffinity(0, sizeof set, &set);
  return CPU_COUNT(&set);
}

}  // namespace

TEST_F(FakeCgroup, V2QuotaRoundsUp) {
  write("cpu.max", "150000 100000\n");
  EXPECT_EQ(cgroup_cpu_quota(root()), 2);
  write("cpu.max", "200000 100000\n");
  EXPECT_EQ(cgroup_cpu_quota(root()), 2);
  write("cpu.max", "50000 100000\n");
  EXPECT_EQ(cgroup_cpu_quota(root()), 1);
  write("cpu.max", "1600000 100000\n");
  EXPECT_EQ(cgroup_cpu_quota(root()), 16);
}

TEST_F(FakeCgroup, V2WithoutQuota) {
  write("cpu.max", "max 100000\n");
  EXPECT_EQ(cgroup_cpu_quota(root()), std::nullopt);
  EXPECT_EQ(default_compute_threads(root()), affinity_cpus());
}

TEST_F(FakeCgroup, V1QuotaUnderCpuOrCpuCpuacct) {
  write("cpu/cpu.cfs_quota_us", "300000\n");
  write("cpu/cpu.cfs_period_us", "100000\n");
  EXPECT_EQ(cgroup_cpu_quota(root()), 3);
  fs::remove_all(root_ / "cpu");
  write("cpu,cpuacct/cpu.cfs_quota_us", "250000\n");
  write("cpu,cpuacct/cpu.cfs_period_us", "100000\n");
  EXPECT_EQ(cgroup_cpu_quota(root()), 3);
}

TEST_F(FakeCgroup, V1WithoutQuota) {
  write("cpu/cpu.cfs_quota_us", "-1\n");
  write("cpu/cpu.cfs_period_us", "100000\n");
  EXPECT_EQ(cgroup_cpu_quota(root()), std::nullopt);
}

TEST_F(FakeCgroup, NoFilesOrMalformed) {
  EXPECT_EQ(cgroup_cpu_quota(root()), std::nullopt);
  write("cpu.max", "lots 100000\n");
  EXPECT_EQ(cgroup_cpu_quota(root()), std::nullopt);
  write("cpu.max", "100000 0\n");
  EXPECT_EQ(cgroup_cpu_quota(root()), std::nullopt);
  EXPECT_EQ(default_compute_threads(root()), affinity_cpus());
}

TEST_F(FakeCgroup, DefaultThreadsFollowTheQuotaButNeverExceedTheCpus) {
  write("cpu.max", "100000 100000\n");
  EXPECT_EQ(default_compute_threads(root()), 1);
  write("cpu.max", "100000000 100000\n");  // 1000 CPUs allowed, fewer present
  EXPECT_EQ(default_compute_threads(root()), affinity_cpus());
}
