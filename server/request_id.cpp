#include <algorithm>

#include "middlewares.hpp"
#include "random_id.hpp"

namespace og::server {
namespace {

// 1 to 64 characters of A-Z, a-z, 0-9, '.', '_', '-': safe to log and to echo in a header.
bool is_safe_id(const std::string& id) {
  const auto safe = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '_' || c == '-';
  };
  return !id.empty() && id.size() <= 64 && std::all_of(id.begin(), id.end(), safe);
}

}  // namespace

std::string request_id_for(const HttpRequest& request) {
  const std::string given = request.header("X-Request-Id");
  return is_safe_id(given) ? given : random_hex_id();
}

}  // namespace og::server
