#include "sin_cos.hpp"

#include <emmintrin.h>
#include <sleef.h>

namespace og {

// In core/sin_cos_avx.cpp, the one file compiled for AVX; called only where the CPU has it.
void sin_cos_avx(const double* angle_rad, int n, double* sin_out, double* cos_out);

namespace {

void sin_cos_sse2(const double* angle_rad, int n, double* sin_out, double* cos_out) {
  double a[kMaxSinCos] = {}, s[kMaxSinCos], c[kMaxSinCos];
  for (int i = 0; i < n; ++i) a[i] = angle_rad[i];
  for (int i = 0; i < n; i += 2) {
    const Sleef___m128d_2 r = Sleef_sincosd2_u10(_mm_loadu_pd(a + i));
    _mm_storeu_pd(s + i, r.x);
    _mm_storeu_pd(c + i, r.y);
  }
  for (int i = 0; i < n; ++i) sin_out[i] = s[i], cos_out[i] = c[i];
}

const bool kHasAvx = __builtin_cpu_supports("avx");

}  // namespace

void sin_cos(const double* angle_rad, int n, double* sin_out, double* cos_out) {
  (kHasAvx ? sin_cos_avx : sin_cos_sse2)(angle_rad, n, sin_out, cos_out);
}

}  // namespace og
