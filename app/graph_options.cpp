#include "graph_options.hpp"

#include "sharplines/error.hpp"

namespace sharplines::app {

void add_graph_options(CLI::App* cmd, Params& params, std::string& smooth) {
  cmd->add_option("--min-part", params.min_part,
                  "Parts of the cloud with fewer points are outliers, left out of the lines (0: keep all)")
      ->capture_default_str();
  cmd->add_option("--dmax", params.d_max, "Branch depth below which side branches are pruned (step 5)")
      ->capture_default_str();
  cmd->add_option("--n", params.n, "Vertices searched around an endpoint when closing (0: automatic)")
      ->capture_default_str();
  cmd->add_option("--d", params.d, "Min path length, in edges, between vertices that get joined (0: automatic)")
      ->capture_default_str();
  CLI::Option* smooth_option =
      cmd->add_option("--smooth", smooth, "Line smoothing: none, taubin, or snap (onto the fitted faces' intersection)")
          ->capture_default_str();
  cmd->add_flag_callback("--snap", [&smooth] { smooth = "snap"; },
                         "Snap line vertices onto the intersection of the fitted faces: --smooth snap, the default")
      ->excludes(smooth_option);
  cmd->add_option("--smooth-iterations", params.smooth_iterations, "Taubin iterations")->capture_default_str();
  cmd->add_option("--border-angle", params.border_angle_deg,
                  "Largest angular gap (degrees) between a point's projected neighbours above which it is on the border")
      ->capture_default_str();
  cmd->add_flag_callback("--no-border", [&params] { params.border = false; },
                         "Do not extract the border of open scans (nor join sharp lines to it)");
}

SmoothMethod parse_smooth_method(const std::string& word) {
  if (word == "none") return SmoothMethod::none;
  if (word == "taubin") return SmoothMethod::taubin;
  if (word == "snap") return SmoothMethod::snap;
  throw InputError("", "--smooth must be none, taubin or snap (got '" + word + "')");
}

}  // namespace sharplines::app
