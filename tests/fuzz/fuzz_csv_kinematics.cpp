// libFuzzer: the CSV kinematics reader.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "formats/kinematics_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    og::api::parse_kinematics_csv(text, 1.0);
  } catch (const og::api::RequestError&) {
  }
  return 0;
}
