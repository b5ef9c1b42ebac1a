#pragma once
// What the benchmarks share: the median time per call of a repeated batch.
#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace og::bench {

// Median ns per call over `batches` batches of `calls` calls.
inline double ns_per_call(int batches, int calls, const std::function<void()>& f) {
  std::vector<double> ns;
  for (int b = 0; b < batches; ++b) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) f();
    ns.push_back(
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
        calls);
  }
  std::sort(ns.begin(), ns.end());
  return ns[ns.size() / 2];
}

}  // namespace og::bench
