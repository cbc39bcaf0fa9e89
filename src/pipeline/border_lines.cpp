#include "sharplines/border_lines.hpp"

#include "sharplines/mst.hpp"
#include "sharplines/prune.hpp"

#include "pipeline/graph_search.hpp"

#include <algorithm>
#include <stdexcept>

namespace sharplines {

LineGraph border_lines(const WorkingPoints& points, const Adjacency& adjacency,
                          const std::vector<std::uint8_t>& border, double spacing, int d_max,
                          const BorderParams& params) {
  const std::size_t n = points.size();
  if (adjacency.size() != n || border.size() != n)
    throw std::invalid_argument("border_lines: points, adjacency and border flags differ in size");
  const double radius = params.group_radius * spacing;

  // Groups, seeded in index order.
  constexpr std::int32_t none = -1;
  std::vector<std::int32_t> group(n, none);
  ClusterGraph g;
  std::vector<std::uint32_t> members, stack;
  for (std::uint32_t s = 0; s < n; ++s) {
    if (!border[s] || group[s] != none) continue;
    const std::int32_t id = static_cast<std::int32_t>(g.vertex_count());
    members.clear();
    stack.assign(1, s);
    group[s] = id;
    while (!stack.empty()) {
      const std::uint32_t v = stack.back();
      stack.pop_back();
      members.push_back(v);
      for (std::uint32_t w : adjacency[v])
        if (border[w] && group[w] == none && (points.p[w] - points.p[s]).cast<double>().norm() <= radius)
          group[w] = id, stack.push_back(w);
    }
    std::sort(members.begin(), members.end());  // sums in a fixed order
    Vec3 centre = Vec3::Zero();
    for (std::uint32_t v : members) centre += points.p[v].cast<double>();
    centre /= static_cast<double>(members.size());
    g.add_vertex(centre, static_cast<std::uint32_t>(members.size()), false, -1, CurveKind::border);
  }
  if (g.vertex_count() == 0) return LineGraph(std::move(g));
  for (std::uint32_t v = 0; v < n; ++v) {
    if (group[v] == none) continue;
    for (std::uint32_t w : adjacency[v])
      if (group[w] != none && group[w] != group[v])
        g.add_edge(static_cast<std::uint32_t>(group[v]), static_cast<std::uint32_t>(group[w]));
  }

  LineGraph lines = prune_branches(mst_forest(g), std::max(d_max, 1));
  std::fill(lines.kind.begin(), lines.kind.end(), CurveKind::border);
  std::fill(lines.cluster.begin(), lines.cluster.end(), -1);
  std::fill(lines.large.begin(), lines.large.end(), std::uint8_t{0});

  // Join line ends to each other: the cut the spanning tree made in each loop, and gaps.
  const double max_gap = params.max_gap * spacing;
  const int depth = 2 * std::max(d_max, 1);
  std::vector<std::uint32_t> ends, stamp(lines.vertex_count(), 0), frontier, next;
  for (std::uint32_t v = 0; v < lines.vertex_count(); ++v)
    if (lines.degree(v) == 1) ends.push_back(v);
  std::uint32_t mark = 0;
  for (std::uint32_t a : ends) {
    if (lines.degree(a) != 1) continue;
    std::uint32_t best = a;
    double best_d = max_gap;
    bool searched = false;  // the vertices near a along the lines, marked once, when first needed
    for (std::uint32_t b : ends) {
      if (b == a || lines.degree(b) != 1) continue;
      const double d = (lines.position[a] - lines.position[b]).norm();
      if (d > best_d || (d == best_d && best != a)) continue;
      if (!searched) detail::mark_within(lines, a, depth, stamp, ++mark, frontier, next), searched = true;
      if (stamp[b] == mark) continue;  // a path of `depth` or fewer edges links them
      best = b, best_d = d;
    }
    if (best != a) lines.add_edge(a, best);
  }
  return lines;
}

}  // namespace sharplines
