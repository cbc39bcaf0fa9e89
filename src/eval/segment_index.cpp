#include "eval/segment_index.hpp"

#include "sharplines/error.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace sharplines::eval_detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
// Cells per axis stay below 2^20 so that a cell index (offset by one) packs into 21 bits.
constexpr double kMaxCellsPerAxis = double(1 << 20) - 8;

std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
  return std::uint64_t(x + 1) | (std::uint64_t(y + 1) << 21) | (std::uint64_t(z + 1) << 42);
}

std::size_t hash_of(std::uint64_t key, int bits) {
  return std::size_t((key * 0x9E3779B97F4A7C15ull) >> (64 - bits));
}

// Number of pieces a segment of length `len` is cut into so that pieces are <= step.
std::uint64_t pieces(double len, double step) {
  return len > 0 ? std::max<std::uint64_t>(1, std::uint64_t(std::ceil(len / step))) : 0;
}

template <class F>
void for_each_sample(const std::vector<Segment>& segments, double step, F&& f) {
  for (std::uint32_t s = 0; s < segments.size(); ++s) {
    const Segment& seg = segments[s];
    const std::uint64_t n = pieces(seg.d.norm(), step);
    if (n == 0) {
      f(seg.a, s);
      continue;
    }
    for (std::uint64_t i = 0; i <= n; ++i) f(Vec3(seg.a + (double(i) / double(n)) * seg.d), s);
  }
}

}  // namespace

struct SegmentIndex::Kd {
  struct Cloud {
    std::vector<Vec3> p;
    std::size_t kdtree_get_point_count() const { return p.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const { return p[i][int(dim)]; }
    template <class B>
    bool kdtree_get_bbox(B&) const { return false; }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, std::uint32_t>;

  Cloud cloud;
  std::vector<std::uint32_t> owner;  // per sample: its segment
  std::unique_ptr<Tree> tree;
};

SegmentIndex::~SegmentIndex() = default;

SegmentIndex::SegmentIndex(std::vector<Segment> segments, double tolerance, double step,
                           double max_samples)
    : segments_(std::move(segments)), tolerance_(tolerance), step_(step) {
  if (segments_.empty()) return;
  double samples = 0, length = 0;
  Vec3 lo = segments_[0].a, hi = lo;
  for (const Segment& s : segments_) {
    const double len = s.d.norm();
    length += len;
    samples += double(pieces(len, step_)) + 1;
    lo = lo.cwiseMin(s.a).cwiseMin(s.a + s.d);
    hi = hi.cwiseMax(s.a).cwiseMax(s.a + s.d);
  }
  if (samples > max_samples)
    throw InputError("", "tolerance " + std::to_string(tolerance_) + " is too small for lines of total length " +
                             std::to_string(length) + " (more than " + std::to_string(std::int64_t(max_samples)) +
                             " samples)");
  origin_ = lo;
  // Cells of twice (tolerance + step/2): the 2x2x2 block of cells on the side of the query
  // within its cell holds every sample within tolerance + step/2 of it (8 lookups, not 27).
  // Past 2^20 cells per axis they grow instead (slower, still exact).
  cell_ = std::max(2 * tolerance_ + step_, (hi - lo).maxCoeff() / kMaxCellsPerAxis);
  inverse_cell_ = 1.0 / cell_;
  for (int k = 0; k < 3; ++k) cells_[k] = std::int64_t(std::floor((hi[k] - lo[k]) * inverse_cell_)) + 1;

  std::vector<std::pair<std::uint64_t, std::uint32_t>> entries;
  entries.reserve(std::size_t(length / cell_ * 2) + segments_.size());
  std::uint64_t previous = kEmpty;
  std::uint32_t previous_segment = ~std::uint32_t{0};
  for_each_sample(segments_, step_, [&](const Vec3& p, std::uint32_t s) {
    bool inside = false;
    const std::uint64_t key = cell_key(p, inside, false);
    if (key == previous && s == previous_segment) return;
    entries.emplace_back(key, s);
    previous = key;
    previous_segment = s;
  });
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());

  std::vector<std::uint64_t> keys;
  cell_segments_.reserve(entries.size());
  for (const auto& [key, s] : entries) {
    if (keys.empty() || keys.back() != key) {
      keys.push_back(key);
      cell_begin_.push_back(cell_segments_.size());
    }
    cell_segments_.push_back(s);
  }
  cell_begin_.push_back(cell_segments_.size());

  int bits = 4;
  while ((std::size_t{1} << bits) < 2 * keys.size()) ++bits;
  hash_keys_.assign(std::size_t{1} << bits, kEmpty);
  hash_slot_.assign(std::size_t{1} << bits, 0);
  const std::size_t mask = hash_keys_.size() - 1;
  for (std::uint32_t c = 0; c < keys.size(); ++c) {
    std::size_t h = hash_of(keys[c], bits);
    while (hash_keys_[h] != kEmpty) h = (h + 1) & mask;
    hash_keys_[h] = keys[c];
    hash_slot_[h] = c;
  }
  stamp_.assign(segments_.size(), 0);
}

std::uint64_t SegmentIndex::cell_key(const Vec3& q, bool& inside, bool block) const {
  std::int64_t c[3];
  for (int k = 0; k < 3; ++k) {
    const double u = (q[k] - origin_[k]) * inverse_cell_;
    // Range first (written so that NaN fails it too), then a floor by truncation: std::floor
    // is a libm call without SSE4.1, and this runs for every sample.
    if (!(u >= -1.0 && u < double(cells_[k]) + 1.0)) {
      inside = false;
      return kEmpty;
    }
    std::int64_t f = std::int64_t(u + 1.0) - 1;  // u + 1 >= 0: truncation is floor
    if (block && u - double(f) < 0.5) f -= 1;   // the block's lower cell: the query's or the one below
    if (f < -1) {
      inside = false;
      return kEmpty;
    }
    c[k] = f;
  }
  inside = true;
  return pack(c[0], c[1], c[2]);
}

const std::uint32_t* SegmentIndex::find_cell(std::uint64_t key, std::uint32_t& count) const {
  const int bits = std::countr_zero(hash_keys_.size());
  const std::size_t mask = hash_keys_.size() - 1;
  for (std::size_t h = hash_of(key, bits);; h = (h + 1) & mask) {
    if (hash_keys_[h] == kEmpty) {
      count = 0;
      return nullptr;
    }
    if (hash_keys_[h] == key) {
      const std::uint32_t c = hash_slot_[h];
      count = std::uint32_t(cell_begin_[c + 1] - cell_begin_[c]);
      return cell_segments_.data() + cell_begin_[c];
    }
  }
}

void SegmentIndex::gather(std::uint64_t key) {
  if (++stamp_now_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stamp_now_ = 1;
  }
  candidates_.clear();
  const std::int64_t mask21 = (1 << 21) - 1;
  const std::int64_t x = std::int64_t(key & mask21) - 1, y = std::int64_t((key >> 21) & mask21) - 1,
                     z = std::int64_t((key >> 42) & mask21) - 1;
  for (std::int64_t dz = 0; dz <= 1; ++dz) {
    if (z + dz < 0 || z + dz >= cells_[2]) continue;
    for (std::int64_t dy = 0; dy <= 1; ++dy) {
      if (y + dy < 0 || y + dy >= cells_[1]) continue;
      for (std::int64_t dx = 0; dx <= 1; ++dx) {
        if (x + dx < 0 || x + dx >= cells_[0]) continue;
        std::uint32_t count = 0;
        const std::uint32_t* list = find_cell(pack(x + dx, y + dy, z + dz), count);
        for (std::uint32_t i = 0; i < count; ++i) {
          if (stamp_[list[i]] == stamp_now_) continue;
          stamp_[list[i]] = stamp_now_;
          candidates_.push_back(list[i]);
        }
      }
    }
  }
}

double SegmentIndex::distance(const Vec3& q) {
  if (segments_.empty()) return kInf;
  if (!q.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  bool inside = false;
  const std::uint64_t key = cell_key(q, inside, true);
  double best2 = kInf;
  if (inside) {
    if (!cached_valid_ || key != cached_key_) {
      gather(key);
      cached_key_ = key;
      cached_valid_ = true;
    }
    for (std::uint32_t s : candidates_) best2 = std::min(best2, segment_distance2(segments_[s], q));
  }
  // Any segment closer than this has a sample (<= step/2 from it) in the block gathered.
  const double sure = 0.5 * (cell_ - step_);
  if (best2 <= sure * sure) return std::sqrt(best2);
  return fallback(q, best2);
}

namespace {

// k-d tree visitor: measures the segment of every sample it is offered and keeps shrinking
// the search radius to (best segment distance + step/2), beyond which no sample can belong
// to a closer segment. One traversal, exact.
struct NearestSegment {
  const std::vector<Segment>& segments;
  const std::vector<std::uint32_t>& owner;
  const Vec3& q;
  double half_step;
  double best2;
  double bound2;
  std::uint32_t best_segment;

  void tighten() {
    const double r = std::sqrt(best2) + half_step;
    bound2 = r * r * (1 + 1e-9) + 1e-300;
  }
  bool full() const { return true; }
  double worstDist() const { return bound2; }
  bool addPoint(double, std::uint32_t i) {
    const double d2 = segment_distance2(segments[owner[i]], q);
    if (d2 < best2) {
      best2 = d2;
      best_segment = owner[i];
      tighten();
    }
    return true;
  }
};

}  // namespace

double SegmentIndex::fallback(const Vec3& q, double best2) {
  if (!kd_) {
    kd_ = std::make_unique<Kd>();
    for_each_sample(segments_, step_, [&](const Vec3& p, std::uint32_t s) {
      kd_->cloud.p.push_back(p);
      kd_->owner.push_back(s);
    });
    kd_->tree = std::make_unique<Kd::Tree>(3, kd_->cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  }
  // Consecutive far queries usually share their nearest segment: starting from it bounds
  // the search tightly from the first node on.
  if (last_fallback_ < segments_.size()) best2 = std::min(best2, segment_distance2(segments_[last_fallback_], q));
  NearestSegment visitor{segments_, kd_->owner, q, 0.5 * step_, best2, kInf, last_fallback_};
  if (std::isfinite(best2)) visitor.tighten();
  kd_->tree->findNeighbors(visitor, q.data(), nanoflann::SearchParams());
  last_fallback_ = visitor.best_segment;
  return std::sqrt(visitor.best2);
}

}  // namespace sharplines::eval_detail
