// sample_mesh: repair, area-uniform (or scanner) sampling, and the ground truth of a mesh.
#include "sharplines/mesh_sample.hpp"

#include "detail.hpp"

#include "sharplines/error.hpp"
#include "sharplines/spacing.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <string>
#include <unordered_set>

namespace sharplines {

namespace {

using Triangle = std::array<std::uint32_t, 3>;

Vec3 area_vector(const TriangleMesh& m, const Triangle& t) {
  return (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
}

// Zero area up to rounding: |(b - a) x (c - a)| at most 1e-12 of the longest side squared.
// A sliver this thin has no meaningful normal, which the dihedral angles would need.
bool zero_area(const TriangleMesh& m, const Triangle& t) {
  const Vec3 &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
  const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return area_vector(m, t).norm() <= 1e-12 * longest2;
}

struct Edge {
  std::uint32_t a, b;  // a < b
  std::uint32_t face;
  bool forward;  // the face runs a -> b (else b -> a)
};

// Every triangle's three edges, sorted so that the triangles of one edge are adjacent.
std::vector<Edge> sorted_edges(const TriangleMesh& m) {
  std::vector<Edge> edges;
  edges.reserve(3 * m.triangles.size());
  for (std::uint32_t f = 0; f < m.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = m.triangles[f][k], v = m.triangles[f][(k + 1) % 3];
      edges.push_back({std::min(u, v), std::max(u, v), f, u < v});
    }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& x, const Edge& y) { return std::tie(x.a, x.b, x.face) < std::tie(y.a, y.b, y.face); });
  return edges;
}

// Degrees between two faces' normals across an edge, oriented alike first: consistently
// oriented neighbours run their common edge in opposite directions, so when both run it the
// same way one normal is flipped.
double dihedral_degrees(const Vec3& n1, bool forward1, const Vec3& n2, bool forward2) {
  const Vec3 m2 = forward1 == forward2 ? Vec3(-n2) : n2;
  return std::atan2(n1.cross(m2).norm(), n1.dot(m2)) * 180.0 / std::numbers::pi;
}

// Border vertices on another triangle's border edge (a T-junction: the faces on either side
// are triangulated apart, as CAD exports often do where two faces meet) leave that edge
// unshared, so it would read as an open border where the surface is in fact closed. Splitting
// each such edge at the vertices on it makes the two sides share their pieces again: an edge
// split at every border vertex in its interior, on both sides, gives the same pieces.
struct VertexCloud {  // nanoflann's view of the border vertices
  const TriangleMesh* mesh;
  const std::vector<std::uint32_t>* ids;
  std::size_t kdtree_get_point_count() const { return ids->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return mesh->positions[(*ids)[i]][static_cast<Eigen::Index>(dim)];
  }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};

TriangleMesh split_t_junctions(const TriangleMesh& mesh, std::size_t& t_junctions) {
  using synth_detail::edge_key;
  t_junctions = 0;
  const std::vector<Edge> edges = sorted_edges(mesh);
  std::unordered_set<std::uint64_t> border;  // edges of one triangle, and the pieces they are cut into
  std::vector<std::uint32_t> border_vertices;
  std::vector<char> touches_border(mesh.triangles.size(), 0);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b) ++j;
    if (j - i == 1) {
      border.insert(edge_key(edges[i].a, edges[i].b));
      border_vertices.push_back(edges[i].a);
      border_vertices.push_back(edges[i].b);
      touches_border[edges[i].face] = 1;
    }
    i = j;
  }
  if (border.empty()) return mesh;
  std::sort(border_vertices.begin(), border_vertices.end());
  border_vertices.erase(std::unique(border_vertices.begin(), border_vertices.end()), border_vertices.end());

  // Within 1e-5 of the box's diagonal: a tessellator's vertex on an edge is off it by the
  // rounding of float coordinates (STL), about 1e-7 of them.
  Vec3 lo = mesh.positions[border_vertices[0]], hi = lo;
  for (std::uint32_t v : border_vertices) lo = lo.cwiseMin(mesh.positions[v]), hi = hi.cwiseMax(mesh.positions[v]);
  const double eps = 1e-5 * std::max((hi - lo).norm(), std::numeric_limits<double>::min());

  const VertexCloud cloud{&mesh, &border_vertices};
  nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, VertexCloud>, VertexCloud, 3, std::uint32_t>
      tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  std::vector<std::pair<std::uint32_t, double>> found;
  std::vector<std::pair<double, std::uint32_t>> on_edge;  // (parameter along the edge, vertex)
  std::vector<char> split_vertex(mesh.positions.size(), 0);
  // The border vertices strictly inside segment u-v, in order from u, but `corner` (the
  // triangle's own third corner: a sliver's lies within eps of its edge).
  auto vertices_on = [&](std::uint32_t u, std::uint32_t v, std::uint32_t corner) {
    on_edge.clear();
    const Vec3 a = mesh.positions[u], d = mesh.positions[v] - a;
    const double length = d.norm();
    if (!(length > 2 * eps)) return;
    const Vec3 mid = a + 0.5 * d;
    const double r = 0.5 * length + eps;
    tree.radiusSearch(mid.data(), r * r, found, nanoflann::SearchParams(32, 0.0, false));
    for (const auto& [k, d2] : found) {
      const std::uint32_t w = border_vertices[k];
      if (w == u || w == v || w == corner) continue;
      const Vec3 aw = mesh.positions[w] - a;
      const double along = aw.dot(d) / length;
      if (along <= eps || along >= length - eps || (aw - along / length * d).norm() > eps) continue;
      on_edge.emplace_back(along, w);
    }
    std::sort(on_edge.begin(), on_edge.end());
  };

  TriangleMesh out;
  out.positions = mesh.positions;
  out.triangles.reserve(mesh.triangles.size());
  std::vector<Triangle> pending, pieces;
  std::vector<std::uint32_t> used;  // the vertices a triangle's pieces were cut at
  // Each split cuts an edge into strictly shorter ones between existing vertices, so it ends;
  // the cap bounds the work on pathological input (float coordinates of 1e30 and slivers, as
  // the fuzzer makes them): such a triangle is left whole.
  constexpr std::size_t kMaxPieces = 64;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    if (!touches_border[f]) {
      out.triangles.push_back(mesh.triangles[f]);
      continue;
    }
    // Split one border edge at a time, fanning from the opposite corner; the pieces are
    // checked again for the triangle's other border edges.
    pending.assign(1, mesh.triangles[f]);
    pieces.clear();
    used.clear();
    std::size_t splits = 0;
    while (!pending.empty() && splits <= kMaxPieces) {
      const Triangle t = pending.back();
      pending.pop_back();
      bool split = false;
      for (int k = 0; k < 3 && !split; ++k) {
        const std::uint32_t x = t[k], y = t[(k + 1) % 3], z = t[(k + 2) % 3];
        if (!border.count(edge_key(x, y))) continue;
        vertices_on(x, y, z);
        if (on_edge.empty()) continue;
        split = true;
        splits += on_edge.size();
        std::uint32_t prev = x;
        std::vector<Triangle> fan;
        for (const auto& [along, w] : on_edge) {
          fan.push_back({prev, w, z});
          border.insert(edge_key(prev, w));
          used.push_back(w);
          prev = w;
        }
        fan.push_back({prev, y, z});
        border.insert(edge_key(prev, y));
        // In reverse, so that the pieces come out in order along the edge.
        pending.insert(pending.end(), fan.rbegin(), fan.rend());
      }
      if (!split) pieces.push_back(t);
    }
    if (splits > kMaxPieces) {
      pieces.assign(1, mesh.triangles[f]);
      used.clear();
    }
    for (std::uint32_t w : used) {
      t_junctions += !split_vertex[w];
      split_vertex[w] = 1;
    }
    out.triangles.insert(out.triangles.end(), pieces.begin(), pieces.end());
  }
  return out;
}

struct FeatureEdge {
  std::uint32_t a, b;
  CurveKind kind;
};

// Chains the edges of one kind into curves, as mesh_feature_curves documents: a curve ends
// where this kind's degree or `graph_degree` (of the sharp + border graph, or of all
// feature edges) is not 2. `vertex_of` maps mesh vertices to curve positions, filled as
// they are first used, so curves of all kinds share their common vertices.
void chain(const std::vector<FeatureEdge>& edges, CurveKind kind, const std::vector<std::uint32_t>& graph_degree,
           const TriangleMesh& mesh, std::vector<std::uint32_t>& vertex_of, Curves& out) {
  const std::size_t n = mesh.positions.size();
  // CSR of this kind's edges per vertex.
  std::vector<std::uint32_t> offset(n + 1, 0);
  for (const FeatureEdge& e : edges)
    if (e.kind == kind) ++offset[e.a + 1], ++offset[e.b + 1];
  std::partial_sum(offset.begin(), offset.end(), offset.begin());
  std::vector<std::uint32_t> incident(offset[n]);
  {
    std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
    for (std::uint32_t i = 0; i < edges.size(); ++i)
      if (edges[i].kind == kind) incident[fill[edges[i].a]++] = i, incident[fill[edges[i].b]++] = i;
  }
  auto degree = [&](std::uint32_t v) { return offset[v + 1] - offset[v]; };
  auto is_break = [&](std::uint32_t v) { return degree(v) != 2 || graph_degree[v] != 2; };
  auto position = [&](std::uint32_t v) {
    if (vertex_of[v] == ~std::uint32_t{0}) {
      vertex_of[v] = static_cast<std::uint32_t>(out.positions.size());
      out.positions.push_back(mesh.positions[v]);
    }
    return vertex_of[v];
  };
  std::vector<char> used(edges.size(), 0);
  // Follows unused edges from v along edge e until a break vertex (or back to the start).
  auto walk = [&](std::uint32_t start, std::uint32_t e, bool closed) {
    Curve c;
    c.kind = kind;
    c.closed = closed;
    c.vertices.push_back(position(start));
    std::uint32_t v = start;
    for (;;) {
      used[e] = 1;
      v = edges[e].a == v ? edges[e].b : edges[e].a;
      if (v == start) {  // a loop back to where it began
        c.closed = true;
        break;
      }
      c.vertices.push_back(position(v));
      if (is_break(v)) break;
      std::uint32_t next = ~std::uint32_t{0};
      for (std::uint32_t k = offset[v]; k < offset[v + 1]; ++k)
        if (!used[incident[k]]) next = incident[k];
      if (next == ~std::uint32_t{0}) break;
      e = next;
    }
    out.curves.push_back(std::move(c));
  };
  for (std::uint32_t v = 0; v < n; ++v)
    if (degree(v) > 0 && is_break(v))
      for (std::uint32_t k = offset[v]; k < offset[v + 1]; ++k)
        if (!used[incident[k]]) walk(v, incident[k], false);
  // What is left are cycles through vertices of degree 2 only.
  for (std::uint32_t v = 0; v < n; ++v)
    for (std::uint32_t k = offset[v]; k < offset[v + 1]; ++k)
      if (!used[incident[k]]) walk(v, incident[k], true);
}

void check_angles(const CreaseOptions& o) {
  if (!(o.sharp_angle > 0 && o.sharp_angle <= 180))
    throw InputError("", "--sharp-angle must be in (0, 180] degrees (got " + std::to_string(o.sharp_angle) + ")");
  if (!(o.ambiguous_angle > 0 && o.ambiguous_angle <= o.sharp_angle))
    throw InputError("", "--ambiguous-angle must be in (0, --sharp-angle] degrees (got " +
                             std::to_string(o.ambiguous_angle) + ")");
}

}  // namespace

RepairedMesh repair_mesh(const TriangleMesh& in) {
  RepairedMesh out;
  const std::size_t n = in.positions.size();
  // Weld: sort by position (-0 and +0 alike), map each to the first of its equals.
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  auto key = [&](std::uint32_t i) {
    const Vec3& p = in.positions[i];
    return std::array<double, 3>{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};
  };
  std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) {
    const auto ki = key(i), kj = key(j);
    return ki != kj ? ki < kj : i < j;
  });
  std::vector<std::uint32_t> weld(n);
  for (std::size_t k = 0; k < n; ++k) {
    const bool same = k > 0 && key(order[k]) == key(order[k - 1]);
    weld[order[k]] = same ? weld[order[k - 1]] : order[k];
    out.repair.welded_vertices += same;
  }

  std::vector<Triangle> kept;
  std::vector<Triangle> seen;  // sorted corner sets of the kept triangles
  for (const Triangle& t0 : in.triangles) {
    const Triangle t = {weld[t0[0]], weld[t0[1]], weld[t0[2]]};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || zero_area(in, t)) {
      ++out.repair.degenerate_triangles;
      continue;
    }
    kept.push_back(t);
  }
  // Duplicates: the first of each corner set stays (stable, so input order is kept).
  std::vector<std::uint32_t> by_set(kept.size());
  std::iota(by_set.begin(), by_set.end(), 0u);
  auto corner_set = [&](std::uint32_t i) {
    Triangle s = kept[i];
    std::sort(s.begin(), s.end());
    return s;
  };
  std::sort(by_set.begin(), by_set.end(), [&](std::uint32_t i, std::uint32_t j) {
    const Triangle si = corner_set(i), sj = corner_set(j);
    return si != sj ? si < sj : i < j;
  });
  std::vector<char> duplicate(kept.size(), 0);
  for (std::size_t k = 1; k < by_set.size(); ++k)
    if (corner_set(by_set[k]) == corner_set(by_set[k - 1])) duplicate[by_set[k]] = 1;

  // Compact: vertices numbered in order of their index, only those used.
  std::vector<char> used(n, 0);
  for (std::size_t i = 0; i < kept.size(); ++i)
    if (!duplicate[i])
      for (std::uint32_t v : kept[i]) used[v] = 1;
  std::vector<std::uint32_t> new_index(n, ~std::uint32_t{0});
  for (std::uint32_t v = 0; v < n; ++v)
    if (used[v]) {
      new_index[v] = static_cast<std::uint32_t>(out.mesh.positions.size());
      out.mesh.positions.push_back(in.positions[v]);
    }
  for (std::size_t i = 0; i < kept.size(); ++i) {
    if (duplicate[i]) {
      ++out.repair.duplicate_triangles;
      continue;
    }
    out.mesh.triangles.push_back({new_index[kept[i][0]], new_index[kept[i][1]], new_index[kept[i][2]]});
  }
  out.repair.unused_vertices = n - out.repair.welded_vertices - out.mesh.positions.size();
  return out;
}

MeshFeatures mesh_feature_curves(const TriangleMesh& input, const CreaseOptions& options) {
  check_angles(options);
  MeshFeatures out;
  const TriangleMesh mesh = split_t_junctions(input, out.t_junctions);
  std::vector<Vec3> normal(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) normal[f] = area_vector(mesh, mesh.triangles[f]).normalized();

  const std::vector<Edge> edges = sorted_edges(mesh);
  std::vector<FeatureEdge> features;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b) ++j;
    double angle = 0.0;
    if (j - i == 1) {
      features.push_back({edges[i].a, edges[i].b, CurveKind::border});
    } else {
      // A non-manifold edge (3+ triangles) takes the largest angle of any two of its faces:
      // a fin standing on a flat face makes a crease there, as it would on a solid.
      out.non_manifold_edges += j - i > 2;
      for (std::size_t x = i; x < j; ++x)
        for (std::size_t y = x + 1; y < j; ++y)
          angle = std::max(angle, dihedral_degrees(normal[edges[x].face], edges[x].forward, normal[edges[y].face],
                                                   edges[y].forward));
      if (angle >= options.sharp_angle)
        features.push_back({edges[i].a, edges[i].b, CurveKind::sharp});
      else if (angle >= options.ambiguous_angle)
        features.push_back({edges[i].a, edges[i].b, CurveKind::ambiguous});
    }
    i = j;
  }

  std::vector<std::uint32_t> degree_sb(mesh.positions.size(), 0), degree_all(mesh.positions.size(), 0);
  for (const FeatureEdge& e : features) {
    for (std::uint32_t v : {e.a, e.b}) {
      ++degree_all[v];
      degree_sb[v] += e.kind != CurveKind::ambiguous;
    }
  }
  std::vector<std::uint32_t> vertex_of(mesh.positions.size(), ~std::uint32_t{0});
  chain(features, CurveKind::sharp, degree_sb, mesh, vertex_of, out.curves);
  chain(features, CurveKind::border, degree_sb, mesh, vertex_of, out.curves);
  chain(features, CurveKind::ambiguous, degree_all, mesh, vertex_of, out.curves);
  return out;
}

void check_sample_options(const MeshSampleOptions& options) {
  if (options.points < 10)
    throw InputError("", "--points must be at least 10 (got " + std::to_string(options.points) + ")");
  if (!(options.noise >= 0.0) || !std::isfinite(options.noise))
    throw InputError("", "--noise must be a finite number >= 0 (got " + std::to_string(options.noise) + ")");
  check_angles(options.creases);
}

namespace synth_detail {

const TriangleMesh& repair_for_sampling(const TriangleMesh& input, RepairedMesh& repaired, MeshSample& out) {
  repaired = repair_mesh(input);
  out.repair = repaired.repair;
  if (repaired.mesh.triangles.empty()) throw InputError("", "no triangle left after repair (all degenerate)");
  out.triangles = repaired.mesh.triangles.size();
  out.vertices = repaired.mesh.positions.size();
  return repaired.mesh;
}

}  // namespace synth_detail

MeshSample sample_mesh(const TriangleMesh& input, const MeshSampleOptions& options) {
  check_sample_options(options);

  MeshSample out;
  RepairedMesh repaired;
  const TriangleMesh& mesh = synth_detail::repair_for_sampling(input, repaired, out);

  std::vector<double> cdf(mesh.triangles.size());
  double sum = 0.0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) cdf[f] = sum += 0.5 * area_vector(mesh, mesh.triangles[f]).norm();
  out.area = sum;
  if (!std::isfinite(sum)) throw InputError("", "no finite surface area (coordinates too large)");
  // The stripes' period unit, as generate_shape takes it: sqrt(area / points).
  const double stripe_spacing = std::sqrt(sum / static_cast<double>(options.points));

  synth_detail::Rng rng(options.seed);
  std::vector<Vec3>& pts = out.cloud.points;
  pts.reserve(options.points);
  while (pts.size() < options.points) {
    const double u = rng.uniform() * sum;
    const std::size_t f = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin()), cdf.size() - 1);
    // Uniform on the triangle: sqrt of the first variable spreads the mass evenly.
    const double r1 = std::sqrt(rng.uniform()), r2 = rng.uniform();
    const Triangle& t = mesh.triangles[f];
    const Vec3 p = (1.0 - r1) * mesh.positions[t[0]] + r1 * (1.0 - r2) * mesh.positions[t[1]] +
                   r1 * r2 * mesh.positions[t[2]];
    if (options.sampling == Sampling::scanner && rng.uniform() >= scanner_acceptance(p, stripe_spacing)) continue;
    pts.push_back(p);
  }
  out.spacing = mean_nearest_neighbour_distance(pts);
  if (options.noise > 0.0) {
    const double sigma = options.noise * out.spacing;
    for (Vec3& p : pts)
      for (int k = 0; k < 3; ++k) p[k] += sigma * rng.normal();
  }

  MeshFeatures features = mesh_feature_curves(mesh, options.creases);
  out.ground_truth = std::move(features.curves);
  out.ground_truth.spacing = out.spacing;
  out.non_manifold_edges = features.non_manifold_edges;
  out.t_junctions = features.t_junctions;
  return out;
}

}  // namespace sharplines
