// A laser scanner simulated on a triangle mesh: what `sharplines sample MESH --scan N` writes,
// for tests and for users who want to know what their scanner setup will give.
//
// Each view is a scanner at a position looking at the part's centre, casting a regular raster
// of rays (one angular step for every view, as one scanner's resolution; a little seeded
// jitter, as a real beam wanders) with Embree. So the density falls with range and with
// incidence, a face seen by three views gets three rasters, and whatever no view sees (the
// underside, the inside of a hollow) is missing. Each return then gets, as a real one does:
//   - range noise along its ray, sigma = range_noise s / cos(incidence), so it grows at
//     grazing angles (capped at 4x); returns beyond max_incidence_deg are lost;
//   - mixed pixels: at a depth jump in the raster (a silhouette against the background or
//     against a farther surface), a point on the ray at a random depth between the two, for
//     the share `mixed_pixels` of the points, in trails one or two pixels wide;
//   - misregistration: each view moved by a rigid motion of about `misregistration` s (a
//     shift of that length and a rotation moving the part's extent by as much), as views
//     registered by hand are.
// s is the mean nearest-neighbour distance of the clean returns of all views together.
//
// Ground truth, restricted to what the views saw: a crease of the mesh (mesh_feature_curves)
// is sharp where clean returns lie on both of its faces near it (within 4 s, on triangles
// facing like each side), border where only one side was seen (the seen surface ends there),
// and ambiguous (scored neither way) where neither was; the mesh's own open boundary is border
// where seen. So are the borders of the seen surface inside a face, where no mesh edge is: an
// occlusion shadow's rim, a curved face's grazing silhouette, the end of a view's raster.
// They are found on a dense sample of the mesh (about 6 per s^2), each sample seen when it
// lies in a triangle of a view's raster meshed (adjacent returns within 8 pixel footprints of
// each other: farther is a silhouette's depth jump); a seen sample with an unseen one of the same face within 0.75 s
// is on the border (placed halfway), and the border samples more than 4 s from the creases'
// curves are chained (a minimum spanning forest) into border curves; the rim of a hole under
// 4 s across is ambiguous (synth/shadow_borders.hpp).
#pragma once

#include "sharplines/mesh.hpp"
#include "sharplines/mesh_sample.hpp"
#include "sharplines/types.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sharplines {

struct ScanOptions {
  int views = 6;                   // seeded positions (when `positions` is empty)
  std::vector<Vec3> positions;     // the scanner positions, in the mesh's coordinates
  std::size_t points = 50'000;     // about this many returns over all views (sets the step)
  double distance = 3.0;           // seeded positions: range to the centre, in bounding radii
  double range_noise = 0.0;        // sigma along the ray at normal incidence, in s
  double max_incidence_deg = 80.0; // returns at a larger angle between ray and face are lost
  double mixed_pixels = 0.0;       // share of the points that are mixed pixels (0 .. 0.2)
  double misregistration = 0.0;    // rigid motion of each view, in s
  std::uint64_t seed = 1;
  CreaseOptions creases;
};

struct ScanResult {
  MeshSample sample;               // cloud, ground truth (restricted), s, repair counts
  std::vector<Vec3> positions;     // the scanner positions used
  std::vector<std::uint32_t> view; // per point: its view
  std::vector<std::uint8_t> mixed; // per point: 1 for a mixed pixel
  double angular_step = 0.0;       // radians between adjacent rays
  double seen_area = 0.0;          // area of the triangles hit at least once
  double shadow_border_length = 0.0;  // ground-truth border inside faces (shadows, silhouettes)
};

// Throws InputError("", ...) for options out of range (views 1..64, points >= 10, distance > 1,
// noise, misregistration >= 0, mixed_pixels in [0, 0.2], max_incidence_deg in (0, 90)), and
// for a mesh no ray hits or with no triangle left after repair.
void check_scan_options(const ScanOptions& options);
ScanResult scan_mesh(const TriangleMesh& mesh, const ScanOptions& options = {});

}  // namespace sharplines
