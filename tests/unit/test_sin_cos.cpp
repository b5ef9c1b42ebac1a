// The chain's batched sines and cosines (SLEEF) against the C library's, one angle at a time,
// with AVX and through the dispatch.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/sin_cos.hpp"

namespace {

// Two 1-ULP results differ by at most 2 ULP of the value (plus the subnormal floor near zero).
void expect_close(double got, double expected) {
  EXPECT_NEAR(got, expected, 4 * std::abs(expected) * 2.2e-16 + 1e-300);
}

template <class Batch>
void check(Batch batch) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-20.0, 20.0);  // beyond ±2π: range reduction too
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 1 + trial % og::kMaxSinCos;
    double a[og::kMaxSinCos], s[og::kMaxSinCos], c[og::kMaxSinCos];
    for (int i = 0; i < n; ++i) a[i] = angle(rng);
    if (trial == 0) a[0] = 0.0;
    batch(a, n, s, c);
    for (int i = 0; i < n; ++i) {
      expect_close(s[i], std::sin(a[i]));
      expect_close(c[i], std::cos(a[i]));
    }
  }
}

TEST(SinCos, AvxLanesMatchTheCLibrary) {
  if (!og::cpu_has_avx()) GTEST_SKIP() << "this CPU has no AVX";
  check(og::sin_cos_avx);
}

TEST(SinCos, TheDispatchedBatchMatchesTheCLibrary) { check(og::sin_cos); }

}  // namespace
