// libFuzzer: the .trc marker reader and the marker set's kinematics.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "formats/marker_kinematics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    og::api::kinematics_from_markers(og::api::parse_trc(text));
  } catch (const og::api::RequestError&) {
  }
  return 0;
}
