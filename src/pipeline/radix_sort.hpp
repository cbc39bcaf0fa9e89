// A stable LSD radix sort over a key of up to 64 bits, its passes split among the OpenMP
// threads. Used for the Morton order (spatial_order.cpp). Internal to
// src/pipeline.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace sharplines::detail {

// Sorts v by key(v[i]) (a std::uint64_t below 2^key_bits), stably: equal keys keep their
// order. 11 bits a pass; a pass whose digit is the same for all is skipped. Each thread
// counts and scatters its own slice, and slice t's items of a digit go after those of the
// slices before t, so the result is the sequential sort's whatever the thread count.
template <class T, class Key>
void stable_radix_sort(std::vector<T>& v, int key_bits, Key key) {
  const std::size_t n = v.size();
  if (n < 2) return;
  constexpr int bits = 11;
  constexpr std::size_t bins = std::size_t{1} << bits;
  std::vector<T> other(n);
  T* from = v.data();
  T* to = other.data();
  std::vector<std::vector<std::size_t>> count;
  bool skip = false;
#pragma omp parallel
  {
#pragma omp single
    count.assign(static_cast<std::size_t>(omp_get_num_threads()), std::vector<std::size_t>(bins));
    const std::size_t threads = count.size(), t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t lo = n * t / threads, hi = n * (t + 1) / threads;
    std::vector<std::size_t>& mine = count[t];
    for (int shift = 0; shift < key_bits; shift += bits) {
      std::fill(mine.begin(), mine.end(), 0);
      for (std::size_t i = lo; i < hi; ++i) ++mine[(key(from[i]) >> shift) & (bins - 1)];
#pragma omp barrier
#pragma omp single
      {
        skip = false;
        for (std::size_t b = 0; b < bins && !skip; ++b) {
          std::size_t in_bin = 0;
          for (std::size_t u = 0; u < threads; ++u) in_bin += count[u][b];
          skip = in_bin == n;
        }
        std::size_t sum = 0;
        for (std::size_t b = 0; b < bins && !skip; ++b)
          for (std::size_t u = 0; u < threads; ++u) sum += std::exchange(count[u][b], sum);
      }
      if (skip) continue;  // every thread sees the same `skip` (the single's barrier)
      for (std::size_t i = lo; i < hi; ++i) to[mine[(key(from[i]) >> shift) & (bins - 1)]++] = from[i];
#pragma omp barrier
#pragma omp single
      std::swap(from, to);
    }
  }
  if (from != v.data()) v.swap(other);
}

}  // namespace sharplines::detail
