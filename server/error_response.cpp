#include "error_response.hpp"

#include <nlohmann/json.hpp>

#include "api/response_json.hpp"

namespace og::server {

int http_status_of(api::ErrorKind kind) {
  switch (kind) {
    case api::ErrorKind::kBadRequest:
      return 400;
    case api::ErrorKind::kUnprocessable:
      return 422;
    case api::ErrorKind::kTooLarge:
      return 413;
    case api::ErrorKind::kNotFound:
      return 404;
    case api::ErrorKind::kUnsupportedMediaType:
      return 415;
    case api::ErrorKind::kInternal:
      return 500;
  }
  return 500;
}

HttpResponse error_response(int status, const std::string& code, const std::string& message,
                            const std::string& field) {
  HttpResponse res = error_response(api::RequestError(code, field, message));
  res.status = status;
  return res;
}

HttpResponse error_response(const api::RequestError& error) {
  HttpResponse res;
  res.status = http_status_of(error.kind);
  res.body = api::error_json(error).dump();
  return res;
}

}  // namespace og::server
