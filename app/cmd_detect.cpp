// `sharplines detect`: the whole method, from a point file to closed feature lines.
#include "commands.hpp"
#include "progress_line.hpp"
#include "labels.hpp"
#include "memory_check.hpp"
#include "output_paths.hpp"
#include "param_options.hpp"

#include "sharplines/curves.hpp"
#include "sharplines/error.hpp"
#include "sharplines/io.hpp"
#include "sharplines/pipeline.hpp"
#include "sharplines/resources.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

namespace sharplines::app {

// The pipeline sheet of `--render` (app/cmd_render.cpp).
void write_pipeline_sheet(const std::string& path, const PointCloud& cloud, const PipelineResult& result,
                          StagedFiles& staged);
// The viewer page of `--html` (app/cmd_view.cpp).
void check_html_view_available(const std::string& option);
void write_html_view(const std::string& path, const PointCloud& cloud, const PipelineResult& result,
                     const Report& report, StagedFiles& staged);

namespace {

struct DetectOptions {
  std::string input, output, report, labels, stages_dir, render, html, precision = "auto", format;
  bool stats = false, strict = false, quiet = false, force = false;
  std::uint64_t max_points = ReadOptions{}.max_points;
  ParamOptions params;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Each graph of the pipeline as a lines file, numbered in order, so a user can look at every
// step as in the paper's Figure 3: DIR/<output stem>_1_G_all.obj ... _6_G_smooth.obj.
void write_stage_graphs(const std::filesystem::path& dir, const PipelineResult& result,
                        const std::filesystem::path& output, OutputSet& outputs) {
  for (std::size_t i = 0; i < result.stages.size(); ++i) {
    const std::string name = output.stem().string() + "_" + std::to_string(i + 1) + "_" +
                             result.stages[i].name + output.extension().string();
    outputs.check_not_input(dir / name);
    write_curves(dir / name, to_curves(result.stages[i].graph(), result.origin), outputs.options());
  }
}

void write_stdout(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
    throw std::runtime_error("cannot write the lines to stdout");
}

void print_stats(const Report& report) {
  std::fprintf(stderr, "%-18s %9s %9s %9s\n", "stage", "vertices", "edges", "seconds");
  std::fprintf(stderr, "%-18s %9zu %9s %9.3f\n", "points", report.input_points, "-",
               report.timings.order + report.timings.neighbours + report.timings.rings + report.timings.normals +
                   report.timings.region_growing);
  for (const StageStats& s : report.stages)
    std::fprintf(stderr, "%-18s %9zu %9zu %9.3f\n", s.name.c_str(), s.vertices, s.edges, s.seconds);
  std::fprintf(stderr, "%-18s %9s %9s %9.3f\n", "total", "", "", report.timings.total);
}

void run(const DetectOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const Params params = o.params.resolve();
  // Refuse unusable outputs before the work, not after it.
  OutputSet outputs({o.input}, parse_precision(o.precision));
  // `-o -`: the lines as OBJ text on stdout, written once the run has succeeded; the summary
  // then goes to stderr, so stdout holds the lines only.
  const bool to_stdout = o.output == "-";
  if (!to_stdout) outputs.add_file(o.output, {".obj", ".ply", ".vtp"});
  if (!o.report.empty()) outputs.add_file(o.report, {".json"});
  if (!o.labels.empty()) outputs.add_file(o.labels, {".ply"});
  if (!o.stages_dir.empty()) outputs.add_folder(o.stages_dir);
  if (!o.render.empty()) outputs.add_file(o.render, {".png"});
  if (!o.html.empty()) outputs.add_file(o.html, {".html", ".htm"}), check_html_view_available("--html");

  Report report;
  report.input_file = o.input;
  ReadOptions read_options;
  read_options.strict = o.strict;
  read_options.max_points = o.max_points;
  read_options.format = o.format;
  ReadStats read_stats;
  auto t = std::chrono::steady_clock::now();
  const PointCloud cloud = read_points(o.input, read_options, &read_stats);
  report.timings.read = seconds_since(t);
  report.dropped_non_finite = read_stats.dropped_non_finite;
  if (read_stats.dropped_non_finite > 0)
    std::cerr << "sharplines: warning: " << o.input << ": dropped " << read_stats.dropped_non_finite
              << " points with NaN or infinite coordinates\n";
  check_enough_points(o.input, cloud);
  check_k(params, cloud.size());
  check_memory_or_force(o.input, cloud.size(), params,
                        {.labels = !o.labels.empty(), .render = !o.render.empty()},
                        o.force);

  PipelineResult result;
  {
    ProgressLine line(o.quiet);  // cleared before anything else is printed
    result = run_pipeline(cloud, params, report, line.callback());
  }

  t = std::chrono::steady_clock::now();
  if (!o.stages_dir.empty()) write_stage_graphs(o.stages_dir, result, to_stdout ? "lines.obj" : o.output, outputs);
  if (!o.labels.empty()) write_points_ply(o.labels, cloud, segmentation_attributes(result.labels), outputs.options());
  if (!o.render.empty()) write_pipeline_sheet(o.render, cloud, result, outputs.staged());
  if (!to_stdout) write_curves(o.output, result.curves, outputs.options());
  report.timings.write = seconds_since(t);
  report.timings.total = seconds_since(t0);
  if (!o.report.empty()) write_text_file(o.report, report.to_json() + "\n", &outputs.staged());
  if (!o.html.empty()) write_html_view(o.html, cloud, result, report, outputs.staged());
  const std::string stdout_text = to_stdout ? obj_text(result.curves) : std::string();
  outputs.commit();
  if (to_stdout) write_stdout(stdout_text);

  if (o.stats) print_stats(report);
  if (!o.quiet)
    std::fprintf(to_stdout ? stderr : stdout, "%s: %zu points -> %zu curves (%zu closed loops, %zu endpoints, %zu junctions), "
                "length %.6g, %.2f s\n",
                o.input.c_str(), report.input_points, report.lines.curves, report.lines.closed_loops,
                report.lines.endpoints, report.lines.junctions, report.lines.length, report.timings.total);
}

}  // namespace

void add_detect(CLI::App& app) {
  auto o = std::make_shared<DetectOptions>();
  CLI::App* cmd = app.add_subcommand("detect", "Find the closed sharp feature lines of a point cloud");
  cmd->add_option("input", o->input, "Point file (.ply .xyz .txt .csv .asc .pts .xyzn .xyzrgb .pcd .obj .las .off .stl; - = stdin with --format)")->required();
  cmd->add_option("--format", o->format, "Read the input as this format whatever its extension (ply, xyz, pcd, obj, ...)");
  cmd->add_option("-o,--output", o->output, "Lines file to write (.obj, .ply or .vtp; - = OBJ on stdout)")->required();
  cmd->add_option("--report", o->report, "Write a JSON report of the run");
  cmd->add_option("--labels", o->labels, "Write the segmented points (.ply: cluster, small, normal, colour)");
  cmd->add_option("--stages", o->stages_dir, "Write each graph of the pipeline as a lines file into this folder (created if missing)");
  cmd->add_option("--render", o->render, "Draw the pipeline's six panels (segmentation, G_all .. G_smooth) into this PNG");
  cmd->add_option("--html", o->html, "Write the interactive viewer page (.html: cloud, lines, stages, report; sharplines view)");
  cmd->add_option("--precision", o->precision, "PLY coordinates: auto (float unless it moves a point by 1e-6 of the extent), float or double")
      ->capture_default_str();
  cmd->add_flag("--stats", o->stats, "Print vertices, edges and seconds per stage on stderr (the paper's Table 2)");
  cmd->add_flag("--strict", o->strict, "Refuse NaN or infinite coordinates instead of dropping them");
  cmd->add_flag("-q,--quiet", o->quiet, "Print nothing on success");
  cmd->add_option("--max-points", o->max_points, "Refuse clouds with more points than this (README, Limits)")
      ->capture_default_str();
  add_force_option(cmd, o->force);
  add_param_options(cmd, o->params, ParamScope::detect);
  cmd->callback([o] { run(*o); });
}

}  // namespace sharplines::app
