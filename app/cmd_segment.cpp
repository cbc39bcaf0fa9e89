// `sharplines segment IN -o LABELS.ply [--report R.json]`: step 1 only. Writes every point
// with its cluster, small flag, normal and a colour per cluster.
#include "commands.hpp"
#include "labels.hpp"
#include "memory_check.hpp"
#include "output_paths.hpp"
#include "param_options.hpp"
#include "progress_line.hpp"

#include "sharplines/detect.hpp"
#include "sharplines/io.hpp"
#include "sharplines/pipeline.hpp"
#include "sharplines/resources.hpp"

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

namespace sharplines::app {

namespace {

struct SegmentArgs {
  std::string input, output, report, precision = "auto", format;
  ParamOptions params;
  bool quiet = false, force = false;
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void run_segment(const SegmentArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const Params params = a.params.resolve();
  OutputSet outputs({a.input}, parse_precision(a.precision));
  outputs.add_file(a.output, {".ply"});
  if (!a.report.empty()) outputs.add_file(a.report, {".json"});

  Report report;
  report.input_file = a.input;
  auto t = std::chrono::steady_clock::now();
  ReadStats stats;
  ReadOptions read_options;
  read_options.format = a.format;
  const PointCloud cloud = read_points(a.input, read_options, &stats);
  report.timings.read = seconds_since(t);
  report.dropped_non_finite = stats.dropped_non_finite;
  check_input(cloud, params, a.input);
  warn_large_k(params, cloud.size());
  check_memory_or_force(a.input, cloud.size(), params, {.segment_only = true},
                        a.force);

  PointLabels labels;
  {
    ProgressLine line(a.quiet);  // cleared before anything else is printed
    labels = run_segmentation(cloud, params, report, line.callback());
  }

  t = std::chrono::steady_clock::now();
  PointAttributes attributes = segmentation_attributes(labels);
  orient_normals(cloud, attributes);
  write_points_ply(a.output, cloud, attributes, outputs.options());
  report.timings.write = seconds_since(t);
  report.timings.total = seconds_since(start);
  if (!a.report.empty()) write_text_file(a.report, report.to_json() + "\n", &outputs.staged());
  outputs.commit();

  if (a.quiet) return;
  const auto& s = report.segmentation;
  std::printf("segment: %zu points, %zu large + %zu small clusters (small: %.2f points on average), rings of %.2f, %.2f s\n",
              cloud.size(), s.clusters_large, s.clusters_small, s.small_avg_size, s.ring_avg_size,
              report.timings.total);
}

}  // namespace

void add_segment(CLI::App& app) {
  auto args = std::make_shared<SegmentArgs>();
  CLI::App* cmd = app.add_subcommand("segment", "Step 1 only: normals and region growing; writes labelled points");
  cmd->add_option("input", args->input, "Point cloud (PLY, XYZ/TXT/CSV/ASC/PTS/XYZN/XYZRGB, PCD, OBJ, LAS, OFF, STL)")->required();
  cmd->add_option("--format", args->format, "Read the input as this format whatever its extension (ply, xyz, pcd, obj, ...)");
  cmd->add_option("-o,--output", args->output, "Labelled points (.ply): cluster, small, normals, colours")->required();
  cmd->add_option("--report", args->report, "Run report (.json)");
  cmd->add_option("--precision", args->precision, "PLY coordinates: auto (float unless it moves a point by 1e-6 of the extent), float or double")
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
  add_force_option(cmd, args->force);
  add_param_options(cmd, args->params, ParamScope::segment);
  cmd->callback([args] { run_segment(*args); });
}

}  // namespace sharplines::app
