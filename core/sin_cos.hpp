#pragma once
// Sines and cosines of a link chain's angles in one call. Half of one EOM evaluation went to
// scalar sin/cos (glibc's sincos, ~10 ns a pair); SLEEF's vectorised sincos (1.0-ULP accuracy,
// as glibc's) does four at once with AVX, where the CPU has it, and two at once with SSE2, which
// every x86-64 CPU has.
namespace og {

constexpr int kMaxSinCos = 8;

// sin_out[i] = sin(angle_rad[i]), cos_out[i] = cos(angle_rad[i]) for i < n; n <= kMaxSinCos.
void sin_cos(const double* angle_rad, int n, double* sin_out, double* cos_out);

// The two ways sin_cos takes, for tests: SSE2 (two lanes) and AVX (four; core/sin_cos_avx.cpp,
// the one file compiled for AVX: call it only where cpu_has_avx()).
void sin_cos_sse2(const double* angle_rad, int n, double* sin_out, double* cos_out);
void sin_cos_avx(const double* angle_rad, int n, double* sin_out, double* cos_out);
bool cpu_has_avx();

// sin_cos through a kernel that takes `lanes` angles at a time (padded with zeros to a whole
// number of lanes): kernel(angles, sines, cosines).
template <int lanes, class Kernel>
void sin_cos_by_lanes(const double* angle_rad, int n, double* sin_out, double* cos_out,
                      Kernel kernel) {
  static_assert(kMaxSinCos % lanes == 0);
  double a[kMaxSinCos] = {}, s[kMaxSinCos], c[kMaxSinCos];
  for (int i = 0; i < n; ++i) a[i] = angle_rad[i];
  for (int i = 0; i < n; i += lanes) kernel(a + i, s + i, c + i);
  for (int i = 0; i < n; ++i) sin_out[i] = s[i], cos_out[i] = c[i];
}

}  // namespace og
