#pragma once
// A fixed set of compute threads with a bounded queue: the server's analyses (synchronous and
// jobs) run here, so HTTP threads only wait, and a full queue is refused at once (503) instead of
// growing without bound.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace og::server {

class ComputePool {
 public:
  ComputePool(int threads, std::size_t max_queued);
  ~ComputePool();  // finishes queued and running tasks, then joins
  ComputePool(const ComputePool&) = delete;
  ComputePool& operator=(const ComputePool&) = delete;

  // False (and the task is dropped) when max_queued tasks already wait.
  bool submit(std::function<void()> task);
  std::size_t queued() const;
  std::size_t running() const;
  std::size_t threads() const { return threads_.size(); }

 private:
  void work();
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> queue_;
  std::vector<std::thread> threads_;
  std::size_t max_queued_, running_ = 0;
  bool stopping_ = false;
};

}  // namespace og::server
