#pragma once
// Sines and cosines of a link chain's angles in one call. Half of one EOM evaluation went to
// scalar sin/cos (glibc's sincos, ~10 ns a pair); SLEEF's vectorised sincos (1.0-ULP accuracy,
// as glibc's) does four at once with AVX, where the CPU has it, and two at once with SSE2, which
// every x86-64 CPU has.
namespace og {

constexpr int kMaxSinCos = 8;

// sin_out[i] = sin(angle_rad[i]), cos_out[i] = cos(angle_rad[i]) for i < n; n <= kMaxSinCos.
void sin_cos(const double* angle_rad, int n, double* sin_out, double* cos_out);

}  // namespace og
