#pragma once
// The support policy against force plates (`orthogait validate`, "support"): every
// double-support criterion on every recording with force plates, per foot, both models.
#include <string>
#include <vector>

namespace og::api {

struct SupportFigure {
  std::string data_set;            // winter_a, winter1991, td_child
  std::string model;               // paper6, foot7
  std::string split;               // min_effort, smooth_transition, foot_contact
  std::string residual_reduction;  // none, cop_prior (core/cop_prior.hpp)
  std::string interval;  // double_support, single_support (each foot's own), stance, cycle
  // grf_r_fx ... grf_l_fy (BW RMS), ankle_r ... hip_l (N m/kg RMS), ankle_r_peak_ratio (model peak
  // plantarflexor moment over the measured one), max_rate_ankle/knee/hip (largest moment change
  // between neighbouring samples, N m/kg/s, model; measured_max_rate_* the lab's),
  // cop_off_foot_max (m beyond heel or toe where a foot carries more than 5 % BW).
  std::string quantity;
  double value = 0;
  std::string unit;
  int samples = 0;
};

std::vector<SupportFigure> support_validation(double cutoff_hz = 6.0);

}  // namespace og::api
