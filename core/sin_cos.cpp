#include "sin_cos.hpp"

#include <emmintrin.h>
#include <sleef.h>

namespace og {

void sin_cos_sse2(const double* angle_rad, int n, double* sin_out, double* cos_out) {
  sin_cos_by_lanes<2>(angle_rad, n, sin_out, cos_out, [](const double* a, double* s, double* c) {
    const Sleef___m128d_2 r = Sleef_sincosd2_u10(_mm_loadu_pd(a));
    _mm_storeu_pd(s, r.x);
    _mm_storeu_pd(c, r.y);
  });
}

bool cpu_has_avx() {
  static const bool avx = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx") != 0;
  }();
  return avx;
}

void sin_cos(const double* angle_rad, int n, double* sin_out, double* cos_out) {
  (cpu_has_avx() ? sin_cos_avx : sin_cos_sse2)(angle_rad, n, sin_out, cos_out);
}

}  // namespace og
