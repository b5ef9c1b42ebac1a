#pragma once
// The HTTP layer's own request and response: what handlers and middlewares see. No cpp-httplib
// here, so routes and middlewares are plain functions testable without a socket; only
// http_adapter.cpp translates to and from the library.
#include <algorithm>
#include <cctype>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace og::server {

// Header names compare case-insensitively (RFC 9110 5.1).
struct HeaderNameLess {
  bool operator()(const std::string& a, const std::string& b) const {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
      return std::tolower(static_cast<unsigned char>(x)) <
             std::tolower(static_cast<unsigned char>(y));
    });
  }
};
using Headers = std::multimap<std::string, std::string, HeaderNameLess>;

struct HttpRequest {
  std::string method, path;
  Headers headers;
  std::string_view body;                 // valid for the duration of the handler call
  std::vector<std::string> path_params;  // the route template's {...} segments, in order

  std::string header(const std::string& name) const {
    const auto it = headers.find(name);
    return it == headers.end() ? std::string() : it->second;
  }
};

struct HttpResponse {
  int status = 200;
  Headers headers;
  std::string body, content_type = "application/json";
};

}  // namespace og::server
