// Worker threads started once and reused for every batch: a sweep or a batch
// of dynamics samples hands its items to threads that already exist, so no
// thread is created (and nothing is allocated) per call.
#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace hybridyn {

// The most threads a pool starts: a count past it is a mistake, and starting
// it would take the process's (or the machine's) last thread ids.
inline constexpr int kMaxWorkerThreads = 4096;

class WorkerPool {
 public:
  // threads: 0 for std::thread::hardware_concurrency() (at least 1), else 1 to
  // kMaxWorkerThreads; std::invalid_argument otherwise.
  explicit WorkerPool(int threads = 0);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  int size() const { return static_cast<int>(threads_.size()); }

  // Calls work(worker, item) for every item in [0, count), worker in
  // [0, size()) (each worker runs one item at a time, so per-worker buffers
  // need no locks), and returns when all are done; the first exception thrown
  // is rethrown here after the others finished. Work is any callable; it is
  // called through a plain function pointer, so nothing is allocated.
  template <class Work>
  void run(int count, Work&& work) {
    using W = std::remove_reference_t<Work>;
    // run() blocks until every item is done, so a temporary lives long enough.
    dispatch(count, [](void* w, int worker, int item) { (*static_cast<W*>(w))(worker, item); },
             const_cast<void*>(static_cast<const void*>(&work)));
  }

 private:
  using Trampoline = void (*)(void*, int, int);
  void dispatch(int count, Trampoline call, void* work);
  void loop(int worker);

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  Trampoline call_ = nullptr;
  void* work_ = nullptr;
  int count_ = 0, active_ = 0;
  std::atomic<int> next_{0};
  long generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace hybridyn
