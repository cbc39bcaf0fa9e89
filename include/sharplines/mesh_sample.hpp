// A triangle mesh turned into test data: a cloud sampled on its surface and the exact
// ground truth of its creases and open boundary (`sharplines sample`). So a CAD part made by
// somebody else can be scored as our analytic shapes are (synth.hpp).
#pragma once

#include "sharplines/mesh.hpp"
#include "sharplines/synth.hpp"
#include "sharplines/types.hpp"

#include <cstddef>
#include <cstdint>

namespace sharplines {

// What repair_mesh did, for the one summary line `sample` prints.
struct MeshRepair {
  std::size_t welded_vertices = 0;       // vertices merged into an exactly equal earlier one
  std::size_t unused_vertices = 0;       // vertices no kept triangle uses, removed
  std::size_t degenerate_triangles = 0;  // a repeated corner (after welding) or zero area
  std::size_t duplicate_triangles = 0;   // the same three vertices as an earlier triangle
};

struct RepairedMesh {
  TriangleMesh mesh;
  MeshRepair repair;
};

// Welds vertices of exactly equal position (STL stores every triangle on its own), drops
// degenerate and duplicate triangles (either orientation), then unused vertices. Kept
// vertices and triangles stay in their input order.
//
// Inputs:  mesh  any triangle mesh with valid indices
// Output:  the repaired mesh (possibly without triangles) and the counts of what was done
RepairedMesh repair_mesh(const TriangleMesh& mesh);

struct CreaseOptions {
  double sharp_angle = 30.0;      // degrees: an edge is sharp from this dihedral angle on
  double ambiguous_angle = 10.0;  // degrees: from here to sharp_angle, an ambiguous crease
};

struct MeshFeatures {
  Curves curves;                      // kinds sharp, border, ambiguous; spacing 0
  std::size_t non_manifold_edges = 0;  // edges of 3 or more triangles
  std::size_t t_junctions = 0;         // border vertices found on another triangle's border edge
};

// The feature curves of a (repaired) mesh. The dihedral angle of an edge is the angle
// between its two faces' normals (0 on a flat surface; the normals are oriented alike across
// the edge first, so inconsistently oriented faces give the same angle). Sharp: angle >=
// sharp_angle; border: an edge of one triangle; ambiguous: ambiguous_angle <= angle <
// sharp_angle. Each group is chained into polylines over the mesh vertices, split at every
// vertex where the sharp + border graph has a degree other than 2 (the ambiguous group:
// where the graph of all three has), and where the group's own degree is not 2; cycles with
// no such vertex are closed curves. Positions are the mesh vertices the curves use.
// T-junctions first: a border edge with border vertices of other triangles inside it (within
// 1e-5 of the border's bounding box) is split there, so that two faces triangulated apart
// share their edge and it is scored by its angle, not as an open border.
//
// Inputs:  mesh     a repaired mesh (repair_mesh): no degenerate or duplicate triangles
//          options  the two angles, 0 < ambiguous_angle <= sharp_angle <= 180
// Output:  the curves, and the number of non-manifold edges
// Throws:  InputError("", ...) for angles out of range
MeshFeatures mesh_feature_curves(const TriangleMesh& mesh, const CreaseOptions& options = {});

struct MeshSampleOptions {
  std::size_t points = 50'000;          // at least 10
  double noise = 0.0;                   // Gaussian sigma per coordinate, in s
  std::uint64_t seed = 1;               // same seed, same cloud (any standard library)
  Sampling sampling = Sampling::uniform;
  CreaseOptions creases;
};

struct MeshSample {
  PointCloud cloud;          // x y z, in random order
  Curves ground_truth;       // mesh_feature_curves; ground_truth.spacing == spacing
  double spacing = 0.0;      // s: mean nearest-neighbour distance of the clean points
  MeshRepair repair;
  std::size_t non_manifold_edges = 0;
  std::size_t t_junctions = 0;  // MeshFeatures::t_junctions
  std::size_t triangles = 0, vertices = 0;  // of the repaired mesh
  double area = 0.0;                        // of the repaired mesh
};

// Repairs the mesh, draws points on it (area-uniform: a triangle with probability
// proportional to its area, a uniform point on it; `scanner`: also kept with generate's stripe
// probability, scanner_acceptance), measures s on the clean points, then moves each point by
// an isotropic Gaussian of sigma = noise x s (drawn after all points, so a seed's clean points
// do not depend on the noise), and builds the ground truth.
//
// Throws:  InputError("", ...) for invalid options (check_sample_options), for a mesh with
//          no triangle left after repair, or without a finite area.
MeshSample sample_mesh(const TriangleMesh& mesh, const MeshSampleOptions& options = {});

// Throws InputError("", ...) for points < 10, noise negative or not finite, or angles out
// of range (so a caller can tell bad options from a bad mesh before reading it).
void check_sample_options(const MeshSampleOptions& options);

}  // namespace sharplines
