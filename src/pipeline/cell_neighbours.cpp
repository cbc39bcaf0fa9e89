#include "pipeline/cell_neighbours.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sharplines::detail {

namespace {

constexpr std::uint32_t grid_max = 2097151;  // the last cell of a level-0 axis

// squared distance as nanoflann's L2_Simple_Adaptor sums it (query minus point, in float)
float nanoflann_d2(const Eigen::Vector3f& q, const Eigen::Vector3f& x) {
  float d2 = 0.0f;
  for (int a = 0; a < 3; ++a) {
    const float d = q[a] - x[a];
    d2 += d * d;
  }
  return d2;
}

// The k-th neighbour distance of a few points, bounded from above by the k nearest among
// their 2 x 64 neighbours in the Morton order: a cheap estimate of the neighbourhood
// radius, which only sets the cell size (the answers do not depend on it).
double typical_kth_distance(std::span<const Eigen::Vector3f> p, int k) {
  const std::size_t n = p.size(), window = 64, samples = std::min<std::size_t>(n, 512);
  std::vector<double> radius;
  std::vector<float> d2;
  for (std::size_t t = 0; t < samples; ++t) {
    const std::size_t i = t * n / samples;
    d2.clear();
    for (std::size_t j = i > window ? i - window : 0; j < std::min(n, i + window + 1); ++j)
      if (j != i) d2.push_back(nanoflann_d2(p[i], p[j]));
    if (d2.size() < static_cast<std::size_t>(k)) continue;
    std::nth_element(d2.begin(), d2.begin() + (k - 1), d2.end());
    radius.push_back(std::sqrt(static_cast<double>(d2[static_cast<std::size_t>(k - 1)])));
  }
  if (radius.empty()) return 0.0;
  std::nth_element(radius.begin(), radius.begin() + static_cast<std::ptrdiff_t>(radius.size() / 2), radius.end());
  // The median: windows overestimate, but cells below the k-th distance send points to the
  // 125. 1M cylinders: the lower quartile sent 11.5% there (70 candidates a point), the
  // median none (280 candidates, one level up), and ran 25% faster; the cube is unchanged.
  return radius[radius.size() / 2];
}

}  // namespace

CellNeighbours::CellNeighbours(std::span<const Eigen::Vector3f> points, int k)
    : p_(points), k_(k), grid_(MortonGrid::of(points)) {
  const std::size_t n = p_.size();
  if (n < 2 || k < 1) return;
  const double r = typical_kth_distance(p_, k);
  if (!(r > 0.0) || !(grid_.scale > 0.0)) return;
  int level = 0;  // the smallest cell side of at least r
  while (level < 20 && std::ldexp(1.0, level) / grid_.scale < r) ++level;
  const int shift = 3 * level;
  std::uint64_t previous = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t code = grid_.code(p_[i]);
    if (i > 0 && code < previous) {  // not in Morton order: every query to the tree
      cell_key_.clear();
      cell_begin_.clear();
      return;
    }
    previous = code;
    const std::uint64_t key = code >> shift;
    if (cell_key_.empty() || cell_key_.back() != key) {
      cell_key_.push_back(key);
      cell_begin_.push_back(static_cast<std::uint32_t>(i));
    }
  }
  cell_begin_.push_back(static_cast<std::uint32_t>(n));
  cell_key_.shrink_to_fit();
  cell_begin_.shrink_to_fit();
  level_ = level;
}

CellNeighbours::~CellNeighbours() = default;

const NeighbourSearch& CellNeighbours::tree() const {
  std::call_once(tree_once_, [&] { tree_ = std::make_unique<NeighbourSearch>(p_); });
  return *tree_;
}

std::size_t CellNeighbours::cell_start(std::uint64_t key) const {
  return static_cast<std::size_t>(std::lower_bound(cell_key_.begin(), cell_key_.end(), key) - cell_key_.begin());
}

void CellNeighbours::gather(std::uint64_t cell, const std::uint32_t c[3], int reach, Scratch& s) const {
  s.cell = cell;
  s.x.clear();
  s.y.clear();
  s.z.clear();
  s.index.clear();
  const std::uint32_t last = grid_max >> level_;
  const double side = std::ldexp(1.0, level_) / grid_.scale;
  for (int a = 0; a < 3; ++a) {
    // No point lies outside the grid, so a block at its edge has nothing beyond it there.
    const std::int64_t below = static_cast<std::int64_t>(c[a]) - reach, above = static_cast<std::int64_t>(c[a]) + reach + 1;
    s.bound_lo[a] = below >= 1 ? grid_.lo[a] + static_cast<double>(below) * side : -std::numeric_limits<double>::infinity();
    s.bound_hi[a] = above <= last ? grid_.lo[a] + static_cast<double>(above) * side : std::numeric_limits<double>::infinity();
  }
  std::uint32_t d[3];
  for (int dz = -reach; dz <= reach; ++dz)
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        const int off[3] = {dx, dy, dz};
        bool inside = true;
        for (int a = 0; a < 3; ++a) {
          const std::int64_t v = static_cast<std::int64_t>(c[a]) + off[a];
          inside = inside && v >= 0 && v <= last;
          d[a] = static_cast<std::uint32_t>(v);
        }
        if (!inside) continue;
        const std::uint64_t key = interleave(d[0], d[1], d[2]);
        const std::size_t j = cell_start(key);
        if (j == cell_key_.size() || cell_key_[j] != key) continue;
        for (std::uint32_t i = cell_begin_[j]; i < cell_begin_[j + 1]; ++i) {
          s.x.push_back(p_[i].x());
          s.y.push_back(p_[i].y());
          s.z.push_back(p_[i].z());
          s.index.push_back(i);
        }
      }
}

// The k smallest (d2, index) pairs among s's candidates, i excluded (TieBreakingResultSet),
// if they are provably the k nearest of all points; else -1. bound2: a d2 the k-th nearest
// is known not to exceed (candidates beyond it are skipped unsorted); -2 when fewer than k
// candidates are within it.
int CellNeighbours::select(std::uint32_t i, int want, float bound2, std::uint32_t* index, float* dist2,
                           Scratch& s) const {
  const Eigen::Vector3f& q = p_[i];
  const std::size_t m = s.index.size();
  s.top.resize(static_cast<std::size_t>(want));
  // The k smallest (d2, index) pairs as one 64-bit key each: the bits of a non-negative
  // float order as its value, so (d2, index) order is integer order (TieBreakingResultSet's).
  std::uint64_t* top = s.top.data();
  int count = 0;
  // Keys above (bound2, any index) never enter: most candidates (about 26 of 170 pass on
  // the 1M cube). Their positions are dropped first without a branch (whether one passes
  // is a coin toss the predictor loses), keeping the order of the others, so the insertion
  // below sees the same keys in the same order; the key is made only for those. The
  // distances are summed as nanoflann's L2_Simple_Adaptor does (query minus point, in
  // float, x then y then z; 0 + dx^2 is dx^2).
  const std::uint32_t bound_bits = std::bit_cast<std::uint32_t>(bound2);
  s.d2.resize(m);
  s.near.resize(m);
  float* d2 = s.d2.data();
  std::uint32_t* near = s.near.data();
  std::uint32_t near_count = 0;
  std::uint32_t c = 0;
#if defined(__SSE2__)
  // Four candidates at a time (float <= is bit <= here: d2 >= +0, bound2 >= +0, neither
  // NaN). 1M cube, 1 thread, perf samples: select -6% (-15% of its instructions); a
  // branch skipping the groups with none within the bound had fewer instructions still but
  // was 20% slower than the scalar loop (mispredicted).
  {
    const __m128 qx = _mm_set1_ps(q.x()), qy = _mm_set1_ps(q.y()), qz = _mm_set1_ps(q.z());
    const __m128 bound = _mm_set1_ps(bound2);
    for (; c + 4 <= m; c += 4) {
      const __m128 dx = _mm_sub_ps(qx, _mm_loadu_ps(s.x.data() + c));
      const __m128 dy = _mm_sub_ps(qy, _mm_loadu_ps(s.y.data() + c));
      const __m128 dz = _mm_sub_ps(qz, _mm_loadu_ps(s.z.data() + c));
      const __m128 sum = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
      _mm_storeu_ps(d2 + c, sum);
      const auto pass = static_cast<std::uint32_t>(_mm_movemask_ps(_mm_cmple_ps(sum, bound)));
      near[near_count] = c;
      near_count += pass & 1;
      near[near_count] = c + 1;
      near_count += pass >> 1 & 1;
      near[near_count] = c + 2;
      near_count += pass >> 2 & 1;
      near[near_count] = c + 3;
      near_count += pass >> 3;
    }
  }
#endif
  for (; c < m; ++c) {
    const float dx = q.x() - s.x[c], dy = q.y() - s.y[c], dz = q.z() - s.z[c];
    float sum = 0.0f;
    sum += dx * dx;
    sum += dy * dy;
    sum += dz * dz;
    d2[c] = sum;
    near[near_count] = c;
    near_count += std::bit_cast<std::uint32_t>(sum) <= bound_bits;
  }
  std::uint64_t worst = std::uint64_t{bound_bits} << 32 | 0xffffffffu;  // no index reaches 2^32 - 1
  for (std::uint32_t t = 0; t < near_count; ++t) {
    const std::uint32_t at_c = near[t];
    if (s.index[at_c] == i) continue;  // i itself: once a query
    const std::uint64_t key = std::uint64_t{std::bit_cast<std::uint32_t>(d2[at_c])} << 32 | s.index[at_c];
    if (key >= worst) continue;
    int at = count == want ? want - 1 : count++;
    for (; at > 0 && key < top[at - 1]; --at) top[at] = top[at - 1];
    top[at] = key;
    if (count == want) worst = top[want - 1];
  }
  if (count < want) return bound2 == std::numeric_limits<float>::infinity() ? -1 : -2;
  for (int j = 0; j < count; ++j) {
    dist2[j] = std::bit_cast<float>(static_cast<std::uint32_t>(top[j] >> 32));
    index[j] = static_cast<std::uint32_t>(top[j]);
  }
  // Every point outside the block is at least `clearance` from q. The margins cover the
  // rounding of the cell boundaries (1e-4 of a cell) and of the float distances (1e-5).
  double clearance = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
    clearance = std::min({clearance, static_cast<double>(q[a]) - s.bound_lo[a], s.bound_hi[a] - static_cast<double>(q[a])});
  clearance -= 1e-4 * std::ldexp(1.0, level_) / grid_.scale;
  return std::sqrt(static_cast<double>(dist2[want - 1])) * (1.0 + 1e-5) < clearance ? count : -1;
}

int CellNeighbours::query(std::uint32_t i, std::uint32_t* index, float* dist2, Scratch& s) const {
  const std::size_t n = p_.size();
  const int want = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(k_, 0)), n ? n - 1 : 0));
  if (want == 0) return 0;
  if (level_ >= 0) {
    std::uint32_t c[3];
    for (int a = 0; a < 3; ++a) c[a] = grid_.cell(p_[i][a], a) >> level_;
    const std::uint64_t cell = interleave(c[0], c[1], c[2]);
    if (cell != s.cell) gather(cell, c, 1, s);
    // The k nearest of the last point queried lie within its k-th distance of it, so this
    // point's k nearest lie within that plus the step between them (rounding covered by 1e-5).
    float bound2 = std::numeric_limits<float>::infinity(), guess2 = bound2;
    if (s.last < n) {
      const double step = (p_[s.last] - p_[i]).cast<double>().norm();
      const double r = (s.last_kth + step) * (1.0 + 1e-5), g = s.last_kth * 1.05 + 0.1 * step;
      bound2 = static_cast<float>(r * r);
      guess2 = static_cast<float>(std::min(g, r) * std::min(g, r));
    }
    int found = select(i, want, guess2, index, dist2, s);
    if (found == -2 && guess2 != bound2) found = select(i, want, bound2, index, dist2, s);
    if (found == -2)
      found = select(i, want, std::numeric_limits<float>::infinity(), index, dist2, s);
    if (found >= 0) {
      s.last = i;
      s.last_kth = std::sqrt(static_cast<double>(dist2[want - 1]));
      return found;
    }
    // A sparse spot: the 5 x 5 x 5 cells around, gathered once for all the points of this
    // cell that need them.
    if (!s.wide) s.wide = std::make_unique<Scratch>();
    Scratch& wide = *s.wide;
    if (cell != wide.cell) gather(cell, c, 2, wide);
    const int wide_found = select(i, want, std::numeric_limits<float>::infinity(), index, dist2, wide);
    if (wide_found >= 0) return wide_found;
  }
  tree_queries_.fetch_add(1, std::memory_order_relaxed);
  return tree().query(i, k_, index, dist2);
}

}  // namespace sharplines::detail
