#include "sharplines/subset.hpp"

#include "sharplines/normals.hpp"
#include "sharplines/segmentation.hpp"

#include "pipeline/ring_mask.hpp"

#include <algorithm>
#include <span>
#include <stdexcept>
#include <utility>

namespace sharplines {
namespace {

constexpr std::uint32_t dropped = ~0u;

// The lists of the kept points, without the entries of dropped points, renumbered, made in
// place: entry and offset k of the result are written only once their old places (at k or
// after) have been read. Renumbering keeps the order, so sorted lists stay sorted. `changed`
// (when given) receives the kept points whose list lost an entry. Capacity is kept (a
// shrink would copy).
void restrict_lists(Adjacency& lists, const std::vector<std::uint8_t>& keep, const std::vector<std::uint32_t>& new_index,
                    std::vector<std::uint32_t>* changed) {
  const std::size_t n = lists.size();
  std::uint32_t old_begin = lists.offsets[0];
  std::uint32_t w = 0;  // entries written
  std::size_t s = 0;    // kept points so far
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t old_end = lists.offsets[i + 1];  // read before offsets[s + 1 <= i + 1] is written
    if (keep[i]) {
      const std::uint32_t start = w;
      for (std::uint32_t e = old_begin; e < old_end; ++e)
        if (const std::uint32_t j = new_index[lists.indices[e]]; j != dropped) lists.indices[w++] = j;
      if (changed && w - start != old_end - old_begin) changed->push_back(static_cast<std::uint32_t>(s));
      lists.offsets[++s] = w;
    }
    old_begin = old_end;
  }
  lists.offsets.resize(s + 1);
  lists.indices.resize(w);
}

}  // namespace

Step1Subset restrict_step1(const WorkingPoints& points, const Step1Result& step1,
                           const std::vector<std::uint8_t>& keep, bool regrow, double alpha_max_deg) {
  WorkingPoints positions = points;
  Step1Result copy;
  copy.rings = step1.rings;
  copy.adjacency = step1.adjacency;
  copy.normals = step1.normals;
  copy.variation = step1.variation;
  copy.clustering = step1.clustering;
  return restrict_step1_taking_lists(positions, copy, keep, regrow, alpha_max_deg);
}

namespace {

// restrict_lists of an adjacency and its ring bits together (ring_mask.hpp), in place the
// same way: bit k is written once bits k and after of its old place have been read.
// `changed` receives the kept points whose ring (its set bits) lost an entry.
void restrict_masked(Adjacency& lists, detail::RingMask& mask, const std::vector<std::uint8_t>& keep,
                     const std::vector<std::uint32_t>& new_index, std::vector<std::uint32_t>* changed) {
  const std::size_t n = lists.size();
  std::uint32_t old_begin = lists.offsets[0];
  std::uint32_t w = 0;  // entries written
  std::size_t s = 0;    // kept points so far
  std::size_t ring_entries = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t old_end = lists.offsets[i + 1];
    if (keep[i]) {
      bool lost = false;
      for (std::uint32_t e = old_begin; e < old_end; ++e) {
        const bool in_ring = mask.test(e);
        if (const std::uint32_t j = new_index[lists.indices[e]]; j != dropped) {
          lists.indices[w] = j;
          mask.set(w++, in_ring);
          ring_entries += in_ring;
        } else {
          lost = lost || in_ring;
        }
      }
      if (changed && lost) changed->push_back(static_cast<std::uint32_t>(s));
      lists.offsets[++s] = w;
    }
    old_begin = old_end;
  }
  lists.offsets.resize(s + 1);
  lists.indices.resize(w);
  mask.bits.resize((std::size_t{w} + 63) / 64);
  if (w % 64 != 0) mask.bits.back() &= (std::uint64_t{1} << (w % 64)) - 1;  // no stale bits past the end
  mask.entries = ring_entries;
}

// restrict_step1_taking_lists (`mask` null), or restrict_step1_masked (`first_copy` and
// `set_aside` then given too).
Step1Subset restrict_impl(WorkingPoints& points, Step1Result& step1, detail::RingMask* mask,
                          const std::vector<std::uint8_t>& keep, bool regrow, double alpha_max_deg,
                          const std::vector<std::uint32_t>* first_copy, detail::SetAside* set_aside) {
  const std::size_t n = points.size();
  if (keep.size() != n || (!mask && step1.rings.size() != n) || step1.adjacency.size() != n ||
      step1.normals.size() != n || step1.variation.size() != n || step1.clustering.label.size() != n)
    throw std::invalid_argument("restrict_step1: points, step 1 products and keep flags differ in size");
  Step1Subset sub;
  // The points whose ring lost members (to outliers), for the refit below.
  std::vector<std::uint32_t> ring_changed;
  {
    std::vector<std::uint32_t> new_index(n, dropped);  // freed before the regrowth (peak memory)
    sub.original.reserve(static_cast<std::size_t>(std::count(keep.begin(), keep.end(), std::uint8_t{1})));
    for (std::size_t i = 0; i < n; ++i)
      if (keep[i]) {
        new_index[i] = static_cast<std::uint32_t>(sub.original.size());
        sub.original.push_back(static_cast<std::uint32_t>(i));
      }
    if (mask) {
      restrict_masked(step1.adjacency, *mask, keep, new_index, regrow ? &ring_changed : nullptr);
    } else {
      restrict_lists(step1.rings, keep, new_index, regrow ? &ring_changed : nullptr);
      restrict_lists(step1.adjacency, keep, new_index, nullptr);
    }
  }
  const std::size_t m = sub.original.size();
  sub.step1.rings = std::exchange(step1.rings, Adjacency());
  sub.step1.adjacency = std::exchange(step1.adjacency, Adjacency());
  // The positions in place too: original[s] >= s, so each is read before it is overwritten.
  sub.points.origin = points.origin;
  // The whole cloud's box: a subset of points in Morton order is in the order of its grid,
  // not of the subset's own (types.hpp), and the range searches after take that grid.
  sub.points.whole_lo = points.whole_lo;
  sub.points.whole_hi = points.whole_hi;
  if (!sub.points.has_whole_box())
    for (const Eigen::Vector3f& x : points.p) {
      sub.points.whole_lo = sub.points.whole_lo.cwiseMin(x);
      sub.points.whole_hi = sub.points.whole_hi.cwiseMax(x);
    }
  sub.points.p = std::move(points.p);
  points.p = {};
  if (mask) {
    // The normals and variation in place too, the dropped points' set aside first (a copy's
    // are its first's: not kept twice).
    for (std::size_t i = 0; i < n; ++i)
      if (!keep[i] && (first_copy->empty() || (*first_copy)[i] == i))
        set_aside->dropped.add(static_cast<std::uint32_t>(i), step1.normals[i], step1.variation[i]);
    for (std::size_t s = 0; s < m; ++s) {
      sub.points.p[s] = sub.points.p[sub.original[s]];
      step1.normals[s] = step1.normals[sub.original[s]];
      step1.variation[s] = step1.variation[sub.original[s]];
    }
    step1.normals.resize(m);  // the capacity stays: a shrink would copy
    step1.variation.resize(m);
    sub.step1.normals = std::move(step1.normals);
    sub.step1.variation = std::move(step1.variation);
  } else {
    sub.step1.normals.resize(m);
    sub.step1.variation.resize(m);
    for (std::size_t s = 0; s < m; ++s) {
      sub.points.p[s] = sub.points.p[sub.original[s]];
      sub.step1.normals[s] = step1.normals[sub.original[s]];
      sub.step1.variation[s] = step1.variation[sub.original[s]];
    }
  }
  sub.points.p.resize(m);

  Clustering& c = sub.step1.clustering;
  if (regrow) {
    // Points that lost ring members (to outliers) get the normal of their remaining ring:
    // a stray point in a ring tilts its plane.
    std::vector<std::uint32_t> ring;
    for (std::uint32_t a : ring_changed) {
      if (mask) {  // the ring's entries, in their order, from the bits
        ring.clear();
        for (std::uint32_t e = sub.step1.adjacency.offsets[a]; e < sub.step1.adjacency.offsets[a + 1]; ++e)
          if (mask->test(e)) ring.push_back(sub.step1.adjacency.indices[e]);
      }
      const LocalPlane plane =
          fit_local_plane(sub.points.p[a], sub.points.p, mask ? std::span<const std::uint32_t>(ring) : sub.step1.rings[a]);
      if (mask) set_aside->refitted.add(sub.original[a], sub.step1.normals[a], sub.step1.variation[a]);
      sub.step1.normals[a] = plane.normal.cast<float>();
      sub.step1.variation[a] = static_cast<float>(plane.variation());
    }
    if (mask) step1.clustering = Clustering();  // not read again (peak memory: 4 bytes a point)
    c = grow_regions(sub.step1.adjacency, sub.step1.normals, sub.step1.variation, alpha_max_deg);
    split_long_clusters(sub.step1.adjacency, c);
    return sub;
  }
  std::vector<std::int32_t> new_label(step1.clustering.count(), -1);
  c.label.resize(m);
  for (std::size_t s = 0; s < m; ++s) {
    std::int32_t& l = new_label[static_cast<std::size_t>(step1.clustering.label[sub.original[s]])];
    if (l < 0) l = 0;  // marked used; numbered below, in the old order
  }
  std::int32_t next = 0;
  for (std::int32_t& l : new_label)
    if (l >= 0) l = next++;
  c.size.assign(static_cast<std::size_t>(next), 0);
  for (std::size_t s = 0; s < m; ++s) {
    c.label[s] = new_label[static_cast<std::size_t>(step1.clustering.label[sub.original[s]])];
    ++c.size[static_cast<std::size_t>(c.label[s])];
  }
  if (mask) step1.clustering = Clustering();
  return sub;
}

}  // namespace

Step1Subset restrict_step1_taking_lists(WorkingPoints& points, Step1Result& step1,
                                        const std::vector<std::uint8_t>& keep, bool regrow, double alpha_max_deg) {
  return restrict_impl(points, step1, nullptr, keep, regrow, alpha_max_deg, nullptr, nullptr);
}

Step1Subset detail::restrict_step1_masked(WorkingPoints& points, Step1Result& step1, RingMask& mask,
                                          const std::vector<std::uint8_t>& keep,
                                          const std::vector<std::uint32_t>& first_copy, bool regrow,
                                          double alpha_max_deg, SetAside& set_aside) {
  return restrict_impl(points, step1, &mask, keep, regrow, alpha_max_deg, &first_copy, &set_aside);
}

}  // namespace sharplines
