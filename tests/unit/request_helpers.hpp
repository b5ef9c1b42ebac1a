#pragma once
// A request as JSON through parsing and the analysis, and the error it gets (tests only).
#include <string>

#include "api/json_mapping.hpp"
#include "api/pipeline.hpp"

namespace og::test {

inline og::api::AnalysisResult analysed(const nlohmann::json& req) {
  return og::api::analyze(og::api::parse_request(req));
}

// The RequestError of parsing or analysing; code "accepted" when there was none.
inline og::api::RequestError error_of(const nlohmann::json& req) {
  try {
    analysed(req);
  } catch (const og::api::RequestError& e) {
    return e;
  }
  return og::api::RequestError("accepted", "<accepted>", "");
}

}  // namespace og::test
