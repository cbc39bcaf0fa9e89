// The Delaunay rings as one bit per entry of the adjacency they were symmetrised into, for
// the pipeline's stages between step 1 and the border test. Internal (src/pipeline).
//
// symmetrise (segmentation.hpp) keeps each ring's entries and adds the reverse ones, both
// sorted, so rings[i] is the subsequence of adjacency[i] whose bits are set: 1 bit an entry
// (about 0.8 bytes a point) instead of 4 bytes an entry and 4 a point of offsets (28 bytes a
// point), alive under step 1's region growing, the outlier test and the restriction.
#pragma once

#include "sharplines/pipeline.hpp"
#include "sharplines/subset.hpp"
#include "sharplines/types.hpp"

#include <cstdint>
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
