#include "routes.hpp"

#include <chrono>
#include <future>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <variant>

#include "api/csv_export.hpp"
#include "api/json_mapping.hpp"
#include "api/names.hpp"
#include "api/pipeline.hpp"
#include "api/sto_export.hpp"
#include "error_response.hpp"
#include "server/embedded_openapi.hpp"

namespace og::server {
namespace {

using nlohmann::json;

constexpr const char* kJson = "application/json";

HttpResponse json_response(int status, std::string body) {
  HttpResponse res;
  res.status = status;
  res.body = std::move(body);
  return res;
}

// The request body as an analysis request, or the error response to send instead.
std::variant<api::AnalysisRequest, HttpResponse> read_analysis_request(const HttpRequest& req) {
  if (req.header("Content-Type").rfind(kJson, 0) != 0)
    return error_response(415, "unsupported_media_type",
                          "send the request as Content-Type: application/json");
  const json body = json::parse(req.body, nullptr, false);
  if (body.is_discarded())
    return error_response(400, "malformed_json", "the request body is not valid JSON");
  try {
    return api::parse_request(body);
  } catch (const api::RequestError& e) {
    return error_response(e);
  }
}

std::chrono::steady_clock::time_point deadline_after(double seconds) {
  return std::chrono::steady_clock::now() +
         std::chrono::duration_cast<std::chrono::steady_clock::duration>(
             std::chrono::duration<double>(seconds));
}

// How a finished analysis is sent: the response JSON, or a file a lab compares (api/*_export).
using Render = HttpResponse (*)(const api::AnalysisResult&);

HttpResponse as_json(const api::AnalysisResult& r) {
  return json_response(200, api::to_json(r).dump());
}

template <std::string (*Export)(const api::AnalysisResult&)>
HttpResponse as_text(const api::AnalysisResult& r) {
  HttpResponse res = json_response(200, Export(r));
  res.content_type =
      Export == &api::result_csv ? "text/csv; charset=utf-8" : "text/plain; charset=utf-8";
  return res;
}

// The analysis on a compute thread; this HTTP thread waits for it.
HttpResponse analyze_on_pool(ServiceState& s, api::AnalysisRequest request,
                             Render render = as_json) {
  api::AnalysisControl control;
  control.deadline = deadline_after(s.options.deadline_s);
  control.max_evaluations_cap = s.options.max_evaluations;
  auto promise = std::make_shared<std::promise<HttpResponse>>();
  auto result = promise->get_future();
  const bool queued = s.pool.submit([promise, control, render, r = std::move(request)] {
    try {
      promise->set_value(render(api::analyze(r, control)));
    } catch (const api::RequestError& e) {
      promise->set_value(error_response(e));
    } catch (const std::exception&) {
      promise->set_value(error_response(500, "internal_error", "the analysis failed"));
    }
  });
  if (!queued) {
    HttpResponse busy = error_response(503, "busy", "the compute queue is full; retry shortly");
    busy.headers.emplace("Retry-After", "1");
    return busy;
  }
  return result.get();
}

// POST /api/v1/analyses answers JSON, or the CSV export for "Accept: text/csv"; the .sto and
// .csv siblings answer their file whatever the Accept header says.
HttpResponse post_analysis_rendered(ServiceState& s, const HttpRequest& req, Render render) {
  auto parsed = read_analysis_request(req);
  if (auto* error = std::get_if<HttpResponse>(&parsed)) return std::move(*error);
  auto& request = std::get<api::AnalysisRequest>(parsed);
  const std::string method = api::fit_method_name(request.options.fit.method);
  if (render == as_json && req.header("Accept").rfind("text/csv", 0) == 0)
    render = as_text<api::result_csv>;
  HttpResponse res = analyze_on_pool(s, std::move(request), render);
  if (res.status == 200) s.metrics.count_analysis(method);
  return res;
}

HttpResponse post_analysis(ServiceState& s, const HttpRequest& req) {
  return post_analysis_rendered(s, req, as_json);
}
HttpResponse post_analysis_csv(ServiceState& s, const HttpRequest& req) {
  return post_analysis_rendered(s, req, as_text<api::result_csv>);
}
HttpResponse post_inverse_dynamics_sto(ServiceState& s, const HttpRequest& req) {
  return post_analysis_rendered(s, req, as_text<api::inverse_dynamics_sto>);
}
HttpResponse post_external_loads_sto(ServiceState& s, const HttpRequest& req) {
  return post_analysis_rendered(s, req, as_text<api::external_loads_sto>);
}

HttpResponse post_job(ServiceState& s, const HttpRequest& req) {
  auto parsed = read_analysis_request(req);
  if (auto* error = std::get_if<HttpResponse>(&parsed)) return std::move(*error);
  auto& request = std::get<api::AnalysisRequest>(parsed);
  const std::string method = api::fit_method_name(request.options.fit.method);
  const auto id = s.jobs.submit(std::move(request));
  if (!id) {
    HttpResponse full = error_response(429, "too_many_jobs", "the job queue is full; retry later");
    full.headers.emplace("Retry-After", "5");
    return full;
  }
  s.metrics.count_analysis(method);
  HttpResponse res = json_response(
      202, s.jobs.status(*id).value_or(json{{"id", *id}, {"status", "queued"}}).dump());
  res.headers.emplace("Location", "/api/v1/jobs/" + *id);
  return res;
}

HttpResponse get_job(ServiceState& s, const HttpRequest& req) {
  const auto status = s.jobs.status(req.path_params.at(0));
  if (!status) return error_response(404, "not_found", "no such job (finished jobs expire)");
  return json_response(200, status->dump());
}

HttpResponse delete_job(ServiceState& s, const HttpRequest& req) {
  const std::string& id = req.path_params.at(0);
  if (!s.jobs.cancel(id)) return error_response(404, "not_found", "no such job");
  return json_response(202, s.jobs.status(id).value_or(json::object()).dump());
}

HttpResponse get_ready(ServiceState& s) {
  const bool ok = s.ready && s.pool.queued() < s.options.max_queue && s.jobs.reachable();
  return json_response(ok ? 200 : 503, json{{"status", ok ? "ready" : "not_ready"}}.dump());
}

HttpResponse get_metrics(ServiceState& s) {
  HttpResponse res = json_response(
      200, s.metrics.render({{"orthogait_compute_threads", static_cast<double>(s.pool.threads())},
                             {"orthogait_compute_queued", static_cast<double>(s.pool.queued())},
                             {"orthogait_compute_running", static_cast<double>(s.pool.running())},
                             {"orthogait_jobs_running", static_cast<double>(s.jobs.running())}}));
  res.content_type = "text/plain; version=0.0.4";
  return res;
}

// The job endpoints answer 503 while a shared job store cannot be reached, as for a full queue:
// the client retries, and readiness takes the replica out of rotation meanwhile.
HttpResponse with_job_store(ServiceState& s, const HttpRequest& req,
                            HttpResponse (*f)(ServiceState&, const HttpRequest&)) {
  try {
    return f(s, req);
  } catch (const JobStoreUnavailable&) {
    HttpResponse res =
        error_response(503, "job_store_unavailable", "the job store cannot be reached; retry");
    res.headers.emplace("Retry-After", "1");
    return res;
  }
}

// A handler that always answers the same JSON document.
Handler constant(std::string body) {
  return [body = std::move(body)](const HttpRequest&) { return json_response(200, body); };
}

}  // namespace

Router make_routes(ServiceState& s) {
  Router r;
  const auto with_state = [&s](HttpResponse (*f)(ServiceState&, const HttpRequest&)) {
    return [&s, f](const HttpRequest& req) { return f(s, req); };
  };
  r.add("POST", "/api/v1/analyses", "/api/v1/analyses", with_state(post_analysis));
  r.add("POST", "/api/v1/analyses/result.csv", "/api/v1/analyses/result\\.csv",
        with_state(post_analysis_csv));
  r.add("POST", "/api/v1/analyses/inverse_dynamics.sto", "/api/v1/analyses/inverse_dynamics\\.sto",
        with_state(post_inverse_dynamics_sto));
  r.add("POST", "/api/v1/analyses/external_loads.sto", "/api/v1/analyses/external_loads\\.sto",
        with_state(post_external_loads_sto));
  const auto with_jobs = [&s](HttpResponse (*f)(ServiceState&, const HttpRequest&)) {
    return [&s, f](const HttpRequest& req) { return with_job_store(s, req, f); };
  };
  r.add("POST", "/api/v1/jobs", "/api/v1/jobs", with_jobs(post_job));
  r.add("GET", "/api/v1/jobs/{id}", "/api/v1/jobs/([^/]+)", with_jobs(get_job));
  r.add("DELETE", "/api/v1/jobs/{id}", "/api/v1/jobs/([^/]+)", with_jobs(delete_job));
  r.add("GET", "/api/v1/reference", "/api/v1/reference", constant(api::reference_json().dump()));
  r.add("GET", "/api/v1/openapi.json", "/api/v1/openapi.json",
        constant(std::string(embedded::openapi_json())));
  r.add("GET", "/healthz", "/healthz", constant(R"({"status":"ok"})"));
  r.add("GET", "/readyz", "/readyz", [&s](const HttpRequest&) { return get_ready(s); });
  r.add("GET", "/metrics", "/metrics", [&s](const HttpRequest&) { return get_metrics(s); });
  return r;
}

}  // namespace og::server
