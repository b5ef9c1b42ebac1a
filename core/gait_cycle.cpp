#include "gait_cycle.hpp"

namespace og {

std::string check_events(const GaitEvents& e) {
  if (!(e.stride_time_s > 0)) return "stride time must be positive";
  if (e.heel_strike_r_s != 0) return "the cycle must start at the right heel strike";
  if (!(e.toe_off_l_s > 0 && e.toe_off_l_s < e.heel_strike_l_s))
    return "left toe-off must come after the right heel strike and before the left heel strike";
  if (!(e.heel_strike_l_s < e.toe_off_r_s))
    return "right toe-off must come after the left heel strike";
  if (!(e.toe_off_r_s < e.stride_time_s))
    return "right toe-off must come before the end of the stride";
  return {};
}

std::array<Phase, 4> phases(const GaitEvents& e) {
  return {{{PhaseKind::kDoubleSupport, Side::kRight, 0.0, e.toe_off_l_s},
           {PhaseKind::kSingleSupport, Side::kRight, e.toe_off_l_s, e.heel_strike_l_s},
           {PhaseKind::kDoubleSupport, Side::kLeft, e.heel_strike_l_s, e.toe_off_r_s},
           {PhaseKind::kSingleSupport, Side::kLeft, e.toe_off_r_s, e.stride_time_s}}};
}

Phase phase_at(const std::array<Phase, 4>& ph, double t) {
  for (const auto& p : ph)
    if (t < p.end_s) return p;
  return ph.back();
}

}  // namespace og
