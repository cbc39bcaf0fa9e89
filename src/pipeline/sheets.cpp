#include "sharplines/sheets.hpp"

#include "sharplines/normals.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace sharplines {

namespace {

// Each neighbour's height over `plane`, sorted with p's own (0, marked n); the run of
// heights around p's without a jump larger than `gap`, as [lo, hi] in that order.
void heights_and_run(const Eigen::Vector3f& p, std::span<const Eigen::Vector3f> neighbours, const Eigen::Vector3d& normal,
                     double gap, SheetScratch& s, std::size_t& lo, std::size_t& hi) {
  const std::size_t n = neighbours.size();
  const Eigen::Vector3d origin = p.cast<double>();
  auto& h = s.heights;
  h.clear();
  for (std::size_t j = 0; j < n; ++j)
    h.emplace_back(static_cast<float>(normal.dot(neighbours[j].cast<double>() - origin)), static_cast<std::uint32_t>(j));
  h.emplace_back(0.0f, static_cast<std::uint32_t>(n));
  std::sort(h.begin(), h.end());
  std::size_t at = 0;
  while (h[at].second != n) ++at;
  lo = hi = at;
  while (lo > 0 && h[lo].first - h[lo - 1].first <= gap) --lo;
  while (hi + 1 < h.size() && h[hi + 1].first - h[hi].first <= gap) ++hi;
}

}  // namespace

std::size_t keep_own_sheet(const Eigen::Vector3f& p, std::span<Eigen::Vector3f> neighbours,
                           std::span<std::uint32_t> ids, SheetScratch& scratch) {
  const std::size_t n = neighbours.size();
  if (n <= kSheetScalePoints + kSheetMinPoints) return n;  // too few to hold two sheets
  const double gap = kSheetGap * (neighbours[kSheetScalePoints - 1] - p).cast<double>().norm();
  if (!(gap > 0.0)) return n;
  // A first plane through the nearest three (on p's side of a wall 2.5 s thick or more): their
  // triangle's normal, or their least-squares plane with p where they are nearly on a line.
  // The triangle rather than the 3x3 eigenproblem because this runs for every point: the
  // neighbour part of step 1 on a 300k cube, one thread, took 0.156 s without the check,
  // 0.207 s with the eigenproblem, 0.17 s with the triangle (machine under load 2).
  // Then the cheap way out (most points): every height within the gap of p's.
  static_assert(kSheetPlanePoints == 3);
  const Eigen::Vector3d origin = p.cast<double>();
  const Eigen::Vector3d a = neighbours[0].cast<double>() - origin, b = neighbours[1].cast<double>() - origin,
                        c = neighbours[2].cast<double>() - origin;
  Eigen::Vector3d first = (b - a).cross(c - a);
  const double area2 = first.squaredNorm(), size2 = std::max({(b - a).squaredNorm(), (c - a).squaredNorm(), (c - b).squaredNorm()});
  if (area2 > 0.01 * size2 * size2) first /= std::sqrt(area2);  // not a sliver: area over a twentieth of side^2
  else first = fit_local_plane(p, neighbours.first(kSheetPlanePoints)).normal;
  bool far = false;
  for (std::size_t j = 0; j < n && !far; ++j) far = std::abs(first.dot(neighbours[j].cast<double>() - origin)) > gap;
  if (!far) return n;
  std::size_t lo = 0, hi = 0;
  heights_and_run(p, neighbours, first, gap, scratch, lo, hi);
  if (lo == 0 && hi + 1 == scratch.heights.size()) return n;
  // Refitted through the run around p (few points tilt a plane by degrees, which at 5 s from
  // p is a height of a spacing), and the run found again.
  auto& pts = scratch.points;
  pts.clear();
  for (std::size_t t = lo; t <= hi; ++t)
    if (scratch.heights[t].second != n) pts.push_back(neighbours[scratch.heights[t].second]);
  const Eigen::Vector3d normal = pts.size() >= kSheetScalePoints ? fit_local_plane(p, pts).normal : first;
  heights_and_run(p, neighbours, normal, gap, scratch, lo, hi);
  const auto& h = scratch.heights;
  // p's own run must be a sheet: enough neighbours for a ring (a point alone off the surface
  // is for the outlier test to judge, not a sheet of its own), and thin, under two gaps and
  // under the jump: on a surface noisy at this scale (from about 0.5 s) the run is several
  // sigma wide and its tails thin out into jumps that are noise, not a wall. And what lies
  // past a jump must be one too: points at about one height, their spread under half the
  // jump, as the other side of a wall or a face across a slot has them; past a jump at a
  // crease (where the other face's points thin out) they rise on across the neighbourhood.
  const double own = h[hi].first - h[lo].first;
  if (hi - lo < kSheetScalePoints || own > 2.0 * gap) return n;
  const auto sheet = [&](std::size_t from, std::size_t to, double jump) {  // h[from, to)
    const double spread = to > from ? h[to - 1].first - h[from].first : 0.0;
    return to >= from + kSheetMinPoints && spread <= gap && jump >= 2.0 * spread && jump > own;
  };
  const bool below = lo > 0 && sheet(0, lo, h[lo].first - h[lo - 1].first);
  const bool above = hi + 1 < h.size() && sheet(hi + 1, h.size(), h[hi + 1].first - h[hi].first);
  if (!below && !above) return n;
  std::vector<std::uint8_t>& keep = scratch.keep;
  keep.assign(n, 1);
  if (below)
    for (std::size_t t = 0; t < lo; ++t) keep[h[t].second] = 0;
  if (above)
    for (std::size_t t = hi + 1; t < h.size(); ++t) keep[h[t].second] = 0;
  std::size_t kept = 0;
  for (std::size_t j = 0; j < n; ++j)  // stable: the kept ones stay by increasing distance
    if (keep[j]) {
      neighbours[kept] = neighbours[j];
      ids[kept] = ids[j];
      ++kept;
    }
  return kept;
}

}  // namespace sharplines
