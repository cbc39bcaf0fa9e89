#include "sharplines/subset.hpp"

#include "sharplines/normals.hpp"
#include "sharplines/segmentation.hpp"

#include <algorithm>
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

Step1Subset restrict_step1_taking_lists(WorkingPoints& points, Step1Result& step1,
                                        const std::vector<std::uint8_t>& keep, bool regrow, double alpha_max_deg) {
  const std::size_t n = points.size();
  if (keep.size() != n || step1.rings.size() != n || step1.adjacency.size() != n || step1.normals.size() != n ||
      step1.variation.size() != n || step1.clustering.label.size() != n)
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
    restrict_lists(step1.rings, keep, new_index, regrow ? &ring_changed : nullptr);
    restrict_lists(step1.adjacency, keep, new_index, nullptr);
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
  sub.step1.normals.resize(m);
  sub.step1.variation.resize(m);
  for (std::size_t s = 0; s < m; ++s) {
    sub.points.p[s] = sub.points.p[sub.original[s]];
    sub.step1.normals[s] = step1.normals[sub.original[s]];
    sub.step1.variation[s] = step1.variation[sub.original[s]];
  }
  sub.points.p.resize(m);

  Clustering& c = sub.step1.clustering;
  if (regrow) {
    // Points that lost ring members (to outliers) get the normal of their remaining ring:
    // a stray point in a ring tilts its plane.
    for (std::uint32_t a : ring_changed) {
      const LocalPlane plane = fit_local_plane(sub.points.p[a], sub.points.p, sub.step1.rings[a]);
      sub.step1.normals[a] = plane.normal.cast<float>();
      sub.step1.variation[a] = static_cast<float>(plane.variation());
    }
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
  return sub;
}

}  // namespace sharplines
