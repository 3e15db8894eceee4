// A fixed set of worker threads that runs indexed jobs: run(n, job) calls job(0..n-1), each
// exactly once, on whichever worker is free, and returns when all are done. Every job writes
// only its own slot of a result array, so the caller combines results in index order and the
// answer does not depend on the number of threads or on scheduling (tuning reproducibility).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace rotorforge::tuning {

class ThreadPool {
 public:
  // threads = 0: one per hardware thread. With one thread, jobs run on the calling thread.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const noexcept { return size_; }

  // Runs job(i) for i in [0, n). If jobs throw, the exception of the lowest index is
  // rethrown after every job has finished.
  void run(std::size_t n, const std::function<void(std::size_t)>& job);

  // The thread count `threads` resolves to (0: hardware concurrency, at least 1).
  static int resolve(int threads) noexcept;

 private:
  void worker_loop();
  // Takes jobs of the current batch until none is left; called by workers and the caller.
  void drain();

  int size_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t count_ = 0, next_ = 0, finished_ = 0;
  unsigned long batch_ = 0;
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;
};

}  // namespace rotorforge::tuning
