#pragma once
// The one error envelope of every response, {"error": {"code", "message", "field"}}, and the only
// place where an api::ErrorKind becomes an HTTP status.
#include <string>

#include "analysis/types.hpp"
#include "http_message.hpp"

namespace og::server {

int http_status_of(api::ErrorKind kind);

HttpResponse error_response(int status, const std::string& code, const std::string& message,
                            const std::string& field = "");
HttpResponse error_response(const api::RequestError& error);

}  // namespace og::server
