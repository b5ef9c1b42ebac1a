#pragma once
// Why tools/derive_c3d_stride keeps a leg of a C3D trial out of the corpus: the response flags it.
// fy_off_body_weight names the foot whose plate does not carry its single support (the foot partly
// off the plate: neither our bottom-up nor the lab's own moments have its whole load there);
// lab_moment_rough names a joint of that leg whose lab moment swings frame to frame (a lab
// reference the kinematics cannot follow; it does not apply when our bottom-up is the reference).
#include <string>
#include <vector>

#include "analysis/types.hpp"

namespace og::tools {

// The first flag's code for that leg, empty when it is kept.
inline std::string leg_left_out_for(const std::vector<api::Warning>& warnings, Side side,
                                    bool lab_reference) {
  const std::string foot = side == Side::kRight ? "(right foot" : "(left foot";
  const std::string s = suffix(side);
  for (const api::Warning& w : warnings) {
    if (w.code == "fy_off_body_weight" && w.message.find(foot) != std::string::npos) return w.code;
    if (w.code != "lab_moment_rough" || !lab_reference) continue;
    for (const char* joint : {"ankle_", "knee_", "hip_"})
      if (w.message.find(joint + s + " ") != std::string::npos) return w.code;
  }
  return {};
}

}  // namespace og::tools
