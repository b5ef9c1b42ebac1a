#pragma once
// JSON -> AnalysisRequest (docs: the request): every field checked by name, type and range and
// turned into native SI types; the files in a request are read through formats/registry.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "analysis/types.hpp"

namespace og::api {

// Files given beside the JSON body, as bytes (the command line's binary files): a binary
// kinematics file stands for kinematics.data_base64, which the body then leaves out.
struct RequestFiles {
  std::optional<std::string> kinematics_bytes;
};

// Throws RequestError naming the offending field (unknown fields are errors too).
AnalysisRequest parse_request(const nlohmann::json& body, const RequestFiles& files = {});

}  // namespace og::api
