#include "step1_options.hpp"

#include "sharplines/error.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

namespace sharplines::app {

void add_step1_options(CLI::App* cmd, Params& params) {
  cmd->add_option("--k", params.k, "Nearest neighbours the Delaunay 1-ring is built from (paper: 20)")
      ->capture_default_str();
  cmd->add_option_function<double>(
         "--alpha", [&params](double a) { params.alpha_max_deg = a; params.alpha_auto = false; },
         "Max angle, in degrees, between normals of adjacent points of one cluster (default 8, the paper's; "
         "on noisy clouds derived from the normal noise, at most 8; given, used as is)");
  cmd->add_option("--noise-threshold", params.noise_threshold,
                  "Noise, in units of the median Delaunay edge less noise (report measure.edge_spacing, about 2.2 s; "
                  "0.05 is about 0.11 s), above which normals are refitted and filtered (negative: never)")
      ->capture_default_str();
  cmd->add_option("--normal-support", params.normal_support, "Rings of the wider normal fit on noisy clouds")
      ->capture_default_str();
  cmd->add_option("--normal-iterations", params.normal_iterations, "Bilateral normal passes on noisy clouds")
      ->capture_default_str();
  cmd->add_option("--normal-shift", params.normal_shift,
                  "Rings searched for a shifted normal fit on noisy clouds (-1: automatic, 0: none)")
      ->capture_default_str();
  cmd->add_option("--threads", params.threads, "Worker threads (0: all cores); results do not depend on it")
      ->capture_default_str();
}

void check_k(const Params& params, std::size_t points) {
  constexpr std::size_t warn_above = 100, refuse_above = 1000;
  const std::size_t k = std::min(static_cast<std::size_t>(std::max(params.k, 0)), points > 0 ? points - 1 : 0);
  const std::string why = "the Delaunay 1-ring needs about 20 neighbours (the paper's k), and time grows faster "
                          "than k (15k points: 0.6 s at k = 20, 34 s at 640)";
  if (k > refuse_above)
    throw InputError("", "--k must be at most " + std::to_string(refuse_above) + " (got " + std::to_string(params.k) +
                             "): " + why);
  if (k > warn_above)
    std::fprintf(stderr, "sharplines: warning: --k %d is far beyond what the method needs: %s\n", params.k, why.c_str());
}

}  // namespace sharplines::app
