#include <stdexcept>

#include "job_store.hpp"
#include "memory_job_store.hpp"
#include "redis_job_store.hpp"

namespace og::server {

std::unique_ptr<JobStore> make_job_store(ComputePool& pool, const JobStoreOptions& o) {
  if (o.url == "memory") return std::make_unique<MemoryJobStore>(pool, o.limits);
  const auto address = parse_redis_url(o.url);
  if (!address)
    throw std::invalid_argument("--job-store: expected memory or redis://host:port[/db]");
  return std::make_unique<RedisJobStore>(pool, *address, o.limits, o.lease_s);
}

}  // namespace og::server
