// The whole method in one call, for a program of one's own (the command line's `detect`
// without its files): points in, closed feature lines, per-point labels and the report out.
//
//   sharplines::PointCloud cloud = sharplines::read_points("part.ply");
//   sharplines::Detection d = sharplines::detect(cloud);       // the paper's defaults
//   for (const sharplines::Curve& c : d.curves.curves) ...     // d.curves.positions[c.vertices[i]]
//
// The stages are public too (normals.hpp, segmentation.hpp, cluster_graph.hpp, ...) for a
// user who wants one alone; pipeline.hpp chains them as this does.
#pragma once

#include "sharplines/params.hpp"
#include "sharplines/pipeline.hpp"
#include "sharplines/report.hpp"
#include "sharplines/types.hpp"

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sharplines {

// Told the stage and how far it is (progress.hpp: the same stages and counts), at the start
// and end of each stage and every few thousand points within the long ones, always on the
// thread that called detect. Returning false stops the run: detect throws Cancelled, soon
// (within one block of points), and leaves nothing behind.
using DetectProgress = std::function<bool(std::string_view stage, std::size_t done, std::size_t total)>;

// Thrown by detect when its progress callback returned false.
class Cancelled : public std::runtime_error {
 public:
  explicit Cancelled(std::string stage)
      : std::runtime_error("cancelled during " + stage), stage_(std::move(stage)) {}
  const std::string& stage() const { return stage_; }  // the stage the callback was told

 private:
  std::string stage_;
};

struct Detection {
  Curves curves;        // the feature lines, in the cloud's coordinates (sharp and border curves)
  PointLabels labels;   // per point of the cloud, in its order: normals, clusters, border, outliers
  Report report;        // what the run measured (`detect --report` writes it as JSON)
  GraphStages stages;   // the graphs of steps 2-7, G_all .. G_smooth (working coordinates: + origin)
  Vec3 origin = Vec3::Zero();
};

// Inputs:  cloud     the points (any order; repeated points are allowed, NaN and infinite
//                    coordinates are not: read_points drops them)
//          params    the method's parameters (params.hpp; default: the paper's)
//          progress  optional, see DetectProgress
//          name      what error messages call the input (a file name; "points" by default)
// Output:  the lines, the labels and the report; deterministic for a cloud and params,
//          whatever params.threads.
// Throws InputError for fewer than 4 points or a non-finite coordinate ("name: ..."), invalid
// params or a k above 1000 ("--k must be ...", as the command line says it): check_input.
// Throws Cancelled when progress returned false.
Detection detect(const PointCloud& cloud, const Params& params = {}, const DetectProgress& progress = {},
                 const std::string& name = "points");
// The same, of a cloud the caller no longer needs (detect(std::move(cloud))): its points are
// freed early (run_pipeline's rvalue overload, 24 bytes a point less at the peak) and it is
// left empty. Same result, bit for bit.
Detection detect(PointCloud&& cloud, const Params& params = {}, const DetectProgress& progress = {},
                 const std::string& name = "points");

// The checks detect makes before any work, as the command line makes them: at least 4
// points (a plane fit and a ring need 3 others), every coordinate finite, params valid, and
// the k in effect (min(k, points - 1)) at most 1000. Throws InputError (naming `name` when
// the points are at fault).
void check_input(const PointCloud& cloud, const Params& params, const std::string& name);

}  // namespace sharplines
