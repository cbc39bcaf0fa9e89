#include "pipeline/ring_mask.hpp"


#include <cstdint>

namespace sharplines::detail {

RingMask mask_rings(const Adjacency& rings, const Adjacency& adjacency) {
  const std::size_t n = adjacency.size();
  RingMask mask;
  mask.bits.assign((adjacency.indices.size() + 63) / 64, 0);
  mask.entries = rings.indices.size();
  // Both lists sorted: one merge a point. Points of one 64-bit word may be two threads'
  // neighbours, so the pass is sequential (about 7 entries a point: a few ms at 1M).
  for (std::size_t i = 0; i < n && i < rings.size(); ++i) {
    std::uint32_t e = adjacency.offsets[i];
    const std::uint32_t end = adjacency.offsets[i + 1];
    for (std::uint32_t r : rings[i]) {
      while (e < end && adjacency.indices[e] < r) ++e;
      if (e == end) break;
      if (adjacency.indices[e] == r) mask.set(e++, true);
    }
  }
  return mask;
}

Adjacency rings_of(const Adjacency& adjacency, const RingMask& mask) {
  const std::size_t n = adjacency.size();
  Adjacency rings;
  rings.offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t count = 0;
    for (std::uint32_t e = adjacency.offsets[i]; e < adjacency.offsets[i + 1]; ++e) count += mask.test(e);
    rings.offsets[i + 1] = rings.offsets[i] + count;
  }
  rings.indices.resize(rings.offsets[n]);
  std::uint32_t w = 0;
  for (std::uint32_t e = 0; e < adjacency.indices.size(); ++e)
    if (mask.test(e)) rings.indices[w++] = adjacency.indices[e];
  return rings;
}

}  // namespace sharplines::detail
