// libFuzzer: the request JSON mapping. Any bytes: valid requests map, invalid ones are a
// RequestError; nothing else may happen.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "api/request_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto body = nlohmann::json::parse(data, data + size, nullptr, false);
  if (body.is_discarded()) return 0;
  try {
    og::api::parse_request(body);
  } catch (const og::api::RequestError&) {
  }
  return 0;
}
