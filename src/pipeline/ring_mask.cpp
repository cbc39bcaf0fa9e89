#include "pipeline/ring_mask.hpp"


#include <algorithm>
#include <bit>
#include <cstdint>

namespace sharplines::detail {

namespace {

// Bits [b, e) of `words` as a mask of each word they touch, for set_range and count_range.
template <class F>
void for_each_word(std::size_t b, std::size_t e, F&& f) {
  while (b < e) {
    const std::size_t w = b >> 6, lo = b & 63, hi = std::min<std::size_t>(64, lo + (e - b));
    const std::uint64_t bits = (hi == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << hi) - 1) & ~((std::uint64_t{1} << lo) - 1);
    f(w, bits);
    b += hi - lo;
  }
}

}  // namespace

RingMask mask_rings(const Adjacency& rings, const Adjacency& adjacency) {
  const std::size_t n = adjacency.size();
  RingMask mask;
  mask.bits.assign((adjacency.indices.size() + 63) / 64, 0);
  mask.entries = rings.indices.size();
  // Both lists sorted: one merge a point, or, for the points whose list is their ring (all
  // but those with a one-sided neighbour), their bits set a word at a time: 33 -> 15 million
  // instructions at 200k points (callgrind). Sequential: points share words.
  for (std::size_t i = 0; i < n && i < rings.size(); ++i) {
    const std::uint32_t begin = adjacency.offsets[i], end = adjacency.offsets[i + 1];
    const auto ring = rings[i], list = adjacency[i];
    if (std::equal(ring.begin(), ring.end(), list.begin(), list.end())) {
      for_each_word(begin, end, [&](std::size_t w, std::uint64_t bits) { mask.bits[w] |= bits; });
      continue;
    }
    std::uint32_t e = begin;
    for (std::uint32_t r : ring) {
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
  // The set bits before each point's first entry (a running count over whole words, the
  // last one masked), then the entries of the set bits in order: one sweep each, no work a
  // point beyond its offset (a bit test an entry took 30 million instructions at 200k
  // points, these two sweeps 17, callgrind).
  std::size_t words = 0, before = 0;  // set bits in the first `words` words
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t end = adjacency.offsets[i + 1], w = end >> 6;
    for (; words < w; ++words) before += static_cast<std::size_t>(std::popcount(mask.bits[words]));
    const std::size_t partial =
        (end & 63) ? static_cast<std::size_t>(std::popcount(mask.bits[w] & ((std::uint64_t{1} << (end & 63)) - 1))) : 0;
    rings.offsets[i + 1] = static_cast<std::uint32_t>(before + partial);
  }
  rings.indices.resize(rings.offsets[n]);
  std::size_t at = 0;
  for (std::size_t w = 0; w < mask.bits.size(); ++w)
    for (std::uint64_t set = mask.bits[w]; set != 0; set &= set - 1)
      rings.indices[at++] = adjacency.indices[w * 64 + static_cast<std::size_t>(std::countr_zero(set))];
  return rings;
}

}  // namespace sharplines::detail
