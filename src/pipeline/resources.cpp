#include "sharplines/resources.hpp"

#include "sharplines/error.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace sharplines {

namespace {

// A stage's peak resident size: `fixed` bytes, then `per_point` bytes a point.
struct StageCost {
  std::uint64_t fixed, per_point;
};

// The peak of a run is that of its largest stage. Each stage's figures come from its
// measured peaks (scripts/memory_check.sh: /usr/bin/time -v, generated cube and cylinders,
// binary PLY, 1M and 10M points, noise 0 and 0.3, k = 10, 20, 40; docs/MEMORY.md): the line
// through the largest peaks at 1M and 10M, raised to stay 3-5% above them, so that the
// estimate stays above every peak and within about 10% of most from 1M points on (the 100M
// cube checks the slope: 94 bytes a point from 10M to 100M, as from 1M to 10M). Measured
// 2026-12-24 at 6cf7feb (after issue 26 lowered the peaks: 1M cube 148 -> 101 B/pt). The
// fixed parts are the process's own (code, libraries, thread stacks: 9 MB on a 10k-point
// cloud) and what glibc keeps of freed arrays below its mmap threshold (fixed at 1 MiB by the
// CLI, app/huge_pages.cpp).
//
// k does not enter: the k neighbours of a point live only in per-thread buffers (step1.cpp),
// and the Delaunay 1-ring has about 6 members whatever k (the peaks at k = 10, 20, 40 are
// within 4% of each other at 1M and 10M).
constexpr std::uint64_t kMiB = 1024 * 1024;
// Reading: the file is mapped whole while it is parsed into the double cloud. Measured 10M
// cube: 366 MB before the points are ordered (file 120 MB), estimate 385 MB.
constexpr StageCost kReading{24 * kMiB, 24};
// The paper's step 1 and steps 2-7, whose peak is step 1's: the float points in Morton order
// and the order, step 1's rings (as bits) and adjacency (about 6 and 7 neighbours a point,
// 32-bit indices), normals, variation and clusters; the double cloud is freed once ordered
// (kept for --labels, --render).
// Measured (MB, 10^6 bytes; cube and cylinders, k = 10-40): 1M 98-102, 10M 909-940, 100M
// cube 9338-9416 (k = 20, two runs); 93 bytes a point from 1M to 10M, 94 from 10M to 100M.
// Estimate: 106, 988, 9808 MB (1.04-1.09 x).
constexpr StageCost kClean{8 * kMiB, 98};
// Noisy clouds (noise.hpp): the wide fit keeps the fitted normals, variations and plane
// centres beside step 1's arrays, then the bilateral filter's second normal array; it peaks a
// little above step 1. Measured (noise 0.3, cube and cylinders, k = 10-40): 1M 102-105, 10M
// 940-988 (the cube at k = 10 the highest, once), 98 bytes a point. Estimate: 110, 1028 MB
// (1.04-1.09 x).
constexpr StageCost kNoisy{8 * kMiB, 102};
// --labels (and segment's file): after the run, the attributes, the orientation of the normals
// (app/labels.cpp: an 8-nearest-neighbour graph, its spanning tree, double normals) and the
// whole binary PLY. The orientation peaks, while its graph is built or in Prim's heap of
// (weight, point, parent), whose size depends on the shape: on the cube's flat faces it stays
// small, on the cylinders it passes 1.7 entries a point (10M: 2^24 entries of 12 bytes, 384 MiB
// while its vector doubles). Measured (detect --labels and segment, cube and cylinders, noise
// 0 and 0.3, k = 20): 1M 216-249 MB, 10M 2088-2263 (the clean cylinders the highest), 224
// bytes a point between the highest. Estimate: 260, 2357 MB (1.04 x the cylinders, up to 1.20
// x segment's cube).
constexpr StageCost kLabels{26 * kMiB, 233};
// --render: the attributes, the scenes' copies of points and normals, and one panel's
// projected points. Measured (cube and cylinders, noise 0 and 0.3): 1M 229-233 MB, 10M
// 2067-2099, 207 bytes a point. Estimate: 241, 2185 MB (1.03-1.06 x).
constexpr StageCost kRender{24 * kMiB, 216};

std::uint64_t cost(std::uint64_t points, StageCost c) {
  return points > (UINT64_MAX - c.fixed) / c.per_point ? UINT64_MAX : c.fixed + points * c.per_point;
}

// The end of the refusal, which a forced run leaves out of its warning.
constexpr const char* kForceHint = "; --force runs anyway (README, \"Limits\")";

std::string size_text(std::uint64_t b) {
  char s[32];
  if (b >= 1024 * kMiB)
    std::snprintf(s, sizeof s, "%.2f GiB", static_cast<double>(b) / (1024.0 * kMiB));
  else
    std::snprintf(s, sizeof s, "%.0f MiB", static_cast<double>(b) / kMiB);
  return s;
}

// n with thousands separators: 85,000,000.
std::string count_text(std::uint64_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

}  // namespace

MemoryEstimate estimate_run_memory(std::uint64_t points, const Params& params, const RunShape& shape,
                                   NoisePath path) {
  if (params.noise.threshold < 0) path = NoisePath::clean;  // never filtered
  MemoryEstimate e;
  auto stage = [&](std::uint64_t bytes, const char* name) {
    if (bytes > e.bytes) e = {bytes, name};
  };
  const std::uint64_t cloud = cost(points, kReading);
  stage(cloud > UINT64_MAX - shape.file_bytes ? UINT64_MAX : cloud + shape.file_bytes, "reading");
  stage(cost(points, kClean), "step 1");
  if (path != NoisePath::clean) stage(cost(points, kNoisy), "noise filtering");
  if (shape.labels || shape.segment_only) stage(cost(points, kLabels), "writing the labelled points");
  if (shape.render && !shape.segment_only) stage(cost(points, kRender), "--render");
  return e;
}

std::uint64_t estimate_pipeline_bytes(std::uint64_t points, const Params& params) {
  return estimate_run_memory(points, params, RunShape{}).bytes;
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

namespace {

// A "Key:   N kB" field of /proc/self/status, in bytes.
std::optional<std::uint64_t> own_status_bytes(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) {
      std::istringstream fields(line.substr(key.size()));
      std::uint64_t kib = 0;
      if (fields >> kib) return kib * 1024;
    }
  return std::nullopt;
}

}  // namespace

std::optional<std::uint64_t> resident_bytes() { return own_status_bytes("VmRSS:"); }

std::optional<std::uint64_t> address_space_bytes() { return own_status_bytes("VmSize:"); }

void check_memory(const std::string& file, std::uint64_t points, const Params& params, const RunShape& shape) {
  check_memory(file, points, params, shape, available_memory_bytes(), resident_bytes().value_or(0));
}

void check_memory(const std::string& file, std::uint64_t points, const Params& params, const RunShape& shape,
                  std::optional<std::uint64_t> available, std::uint64_t held) {
  if (!available) return;
  const std::uint64_t room = *available > UINT64_MAX - held ? UINT64_MAX : *available + held;
  const MemoryEstimate need = estimate_run_memory(points, params, shape);
  if (need.bytes <= room) return;

  // What would fit, cheapest first for the user: an option left out, then fewer points.
  std::vector<std::string> helps;
  auto fits_without = [&](RunShape s, Params p, const std::string& what) {
    const std::uint64_t b = estimate_run_memory(points, p, s).bytes;
    if (b <= room) helps.push_back(what + " (" + size_text(b) + ")");
  };
  if (shape.labels) fits_without([&] { RunShape s = shape; s.labels = false; return s; }(), params, "without --labels");
  if (shape.render) fits_without([&] { RunShape s = shape; s.render = false; return s; }(), params, "without --render");
  if (shape.labels && shape.render)
    fits_without([&] { RunShape s = shape; s.labels = s.render = false; return s; }(), params,
                 "without --labels and --render");
  if (params.noise.threshold >= 0 && need.stage == std::string("noise filtering")) {
    Params p = params;
    p.noise.threshold = -1;
    fits_without(shape, p, "on a clean cloud, --noise-threshold -1 (no noise filtering)");
  }
  // The largest cloud that fits (the estimate grows with the points), to 2 digits, rounded down.
  std::uint64_t lo = 0, hi = points;  // estimate(lo) fits (or lo = 0), estimate(hi) does not
  while (hi - lo > 1) {
    const std::uint64_t mid = lo + (hi - lo) / 2;
    (estimate_run_memory(mid, params, shape).bytes <= room ? lo : hi) = mid;
  }
  if (lo >= 1) {
    std::uint64_t step = 1;
    while (lo / step >= 100) step *= 10;
    helps.push_back("a cloud subsampled to at most " + count_text(lo / step * step) + " points");
  }
  std::string reason = count_text(points) + " points need about " + size_text(need.bytes) +
                       " of memory at the peak (" + need.stage + "), " + size_text(need.bytes - room) +
                       " more than the " + size_text(room) + " this run can have (available " +
                       size_text(*available) + ", held already " + size_text(held) + ")";
  if (helps.empty()) reason += "; nothing smaller fits either";
  for (std::size_t i = 0; i < helps.size(); ++i) reason += (i > 0 ? "; or " : "; would fit: ") + helps[i];
  reason += kForceHint;
  throw InputError(file, reason);
}

MemoryRoom memory_room() {
  if (const char* fake = std::getenv("SHARPLINES_MEM_AVAILABLE")) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(fake, &end, 10);
    if (end != fake && *end == '\0') return {v, 0};
    throw InputError("SHARPLINES_MEM_AVAILABLE", "not a number of bytes: " + std::string(fake));
  }
  return {available_memory_bytes(), resident_bytes().value_or(0)};
}

}  // namespace sharplines
