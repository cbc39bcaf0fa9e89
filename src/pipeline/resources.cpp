#include "sharplines/resources.hpp"

#include "sharplines/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

namespace sharplines {

namespace {

constexpr std::uint64_t kMiB = 1024 * 1024;

// The peak resident size of a run is the process's own (code, libraries, thread stacks and
// heaps: 8 MB on a 10k-point cloud; the line through the 1M and 10M peaks meets 0 points at
// 21 MB) plus, per point, the live arrays of the stage where they are largest. Each figure
// below is the measured peak per point (scripts/memory_check.sh, /usr/bin/time -v, cube and
// cylinders, binary PLY, 1M and 10M points, docs/MEMORY.md) rounded up by about 3%, so that
// the estimate stays above the peak and within 15% of it from 1M points on.
constexpr std::uint64_t kProcess = 24 * kMiB;
// Reading: the file is mapped whole while it is parsed into the double cloud (24 bytes).
constexpr std::uint64_t kCloud = 24;
// The paper's step 1 and steps 2-7: the cloud (24), the float points in Morton order and the
// order (16), then step 1's rings and adjacency (~28 and ~32: 6-7 neighbours a point in
// 32-bit indices plus offsets), normals, variation and clusters (20), and the copy of one
// array at a time into input order at the end. k does not enter: the k neighbours of a
// point live only in per-thread buffers (step1.cpp), and the Delaunay 1-ring has about 6
// members whatever k (measured peaks at k = 10, 20, 40 within 3% of each other).
constexpr std::uint64_t kClean = 128;
// Noisy clouds (noise.hpp): the wide fit keeps the fitted normals, variations and plane
// centres (28) beside step 1's arrays, then the bilateral filter's second normal array.
constexpr std::uint64_t kNoisy = 160;
// --labels (and segment's output): after the run, the attributes (double normals, cluster,
// flags, colour: 33) and the whole binary PLY (45) beside the cloud and step 1's products.
constexpr std::uint64_t kLabels = 160;
// --render: the attributes, two copies of the points and normals for the scenes and the
// projected points of one panel, beside the cloud and step 1's products.
constexpr std::uint64_t kRender = 224;

std::uint64_t per_point(std::uint64_t points, std::uint64_t bytes) {
  return points > (UINT64_MAX - kProcess) / bytes ? UINT64_MAX : kProcess + points * bytes;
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
  if (params.noise_threshold < 0) path = NoisePath::clean;  // never filtered
  MemoryEstimate e;
  auto stage = [&](std::uint64_t bytes, const char* name) {
    if (bytes > e.bytes) e = {bytes, name};
  };
  const std::uint64_t cloud = per_point(points, kCloud);
  stage(cloud > UINT64_MAX - shape.file_bytes ? UINT64_MAX : cloud + shape.file_bytes, "reading");
  stage(per_point(points, kClean), "step 1");
  if (path != NoisePath::clean) stage(per_point(points, kNoisy), "noise filtering");
  if (shape.labels || shape.segment_only) stage(per_point(points, kLabels), "writing the labelled points");
  if (shape.render && !shape.segment_only) stage(per_point(points, kRender), "--render");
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

std::optional<std::uint64_t> resident_bytes() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) {
      std::istringstream fields(line.substr(6));
      std::uint64_t kib = 0;
      if (fields >> kib) return kib * 1024;
    }
  return std::nullopt;
}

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
  if (params.noise_threshold >= 0 && need.stage == std::string("noise filtering")) {
    Params p = params;
    p.noise_threshold = -1;
    fits_without(shape, p, "on a clean cloud, --noise-threshold -1 (no noise filtering)");
  }
  // The estimate is linear in the points; the process's own share stays.
  const double per = static_cast<double>(need.bytes - kProcess) / static_cast<double>(std::max<std::uint64_t>(points, 1));
  const double most = room > kProcess ? static_cast<double>(room - kProcess) / per : 0.0;
  if (most >= 1.0) {
    const double step = std::pow(10.0, std::max(0.0, std::floor(std::log10(most)) - 1));  // 2 digits, down
    helps.push_back("a cloud subsampled to at most " +
                    count_text(static_cast<std::uint64_t>(std::floor(most / step) * step)) + " points");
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

}  // namespace sharplines
