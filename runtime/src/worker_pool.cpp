#include "hybridyn/worker_pool.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>
#include <stdexcept>
#include <string>
#include <utility>

namespace hybridyn {

namespace {

// Polls until done() or until the time is up, yielding the core in between:
// a thread that is runnable on this core (the caller, woken by the last
// worker) runs at once.
template <class Done>
void poll_for(std::chrono::microseconds time, Done&& done) {
  if (time.count() <= 0) return;
  const auto until = std::chrono::steady_clock::now() + time;
  for (int i = 0; !done(); ++i) {
    std::this_thread::yield();
    if ((i & 15) == 15 && std::chrono::steady_clock::now() >= until) return;
  }
}

}  // namespace

struct WorkerPool::State {
  void loop(int worker);
  std::vector<std::thread> threads;
  std::mutex mutex;
  std::condition_variable wake, finished;
  Trampoline call = nullptr;
  void* work = nullptr;
  int count = 0, active = 0;
  std::atomic<int> next{0};
  // Changed under the mutex; read without it too, by the workers' polling.
  std::atomic<long> generation{0};
  std::atomic<bool> stop{false};
  std::chrono::microseconds poll{0};
  std::exception_ptr error;
};

WorkerPool::WorkerPool(int threads, std::chrono::microseconds poll)
    : state_(nullptr), size_(0), owner_(static_cast<long>(getpid())) {
  if (threads < 0 || threads > kMaxWorkerThreads)
    throw std::invalid_argument("WorkerPool: " + std::to_string(threads) + " threads, expected 0 (all cores) or 1 to " +
                                std::to_string(kMaxWorkerThreads));
  if (poll.count() < 0 || poll > std::chrono::seconds(1))
    throw std::invalid_argument("WorkerPool: a poll of " + std::to_string(poll.count()) +
                                " us, expected 0 (sleep at once) to 1000000 us");
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  auto state = std::make_unique<State>();
  state->poll = poll;
  state->threads.reserve(threads);
  State* s = state.get();
  try {
    for (int i = 0; i < threads; ++i) s->threads.emplace_back([s, i] { s->loop(i); });
  } catch (...) {
    {
      std::lock_guard<std::mutex> lock(s->mutex);
      s->stop = true;
    }
    s->wake.notify_all();
    for (auto& t : s->threads) t.join();
    throw;
  }
  size_ = threads;
  state_ = state.release();
}

WorkerPool::~WorkerPool() {
  // In a child of fork() the threads are the parent's: joining them, or a
  // lock one of them held when the process forked, would wait forever.
  if (static_cast<long>(getpid()) != owner_) return;  // state_ is left (leaked)
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    state_->stop = true;
  }
  state_->wake.notify_all();
  for (auto& t : state_->threads) t.join();
  delete state_;
}

void WorkerPool::dispatch(int count, Trampoline call, void* work) {
  if (static_cast<long>(getpid()) != owner_)
    throw std::logic_error("WorkerPool: used in a child of fork(), where its " + std::to_string(size_) +
                           " threads do not exist (they run in the parent process); make a new WorkerPool in the child");
  if (count <= 0) return;
  State& s = *state_;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.call = call;
    s.work = work;
    s.count = count;
    s.next.store(0, std::memory_order_relaxed);
    s.error = nullptr;
    s.active = size_;
    s.generation.fetch_add(1, std::memory_order_release);
  }
  s.wake.notify_all();
  // The caller sleeps at once (no polling): a caller of real-time priority
  // would keep a worker sharing its core from running while it polled.
  std::unique_lock<std::mutex> lock(s.mutex);
  s.finished.wait(lock, [&] { return s.active == 0; });
  s.call = nullptr;
  s.work = nullptr;
  if (s.error) std::rethrow_exception(std::exchange(s.error, nullptr));
}

void WorkerPool::State::loop(int worker) {
  long seen = 0;
  for (;;) {
    Trampoline c;
    void* w;
    int n;
    // Polling first (the pool's poll time); the mutex and the condition decide.
    poll_for(poll, [&] {
      return generation.load(std::memory_order_acquire) != seen || stop.load(std::memory_order_relaxed);
    });
    {
      std::unique_lock<std::mutex> lock(mutex);
      wake.wait(lock, [&] { return stop || generation.load(std::memory_order_relaxed) != seen; });
      if (stop) return;
      seen = generation.load(std::memory_order_relaxed);
      c = call;
      w = work;
      n = count;
    }
    // Items are claimed one at a time from a shared counter: an uneven item
    // (a sample that needs more Newton steps) does not hold the others up.
    for (int item; (item = next.fetch_add(1, std::memory_order_relaxed)) < n;) {
      try {
        c(w, worker, item);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
      }
    }
    std::lock_guard<std::mutex> lock(mutex);
    if (--active == 0) finished.notify_one();
  }
}

}  // namespace hybridyn
