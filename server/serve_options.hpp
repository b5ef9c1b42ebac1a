#pragma once
// `orthogait serve` flags.
#include <optional>
#include <string>
#include <vector>

#include "log.hpp"

namespace og::server {

struct ServeOptions {
  std::string host = "127.0.0.1";  // loopback unless told otherwise
  int port = 8080;                 // 0: any free port (printed)
  int threads = 0;                 // compute threads (analyses, jobs); 0: the cgroup CPU quota
  int http_threads = 16;           // connection threads (they mostly wait on compute)
  std::size_t max_queue = 8;       // analyses waiting for a compute thread before 503
  std::string web_root;            // static files ("" = none)
  std::size_t max_body_bytes = 4 << 20;
  std::string api_token;  // from --api-token-file; empty = no auth
  std::string tls_cert, tls_key;
  double deadline_s = 30;                 // wall-clock budget of a synchronous analysis's fit
  double job_deadline_s = 600;            // the same for a job
  long max_evaluations = 2000000;         // evaluation cap of any fit
  int job_ttl_s = 600;                    // finished jobs are kept this long
  std::size_t max_jobs = 100;             // and at most this many jobs at once
  std::vector<std::string> cors_origins;  // --cors-origin, repeatable; none = no CORS headers
  std::string job_store = "memory";       // or redis://host:port[/db], shared by replicas
  double job_lease_s = 10;  // a Redis job's lease: a dead replica's job fails after it
  LogFormat log_format = LogFormat::kAuto;  // start-up lines in words on a terminal, else JSON
};

// Parses argv[first..]; returns an error message, or nothing on success.
std::optional<std::string> parse_serve_options(const std::vector<std::string>& args,
                                               ServeOptions& out);
std::string serve_usage();

}  // namespace og::server
