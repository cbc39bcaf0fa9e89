// The fitted CAD network as an output of detect and fit (issue 24): which extensions are CAD
// files, the check made before the work, the writers, the summary line.
#pragma once

#include "output_paths.hpp"

#include "sharplines/fit.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

namespace sharplines::app {

struct FitOptions {
  double tolerance = 0.0;  // --fit-tolerance; 0: the default rule (fit_tolerance)
  std::string report;      // --fit-report FILE.json
};

void add_fit_options(CLI::App* cmd, FitOptions& o);

// .dxf, .step or .stp.
bool is_cad_file(const std::filesystem::path& path);
// Throws InputError for a .step / .stp target when this build has no OpenCASCADE, and for a
// negative or non-finite --fit-tolerance.
void check_fit_outputs(const std::filesystem::path& output, const FitOptions& o);
// Writes DXF or STEP (staged in `outputs`).
void write_cad(const std::filesystem::path& path, const FitResult& result, OutputSet& outputs);
// detect's report JSON with the fit added under "fit" (what --fit-report holds).
std::string report_with_fit(const std::string& report_json, const FitResult& result, double spacing);
// The tolerance detect fits with: --fit-tolerance, else 3 s + 2 noise from the measure.
double detect_fit_tolerance(const FitOptions& o, const Curves& curves, double s, double noise);
// "fit: 12 primitives (12 lines, ...), tolerance T, max deviation D" for stdout.
std::string fit_summary(const FitResult& result);

}  // namespace sharplines::app
