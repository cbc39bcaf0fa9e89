// Step 1 on a uniformly sampled cube (random order), 100k / 1M / 4M points, against the
// plain floor: k = 20 nanoflann neighbours + a PCA normal per point, on points in file
// order. Counters: points per second of the fused pass (neighbours + rings + normals) and
// of the region growing; step 1's peak memory per point above what was allocated before
// it (VmHWM, reset through /proc/self/clear_refs before each run).
#include "sharplines/neighbours.hpp"
#include "sharplines/normals.hpp"
#include "sharplines/pipeline.hpp"

#include <benchmark/benchmark.h>

#include <fstream>
#include <random>
#include <string>
#include <vector>

using namespace sharplines;

namespace {

WorkingPoints cube(std::size_t n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  WorkingPoints w;
  w.p.resize(n);
  for (auto& x : w.p) {
    const int face = static_cast<int>(rng() % 6);
    const float a = u(rng), b = u(rng), s = face & 1 ? 1.0f : -1.0f;
    switch (face / 2) {
      case 0: x = Eigen::Vector3f(s, a, b); break;
      case 1: x = Eigen::Vector3f(a, s, b); break;
      default: x = Eigen::Vector3f(a, b, s); break;
    }
  }
  return w;
}

const WorkingPoints& cached_cube(std::size_t n) {
  static std::size_t size = 0;
  static WorkingPoints w;
  if (size != n) {
    w = WorkingPoints();
    w = cube(n);
    size = n;
  }
  return w;
}

double status_kb(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field, 0) == 0) return std::stod(line.substr(std::string(field).size()));
  return 0.0;
}

void reset_peak() { std::ofstream("/proc/self/clear_refs") << "5"; }

void BM_Step1(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const WorkingPoints& w = cached_cube(n);
  Params params;
  Report report;
  double pass = 0, growing = 0, peak = 0;
  for (auto _ : state) {
    reset_peak();
    const double before = status_kb("VmRSS:");
    {
      Step1Result r = run_step1(w, params, report);
      benchmark::DoNotOptimize(r.clustering.label.data());
    }
    peak = std::max(peak, (status_kb("VmHWM:") - before) * 1024.0);
    pass += report.timings.neighbours + report.timings.rings + report.timings.normals;
    growing += report.timings.region_growing;
  }
  const double it = static_cast<double>(state.iterations());
  state.counters["pass_pts_per_s"] = static_cast<double>(n) * it / pass;
  state.counters["grow_pts_per_s"] = static_cast<double>(n) * it / growing;
  state.counters["peak_B_per_pt"] = peak / static_cast<double>(n);
  state.counters["clusters_large"] = static_cast<double>(report.segmentation.clusters_large);
  state.counters["ring_avg"] = report.segmentation.ring_avg_size;
}

// The floor: the least any k-neighbourhood normal estimate does, in file (random) order.
void BM_Floor(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const WorkingPoints& w = cached_cube(n);
  std::vector<Eigen::Vector3f> normals(n);
  double peak = 0;
  for (auto _ : state) {
    reset_peak();
    const double before = status_kb("VmRSS:");
    const NeighbourSearch search(w.p);
#pragma omp parallel
    {
      std::vector<std::uint32_t> idx(20);
      std::vector<float> d2(20);
      std::vector<Eigen::Vector3f> nb(20);
#pragma omp for schedule(dynamic, 1024)
      for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
        const int found = search.query(static_cast<std::uint32_t>(i), 20, idx.data(), d2.data());
        for (int j = 0; j < found; ++j) nb[static_cast<std::size_t>(j)] = w.p[idx[static_cast<std::size_t>(j)]];
        normals[static_cast<std::size_t>(i)] =
            fit_local_plane(w.p[static_cast<std::size_t>(i)], {nb.data(), static_cast<std::size_t>(found)}).normal.cast<float>();
      }
    }
    benchmark::DoNotOptimize(normals.data());
    peak = std::max(peak, (status_kb("VmHWM:") - before) * 1024.0);
  }
  state.counters["pts_per_s"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["peak_B_per_pt"] = peak / static_cast<double>(n);
}

}  // namespace

BENCHMARK(BM_Step1)->Arg(100'000)->Arg(1'000'000)->Arg(4'000'000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Floor)->Arg(100'000)->Arg(1'000'000)->Arg(4'000'000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

BENCHMARK_MAIN();
