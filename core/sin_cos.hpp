#pragma once
// Sines and cosines of a link chain's angles in one call. Scalar sin/cos (glibc's sincos) was about
// half of one EOM evaluation (docs/performance.md); SLEEF's vectorised sincos (1.0-ULP accuracy,
// as glibc's) does four at once with AVX, where the CPU has it (x86-64 CPUs since 2011); without
// AVX the C library's, one at a time. With AVX-512F, SLEEF's eight-lane sincos: one call for a
// chain, the same bits as the AVX2 one's.
namespace og {

constexpr int kMaxSinCos = 8;  // a whole number of AVX lanes

// sin_out[i] = sin(angle_rad[i]), cos_out[i] = cos(angle_rad[i]) for i < n; n <= kMaxSinCos.
// sin_out and cos_out have room for kMaxSinCos values (the lanes from n on are scratch).
void sin_cos(const double* angle_rad, int n, double* sin_out, double* cos_out);

// The ways sin_cos takes, for tests: the C library's, SLEEF's with AVX (core/sin_cos_avx.cpp,
// compiled for AVX: call it only where cpu_has_avx()) and with AVX-512F (core/sin_cos_avx512.cpp,
// only where cpu_has_avx512f()).
void sin_cos_scalar(const double* angle_rad, int n, double* sin_out, double* cos_out);
void sin_cos_avx(const double* angle_rad, int n, double* sin_out, double* cos_out);
void sin_cos_avx512(const double* angle_rad, int n, double* sin_out, double* cos_out);
bool cpu_has_avx();
bool cpu_has_avx512f();

}  // namespace og
