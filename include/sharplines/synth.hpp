// Synthetic test parts with exact ground truth: points sampled by area on analytic surfaces,
// and their sharp and border curves computed analytically (not from a mesh).
#pragma once

#include "sharplines/types.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sharplines {

enum class Sampling {
  uniform,  // uniform random by area
  scanner,  // density varying by a factor of about 3 across the part, in stripes
};

struct SynthOptions {
  std::size_t points = 0;      // 0: the shape's default count
  double noise = 0.0;          // Gaussian sigma along the surface normal, in units of spacing
  std::uint64_t seed = 1;      // same seed, same cloud
  Sampling sampling = Sampling::uniform;
  bool equal_radii = false;    // cylinders: both radii 1 (the crease fades at two points)
};

struct SynthShape {
  PointCloud cloud;            // the sampled points, in random order
  std::vector<Vec3> normals;   // exact unit surface normal of each point (before noise)
  Curves ground_truth;         // sharp curves (kind sharp) and border curves (kind border);
                               // ground_truth.spacing == spacing
  double spacing = 0.0;        // mean point spacing: sqrt(total area / points)
};

// Throws InputError("", ...) for an unknown shape name or invalid options.
SynthShape generate_shape(const std::string& name, const SynthOptions& options = {});

// cube, cylinders, brick, lblock, opencube, cone, plane, sphere.
const std::vector<std::string>& shape_names();

}  // namespace sharplines
