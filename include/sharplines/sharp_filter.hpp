// A line exists only where its two sides really meet at an angle (issue 21, item 4): on
// fillets, dimples and thin columns the segmentation breaks smooth faces into small clusters
// that steps 2-6 connect into lines across faces whose sides meet at a few degrees. This
// check, run on G_closed before smoothing, fits the two sides of every line vertex (the two
// large clusters beside its cluster with the most points within a radius, each a PCA plane,
// as smooth_snap finds them; with one such cluster only, as where a crease fades out or a
// line wanders over a smooth face, its points split by the plane through the line's tangent)
// and drops each piece of line (a chain between vertices of degree other than 2, or a closed
// loop) whose median side angle, over its interior vertices with two sides (its two ends when
// it is a single edge), is below params.sharp.angle_deg. A closed piece none of whose
// vertices has two sides is kept; a piece not kept open with two sides at fewer than a
// tenth of its own vertices (thin evidence: along a scan's border, a thin wall, a line beside a crease) is
// dropped only when that median is below a third of the angle (10 degrees at the default
// 30; docs/REAL_PARTS.md, "Sharpness check, thin evidence": clean scans 0.786 -> 0.799, corpus
// at 0.3 s 0.701 -> 0.704, the other means unchanged). An open piece (kept open by step 6)
// must be clearly sharp: sides found and meeting at the angle (border lines included:
// exempting them cost brick 0.836 -> 0.754 at 0.3 s).
// What a dropped piece leaves dangling goes as step 6 would have it (params.close: every
// dangling chain with closed_only, else those shorter than min_open_length); vertices left
// with no edge go too.
// Its second part (drop_unmet_lines, below) runs inside G_smooth after the localisation, on
// what the localisation found at each vertex: whether the sides meet at all.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/localise.hpp"
#include "sharplines/params.hpp"
#include "sharplines/types.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sharplines {

struct SharpFilterStats {
  std::size_t checked_pieces = 0;   // pieces with at least one vertex of two sides
  std::size_t dropped_pieces = 0;   // ... of which dropped: sides meeting below the angle
  std::size_t dropped_vertices = 0;
  double dropped_length = 0.0;      // sum of the dropped edges' lengths, graph units
};

// The angle in degrees (unoriented normals, [0, 90]) between the two sides of each vertex of
// `lines`, or a negative value where fewer than two sides have `min_points` points within
// `radius` (graph units); with `only` (one per vertex), at the vertices it flags alone (the
// others negative). With `surface` (step 1's adjacency) and `spacing` (the mean edge), of the
// points within the radius only the sheet of the one nearest the vertex: those reached over
// edges of at most 1.5 mean edges, or local mean edges where sparser (a thin wall's other side
// lies within the radius, and a cluster rounding its rim holds both sides).
// Shared by both parts of the check and their tests.
std::vector<double> side_angles_deg(const LineGraph& lines, const ClusterGraph& all, const WorkingPoints& points,
                                    const Clustering& clustering, double radius, int min_points,
                                    const std::vector<std::uint8_t>* only = nullptr, const Adjacency* surface = nullptr,
                                    double spacing = 0.0);

// Inputs:  lines       G_closed; all: G_all (its vertices are the clustering's clusters)
//          points, clustering  the points steps 2-7 saw and their clusters
//          spacing     the mean edge (the unit of smooth.radius)
//          params      params.sharp (angle_deg; 0 turns the check off), smooth.radius and
//                      smooth.min_points for the side fits
//          surface     step 1's adjacency: the side fits on the vertex's sheet (side_angles_deg)
// Output:  lines without the pieces whose sides meet below the angle, renumbered
LineGraph drop_shallow_lines(const LineGraph& lines, const ClusterGraph& all, const WorkingPoints& points,
                             const Clustering& clustering, double spacing, const Params& params,
                             SharpFilterStats* stats = nullptr, const Adjacency* surface = nullptr);

// The check's second part, after the localisation (localise.hpp): the angle of the sides
// says nothing of whether they meet. Two faces joined by a fillet meet at its full angle, yet
// their fitted surfaces intersect off the part (or only where neither has points), and a line
// across a smooth face has one face around it. Each vertex says yes, no or nothing (`meets`,
// from the localisation; `sides`, its faces there):
// - yes: placed where two faces meet at angle_deg or more (or three or four, a junction), or
//   the faces meet farther than the localisation moves a vertex (the crease is there);
// - no: placed where two faces meet below angle_deg; their meeting point off the data, or on
//   a noisy cloud placed loosely (farther from the data than a clean cloud's limit);
// - one face around it (a line across that face, or a crease fading out, its two sides grown
//   into one cluster): as the first part's side angle (side_angles_deg) says;
// - nothing: no two faces fitted, or only parallel ones (a thin wall's two sheets around its
//   edge).
// A piece of sharp line (as above; a piece with a border vertex is left alone) at least 3 in 10
// of whose own vertices say something goes when fewer than params.sharp.min_met_share of
// those say yes; what it leaves dangling goes as above. Off when min_met_share or angle_deg
// is 0, or when `meets` (or `sides`, when given) is not one per vertex.
// Output: lines without those pieces, renumbered; kept (when given) one per vertex of `lines`,
// 1 for those that remain, in the order of the result; said (when given) one per vertex of
// the result: 1 its faces meet, 0 they do not, -1 nothing known (all -1 when the check is off).
// Inputs:  lines       G_smooth as the localisation left it; meets, sides its outputs for it
//          all, points, clustering, spacing, surface   as for drop_shallow_lines (the side angles)
//          counted     (optional) one per vertex: 0 for the vertices subdivide_long_edges
//                      added, which do not count in a piece's shares (they place the line, they
//                      do not judge it: counted, a long edge's vertices outvoted the rest of its
//                      piece, and the generated cube at 0.6 s kept a false piece, 12 -> 15
//                      curves); they get their `said` all the same
LineGraph drop_unmet_lines(const LineGraph& lines, const std::vector<FacesMeet>& meets,
                           const std::vector<VertexSides>* sides, const ClusterGraph& all, const WorkingPoints& points,
                           const Clustering& clustering, double spacing, const Params& params,
                           SharpFilterStats* stats = nullptr, std::vector<std::uint8_t>* kept = nullptr,
                           const Adjacency* surface = nullptr, std::vector<std::int8_t>* said = nullptr,
                           const std::vector<std::uint8_t>* counted = nullptr);

// Where the check dropped a piece at a junction, two lines remain there, and a border line can
// run on into a sharp one (a chain to_curves labels by its majority). Of `candidates` (such
// vertices of `lines`, degree 2), those where the curve may be cut into its kinds
// (to_curves' cut_at): where the runs on the two sides (to the next vertex of degree other
// than 2, or the next candidate kept) differ in kind (the majority of their inner vertices),
// the sharp run, an open line once cut, must stand as one: at least min_length long (step 6's
// min_open_length) and, where at least 3 in 10 of its inner vertices say whether their faces
// meet (`said`, one per vertex, as drop_unmet_lines gives it), min_met_share of those yes.
// No cut leaves a curve without an inner vertex. Where the kinds agree a candidate stays;
// kind_changes (when given) counts the others kept: the curves to_curves will cut.
std::vector<std::uint32_t> cuts_with_met_sharp_side(const ClusterGraph& lines, const std::vector<std::int8_t>& said,
                                                    const std::vector<std::uint32_t>& candidates, double min_met_share,
                                                    double min_length, std::size_t* kind_changes = nullptr);

}  // namespace sharplines
