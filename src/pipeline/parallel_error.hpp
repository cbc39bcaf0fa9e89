// An exception thrown in an OpenMP loop body must not leave the parallel region (that
// calls std::terminate: a bad_alloc would abort instead of reaching the command line's
// "out of memory"). Each iteration runs through run(): the first exception is kept, the
// remaining iterations are skipped, and rethrow() raises it after the region. Internal
// to src/pipeline.
#pragma once

#include <atomic>
#include <exception>
#include <mutex>

namespace sharplines::detail {

class ParallelError {
 public:
  template <class F>
  void run(F&& body) noexcept {
    if (failed_.load(std::memory_order_relaxed)) return;
    try {
      body();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
      failed_.store(true, std::memory_order_relaxed);
    }
  }
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::atomic<bool> failed_{false};
  std::mutex mutex_;
  std::exception_ptr error_;
};

}  // namespace sharplines::detail
