#pragma once
// How many compute threads this process should run when no --threads flag says: the CPUs that
// its cgroup's quota allows (a container's CPU limit), otherwise the CPUs it may run on. A
// container limited to 2 CPUs on a 64-core node otherwise starts 64 threads that the kernel then
// throttles, which makes every analysis slower.
#include <optional>
#include <string>

namespace og::server {

// The quota in CPUs, rounded up, from cgroup v2 (ROOT/cpu.max: "max 100000" or "200000 100000")
// or, failing that, v1 (ROOT/cpu/cpu.cfs_quota_us and cpu.cfs_period_us, or under cpu,cpuacct/);
// nullopt when there is no quota or no file to read.
std::optional<int> cgroup_cpu_quota(const std::string& cgroup_root = "/sys/fs/cgroup");

// The default thread count: the quota, never more than the CPUs of this process's affinity mask,
// at least 1.
int default_compute_threads(const std::string& cgroup_root = "/sys/fs/cgroup");

}  // namespace og::server
