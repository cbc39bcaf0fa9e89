// The whole method (the paper's Algorithm 1), chaining the stages of src/pipeline/.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/params.hpp"
#include "sharplines/progress.hpp"
#include "sharplines/report.hpp"
#include "sharplines/types.hpp"

#include <cstdint>
#include <vector>

namespace sharplines {

// Step 1's products, all indexed by point of the WorkingPoints they came from.
struct Step1Result {
  Adjacency rings;                      // Delaunay 1-ring of each point
  Adjacency adjacency;                  // symmetrised rings (p ~ q when either has the other)
  std::vector<Eigen::Vector3f> normals; // unit, unoriented
  std::vector<float> variation;         // local normal variation (seed order of the growth)
  Clustering clustering;
  std::vector<std::uint8_t> border;     // 1 for border points (run_pipeline with params.border; else empty)
  // Per point: the lowest index of a point with the same coordinates (its own index for
  // most). Empty when no point is repeated. Copies share their first's ring, normal and
  // cluster; the graph stages count each position once.
  std::vector<std::uint32_t> first_copy;
  // Per point: 1 for an outlier (outliers.hpp), left out of steps 2-7 (run_pipeline; empty
  // when there is none or the rule is off).
  std::vector<std::uint8_t> outlier;
};

// Step 1: neighbours, rings, normals, region growing. Fills report.segmentation and the
// step-1 timings (neighbours, rings, normals, region_growing).
// `progress` (optional) hears "step 1" as the fused pass goes and "region growing".
Step1Result run_step1(const WorkingPoints& points, const Params& params, Report& report,
                      const Progress& progress = {});

// Step 1 and its adaptation to noise (noise.hpp), as `sharplines segment` runs them: on the
// points in Morton order, like run_pipeline (so the clusters are the ones detect grows).
// The per-point results come back in input order; rings and adjacency are empty (see
// PipelineResult), report.segmentation holds the counts and ring size.
Step1Result run_segmentation(const PointCloud& cloud, const Params& params, Report& report,
                             const Progress& progress = {});

struct PipelineResult {
  // Per input point (normals, variation, clustering, border, first_copy, outlier). The
  // pipeline runs on the points in its own (Morton) order; its rings and adjacency stay in
  // that order and are not returned (empty here): run_step1 gives them in input order.
  Step1Result step1;
  std::vector<ClusterGraph> stages;  // G_all .. G_smooth, in order (positions re-centred)
  Curves curves;                     // final lines, in input coordinates
  Vec3 origin = Vec3::Zero();        // input position of working coordinate 0
};

// Steps 1-7. Fills report (stages, timings.graph, lines, resolved parameters).
// `progress` (optional): see progress.hpp.
PipelineResult run_pipeline(const PointCloud& cloud, const Params& params, Report& report,
                            const Progress& progress = {});

}  // namespace sharplines
