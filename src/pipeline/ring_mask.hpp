// The Delaunay rings as one bit per entry of the adjacency they were symmetrised into, for
// the pipeline's stages between step 1 and the border test. Internal (src/pipeline).
//
// symmetrise (segmentation.hpp) keeps each ring's entries and adds the reverse ones, both
// sorted, so rings[i] is the subsequence of adjacency[i] whose bits are set: 1 bit an entry
// (about 0.8 bytes a point) instead of 4 bytes an entry and 4 a point of offsets (28 bytes a
// point), alive under step 1's region growing, the outlier test and the restriction.
#pragma once

#include "sharplines/border.hpp"
#include "sharplines/pipeline.hpp"
#include "sharplines/subset.hpp"
#include "sharplines/types.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <vector>

namespace sharplines::detail {

struct RingMask {
  std::vector<std::uint64_t> bits;  // bit e: adjacency.indices[e] is in its point's ring
  std::size_t entries = 0;          // the rings' entries in all (what rings.indices.size() was)

  bool test(std::size_t e) const { return (bits[e >> 6] >> (e & 63)) & 1u; }
  void set(std::size_t e, bool on) {
    const std::uint64_t b = std::uint64_t{1} << (e & 63);
    bits[e >> 6] = on ? bits[e >> 6] | b : bits[e >> 6] & ~b;
  }
};

// Exact where rings[i] is a subsequence of adjacency[i] (both sorted): every point of
// symmetrise's output. A ring entry missing from its adjacency list is left out: only a
// copy's (step1.cpp: a copy is adjacent to its first alone), and every copy is dropped by
// the restriction before anything reads its ring.
RingMask mask_rings(const Adjacency& rings, const Adjacency& adjacency);

// The rings again, as they were (each list in its order).
Adjacency rings_of(const Adjacency& adjacency, const RingMask& mask);

// The rings read from the bits in place, as an Adjacency of them reads: [i] is a range of
// point i's ring, in its order (for range-for and vector::assign; no random access). A list
// whose bits are all set (all but the points with a one-sided neighbour) is walked as it
// is, without a bit test an entry: the border test took 408 instead of 229 million
// instructions at 200k points with the tests, 250 without (callgrind).
class MaskedRings {
 public:
  class iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = std::uint32_t;
    using difference_type = std::ptrdiff_t;
    using pointer = const std::uint32_t*;
    using reference = std::uint32_t;
    iterator(const std::uint32_t* indices, const RingMask* mask, std::uint32_t e, std::uint32_t end)
        : indices_(indices), mask_(mask), e_(e), end_(end) {
      skip();
    }
    std::uint32_t operator*() const { return indices_[e_]; }
    iterator& operator++() {
      ++e_;
      skip();
      return *this;
    }
    iterator operator++(int) {
      iterator old = *this;
      ++*this;
      return old;
    }
    bool operator==(const iterator& o) const { return e_ == o.e_; }
    bool operator!=(const iterator& o) const { return e_ != o.e_; }

   private:
    void skip() {
      if (mask_)  // null: every entry is the ring's
        while (e_ < end_ && !mask_->test(e_)) ++e_;
    }
    const std::uint32_t* indices_;
    const RingMask* mask_;
    std::uint32_t e_, end_;
  };
  struct List {
    iterator first, last;
    iterator begin() const { return first; }
    iterator end() const { return last; }
  };

  MaskedRings(const Adjacency& adjacency, const RingMask& mask) : adjacency_(&adjacency), mask_(&mask) {}
  std::size_t size() const { return adjacency_->size(); }
  List operator[](std::size_t i) const {
    const std::uint32_t b = adjacency_->offsets[i], e = adjacency_->offsets[i + 1];
    const RingMask* mask = all_set(b, e) ? nullptr : mask_;
    const std::uint32_t* indices = adjacency_->indices.data();
    return {iterator(indices, mask, b, e), iterator(indices, mask, e, e)};
  }

 private:
  bool all_set(std::uint32_t b, std::uint32_t e) const {  // a word or two: masks, not bits
    while (b < e) {
      const std::uint32_t lo = b & 63, hi = std::min<std::uint32_t>(64, lo + (e - b));
      const std::uint64_t want = (hi == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << hi) - 1) & ~((std::uint64_t{1} << lo) - 1);
      if ((mask_->bits[b >> 6] & want) != want) return false;
      b += hi - lo;
    }
    return true;
  }
  const Adjacency* adjacency_;
  const RingMask* mask_;
};

// detect_border (border.hpp) of rings given as bits over `adjacency`: the same flags, without
// the lists (28 bytes a point: they were the run's peak, made again for the test alone).
std::vector<std::uint8_t> detect_border_masked(const WorkingPoints& points, const Adjacency& adjacency,
                                               const RingMask& mask, const std::vector<Eigen::Vector3f>& normals,
                                               const Clustering& clustering, const BorderParams& params);

// run_step1 (pipeline.hpp) that gives its rings as bits over its adjacency: step1.rings is
// left empty and *ring_mask filled (never null). Same everything else, bit for bit.
Step1Result run_step1_masking_rings(const WorkingPoints& points, const Params& params, const Progress& progress,
                                    RingMask* ring_mask);

// Step 1's normal and variation of some points, by index of the full cloud, increasing.
struct Step1Values {
  std::vector<std::uint32_t> index;
  std::vector<Eigen::Vector3f> normals;
  std::vector<float> variation;
  void add(std::uint32_t i, const Eigen::Vector3f& normal, float v) {
    index.push_back(i);
    normals.push_back(normal);
    variation.push_back(v);
  }
};

// What restrict_step1_masked keeps of the full cloud's normals and variation, which it takes:
// with the subset's, they are step 1's of every point (a copy's are its first's).
struct SetAside {
  Step1Values dropped;   // the dropped points that are no copy (the outliers)
  Step1Values refitted;  // the kept points whose normal the restriction refitted, before it
};

// restrict_step1_taking_lists (subset.hpp) of a step 1 whose rings are `mask` (step1.rings
// empty) that takes everything: the adjacency and the bits are restricted together, in
// place, and the normals and variation too (the subset's are step1's arrays, compacted),
// with `set_aside` what the full arrays had besides; step1's clustering is freed. The
// result's rings stay empty and `mask` is then over the result's adjacency. The subset is the
// same otherwise, bit for bit (the refits read each changed ring from the bits). One
// array of normals and variation instead of two, and no full labels: 20 bytes a point fewer
// from the restriction to the end (the 10M cube, one stray point left out).
Step1Subset restrict_step1_masked(WorkingPoints& points, Step1Result& step1, RingMask& mask,
                                  const std::vector<std::uint8_t>& keep, const std::vector<std::uint32_t>& first_copy,
                                  bool regrow, double alpha_max_deg, SetAside& set_aside);

}  // namespace sharplines::detail
