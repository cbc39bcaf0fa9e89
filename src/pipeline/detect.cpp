#include "sharplines/detect.hpp"

#include "sharplines/error.hpp"

#include <algorithm>
#include <utility>

namespace sharplines {

void check_input(const PointCloud& cloud, const Params& params, const std::string& name) {
  constexpr std::size_t minimum = 4;  // a plane fit and a ring need at least 3 other points
  if (cloud.size() < minimum)
    throw InputError(name, "has " + std::to_string(cloud.size()) + " usable points; the method needs at least " +
                               std::to_string(minimum));
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (!cloud.points[i].allFinite())
      throw InputError(name, "point " + std::to_string(i) + " has a non-finite coordinate (NaN or infinite)");
  params.validate();  // its message names the option, not the input
  // Time grows faster than k and the ring needs about 20 (app/param_options.hpp, check_k).
  constexpr std::size_t refuse_above = 1000;
  const std::size_t k = std::min(static_cast<std::size_t>(std::max(params.step1.k, 0)), cloud.size() - 1);
  if (k > refuse_above)
    throw InputError("", "--k must be at most " + std::to_string(refuse_above) + " (got " +
                             std::to_string(params.step1.k) +
                             "): the Delaunay 1-ring needs about 20 neighbours (the paper's k), and time grows "
                             "faster than k (15k points: 0.6 s at k = 20, 34 s at 640)");
}

namespace {

// detect of a cloud run_pipeline reads (`owned` null) or takes (`owned`: the cloud itself).
Detection detect_cloud(const PointCloud& cloud, PointCloud* owned, const Params& params, const DetectProgress& progress,
                       const std::string& name) {
  check_input(cloud, params, name);
  Detection d;
  d.report.input_file = name;
  // The stages hear a Progress (void); a false from the user's callback becomes Cancelled,
  // thrown from within the stage that called it. The one call inside a parallel region
  // (step 1's, on thread 0) runs in a ParallelError guard, which carries it out.
  Progress relay;
  if (progress)
    relay = [&progress](std::string_view stage, std::size_t done, std::size_t total) {
      if (!progress(stage, done, total)) throw Cancelled(std::string(stage));
    };
  PipelineResult r = owned ? run_pipeline(std::move(*owned), params, d.report, relay)
                           : run_pipeline(cloud, params, d.report, relay);
  d.curves = std::move(r.curves);
  d.labels = std::move(r.labels);
  d.stages = std::move(r.stages);
  d.origin = r.origin;
  return d;
}

}  // namespace

Detection detect(const PointCloud& cloud, const Params& params, const DetectProgress& progress,
                 const std::string& name) {
  return detect_cloud(cloud, nullptr, params, progress, name);
}

Detection detect(PointCloud&& cloud, const Params& params, const DetectProgress& progress, const std::string& name) {
  return detect_cloud(cloud, &cloud, params, progress, name);
}

}  // namespace sharplines
