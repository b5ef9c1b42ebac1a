// Compiled with -mavx (CMakeLists.txt); core/sin_cos.cpp calls it only on a CPU with AVX.
#include <immintrin.h>
#include <sleef.h>

#include "sin_cos.hpp"

namespace og {

void sin_cos_avx(const double* angle_rad, int n, double* sin_out, double* cos_out) {
  sin_cos_by_lanes<4>(angle_rad, n, sin_out, cos_out, [](const double* a, double* s, double* c) {
    const Sleef___m256d_2 r = Sleef_sincosd4_u10(_mm256_loadu_pd(a));
    _mm256_storeu_pd(s, r.x);
    _mm256_storeu_pd(c, r.y);
  });
}

}  // namespace og
