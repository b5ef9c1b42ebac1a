#include "plate_contacts.hpp"

namespace og::api {

bool within_swing(const GaitEvents& e, Side side, double from_s, double to_s) {
  const double T = e.stride_time_s;
  for (int k = -1; k <= 1; ++k) {  // the stride before, this one and the next
    const double off = (side == Side::kRight ? e.toe_off_r_s : e.toe_off_l_s) + k * T;
    const double strike = (side == Side::kRight ? T : e.heel_strike_l_s) + k * T;
    if (from_s > off && to_s < strike) return true;
  }
  return false;
}

bool shorter_than_a_stance(const std::vector<double>& time_s, std::size_t first, std::size_t last) {
  const bool cut = first == 0 || last + 1 == time_s.size();
  return !cut && time_s[last] - time_s[first] < kShortestStanceS;
}

}  // namespace og::api
