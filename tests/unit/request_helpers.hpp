#pragma once
// A request as JSON through parsing and the analysis, the error it gets, and the shipped sample
// files (tests only).
#include <filesystem>
#include <fstream>
#include <sstream>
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

// A shipped sample file (data/samples/) as text.
inline std::string sample(const char* name) {
  std::ifstream f(std::filesystem::path(ORTHOGAIT_SOURCE_DIR) / "data" / "samples" / name);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace og::test
