#include "sharplines/curve_geometry.hpp"

#include "pipeline/parallel_error.hpp"
#include "pipeline/points_within.hpp"
#include "pipeline/union_find.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>

namespace sharplines {

namespace {

// A relation between two super nodes: same orientation (flip 0) or opposite (1).
struct Relation {
  double weight;
  std::uint32_t a, b;
  std::uint8_t flip;
};

// A vertex's own relation between two of its faces holds for two faces that meet there: each
// face then has points within about two mean edges of the vertex (the crease's small clusters
// between). Faces farther off meet at a corner of their extended planes that is not on the
// part (a groove, a lip of a thin wall between them), and the relation can come out either
// way, the same way at every vertex of the line: one wrong vote as strong as a long crease's.
// Measured on t13_data's clean cloud (its side normals 0.017 outward): of 1992 such relations,
// 4 of 1899 within 2.5 mean edges (5.4 s) were wrong against the mesh, 50 of 93 beyond.
constexpr double max_reach = 2.5;
// Relations below this weight decide nothing: faces within 3 degrees of parallel, or a face's
// normals at consecutive vertices nearly perpendicular (a fit gone wrong).
constexpr double min_weight = 0.05;
// A tree's flux below this share of the sum of its |n . (x - c)| says nothing of its outside.
constexpr double undecided_flux = 0.05;

float square(float x) { return x * x; }

// The maximum spanning forest of `count` elements under `relations` (Kruskal; ties by ids, so
// the result is one): per element, whether it is turned over against its tree's root, and
// that root (the tree's smallest element).
struct Forest {
  std::vector<std::uint8_t> flip;
  std::vector<std::uint32_t> root;
};

Forest spanning_forest(std::vector<Relation> relations, std::uint32_t count) {
  std::sort(relations.begin(), relations.end(), [](const Relation& x, const Relation& y) {
    return std::tie(y.weight, x.a, x.b) < std::tie(x.weight, y.a, y.b);
  });
  detail::DisjointSets sets(count);
  std::vector<std::vector<std::pair<std::uint32_t, std::uint8_t>>> tree(count);
  for (const Relation& r : relations)
    if (sets.unite(r.a, r.b)) tree[r.a].emplace_back(r.b, r.flip), tree[r.b].emplace_back(r.a, r.flip);
  Forest out{std::vector<std::uint8_t>(count, 0), std::vector<std::uint32_t>(count, UINT32_MAX)};
  std::vector<std::uint32_t> queue;
  for (std::uint32_t root = 0; root < count; ++root) {
    if (out.root[root] != UINT32_MAX) continue;
    out.root[root] = root;
    queue.assign(1, root);
    for (std::size_t k = 0; k < queue.size(); ++k)
      for (const auto& [m, f] : tree[queue[k]])
        if (out.root[m] == UINT32_MAX) out.root[m] = root, out.flip[m] = out.flip[queue[k]] ^ f, queue.push_back(m);
  }
  return out;
}

// The lines' own evidence on how their sides are oriented, each relation once, as
// relate(v, i, w, j, weight) between side i of vertex v and side j of w, weight > 0 alike,
// < 0 opposite: at a vertex, two of its faces, oriented alike when each normal points away
// from the other face's points or each towards them (n_a . d_b and n_b . d_a of one sign;
// |weight| the smaller, the sine of the angle between the faces; only for faces that reach
// the vertex, max_reach); between neighbouring
// vertices, and between the neighbours of a vertex without sides (an unfitted junction, or
// the curves meeting there would not be related), one face's normals (weight n . n').
template <class Relate>
void line_relations(const ClusterGraph& g, const std::vector<VertexSides>& sides, Relate&& relate) {
  const auto along = [&](std::uint32_t v, std::uint32_t w) {
    for (std::uint32_t i = 0; i < sides[v].count; ++i)
      for (std::uint32_t j = 0; j < sides[w].count; ++j)
        if (sides[v].side[i].cluster == sides[w].side[j].cluster)
          relate(v, i, w, j, sides[v].side[i].normal.dot(sides[w].side[j].normal));
  };
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
    const VertexSides& s = sides[v];
    for (std::uint32_t i = 0; i < s.count; ++i)
      for (std::uint32_t j = i + 1; j < s.count; ++j) {
        if (!(s.side[i].reach <= max_reach && s.side[j].reach <= max_reach)) continue;
        const double p = s.side[i].normal.dot(s.side[j].inward), q = s.side[j].normal.dot(s.side[i].inward);
        relate(v, i, v, j, (p * q < 0 ? -1.0 : 1.0) * std::min(std::abs(p), std::abs(q)));
      }
    for (std::uint32_t w : g.neighbours[v])
      if (v < w) along(v, w);
    if (s.count == 0)
      for (std::uint32_t a : g.neighbours[v])
        for (std::uint32_t b : g.neighbours[v])
          if (a < b) along(a, b);
  }
}

}  // namespace

void describe_curves(Curves& curves, const ClusterGraph& g, const std::vector<VertexSides>& sides,
                     const std::vector<std::uint8_t>* relating) {
  const std::size_t nv = g.vertex_count();
  if (sides.size() != nv) throw std::invalid_argument("describe_curves: one VertexSides per vertex of the graph expected");
  std::vector<std::uint32_t> vertex_of;  // position -> vertex of g
  for (std::uint32_t v = 0; v < nv; ++v)
    if (g.degree(v) > 0) vertex_of.push_back(v);
  if (vertex_of.size() != curves.positions.size())
    throw std::invalid_argument("describe_curves: the curves do not come from this graph");

  // Nodes: (vertex, side), numbered vertex by vertex.
  std::vector<std::uint32_t> first(nv + 1, 0), node_vertex;
  for (std::uint32_t v = 0; v < nv; ++v) {
    first[v + 1] = first[v] + sides[v].count;
    node_vertex.insert(node_vertex.end(), sides[v].count, v);
  }
  const std::uint32_t nodes = first[nv];
  const auto side_of = [&](std::uint32_t node) -> const VertexSide& {
    return sides[node_vertex[node]].side[node - first[node_vertex[node]]];
  };

  // Super nodes: the sides of one group (a connected part of the cloud, oriented outward by
  // orient_sides) are one, each side's sign within it its `along`; every other side (one the
  // cloud could not orient) is a super node of its own.
  std::vector<std::uint32_t> super(nodes);
  std::vector<double> within(nodes, 1.0);
  std::uint32_t supers = 0;
  std::vector<std::uint8_t> group_node;  // per super node: 1 when it is a group's
  {
    std::map<std::uint32_t, std::uint32_t> of_group;
    for (std::uint32_t m = 0; m < nodes; ++m) {
      const VertexSide& side = side_of(m);
      if (side.along != 0 && side.group != UINT32_MAX) {
        const auto [it, fresh] = of_group.try_emplace(side.group, supers);
        if (fresh) ++supers, group_node.push_back(1);
        super[m] = it->second;
        within[m] = side.along;
      } else {
        super[m] = supers++;
        group_node.push_back(0);
      }
    }
  }
  // Every relation between sides is a vote between their super nodes: + alike, - opposite,
  // by its weight. Summed, a wrong relation here and there (a poor fit) is outvoted.
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> votes;
  line_relations(g, sides, [&](std::uint32_t v, std::uint32_t i, std::uint32_t w, std::uint32_t j, double weight) {
    if (v == w && relating && v < relating->size() && !(*relating)[v]) return;
    const std::uint32_t a = first[v] + i, b = first[w] + j;
    if (std::abs(weight) < min_weight || super[a] == super[b]) return;
    votes[std::minmax(super[a], super[b])] += weight * within[a] * within[b];
  });
  // The maximum spanning forest of the super nodes by |vote|, then each tree turned outward.
  std::vector<Relation> relations;
  for (const auto& [key, vote] : votes)
    if (std::abs(vote) >= min_weight) relations.push_back({std::abs(vote), key.first, key.second, std::uint8_t(vote < 0)});
  const Forest forest = spanning_forest(std::move(relations), supers);
  std::vector<std::vector<std::uint32_t>> tree_nodes(supers);  // by root
  for (std::uint32_t m = 0; m < nodes; ++m) tree_nodes[forest.root[super[m]]].push_back(m);
  std::vector<double> anchored(supers, 0.0);  // per root: its groups' sides, + alike the root
  for (std::uint32_t m = 0; m < nodes; ++m)
    if (group_node[super[m]]) anchored[forest.root[super[m]]] += forest.flip[super[m]] ? -1.0 : 1.0;
  std::vector<double> sign(nodes, 0.0);
  const auto position_of_node = [&](std::uint32_t node) { return g.position[node_vertex[node]]; };
  for (std::uint32_t root = 0; root < supers; ++root) {
    const std::vector<std::uint32_t>& members = tree_nodes[root];
    if (members.empty()) continue;
    const auto tree_sign = [&](std::uint32_t m) { return (forest.flip[super[m]] ? -1.0 : 1.0) * within[m]; };
    Vec3 centre = Vec3::Zero();
    for (std::uint32_t m : members) centre += position_of_node(m);
    centre /= static_cast<double>(members.size());
    double flux = 0.0, scale = 0.0;
    for (std::uint32_t m : members) {
      const double f = side_of(m).normal.dot(position_of_node(m) - centre);
      flux += tree_sign(m) * f, scale += std::abs(f);
    }
    // A tree holding sides of a group is turned as they say (their `along` is outward
    // already: orient_sides); else by its flux. A tree whose flux is about nothing (a single
    // straight crease: every normal is perpendicular to the line through the centre) has no
    // outside: left unoriented.
    const double turn = anchored[root] != 0.0                        ? (anchored[root] < 0.0 ? -1.0 : 1.0)
                        : !(std::abs(flux) > undecided_flux * scale) ? 0.0
                        : flux < 0.0                                 ? -1.0
                                                                     : 1.0;
    for (std::uint32_t m : members) sign[m] = turn * tree_sign(m);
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

void orient_sides(std::vector<VertexSides>& sides, const ClusterGraph& lines, const WorkingPoints& points,
                  const Adjacency& adjacency, const std::vector<Eigen::Vector3f>& normals, const Clustering& clustering,
                  double sheet_edge, const std::vector<std::uint8_t>* relating) {
  const std::size_t n = normals.size();
  if (points.size() != n || adjacency.size() != n || clustering.label.size() != n)
    throw std::invalid_argument("orient_sides: points, adjacency, normals and clustering do not match");
  if (sides.size() != lines.vertex_count())
    throw std::invalid_argument("orient_sides: one VertexSides per vertex of the lines expected");
  // 1. Pieces: each connected piece of a cluster, walked breadth first, each normal turned to
  // agree with the one it was reached from (`flip`: the point's normal is turned over).
  std::vector<std::uint32_t> piece(n, UINT32_MAX);
  std::vector<std::uint8_t> flip(n, 0);
  // An edge along the surface: within 30 degrees of both ends' tangent planes. The adjacency of
  // a thin wall also joins its two sheets, by edges across the wall, whose ends' normals are
  // parallel but point out of opposite sheets: walked, they would turn one sheet inside out
  // (measured: t13_data, outward 0.52 of its side normals with them, 0.96 without).
  const auto along_surface = [&](std::uint32_t a, std::uint32_t b) {
    const Eigen::Vector3f d = points.p[b] - points.p[a];
    const float limit = 0.25f * d.squaredNorm();  // sin^2 30
    return square(normals[a].dot(d)) < limit && square(normals[b].dot(d)) < limit;
  };
  // A piece lies in one cluster, so the clusters are walked in parallel, each from its points
  // in increasing index (the seeds, and every walk, are those of one walk over the whole cloud
  // by index); a point holds its seed, the smallest index of its piece, until the pieces are
  // numbered in seed order. 10M cube: 0.48 s on one thread before (the whole of orient_sides
  // 1.28 s).
  std::vector<std::uint32_t> cluster_start(clustering.count() + 1, 0), by_cluster(n);
  for (std::uint32_t p = 0; p < n; ++p) ++cluster_start[static_cast<std::size_t>(clustering.label[p]) + 1];
  for (std::size_t c = 0; c < clustering.count(); ++c) cluster_start[c + 1] += cluster_start[c];
  {
    std::vector<std::uint32_t> at(cluster_start.begin(), cluster_start.end() - 1);
    for (std::uint32_t p = 0; p < n; ++p) by_cluster[at[static_cast<std::size_t>(clustering.label[p])]++] = p;
  }
  detail::ParallelError walk_error;  // bad_alloc carried out of the region
#pragma omp parallel
  {
    std::vector<std::uint32_t> queue;
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t c = 0; c < static_cast<std::int64_t>(clustering.count()); ++c) walk_error.run([&] {
      const auto label = static_cast<std::int32_t>(c);
      for (std::uint32_t k = cluster_start[static_cast<std::size_t>(c)]; k < cluster_start[static_cast<std::size_t>(c) + 1]; ++k) {
        const std::uint32_t seed = by_cluster[k];
        if (piece[seed] != UINT32_MAX) continue;
        piece[seed] = seed;
        queue.assign(1, seed);
        for (std::size_t q = 0; q < queue.size(); ++q) {
          const std::uint32_t a = queue[q];
          for (std::uint32_t b : adjacency[a]) {
            // The label first: another cluster's piece entries are another thread's.
            if (clustering.label[b] != label || piece[b] != UINT32_MAX || !along_surface(a, b)) continue;
            piece[b] = seed;
            flip[b] = flip[a] ^ static_cast<std::uint8_t>(normals[a].dot(normals[b]) < 0.0f);
            queue.push_back(b);
          }
        }
      }
    });
  }
  walk_error.rethrow();
  std::vector<std::uint32_t>().swap(by_cluster);
  std::uint32_t pieces = 0;
  for (std::uint32_t p = 0; p < n; ++p) piece[p] = piece[p] == p ? pieces++ : piece[piece[p]];  // a seed comes first
  const auto oriented = [&](std::uint32_t p) { return flip[p] ? Eigen::Vector3f(-normals[p]) : normals[p]; };
  // 2. Neighbouring pieces vote, by their oriented normals' dot over every edge between them,
  // alike or opposite; the crease's small clusters, whose normals turn from one face to the
  // other, carry the orientation across (as Hoppe et al.'s tree over 1 - |n . n'| does, here
  // over pieces rather than points: their edges are few).
  // In blocks of points, in parallel (the votes are sorted by (key, value) below: the order
  // they are found in decides nothing).
  std::vector<std::pair<std::uint64_t, float>> edge_votes;
  {
    constexpr std::uint32_t block = 65536;
    std::vector<std::vector<std::pair<std::uint64_t, float>>> block_votes((n + block - 1) / block);
    detail::ParallelError vote_error;
#pragma omp parallel for schedule(dynamic, 1)
    for (std::int64_t k = 0; k < static_cast<std::int64_t>(block_votes.size()); ++k) vote_error.run([&] {
      const std::uint32_t from = static_cast<std::uint32_t>(k) * block;
      const std::size_t to = std::min(n, std::size_t{from} + block);
      for (std::uint32_t a = from; a < to; ++a)
        for (std::uint32_t b : adjacency[a])
          if (a < b && piece[a] != piece[b] && along_surface(a, b)) {
            const std::uint64_t key = (std::uint64_t{std::min(piece[a], piece[b])} << 32) | std::max(piece[a], piece[b]);
            block_votes[static_cast<std::size_t>(k)].emplace_back(key, oriented(a).dot(oriented(b)));
          }
    });
    vote_error.rethrow();
    std::size_t total = 0;
    for (const auto& v : block_votes) total += v.size();
    edge_votes.reserve(total);
    for (auto& v : block_votes) {
      edge_votes.insert(edge_votes.end(), v.begin(), v.end());
      std::vector<std::pair<std::uint64_t, float>>().swap(v);
    }
  }
  // Two sheets facing each other along a point's normal (the two sides of a thin wall, or of a
  // slot) face opposite ways, whatever lies between them: on a closed surface the first
  // surface a ray along the normal meets, either way, is met from the side its own outward
  // normal points to. Across a thin wall's rim the cloud's edges carry the orientation the
  // wrong way (the rim's normals lie between the walls'), and the lines' relations there
  // pair faces that do not meet. Each sampled point looks along its normal both ways, within
  // a cylinder of one mean edge, for the first point past an empty gap of 0.75 mean edges
  // (its own sheet's noise ends before it), up to 4 mean edges away; when that point's normal
  // is parallel to its own, their pieces vote for outward normals opposed. Every 32nd point
  // looks (at 1M cube points 0.04 s; every 8th: 0.13 s for little more). Measured on the
  // corpus (geometry_quality.py): outward clean / 0.3 s 0.938 / 0.922 -> 0.983 / 0.924,
  // convexity right 0.956 / 0.895 -> 0.981 / 0.898 (TR12J_OCC clean 0.268 -> 0.945), no part
  // worse; a thin-walled cup's side normals 0.85 -> 0.96 outward. Not on noisy clouds
  // (sheet_edge 0): at 0.3 s they turned t13_data's inside over (0.995 -> 0.507; the
  // corpus 0.969 -> 0.938 at 0.3 s), why is not found.
  constexpr std::uint32_t sheet_stride = 32;
  if (n > 0 && sheet_edge > 0.0) {
    const float edge = static_cast<float>(sheet_edge);
    const float across = 1.0f * edge, gap = 0.75f * edge, depth = 4.0f * edge;
    const detail::PointsWithin within(points, std::sqrt(depth * depth + across * across));
    const auto samples = static_cast<std::int64_t>((n + sheet_stride - 1) / sheet_stride);
    std::vector<std::vector<std::pair<std::uint64_t, float>>> chunk_votes(static_cast<std::size_t>((samples + 1023) / 1024));
    // In chunks of samples, in parallel; the votes are sorted by (key, value) below, so the
    // order they are found in decides nothing. An exception in the region (bad_alloc) is
    // carried out of it rather than ending the program.
    detail::ParallelError error;
#pragma omp parallel
    {
      std::vector<std::pair<std::uint32_t, float>> found;
      std::vector<std::pair<float, std::uint32_t>> ray[2];
#pragma omp for schedule(dynamic, 1)
      for (std::int64_t chunk = 0; chunk < static_cast<std::int64_t>(chunk_votes.size()); ++chunk) error.run([&] {
        auto& out = chunk_votes[static_cast<std::size_t>(chunk)];
        for (std::int64_t k = chunk * 1024; k < std::min<std::int64_t>(samples, (chunk + 1) * 1024); ++k) {
          const auto a = static_cast<std::uint32_t>(k) * sheet_stride;
          const Eigen::Vector3f na = normals[a];
          within.find(points.p[a], found);
          ray[0].clear(), ray[1].clear();
          for (const auto& [b, d2] : found) {
            if (b == a) continue;
            const float t = na.dot(points.p[b] - points.p[a]);
            if (d2 - t * t > across * across) continue;
            ray[t > 0.0f].emplace_back(std::abs(t), b);
          }
          for (auto& r : ray) {
            std::sort(r.begin(), r.end());
            float previous = 0.0f;
            for (const auto& [t, b] : r) {
              if (t - previous > gap) {
                if (std::abs(na.dot(normals[b])) > 0.9f && piece[a] != piece[b])
                  out.emplace_back((std::uint64_t{std::min(piece[a], piece[b])} << 32) | std::max(piece[a], piece[b]),
                                   -oriented(a).dot(oriented(b)));
                break;
              }
              previous = t;
            }
          }
        }
      });
    }
    error.rethrow();
    for (const auto& votes : chunk_votes) edge_votes.insert(edge_votes.end(), votes.begin(), votes.end());
  }
  // The lines vote too (line_relations), between the pieces their sides stand on. A crease
  // of a hundred vertices is a strong vote between its two faces, where the cloud's own edges
  // across it, between normals 90 degrees apart, say little (measured: CrankArm 0.86 of the side normals outward with the cloud's votes
  // alone, propeller at 0.3 s 0.64).
  const auto side_sign = [&](const VertexSide& side) {  // its normal against its point's
    if (side.point >= n) return 0.0;
    const double c = side.normal.dot(oriented(side.point).cast<double>());
    return c > 0.5 ? 1.0 : c < -0.5 ? -1.0 : 0.0;
  };
  line_relations(lines, sides, [&](std::uint32_t v, std::uint32_t i, std::uint32_t w, std::uint32_t j, double weight) {
    if (v == w && relating && v < relating->size() && !(*relating)[v]) return;
    const VertexSide &x = sides[v].side[i], &y = sides[w].side[j];
    const double sx = side_sign(x), sy = side_sign(y);
    if (sx == 0.0 || sy == 0.0 || std::abs(weight) < min_weight || piece[x.point] == piece[y.point]) return;
    const std::uint32_t a = piece[x.point], b = piece[y.point];
    edge_votes.emplace_back((std::uint64_t{std::min(a, b)} << 32) | std::max(a, b), static_cast<float>(weight * sx * sy));
  });
  std::sort(edge_votes.begin(), edge_votes.end());
  std::vector<Relation> relations;
  for (std::size_t i = 0; i < edge_votes.size();) {
    double vote = 0.0;
    std::size_t j = i;
    for (; j < edge_votes.size() && edge_votes[j].first == edge_votes[i].first; ++j) vote += edge_votes[j].second;
    if (std::abs(vote) >= min_weight)
      relations.push_back({std::abs(vote), static_cast<std::uint32_t>(edge_votes[i].first >> 32),
                           static_cast<std::uint32_t>(edge_votes[i].first), std::uint8_t(vote < 0)});
    i = j;
  }
  std::vector<std::pair<std::uint64_t, float>>().swap(edge_votes);
  // 3. The maximum spanning forest of the pieces, each tree (a connected part of the cloud)
  // turned outward by the flux of its oriented normals about its centre.
  const Forest forest = spanning_forest(std::move(relations), pieces);
  const std::vector<std::uint8_t>& piece_flip = forest.flip;
  const std::vector<std::uint32_t>& part = forest.root;
  std::vector<Eigen::Vector3d> centre(pieces, Eigen::Vector3d::Zero());
  std::vector<double> count(pieces, 0.0), flux(pieces, 0.0);
  for (std::uint32_t p = 0; p < n; ++p) centre[part[piece[p]]] += points.p[p].cast<double>(), count[part[piece[p]]] += 1;
  for (std::uint32_t q = 0; q < pieces; ++q)
    if (count[q] > 0) centre[q] /= count[q];
  const auto outward = [&](std::uint32_t p) {
    const Eigen::Vector3f o = oriented(p);
    return piece_flip[piece[p]] ? Eigen::Vector3f(-o) : o;
  };
  for (std::uint32_t p = 0; p < n; ++p) {
    const std::uint32_t t = part[piece[p]];
    flux[t] += outward(p).cast<double>().dot(points.p[p].cast<double>() - centre[t]);
  }
  // A hollow part's flux is the small difference of its outer and inner surfaces' (a thin
  // shell: 3 x the wall's volume against 3 x the whole), so a part whose orientation is
  // right almost everywhere can sum either way. Its extreme points are on the outer surface
  // whatever it encloses, and there the outside is the direction they are extreme in (as
  // Hoppe et al. orient from the highest point): each tree's points extreme along +-x, +-y,
  // +-z vote, weighted by how squarely their normal faces that way, and decide where they
  // agree clearly (ties: the lowest index). Measured: TR12J_OCC, a hollow part, outward
  // 0.226 of its side normals by the flux after step 1 stopped joining thin walls' two sides,
  // 0.774 by its extreme points; the rest of the corpus unchanged or better.
  {
    std::vector<std::array<std::uint32_t, 6>> extreme(pieces);
    for (auto& e : extreme) e.fill(UINT32_MAX);
    for (std::uint32_t p = 0; p < n; ++p) {
      auto& e = extreme[part[piece[p]]];
      for (int axis = 0; axis < 3; ++axis) {
        std::uint32_t& hi = e[static_cast<std::size_t>(2 * axis)];
        std::uint32_t& lo = e[static_cast<std::size_t>(2 * axis + 1)];
        if (hi == UINT32_MAX || points.p[p][axis] > points.p[hi][axis]) hi = p;
        if (lo == UINT32_MAX || points.p[p][axis] < points.p[lo][axis]) lo = p;
      }
    }
    for (std::uint32_t t = 0; t < pieces; ++t) {
      // Only a part of a tenth of the cloud or more: a small piece's extremes are its own
      // ends, where an open patch's outside is any way.
      if (extreme[t][0] == UINT32_MAX || count[t] < 0.1 * static_cast<double>(n)) continue;
      double vote = 0.0, weight = 0.0;
      for (int k = 0; k < 6; ++k) {
        const std::uint32_t p = extreme[t][static_cast<std::size_t>(k)];
        const double facing = outward(p).cast<double>()[k / 2] * (k % 2 == 0 ? 1.0 : -1.0);
        vote += facing, weight += std::abs(facing);
      }
      if (std::abs(vote) > 0.5 * weight && weight > 1.0) flux[t] = vote > 0.0 ? std::abs(flux[t]) + 1e-300 : -std::abs(flux[t]) - 1e-300;
    }
  }
  // 4. Each side against its point's outward normal.
  for (VertexSides& vs : sides)
    for (std::uint32_t i = 0; i < vs.count; ++i) {
      VertexSide& side = vs.side[i];
      if (side.point >= n) continue;
      const std::uint32_t t = part[piece[side.point]];
      const double c = side.normal.dot(outward(side.point).cast<double>()) * (flux[t] < 0 ? -1.0 : 1.0);
      side.group = t;
      side.along = flux[t] == 0.0 ? 0 : c > 0.5 ? 1 : c < -0.5 ? -1 : 0;
    }
}

}  // namespace sharplines
