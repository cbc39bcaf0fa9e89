#include "sharplines/subset.hpp"

#include "sharplines/normals.hpp"
#include "sharplines/segmentation.hpp"

#include <stdexcept>

namespace sharplines {
namespace {

constexpr std::uint32_t dropped = ~0u;

// The lists of the kept points, without the entries of dropped points, renumbered.
Adjacency restrict_lists(const Adjacency& lists, const std::vector<std::uint32_t>& original,
                         const std::vector<std::uint32_t>& new_index) {
  Adjacency out;
  out.offsets.assign(original.size() + 1, 0);
  for (std::size_t s = 0; s < original.size(); ++s) {
    std::uint64_t count = 0;
    for (std::uint32_t j : lists[original[s]]) count += new_index[j] != dropped;
    out.offsets[s + 1] = adjacency_offset(std::uint64_t{out.offsets[s]} + count);
  }
  out.indices.reserve(out.offsets.back());
  // Renumbering keeps the order, so sorted lists stay sorted.
  for (std::uint32_t i : original)
    for (std::uint32_t j : lists[i])
      if (new_index[j] != dropped) out.indices.push_back(new_index[j]);
  return out;
}

}  // namespace

Step1Subset restrict_step1(const WorkingPoints& points, const Step1Result& step1,
                           const std::vector<std::uint8_t>& keep, bool regrow, double alpha_max_deg) {
  const std::size_t n = points.size();
  if (keep.size() != n || step1.rings.size() != n || step1.adjacency.size() != n || step1.normals.size() != n ||
      step1.variation.size() != n || step1.clustering.label.size() != n)
    throw std::invalid_argument("restrict_step1: points, step 1 products and keep flags differ in size");
  Step1Subset sub;
  std::vector<std::uint32_t> new_index(n, dropped);
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i]) {
      new_index[i] = static_cast<std::uint32_t>(sub.original.size());
      sub.original.push_back(static_cast<std::uint32_t>(i));
    }
  const std::size_t m = sub.original.size();
  sub.points.origin = points.origin;
  sub.points.p.resize(m);
  sub.step1.normals.resize(m);
  sub.step1.variation.resize(m);
  for (std::size_t s = 0; s < m; ++s) {
    sub.points.p[s] = points.p[sub.original[s]];
    sub.step1.normals[s] = step1.normals[sub.original[s]];
    sub.step1.variation[s] = step1.variation[sub.original[s]];
  }
  sub.step1.rings = restrict_lists(step1.rings, sub.original, new_index);
  sub.step1.adjacency = restrict_lists(step1.adjacency, sub.original, new_index);

  Clustering& c = sub.step1.clustering;
  if (regrow) {
    // Points that lost ring members (to outliers) get the normal of their remaining ring:
    // a stray point in a ring tilts its plane.
    for (std::size_t a = 0; a < m; ++a)
      if (sub.step1.rings[a].size() != step1.rings[sub.original[a]].size()) {
        const LocalPlane plane = fit_local_plane(sub.points.p[a], sub.points.p, sub.step1.rings[a]);
        sub.step1.normals[a] = plane.normal.cast<float>();
        sub.step1.variation[a] = static_cast<float>(plane.variation());
      }
    c = grow_regions(sub.step1.adjacency, sub.step1.normals, sub.step1.variation, alpha_max_deg);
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
