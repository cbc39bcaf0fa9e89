// Step 1 on a uniformly sampled cube, 100k / 1M / 4M points, against the plain floor: k = 20
// nanoflann neighbours + a PCA normal per point, on points in file (random) order.
//  - BM_Step1: run_step1 on the points in file order (the library's own path: it sorts a
//    copy and maps every result back to file order);
//  - BM_Step1Sorted: run_step1 on the points already in Morton order, as run_pipeline (and
//    so `detect`) gives them: no copy, no maps.
// Counters: points per second of step 1 as a whole (order + neighbours + rings + normals +
// region growing), of the fused pass (neighbours + rings + normals) and of the region
// growing; step 1's peak memory per point above what was allocated before it (VmHWM, reset
// through /proc/self/clear_refs before each run). The memory figure holds for the first
// benchmark of a process only (later ones reuse what the allocator kept): run one at a
// time, e.g. --benchmark_filter='BM_Step1Sorted/1000000'. The process restarts itself
// once on huge pages, as the tool does (SHARPLINES_HUGE_PAGES=0: not).
#include "sharplines/neighbours.hpp"
#include "sharplines/normals.hpp"
#include "sharplines/pipeline.hpp"
#include "sharplines/segmentation.hpp"

#include "pipeline/spatial_order.hpp"

#include "huge_pages.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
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

const WorkingPoints& cached_sorted_cube(std::size_t n) {
  static std::size_t size = 0;
  static WorkingPoints w;
  if (size != n) {
    w = WorkingPoints();
    const WorkingPoints& input = cached_cube(n);
    w.p = detail::gather(input.p, detail::morton_order(input.p));
    size = n;
  }
  return w;
}

void run(benchmark::State& state, const WorkingPoints& w) {
  const std::size_t n = w.size();
  Params params;
  Report::Segmentation segmentation;
  double whole = 0, pass = 0, growing = 0, peak = 0;
  for (auto _ : state) {
    reset_peak();
    const double before = status_kb("VmRSS:");
    const auto t0 = std::chrono::steady_clock::now();
    {
      Step1Result r = run_step1(w, params);
      benchmark::DoNotOptimize(r.clustering.label.data());
      pass += r.timings.neighbours + r.timings.rings + r.timings.normals;
      growing += r.timings.region_growing;
      segmentation = segmentation_stats(r.clustering, r.rings);
    }
    whole += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    peak = std::max(peak, (status_kb("VmHWM:") - before) * 1024.0);
  }
  const double it = static_cast<double>(state.iterations());
  state.counters["step1_pts_per_s"] = static_cast<double>(n) * it / whole;
  state.counters["pass_pts_per_s"] = static_cast<double>(n) * it / pass;
  state.counters["grow_pts_per_s"] = static_cast<double>(n) * it / growing;
  state.counters["peak_B_per_pt"] = peak / static_cast<double>(n);
  state.counters["clusters_large"] = static_cast<double>(segmentation.clusters_large);
  state.counters["ring_avg"] = segmentation.ring_avg_size;
}

void BM_Step1(benchmark::State& state) { run(state, cached_cube(static_cast<std::size_t>(state.range(0)))); }

void BM_Step1Sorted(benchmark::State& state) {
  run(state, cached_sorted_cube(static_cast<std::size_t>(state.range(0))));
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
BENCHMARK(BM_Step1Sorted)->Arg(100'000)->Arg(1'000'000)->Arg(4'000'000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Floor)->Arg(100'000)->Arg(1'000'000)->Arg(4'000'000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// As the tool runs (app/main.cpp): on transparent huge pages where the kernel offers them
// on request. On this machine's VM a 4 KiB page fault costs about 7 us, and step 1 at 1M
// takes 42,000 of them without (1.8 s against 1.3 s, measured). The floor runs with them too.
int main(int argc, char** argv) {
  sharplines::app::restart_with_huge_pages(argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
