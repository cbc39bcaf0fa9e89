// After step 7: each line vertex placed where the faces beside it meet, to a fraction of the
// spacing. The vertices of the line graph sit at centres of small clusters of points, which
// carry the points' noise; the faces on both sides are hundreds of points each, and a local
// fit to them averages that noise away.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/params.hpp"
#include "sharplines/types.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sharplines {

struct LocaliseStats {
  std::size_t moved = 0;      // vertices moved onto the fitted faces' intersection (or surface)
  std::size_t junctions = 0;  // ... of them junctions, moved to the common point of 3 or more faces
  std::size_t quadrics = 0;   // side fits that were quadrics (curved faces); the rest were planes
  std::size_t unfitted = 0;   // vertices left where they were: too few faces could be fitted
};

// A fitted face beside a line vertex, as the localisation left the vertex (curve_geometry.hpp
// turns these into each curve's faces, dihedral angle and convexity).
struct VertexSide {
  std::int32_t cluster = -1;   // the face's most populated cluster (a Clustering label)
  Vec3 normal = Vec3::Zero();  // unit normal of its fitted surface at the vertex; sign arbitrary
  Vec3 inward = Vec3::Zero();  // unit, along the face away from the line: towards its points
  std::uint32_t point = UINT32_MAX;  // the cluster's point nearest the vertex (working index)
  // Distance from the vertex, as moved, to `point`, in mean edges (0: not measured). Faces
  // whose points stay far from the vertex do not meet there (curve_geometry.cpp, max_reach).
  double reach = 0.0;
  // Filled by orient_sides (curve_geometry.hpp): `group`, the connected part of the cloud the
  // point lies on; `along` (+1 or -1; 0 unknown), the sign of `normal` against that part's
  // outward-oriented point normals: along * normal points out of the part.
  std::uint32_t group = UINT32_MAX;
  std::int8_t along = 0;
};

// What the localisation found at a vertex, in the order it tests: whether two faces beside it
// meet there (drop_unmet_lines, sharp_filter.hpp, reads it: a line whose faces meet nowhere
// along it runs across a fillet or a smooth face, not along a crease).
enum class FacesMeet : std::uint8_t {
  too_few_faces,  // fewer faces fitted than it needs (two; three for a junction; one for a border)
  one_face,       // one face around a sharp or junction vertex: the line runs across that face,
                  // or along a crease whose other side is too small to fit
  no_meeting,     // parallel within min_angle_deg, or meeting beyond max_gap of their points
  too_far,        // they meet farther than max_move from the vertex (a misplaced vertex)
  off_the_data,   // they meet beyond max_off of every point: the corner of faces through a fillet
  placed,         // the vertex moved there
  placed_loosely, // moved there, a noisy cloud's meeting point farther than noisy_met_off from
                  // every point, within noisy_max_off
};

// The faces a vertex was placed on: two for a vertex of degree 1 or 2 (the pair it moved to
// the intersection of), three or four for a junction, one for a border vertex; none for an
// unfitted vertex.
struct VertexSides {
  std::array<VertexSide, 4> side;
  std::uint8_t count = 0;
};

// Before the localisation: each edge of `lines` longer than max_length is cut into the fewest
// equal pieces no longer than it (at most 256), in edge order (deterministic). The new
// vertices lie on the edge, of its kind (sharp where its ends differ), of the cluster of the
// nearer end (the first one at the middle), size 0, not large; they are appended, every old
// vertex keeps its index. A chain of small clusters can be sparse (lever's clean scan: 22 of
// its 3,714 edges over 6 s), and an edge cuts every bend between its ends; cut, the
// localisation places each piece's vertices on the crease (LocaliseParams::max_edge).
// *added (when given): the new vertices. max_length 0 or less: `lines` unchanged.
LineGraph subdivide_long_edges(const LineGraph& lines, double max_length, std::size_t* added = nullptr);

// Moves each vertex v of `lines` onto the surfaces of the large clusters (faces) around it.
// The faces are the large clusters (all.large) with at least min_points points within
// `radius` (`noisy_radius` when `noisy`) of v, or, given step 1's `adjacency`, the sheets of
// such a cluster's points there where it holds both sides of a thin wall (its fit spreads
// more than twice its sheets', more than a quarter mean edge and more than twice the noise),
// a cluster joining the first face whose fitted surface its points lie on (a noisy cloud's
// segmentation splits curved faces into many large clusters). Each face is fitted by a plane
// (principal axes), made robust by dropping the points farther than 3 robust sigmas from it,
// refitted without the points whose projection onto it lies within `exclude` of its crease
// with another face (the crease's own points, whose clusters and positions are the least
// certain; measured along the face, so that the cut does not truncate the noise and bias
// the fit), then refined to a quadric height field over that plane when an F-test (curved_f)
// says the face is curved (circles, cylinders). Then:
// - a vertex of degree 1 or 2 moves to the closest point of the intersection of two faces:
//   of all the faces fitted, the pair whose intersection is closest to v; but along a run of
//   placed degree-2 vertices the places (up to 4 a vertex: the pairs meeting within max_move
//   and max_off) are chosen together, each vertex's move plus twice the step between
//   consecutive places least, so that a line between two creases follows one of them;
// - a junction (degree >= 3) moves to the least-squares common point of its three or four
//   most populated faces (Gauss-Newton on their tangent planes);
// - a border vertex (kind border) moves onto the surface of the face passing nearest to it
//   (the most populated one can be a wall beside an occlusion shadow's floor).
// A vertex whose faces cannot be fitted, are within min_angle_deg of parallel, do not all
// come within max_gap (noisy_max_gap) of the point found, or would move more than max_move,
// and a sharp or junction vertex whose new place lies farther than max_off (noisy_max_off)
// local mean edges (from its 8th nearest point) from every point of the cloud (the corner of
// two planes meeting through a fillet, off the part), stays where it is and is counted unfitted
// (a noisy cloud's vertex moved to a place farther than noisy_met_off, within noisy_max_off,
// is placed loosely: noise scatters the points round a true corner, and a fillet's corner
// lies farther; the sharpness check's second part counts it as no meeting). Then
// `smooth_iterations` Taubin passes (lambda 0.5, mu -0.53) move the unfitted degree-2 vertices
// only, the others fixed, so that they follow their neighbours. Each vertex's places are
// computed from the input alone and each run's choice in one pass in vertex order: the result
// does not depend on the thread count.
//
// Inputs:  lines       G_smooth (or any line graph over the same points)
//          all         G_all: all.large says which clusters are faces
//          points      working points; clustering  their labels (clusters of G_all)
//          spacing     the length radius, exclude, max_gap and max_move are counted in (the pipeline
//                      passes the mean Delaunay edge); 0 or less: nothing moves
//          params      params.localise
//          noisy       the cloud is noisy (Report::Measure::filtered): noisy_radius, noisy_max_gap
//          adjacency   step 1's (optional): the sheets of a cluster are its points in the ball
//                      joined by its edges up to 1.5 mean edges (none: each cluster is one face)
//          noise       the cloud's (Report::Measure::noise): a cluster spread less than twice
//                      it is not looked at for sheets
// Output:  the same graph with moved positions; *stats filled when given; *sides (when given)
//          one per vertex, the faces of each moved vertex at its new place; *meets (when
//          given) one per vertex, what the fits found there
// Throws std::invalid_argument when `all`, `points` and `clustering` do not match.
LineGraph localise_lines(const LineGraph& lines, const ClusterGraph& all, const WorkingPoints& points,
                         const Clustering& clustering, double spacing, const LocaliseParams& params,
                         bool noisy, LocaliseStats* stats = nullptr, std::vector<VertexSides>* sides = nullptr,
                         std::vector<FacesMeet>* meets = nullptr, const Adjacency* adjacency = nullptr,
                         double noise = 0.0);

}  // namespace sharplines
