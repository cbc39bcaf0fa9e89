// Step 1 of the method, fused: one pass over the points does neighbours, plane,
// projection, ring and normal for each point, without storing the k neighbours of all.
#include "sharplines/error.hpp"
#include "sharplines/neighbours.hpp"
#include "sharplines/normals.hpp"
#include "sharplines/pipeline.hpp"
#include "sharplines/ring.hpp"
#include "sharplines/segmentation.hpp"
#include "sharplines/sheets.hpp"

#include "pipeline/cell_neighbours.hpp"
#include "pipeline/parallel_error.hpp"
#include "pipeline/ring_mask.hpp"
#include "pipeline/ring_scratch.hpp"
#include "pipeline/spatial_order.hpp"
#include "pipeline/thread_count.hpp"

#include <omp.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <cmath>
#include <string>

namespace sharplines {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The points without exact duplicates, in Morton (Z-order) order (spatial_order.hpp), so
// that the neighbour search, the per-point pass and the region growing touch memory in a
// local order whatever the input order. run_pipeline hands step 1 points already in that order; then
// the order is the identity and every mapping below is a sequential copy.
struct MortonOrder {
  std::span<const Eigen::Vector3f> view;     // unique points, Morton order: `points`, or the input
  std::vector<Eigen::Vector3f> points;       // (when identity: then this and the maps are empty)
  std::vector<std::uint32_t> first;          // per unique point: lowest input index with it
  std::vector<std::uint32_t> unique_of;      // per input point: its unique point
  bool has_duplicates = false;
  bool identity = false;                     // no duplicates, and already in Morton order
};

MortonOrder morton_order(const std::vector<Eigen::Vector3f>& p) {
  const std::size_t n = p.size();
  const std::vector<std::uint32_t> order = detail::morton_order(p);
  MortonOrder m;
  m.identity = detail::is_identity(order);
  for (std::size_t s = 1; s < n && m.identity; ++s) m.identity = p[s] != p[s - 1];
  if (m.identity) {  // no copy of the points and no maps (8 bytes a point less at the peak)
    m.view = p;
    return m;
  }
  m.unique_of.resize(n);
  m.points.reserve(n);
  m.first.reserve(n);
  for (std::size_t s = 0; s < n; ++s) {
    const std::uint32_t i = order[s];
    if (s > 0 && p[i] == p[order[s - 1]]) {
      m.has_duplicates = true;  // equal coordinates sort together; the first has the lowest index
    } else {
      m.points.push_back(p[i]);
      m.first.push_back(i);
    }
    m.unique_of[i] = static_cast<std::uint32_t>(m.points.size() - 1);
  }
  m.points.shrink_to_fit();
  m.first.shrink_to_fit();
  m.view = m.points;
  return m;
}

// Maps CSR lists over unique points to input points: the duplicates of a point get its
// lists. Used for the rings. Walks the unique points in Morton order (reads sequential,
// writes scattered: cheaper than the other way round on a random-order input).
Adjacency to_input_order(const Adjacency& lists, const MortonOrder& m) {
  const std::size_t n = m.unique_of.size();
  const std::size_t u_count = m.first.size();
  Adjacency out;
  out.offsets.assign(n + 1, 0);
  if (m.has_duplicates) {
    for (std::size_t i = 0; i < n; ++i) out.offsets[i + 1] = lists[m.unique_of[i]].size();
  } else {
    for (std::size_t u = 0; u < u_count; ++u) out.offsets[m.first[u] + 1] = lists[u].size();
  }
  for (std::size_t i = 0; i < n; ++i) out.offsets[i + 1] = adjacency_offset(std::uint64_t{out.offsets[i + 1]} + out.offsets[i]);
  out.indices.resize(out.offsets[n]);
#pragma omp parallel for schedule(static)
  for (std::int64_t u = 0; u < static_cast<std::int64_t>(u_count); ++u) {
    auto dst = out.indices.begin() + static_cast<std::ptrdiff_t>(out.offsets[m.first[u]]);
    const auto src = lists[static_cast<std::size_t>(u)];
    for (std::size_t j = 0; j < src.size(); ++j) dst[static_cast<std::ptrdiff_t>(j)] = m.first[src[j]];
    std::sort(dst, dst + static_cast<std::ptrdiff_t>(src.size()));
  }
  if (m.has_duplicates)
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t f = m.first[m.unique_of[i]];
      if (f != i)
        std::copy(out.indices.begin() + static_cast<std::ptrdiff_t>(out.offsets[f]),
                  out.indices.begin() + static_cast<std::ptrdiff_t>(out.offsets[f + 1]),
                  out.indices.begin() + static_cast<std::ptrdiff_t>(out.offsets[i]));
    }
  return out;
}

// The adjacency in input order: a unique point's representative (its first copy) keeps its
// neighbours' representatives; every other copy is adjacent to its representative only.
// Duplicates thus join their point's cluster's graph without changing anything else, and
// the relation stays symmetric.
Adjacency adjacency_to_input_order(const Adjacency& adj, const MortonOrder& m) {
  if (!m.has_duplicates) return to_input_order(adj, m);
  const std::size_t n = m.unique_of.size();
  const std::size_t u_count = m.first.size();
  std::vector<std::uint32_t> copies(u_count + 1, 0);  // CSR of the other copies of each point
  for (std::size_t i = 0; i < n; ++i)
    if (m.first[m.unique_of[i]] != i) ++copies[m.unique_of[i] + 1];
  for (std::size_t u = 0; u < u_count; ++u) copies[u + 1] += copies[u];
  std::vector<std::uint32_t> copy_list(copies[u_count]);
  {
    std::vector<std::uint32_t> cursor(copies.begin(), copies.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      if (m.first[m.unique_of[i]] != i) copy_list[cursor[m.unique_of[i]]++] = static_cast<std::uint32_t>(i);
  }
  Adjacency out;
  out.offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t u = m.unique_of[i];
    out.offsets[i + 1] =
        adjacency_offset(std::uint64_t{out.offsets[i]} + (m.first[u] == i ? adj[u].size() + (copies[u + 1] - copies[u]) : 1));
  }
  out.indices.resize(out.offsets[n]);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t u = m.unique_of[i];
    auto dst = out.indices.begin() + static_cast<std::ptrdiff_t>(out.offsets[i]);
    if (m.first[u] != i) {
      *dst = m.first[u];
      continue;
    }
    auto at = dst;
    for (std::uint32_t v : adj[u]) *at++ = m.first[v];
    for (std::uint32_t c = copies[u]; c < copies[u + 1]; ++c) *at++ = copy_list[c];
    std::sort(dst, at);
  }
  return out;
}

// The ring blocks just freed (28 bytes a point) would stay resident in the allocator's
// heaps: glibc trims a heap only above a threshold that follows its mmap threshold, which
// the large frees before have raised to megabytes. Given back now, the adjacency and the
// region growing that come next take their place: step 1's peak at 1M, above its input,
// went from 101 to 95 bytes a point (bench_step1, BM_Step1Sorted).
void give_back_freed_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

// run_step1; with `ring_mask`, the rings are given as its bits (ring_mask.hpp).
Step1Result run_step1_impl(const WorkingPoints& points, const Params& params, const Progress& progress,
                           detail::RingMask* ring_mask) {
  params.validate();
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i)
    if (!points.p[i].allFinite())
      throw InputError("", "point " + std::to_string(i) + " has a non-finite coordinate");
  if (n >= std::size_t{0xffffffffu}) throw InputError("", "too many points for 32-bit indices");
  const detail::ThreadCount thread_count(params.threads);
  Step1Result r;
  if (n == 0) return r;

  // Neighbours: order, duplicates, the cells of the search.
  auto t = Clock::now();
  MortonOrder m = morton_order(points.p);
  const std::size_t u_count = m.view.size();
  double prepare = seconds_since(t);
  t = Clock::now();
  // The unique points are in Morton order: neighbours from the grid's cells (exactly the
  // KD-tree's answer; the tree itself is built only if some point needs it).
  auto search = std::make_unique<const detail::CellNeighbours>(m.view, params.step1.k);
  prepare += seconds_since(t);

  // The fused pass, in blocks of points (dynamic schedule: border points cost more). Every
  // result depends only on the point, so any thread count gives the same bits. One point
  // in 8 is timed by part, to split the pass's wall time among neighbours, rings, normals.
  t = Clock::now();
  const double tolerance = position_tolerance(m.view);
  const int k = params.step1.k;
  constexpr std::size_t block = 1024;
  const std::size_t blocks = (u_count + block - 1) / block;
  std::vector<std::vector<std::uint32_t>> block_rings(blocks);
  std::vector<std::uint32_t> ring_size(u_count);
  std::vector<Eigen::Vector3f> normals_m(u_count);
  std::vector<float> variation_m(u_count);
  double part_knn = 0, part_ring = 0, part_normal = 0;
  // Per-thread buffers, allocated here and not in the parallel region (see ParallelError).
  // A cache line each: every point writes their vectors' headers, and two threads sharing a
  // line cost 5-10% of step 1 at 1M (2 threads), more or less as fields moved across lines.
  struct alignas(64) Buffers {
    std::vector<std::uint32_t> nb, ring;
    std::vector<float> d2;
    std::vector<Eigen::Vector3f> nb_pos;
    RingScratch scratch;
    detail::CellNeighbours::Scratch cells;
    SheetScratch sheets;
  };
  std::vector<Buffers> buffers(static_cast<std::size_t>(omp_get_max_threads()));
  for (Buffers& b : buffers) {
    b.nb.resize(static_cast<std::size_t>(k));
    b.d2.resize(static_cast<std::size_t>(k));
    b.nb_pos.resize(static_cast<std::size_t>(k));
    b.ring.reserve(static_cast<std::size_t>(k));
  }
  detail::ParallelError error;
  std::atomic<std::size_t> points_done{0};
  if (progress) progress("step 1", 0, u_count);
#pragma omp parallel reduction(+ : part_knn, part_ring, part_normal)
  {
    Buffers& buf = buffers[static_cast<std::size_t>(omp_get_thread_num())];
    std::vector<std::uint32_t>& nb = buf.nb;
    std::vector<float>& d2 = buf.d2;
    std::vector<Eigen::Vector3f>& nb_pos = buf.nb_pos;
    std::vector<std::uint32_t>& ring = buf.ring;
    RingScratch& scratch = buf.scratch;
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t b = 0; b < static_cast<std::int64_t>(blocks); ++b) error.run([&] {
      const std::size_t lo = static_cast<std::size_t>(b) * block, hi = std::min(u_count, lo + block);
      // Filled here and moved in at the end: the vectors' headers of consecutive blocks share
      // cache lines, and other threads fill the blocks next to this one.
      std::vector<std::uint32_t> out;
      out.reserve((hi - lo) * 7);
      for (std::size_t u = lo; u < hi; ++u) {
        const bool timed = (u & 7) == 0;
        const Clock::time_point t0 = timed ? Clock::now() : Clock::time_point{};
        const int queried = search->query(static_cast<std::uint32_t>(u), nb.data(), d2.data(), buf.cells);
        for (int j = 0; j < queried; ++j) nb_pos[static_cast<std::size_t>(j)] = m.view[nb[static_cast<std::size_t>(j)]];
        const std::size_t found = keep_own_sheet(m.view[u], std::span(nb_pos.data(), static_cast<std::size_t>(queried)),
                                                 std::span(nb.data(), static_cast<std::size_t>(queried)), buf.sheets);
        const std::span<const Eigen::Vector3f> neighbours(nb_pos.data(), found);
        const Clock::time_point t1 = timed ? Clock::now() : Clock::time_point{};
        local_delaunay_ring(m.view[u], neighbours, tolerance, ring, scratch);
        const Clock::time_point t2 = timed ? Clock::now() : Clock::time_point{};
        const LocalPlane plane = fit_local_plane(m.view[u], neighbours, ring);
        normals_m[u] = plane.normal.cast<float>();
        variation_m[u] = static_cast<float>(plane.variation());
        const std::size_t first = out.size();
        for (std::uint32_t j : ring) out.push_back(nb[j]);
        std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
        ring_size[u] = static_cast<std::uint32_t>(ring.size());
        if (timed) {
          const Clock::time_point t3 = Clock::now();
          part_knn += std::chrono::duration<double>(t1 - t0).count();
          part_ring += std::chrono::duration<double>(t2 - t1).count();
          part_normal += std::chrono::duration<double>(t3 - t2).count();
        }
      }
      block_rings[static_cast<std::size_t>(b)] = std::move(out);
      const std::size_t done = points_done.fetch_add(hi - lo, std::memory_order_relaxed) + (hi - lo);
      if (progress && omp_get_thread_num() == 0) progress("step 1", done, u_count);  // one thread only
    });
  }
  error.rethrow();
  if (progress) progress("step 1", u_count, u_count);
  search.reset();  // only the mapping to input order is needed from here on
  std::vector<Eigen::Vector3f>().swap(m.points);
  m.view = {};
  const double pass = seconds_since(t);
  const double parts = std::max(part_knn + part_ring + part_normal, 1e-300);

  // Rings and adjacency over the unique points.
  t = Clock::now();
  Adjacency rings_m;
  rings_m.offsets.assign(u_count + 1, 0);
  for (std::size_t u = 0; u < u_count; ++u)
    rings_m.offsets[u + 1] = adjacency_offset(std::uint64_t{rings_m.offsets[u]} + ring_size[u]);
  rings_m.indices.resize(rings_m.offsets[u_count]);
#pragma omp parallel for schedule(static)
  for (std::int64_t b = 0; b < static_cast<std::int64_t>(blocks); ++b) {
    auto& br = block_rings[static_cast<std::size_t>(b)];
    std::copy(br.begin(), br.end(), rings_m.indices.begin() + rings_m.offsets[static_cast<std::size_t>(b) * block]);
    std::vector<std::uint32_t>().swap(br);
  }
  std::vector<std::uint32_t>().swap(ring_size);
  give_back_freed_memory();
  Adjacency adjacency_m = symmetrise(rings_m);
  // The rings as bits over the adjacency while the regions grow: 28 bytes a point fewer at
  // step 1's peak (ring_mask.hpp); made again below unless the caller keeps the bits.
  detail::RingMask mask_m = detail::mask_rings(rings_m, adjacency_m);
  rings_m = Adjacency();
  double rings_time = seconds_since(t);

  // Region growing over the unique points (a parallel union-find: segmentation.cpp).
  t = Clock::now();
  if (progress) progress("region growing", 0, u_count);
  Clustering clusters_m = grow_regions(adjacency_m, normals_m, variation_m, params.step1.alpha_max_deg);
  split_long_clusters(adjacency_m, clusters_m);
  if (progress) progress("region growing", u_count, u_count);
  if (m.identity) {
    r.clustering = std::move(clusters_m);
  } else {
    r.clustering.label.resize(n);
    r.clustering.size.assign(clusters_m.count(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::int32_t c = clusters_m.label[m.unique_of[i]];
      r.clustering.label[i] = c;
      ++r.clustering.size[static_cast<std::size_t>(c)];  // duplicates counted: sizes match labels
    }
  }
  clusters_m = Clustering();
  const double growing_time = seconds_since(t);

  // Back to input order; each Morton-order array freed once mapped (peak memory). Points
  // already in Morton order (run_pipeline's) keep the arrays as they are.
  t = Clock::now();
  if (m.identity) {
    r.normals = std::move(normals_m);
    r.variation = std::move(variation_m);
  } else {
    r.normals.resize(n);
    r.variation.resize(n);
    for (std::size_t u = 0; u < u_count; ++u) {  // scattered writes: see to_input_order
      r.normals[m.first[u]] = normals_m[u];
      r.variation[m.first[u]] = variation_m[u];
    }
    if (m.has_duplicates)
      for (std::size_t i = 0; i < n; ++i) {
        r.normals[i] = normals_m[m.unique_of[i]];
        r.variation[i] = variation_m[m.unique_of[i]];
      }
    std::vector<Eigen::Vector3f>().swap(normals_m);
    std::vector<float>().swap(variation_m);
  }
  const double normals_time = seconds_since(t);
  t = Clock::now();
  if (m.identity) {
    if (ring_mask)
      *ring_mask = std::move(mask_m);
    else
      r.rings = detail::rings_of(adjacency_m, mask_m);
    r.adjacency = std::move(adjacency_m);
  } else {
    rings_m = detail::rings_of(adjacency_m, mask_m);
    mask_m = {};
    r.rings = to_input_order(rings_m, m);
    rings_m = Adjacency();
    if (m.has_duplicates) {
      r.first_copy.resize(n);
      for (std::size_t i = 0; i < n; ++i) r.first_copy[i] = m.first[m.unique_of[i]];
    }
    r.adjacency = adjacency_to_input_order(adjacency_m, m);
    adjacency_m = Adjacency();
    if (ring_mask) {  // the copies' rings are not in their adjacency: left out (ring_mask.hpp)
      *ring_mask = detail::mask_rings(r.rings, r.adjacency);
      r.rings = Adjacency();
    }
  }
  rings_time += seconds_since(t);

  // Neighbours and rings share one pass; each gets its measured share of it.
  r.timings.neighbours = prepare + pass * part_knn / parts;
  r.timings.rings = rings_time + pass * part_ring / parts;
  r.timings.normals = normals_time + pass * part_normal / parts;
  r.timings.region_growing = growing_time;
  return r;
}

}  // namespace

Step1Result run_step1(const WorkingPoints& points, const Params& params, const Progress& progress) {
  return run_step1_impl(points, params, progress, nullptr);
}

Step1Result detail::run_step1_masking_rings(const WorkingPoints& points, const Params& params, const Progress& progress,
                                            RingMask* ring_mask) {
  return run_step1_impl(points, params, progress, ring_mask);
}

}  // namespace sharplines
