#pragma once
// `orthogait validate`: the model against Winter's measured moments and GRF (Appendix A), for
// both presets and every double-support criterion, next to the data baseline (Winter's own A.3
// segment kinematics closing the top-down balance).
#include <string>
#include <vector>

#include "core/chain.hpp"
#include "core/gait_cycle.hpp"

namespace og::api {

struct ValidationFigure {
  std::string model;     // paper6, foot7, or "winter_a3_data" for the data baseline
  std::string method;    // bottom_up_measured_grf, kinematics_only_<criterion>, top_down_a3
  std::string interval;  // right_stance, right_swing, right_single_support, double_support
  std::string quantity;  // ankle_r, knee_r, hip_r (N m/kg RMS) or grf_r_fx / grf_r_fy (BW RMS)
  double rms = 0;
  std::string unit;
  int samples = 0;
};

std::vector<ValidationFigure> validate(double cutoff_hz = 6.0);

// The right leg's moment residuals (model - Winter's measured, N m/kg; ankle, knee, hip) at
// Winter's frames over his stride, for one preset: kinematics only (the analysis's default
// support policy and residual reduction) and bottom-up from his force plate (NaN where his foot is
// off the plate).
struct MomentResiduals {
  std::vector<double> time_s;
  GaitEvents events;
  std::array<std::vector<double>, 3> kinematics_only, bottom_up;
};
MomentResiduals moment_residuals(Preset preset, double cutoff_hz = 6.0);

}  // namespace og::api
