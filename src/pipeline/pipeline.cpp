// The whole method, as the paper's Algorithm 1: step 1 on the points, then five
// transformations of the cluster graph, then the lines as curves.
#include "sharplines/pipeline.hpp"

#include "sharplines/border.hpp"
#include "sharplines/close.hpp"
#include "sharplines/cluster_graph.hpp"
#include "sharplines/curves.hpp"
#include "sharplines/extend.hpp"
#include "sharplines/mst.hpp"
#include "sharplines/prune.hpp"
#include "sharplines/smooth.hpp"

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

}  // namespace

PipelineResult run_pipeline(const PointCloud& cloud, const Params& params, Report& report) {
  params.validate();
  const auto t_total = Clock::now();
  PipelineResult result;
  report.input_points = cloud.size();
  report.params = params;

  const WorkingPoints points = WorkingPoints::from(cloud);
  result.origin = points.origin;
  result.step1 = run_step1(points, params, report);
  const Step1Result& step1 = result.step1;

  const auto t_graph = Clock::now();
  report.stages.clear();
  auto timed = [&](const char* name, auto&& make) {
    const auto t = Clock::now();
    result.stages.push_back(make());
    const ClusterGraph& g = result.stages.back();
    report.stages.push_back({name, g.vertex_count(), g.edge_count(), seconds_since(t)});
    return &result.stages.back();
  };
  result.stages.reserve(6);  // the stage pointers below stay valid

  const ClusterGraph* all = timed("G_all", [&] {
    return build_cluster_graph(points, step1.adjacency, step1.clustering);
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
    result.step1.border = detect_border(points, step1.rings, step1.adjacency, step1.normals, step1.clustering, border);
    if (std::find(step1.border.begin(), step1.border.end(), std::uint8_t{1}) != step1.border.end()) {
      BorderLineParams bp;
      bp.d_max = params.d_max;
      bp.spacing = mean_edge_length(points, step1.adjacency);
      const ClusterGraph lines = border_lines(points, step1.adjacency, step1.border, bp);
      std::vector<Vec3> border_points;
      for (std::size_t i = 0; i < points.size(); ++i)
        if (step1.border[i]) border_points.push_back(points.p[i].cast<double>());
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
        return smooth_snap(*closed, *all, points, step1.adjacency, step1.clustering, snap);
      }
      case SmoothMethod::taubin:
        break;
    }
    return smooth_taubin(*closed, params.taubin_lambda, params.taubin_mu, params.smooth_iterations);
  });
  report.timings.graph = seconds_since(t_graph);

  result.curves = to_curves(result.stages.back(), points.origin);
  count_lines(result.stages.back(), result.curves, report.lines);
  report.timings.total = seconds_since(t_total);  // the command line adds reading and writing
  return result;
}

}  // namespace sharplines
