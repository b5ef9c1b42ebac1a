// The chain's batched sines and cosines (SLEEF) against the C library's, one angle at a time,
// with AVX, with AVX-512F and through the dispatch.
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

TEST(SinCos, Avx512LanesMatchTheCLibrary) {
  if (!og::cpu_has_avx512f()) GTEST_SKIP() << "this CPU has no AVX-512F";
  check(og::sin_cos_avx512);
}

// The dispatch takes AVX-512F where the CPU has it: the chain's results must not depend on which
// of the two vector paths ran, so their bits must agree.
TEST(SinCos, Avx512AndAvxGiveTheSameBits) {
  if (!og::cpu_has_avx512f()) GTEST_SKIP() << "this CPU has no AVX-512F";
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-20.0, 20.0);
  for (int trial = 0; trial < 20000; ++trial) {
    const int n = 1 + trial % og::kMaxSinCos;
    double a[og::kMaxSinCos], s4[og::kMaxSinCos], c4[og::kMaxSinCos];
    double s8[og::kMaxSinCos], c8[og::kMaxSinCos];
    for (int i = 0; i < n; ++i) a[i] = angle(rng);
    og::sin_cos_avx(a, n, s4, c4);
    og::sin_cos_avx512(a, n, s8, c8);
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(s4[i], s8[i]) << a[i];
      ASSERT_EQ(c4[i], c8[i]) << a[i];
    }
  }
}

TEST(SinCos, TheDispatchedBatchMatchesTheCLibrary) { check(og::sin_cos); }

}  // namespace
