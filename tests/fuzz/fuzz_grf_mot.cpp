// libFuzzer: the OpenSim external-loads (force-plate) reader.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "formats/grf_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    og::api::parse_grf_mot(text);
  } catch (const og::api::RequestError&) {
  }
  return 0;
}
