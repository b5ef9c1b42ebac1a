#pragma once
// The measured ground reactions of an analysis, per foot, on the stride's clock (0 = its right
// heel strike), built once: from the request's per-foot arrays (grf.right, grf.left) or by the
// plate reader (plate_grf.hpp) from a force-plate file. The plausibility checks and inverse
// dynamics (whose support the fit keeps) read the same readings, taken once at the analysis's
// sample times.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/support.hpp"
#include "types.hpp"

namespace og::api {

// One foot's measured series, and the request fields they came from (for errors and warnings).
struct MeasuredFoot {
  std::vector<double> time_s;  // increasing, on the stride's clock
  // One stride given on its own (the arrays): read across the stride's edges as the cycle wraps
  // around, between its last and first samples, as the stride's periodic kinematics are. Zero: a
  // series that covers the stride itself (the plate reader's).
  double wrap_period_s = 0;
  std::vector<double> fx_n, fy_n, cop_rel_ankle_x_m, cop_rel_ankle_y_m;  // NaN: not measured
  // The field a finding about each series names: grf.right.fx_n for the arrays; the file
  // (grf.text) or the mapping (grf.plate_to_foot) for a force-plate file's.
  std::string fx_field, fy_field, cop_field;
  // A force-plate file's: which plates the series came from, in words (empty for the arrays),
  // put before a finding's message; and what to check, after a refusal's.
  std::string origin, refusal_hint;
  // The plates the nearest-foot rule put under this foot (none given in grf.plate_to_foot): a
  // finding that would refuse them leaves them out instead (ImplausiblePlates).
  std::vector<std::string> nearest_plates;
};

// A finding that refuses plates no one mapped to a foot: analyze() then leaves them out (as a lab
// marks a plate strike invalid) and runs again, saying so, as long as another plate is left under
// a foot; a finding on every plate (millimetres for metres, a wrong subject.mass_kg) still
// refuses, and so does one on a plate the request mapped.
struct ImplausiblePlates : RequestError {
  std::vector<std::string> plates;
  ImplausiblePlates(std::vector<std::string> plates_, const RequestError& e)
      : RequestError(e), plates(std::move(plates_)) {}
};

struct MeasuredFeet {
  std::array<std::optional<MeasuredFoot>, 2> foot;  // [right, left]; absent: not measured

  bool any() const { return foot[0] || foot[1]; }
  // The plates' readings at t_s (linear between samples; outside a foot's series, across the
  // cycle's wrap where it has one, else nothing).
  MeasuredGrf at(double t_s) const;
  std::vector<MeasuredGrf> at(const std::vector<double>& times_s) const;
};

// The request's arrays (grf.right, grf.left, in percent of the cycle) on the stride's clock.
MeasuredFeet feet_from_arrays(const std::array<std::optional<GrfInput>, 2>& grf, double stride_s);

}  // namespace og::api
