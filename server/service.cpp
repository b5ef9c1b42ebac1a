#include "service.hpp"

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>

#include "api/json_mapping.hpp"
#include "api/names.hpp"
#include "api/pipeline.hpp"
#include "compute_pool.hpp"
#include "job_store.hpp"
#include "metrics.hpp"
#include "server/embedded_openapi.hpp"

// After Eigen (through api/): httplib.h pulls in <resolv.h>, whose _res macro breaks Eigen.
#include <httplib.h>

namespace og::server {
namespace {

using nlohmann::json;

constexpr const char* kJson = "application/json";

void send_error(httplib::Response& res, int status, const std::string& code,
                const std::string& message, const std::string& field = "") {
  res.status = status;
  res.set_content(json{{"error", {{"code", code}, {"message", message}, {"field", field}}}}.dump(),
                  kJson);
}

void send_error(httplib::Response& res, const api::RequestError& e) {
  res.status = e.http_status;
  res.set_content(api::error_json(e).dump(), kJson);
}

// The request body as an analysis request, or an error response already written.
std::optional<api::AnalysisRequest> read_request(const httplib::Request& req,
                                                 httplib::Response& res) {
  const std::string type = req.get_header_value("Content-Type");
  if (type.rfind(kJson, 0) != 0) {
    send_error(res, 415, "unsupported_media_type",
               "send the request as Content-Type: application/json");
    return std::nullopt;
  }
  const json body = json::parse(req.body, nullptr, false);
  if (body.is_discarded()) {
    send_error(res, 400, "malformed_json", "the request body is not valid JSON");
    return std::nullopt;
  }
  try {
    return api::parse_request(body);
  } catch (const api::RequestError& e) {
    send_error(res, e);
    return std::nullopt;
  }
}

std::string route_of(const std::string& path) {
  static const std::regex job("^/api/v1/jobs/[^/]+$");
  if (std::regex_match(path, job)) return "/api/v1/jobs/{id}";
  for (const char* known : {"/api/v1/analyses", "/api/v1/jobs", "/api/v1/reference",
                            "/api/v1/openapi.json", "/healthz", "/readyz", "/metrics"})
    if (path == known) return known;
  return path.rfind("/api/", 0) == 0 ? "other_api" : "static";
}

bool token_matches(const std::string& given, const std::string& token) {
  if (given.size() != token.size()) return false;
  unsigned char diff = 0;  // constant time in the token's length
  for (std::size_t i = 0; i < token.size(); ++i) diff |= given[i] ^ token[i];
  return diff == 0;
}

std::string reason(int status) {
  switch (status) {
    case 404:
      return "no such resource";
    case 405:
      return "method not allowed on this resource";
    case 413:
      return "the request body is over the server's limit";
    case 414:
      return "the request URI is too long";
    case 431:
      return "the request headers are too large";
    default:
      return "HTTP error " + std::to_string(status);
  }
}

thread_local std::chrono::steady_clock::time_point t_request_start;
thread_local std::string t_request_id;

std::chrono::steady_clock::time_point deadline_after(double seconds) {
  return std::chrono::steady_clock::now() +
         std::chrono::duration_cast<std::chrono::steady_clock::duration>(
             std::chrono::duration<double>(seconds));
}

}  // namespace

int serve(const ServeOptions& o) {
  // SIGTERM/SIGINT go to one thread that stops the server gracefully.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  std::unique_ptr<httplib::Server> svr;
  if (!o.tls_cert.empty()) {
    auto ssl = std::make_unique<httplib::SSLServer>(o.tls_cert.c_str(), o.tls_key.c_str());
    if (!ssl->is_valid()) {
      std::cerr << "cannot load the TLS certificate or key\n";
      return 2;
    }
    svr = std::move(ssl);
  } else {
    svr = std::make_unique<httplib::Server>();
  }

  ComputePool pool(o.threads, o.max_queue);
  JobLimits job_limits;
  job_limits.keep_finished = std::chrono::seconds(o.job_ttl_s);
  job_limits.max_jobs = o.max_jobs;
  job_limits.deadline_s = o.job_deadline_s;
  job_limits.control.max_evaluations_cap = o.max_evaluations;
  JobStore jobs(pool, job_limits);
  Metrics metrics;
  std::atomic<bool> ready{true};
  std::atomic<unsigned long long> request_counter{0};

  const int http_threads = o.http_threads;
  svr->new_task_queue = [http_threads] { return new httplib::ThreadPool(http_threads); };
  svr->set_payload_max_length(o.max_body_bytes);

  svr->set_pre_routing_handler([&](const httplib::Request& req, httplib::Response& res) {
    t_request_start = std::chrono::steady_clock::now();
    const std::string given = req.get_header_value("X-Request-Id");
    static const std::regex safe("^[A-Za-z0-9._-]{1,64}$");
    if (std::regex_match(given, safe)) {
      t_request_id = given;
    } else {
      t_request_id = std::to_string(++request_counter);
      t_request_id.insert(t_request_id.begin(), 'r');
    }
    res.set_header("X-Request-Id", t_request_id);
    if (!o.api_token.empty() && req.path.rfind("/api/", 0) == 0 &&
        !token_matches(req.get_header_value("Authorization"), "Bearer " + o.api_token)) {
      res.set_header("WWW-Authenticate", "Bearer");
      send_error(res, 401, "unauthorized", "send Authorization: Bearer <token>");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  // Only request ids, routes, status and timings: never heights, masses or kinematics.
  svr->set_logger([&](const httplib::Request& req, const httplib::Response& res) {
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_request_start).count();
    const std::string route = route_of(req.path);
    metrics.observe_request(route, res.status, s);
    std::fprintf(stderr, "%s %s %s %d %.1fms\n", t_request_id.c_str(), req.method.c_str(),
                 route.c_str(), res.status, s * 1000);
  });
  svr->set_error_handler(
      httplib::Server::HandlerWithResponse([](const httplib::Request&, httplib::Response& res) {
        if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
        const int st = res.status;
        const std::string code = st == 404   ? "not_found"
                                 : st == 413 ? "payload_too_large"
                                 : st == 405 ? "method_not_allowed"
                                             : "http_" + std::to_string(st);
        send_error(res, st, code, reason(st));
        return httplib::Server::HandlerResponse::Handled;
      }));
  svr->set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
        send_error(res, 500, "internal_error", "the server failed on this request");
      });

  svr->Post("/api/v1/analyses", [&](const httplib::Request& req, httplib::Response& res) {
    auto request = read_request(req, res);
    if (!request) return;
    const std::string method = api::fit_method_name(request->options.fit.method);
    api::AnalysisControl control;
    control.deadline = deadline_after(o.deadline_s);
    control.max_evaluations_cap = o.max_evaluations;
    auto promise = std::make_shared<std::promise<std::pair<int, std::string>>>();
    auto result = promise->get_future();
    const bool queued = pool.submit([promise, control, r = std::move(*request)] {
      try {
        promise->set_value({200, api::to_json(api::analyze(r, control)).dump()});
      } catch (const api::RequestError& e) {
        promise->set_value({e.http_status, api::error_json(e).dump()});
      } catch (const std::exception&) {
        promise->set_value(
            {500,
             json{{"error",
                   {{"code", "internal_error"}, {"message", "the analysis failed"}, {"field", ""}}}}
                 .dump()});
      }
    });
    if (!queued) {
      res.set_header("Retry-After", "1");
      send_error(res, 503, "busy", "the compute queue is full; retry shortly");
      return;
    }
    auto [status, body] = result.get();
    if (status == 200) metrics.count_analysis(method);
    res.status = status;
    res.set_content(body, kJson);
  });

  svr->Post("/api/v1/jobs", [&](const httplib::Request& req, httplib::Response& res) {
    auto request = read_request(req, res);
    if (!request) return;
    const std::string method = api::fit_method_name(request->options.fit.method);
    const auto id = jobs.submit(std::move(*request));
    if (!id) {
      res.set_header("Retry-After", "5");
      send_error(res, 429, "too_many_jobs", "the job queue is full; retry later");
      return;
    }
    metrics.count_analysis(method);
    res.status = 202;
    res.set_header("Location", "/api/v1/jobs/" + *id);
    res.set_content(jobs.status(*id).value_or(json{{"id", *id}, {"status", "queued"}}).dump(),
                    kJson);
  });
  svr->Get(R"(/api/v1/jobs/([^/]+))", [&](const httplib::Request& req, httplib::Response& res) {
    const auto s = jobs.status(req.matches[1]);
    if (!s) return send_error(res, 404, "not_found", "no such job (finished jobs expire)");
    res.set_content(s->dump(), kJson);
  });
  svr->Delete(R"(/api/v1/jobs/([^/]+))", [&](const httplib::Request& req, httplib::Response& res) {
    if (!jobs.cancel(req.matches[1])) return send_error(res, 404, "not_found", "no such job");
    res.status = 202;
    res.set_content(jobs.status(req.matches[1]).value_or(json::object()).dump(), kJson);
  });
  const std::string reference = api::reference_json().dump();
  svr->Get("/api/v1/reference", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content(reference, kJson);
  });
  const std::string openapi(embedded::openapi_json());
  svr->Get("/api/v1/openapi.json", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content(openapi, kJson);
  });
  svr->Get("/healthz", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(R"({"status":"ok"})", kJson);
  });
  svr->Get("/readyz", [&](const httplib::Request&, httplib::Response& res) {
    const bool ok = ready && pool.queued() < o.max_queue;
    res.status = ok ? 200 : 503;
    res.set_content(json{{"status", ok ? "ready" : "not_ready"}}.dump(), kJson);
  });
  svr->Get("/metrics", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content(
        metrics.render({{"orthogait_compute_queued", static_cast<double>(pool.queued())},
                        {"orthogait_compute_running", static_cast<double>(pool.running())},
                        {"orthogait_jobs_running", static_cast<double>(jobs.running())}}),
        "text/plain; version=0.0.4");
  });
  if (!o.web_root.empty()) {
    if (!std::filesystem::is_directory(o.web_root)) {
      std::cerr << "--web-root: no directory '" << o.web_root << "'\n";
      return 2;
    }
    svr->set_mount_point("/", o.web_root);  // cpp-httplib refuses paths with ".."
  }

  const int port = o.port == 0 ? svr->bind_to_any_port(o.host)
                               : (svr->bind_to_port(o.host, o.port) ? o.port : -1);
  if (port < 0) {
    std::cerr << "cannot listen on " << o.host << ":" << o.port << "\n";
    return 1;
  }
  std::cout << "OrthoGait listening on " << (o.tls_cert.empty() ? "http" : "https") << "://"
            << o.host << ":" << port << "/" << std::endl;

  std::thread stopper([&] {
    int sig = 0;
    sigwait(&signals, &sig);
    ready = false;
    jobs.cancel_all();  // long jobs stop; synchronous analyses finish within their deadline
    svr->stop();
  });
  const bool ok = svr->listen_after_bind();
  if (ready) pthread_kill(stopper.native_handle(), SIGTERM);  // stopped for another reason
  stopper.join();
  std::cerr << "OrthoGait stopped\n";
  return ok || !ready ? 0 : 1;
}

}  // namespace og::server
