#include "plate_sign.hpp"

#include <cmath>

namespace og::api {

bool reverse_if_downward(PlateSeries& p) {
  double vertical_sum_n = 0;
  for (double fy : p.fy_n)
    if (std::abs(fy) > kPlateLoadedN) vertical_sum_n += fy;
  if (vertical_sum_n >= 0) return false;
  for (auto* v : {&p.fx_n, &p.fy_n})
    for (double& x : *v) x = -x;
  return true;
}

}  // namespace og::api
