#pragma once
// JSON -> AnalysisRequest (docs: the request): every field checked by name, type and range and
// turned into native SI types; the files in a request are read by formats/.
#include <nlohmann/json.hpp>

#include "analysis/types.hpp"

namespace og::api {

// Throws RequestError naming the offending field (unknown fields are errors too).
AnalysisRequest parse_request(const nlohmann::json& body);

}  // namespace og::api
