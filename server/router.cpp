#include "router.hpp"

#include "error_response.hpp"

namespace og::server {
namespace {

std::vector<std::string> segments_of(const std::string& path) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = path.find('/', start);
    out.push_back(path.substr(start, slash - start));
    if (slash == std::string::npos) return out;
    start = slash + 1;
  }
}

bool is_parameter(const std::string& segment) {
  return segment.size() > 2 && segment.front() == '{' && segment.back() == '}';
}

}  // namespace

void Router::add(const std::string& method, const std::string& route, Handler handler) {
  entries_.push_back({method, route, segments_of(route), std::move(handler)});
}

bool Router::matches(const Entry& e, const std::string& path, std::vector<std::string>* params) {
  const std::vector<std::string> given = segments_of(path);
  if (given.size() != e.segments.size()) return false;
  std::vector<std::string> found;
  for (std::size_t i = 0; i < given.size(); ++i) {
    if (is_parameter(e.segments[i])) {
      if (given[i].empty()) return false;
      found.push_back(given[i]);
    } else if (given[i] != e.segments[i]) {
      return false;
    }
  }
  if (params) params->insert(params->end(), found.begin(), found.end());
  return true;
}

std::string Router::route_of(const std::string& path) const {
  for (const auto& e : entries_)
    if (matches(e, path, nullptr)) return e.route;
  return path.rfind("/api/", 0) == 0 ? "other_api" : "static";
}

std::string Router::allowed_methods(const std::string& path) const {
  std::string allow;
  for (const auto& e : entries_) {
    if (!matches(e, path, nullptr)) continue;
    allow += (allow.empty() ? "" : ", ") + e.method;
    if (e.method == "GET") allow += ", HEAD";  // cpp-httplib answers HEAD from the GET handler
  }
  return allow.empty() ? allow : allow + ", OPTIONS";
}

HttpResponse Router::dispatch(HttpRequest request) const {
  // HEAD runs the GET handler; the adapter sends its headers without the body.
  const std::string method = request.method == "HEAD" ? "GET" : request.method;
  for (const auto& e : entries_) {
    if (e.method != method || !matches(e, request.path, &request.path_params)) continue;
    return e.handler(request);
  }
  const std::string allow = allowed_methods(request.path);
  if (allow.empty()) return error_response(404, "not_found", "no such resource");
  HttpResponse res;
  if (request.method == "OPTIONS") {
    res.status = 200;  // not 204: cpp-httplib sends Content-Length, which 204 must not carry
    res.content_type.clear();
  } else {
    res = error_response(
        405, "method_not_allowed",
        request.method + " is not allowed on " + route_of(request.path) + "; allowed: " + allow);
  }
  res.headers.emplace("Allow", allow);
  return res;
}

}  // namespace og::server
