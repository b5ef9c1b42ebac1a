// Compiled with -mavx512f (CMakeLists.txt); core/sin_cos.cpp calls it only on a CPU with AVX-512F.
// One SLEEF call for all eight lanes, loaded under a mask and stored whole (the outputs have room
// for kMaxSinCos: a masked store would not forward to the caller's loads of single lanes), where
// the AVX path takes two calls of four and copies through padded arrays; SLEEF's AVX-512F and
// AVX2 sincos give the same bits (tests/unit/test_sin_cos.cpp).
#include <immintrin.h>
#include <sleef.h>

#include "sin_cos.hpp"

namespace og {

void sin_cos_avx512(const double* angle_rad, int n, double* sin_out, double* cos_out) {
  static_assert(kMaxSinCos == 8, "one AVX-512 vector of doubles");
  const __mmask8 lanes = static_cast<__mmask8>((1u << n) - 1u);
  const Sleef___m512d_2 r = Sleef_sincosd8_u10avx512f(_mm512_maskz_loadu_pd(lanes, angle_rad));
  _mm512_storeu_pd(sin_out, r.x);
  _mm512_storeu_pd(cos_out, r.y);
}

}  // namespace og
