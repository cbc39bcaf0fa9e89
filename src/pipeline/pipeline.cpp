// The whole method, as the paper's Algorithm 1 (docs/ARCHITECTURE.md): step 1 on the points,
// the cloud cleaned and measured, then five transformations of the cluster graph, then the
// lines as curves. Each stage returns what it makes; only this file writes the report.
#include "sharplines/pipeline.hpp"

#include "sharplines/border.hpp"
#include "sharplines/border_lines.hpp"
#include "sharplines/close.hpp"
#include "sharplines/cluster_graph.hpp"
#include "sharplines/curve_geometry.hpp"
#include "sharplines/curves.hpp"
#include "sharplines/extend.hpp"
#include "sharplines/join_border.hpp"
#include "sharplines/localise.hpp"
#include "sharplines/measure.hpp"
#include "sharplines/mst.hpp"
#include "sharplines/noise.hpp"
#include "sharplines/on_data.hpp"
#include "sharplines/outliers.hpp"
#include "sharplines/prune.hpp"
#include "sharplines/segmentation.hpp"
#include "sharplines/sharp_filter.hpp"
#include "sharplines/smooth.hpp"
#include "sharplines/subset.hpp"

#include "pipeline/ring_mask.hpp"
#include "pipeline/spatial_order.hpp"
#include "pipeline/thread_count.hpp"
#include "pipeline/union_find.hpp"

#include <algorithm>
#include <chrono>

namespace sharplines {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Runs make(), adds its run time to `seconds`, returns what it made.
template <class F>
auto timed(double& seconds, F&& make) {
  const auto t = Clock::now();
  auto made = make();
  seconds += seconds_since(t);
  return made;
}

// Each curve as the report lists it (Report::curves).
std::vector<Report::CurveEntry> curve_entries(const Curves& curves) {
  std::vector<Report::CurveEntry> out;
  const bool normals = !curves.side_normal_a.empty();
  for (std::size_t i = 0; i < curves.curves.size(); ++i) {
    const Curve& c = curves.curves[i];
    Report::CurveEntry e;
    e.kind = c.kind;
    e.closed = c.closed;
    e.vertices = c.vertices.size();
    e.length = curves.length_of(i);
    if (!curves.geometry.empty()) e.geometry = curves.geometry[i];
    for (std::uint32_t v : c.vertices) {
      const Vec3 a = normals ? curves.side_normal_a[v] : Vec3::Zero(), b = normals ? curves.side_normal_b[v] : Vec3::Zero();
      e.side_normals.push_back({a.x(), a.y(), a.z(), b.x(), b.y(), b.z()});
    }
    out.push_back(std::move(e));
  }
  return out;
}

// Counts of the final line graph for the report: degree classes and independent cycles.
Report::Lines count_lines(const ClusterGraph& g, const Curves& curves, const Vec3& origin) {
  Report::Lines out;
  detail::DisjointSets sets(g.vertex_count());
  std::size_t vertices = 0, components = 0;
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
    const std::size_t deg = g.degree(v);
    if (deg == 0) continue;
    ++vertices;
    out.endpoints += deg == 1;
    if (deg == 1) {
      const Vec3 x = g.position[v] + origin;
      out.endpoint_positions.push_back({x.x(), x.y(), x.z()});
    }
    out.junctions += deg >= 3;
    for (std::uint32_t w : g.neighbours[v]) sets.unite(v, w);
  }
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v)
    if (g.degree(v) > 0 && sets.find(v) == v) ++components;
  out.cycles = g.edge_count() + components - vertices;
  out.curves = curves.curves.size();
  for (const Curve& c : curves.curves) {
    out.closed_loops += c.closed;
    out.border_curves += c.kind == CurveKind::border;
  }
  out.length = curves.length();
  return out;
}

// The cloud's working points in Morton order (spatial_order.hpp); order[s] is the input
// index of sorted point s. `consumed` (the cloud itself, or null): its doubles are freed as
// soon as the float copy is made (24 bytes a point fewer under every later stage).
WorkingPoints in_morton_order(const PointCloud& cloud, PointCloud* consumed, std::vector<std::uint32_t>& order) {
  WorkingPoints input = WorkingPoints::from(cloud);
  if (consumed) std::vector<Vec3>().swap(consumed->points);
  order = detail::morton_order(input.p);
  WorkingPoints points;
  points.origin = input.origin;
  points.p = detail::gather(input.p, order);
  return points;
}

// What steps 2-7 work on: step 1's products over the points in Morton order, each position
// once and no outlier (a restriction of them when the cloud has either), adapted to noise.
struct Surface {
  WorkingPoints points;         // all points, Morton order (positions empty once restricted:
                                // subset.points took them)
  std::size_t n = 0;            // all points
  Step1Result step1;            // over `points` (as step 1 made them unless noisy and unrestricted);
                                // its rings empty: they are `ring_mask`
  detail::RingMask ring_mask;   // the rings, as bits over the kept points' adjacency (ring_mask.hpp)
  std::vector<std::uint8_t> outlier;  // over `points`; empty when none
  bool restricted = false;      // steps 2-7 see `subset`, not `points`
  Step1Subset subset;           // its `original` emptied: `dropped` says the same
  std::vector<std::uint32_t> dropped;  // the points subset left out, increasing
  detail::SetAside set_aside;   // with subset's, step 1's normals and variation of all points
  bool regrown = false;         // subset's clustering grown anew (outliers left out, or noise)
  bool filtered = false;        // subset's normals refitted and filtered (noise)

  const WorkingPoints& kept() const { return restricted ? subset.points : points; }
  const Step1Result& kept_step1() const { return restricted ? subset.step1 : step1; }
  // The border test reads the rings from the bits (ring_mask.hpp), their last reader.
  void release_rings() { ring_mask = {}; }
};

// Step 1, the outliers and the noise stage: the part of the method detect and segment share.
// `consumed`: see in_morton_order; `cloud` is empty once the points are ordered.
Surface prepare_surface(const PointCloud& cloud, PointCloud* consumed, const Params& params, Report& report,
                        const Progress& progress, std::vector<std::uint32_t>& order) {
  const auto step = [&](std::string_view stage, std::size_t done, std::size_t total) {
    if (progress) progress(stage, done, total);
  };
  const std::size_t n = cloud.size();
  Surface s;
  step("order", 0, n);
  s.points = timed(report.timings.order, [&] { return in_morton_order(cloud, consumed, order); });
  s.n = n;
  step("order", n, n);

  s.step1 = detail::run_step1_masking_rings(s.points, params, progress, &s.ring_mask);
  report.timings.neighbours = s.step1.timings.neighbours;
  report.timings.rings = s.step1.timings.rings;
  report.timings.normals = s.step1.timings.normals;
  report.timings.region_growing = s.step1.timings.region_growing;
  report.segmentation = segmentation_stats(s.step1.clustering, s.ring_mask.entries);

  // One measurement serves the outlier test and the noise stage (the medians it takes are
  // not moved by the few points the outliers are).
  step("outliers", 0, n);
  const CloudMeasure measured = timed(report.timings.outliers, [&] {
    const CloudMeasure m = measure_cloud(s.points, s.step1.adjacency);
    s.outlier = find_outliers(s.points, s.step1.adjacency, s.step1.first_copy, m.noise, m.spacing, params.outliers);
    return m;
  });
  const std::vector<std::uint32_t>& first_copy = s.step1.first_copy;
  report.duplicates = report.outliers = 0;
  for (std::size_t i = 0; i < first_copy.size(); ++i) report.duplicates += first_copy[i] != i;
  for (std::uint8_t o : s.outlier) report.outliers += o;
  s.restricted = report.duplicates > 0 || report.outliers > 0;
  if (s.restricted) {
    std::vector<std::uint8_t> keep(s.points.size(), 1);
    for (std::size_t i = 0; i < first_copy.size(); ++i) keep[i] = first_copy[i] == i;
    for (std::size_t i = 0; i < s.outlier.size(); ++i) keep[i] = keep[i] && !s.outlier[i];
    // Outliers may have joined a region; copies never change one (they share its normal).
    s.regrown = report.outliers > 0;
    s.subset = timed(report.timings.outliers, [&] {
      return detail::restrict_step1_masked(s.points, s.step1, s.ring_mask, keep, first_copy, s.regrown,
                                           params.step1.alpha_max_deg, s.set_aside);
    });
    // labels_of needs to know which points were kept, not each one's index: the few left out
    // instead (4 bytes a point fewer under steps 2-7, the border test among them).
    for (std::size_t i = 0; i < keep.size(); ++i)
      if (!keep[i]) s.dropped.push_back(static_cast<std::uint32_t>(i));
    std::vector<std::uint32_t>().swap(s.subset.original);  // `= {}` would keep the capacity
  }
  step("outliers", n, n);

  // Noisy clouds: wider, filtered normals and a regrown segmentation (noise.hpp).
  const WorkingPoints& kept = s.kept();
  Step1Result& kept_step1 = s.restricted ? s.subset.step1 : s.step1;
  step("noise", 0, kept.size());
  NoiseAdapted adapted = timed(report.timings.noise, [&] {
    return adapt_step1_to_noise(kept, std::move(kept_step1), measured, params);
  });
  kept_step1 = std::move(adapted.step1);
  report.measure = adapted.measure;
  if (report.measure.filtered) {
    report.segmentation = segmentation_stats(kept_step1.clustering, s.ring_mask.entries);
    s.regrown = s.filtered = true;
  }
  step("noise", kept.size(), kept.size());
  return s;
}

// The per-point labels of all points (Morton order) from the surface steps 2-7 saw: the
// border flags (when `with_border`; over the kept points), step 1's normals, or the kept
// points' when they were filtered (noise; the refits of restrict_step1 alone are not
// published), and step 1's clustering, or the kept points' when regrown (copies take their
// first's cluster, each outlier a cluster of its own after the others; sizes count every
// point, as step 1's do). A restriction took step 1's arrays (ring_mask.hpp): they are made
// again from the subset's and what it set aside. Frees step 1's rings and adjacency first
// (peak memory: the per-point arrays below are allocated after).
PointLabels labels_of(Surface& s, std::vector<std::uint8_t> border, bool with_border) {
  const std::size_t n = s.n;
  // Each from a temporary: `a = b = Adjacency()` would copy-assign the emptied b to a, and a
  // copy keeps a's capacity.
  s.ring_mask = {};
  s.step1.adjacency = Adjacency();
  s.subset.step1.adjacency = Adjacency();  // not read after steps 2-7 either (28 bytes a point)
  PointLabels out;
  out.first_copy = std::move(s.step1.first_copy);
  out.outlier = std::move(s.outlier);
  if (!s.restricted) {
    out.normals = std::move(s.step1.normals);
    out.variation = std::move(s.step1.variation);
    out.clustering = std::move(s.step1.clustering);
    out.border = std::move(border);
    return out;
  }
  const Step1Subset& subset = s.subset;
  const auto first = [&](std::size_t i) { return out.first_copy.empty() ? i : std::size_t{out.first_copy[i]}; };
  std::vector<std::uint32_t> kept_index(n);
  for (std::size_t i = 0, d = 0, k = 0; i < n; ++i) {
    if (d < s.dropped.size() && s.dropped[d] == i) {
      kept_index[i] = ~0u;
      ++d;
    } else {
      kept_index[i] = static_cast<std::uint32_t>(k++);
    }
  }
  if (with_border) {
    out.border.assign(n, 0);
    for (std::size_t i = 0; i < n && !border.empty(); ++i) {
      const std::uint32_t k = kept_index[first(i)];
      if (k != ~0u) out.border[i] = border[k];
    }
  }
  // The points that are no copy: the kept ones' from the subset, the others' set aside; when
  // not filtered, the refitted ones' as step 1 had them. Then each copy its first's (step 1
  // gives copies their first's normal: step1.cpp).
  out.normals.resize(n);
  out.variation.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    if (const std::uint32_t k = kept_index[i]; k != ~0u && first(i) == i) {
      out.normals[i] = subset.step1.normals[k];
      out.variation[i] = subset.step1.variation[k];
    }
  const auto put = [&](const detail::Step1Values& v) {
    for (std::size_t j = 0; j < v.index.size(); ++j) {
      out.normals[v.index[j]] = v.normals[j];
      out.variation[v.index[j]] = v.variation[j];
    }
  };
  put(s.set_aside.dropped);
  if (!s.filtered) put(s.set_aside.refitted);
  for (std::size_t i = 0; i < n; ++i)
    if (first(i) != i) {
      out.normals[i] = out.normals[first(i)];  // first(i) < i: done already
      out.variation[i] = out.variation[first(i)];
    }
  if (!s.regrown) {
    // Copies alone were left out: no cluster lost every point, so the subset's labels are
    // step 1's; the sizes count the copies again.
    Clustering c;
    c.label.resize(n);
    c.size.assign(subset.step1.clustering.count(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      c.label[i] = subset.step1.clustering.label[kept_index[first(i)]];
      ++c.size[static_cast<std::size_t>(c.label[i])];
    }
    out.clustering = std::move(c);
  } else {
    Clustering c;
    c.label.assign(n, -1);
    c.size.assign(subset.step1.clustering.count(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t k = kept_index[first(i)];
      if (k != ~0u) {
        c.label[i] = subset.step1.clustering.label[k];
      } else if (first(i) == i) {
        c.label[i] = static_cast<std::int32_t>(c.size.size());
        c.size.push_back(0);
      } else {
        c.label[i] = c.label[first(i)];  // first(i) < i: labelled already
      }
      ++c.size[static_cast<std::size_t>(c.label[i])];
    }
    out.clustering = std::move(c);
  }
  return out;
}

// The labels in the order of the input, timed as part of timings.order.
PointLabels to_input_order(PointLabels sorted, const std::vector<std::uint32_t>& order, Report& report) {
  return timed(report.timings.order, [&] { return detail::per_point_to_input_order(std::move(sorted), order); });
}

}  // namespace

PointLabels run_segmentation(const PointCloud& cloud, const Params& params, Report& report,
                             const Progress& progress) {
  params.validate();
  const detail::ThreadCount thread_count(params.threads);
  const auto t_total = Clock::now();
  report.input_points = cloud.size();
  report.params = params;
  // As run_pipeline does it, and for the same reasons: in input order, step 1 would also
  // carry its rings and adjacency back (scattered writes: 0.65 s of 5.4 s at 1M, one thread).
  std::vector<std::uint32_t> order;
  Surface surface = prepare_surface(cloud, nullptr, params, report, progress, order);
  PointLabels labels = to_input_order(labels_of(surface, {}, false), order, report);
  report.timings.total = seconds_since(t_total);
  return labels;
}

namespace {

// run_pipeline, of a cloud it may free (`consumed`: see in_morton_order).
PipelineResult pipeline(const PointCloud& cloud, PointCloud* consumed, const Params& params, Report& report,
                        const Progress& progress) {
  params.validate();
  const detail::ThreadCount thread_count(params.threads);  // every stage, not only step 1
  const auto t_total = Clock::now();
  report.input_points = cloud.size();
  report.params = params;
  const auto step = [&](std::string_view stage, std::size_t done, std::size_t total) {
    if (progress) progress(stage, done, total);
  };

  // Every stage runs on the points in Morton order (spatial_order.hpp): each per-point pass
  // then walks memory locally, and the lines do not depend on the order of the file. Only
  // the per-point results are carried back to input order, at the end.
  std::vector<std::uint32_t> order;
  Surface surface = prepare_surface(cloud, consumed, params, report, progress, order);
  const WorkingPoints& points = surface.kept();
  const Step1Result& step1 = surface.kept_step1();

  // Steps 2-7, each graph made from the ones before; `stage` times it and reports it.
  PipelineResult result;
  GraphStages& stages = result.stages;
  double graph_seconds = 0.0;
  const double edge = timed(graph_seconds, [&] { return mean_edge_length(points, step1.adjacency); });  // "mean edges"
  const auto stage = [&](const char* name, auto&& make) -> const auto& {
    step("graph", stages.size(), 0);  // 0: stages count up, no total
    double seconds = 0.0;
    const auto& g = stages.add(name, timed(seconds, make));
    report.stages.push_back({name, g.vertex_count(), g.edge_count(), seconds});
    graph_seconds += seconds;
    return g;
  };
  report.stages.clear();
  const ClusterGraph& all = stage("G_all", [&] { return build_cluster_graph(points, step1.adjacency, step1.clustering); });
  const ClusterGraph& extended = stage("G_extended", [&] { return extend_graph(all); });
  const LineGraph& tree = stage("G_pruned_mst", [&] { return mst_forest(extended); });
  const LineGraph& pruned = stage("G_pruned_branches", [&] { return prune_branches(tree, params.prune.d_max); });

  // Open clouds: the border lines join the graph here, before step 6, so that sharp lines
  // running into the border are closed through it. A cloud without border points takes
  // exactly the path it takes with the border off.
  std::vector<std::uint8_t> border;
  LineGraph with_border;
  const LineGraph* to_close = &pruned;
  if (params.border.enabled) {
    step("border", 0, points.size());
    border = timed(report.timings.border, [&] {
      return detail::detect_border_masked(points, step1.adjacency, surface.ring_mask, step1.normals,
                                          step1.clustering, params.border);
    });
    step("border", points.size(), points.size());
    if (std::find(border.begin(), border.end(), std::uint8_t{1}) != border.end()) {
      const auto t = Clock::now();
      const LineGraph lines = border_lines(points, step1.adjacency, border, edge, params.prune.d_max, params.border);
      std::vector<Vec3> border_points;
      for (std::size_t i = 0; i < points.size(); ++i)
        if (border[i]) border_points.push_back(points.p[i].cast<double>());
      with_border = join_border(pruned, lines, border_points, join_border_distances(params.border, params.prune.d_max, edge));
      to_close = &with_border;
      graph_seconds += seconds_since(t);
    }
  }

  surface.release_rings();
  const CloseParams close = automatic_close_params(pruned, params.prune.d_max, params.close);
  report.n_auto = params.close.n == 0;
  report.d_auto = params.close.d == 0;
  report.params.close = close;
  CloseStats close_stats;
  SharpFilterStats sharp_stats;  // the sharpness check runs within step 6 (sharp_filter.hpp)
  const LineGraph& closed = stage("G_closed", [&] {
    return drop_shallow_lines(close_lines(*to_close, close, edge, &close_stats), all, points, step1.clustering, edge,
                              params, &sharp_stats, &step1.adjacency);
  });

  const SmoothParams& smooth = params.smooth;
  const auto smoothed = [&] {
    switch (smooth.method) {
      case SmoothMethod::none: return closed;
      case SmoothMethod::snap: return smooth_snap(closed, all, points, step1.clustering, edge, smooth);
      case SmoothMethod::taubin: break;
    }
    return smooth_taubin(closed, smooth.lambda, smooth.mu, smooth.iterations);
  };
  // The localisation (localise.hpp) finishes step 7's graph, timed and counted apart; the
  // faces it fitted describe the curves (curve_geometry.hpp).
  std::vector<VertexSides> sides;
  std::vector<std::uint8_t> own;  // per vertex of G_smooth: 0 for those the long edges' cut added
  SharpFilterStats unmet_stats;
  // Where the sharpness check's second part left a junction with two lines, and what each
  // vertex said of its faces (sharp_filter.hpp: cuts_with_met_sharp_side), for to_curves.
  std::vector<std::uint32_t> former_junction;
  std::vector<std::int8_t> said;
  // A border line along a knife edge (border.hpp: its two faces one cluster, its ring
  // one-sided) is a sharp line; with the localisation on, relabelled after keep_lines_on_data
  // and described by two faces (describe_knife_edges) before orient_sides.
  std::size_t knife_edge_vertices = 0;
  const auto sharpen_knives = [&](LineGraph& g, std::vector<std::uint32_t>* sharpened) {
    knife_edge_vertices = params.border.enabled
                              ? sharpen_knife_edges(g, points, edge, report.measure.noise, params.border, sharpened)
                              : 0;
  };
  stage("G_smooth", [&] {
    report.localise = {};
    if (!params.localise.enabled) {
      LineGraph g = smoothed();
      sharpen_knives(g, nullptr);
      return g;
    }
    std::size_t added = 0;
    const LineGraph s = subdivide_long_edges(smoothed(), params.localise.max_edge * edge, &added);
    LocaliseStats ls;
    OnDataStats od;
    double seconds = 0.0, fit = 0.0, on_data = 0.0, geometry = 0.0;
    LineGraph out = timed(seconds, [&] {
      std::vector<FacesMeet> meets;
      LineGraph moved = timed(fit, [&] {
        return localise_lines(s, all, points, step1.clustering, edge, params.localise, report.measure.filtered, &ls,
                              &sides, &meets, &step1.adjacency, report.measure.noise);
      });
      // A line whose faces meet nowhere along it runs over a fillet or a smooth face
      // (sharp_filter.hpp: the sharpness check's second part).
      std::vector<std::uint8_t> kept;
      std::vector<std::size_t> degree_before(moved.vertex_count());
      for (std::uint32_t v = 0; v < moved.vertex_count(); ++v) degree_before[v] = moved.degree(v);
      // 1 for the vertices the graph had before the long edges' cut (they come first), followed
      // through the renumberings below.
      own.assign(s.vertex_count(), 1);
      std::fill(own.end() - static_cast<std::ptrdiff_t>(added), own.end(), std::uint8_t{0});
      moved = drop_unmet_lines(moved, meets, &sides, all, points, step1.clustering, edge, params, &unmet_stats, &kept,
                               &step1.adjacency, &said, &own);
      if (unmet_stats.dropped_pieces > 0) {
        std::uint32_t k = 0;
        for (std::size_t v = 0; v < kept.size(); ++v)
          if (kept[v]) {
            // A junction it left with two lines: where a curve may be cut into its kinds.
            if (degree_before[v] >= 3 && moved.degree(k) == 2) former_junction.push_back(k);
            own[k] = own[v];
            sides[k++] = sides[v];
          }
        sides.resize(k);
        own.resize(k);
      }
      // Where no fit held, nothing is left off the data (on_data.hpp; it appends the vertices
      // it adds, and says nothing of them).
      moved = timed(on_data, [&] {
        return keep_lines_on_data(moved, points, step1.adjacency, step1.clustering, edge, report.measure.noise, {},
                                  &od, &sides);
      });
      said.resize(moved.vertex_count(), -1);
      // The knife edges, before the sides are oriented: their curves get their two faces.
      std::vector<std::uint32_t> sharpened, knife_sides;
      sharpen_knives(moved, &sharpened);
      if (!sharpened.empty()) {
        const double radius = (report.measure.filtered ? params.localise.noisy_radius : params.localise.radius) * edge;
        describe_knife_edges(moved, sharpened, points, step1.clustering, radius, params.localise.min_points,
                             params.localise.min_angle_deg, edge, sides, &knife_sides);
      }
      const auto t = Clock::now();
      // The cut's vertices do not relate their own two faces (placed on another pair than their
      // neighbours, they turned whole trees over: t13_data at 0.3 s 0.996 -> 0.55 outward).
      own.resize(moved.vertex_count(), 1);
      orient_sides(sides, moved, points, step1.adjacency, step1.normals, step1.clustering,
                   report.measure.filtered ? 0.0 : edge, &own);
      for (std::uint32_t v : knife_sides)  // outward already (describe_knife_edges)
        for (std::uint8_t i = 0; i < sides[v].count; ++i) sides[v].side[i].along = 1;
      geometry += seconds_since(t);
      return moved;
    });
    report.localise = {added, ls.moved, ls.junctions, ls.quadrics, ls.unfitted, od.pulled, od.rerouted, od.unrouted,
                       seconds, fit, on_data, geometry};
    return out;
  });
  report.timings.graph = graph_seconds;

  result.origin = surface.points.origin;
  result.labels = to_input_order(labels_of(surface, std::move(border), params.border.enabled), order, report);
  std::size_t kind_cuts = 0;
  {
    // A border line that runs on into a sharp one where the check dropped a junction's third
    // line is two curves, each of its kind (docs/REAL_PARTS.md, "The cut at former junctions"),
    // where the sharp one stands as a line of its own; judged on the final kinds (the knife
    // edges relabelled).
    const ClusterGraph& final_graph = stages.back().graph();
    std::vector<std::uint8_t> cut_at;
    if (!former_junction.empty()) {
      cut_at.assign(final_graph.vertex_count(), 0);
      for (std::uint32_t v : cuts_with_met_sharp_side(final_graph, said, former_junction, params.sharp.min_met_share,
                                                      params.close.min_open_length * edge, &kind_cuts))
        cut_at[v] = 1;
    }
    result.curves = to_curves(final_graph, result.origin, cut_at);
  }
  if (params.localise.enabled) {
    const auto t = Clock::now();
    describe_curves(result.curves, stages.back().graph(), sides, &own);
    const double described = seconds_since(t);
    report.localise.seconds += described;
    report.localise.geometry_seconds += described;
  }
  report.lines = count_lines(stages.back().graph(), result.curves, result.origin);
  report.curves = curve_entries(result.curves);
  report.lines.kept_open_pieces = close_stats.kept_open_pieces;
  report.lines.dropped_not_sharp = sharp_stats.dropped_pieces;
  report.lines.dropped_not_sharp_length = sharp_stats.dropped_length;
  report.lines.dropped_unmet = unmet_stats.dropped_pieces;
  report.lines.dropped_unmet_length = unmet_stats.dropped_length;
  report.lines.knife_edge_vertices = knife_edge_vertices;
  report.lines.kind_cuts = kind_cuts;
  report.timings.total = seconds_since(t_total);  // the command line adds reading and writing
  return result;
}

}  // namespace

PipelineResult run_pipeline(const PointCloud& cloud, const Params& params, Report& report,
                            const Progress& progress) {
  return pipeline(cloud, nullptr, params, report, progress);
}

PipelineResult run_pipeline(PointCloud&& cloud, const Params& params, Report& report, const Progress& progress) {
  return pipeline(cloud, &cloud, params, report, progress);
}

}  // namespace sharplines
