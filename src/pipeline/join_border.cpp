#include "sharplines/join_border.hpp"

#include "core/point_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sharplines {

JoinBorderDistances join_border_distances(const BorderParams& params, int d_max, double spacing) {
  return {.reach = (d_max + 1) * spacing, .clear = params.clear * spacing, .far = params.far * spacing};
}

LineGraph join_border(const LineGraph& sharp_in, const LineGraph& border, const std::vector<Vec3>& border_points,
                         const JoinBorderDistances& params, std::size_t* joined) {
  // Distance of each sharp vertex to the nearest border point.
  const std::size_t ns = sharp_in.vertex_count();
  std::vector<double> dist(ns, std::numeric_limits<double>::infinity());
  if (!border_points.empty()) {
    PointsAdaptor cloud{border_points};
    PointTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    for (std::uint32_t v = 0; v < ns; ++v) {
      std::uint32_t idx = 0;
      double d2 = 0.0;
      if (tree.knnSearch(sharp_in.position[v].data(), 1, &idx, &d2) == 1) dist[v] = std::sqrt(d2);
    }
  }
  std::vector<std::uint8_t> keep(ns, 0);
  for (std::uint32_t v = 0; v < ns; ++v) keep[v] = dist[v] > params.clear;
  // Pieces left wholly near the border go too.
  std::vector<std::uint8_t> seen(ns, 0);
  std::vector<std::uint32_t> piece, stack;
  for (std::uint32_t s = 0; s < ns; ++s) {
    if (!keep[s] || seen[s]) continue;
    piece.clear();
    stack.assign(1, s);
    seen[s] = 1;
    double farthest = 0.0;
    while (!stack.empty()) {
      const std::uint32_t v = stack.back();
      stack.pop_back();
      piece.push_back(v);
      farthest = std::max(farthest, dist[v]);
      for (std::uint32_t w : sharp_in.neighbours[v])
        if (keep[w] && !seen[w]) seen[w] = 1, stack.push_back(w);
    }
    if (farthest <= params.far)
      for (std::uint32_t v : piece) keep[v] = 0;
  }
  LineGraph g = sharp_in.induced(keep);
  const LineGraph sharp = g;
  const auto offset = static_cast<std::uint32_t>(sharp.vertex_count());
  for (std::uint32_t v = 0; v < border.vertex_count(); ++v)
    g.add_vertex(border.position[v], border.size[v], false, -1, CurveKind::border);
  for (const auto& [a, b] : border.edges()) g.add_edge(a + offset, b + offset);
  std::size_t count = 0;
  if (border.vertex_count() > 0) {
    PointsAdaptor cloud{border.position};
    PointTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    for (std::uint32_t p = 0; p < offset; ++p) {
      if (sharp.degree(p) != 1) continue;
      std::uint32_t idx = 0;
      double d2 = 0.0;
      if (tree.knnSearch(sharp.position[p].data(), 1, &idx, &d2) == 1 && d2 <= params.reach * params.reach) {
        g.add_edge(p, idx + offset);
        ++count;
      }
    }
  }
  if (joined) *joined = count;
  return g;
}

}  // namespace sharplines
