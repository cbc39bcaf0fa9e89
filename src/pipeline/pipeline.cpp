// The whole method, as the paper's Algorithm 1: step 1 on the points, then five
// transformations of the cluster graph, then the lines as curves.
#include "sharplines/pipeline.hpp"

#include "sharplines/border.hpp"
#include "sharplines/close.hpp"
#include "sharplines/cluster_graph.hpp"
#include "sharplines/curves.hpp"
#include "sharplines/measure.hpp"
#include "sharplines/noise.hpp"
#include "sharplines/extend.hpp"
#include "sharplines/mst.hpp"
#include "sharplines/outliers.hpp"
#include "sharplines/prune.hpp"
#include "sharplines/smooth.hpp"
#include "sharplines/subset.hpp"

#include "pipeline/spatial_order.hpp"
#include "pipeline/thread_count.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>

namespace sharplines {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Counts of the final line graph for the report: degree classes and independent cycles.
void count_lines(const ClusterGraph& g, const Curves& curves, Report::Lines& out) {
  std::vector<std::uint32_t> parent(g.vertex_count());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::size_t vertices = 0, components = 0;
  out.endpoints = out.junctions = 0;
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
    const std::size_t deg = g.degree(v);
    if (deg == 0) continue;
    ++vertices;
    out.endpoints += deg == 1;
    out.junctions += deg >= 3;
    for (std::uint32_t w : g.neighbours[v]) {
      const std::uint32_t a = find(v), b = find(w);
      if (a != b) parent[a] = b;
    }
  }
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v)
    if (g.degree(v) > 0 && find(v) == v) ++components;
  out.cycles = g.edge_count() + components - vertices;
  out.curves = curves.curves.size();
  out.closed_loops = 0;
  out.border_curves = 0;
  for (const Curve& c : curves.curves) {
    out.closed_loops += c.closed;
    out.border_curves += c.kind == CurveKind::border;
  }
  out.length = curves.length();
}

// Carries what was found on the restricted points back to every point: the border flags,
// the filtered normals, and the regrown clustering (copies take their first's cluster, each
// outlier a cluster of its own after the others; sizes count every point, as step 1's do).
void publish_subset(const Step1Subset& subset, Step1Result& full, bool border, bool regrown, bool filtered) {
  const std::size_t n = full.normals.size();
  const auto first = [&](std::size_t i) { return full.first_copy.empty() ? i : std::size_t{full.first_copy[i]}; };
  std::vector<std::uint32_t> kept_index(n, ~0u);
  for (std::size_t s = 0; s < subset.original.size(); ++s) kept_index[subset.original[s]] = static_cast<std::uint32_t>(s);
  if (border) {
    full.border.assign(n, 0);
    if (!subset.step1.border.empty())
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t s = kept_index[first(i)];
        if (s != ~0u) full.border[i] = subset.step1.border[s];
      }
  }
  if (filtered)
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t s = kept_index[first(i)];
      if (s != ~0u) {
        full.normals[i] = subset.step1.normals[s];
        full.variation[i] = subset.step1.variation[s];
      }
    }
  if (!regrown) return;  // copies only: step 1's clustering stands
  Clustering c;
  c.label.assign(n, -1);
  c.size.assign(subset.step1.clustering.count(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t s = kept_index[first(i)];
    if (s != ~0u) {
      c.label[i] = subset.step1.clustering.label[s];
    } else if (first(i) == i) {
      c.label[i] = static_cast<std::int32_t>(c.size.size());
      c.size.push_back(0);
    } else {
      c.label[i] = c.label[first(i)];  // first(i) < i: labelled already
    }
    ++c.size[static_cast<std::size_t>(c.label[i])];
  }
  full.clustering = std::move(c);
}

// The cloud's working points in Morton order (spatial_order.hpp); order[s] is the input
// index of sorted point s. Timed as timings.order.
WorkingPoints in_morton_order(const PointCloud& cloud, std::vector<std::uint32_t>& order, Report& report,
                              const Progress& progress) {
  const auto t = Clock::now();
  if (progress) progress("order", 0, cloud.size());
  WorkingPoints input = WorkingPoints::from(cloud);
  order = detail::morton_order(input.p);
  WorkingPoints points;
  points.origin = input.origin;
  points.p = detail::gather(input.p, order);
  report.timings.order = seconds_since(t);
  if (progress) progress("order", cloud.size(), cloud.size());
  return points;
}

}  // namespace

Step1Result run_segmentation(const PointCloud& cloud, const Params& params, Report& report,
                             const Progress& progress) {
  params.validate();
  const detail::ThreadCount thread_count(params.threads);
  report.input_points = cloud.size();
  report.params = params;
  // As run_pipeline does it, and for the same reasons: in input order, step 1 would also
  // carry its rings and adjacency back (scattered writes: 0.65 s of 5.4 s at 1M, one thread).
  std::vector<std::uint32_t> order;
  const WorkingPoints points = in_morton_order(cloud, order, report, progress);
  Step1Result step1 = run_step1(points, params, report, progress);
  adapt_step1_to_noise(points, step1, measure_cloud(points, step1.adjacency), params, report);
  const auto t_back = Clock::now();
  step1 = detail::per_point_to_input_order(std::move(step1), order);
  report.timings.order += seconds_since(t_back);
  return step1;
}

PipelineResult run_pipeline(const PointCloud& cloud, const Params& params, Report& report,
                            const Progress& progress) {
  params.validate();
  const detail::ThreadCount thread_count(params.threads);  // every stage, not only step 1
  const auto t_total = Clock::now();
  PipelineResult result;
  report.input_points = cloud.size();
  report.params = params;

  // Every stage runs on the points in Morton order (spatial_order.hpp): each per-point pass
  // then walks memory locally, and the lines do not depend on the order of the file. Only
  // the per-point results are carried back to input order, at the end.
  const auto step = [&](std::string_view stage, std::size_t done, std::size_t total) {
    if (progress) progress(stage, done, total);
  };
  const std::size_t n = cloud.size();
  std::vector<std::uint32_t> order;
  const WorkingPoints points = in_morton_order(cloud, order, report, progress);
  result.origin = points.origin;
  result.step1 = run_step1(points, params, report, progress);

  // Steps 2-7 see each position once and no outlier: on a cloud with neither (the usual
  // case) they see step 1's products themselves; otherwise a restriction of them.
  const auto t_clean = Clock::now();
  step("outliers", 0, n);
  OutlierParams outlier_params;
  outlier_params.min_part = static_cast<std::size_t>(params.min_part);
  // One measurement serves the outlier test and the noise stage (the medians it takes
  // are not moved by the few points the outliers are).
  const CloudMeasure measured = measure_cloud(points, result.step1.adjacency);
  outlier_params.noise = measured.noise;
  outlier_params.spacing = measured.spacing;
  result.step1.outlier = find_outliers(points, result.step1.adjacency, result.step1.first_copy, outlier_params);
  const std::vector<std::uint32_t>& first_copy = result.step1.first_copy;
  const std::vector<std::uint8_t>& outlier = result.step1.outlier;
  report.duplicates = report.outliers = 0;
  for (std::size_t i = 0; i < first_copy.size(); ++i) report.duplicates += first_copy[i] != i;
  for (std::uint8_t o : outlier) report.outliers += o;
  Step1Subset subset;
  const bool restricted = report.duplicates > 0 || report.outliers > 0;
  if (restricted) {
    std::vector<std::uint8_t> keep(points.size(), 1);
    for (std::size_t i = 0; i < first_copy.size(); ++i) keep[i] = first_copy[i] == i;
    for (std::size_t i = 0; i < outlier.size(); ++i) keep[i] = keep[i] && !outlier[i];
    // Outliers may have joined a region; copies never change one (they share its normal).
    subset = restrict_step1(points, result.step1, keep, report.outliers > 0, params.alpha_max_deg);
  }
  const WorkingPoints& surface = restricted ? subset.points : points;
  Step1Result& step1 = restricted ? subset.step1 : result.step1;
  report.timings.outliers = seconds_since(t_clean);
  step("outliers", n, n);

  // Noisy clouds: wider, filtered normals and a regrown segmentation (noise.hpp).
  step("noise", 0, surface.size());
  adapt_step1_to_noise(surface, step1, measured, params, report);
  step("noise", surface.size(), surface.size());

  const auto t_graph = Clock::now();
  report.stages.clear();
  auto timed = [&](const char* name, auto&& make) {
    step("graph", result.stages.size(), 6);
    const auto t = Clock::now();
    result.stages.push_back(make());
    const ClusterGraph& g = result.stages.back();
    report.stages.push_back({name, g.vertex_count(), g.edge_count(), seconds_since(t)});
    return &result.stages.back();
  };
  result.stages.reserve(6);  // the stage pointers below stay valid

  const ClusterGraph* all = timed("G_all", [&] {
    return build_cluster_graph(surface, step1.adjacency, step1.clustering);
  });
  const ClusterGraph* extended = timed("G_extended", [&] { return extend_graph(*all); });
  const ClusterGraph* tree = timed("G_pruned_mst", [&] { return mst_forest(*extended); });
  const ClusterGraph* pruned = timed("G_pruned_branches", [&] { return prune_branches(*tree, params.d_max); });

  CloseParams close = automatic_close_params(*pruned, params.d_max);
  report.n_auto = params.n == 0;
  report.d_auto = params.d == 0;
  if (params.n > 0) close.n = params.n;
  if (params.d > 0) close.d = params.d;
  report.params.n = close.n;
  report.params.d = close.d;
  // Open clouds: the border lines join the graph here, before step 6, so that sharp lines
  // running into the border are closed through it. A cloud without border points takes
  // exactly the path it takes with the border off.
  ClusterGraph with_border;
  const ClusterGraph* to_close = pruned;
  if (params.border) {
    BorderParams border;
    border.angle_deg = params.border_angle_deg;
    step("border", 0, surface.size());
    const auto t_border = Clock::now();
    step1.border = detect_border(surface, step1.rings, step1.adjacency, step1.normals, step1.clustering, border);
    report.timings.border = seconds_since(t_border);
    step("border", surface.size(), surface.size());
    if (std::find(step1.border.begin(), step1.border.end(), std::uint8_t{1}) != step1.border.end()) {
      BorderLineParams bp;
      bp.d_max = params.d_max;
      bp.spacing = mean_edge_length(surface, step1.adjacency);
      const ClusterGraph lines = border_lines(surface, step1.adjacency, step1.border, bp);
      std::vector<Vec3> border_points;
      for (std::size_t i = 0; i < surface.size(); ++i)
        if (step1.border[i]) border_points.push_back(surface.p[i].cast<double>());
      JoinBorderParams join;
      join.reach = (params.d_max + 1) * bp.spacing;  // the gap rule of automatic_close_params
      // The small clusters step 1 leaves along the border lie within about 2 spacings of the
      // border points (opencube, brick); 3 and 5 measured no better, worse on the brick.
      join.clear = 2.0 * bp.spacing;
      join.far = 4.0 * bp.spacing;
      with_border = join_border(*pruned, lines, border_points, join);
      to_close = &with_border;
    }
  }
  const ClusterGraph* closed = timed("G_closed", [&] { return close_lines(*to_close, close); });

  timed("G_smooth", [&] {
    switch (params.smooth) {
      case SmoothMethod::none:
        return *closed;
      case SmoothMethod::snap: {
        SnapParams snap;
        snap.lambda = params.taubin_lambda;
        snap.mu = params.taubin_mu;
        snap.iterations = params.smooth_iterations;
        return smooth_snap(*closed, *all, surface, step1.adjacency, step1.clustering, snap);
      }
      case SmoothMethod::taubin:
        break;
    }
    return smooth_taubin(*closed, params.taubin_lambda, params.taubin_mu, params.smooth_iterations);
  });
  report.timings.graph = seconds_since(t_graph) - report.timings.border;
  step("graph", 6, 6);
  if (restricted)
    publish_subset(subset, result.step1, params.border, report.outliers > 0 || report.measure.filtered,
                   report.measure.filtered);

  const auto t_back = Clock::now();
  result.step1 = detail::per_point_to_input_order(std::move(result.step1), order);
  report.timings.order += seconds_since(t_back);

  result.curves = to_curves(result.stages.back(), points.origin);
  count_lines(result.stages.back(), result.curves, report.lines);
  report.timings.total = seconds_since(t_total);  // the command line adds reading and writing
  return result;
}

}  // namespace sharplines
