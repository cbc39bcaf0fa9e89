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
  std::vector<std::pair<std::uint32_t, double>> matches;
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
  // A cell must hold every sample within tolerance + step/2 of a query in the 27 cells
  // around it; past 2^20 cells per axis they grow instead (slower, still exact).
  cell_ = std::max(tolerance_ + step_, (hi - lo).maxCoeff() / kMaxCellsPerAxis);
  for (int k = 0; k < 3; ++k) cells_[k] = std::int64_t(std::floor((hi[k] - lo[k]) / cell_)) + 1;

  std::vector<std::pair<std::uint64_t, std::uint32_t>> entries;
  entries.reserve(std::size_t(length / cell_ * 2) + segments_.size());
  std::uint64_t previous = kEmpty;
  std::uint32_t previous_segment = ~std::uint32_t{0};
  for_each_sample(segments_, step_, [&](const Vec3& p, std::uint32_t s) {
    bool inside = false;
    const std::uint64_t key = cell_key(p, inside);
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

std::uint64_t SegmentIndex::cell_key(const Vec3& q, bool& inside) const {
  std::int64_t c[3];
  for (int k = 0; k < 3; ++k) {
    const double f = std::floor((q[k] - origin_[k]) / cell_);
    // Written so that NaN lands outside too.
    if (!(f >= -1.0 && f <= double(cells_[k]))) {
      inside = false;
      return kEmpty;
    }
    c[k] = std::int64_t(f);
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
  for (std::int64_t dz = -1; dz <= 1; ++dz) {
    if (z + dz < 0 || z + dz >= cells_[2]) continue;
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      if (y + dy < 0 || y + dy >= cells_[1]) continue;
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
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
  const std::uint64_t key = cell_key(q, inside);
  double best2 = kInf;
  if (inside) {
    if (!cached_valid_ || key != cached_key_) {
      gather(key);
      cached_key_ = key;
      cached_valid_ = true;
    }
    for (std::uint32_t s : candidates_) best2 = std::min(best2, segment_distance2(segments_[s], q));
  }
  // Any segment closer than this has a sample (<= step/2 from it) in the 27 cells gathered.
  const double sure = cell_ - 0.5 * step_;
  if (best2 <= sure * sure) return std::sqrt(best2);
  return fallback(q, best2);
}

double SegmentIndex::fallback(const Vec3& q, double best2) {
  if (!kd_) {
    kd_ = std::make_unique<Kd>();
    for_each_sample(segments_, step_, [&](const Vec3& p, std::uint32_t s) {
      kd_->cloud.p.push_back(p);
      kd_->owner.push_back(s);
    });
    kd_->tree = std::make_unique<Kd::Tree>(3, kd_->cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  }
  std::uint32_t nearest = 0;
  double nearest2 = 0;
  kd_->tree->knnSearch(q.data(), 1, &nearest, &nearest2);
  // The nearest segment (distance <= that of the nearest sample) has a sample within its
  // distance + step/2: collect those and measure their segments exactly.
  const double r = std::sqrt(nearest2) + 0.5 * step_;
  const double r2 = r * r * (1 + 1e-9) + 1e-300;
  kd_->tree->radiusSearch(q.data(), r2, kd_->matches, nanoflann::SearchParams(32, 0, false));
  best2 = std::min(best2, segment_distance2(segments_[kd_->owner[nearest]], q));
  for (const auto& [i, d2] : kd_->matches) best2 = std::min(best2, segment_distance2(segments_[kd_->owner[i]], q));
  return std::sqrt(best2);
}

}  // namespace sharplines::eval_detail
