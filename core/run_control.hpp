#pragma once
// How a long computation may run: on how many threads, whom it tells of its progress, and what
// stops it early. Not part of what is computed: the same options give the same result under any
// control that lets them finish.
#include <atomic>
#include <chrono>
#include <functional>

namespace og {

struct RunControl {
  std::function<void(double fraction_done, double best_cost)> progress;
  const std::atomic<bool>* cancel = nullptr;
  int threads = 1;
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();

  bool cancelled() const { return cancel && cancel->load(); }
  bool stop_requested() const { return cancelled() || std::chrono::steady_clock::now() > deadline; }
};

}  // namespace og
