#include "sharplines/resources.hpp"

#include "sharplines/error.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace sharplines {

std::uint64_t estimate_pipeline_bytes(std::uint64_t points, const Params& params) {
  // Per point: the double input cloud and float working copy, the k-neighbour lists, the
  // rings and their symmetrised adjacency, normals, variation, clusters and the Morton-order
  // scratch arrays of step 1. The measured peak resident size at k = 20 (README, "Limits";
  // docs/PERFORMANCE.md) is well below the 224 this gives there: the margin.
  const std::uint64_t k = static_cast<std::uint64_t>(std::max(params.k, 3));
  const std::uint64_t per_point = 64 + 8 * k;
  return points > UINT64_MAX / per_point ? UINT64_MAX : points * per_point;
}

std::optional<std::uint64_t> available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024;
  return std::nullopt;
}

void check_memory(const std::string& file, std::uint64_t points, const Params& params) {
  check_memory(file, points, params, available_memory_bytes());
}

void check_memory(const std::string& file, std::uint64_t points, const Params& params,
                  std::optional<std::uint64_t> available) {
  if (!available) return;
  const std::uint64_t need = estimate_pipeline_bytes(points, params);
  if (need <= *available) return;
  auto gib = [](std::uint64_t b) {
    char s[32];
    std::snprintf(s, sizeof s, "%.2f GiB", static_cast<double>(b) / (1024.0 * 1024.0 * 1024.0));
    return std::string(s);
  };
  throw InputError(file, std::to_string(points) + " points need about " + gib(need) +
                             " of memory, but only " + gib(*available) +
                             " is available (use a smaller or subsampled cloud)");
}

}  // namespace sharplines
