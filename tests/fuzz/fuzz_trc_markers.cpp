// libFuzzer: the .trc marker reader and the marker set's kinematics, as the request reads a .trc
// (the registry's reader: the trochanter sets, and the clinical sets' joint centres).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "formats/registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  static const og::api::FileFormat* trc = og::api::find_format("trc");
  og::api::KinematicsReadOptions options;
  options.field = "kinematics.text";
  try {
    og::api::read_kinematics(*trc, text, options);
  } catch (const og::api::RequestError&) {
  }
  return 0;
}
