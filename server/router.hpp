#pragma once
// Which handler answers a method on a path. A known path asked with a method it does not take gets
// 405 with Allow; OPTIONS on a known path gets 204 with Allow (the CORS middleware adds its headers
// to that answer for a preflight); an unknown path gets 404.
#include <functional>
#include <string>
#include <vector>

#include "http_message.hpp"

namespace og::server {

using Handler = std::function<HttpResponse(const HttpRequest&)>;

class Router {
 public:
  // route: the path template ("/api/v1/jobs/{id}"), which logs and metrics name it by. A "{...}"
  // segment matches any one non-empty segment, and becomes one of HttpRequest::path_params; every
  // other segment matches itself.
  void add(const std::string& method, const std::string& route, Handler handler);

  HttpResponse dispatch(HttpRequest request) const;
  // The route template of a path, "other_api" for an unknown /api/ path, otherwise "static".
  std::string route_of(const std::string& path) const;
  // The Allow header value of a known path ("GET, HEAD, OPTIONS"); "" for an unknown one.
  std::string allowed_methods(const std::string& path) const;

 private:
  struct Entry {
    std::string method, route;
    std::vector<std::string> segments;  // the route's, "/"-separated
    Handler handler;
  };
  // Whether `path` matches the entry; its parameter segments appended to params if given.
  static bool matches(const Entry& e, const std::string& path, std::vector<std::string>* params);
  std::vector<Entry> entries_;
};

}  // namespace og::server
