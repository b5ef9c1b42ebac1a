#pragma once
// The service's endpoints: each a plain function of an HttpRequest over the service's state.
#include <atomic>
#include <string>

#include "compute_pool.hpp"
#include "job_store.hpp"
#include "metrics.hpp"
#include "router.hpp"
#include "serve_options.hpp"

namespace og::server {

struct ServiceState {
  const ServeOptions& options;
  ComputePool& pool;
  JobStore& jobs;
  Metrics& metrics;
  const std::atomic<bool>& ready;
};

// Every endpoint of docs/service.md's table; the handlers keep references into state.
Router make_routes(ServiceState& state);

}  // namespace og::server
