// `sharplines detect`: the whole method, from a point file to closed feature lines.
#include "cad_output.hpp"
#include "commands.hpp"
#include "progress_line.hpp"
#include "labels.hpp"
#include "memory_check.hpp"
#include "output_paths.hpp"
#include "param_options.hpp"

#include "sharplines/curves.hpp"
#include "sharplines/detect.hpp"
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
#include <utility>
#include <vector>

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
  // Batch mode (--out-dir DIR IN1 IN2 ...): every input, and the lines' format there.
  std::vector<std::string> inputs;
  std::string out_dir, lines_format = "obj";
  CLI::Option *report_option = nullptr, *labels_option = nullptr;
  bool stats = false, strict = false, quiet = false, force = false;
  std::uint64_t max_points = ReadOptions{}.max_points;
  ParamOptions params;
  FitOptions fit;  // -o .dxf/.step and --fit-report: the fitted CAD network (cad_output.hpp)
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Each graph of the pipeline as a lines file, numbered in order, so a user can look at every
// step as in the paper's Figure 3: DIR/<output stem>_1_G_all.obj ... _6_G_smooth.obj.
void write_stage_graphs(const std::filesystem::path& dir, const PipelineResult& result,
                        const std::filesystem::path& output, OutputSet& outputs) {
  for (std::size_t i = 0; i < result.stages.size(); ++i) {
    const std::string ext = is_cad_file(output) ? ".obj" : output.extension().string();  // graphs: lines files
    const std::string name = output.stem().string() + "_" + std::to_string(i + 1) + "_" + result.stages[i].name + ext;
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
  std::vector<std::filesystem::path> inputs(o.inputs.begin(), o.inputs.end());  // none an output
  if (inputs.empty()) inputs.push_back(o.input);
  OutputSet outputs(inputs, parse_precision(o.precision));
  // `-o -`: the lines as OBJ text on stdout, written once the run has succeeded; the summary
  // then goes to stderr, so stdout holds the lines only.
  const bool to_stdout = o.output == "-";
  if (!to_stdout) outputs.add_file(o.output, {".obj", ".ply", ".vtp", ".dxf", ".step", ".stp"});
  if (!o.fit.report.empty()) outputs.add_file(o.fit.report, {".json"});
  check_fit_outputs(o.output, o.fit);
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
  PointCloud cloud = read_points(o.input, read_options, &read_stats);
  report.timings.read = seconds_since(t);
  report.dropped_non_finite = read_stats.dropped_non_finite;
  if (read_stats.dropped_non_finite > 0)
    std::cerr << "sharplines: warning: " << o.input << ": dropped " << read_stats.dropped_non_finite
              << " points with NaN or infinite coordinates\n";
  check_input(cloud, params, o.input);
  warn_large_k(params, cloud.size());
  check_memory_or_force(o.input, cloud.size(), params,
                        {.labels = !o.labels.empty(), .render = !o.render.empty()},
                        o.force);

  PipelineResult result;
  {
    ProgressLine line(o.quiet);  // cleared before anything else is printed
    // The labels, the sheet and the viewer page draw the input points; without them the
    // pipeline takes the cloud and frees its doubles once it has its own copy (24 bytes a
    // point less at the run's peak; the cloud is empty afterwards).
    const bool cloud_needed = !o.labels.empty() || !o.render.empty() || !o.html.empty();
    result = cloud_needed ? run_pipeline(cloud, params, report, line.callback())
                          : run_pipeline(std::move(cloud), params, report, line.callback());
  }

  t = std::chrono::steady_clock::now();
  if (!o.stages_dir.empty()) write_stage_graphs(o.stages_dir, result, to_stdout ? "lines.obj" : o.output, outputs);
  if (!o.labels.empty()) {
    PointAttributes attributes = segmentation_attributes(result.labels);
    orient_normals(cloud, attributes);
    write_points_ply(o.labels, cloud, attributes, outputs.options());
  }
  if (!o.render.empty()) write_pipeline_sheet(o.render, cloud, result, outputs.staged());
  const bool fitting = is_cad_file(o.output) || !o.fit.report.empty();
  FitResult fit;
  if (fitting) {
    FitParams fp;
    fp.tolerance = detect_fit_tolerance(o.fit, result.curves, report.measure.s, report.measure.noise);
    if (fp.tolerance > 0) fit = fit_curves(result.curves, fp);
  }
  if (is_cad_file(o.output)) write_cad(o.output, fit, outputs);
  else if (!to_stdout) write_curves(o.output, result.curves, outputs.options());
  if (!o.fit.report.empty())
    write_text_file(o.fit.report, fit_report_json(fit, 2, report.measure.s) + "\n", &outputs.staged());
  report.timings.write = seconds_since(t);
  report.timings.total = seconds_since(t0);
  if (!o.report.empty())
    write_text_file(o.report, (fitting ? report_with_fit(report.to_json(), fit, report.measure.s) : report.to_json()) + "\n",
                    &outputs.staged());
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
  if (!o.quiet && fitting) std::fprintf(to_stdout ? stderr : stdout, "%s: %s\n", o.input.c_str(), fit_summary(fit).c_str());
}

// `detect IN -o OUT ...`: one input, as before batch mode existed.
void run_single(DetectOptions o) {
  if (o.inputs.size() != 1)
    throw InputError("", "several inputs need --out-dir DIR (each writes DIR/<input stem>_lines.<ext>)");
  if (o.output.empty()) throw InputError("", "-o/--output is required (or --out-dir DIR for several inputs)");
  if (o.report_option->count() > 0 && o.report.empty()) throw InputError("", "--report needs a file name (a flag only with --out-dir)");
  if (o.labels_option->count() > 0 && o.labels.empty()) throw InputError("", "--labels needs a file name (a flag only with --out-dir)");
  o.input = o.inputs.front();
  o.inputs.clear();
  run(o);
}

// `detect --out-dir DIR IN1 IN2 ...`: each input in turn, as `detect IN -o DIR/<stem>_lines.<ext>`
// (with --report: DIR/<stem>_report.json, with --labels: DIR/<stem>_labels.ply); a failing
// input is reported and the others still run; the exit is non-zero when any failed.
void run_batch(const DetectOptions& b) {
  const auto refuse = [](const std::string& what, bool given) {
    if (given) throw InputError("", what + " is not available with --out-dir (batch mode)");
  };
  refuse("-o/--output", !b.output.empty());
  refuse("--stages", !b.stages_dir.empty());
  refuse("--render", !b.render.empty());
  refuse("--html", !b.html.empty());
  if (!b.report.empty() || !b.labels.empty())
    throw InputError(b.report.empty() ? b.labels : b.report,
                     "with --out-dir, --report and --labels are flags (they write DIR/<stem>_report.json and "
                     "DIR/<stem>_labels.ply); give them after the inputs or before another option");
  if (b.lines_format != "obj" && b.lines_format != "ply" && b.lines_format != "vtp")
    throw InputError("", "unknown --lines-format '" + b.lines_format + "' (expected obj, ply or vtp)");
  namespace fs = std::filesystem;
  // Refuse before any work: stdin, and two inputs whose outputs would share a name.
  for (std::size_t i = 0; i < b.inputs.size(); ++i) {
    if (b.inputs[i] == "-") throw InputError("-", "stdin cannot be one input of a batch (--out-dir)");
    for (std::size_t j = 0; j < i; ++j)
      if (fs::path(b.inputs[i]).stem() == fs::path(b.inputs[j]).stem())
        throw InputError(b.inputs[i], "has the stem '" + fs::path(b.inputs[i]).stem().string() + "' of " +
                                          b.inputs[j] + ": their outputs in " + b.out_dir + " would collide");
  }
  OutputSet folder({}, Precision::automatic);
  folder.add_folder(b.out_dir);
  std::vector<std::string> failed;
  bool internal = false;
  for (const std::string& in : b.inputs) {
    DetectOptions o = b;
    o.input = in;
    const std::string stem = fs::path(in).stem().string();
    o.output = (fs::path(b.out_dir) / (stem + "_lines." + b.lines_format)).string();
    if (b.report_option->count() > 0) o.report = (fs::path(b.out_dir) / (stem + "_report.json")).string();
    if (b.labels_option->count() > 0) o.labels = (fs::path(b.out_dir) / (stem + "_labels.ply")).string();
    try {
      run(o);
    } catch (const InputError& e) {
      std::cerr << "sharplines: error: " << printable(e.what()) << "\n";
      failed.push_back(in);
    } catch (const std::exception& e) {
      std::cerr << "sharplines: internal error: " << printable(in) << ": " << printable(e.what()) << "\n";
      failed.push_back(in);
      internal = true;
    }
  }
  if (failed.size() < b.inputs.size()) folder.commit();  // keep the folder: something is in it
  if (failed.empty()) return;
  std::string names;
  for (const std::string& f : failed) names += (names.empty() ? "" : ", ") + f;
  const std::string message = std::to_string(failed.size()) + " of " + std::to_string(b.inputs.size()) +
                              " inputs failed (" + names + "); the others were written";
  if (internal) throw std::runtime_error(message);
  throw InputError("", message);
}

}  // namespace

void add_detect(CLI::App& app) {
  auto o = std::make_shared<DetectOptions>();
  CLI::App* cmd = app.add_subcommand("detect", "Find the closed sharp feature lines of a point cloud");
  cmd->add_option("input", o->inputs, "Point file (.ply .xyz .txt .csv .asc .pts .xyzn .xyzrgb .pcd .obj .las .off .stl; - = stdin with --format); several with --out-dir")->required();
  cmd->add_option("--format", o->format, "Read the input as this format whatever its extension (ply, xyz, pcd, obj, ...)");
  cmd->add_option("-o,--output", o->output, "Lines file to write (.obj, .ply or .vtp; - = OBJ on stdout), or the lines fitted as CAD curves (.dxf, .step); required unless --out-dir");
  cmd->add_option("--out-dir", o->out_dir, "Batch: every input IN writes DIR/<IN stem>_lines.<ext> (created if missing; --report, --labels become flags)");
  cmd->add_option("--lines-format", o->lines_format, "Batch: the lines' format in --out-dir (obj, ply or vtp)")->capture_default_str();
  o->report_option = cmd->add_option("--report", o->report, "Write a JSON report of the run (with --out-dir: a flag, DIR/<stem>_report.json)")->expected(0, 1);
  o->labels_option = cmd->add_option("--labels", o->labels, "Write the segmented points (.ply: cluster, small, normal, colour; with --out-dir: a flag, DIR/<stem>_labels.ply)")->expected(0, 1);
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
  add_fit_options(cmd, o->fit);
  cmd->callback([o] { o->out_dir.empty() ? run_single(*o) : run_batch(*o); });
}

}  // namespace sharplines::app
