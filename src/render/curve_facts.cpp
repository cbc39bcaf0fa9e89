// Per-curve facts for the viewer page (html_view.hpp): which two faces a curve separates and
// how sharply they meet, from the clusters of step 1 around it.
#include "sharplines/html_view.hpp"

#include "core/point_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace sharplines {
namespace {

// Sampled vertices of a curve: enough to vote for its faces, few enough that a curve of
// thousands of vertices costs no more than ~24 ball searches.
constexpr std::size_t samples_per_curve = 24;
// Ball radius, in s: 4 s holds ~50 points, a dozen or more on each side of a crease.
constexpr double ball_radius_s = 4.0;

}  // namespace

std::vector<CurveFacts> curve_facts(std::span<const Vec3> points, std::span<const std::int32_t> cluster,
                                    std::span<const std::uint8_t> small, const Curves& lines, double spacing) {
  std::vector<CurveFacts> out(lines.curves.size());
  for (std::size_t c = 0; c < lines.curves.size(); ++c) {
    const Curve& curve = lines.curves[c];
    CurveFacts& f = out[c];
    f.vertices = curve.vertices.size();
    f.closed = curve.closed;
    f.kind = curve.kind;
    const std::size_t m = curve.vertices.size();
    for (std::size_t i = 0; i + 1 < m + (curve.closed && m > 2 ? 1 : 0); ++i)
      f.length += (lines.positions[curve.vertices[(i + 1) % m]] - lines.positions[curve.vertices[i]]).norm();
    f.bend_deg = std::numeric_limits<double>::quiet_NaN();
  }
  if (cluster.size() != points.size() || points.size() < 2 || lines.curves.empty()) return out;
  PointsAdaptor adaptor{points};
  PointTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  if (!(spacing > 0)) {
    // s unknown: the mean nearest-neighbour distance over an even sample of 2000 points, from
    // this tree (mean_nearest_neighbour_distance, over every point and with a tree of its
    // own, was about 1.4 CPU-seconds of the page's cost on 1M points, by perf).
    const std::size_t step = std::max<std::size_t>(1, points.size() / 2000);
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < points.size(); i += step, ++count) {
      std::uint32_t index[2];
      double dist2[2] = {0, 0};
      nanoflann::KNNResultSet<double, std::uint32_t> result(2);
      result.init(index, dist2);
      tree.findNeighbors(result, points[i].data(), nanoflann::SearchParams(32, 0.0, true));
      sum += std::sqrt(dist2[1]);
    }
    spacing = sum / static_cast<double>(count);
  }
  if (!(spacing > 0)) return out;
  const double r = ball_radius_s * spacing;
  const nanoflann::SearchParams unsorted(32, 0.0f, false);
  std::vector<std::pair<std::uint32_t, double>> found;

  for (std::size_t c = 0; c < lines.curves.size(); ++c) {
    const Curve& curve = lines.curves[c];
    const std::size_t m = curve.vertices.size();
    if (m < 2) continue;
    const std::size_t count = std::min(m, samples_per_curve);
    // Per sample: its position, tangent and the points found around it.
    struct Sample { Vec3 at, tangent; std::vector<std::uint32_t> near; };
    std::vector<Sample> samples;
    std::map<std::int32_t, std::size_t> votes;
    for (std::size_t s = 0; s < count; ++s) {
      const std::size_t i = count == 1 ? 0 : s * (m - 1) / (count - 1);
      const Vec3& p = lines.positions[curve.vertices[i]];
      const Vec3& prev = lines.positions[curve.vertices[i > 0 ? i - 1 : (curve.closed ? m - 1 : 0)]];
      const Vec3& next = lines.positions[curve.vertices[i + 1 < m ? i + 1 : (curve.closed ? 0 : m - 1)]];
      Vec3 t = next - prev;
      if (t.norm() == 0) continue;
      Sample sample{p, t.normalized(), {}};
      found.clear();
      tree.radiusSearch(p.data(), r * r, found, unsorted);
      for (const auto& [k, d2] : found) {
        if (!small.empty() && small[k]) continue;
        sample.near.push_back(k);
        ++votes[cluster[k]];
      }
      samples.push_back(std::move(sample));
    }
    // The two clusters with most votes (ties: the lower id, so the answer is deterministic).
    std::vector<std::pair<std::size_t, std::int32_t>> ranked;
    for (const auto& [id, n] : votes) ranked.push_back({n, id});
    std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    CurveFacts& f = out[c];
    if (!ranked.empty()) f.faces[0] = ranked[0].second, f.face_points[0] = ranked[0].first;
    // A second face only with at least a fifth of the first's points: a border has one.
    if (ranked.size() < 2 || 5 * ranked[1].first < ranked[0].first) continue;
    f.faces[1] = ranked[1].second, f.face_points[1] = ranked[1].first;
    std::vector<double> bends;
    for (const Sample& s : samples) {
      Vec3 centre[2] = {Vec3::Zero(), Vec3::Zero()};
      std::size_t n[2] = {0, 0};
      for (std::uint32_t k : s.near)
        for (int side = 0; side < 2; ++side)
          if (cluster[k] == f.faces[side]) centre[side] += points[k], ++n[side];
      if (n[0] < 3 || n[1] < 3) continue;
      // The directions from the curve into each face, across it (tangent part removed).
      Vec3 d[2];
      for (int side = 0; side < 2; ++side) {
        const Vec3 v = centre[side] / static_cast<double>(n[side]) - s.at;
        d[side] = v - s.tangent * s.tangent.dot(v);
      }
      if (d[0].norm() == 0 || d[1].norm() == 0) continue;
      const double cosine = std::clamp(d[0].normalized().dot(d[1].normalized()), -1.0, 1.0);
      bends.push_back(180.0 - std::acos(cosine) * 180.0 / M_PI);
    }
    if (bends.empty()) continue;
    std::nth_element(bends.begin(), bends.begin() + bends.size() / 2, bends.end());
    f.bend_deg = bends[bends.size() / 2];
  }
  return out;
}

}  // namespace sharplines
