#include "sharplines/sharp_filter.hpp"

#include "sharplines/normals.hpp"

#include "pipeline/parallel_error.hpp"
#include "pipeline/points_within.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace sharplines {

std::vector<double> side_angles_deg(const LineGraph& lines, const ClusterGraph& all, const WorkingPoints& points,
                                    const Clustering& clustering, double radius, int min_points,
                                    const std::vector<std::uint8_t>* only, const Adjacency* surface, double spacing) {
  std::vector<double> angle(lines.vertex_count(), -1.0);
  if (!(radius > 0.0) || points.size() == 0 || clustering.label.size() != points.size() ||
      all.vertex_count() != clustering.count() || (only && only->size() != lines.vertex_count()))
    return angle;
  // Points within the radius (points_within.hpp; this was a scan of all points for every
  // vertex when they were not in Morton order: 1M cube with one stray point left out,
  // G_closed 0.02 -> 5.3 s), by index.
  const detail::PointsWithin near(points, radius);
  const std::size_t need = static_cast<std::size_t>(std::max(min_points, 3));
  detail::ParallelError error;
  // Each vertex from the input alone, on every thread with its own scratch: the angles do
  // not depend on the thread count.
#pragma omp parallel
  {
    std::vector<std::pair<std::uint32_t, float>> hits;
    std::vector<std::uint32_t> found;
    detail::SheetScratch sheet;
    std::vector<std::int32_t> slot(all.vertex_count(), -1);
    std::vector<std::uint32_t> candidates;
    std::vector<std::vector<std::uint32_t>> members;
    std::vector<std::uint32_t> order;
    const auto within_radius = [&](const Eigen::Vector3f& q) {  // by index
      near.find(q, hits);
      if (surface)
        detail::keep_one_sheet(hits, points, *surface, spacing, sheet);  // a thin wall's other side: no side
      else
        std::sort(hits.begin(), hits.end());
      found.clear();
      for (const auto& hit : hits) found.push_back(hit.first);
    };
    const auto angle_at = [&](std::uint32_t v) -> double {
      const std::int32_t c = lines.cluster[v];
      if (c < 0 || static_cast<std::size_t>(c) >= all.vertex_count() || (only && !(*only)[v])) return -1.0;
      // The large clusters beside c, or beside its small neighbours (as smooth_snap).
      candidates.clear();
      const auto add = [&](std::uint32_t w) {
        if (all.large[w] && slot[w] < 0) slot[w] = 0, candidates.push_back(w);
      };
      if (all.large[static_cast<std::size_t>(c)]) add(static_cast<std::uint32_t>(c));
      for (std::uint32_t w : all.neighbours[static_cast<std::size_t>(c)]) {
        add(w);
        if (!all.large[w])
          for (std::uint32_t x : all.neighbours[w]) add(x);
      }
      std::sort(candidates.begin(), candidates.end());
      for (std::uint32_t k = 0; k < candidates.size(); ++k) slot[candidates[k]] = static_cast<std::int32_t>(k);
      members.assign(candidates.size(), {});
      within_radius(lines.position[v].cast<float>());
      for (std::uint32_t i : found) {
        const std::int32_t s = slot[static_cast<std::size_t>(clustering.label[i])];
        if (s >= 0) members[static_cast<std::size_t>(s)].push_back(i);
      }
      for (std::uint32_t w : candidates) slot[w] = -1;
      order.clear();
      for (std::uint32_t k = 0; k < candidates.size(); ++k)
        if (members[k].size() >= need) order.push_back(k);
      const auto normal_of = [&](const std::vector<std::uint32_t>& ids) {
        const std::vector<std::uint32_t> rest(ids.begin() + 1, ids.end());
        return fit_local_plane(points.p[ids.front()], points.p, rest).normal.cast<float>().eval();
      };
      if (order.size() >= 2) {
        std::stable_sort(order.begin(), order.end(),
                         [&](std::uint32_t a, std::uint32_t b) { return members[a].size() > members[b].size(); });
        return normal_angle_deg(normal_of(members[order[0]]), normal_of(members[order[1]]));
      }
      // One face beside the line (a crease fading out grows both sides into one cluster, and
      // so does a smooth face a line wanders across): its points within the radius, split by
      // the plane through the line's tangent and their mean normal, one side each.
      if (order.empty() || lines.degree(v) == 0) return -1.0;
      const std::vector<std::uint32_t>& face = members[order[0]];
      const auto& nb = lines.neighbours[v];
      const Vec3 tangent = nb.size() >= 2 ? Vec3(lines.position[nb[1]] - lines.position[nb[0]])
                                          : Vec3(lines.position[nb[0]] - lines.position[v]);
      const Vec3 normal = normal_of(face).cast<double>();
      const Vec3 across = tangent.cross(normal);
      if (!(across.norm() > 0.0)) return -1.0;
      std::vector<std::uint32_t> side[2];
      for (std::uint32_t i : face)
        side[(points.p[i].cast<double>() - lines.position[v]).dot(across) > 0.0].push_back(i);
      if (side[0].size() < need || side[1].size() < need) return -1.0;
      return normal_angle_deg(normal_of(side[0]), normal_of(side[1]));
    };
#pragma omp for schedule(dynamic, 64)
    for (std::int64_t v = 0; v < static_cast<std::int64_t>(lines.vertex_count()); ++v)
      error.run([&] { angle[static_cast<std::size_t>(v)] = angle_at(static_cast<std::uint32_t>(v)); });
  }
  error.rethrow();
  return angle;
}

// A closed piece is judged on its median side angle when at least kMinSided of its own
// vertices have two sides; with fewer (thin evidence: along a scan's borders, thin walls,
// lines beside a crease where the sides are not found) it is dropped only when that median is
// below kFlatShare of the angle (10 degrees at the default 30). Measured (docs/REAL_PARTS.md,
// "Sharpness check, thin evidence"): kMinSided 0.1 / 0.15 / 0.2 / 0.35, kFlatShare 0 (thin
// pieces kept) / 1/3 / 1/2 / 2/3. 0.1 with 1/3 raised the corpus and scan means or left them
// (0.3 s +0.003, clean scans +0.013), one case of 105 worse by more than 0.02 (4 better);
// 0.2 gained a little more on the scans but cost the generated brick at 0.3 s 0.05 (0.02 here);
// 2/3 kept the brick but lost most of the gains; thin pieces kept cost t13_data up to 0.10.
constexpr double kMinSided = 0.1;
constexpr double kFlatShare = 1.0 / 3.0;

namespace {

// Whether a piece of line goes: `path` its vertices in order (a loop repeats its first at the
// end), `loop`, and `open` (an end of degree 1: kept open by step 6).
using PieceJudge = std::function<bool(const std::vector<std::uint32_t>& path, bool loop, bool open)>;

// The walk shared by both checks: every piece of `lines` (a chain between vertices of degree
// other than 2, or a closed loop) judged once; the dropped pieces' edges and interior vertices
// removed; what they leave dangling goes as step 6 would have it (every dangling chain with
// params.close.closed_only or without keep_open_lines, else those shorter than
// min_open_length mean edges); vertices left with no edge go too. keep[v] (when given) says
// which vertices of `lines` remain, in the order of the returned graph.
LineGraph drop_pieces(const LineGraph& lines, double spacing, const Params& params, const PieceJudge& drop,
                      SharpFilterStats& st, std::vector<std::uint8_t>* kept) {
  const std::size_t n = lines.vertex_count();
  std::vector<std::uint8_t> keep(n, 1), interior_seen(n, 0);
  std::vector<std::vector<std::uint8_t>> edge_dropped(n);
  for (std::uint32_t v = 0; v < n; ++v) edge_dropped[v].assign(lines.degree(v), 0);
  const auto slot_of = [&](std::uint32_t a, std::uint32_t b) {
    const auto& nb = lines.neighbours[a];
    return static_cast<std::size_t>(std::lower_bound(nb.begin(), nb.end(), b) - nb.begin());
  };
  std::vector<std::uint32_t> path;
  const auto judge = [&](bool loop) {
    const bool open = !loop && (lines.degree(path.front()) == 1 || lines.degree(path.back()) == 1);
    if (!drop(path, loop, open)) return;
    ++st.dropped_pieces;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      const std::uint32_t a = path[k], b = path[k + 1];
      edge_dropped[a][slot_of(a, b)] = edge_dropped[b][slot_of(b, a)] = 1;
      st.dropped_length += (lines.position[a] - lines.position[b]).norm();
    }
    // Interior vertices (degree 2) go with their piece; ends stay unless left bare below.
    for (std::size_t k = loop ? 0 : 1; k + 1 < path.size(); ++k) keep[path[k]] = 0;
  };
  for (std::uint32_t s = 0; s < n; ++s) {
    if (lines.degree(s) == 2 || lines.degree(s) == 0) continue;
    for (std::uint32_t first : lines.neighbours[s]) {
      if (s > first && lines.degree(first) != 2) continue;  // a direct edge between ends: once
      path.assign({s, first});
      std::uint32_t prev = s, cur = first;
      while (lines.degree(cur) == 2) {
        if (interior_seen[cur]) break;
        interior_seen[cur] = 1;
        const std::uint32_t next = lines.neighbours[cur][0] == prev ? lines.neighbours[cur][1] : lines.neighbours[cur][0];
        prev = cur, cur = next;
        path.push_back(cur);
      }
      if (lines.degree(cur) == 2) continue;  // met from its other end already
      judge(false);
    }
  }
  for (std::uint32_t s = 0; s < n; ++s) {
    if (lines.degree(s) != 2 || interior_seen[s]) continue;
    path.assign({s});
    interior_seen[s] = 1;
    std::uint32_t prev = s, cur = lines.neighbours[s][0];
    while (cur != s) {
      interior_seen[cur] = 1;
      path.push_back(cur);
      const std::uint32_t next = lines.neighbours[cur][0] == prev ? lines.neighbours[cur][1] : lines.neighbours[cur][0];
      prev = cur, cur = next;
    }
    path.push_back(s);
    judge(true);
  }
  if (st.dropped_pieces == 0) {
    if (kept) kept->assign(n, 1);
    return lines;
  }
  LineGraph g = lines;
  for (std::uint32_t v = 0; v < n; ++v)
    for (std::size_t k = 0; k < edge_dropped[v].size(); ++k)
      if (edge_dropped[v][k] && v < lines.neighbours[v][k]) g.remove_edge(v, lines.neighbours[v][k]);
  for (std::uint32_t v = 0; v < n; ++v)
    if (!keep[v])
      while (g.degree(v) > 0) g.remove_edge(v, g.neighbours[v].front());
  // What a dropped piece leaves hanging from the lines it met goes as step 6 would have it:
  // every dangling chain with params.close.closed_only (or without keep_open_lines), else
  // those shorter than min_open_length (sum of their edges, in mean edges).
  const bool strict = params.close.closed_only || !params.close.keep_open_lines;
  const double min_length = params.close.min_open_length * spacing;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::uint32_t e = 0; e < n; ++e) {
      if (g.degree(e) != 1 || lines.degree(e) == 1) continue;  // only ends the check made
      path.assign({e});
      double length = 0.0;
      std::uint32_t prev = e, cur = g.neighbours[e][0];
      length += (g.position[e] - g.position[cur]).norm();
      while (g.degree(cur) == 2) {
        path.push_back(cur);
        const std::uint32_t next = g.neighbours[cur][0] == prev ? g.neighbours[cur][1] : g.neighbours[cur][0];
        length += (g.position[cur] - g.position[next]).norm();
        prev = cur, cur = next;
      }
      if (g.degree(cur) == 1) path.push_back(cur);  // an isolated chain: both ends go
      if (!strict && length >= min_length) continue;
      for (std::size_t k = 0; k + 1 < path.size(); ++k) g.remove_edge(path[k], path[k + 1]);
      if (path.back() != cur) g.remove_edge(path.back(), cur);
      for (std::uint32_t v : path) keep[v] = 0;
      st.dropped_length += length;
      changed = true;
    }
  }
  for (std::uint32_t v = 0; v < n; ++v) {
    if (g.degree(v) == 0 && lines.degree(v) > 0) keep[v] = 0;
    st.dropped_vertices += keep[v] == 0 && lines.degree(v) > 0;
  }
  if (kept) *kept = keep;
  return g.induced(keep);
}

// The piece's own vertices: its interior (ends of degree 3 or more sit between several
// faces), or its two ends when it is a single edge.
template <class Visit>
void own_vertices(const std::vector<std::uint32_t>& path, bool loop, Visit&& visit) {
  for (std::size_t k = loop ? 0 : 1; k + 1 < path.size(); ++k) visit(path[k]);
  if (path.size() == 2) visit(path.front()), visit(path.back());
}

}  // namespace

LineGraph drop_shallow_lines(const LineGraph& lines, const ClusterGraph& all, const WorkingPoints& points,
                             const Clustering& clustering, double spacing, const Params& params,
                             SharpFilterStats* stats, const Adjacency* surface) {
  SharpFilterStats local;
  SharpFilterStats& st = stats ? *stats : local;
  st = SharpFilterStats{};
  const double threshold = params.sharp.angle_deg;
  if (!(threshold > 0.0) || lines.vertex_count() == 0) return lines;
  const std::vector<double> angle =
      side_angles_deg(lines, all, points, clustering, params.smooth.radius * spacing, params.smooth.min_points, nullptr,
                      surface, spacing);
  std::vector<double> known;
  const auto drop = [&](const std::vector<std::uint32_t>& path, bool loop, bool open) {
    known.clear();
    own_vertices(path, loop, [&](std::uint32_t v) {
      if (angle[v] >= 0.0) known.push_back(angle[v]);
    });
    // An open piece stays only when clearly sharp: sides found and meeting at the angle or
    // more. Others stay unless shown shallow: by the median of their vertices with two sides
    // when these are at least kMinSided of the piece's own vertices, else (thin evidence)
    // only when that median is below kFlatShare of the angle.
    if (known.empty() && !open) return false;
    ++st.checked_pieces;
    auto mid = known.begin() + static_cast<std::ptrdiff_t>(known.size() / 2);
    if (!known.empty()) std::nth_element(known.begin(), mid, known.end());
    const std::size_t own = path.size() == 2 ? 2 : path.size() - (loop ? 1 : 2);
    const bool thin = !open && static_cast<double>(known.size()) < kMinSided * static_cast<double>(own);
    return known.empty() || *mid < (thin ? kFlatShare * threshold : threshold);
  };
  return drop_pieces(lines, spacing, params, drop, st, nullptr);
}

// The second part judges a piece when at least kMinKnown of its own vertices say whether
// their faces meet (docs/REAL_PARTS.md, "Faces that meet").
constexpr double kMinKnown = 0.3;

LineGraph drop_unmet_lines(const LineGraph& lines, const std::vector<FacesMeet>& meets,
                           const std::vector<VertexSides>* sides, const ClusterGraph& all, const WorkingPoints& points,
                           const Clustering& clustering, double spacing, const Params& params, SharpFilterStats* stats,
                           std::vector<std::uint8_t>* kept, const Adjacency* surface, std::vector<std::int8_t>* said,
                           const std::vector<std::uint8_t>* counted) {
  SharpFilterStats local;
  SharpFilterStats& st = stats ? *stats : local;
  st = SharpFilterStats{};
  const double share = params.sharp.min_met_share, threshold = params.sharp.angle_deg;
  if (!(share > 0.0) || !(threshold > 0.0) || lines.vertex_count() == 0 || meets.size() != lines.vertex_count() ||
      (sides && sides->size() != lines.vertex_count())) {
    if (kept) kept->assign(lines.vertex_count(), 1);
    if (said) said->assign(lines.vertex_count(), -1);
    return lines;
  }
  const double cos_threshold = std::cos(threshold * std::numbers::pi / 180.0);
  // One face around a vertex: a line across it, or a crease fading out, whose two sides grew
  // into one cluster (step 6 keeps such open lines): the first part's angle tells them apart,
  // the face's points split along the line.
  std::vector<double> split;
  std::vector<std::uint8_t> one_face(meets.size());
  for (std::size_t v = 0; v < meets.size(); ++v) one_face[v] = meets[v] == FacesMeet::one_face;
  if (std::find(one_face.begin(), one_face.end(), std::uint8_t{1}) != one_face.end())
    split = side_angles_deg(lines, all, points, clustering, params.smooth.radius * spacing, params.smooth.min_points,
                            &one_face, surface, spacing);
  // Whether a vertex's faces meet there: 1 yes, 0 no, -1 nothing known.
  const auto evidence = [&](std::uint32_t v) {
    switch (meets[v]) {
      case FacesMeet::placed: {
        if (!sides || (*sides)[v].count != 2) return 1;  // a junction placed on 3 or 4 faces
        const VertexSides& s = (*sides)[v];
        return std::abs(s.side[0].normal.dot(s.side[1].normal)) > cos_threshold ? 0 : 1;  // below the angle: no
      }
      case FacesMeet::too_far: return 1;  // the crease is there, the vertex beside it
      // Off the data, or (a noisy cloud) farther from it than a clean cloud allows: moved, since
      // noise scatters the points round a true corner, but no evidence that the faces meet
      // there (docs/REAL_PARTS.md, "Loosely placed": Pump_TopCover at 0.3 s 0.833 -> 0.948).
      case FacesMeet::off_the_data:
      case FacesMeet::placed_loosely: return 0;
      case FacesMeet::one_face: return split[v] < 0.0 ? -1 : split[v] >= threshold ? 1 : 0;
      // A thin wall's two sheets are parallel faces around its edge; no faces at all where
      // the clusters are all small (thin features, strong noise).
      case FacesMeet::no_meeting:
      case FacesMeet::too_few_faces: return -1;
    }
    return -1;
  };
  const auto drop = [&](const std::vector<std::uint32_t>& path, bool loop, bool) {
    std::size_t own = 0, known = 0, met = 0;
    bool border = false;
    const auto count = [&](std::uint32_t v) {
      ++own;
      const int e = evidence(v);
      known += e >= 0;
      met += e == 1;
    };
    own_vertices(path, loop, [&](std::uint32_t v) {
      border = border || lines.kind[v] == CurveKind::border;
      if (!counted || v >= counted->size() || (*counted)[v]) count(v);
    });
    // A single edge, cut: judged by its ends, as before the cut.
    if (own == 0 && !loop && path.size() > 2) count(path.front()), count(path.back());
    // A border lies on one face: nothing to meet.
    if (border || static_cast<double>(known) < kMinKnown * static_cast<double>(own)) return false;
    ++st.checked_pieces;
    return static_cast<double>(met) < share * static_cast<double>(known);
  };
  std::vector<std::uint8_t> kept_here;
  std::vector<std::uint8_t>& keep = kept ? *kept : kept_here;
  LineGraph out = drop_pieces(lines, spacing, params, drop, st, &keep);
  if (said) {
    said->clear();
    for (std::uint32_t v = 0; v < lines.vertex_count(); ++v)
      if (keep[v]) said->push_back(static_cast<std::int8_t>(evidence(v)));
  }
  return out;
}

std::vector<std::uint32_t> cuts_with_met_sharp_side(const ClusterGraph& lines, const std::vector<std::int8_t>& said,
                                                    const std::vector<std::uint32_t>& candidates, double min_met_share,
                                                    double min_length, std::size_t* kind_changes) {
  std::vector<std::uint8_t> candidate(lines.vertex_count(), 0);
  for (std::uint32_t v : candidates)
    if (v < candidate.size() && lines.degree(v) == 2) candidate[v] = 1;
  struct Run {
    std::size_t inner = 0, border = 0, known = 0, met = 0;
    double length = 0.0;
  };
  // From v through its neighbour `first` to the next end: a vertex of degree other than 2, or
  // a candidate.
  const auto walk = [&](std::uint32_t v, std::uint32_t first) {
    Run r;
    std::uint32_t prev = v, at = first;
    r.length = (lines.position[at] - lines.position[v]).norm();
    while (at != v && lines.degree(at) == 2 && !candidate[at]) {
      ++r.inner;
      r.border += lines.kind[at] == CurveKind::border;
      const int e = at < said.size() ? said[at] : -1;
      r.known += e >= 0;
      r.met += e == 1;
      const std::uint32_t next = lines.neighbours[at][0] == prev ? lines.neighbours[at][1] : lines.neighbours[at][0];
      r.length += (lines.position[next] - lines.position[at]).norm();
      prev = at;
      at = next;
    }
    return r;
  };
  const auto is_border = [](const Run& r) { return 2 * r.border > r.inner; };
  // Whether the cut at v holds, the other candidates as they stand.
  const auto holds = [&](std::uint32_t v) {
    const Run a = walk(v, lines.neighbours[v][0]), b = walk(v, lines.neighbours[v][1]);
    if (a.inner == 0 || b.inner == 0) return false;  // a cut beside a junction: a curve of one edge
    if (is_border(a) == is_border(b)) return true;    // to_curves does not cut here
    const Run& sharp = is_border(a) ? b : a;
    // Cut off, the sharp run is an open line: as step 6 keeps one, long enough to stand alone
    // (the noisy opencube's corner, a rim cut diagonally from the top of a vertical edge: 8
    // vertices, 25 s), and as drop_unmet_lines judges a piece, met where enough is said.
    return sharp.length >= min_length &&
           (static_cast<double>(sharp.known) < kMinKnown * static_cast<double>(sharp.inner) ||
            static_cast<double>(sharp.met) >= min_met_share * static_cast<double>(sharp.known));
  };
  // A cut that goes joins the runs on its sides, which may change the kinds beside the next
  // candidates: again until none goes.
  for (bool changed = true; changed;) {
    changed = false;
    for (std::uint32_t v : candidates)
      if (v < candidate.size() && candidate[v] && !holds(v)) candidate[v] = 0, changed = true;
  }
  std::vector<std::uint32_t> out;
  if (kind_changes) *kind_changes = 0;
  for (std::uint32_t v : candidates)
    if (v < candidate.size() && candidate[v]) {
      out.push_back(v);
      if (kind_changes)
        *kind_changes += is_border(walk(v, lines.neighbours[v][0])) != is_border(walk(v, lines.neighbours[v][1]));
    }
  return out;
}

}  // namespace sharplines
