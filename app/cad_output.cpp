// CAD outputs of detect and fit (cad_output.hpp).
#include "cad_output.hpp"

#include "sharplines/cad_io.hpp"
#include "sharplines/error.hpp"
#ifdef SHARPLINES_HAVE_STEP
#include "sharplines/step.hpp"

#include <dlfcn.h>
#endif

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace sharplines::app {

namespace {

std::string lower_ext(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

bool is_step(const std::filesystem::path& p) {
  const std::string e = lower_ext(p);
  return e == ".step" || e == ".stp";
}

#ifdef SHARPLINES_HAVE_STEP
using StepText = void (*)(const FitResult*, const char*, std::string*);

// The STEP plugin (libsharplines_step.so beside the tool, else on the library path), loaded
// once, when first needed; throws InputError naming `target` when it cannot be loaded.
StepText step_plugin(const std::filesystem::path& target) {
  static StepText fn = nullptr;
  if (fn) return fn;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  void* lib = ec ? nullptr : ::dlopen((self.parent_path() / "libsharplines_step.so").c_str(), RTLD_NOW | RTLD_LOCAL);
  const char* first = lib ? nullptr : ::dlerror();
  const std::string beside = first ? first : "";  // the reason the plugin beside the tool failed
  if (!lib) lib = ::dlopen("libsharplines_step.so", RTLD_NOW | RTLD_LOCAL);
  if (!lib)
    throw InputError(target.string(), "STEP output needs OpenCASCADE: cannot load libsharplines_step.so (" +
                                          (beside.empty() ? std::string(::dlerror()) : beside) + ")");
  fn = reinterpret_cast<StepText>(::dlsym(lib, "sharplines_step_text"));
  if (!fn) throw InputError(target.string(), "STEP output: libsharplines_step.so lacks sharplines_step_text");
  return fn;
}
#endif

}  // namespace

void add_fit_options(CLI::App* cmd, FitOptions& o) {
  cmd->add_option("--fit-tolerance", o.tolerance,
                  "Largest distance of a fitted line, arc or spline from the polyline, in the lines' unit "
                  "(default: 3 s + 2 noise; README, CAD exchange)");
  cmd->add_option("--fit-report", o.report, "Write the fitted primitives as JSON (types, deviations, parameters)");
}

bool is_cad_file(const std::filesystem::path& path) { return lower_ext(path) == ".dxf" || is_step(path); }

void check_fit_outputs(const std::filesystem::path& output, const FitOptions& o) {
  if (!(o.tolerance >= 0) || !std::isfinite(o.tolerance))
    throw InputError("--fit-tolerance", "must be a length >= 0 (0: the default)");
#ifndef SHARPLINES_HAVE_STEP
  if (is_step(output))
    throw InputError(output.string(), "STEP output needs OpenCASCADE, which this sharplines was built without "
                                      "(install libocct-data-exchange-dev and rebuild; or write .dxf)");
#else
  if (is_step(output)) step_plugin(output);  // before the work: a missing plugin fails fast
#endif
}

void write_cad(const std::filesystem::path& path, const FitResult& result, OutputSet& outputs) {
  if (!is_step(path)) return write_dxf(path, result, outputs.options());
#ifdef SHARPLINES_HAVE_STEP
  std::string text;
  step_plugin(path)(&result, path.string().c_str(), &text);
  outputs.staged().write(path, text);
#else
  throw InputError(path.string(), "STEP output needs OpenCASCADE");
#endif
}

std::string report_with_fit(const std::string& report_json, const FitResult& result, double spacing) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(report_json);  // the report's key order kept
  j["fit"] = nlohmann::ordered_json::parse(fit_report_json(result, 2, spacing));
  return j.dump(2);
}

double detect_fit_tolerance(const FitOptions& o, const Curves& curves, double s, double noise) {
  return o.tolerance > 0 ? o.tolerance : fit_tolerance(curves, s, noise);
}

std::string fit_summary(const FitResult& r) {
  double max_dev = 0.0;
  for (const FittedCurve& c : r.curves) max_dev = std::max(max_dev, c.max_deviation);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "fit: %zu curves -> %zu primitives (%zu lines, %zu arcs, %zu circles, %zu splines), %zu points, "
                "tolerance %.4g, max deviation %.4g",
                r.curves.size(), r.primitive_count(), r.primitive_count(PrimitiveKind::line),
                r.primitive_count(PrimitiveKind::arc), r.primitive_count(PrimitiveKind::circle),
                r.primitive_count(PrimitiveKind::spline), r.points.size(), r.tolerance, max_dev);
  return buf;
}

}  // namespace sharplines::app
