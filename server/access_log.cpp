#include <cmath>
#include <nlohmann/json.hpp>

#include "log.hpp"
#include "middlewares.hpp"

namespace og::server {

std::string access_log_line(const AccessRecord& r) {
  const nlohmann::json line = {{"time", utc_now_iso8601()},
                               {"level", "info"},
                               {"event", "request"},
                               {"request_id", r.request_id},
                               {"method", r.method},
                               {"route", r.route},
                               {"status", r.status},
                               {"duration_ms", std::round(r.duration_ms * 1000) / 1000},
                               {"request_bytes", r.request_bytes},
                               {"response_bytes", r.response_bytes}};
  // The method is the client's text: replace invalid UTF-8 rather than throw.
  return line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace og::server
