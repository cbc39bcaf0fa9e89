// Synthetic test parts with exact ground truth: points sampled by area on analytic surfaces,
// and their sharp and border curves computed analytically (not from a mesh).
//
// The shapes (sizes in model units; faces numbered as in SynthShape::face):
//   cube       [-0.5,0.5]^3, 6 faces, 15,206 points. GT: 12 sharp edges over 8 corners.
//   opencube   the cube without its top face (z = +0.5), 5 faces, 20,000 points. GT: 8 sharp
//              edges (4 bottom, 4 vertical), 4 border edges (the top square, split at the
//              corners, which are junctions of degree 3).
//   lblock     the L profile (0,0) (2,0) (2,1) (1,1) (1,2) (0,2) extruded over z in [0,1];
//              8 faces, 20,000 points. GT: 18 sharp edges over 12 corners; the vertical
//              edge at (1,1) is concave.
//   cone       a capped-bottom cylinder (radius 1, z in [0,1]) carrying a truncated cone
//              (radius 1 at z = 1 to 0.5 at z = 1.5) with a top cap: 4 faces, 20,000
//              points. GT: 3 sharp circles: bottom 90 deg, cylinder-cone 45 deg, cone-top
//              45 deg. (Truncated rather than a full cone, so that every feature is a
//              curve, not an apex point. 45 deg because with the paper's alpha_max of 8 deg
//              the region growing walked across creases of 37 deg and less in our trials.)
//   cylinders  the union of two capped cylinders crossing at right angles: A, radius 1,
//              axis z, z in [-1.5,1.5]; B, radius 0.7, axis x, x in [-2,2]. The thinner B
//              passes through A, so B's lateral surface is split in two (x>0, x<0): 7 faces
//              (A lateral, B lateral x>0, B lateral x<0, A caps z=+1.5 and -1.5, B caps
//              x=+2 and -2), 26,846 points. GT: 4 cap circles and the two closed loops
//              where the lateral surfaces meet, x = +-sqrt(1 - r^2 cos^2 t), y = r cos t,
//              z = r sin t.
//              With equal_radii both radii are 1: A's lateral surface splits too (z>0,
//              z<0), so 8 faces; the intersection is the two ellipses x = +-z, crossing at
//              (0,+-1,0) where the crease angle fades to zero; the GT holds them in full,
//              as 4 half-ellipses between those two junctions (of degree 4).
//   brick      a plate: top face z = 0 over [-2,2]x[-1,1] and four side faces down to
//              z = -0.5 (no bottom face: its rectangle is the border of the scan). On the
//              top face stand four open tubes (lateral surface only, radius 0.3, centres
//              (+-1.3,+-0.5), up to z = 0.8; the plate has holes inside their feet) and a
//              small capped cylinder (radius 0.3, centre (0,0), up to z = 0.4). 11 faces
//              (top, 4 sides, 4 tubes, small lateral, small cap), 41,432 points. GT sharp:
//              4 top edges, 4 vertical side edges, 4 tube feet, the small cylinder's foot
//              and cap circles; border: the bottom rectangle (4 edges), 4 tube rims.
//   plane      the square [-0.5,0.5]^2 at z = 0, 1 face, 20,000 points. GT: one closed
//              border square (its corners have degree 2, so it is one loop).
//   sphere     radius 1 at the origin, 1 face, 20,000 points. GT: empty.
//
// Sampling: points are drawn independently: a patch is chosen with probability proportional
// to its (untrimmed) area, a point uniformly on it (inverse CDF for discs, cones and
// cylinders), and rejected if it lies in a trimmed-away part (inside the other solid, in a
// hole). So the result is exactly uniform by area over the true surface and already in
// random order. Draws until exactly `points` points are kept. The generator is
// std::mt19937_64 with its own uniform and Box-Muller transforms, so a seed gives the same
// cloud with any standard library.
//   spacing  s = the mean distance from a point to its nearest neighbour in the clean cloud
//            (mean_nearest_neighbour_distance, spacing.hpp), measured on the points before
//            the noise: the project's one unit of length. For uniform sampling s is about
//            0.5 sqrt(total area / points) (0.49-0.51 on these shapes).
//   noise    after all points are drawn, each moves along its exact normal by a Gaussian
//            of sigma = noise * s (so the noise-free points of a seed are the same).
//   scanner  each drawn point is also kept with probability
//            (2 + cos(2 pi (p . d) / (20 a))) / 3, d = (1,1,1)/sqrt(3), a = sqrt(total
//            area / points): stripes whose density varies from 1/3 to 1 (a factor of 3).
//            The period keeps its physical length of 20 a (about 40 s), not restated in s:
//            a must be known before the first point is drawn, s only after the last, and
//            the scanner clouds of a seed stay the ones they were.
// Ground truth: every curve sampled with exact points on the curve, at most s/4 apart;
// curves split at junctions; corners and junctions shared as one vertex. It records s
// (Curves::spacing), so `eval`'s default tolerance is 2 s.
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
  double noise = 0.0;          // Gaussian sigma along the surface normal, in s (SynthShape::spacing)
  std::uint64_t seed = 1;      // same seed, same cloud
  Sampling sampling = Sampling::uniform;
  bool equal_radii = false;    // cylinders: both radii 1 (the crease fades at two points)
};

struct SynthShape {
  PointCloud cloud;            // the sampled points, in random order
  std::vector<Vec3> normals;   // exact unit surface normal of each point (before noise)
  Curves ground_truth;         // sharp curves (kind sharp) and border curves (kind border);
                               // ground_truth.spacing == spacing
  double spacing = 0.0;        // s: mean nearest-neighbour distance of the clean points
  std::vector<std::uint32_t> face;  // per point: the face it was sampled on (see above)
  std::vector<double> face_area;    // per face: its exact area (trimmed); sum = total area
};

// Throws InputError("", ...) for an unknown shape name or invalid options (points in 1..9,
// noise negative or not finite).
SynthShape generate_shape(const std::string& name, const SynthOptions& options = {});

// cube, cylinders, brick, lblock, opencube, cone, plane, sphere.
const std::vector<std::string>& shape_names();

// The point count a shape gets when SynthOptions::points is 0. Throws like generate_shape.
std::size_t default_point_count(const std::string& name);

// The stripe period of scanner sampling, in units of sqrt(total area / points) (not of s;
// see above).
inline constexpr double kScannerPeriodAreaSpacings = 20.0;

// Scanner sampling's probability of keeping a point drawn at p, for stripes of period
// kScannerPeriodAreaSpacings x area_spacing across d = (1,1,1)/sqrt(3), area_spacing being
// sqrt(total area / points): from 1/3 to 1. Shared by generate_shape and sample_mesh
// (mesh_sample.hpp).
double scanner_acceptance(const Vec3& p, double area_spacing);

// "uniform" or "scanner" (the --sampling of generate and sample); InputError("", ...) naming
// the valid names otherwise.
Sampling sampling_from_name(const std::string& name);

}  // namespace sharplines
