// Taubin smoothing of a line graph's degree-2 vertices (lambda then mu steps, Jacobi), the
// vertices flagged in `fixed` and the endpoints and junctions held: smooth_taubin, snap's
// fall-back and light passes (smooth.cpp), and the localisation's unfitted vertices
// (localise.cpp). Internal to src/pipeline.
#pragma once

#include "sharplines/graph.hpp"

#include <cstdint>
#include <vector>

namespace sharplines::detail {

void taubin(ClusterGraph& g, const std::vector<std::uint8_t>& fixed, double lambda, double mu, int iterations);

}  // namespace sharplines::detail
