// The method's parameters on the command line: one option per entry of param_table.hpp (the
// same list the report and --config use), for the commands that run the method (segment:
// step 1 and the noise stage; detect: all), and --config FILE.json.
#pragma once

#include "sharplines/param_table.hpp"
#include "sharplines/params.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <utility>
#include <vector>

namespace sharplines::app {

struct ParamOptions {
  Params given;         // what the options wrote (defaults where not given)
  std::string config;   // --config FILE.json
  std::vector<std::pair<std::string, CLI::Option*>> options;  // key -> its option

  // The parameters of the run: --config's (a report of an earlier run, or an object of
  // parameters; param_table.hpp) over the defaults, then every option given on the command
  // line over those. Validated. Throws InputError naming the file or the option.
  Params resolve() const;
};

// Adds the options of every parameter of `scope` (ParamScope::detect: all of them) and --config.
void add_param_options(CLI::App* cmd, ParamOptions& options, ParamScope scope);

// --k far beyond what the method needs: the Delaunay 1-ring of a point takes its ~6 (up to
// ~12) nearest neighbours in the tangent plane, which the paper's k = 20 covers, and time
// grows faster than k (measured, 15k-point cube, one thread: 0.59 s at k = 20, 1.9 s at 80,
// 4.5 s at 160, 10 s at 320, 34 s at 640; F1 = 1.0 at every k). With the k in effect,
// min(k, points - 1): above 100 a warning on stderr (above 1000, detect.hpp's check_input
// refuses it).
void warn_large_k(const Params& params, std::size_t points);

}  // namespace sharplines::app
