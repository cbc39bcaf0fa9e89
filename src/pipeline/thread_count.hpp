// The OpenMP thread count of a scope: Params::threads (0: all cores) while it lives, the
// previous count after. Results never depend on it. Internal to src/pipeline.
#pragma once

#include <omp.h>

namespace sharplines::detail {

class ThreadCount {
 public:
  explicit ThreadCount(int threads) : saved_(omp_get_max_threads()) {
    if (threads > 0) omp_set_num_threads(threads);
  }
  ~ThreadCount() { omp_set_num_threads(saved_); }
  ThreadCount(const ThreadCount&) = delete;
  ThreadCount& operator=(const ThreadCount&) = delete;

 private:
  int saved_;
};

}  // namespace sharplines::detail
