#include "hybridyn/worker_pool.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace hybridyn {

WorkerPool::WorkerPool(int threads) {
  if (threads < 0 || threads > kMaxWorkerThreads)
    throw std::invalid_argument("WorkerPool: " + std::to_string(threads) + " threads, expected 0 (all cores) or 1 to " +
                                std::to_string(kMaxWorkerThreads));
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads_.reserve(threads);
  for (int i = 0; i < threads; ++i) threads_.emplace_back([this, i] { loop(i); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : threads_) t.join();
}

void WorkerPool::dispatch(int count, Trampoline call, void* work) {
  if (count <= 0) return;
  std::unique_lock<std::mutex> lock(mutex_);
  call_ = call;
  work_ = work;
  count_ = count;
  next_.store(0, std::memory_order_relaxed);
  error_ = nullptr;
  active_ = size();
  ++generation_;
  wake_.notify_all();
  finished_.wait(lock, [this] { return active_ == 0; });
  call_ = nullptr;
  work_ = nullptr;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void WorkerPool::loop(int worker) {
  long seen = 0;
  for (;;) {
    Trampoline call;
    void* work;
    int count;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      call = call_;
      work = work_;
      count = count_;
    }
    // Items are claimed one at a time from a shared counter: an uneven item
    // (a sample that needs more Newton steps) does not hold the others up.
    for (int item; (item = next_.fetch_add(1, std::memory_order_relaxed)) < count;) {
      try {
        call(work, worker, item);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (--active_ == 0) finished_.notify_one();
  }
}

}  // namespace hybridyn
