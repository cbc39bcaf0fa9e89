#include "sharplines/curve_geometry.hpp"

#include "pipeline/union_find.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>

namespace sharplines {

namespace {

// A relation between two (vertex, face) nodes: same orientation (flip 0) or opposite (1).
struct Relation {
  double weight;
  std::uint32_t a, b;
  std::uint8_t flip;
};

// Relations below this weight decide nothing: faces within 3 degrees of parallel, or a face's
// normals at consecutive vertices nearly perpendicular (a fit gone wrong).
constexpr double min_weight = 0.05;
// A tree's flux below this share of the sum of its |n . (x - c)| says nothing of its outside.
constexpr double undecided_flux = 0.05;

}  // namespace

void describe_curves(Curves& curves, const ClusterGraph& g, const std::vector<VertexSides>& sides) {
  const std::size_t nv = g.vertex_count();
  if (sides.size() != nv) throw std::invalid_argument("describe_curves: one VertexSides per vertex of the graph expected");
  std::vector<std::uint32_t> vertex_of;  // position -> vertex of g
  for (std::uint32_t v = 0; v < nv; ++v)
    if (g.degree(v) > 0) vertex_of.push_back(v);
  if (vertex_of.size() != curves.positions.size())
    throw std::invalid_argument("describe_curves: the curves do not come from this graph");

  // Nodes: (vertex, side), numbered vertex by vertex.
  std::vector<std::uint32_t> first(nv + 1, 0);
  for (std::uint32_t v = 0; v < nv; ++v) first[v + 1] = first[v] + sides[v].count;
  const std::uint32_t nodes = first[nv];
  const auto side_of = [&](std::uint32_t node) -> const VertexSide& {
    const auto v = static_cast<std::uint32_t>(std::upper_bound(first.begin(), first.end(), node) - first.begin() - 1);
    return sides[v].side[node - first[v]];
  };

  std::vector<Relation> relations;
  // Vertices near each other: each face's normals nearly agree when oriented alike.
  const auto relate_along = [&](std::uint32_t v, std::uint32_t w) {
    for (std::uint32_t i = 0; i < sides[v].count; ++i)
      for (std::uint32_t j = 0; j < sides[w].count; ++j) {
        if (sides[v].side[i].cluster != sides[w].side[j].cluster) continue;
        const double c = sides[v].side[i].normal.dot(sides[w].side[j].normal);
        if (std::abs(c) >= min_weight) relations.push_back({std::abs(c), first[v] + i, first[w] + j, std::uint8_t(c < 0)});
      }
  };
  for (std::uint32_t v = 0; v < nv; ++v) {
    const VertexSides& s = sides[v];
    for (std::uint32_t i = 0; i < s.count; ++i)
      for (std::uint32_t j = i + 1; j < s.count; ++j) {
        const double p = s.side[i].normal.dot(s.side[j].inward), q = s.side[j].normal.dot(s.side[i].inward);
        const double w = std::min(std::abs(p), std::abs(q));
        if (w >= min_weight) relations.push_back({w, first[v] + i, first[v] + j, std::uint8_t(p * q < 0)});
      }
    for (std::uint32_t w : g.neighbours[v])
      if (v < w) relate_along(v, w);
    // Across a vertex without sides (a junction or a vertex the localisation could not
    // fit): its neighbours are each other's, or the curves meeting there would not be related.
    if (s.count == 0)
      for (std::uint32_t a : g.neighbours[v])
        for (std::uint32_t b : g.neighbours[v])
          if (a < b) relate_along(a, b);
  }
  // The maximum spanning forest (Kruskal; ties by node ids, so the result is one).
  std::sort(relations.begin(), relations.end(), [](const Relation& x, const Relation& y) {
    return std::tie(y.weight, x.a, x.b) < std::tie(x.weight, y.a, y.b);
  });
  detail::DisjointSets sets(nodes);
  std::vector<std::vector<std::pair<std::uint32_t, std::uint8_t>>> tree(nodes);
  for (const Relation& r : relations)
    if (sets.unite(r.a, r.b)) tree[r.a].emplace_back(r.b, r.flip), tree[r.b].emplace_back(r.a, r.flip);
  // Signs along each tree from its smallest node, then each tree turned outward by its flux.
  std::vector<double> sign(nodes, 0.0);
  std::vector<std::uint8_t> visited(nodes, 0);
  std::vector<std::uint32_t> order;
  const auto position_of_node = [&](std::uint32_t node) {
    const auto v = static_cast<std::uint32_t>(std::upper_bound(first.begin(), first.end(), node) - first.begin() - 1);
    return g.position[v];
  };
  for (std::uint32_t root = 0; root < nodes; ++root) {
    if (visited[root]) continue;
    order.assign(1, root);
    sign[root] = 1.0;
    visited[root] = 1;
    for (std::size_t k = 0; k < order.size(); ++k)
      for (const auto& [m, flip] : tree[order[k]])
        if (!visited[m]) visited[m] = 1, sign[m] = flip ? -sign[order[k]] : sign[order[k]], order.push_back(m);
    Vec3 centre = Vec3::Zero();
    for (std::uint32_t m : order) centre += position_of_node(m);
    centre /= static_cast<double>(order.size());
    double flux = 0.0, scale = 0.0;
    for (std::uint32_t m : order) {
      const double f = side_of(m).normal.dot(position_of_node(m) - centre);
      flux += sign[m] * f, scale += std::abs(f);
    }
    // A tree whose flux is about nothing (a single straight crease: every normal is
    // perpendicular to the line through the centre) has no outside: left unoriented.
    const double turn = !(std::abs(flux) > undecided_flux * scale) ? 0.0 : flux < 0.0 ? -1.0 : 1.0;
    for (std::uint32_t m : order) sign[m] = turn * sign[m];
  }
  // The outward normal of side i of v; zero where its tree is undecided.
  const auto outward = [&](std::uint32_t v, std::uint32_t i) { return Vec3(sign[first[v] + i] * sides[v].side[i].normal); };

  curves.geometry.assign(curves.curves.size(), CurveGeometry{});
  curves.side_normal_a.assign(curves.positions.size(), Vec3::Zero());
  curves.side_normal_b.assign(curves.positions.size(), Vec3::Zero());
  for (std::size_t ci = 0; ci < curves.curves.size(); ++ci) {
    const Curve& c = curves.curves[ci];
    CurveGeometry& geo = curves.geometry[ci];
    const bool border = c.kind == CurveKind::border;
    const std::uint8_t want = border ? 1 : 2;
    // Its vertices of degree 2 with the sides a vertex of its kind has; or its ends.
    std::vector<std::uint32_t> use;
    for (std::uint32_t p : c.vertices)
      if (g.degree(vertex_of[p]) == 2 && sides[vertex_of[p]].count == want) use.push_back(vertex_of[p]);
    if (use.empty())
      for (std::uint32_t p : c.vertices)
        if (g.degree(vertex_of[p]) <= 2 && sides[vertex_of[p]].count == want) use.push_back(vertex_of[p]);
    if (use.empty()) continue;
    const auto pair_of = [&](std::uint32_t v) {
      const VertexSides& s = sides[v];
      const std::int32_t a = s.side[0].cluster, b = border ? -1 : s.side[1].cluster;
      return border ? std::pair{a, b} : std::pair{std::min(a, b), std::max(a, b)};
    };
    std::map<std::pair<std::int32_t, std::int32_t>, std::size_t> votes;
    for (std::uint32_t v : use) ++votes[pair_of(v)];
    const auto best = std::max_element(votes.begin(), votes.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
    std::tie(geo.face_a, geo.face_b) = best->first;
    if (border) continue;
    double angle_sum = 0.0;
    std::size_t angles = 0, convex = 0, concave = 0;
    for (std::uint32_t v : use) {
      if (pair_of(v) != best->first) continue;
      const VertexSides& s = sides[v];
      const double cosine = std::clamp(s.side[0].inward.dot(s.side[1].inward), -1.0, 1.0);
      if (s.side[0].inward.isZero() || s.side[1].inward.isZero()) continue;
      angle_sum += std::acos(cosine) * 180.0 / std::numbers::pi;
      ++angles;
      const double p = outward(v, 0).dot(s.side[1].inward), q = outward(v, 1).dot(s.side[0].inward);
      if (p < 0 && q < 0) ++convex;
      else if (p > 0 && q > 0) ++concave;
    }
    if (angles > 0) geo.dihedral_deg = angle_sum / static_cast<double>(angles);
    geo.convexity = convex > concave ? Convexity::convex : concave > convex ? Convexity::concave : Convexity::unknown;
  }
  // Per position: the outward normals of the curve's two faces.
  for (std::size_t ci = 0; ci < curves.curves.size(); ++ci) {
    const CurveGeometry& geo = curves.geometry[ci];
    for (std::uint32_t p : curves.curves[ci].vertices) {
      const std::uint32_t v = vertex_of[p];
      const VertexSides& s = sides[v];
      if (g.degree(v) > 2 || s.count == 0 || s.count > 2) continue;
      std::uint32_t a = 0, b = 1;  // the vertex's sides for face_a, face_b
      if (s.count == 2) {
        const std::int32_t c0 = s.side[0].cluster, c1 = s.side[1].cluster;
        const bool swapped = c0 == geo.face_a || c1 == geo.face_b   ? false
                             : c1 == geo.face_a || c0 == geo.face_b ? true
                                                                    : c1 < c0;
        if (swapped) std::swap(a, b);
        curves.side_normal_b[p] = outward(v, b);
      }
      curves.side_normal_a[p] = outward(v, a);
    }
  }
}

}  // namespace sharplines
