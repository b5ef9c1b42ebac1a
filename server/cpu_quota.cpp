#include "cpu_quota.hpp"

#include <sched.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <thread>

namespace og::server {
namespace {

// ceil(quota / period) for a positive quota and period; nullopt otherwise (v1 writes -1 for none).
std::optional<int> cpus_of(long long quota, long long period) {
  if (quota <= 0 || period <= 0) return std::nullopt;
  return static_cast<int>((quota + period - 1) / period);
}

std::optional<long long> read_number(const std::string& path) {
  std::ifstream f(path);
  long long n = 0;
  if (f >> n) return n;
  return std::nullopt;
}

std::optional<int> cgroup_v2_quota(const std::string& root) {
  std::ifstream f(root + "/cpu.max");
  std::string quota;
  long long period = 0;
  if (!(f >> quota >> period) || quota == "max") return std::nullopt;
  try {
    return cpus_of(std::stoll(quota), period);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::optional<int> cgroup_v1_quota(const std::string& dir) {
  const auto quota = read_number(dir + "/cpu.cfs_quota_us");
  const auto period = read_number(dir + "/cpu.cfs_period_us");
  if (!quota || !period) return std::nullopt;
  return cpus_of(*quota, *period);
}

int affinity_cpus() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return CPU_COUNT(&set);
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace

std::optional<int> cgroup_cpu_quota(const std::string& root) {
  if (auto v2 = cgroup_v2_quota(root)) return v2;
  if (auto v1 = cgroup_v1_quota(root + "/cpu")) return v1;
  return cgroup_v1_quota(root + "/cpu,cpuacct");
}

int default_compute_threads(const std::string& root) {
  const int cpus = affinity_cpus();
  return std::max(1, std::min(cpus, cgroup_cpu_quota(root).value_or(cpus)));
}

}  // namespace og::server
