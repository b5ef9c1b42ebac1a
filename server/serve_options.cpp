#include "serve_options.hpp"

#include <fstream>
#include <sstream>

#include "redis_job_store.hpp"

namespace og::server {
namespace {

// A whole flag value within [lo, hi] (std::stol or std::stod).
template <class T, class Parse>
bool to_number(const std::string& s, T lo, T hi, T& out, Parse parse) {
  try {
    std::size_t used = 0;
    out = parse(s, &used);
    return used == s.size() && out >= lo && out <= hi;
  } catch (const std::exception&) {
    return false;
  }
}

bool to_long(const std::string& s, long lo, long hi, long& out) {
  return to_number(s, lo, hi, out,
                   [](const std::string& v, std::size_t* n) { return std::stol(v, n); });
}

bool to_double(const std::string& s, double lo, double hi, double& out) {
  return to_number(s, lo, hi, out,
                   [](const std::string& v, std::size_t* n) { return std::stod(v, n); });
}

}  // namespace

std::string serve_usage() {
  return "usage: orthogait serve [--host 127.0.0.1] [--port 8080] [--threads N] [--http-threads "
         "16]\n"
         "         [--max-queue 8] [--web-root DIR] [--max-body-bytes 4194304]\n"
         "         [--api-token-file FILE] [--tls-cert FILE --tls-key FILE] [--deadline-s 30]\n"
         "         [--job-deadline-s 600] [--max-evaluations 2000000] [--job-ttl-s 600]\n"
         "         [--max-jobs 100] [--cors-origin https://clinic.example ...]\n"
         "         [--job-store memory|redis://host:port[/db]] [--job-lease-s 10]\n"
         "         [--log-format auto|json|text]  (auto: JSON lines, in words on a terminal)\n";
}

std::optional<std::string> parse_serve_options(const std::vector<std::string>& args,
                                               ServeOptions& o) {
  for (std::size_t i = 0; i < args.size(); i += 2) {
    const std::string& flag = args[i];
    if (i + 1 >= args.size()) return flag + " needs a value";
    const std::string& v = args[i + 1];
    long n = 0;
    double d = 0;
    const auto bad = [&] {
      return std::optional<std::string>(flag + ": invalid value '" + v + "'");
    };
    if (flag == "--host") {
      o.host = v;
    } else if (flag == "--port") {
      if (!to_long(v, 0, 65535, n)) return bad();
      o.port = static_cast<int>(n);
    } else if (flag == "--threads") {
      if (!to_long(v, 1, 256, n)) return bad();
      o.threads = static_cast<int>(n);
    } else if (flag == "--http-threads") {
      if (!to_long(v, 1, 1024, n)) return bad();
      o.http_threads = static_cast<int>(n);
    } else if (flag == "--max-queue") {
      if (!to_long(v, 0, 100000, n)) return bad();
      o.max_queue = static_cast<std::size_t>(n);
    } else if (flag == "--web-root") {
      o.web_root = v;
    } else if (flag == "--max-body-bytes") {
      if (!to_long(v, 1024, 1L << 30, n)) return bad();
      o.max_body_bytes = static_cast<std::size_t>(n);
    } else if (flag == "--api-token-file") {
      std::ifstream f(v);
      if (!f) return flag + ": cannot read '" + v + "'";
      std::getline(f, o.api_token);
      while (!o.api_token.empty() && (o.api_token.back() == '\r' || o.api_token.back() == ' '))
        o.api_token.pop_back();
      if (o.api_token.empty()) return flag + ": the file holds no token";
    } else if (flag == "--tls-cert") {
      o.tls_cert = v;
    } else if (flag == "--tls-key") {
      o.tls_key = v;
    } else if (flag == "--deadline-s") {
      if (!to_double(v, 0.01, 86400, d)) return bad();
      o.deadline_s = d;
    } else if (flag == "--job-deadline-s") {
      if (!to_double(v, 0.01, 86400, d)) return bad();
      o.job_deadline_s = d;
    } else if (flag == "--max-evaluations") {
      if (!to_long(v, 100, 100000000, n)) return bad();
      o.max_evaluations = n;
    } else if (flag == "--job-ttl-s") {
      if (!to_long(v, 1, 86400 * 7, n)) return bad();
      o.job_ttl_s = static_cast<int>(n);
    } else if (flag == "--cors-origin") {
      // An exact origin (scheme://host[:port]): browsers send it so, and "*" would open the API
      // to every site.
      if (v.find("://") == std::string::npos || v.back() == '/') return bad();
      o.cors_origins.push_back(v);
    } else if (flag == "--job-store") {
      if (v != "memory" && !parse_redis_url(v)) return bad();
      o.job_store = v;
    } else if (flag == "--job-lease-s") {
      if (!to_double(v, 0.2, 3600, d)) return bad();
      o.job_lease_s = d;
    } else if (flag == "--log-format") {
      if (!parse_log_format(v, o.log_format)) return bad();
    } else if (flag == "--max-jobs") {
      if (!to_long(v, 1, 100000, n)) return bad();
      o.max_jobs = static_cast<std::size_t>(n);
    } else {
      return "unknown flag " + flag;
    }
  }
  if (o.tls_cert.empty() != o.tls_key.empty()) return "--tls-cert and --tls-key go together";
  return std::nullopt;
}

}  // namespace og::server
