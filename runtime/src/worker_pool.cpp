#include "hybridyn/worker_pool.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <limits>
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
  void take_items(int worker, Trampoline call, void* work, int count);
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
  std::atomic<bool> running{false};  // a call is in dispatch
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
  // The caller is worker 0: threads - 1 are started, workers 1 to threads - 1.
  state->threads.reserve(threads - 1);
  State* s = state.get();
  try {
    for (int i = 1; i < threads; ++i) s->threads.emplace_back([s, i] { s->loop(i); });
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
  if (static_cast<long>(getpid()) != owner_) {
    if (state_->threads.empty()) delete state_;  // a pool of one has no thread and no lock another held
    return;                                      // else state_ is left (leaked)
  }
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    state_->stop = true;
  }
  state_->wake.notify_all();
  for (auto& t : state_->threads) t.join();
  delete state_;
}

void WorkerPool::dispatch(int count, Trampoline call, void* work) {
  State& s = *state_;
  const int started = static_cast<int>(s.threads.size());
  if (started > 0 && static_cast<long>(getpid()) != owner_)
    throw std::logic_error("WorkerPool: used in a child of fork(), where its " + std::to_string(started) + " started thread" +
                           (started == 1 ? " does not exist (it runs" : "s do not exist (they run") +
                           " in the parent process); make a new WorkerPool in the child");
  // One call at a time: a second (from one of the items, where worker 0 is
  // the caller, or from another thread) would overwrite this one's items.
  if (s.running.exchange(true, std::memory_order_acquire))
    throw std::logic_error(
        "WorkerPool: run() called while the pool runs a call (from one of its items, or from another thread at the "
        "same time); a pool runs one call at a time");
  struct Done {
    std::atomic<bool>& running;
    ~Done() { running.store(false, std::memory_order_release); }
  } done{s.running};
  // Every worker claims one item past the last (next.fetch_add below).
  if (count > std::numeric_limits<int>::max() - size_)
    throw std::invalid_argument("WorkerPool: " + std::to_string(count) + " items, expected at most " +
                                std::to_string(std::numeric_limits<int>::max() - size_));
  if (count <= 0) return;
  // A pool of one (no started thread) takes the same path: the caller takes
  // every item, in order, and finds active at 0.
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.call = call;
    s.work = work;
    s.count = count;
    s.next.store(0, std::memory_order_relaxed);
    s.error = nullptr;
    s.active = started;
    s.generation.fetch_add(1, std::memory_order_release);
  }
  s.wake.notify_all();
  // The caller takes items as worker 0 while the others wake up (one wake-up
  // fewer on the critical path), then sleeps at once (no polling): a caller
  // of real-time priority would keep a worker sharing its core from running
  // while it polled.
  s.take_items(0, call, work, count);
  std::unique_lock<std::mutex> lock(s.mutex);
  s.finished.wait(lock, [&] { return s.active == 0; });
  s.call = nullptr;
  s.work = nullptr;
  if (s.error) std::rethrow_exception(std::exchange(s.error, nullptr));
}

// Items are claimed one at a time from a shared counter: an uneven item (a
// sample that needs more Newton steps) does not hold the others up.
void WorkerPool::State::take_items(int worker, Trampoline c, void* w, int n) {
  for (int item; (item = next.fetch_add(1, std::memory_order_relaxed)) < n;) {
    try {
      c(w, worker, item);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
    }
  }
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
    take_items(worker, c, w, n);
    std::lock_guard<std::mutex> lock(mutex);
    if (--active == 0) finished.notify_one();
  }
}

}  // namespace hybridyn
