// Compiled with -mavx (CMakeLists.txt); core/sin_cos.cpp calls it only on a CPU with AVX.
#include <immintrin.h>
#include <sleef.h>

#include "sin_cos.hpp"

namespace og {

void sin_cos_avx(const double* angle_rad, int n, double* sin_out, double* cos_out) {
  double a[kMaxSinCos] = {}, s[kMaxSinCos], c[kMaxSinCos];  // padded to whole lanes of four
  for (int i = 0; i < n; ++i) a[i] = angle_rad[i];
  for (int i = 0; i < n; i += 4) {
    const Sleef___m256d_2 r = Sleef_sincosd4_u10(_mm256_loadu_pd(a + i));
    _mm256_storeu_pd(s + i, r.x);
    _mm256_storeu_pd(c + i, r.y);
  }
  for (int i = 0; i < n; ++i) sin_out[i] = s[i], cos_out[i] = c[i];
}

}  // namespace og
