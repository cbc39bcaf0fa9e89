// `sharplines fit`: lines already found, fitted with lines, arcs, circles and splines and
// written as DXF or STEP (or drawn back as polylines: .obj .ply .vtp).
#include "cad_output.hpp"
#include "commands.hpp"
#include "output_paths.hpp"

#include "sharplines/error.hpp"
#include "sharplines/fit.hpp"
#include "sharplines/io.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace sharplines::app {

namespace {

struct Options {
  std::string input, output;
  FitOptions fit;
  bool quiet = false;
};

void run(const Options& o) {
  OutputSet outputs({o.input});
  outputs.add_file(o.output, {".dxf", ".step", ".stp", ".obj", ".ply", ".vtp"});
  if (!o.fit.report.empty()) outputs.add_file(o.fit.report, {".json"});
  check_fit_outputs(o.output, o.fit);
  const Curves curves = read_curves(o.input);
  if (curves.curves.empty()) throw InputError(o.input, "has no lines to fit");
  FitParams params;
  params.tolerance = o.fit.tolerance > 0 ? o.fit.tolerance : fit_tolerance(curves);
  if (!(params.tolerance > 0)) throw InputError(o.input, "its lines have no length to fit");
  const FitResult fit = fit_curves(curves, params);
  if (is_cad_file(o.output)) write_cad(o.output, fit, outputs);
  else write_curves(o.output, sample_fit(fit, params.tolerance, curves.spacing), outputs.options());
  if (!o.fit.report.empty()) write_text_file(o.fit.report, fit_report_json(fit, 2, curves.spacing) + "\n", &outputs.staged());
  outputs.commit();
  if (!o.quiet) std::printf("%s: %s\n", o.input.c_str(), fit_summary(fit).c_str());
}

}  // namespace

void add_fit(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("fit", "Fit lines, arcs, circles and splines to feature lines; write DXF or STEP");
  cmd->add_option("input", o->input, "Lines file (.obj .ply)")->required();
  cmd->add_option("-o,--output", o->output,
                  "CAD file (.dxf, .step), or the fitted curves drawn as polylines (.obj .ply .vtp)")->required();
  add_fit_options(cmd, o->fit);
  cmd->add_flag("-q,--quiet", o->quiet, "Print nothing on success");
  cmd->callback([o] { run(*o); });
}

}  // namespace sharplines::app
