#include "sin_cos.hpp"

#include <cmath>

namespace og {

void sin_cos_scalar(const double* angle_rad, int n, double* sin_out, double* cos_out) {
  for (int i = 0; i < n; ++i)
    sin_out[i] = std::sin(angle_rad[i]), cos_out[i] = std::cos(angle_rad[i]);
}

bool cpu_has_avx() {
  static const bool avx = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx") != 0;
  }();
  return avx;
}

bool cpu_has_avx512f() {
  static const bool avx512f = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") != 0;
  }();
  return avx512f;
}

void sin_cos(const double* angle_rad, int n, double* sin_out, double* cos_out) {
  using Batch = void (*)(const double*, int, double*, double*);
  static const Batch batch = cpu_has_avx512f() ? sin_cos_avx512
                             : cpu_has_avx()   ? sin_cos_avx
                                               : sin_cos_scalar;
  batch(angle_rad, n, sin_out, cos_out);
}

}  // namespace og
