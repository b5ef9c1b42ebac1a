#pragma once
// A request as JSON through parsing and the analysis, the error it gets, and the shipped sample
// files (tests only).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "analysis/default_gait.hpp"
#include "analysis/pipeline.hpp"
#include "api/request_json.hpp"
#include "formats/base64.hpp"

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

// The shipped samples hold the default gait twice; the second stride is its own samples: that
// stride's events in the files' clock.
inline nlohmann::json second_stride_events() {
  const auto& e = og::api::default_gait().events;
  const double T = e.stride_time_s;
  return {{"heel_strike_r_s", T},
          {"toe_off_l_s", T + e.toe_off_l_s},
          {"heel_strike_l_s", T + e.heel_strike_l_s},
          {"toe_off_r_s", T + e.toe_off_r_s},
          {"stride_time_s", T}};
}

// A file's bytes, text or binary.
inline std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// A shipped sample file (data/samples/), text or binary.
inline std::string sample(const char* name) {
  return file_bytes(std::filesystem::path(ORTHOGAIT_SOURCE_DIR) / "data" / "samples" / name);
}

// A real C3D trial the tests hold (tests/data/c3d/, with its provenance there).
inline std::string real_c3d(const char* name) {
  return file_bytes(std::filesystem::path(ORTHOGAIT_SOURCE_DIR) / "tests" / "data" / "c3d" / name);
}

// A binary file as base64 text (a C3D's kinematics.data_base64).
inline std::string base64(const std::string& bytes) { return og::api::encode_base64(bytes); }

}  // namespace og::test
