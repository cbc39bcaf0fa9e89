#include "sharplines/border.hpp"

#include "sharplines/normals.hpp"

#include "pipeline/graph_search.hpp"
#include "pipeline/parallel_error.hpp"
#include "pipeline/points_within.hpp"
#include "pipeline/ring_mask.hpp"
#include "pipeline/ring_walk.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <type_traits>

namespace sharplines {

namespace {

// Any orthonormal basis (u, v) of the plane normal to `normal`.
void tangent_basis(const Eigen::Vector3f& normal, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const Eigen::Vector3d n = normal.cast<double>().normalized();
  const Eigen::Vector3d helper = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = n.cross(helper).normalized();
  v = n.cross(u);
}

}  // namespace

double largest_ring_gap(const Eigen::Vector3f& p, const Eigen::Vector3f& normal,
                        std::span<const Eigen::Vector3f> neighbours) {
  Eigen::Vector3d u, v;
  tangent_basis(normal, u, v);
  double far = 0.0;
  for (const Eigen::Vector3f& q : neighbours) far = std::max(far, (q - p).cast<double>().norm());
  std::vector<double> angles;
  angles.reserve(neighbours.size());
  for (const Eigen::Vector3f& q : neighbours) {
    const Eigen::Vector3d d = (q - p).cast<double>();
    const double x = d.dot(u), y = d.dot(v);
    if (std::hypot(x, y) <= 1e-6 * far) continue;
    angles.push_back(std::atan2(y, x));
  }
  if (angles.size() < 2) return 2.0 * std::numbers::pi;
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2.0 * std::numbers::pi - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
  return gap;
}

namespace {

constexpr int no_gap = -1;
constexpr int gap_without_sides = -2;  // fewer than two directions: the gap is 2 pi

struct Direction {
  double key, x, y;  // key: a pseudo-angle in [0, 4), increasing with the angle
  int index;
};

// The direction of q seen from p in the tangent basis (u, v), with its pseudo-angle key.
Direction direction_of(const Eigen::Vector3f& p, const Eigen::Vector3f& q, const Eigen::Vector3d& u,
                       const Eigen::Vector3d& v, int index) {
  const Eigen::Vector3d d = (q - p).cast<double>();
  const double x = d.dot(u), y = d.dot(v);
  const double r = y / (std::abs(x) + std::abs(y));  // diamond angle
  return {x >= 0 ? (y >= 0 ? r : 4.0 + r) : 2.0 - r, x, y, index};
}

// The gap threshold with its cosine, taken once per call of detect_border, not per point.
struct GapAngle {
  double angle, cos;
  explicit GapAngle(double a) : angle(a), cos(std::cos(a)) {}
};

// Whether the counter-clockwise angle g from a to b, in [0, 2 pi), exceeds the threshold,
// compared by cosines on the half where cos is monotone.
bool angle_above(const Direction& a, const Direction& b, const GapAngle& t) {
  const double cross = a.x * b.y - a.y * b.x, dot = a.x * b.x + a.y * b.y;
  const double norms = std::sqrt((a.x * a.x + a.y * a.y) * (b.x * b.x + b.y * b.y));
  const bool beyond_pi = cross < 0 || (cross == 0 && dot < 0);
  return t.angle < std::numbers::pi ? (beyond_pi || dot < t.cos * norms) : (cross < 0 && dot > t.cos * norms);
}

// ring_gap_exceeds, also naming a gap above the threshold: returns the position in
// `neighbours` of the direction it starts from (counter-clockwise) and sets *end to the one
// it ends at; no_gap or gap_without_sides otherwise. (u, v): the tangent basis of p's
// normal, computed once per point; `dirs`: a buffer, left sorted by key; *far2 (when
// given): the squared distance of the farthest neighbour, as the directions were filtered.
int gap_above(const Eigen::Vector3f& p, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
              std::span<const Eigen::Vector3f> neighbours, const GapAngle& threshold, int* end,
              std::vector<Direction>& dirs, double* far2_out = nullptr) {
  if (!(threshold.angle < 2.0 * std::numbers::pi)) return no_gap;
  double far2 = 0.0;
  for (const Eigen::Vector3f& q : neighbours) far2 = std::max(far2, (q - p).cast<double>().squaredNorm());
  dirs.clear();
  for (std::size_t k = 0; k < neighbours.size(); ++k) {
    const Direction d = direction_of(p, neighbours[k], u, v, static_cast<int>(k));
    if (d.x * d.x + d.y * d.y > 1e-12 * far2) dirs.push_back(d);  // as largest_ring_gap: within 1e-6 of the farthest
  }
  if (far2_out) *far2_out = far2;
  if (dirs.size() < 2) return gap_without_sides;
  // Insertion sort: a ring or two of neighbours, a few dozen at most. Equal keys may come in
  // any order: they only choose which side of a gap is named, never whether there is one.
  for (std::size_t i = 1; i < dirs.size(); ++i) {
    const Direction d = dirs[i];
    std::size_t j = i;
    for (; j > 0 && dirs[j - 1].key > d.key; --j) dirs[j] = dirs[j - 1];
    dirs[j] = d;
  }
  if (dirs.front().key == dirs.back().key) return gap_without_sides;  // one direction: the wrap is 2 pi
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const Direction& a = dirs[i];
    const Direction& b = dirs[(i + 1) % dirs.size()];
    if (angle_above(a, b, threshold)) {
      *end = b.index;
      return a.index;
    }
  }
  return no_gap;
}

}  // namespace

bool ring_gap_exceeds(const Eigen::Vector3f& p, const Eigen::Vector3f& normal,
                      std::span<const Eigen::Vector3f> neighbours, double threshold) {
  Eigen::Vector3d u, v;
  tangent_basis(normal, u, v);
  thread_local std::vector<Direction> dirs;
  int end = 0;
  return gap_above(p, u, v, neighbours, GapAngle(threshold), &end, dirs) != no_gap;
}

namespace {

// Whether the rings of the two points bounding each gap of p's 1-ring above the threshold
// split every such gap into pieces at or below it. `own` holds the ids of p's ring, `dirs`
// its directions sorted with at least two keys and `far2` their filter (gap_above's, when
// it named a gap). Sound, like gap_sides_close: adding points only splits gaps, so each
// gap's pieces over the directions found inside it are at least those of any larger
// neighbourhood, and a true answer is that of the full ring_depth-ring test (depth >= 2).
// Cheaper than gap_sides_close: only the few directions inside a gap are sorted, and no
// set of ids is kept (a point met twice gives the same direction twice: harmless).
// False when a gap does not close this way: the caller then goes on.
template <class Rings>
bool ring_gaps_close_through_sides(const WorkingPoints& points, const Rings& rings, std::uint32_t p,
                                   const Eigen::Vector3d& u, const Eigen::Vector3d& v, const GapAngle& threshold,
                                   std::span<const std::uint32_t> own, std::span<const Direction> dirs, double far2,
                                   std::vector<Direction>& inside) {
  if (!(threshold.angle < std::numbers::pi)) return false;  // the common case only (90 deg)
  const Eigen::Vector3f& o = points.p[p];
  const auto above = [&](const Direction& a, const Direction& b) { return angle_above(a, b, threshold); };
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const Direction a = dirs[i], b = dirs[(i + 1) % dirs.size()];
    if (!above(a, b)) continue;
    // Whether the directions of some points strictly inside the gap (as pseudo-angles
    // measured from a) split it into pieces at or below the threshold.
    const double span = b.key > a.key ? b.key - a.key : b.key + 4.0 - a.key;
    const auto splits = [&](auto&& for_each_point) {
      inside.clear();
      for_each_point([&](std::uint32_t r) {
        Direction d = direction_of(o, points.p[r], u, v, 0);
        if (!(d.x * d.x + d.y * d.y > 1e-12 * far2)) return;
        const double from_a = d.key >= a.key ? d.key - a.key : d.key + 4.0 - a.key;
        if (from_a <= 0.0 || from_a >= span) return;
        d.key = from_a;
        inside.push_back(d);
      });
      if (inside.empty()) return false;
      std::sort(inside.begin(), inside.end(), [](const Direction& x, const Direction& y) { return x.key < y.key; });
      if (above(a, inside.front()) || above(inside.back(), b)) return false;
      for (std::size_t t = 1; t < inside.size(); ++t)
        if (above(inside[t - 1], inside[t])) return false;
      return true;
    };
    const auto ring_a = rings[own[static_cast<std::size_t>(a.index)]], ring_b = rings[own[static_cast<std::size_t>(b.index)]];
    // First only the points in both sides' rings: usually the apex of the triangle across
    // the gap's far edge, which alone splits an obtuse gap. They are some of the points
    // below, so a split by them is one by those too (1M cube: 1 direction instead of ~12).
    const bool split_by_common = splits([&](auto&& add) {
      for (std::uint32_t x : ring_a) {  // rings of ~6: all pairs, no branch, beat a merge
        bool in_b = false;
        for (std::uint32_t y : ring_b) in_b |= x == y;
        if (in_b) add(x);
      }
    });
    if (split_by_common) continue;
    const bool split_by_all = splits([&](auto&& add) {
      for (std::uint32_t r : ring_a) add(r);
      for (std::uint32_t r : ring_b) add(r);
    });
    if (!split_by_all) return false;
  }
  return true;
}

// Whether adding, round by round, the rings of the two points bounding a gap still above
// the threshold closes every such gap. `near` holds the positions of p's ring on entry, and
// (first, last) its gap. Round r draws on points of the (r + 1)-ring, so `rounds` up to
// ring_depth - 1 stay within the ring_depth-ring and a true answer is that of the full test.
template <class Rings>
bool gap_sides_close(const WorkingPoints& points, const Rings& rings, std::uint32_t p, const Eigen::Vector3d& u,
                     const Eigen::Vector3d& v, const GapAngle& threshold, int rounds, int first, int last,
                     std::vector<std::uint32_t>& ids, std::vector<std::uint32_t>& members,
                     std::vector<Eigen::Vector3f>& near, std::vector<Direction>& dirs) {
  const auto own = rings[p];
  members.assign(own.begin(), own.end());  // the ids of `near`, in its order
  ids.assign(own.begin(), own.end());      // the same and p, sorted
  ids.push_back(p);
  std::sort(ids.begin(), ids.end());
  for (int round = 0; round < rounds && first >= 0; ++round) {
    for (const std::uint32_t side : {members[static_cast<std::size_t>(first)], members[static_cast<std::size_t>(last)]})
      for (std::uint32_t r : rings[side]) {
        const auto at = std::lower_bound(ids.begin(), ids.end(), r);
        if (at != ids.end() && *at == r) continue;
        ids.insert(at, r);
        members.push_back(r);
        near.push_back(points.p[r]);
      }
    first = gap_above(points.p[p], u, v, near, threshold, &last, dirs);
    if (first == no_gap) return true;
  }
  return false;
}

// Drops the connected sets (through the adjacency) of fewer than min_points border points:
// what is left of the interior false positives is isolated.
void drop_small_sets(const Adjacency& adjacency, std::vector<std::uint8_t>& border, int min_points) {
  const std::size_t n = border.size();
  std::vector<std::uint8_t> seen(n, 0);
  std::vector<std::uint32_t> piece, stack;
  for (std::uint32_t s = 0; s < n; ++s) {
    if (!border[s] || seen[s]) continue;
    piece.clear();
    stack.assign(1, s);
    seen[s] = 1;
    while (!stack.empty()) {
      const std::uint32_t v = stack.back();
      stack.pop_back();
      piece.push_back(v);
      for (std::uint32_t w : adjacency[v])
        if (border[w] && !seen[w]) seen[w] = 1, stack.push_back(w);
    }
    if (piece.size() < static_cast<std::size_t>(std::max(min_points, 0)))
      for (std::uint32_t v : piece) border[v] = 0;
  }
}

// detect_border of rings as lists (Adjacency) or as bits over the adjacency (MaskedRings).
template <class Rings>
std::vector<std::uint8_t> border_of(const WorkingPoints& points, const Rings& rings, const Adjacency& adjacency,
                                    const std::vector<Eigen::Vector3f>& normals, const Clustering& clustering,
                                    const BorderParams& params) {
  const std::size_t n = points.size();
  if (rings.size() != n || adjacency.size() != n || normals.size() != n || clustering.label.size() != n)
    throw std::invalid_argument("detect_border: points, rings, adjacency, normals and clusters differ in size");
  const GapAngle threshold(params.angle_deg * std::numbers::pi / 180.0);
  const double mean = clustering.count() ? static_cast<double>(n) / static_cast<double>(clustering.count()) : 0.0;
  std::vector<std::uint8_t> border(n, 0);
  detail::ParallelError error;
#pragma omp parallel
  {
    std::vector<Eigen::Vector3f> near;
    std::vector<std::uint32_t> ids, members, own_ring;
    std::vector<Direction> dirs, inside;
    detail::RingWalk walk;
#pragma omp for schedule(dynamic, 4096)
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) error.run([&] {
      const auto p = static_cast<std::uint32_t>(i);
      if (static_cast<double>(clustering.size[static_cast<std::size_t>(clustering.label[p])]) < mean) return;
      // Adding neighbours can only split gaps, so a point whose 1-ring (or part of its
      // 2-ring, or 2-ring) already has no gap above the threshold has none in its 3-ring
      // either; the result is that of the full ring_depth-ring. Most points stop at the 1-ring
      // or at the rings of the two neighbours bounding its gap (an obtuse Delaunay angle,
      // closed by the triangle across from it), a few random accesses instead of dozens.
      std::span<const std::uint32_t> own;
      if constexpr (std::is_same_v<Rings, Adjacency>) {
        own = rings[p];
      } else {  // indexed below: a copy of the few entries
        const auto ring = rings[p];
        own_ring.assign(ring.begin(), ring.end());
        own = own_ring;
      }
      near.clear();
      for (std::uint32_t q : own) near.push_back(points.p[q]);
      int end = 0;
      Eigen::Vector3d u, v;
      tangent_basis(normals[p], u, v);
      double far2 = 0.0;
      const int start = gap_above(points.p[p], u, v, near, threshold, &end, dirs, &far2);
      if (start == no_gap) return;
      if (start >= 0 && params.ring_depth >= 2 &&
          ring_gaps_close_through_sides(points, rings, p, u, v, threshold, own, dirs, far2, inside))
        return;
      if (start >= 0 && gap_sides_close(points, rings, p, u, v, threshold, params.ring_depth - 1, start, end, ids,
                                        members, near, dirs))
        return;
      walk.start(p);
      near.clear();
      bool gap_above_threshold = true;  // the 1-ring's, found above
      for (int depth = 0; depth < params.ring_depth && gap_above_threshold && walk.expand(rings); ++depth) {
        for (std::uint32_t q : walk.added()) near.push_back(points.p[q]);
        if (depth > 0) gap_above_threshold = gap_above(points.p[p], u, v, near, threshold, &end, dirs) != no_gap;
      }
      border[p] = gap_above_threshold;
    });
  }
  error.rethrow();
  drop_small_sets(adjacency, border, params.min_points);
  return border;
}

}  // namespace

std::vector<std::uint8_t> detect_border(const WorkingPoints& points, const Adjacency& rings,
                                        const Adjacency& adjacency, const std::vector<Eigen::Vector3f>& normals,
                                        const Clustering& clustering, const BorderParams& params) {
  return border_of(points, rings, adjacency, normals, clustering, params);
}

std::vector<std::uint8_t> detail::detect_border_masked(const WorkingPoints& points, const Adjacency& adjacency,
                                                       const RingMask& mask, const std::vector<Eigen::Vector3f>& normals,
                                                       const Clustering& clustering, const BorderParams& params) {
  return border_of(points, detail::MaskedRings(adjacency, mask), adjacency, normals, clustering, params);
}

std::size_t sharpen_knife_edges(LineGraph& lines, const WorkingPoints& points, double edge, double noise,
                                const BorderParams& params, std::vector<std::uint32_t>* sharpened) {
  if (sharpened) sharpened->clear();
  const std::size_t nv = lines.vertex_count();
  if (!(params.fold_share > 0.0) || !(edge > 0.0) || points.size() == 0 ||
      std::find(lines.kind.begin(), lines.kind.end(), CurveKind::border) == lines.kind.end())
    return 0;
  const detail::PointsWithin near(points, 3.0 * edge);
  // Off the plane means farther than 2.5 x the noise: the cloud's (measured), or the local
  // spread below where that is more (a scan's range noise grows at the grazing incidence its
  // borders are seen at: TR12J_OCC's clean scan, 0.1 s of noise over all, about 1 s of spread
  // along its borders, which folded 40% of them), and than a quarter of the mean edge.
  constexpr double kNoiseFloor = 2.5;
  const double floor = std::max(kNoiseFloor * std::max(noise, 0.0), 0.25 * edge);
  constexpr double kSlope = 0.35;           // tan 19 degrees: off the plane, not its noise or curvature
  // The plane of the vertex's own face: the 24 nearest (the 12 nearest tilted with the noise
  // at 1.0 s enough to fold a flat border: the noisy opencube's top, a median share of 0.2).
  constexpr std::size_t kPlanePoints = 24;
  std::vector<double> share(nv, -1.0);  // of the ball that folds; -1 not measured
  detail::ParallelError error;
#pragma omp parallel
  {
    std::vector<std::pair<std::uint32_t, float>> found;
    std::vector<Eigen::Vector3f> nearest;
#pragma omp for schedule(dynamic, 64)
    for (std::int64_t vi = 0; vi < static_cast<std::int64_t>(nv); ++vi) error.run([&] {
      const auto v = static_cast<std::size_t>(vi);
      if (lines.kind[v] != CurveKind::border || lines.degree(static_cast<std::uint32_t>(v)) == 0) return;
      near.find(lines.position[v].cast<float>(), found);
      if (found.size() <= kPlanePoints) return;
      // The nearest by distance, ties by index: the same whatever order find returns them in.
      const auto closer = [](const std::pair<std::uint32_t, float>& a, const std::pair<std::uint32_t, float>& b) {
        return a.second < b.second || (a.second == b.second && a.first < b.first);
      };
      std::partial_sort(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(kPlanePoints), found.end(), closer);
      nearest.clear();
      for (std::size_t k = 1; k < kPlanePoints; ++k) nearest.push_back(points.p[found[k].first]);
      const LocalPlane plane = fit_local_plane(points.p[found[0].first], nearest);
      // The spread of the 12 nearest about their plane: the noise here, where a fold's spread
      // grows with the radius it is fitted over (at the 12 nearest, about one mean edge, it is
      // still small) and the noise's does not.
      const double spread =
          std::sqrt(std::max(fit_local_plane(points.p[found[0].first], std::span(nearest.data(), 11)).lambda[0], 0.0));
      const double off_floor = std::max(floor, kNoiseFloor * spread);
      std::size_t off = 0;
      for (const auto& hit : found) {
        const Eigen::Vector3d d = points.p[hit.first].cast<double>() - plane.centre;
        const double h = std::abs(d.dot(plane.normal)), r = (d - d.dot(plane.normal) * plane.normal).norm();
        off += h > kSlope * r && h > off_floor;
      }
      share[v] = static_cast<double>(off) / static_cast<double>(found.size());
    });
  }
  error.rethrow();
  // Each vertex by the median over the border vertices within kAlong edges of it along the
  // lines: noise folds a true border's neighbourhood here and there, a knife edge all along
  // (medians along the line: plane and opencube at 1.0 s, Pump_Nut's noisy scan at most 0.04,
  // 0.04, 0.06; the propeller's knife edges at 1.0 s 0.15 in the median, 99% above 0.05).
  constexpr int kAlong = 3;
  std::vector<std::uint8_t> folded(nv, 0);
  std::vector<std::uint32_t> mark(nv, UINT32_MAX), frontier, next, reached;
  std::vector<double> values;
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (share[v] < 0.0) continue;
    reached.clear();
    detail::mark_within(lines, v, kAlong, mark, v, frontier, next, &reached);
    values.clear();
    for (std::uint32_t w : reached)
      if (share[w] >= 0.0) values.push_back(share[w]);
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    folded[v] = *mid > params.fold_share;
  }
  std::size_t changed = 0;
  for (std::size_t v = 0; v < nv; ++v)
    if (folded[v]) {
      lines.kind[v] = CurveKind::sharp, ++changed;
      if (sharpened) sharpened->push_back(static_cast<std::uint32_t>(v));
    }
  return changed;
}

std::size_t describe_knife_edges(const LineGraph& lines, const std::vector<std::uint32_t>& vertices,
                                 const WorkingPoints& points, const Clustering& clustering, double radius,
                                 std::size_t min_points, double min_angle_deg, double edge,
                                 std::vector<VertexSides>& sides, std::vector<std::uint32_t>* described_vertices) {
  if (described_vertices) described_vertices->clear();
  if (vertices.empty() || !(radius > 0.0) || !(edge > 0.0) || points.size() == 0) return 0;
  if (sides.size() != lines.vertex_count() || clustering.label.size() != points.size())
    throw std::invalid_argument("describe_knife_edges: sides or labels do not match");
  const detail::PointsWithin near(points, radius);
  const double cos_min = std::cos(min_angle_deg * std::numbers::pi / 180.0);
  std::vector<VertexSides> found_sides(vertices.size());
  std::vector<std::uint8_t> described(vertices.size(), 0);
  detail::ParallelError error;
#pragma omp parallel
  {
    std::vector<std::pair<std::uint32_t, float>> found;
    std::vector<std::uint32_t> all, half[2];
    std::vector<std::int32_t> labels;
#pragma omp for schedule(dynamic, 16)
    for (std::int64_t k = 0; k < static_cast<std::int64_t>(vertices.size()); ++k) error.run([&] {
      const std::uint32_t v = vertices[static_cast<std::size_t>(k)];
      if (v >= lines.vertex_count() || lines.degree(v) == 0) return;
      const Vec3 x = lines.position[v];
      const auto& nb = lines.neighbours[v];
      Vec3 tangent = nb.size() >= 2 ? Vec3(lines.position[nb[1]] - lines.position[nb[0]])
                                    : Vec3(lines.position[nb[0]] - x);
      if (!(tangent.norm() > 0.0)) return;
      tangent.normalize();
      near.find(x.cast<float>(), found);
      if (found.size() < 2 * min_points + 1) return;
      std::sort(found.begin(), found.end());  // by index: the fits do not depend on the search's order
      all.resize(found.size());
      for (std::size_t i = 0; i < found.size(); ++i) all[i] = found[i].first;
      const Eigen::Vector3f xf = x.cast<float>();
      // The blade's mid-plane: through the line and towards the points (they all lie on one
      // side of a knife edge: the mean offset, across the tangent, is the bisector of its two
      // faces). Not the points' best-fit plane: from a wedge of about 55 degrees on, the
      // spread along the bisector is the smallest, and that plane cuts across both faces.
      Vec3 bisector = fit_local_plane(xf, points.p, all).centre - x;
      bisector -= bisector.dot(tangent) * tangent;
      if (!(bisector.norm() > 0.0)) return;
      const Vec3 across = tangent.cross(bisector).normalized();
      half[0].clear(), half[1].clear();
      for (std::uint32_t i : all) half[(points.p[i].cast<double>() - x).dot(across) > 0.0].push_back(i);
      if (half[0].size() < min_points || half[1].size() < min_points) return;
      const LocalPlane plane[2] = {fit_local_plane(xf, points.p, half[0]), fit_local_plane(xf, points.p, half[1])};
      VertexSides out;
      out.count = 2;
      for (int h = 0; h < 2; ++h) {
        const LocalPlane& own = plane[h];
        VertexSide& side = out.side[static_cast<std::size_t>(h)];
        // Outward: away from the other half (a knife edge is convex: the part ends there).
        side.normal = own.normal.dot(plane[1 - h].centre - own.centre) > 0.0 ? Vec3(-own.normal) : own.normal;
        // Into the half, across the line: its centre's offset without the parts along the
        // tangent and the normal.
        Vec3 in = own.centre - x;
        in -= in.dot(tangent) * tangent;
        in -= in.dot(own.normal) * own.normal;
        if (!(in.norm() > 0.0)) return;
        side.inward = in.normalized();
        // The point whose outward normal orients the side (orient_sides): the nearest past 2
        // mean edges, on the face proper (a rim point's normal, fitted over both faces, is
        // neither's); the face reaches the vertex as its nearest point does.
        std::uint32_t on_face = UINT32_MAX;
        double best = INFINITY, best_on_face = INFINITY;
        labels.clear();
        for (std::uint32_t i : half[h]) {
          const double d2 = (points.p[i].cast<double>() - x).squaredNorm();
          best = std::min(best, d2);
          if (d2 >= 4.0 * edge * edge && d2 < best_on_face) best_on_face = d2, on_face = i;
          labels.push_back(clustering.label[i]);
        }
        if (on_face == UINT32_MAX) return;
        // The half's most common cluster (ties: the lower id).
        std::sort(labels.begin(), labels.end());
        std::size_t most = 0;
        for (std::size_t from = 0, to = 0; from < labels.size(); from = to) {
          while (to < labels.size() && labels[to] == labels[from]) ++to;
          if (to - from > most) most = to - from, side.cluster = labels[from];
        }
        side.point = on_face;
        side.reach = std::sqrt(best) / edge;
      }
      // Two faces only where their planes meet at the angle (a face's end: its halves lie either
      // side of its own plane, one plane's noise).
      if (std::abs(out.side[0].normal.dot(out.side[1].normal)) > cos_min) return;
      found_sides[static_cast<std::size_t>(k)] = out;
      described[static_cast<std::size_t>(k)] = 1;
    });
  }
  error.rethrow();
  std::size_t count = 0;
  for (std::size_t k = 0; k < vertices.size(); ++k)
    if (described[k]) {
      sides[vertices[k]] = found_sides[k], ++count;
      if (described_vertices) described_vertices->push_back(vertices[k]);
    }
  return count;
}

}  // namespace sharplines
