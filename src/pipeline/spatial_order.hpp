// The points sorted along a Morton (Z-order) curve, so that the neighbours of a point sit
// near it in memory whatever the order of the file. Every per-point stage after reading
// walks the points in this order: on a random-order scan, input order makes each of them a
// random walk over memory (cache-bound; the 10M runs showed it). Internal to src/pipeline.
#pragma once

#include "sharplines/pipeline.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace sharplines::detail {

// order[s]: the input index of the point at position s. The order is fixed by the
// coordinates alone (equal Morton codes by x, y, z, then equal points by input index), so it
// does not depend on the input order, and the copies of a point sit together, lowest index
// first.
std::vector<std::uint32_t> morton_order(const std::vector<Eigen::Vector3f>& p);

// True when order[s] == s for every s (the points are already in Morton order).
bool is_identity(const std::vector<std::uint32_t>& order);

// The points at their sorted positions: out[s] = p[order[s]].
std::vector<Eigen::Vector3f> gather(const std::vector<Eigen::Vector3f>& p, const std::vector<std::uint32_t>& order);

// Step 1's per-point products over the sorted points carried back to input order (values
// moved to order[s]); the rings and adjacency are dropped (see PipelineResult).
Step1Result per_point_to_input_order(Step1Result sorted, const std::vector<std::uint32_t>& order);

}  // namespace sharplines::detail
