#include "sharplines/eval.hpp"

#include "sharplines/error.hpp"

#include "pipeline/union_find.hpp"

#include <algorithm>
#include <numeric>
#include <string>
#include <utility>

namespace sharplines {

GraphStats graph_stats(const Curves& curves) {
  // Vertex ids: one per distinct position among those the curves use. Sorting the used
  // indices by position puts equal positions side by side (no hashing of doubles needed;
  // == also merges -0.0 with 0.0).
  std::vector<std::uint32_t> used;
  std::vector<std::uint8_t> seen(curves.positions.size(), 0);
  for (const Curve& c : curves.curves)
    for (std::uint32_t v : c.vertices) {
      if (v >= curves.positions.size())
        throw InputError("", "curve vertex " + std::to_string(v) + " out of range (" +
                                 std::to_string(curves.positions.size()) + " positions)");
      if (seen[v]) continue;
      if (curves.positions[v].hasNaN()) throw InputError("", "curve vertex " + std::to_string(v) + " has a NaN position");
      used.push_back(v);
      seen[v] = 1;
    }
  // Sorted as (x, y, z, index) records: contiguous, so the sort does not chase indices.
  struct Record {
    double x, y, z;
    std::uint32_t v;
    bool same_place(const Record& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  std::vector<Record> records;
  records.reserve(used.size());
  for (std::uint32_t v : used) {
    const Vec3& p = curves.positions[v];
    records.push_back({p.x(), p.y(), p.z(), v});
  }
  std::sort(records.begin(), records.end(), [](const Record& a, const Record& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    if (a.z != b.z) return a.z < b.z;
    return a.v < b.v;
  });
  std::vector<std::uint32_t> id(curves.positions.size(), 0);
  std::uint32_t count = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (i > 0 && !records[i].same_place(records[i - 1])) ++count;
    id[records[i].v] = count;
  }
  if (!records.empty()) ++count;

  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(curves.segment_count());
  auto add = [&](std::uint32_t a, std::uint32_t b) {
    a = id[a];
    b = id[b];
    if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
  };
  for (const Curve& c : curves.curves) {
    for (std::size_t i = 1; i < c.vertices.size(); ++i) add(c.vertices[i - 1], c.vertices[i]);
    if (c.closed && c.vertices.size() > 2) add(c.vertices.back(), c.vertices.front());
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

  std::vector<std::uint32_t> degree(count, 0);
  detail::DisjointSets sets(count);
  std::size_t components = count;
  for (const auto& [a, b] : edges) {
    ++degree[a];
    ++degree[b];
    components -= sets.unite(a, b);
  }

  GraphStats s;
  s.vertices = count;
  s.edges = edges.size();
  s.components = components;
  for (std::uint32_t d : degree) {
    if (d == 1) ++s.endpoints;
    if (d >= 3) ++s.junctions;
  }
  s.cycles = s.edges + s.components - s.vertices;
  return s;
}

}  // namespace sharplines
