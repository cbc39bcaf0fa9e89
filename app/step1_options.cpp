#include "step1_options.hpp"

namespace sharplines::app {

void add_step1_options(CLI::App* cmd, Params& params) {
  cmd->add_option("--k", params.k, "Nearest neighbours the Delaunay 1-ring is built from (paper: 20)")
      ->capture_default_str();
  cmd->add_option("--alpha", params.alpha_max_deg,
                  "Max angle, in degrees, between normals of adjacent points of one cluster (paper: 8)")
      ->capture_default_str();
  cmd->add_option("--threads", params.threads, "Worker threads (0: all cores); results do not depend on it")
      ->capture_default_str();
}

}  // namespace sharplines::app
