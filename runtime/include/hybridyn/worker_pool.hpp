// Worker threads started once and reused for every batch: a sweep or a batch
// of dynamics samples hands its items to the calling thread and threads that
// already exist, so no thread is created (and nothing is allocated) per call.
#pragma once

#include <atomic>
#include <chrono>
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

// How long a worker that has finished its part of a call polls for the next
// call (yielding its core in between) before it sleeps. Waking sleeping
// threads goes through the kernel (and, in a virtual machine, halted virtual
// CPUs): on this project's 2-core machine a call of a 2-worker pool with 8
// items of 5 us each (20 us if both workers were always ready) took 41 us
// with the started thread asleep and 31 us with it polling, an empty call 21
// and 4 us (benchmark WorkerPoolCall, 2026-12-25 01:59 UTC). The caller
// itself (worker 0) never polls. Calls less than this apart (a sweep, batches
// in a loop) find the threads awake; a controller calling once per 1 ms
// cycle does not, and each call then leaves every started thread polling for
// this long. 0 makes them sleep at once (threads started by a thread of
// real-time priority inherit it, and would keep lower priorities off their
// cores while they poll).
inline constexpr std::chrono::microseconds kDefaultWorkerPoll{200};

class WorkerPool {
 public:
  // threads: the workers, the calling thread among them (threads - 1 are
  // started; 1 starts none and runs every item on the caller): 0 for
  // std::thread::hardware_concurrency() (at least 1), else 1 to
  // kMaxWorkerThreads; poll: 0 to 1 s (kDefaultWorkerPoll says what it does);
  // std::invalid_argument otherwise.
  explicit WorkerPool(int threads = 0, std::chrono::microseconds poll = kDefaultWorkerPoll);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  int size() const { return size_; }

  // Calls work(worker, item) for every item in [0, count), worker in
  // [0, size()) (each worker runs one item at a time, so per-worker buffers
  // need no locks; worker 0 is the calling thread, on its own stack, which
  // takes items while the others wake up), and returns when all are done;
  // the first exception thrown is rethrown here after the others finished.
  // Work is any callable; it is called through a plain function pointer, so
  // nothing is allocated. A pool of one runs the items in order.
  // One call at a time: run() from one of the items (rethrown by the outer
  // call) or from another thread during a call throws std::logic_error, and
  // so does a child of fork() taken during a call on another thread (it
  // inherits the pool as running). In a child of fork() (the started threads
  // are the parent's) a pool of more than one worker throws std::logic_error:
  // make a new pool there. More than INT_MAX - size() items:
  // std::invalid_argument.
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
  // The threads and what they share (worker_pool.cpp). On the heap so that a
  // pool copied into a child of fork(), where its threads do not exist, can be
  // left alone: there run() throws std::logic_error and the destructor
  // neither joins nor touches its locks (it leaks them).
  struct State;
  State* state_;
  int size_;
  long owner_;  // the process that started the threads (getpid())
};

}  // namespace hybridyn
