// Step 1.2b (issue 21, item 2): a point's neighbours on its own sheet only. On a thin wall
// the k = 20 nearest neighbours reach about 2.3 s, across a wall 3-4 s thick, and take in
// points of the other side; the plane through them all is then neither side's, the ring
// projected onto it joins both sides and the normal is anything (t13_data of the corpus,
// clean: median 36 degrees off the surface's, half the points left in clusters of one).
//
// The test: the plane through p's nearest three (which lie on p's side of any wall over
// about 2.5 s thick) gives each neighbour a height. Sorted, the heights of a surface that
// bends (a crease, a step, a fillet) run on without a jump, since its points low down are
// nearer p than those high up; a second sheet starts after a jump. The neighbours past a
// jump on either side of p's height are left out when they lie at about one height, as the
// other side of a wall or a face across a narrow slot does (a crease's other face, rising
// across many heights, stays), and p's own run is a sheet: at least 6 neighbours (a lone
// point off the surface is the outlier test's), thinner than two gaps and than the jump (a
// surface noisy at this scale, from about 0.5 s, thins out at its tails into jumps that are
// noise). Otherwise the neighbours are unchanged, and in the same order.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace sharplines {

struct SheetScratch {
  std::vector<std::pair<float, std::uint32_t>> heights;
  std::vector<std::uint8_t> keep;
  std::vector<Eigen::Vector3f> points;
};

// The plane first through the nearest kSheetPlanePoints, then refitted through the run of
// heights around p's. The jump, in units of the distance to the kSheetScalePoints-th nearest
// (2.76 s on a uniform random sample of mean nearest-neighbour distance s: a jump over about
// 1.4 s); what lies past it is left out only when it is a sheet: kSheetMinPoints or more (one
// point of the other side, left in, is enough to tilt the ring), their heights within one
// gap and half the jump of each other.
inline constexpr std::size_t kSheetPlanePoints = 3;
inline constexpr std::size_t kSheetScalePoints = 6;
inline constexpr double kSheetGap = 0.5;
inline constexpr std::size_t kSheetMinPoints = 1;

// Inputs:  p           the point
//          neighbours  its nearest neighbours' positions, by increasing distance
//          ids         their ids (moved along with the positions)
// Output:  the number kept; the kept ones first, in their order
std::size_t keep_own_sheet(const Eigen::Vector3f& p, std::span<Eigen::Vector3f> neighbours,
                           std::span<std::uint32_t> ids, SheetScratch& scratch);

}  // namespace sharplines
