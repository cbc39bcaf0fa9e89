// The whole method (the paper's Algorithm 1), chaining the stages of src/pipeline/, and the
// products that pass between them. docs/ARCHITECTURE.md draws the chain.
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/params.hpp"
#include "sharplines/progress.hpp"
#include "sharplines/report.hpp"
#include "sharplines/types.hpp"

#include <cstdint>
#include <deque>
#include <string>
#include <variant>
#include <vector>

namespace sharplines {

// Step 1's products, indexed by point of the WorkingPoints step 1 ran on, in their order (the
// pipeline gives it the points in Morton order; run_step1 accepts any order).
struct Step1Result {
  Adjacency rings;                      // Delaunay 1-ring of each point
  Adjacency adjacency;                  // symmetrised rings (p ~ q when either has the other)
  std::vector<Eigen::Vector3f> normals; // unit, unoriented
  std::vector<float> variation;         // local normal variation (seed order of the growth)
  Clustering clustering;
  // Per point: the lowest index of a point with the same coordinates (its own index for
  // most). Empty when no point is repeated. Copies share their first's ring, normal and
  // cluster; the graph stages count each position once.
  std::vector<std::uint32_t> first_copy;
  struct Timings {  // seconds, of the fused pass's parts and of the growth
    double neighbours = 0, rings = 0, normals = 0, region_growing = 0;
  } timings;
};

// Step 1: neighbours, rings, normals, region growing.
// `progress` (optional) hears "step 1" as the fused pass goes and "region growing".
// Throws InputError when params are invalid.
Step1Result run_step1(const WorkingPoints& points, const Params& params, const Progress& progress = {});

// What a run gives back per point of the input cloud, in the order of the cloud (the
// pipeline's own Morton order is undone): step 1's normals and clusters (as the lines used
// them: refitted and regrown on noisy clouds), and the flags of the stages after it.
struct PointLabels {
  std::vector<Eigen::Vector3f> normals;  // unit, unoriented
  std::vector<float> variation;
  Clustering clustering;
  std::vector<std::uint8_t> border;      // 1 for border points (detect with border.enabled; else empty)
  std::vector<std::uint32_t> first_copy; // as in Step1Result, in input indices; empty when none
  std::vector<std::uint8_t> outlier;     // 1 for outliers (outliers.hpp); empty when none
};

// Step 1 and its adaptation to noise (noise.hpp), as `sharplines segment` runs them: on the
// points in Morton order, like run_pipeline (so the clusters are the ones detect grows).
// Fills report (input, parameters, segmentation, measure, the step-1 timings).
PointLabels run_segmentation(const PointCloud& cloud, const Params& params, Report& report,
                             const Progress& progress = {});

// The graphs of steps 2-7 in the order they were made (G_all .. G_smooth), each with its
// name: cluster graphs, then line graphs. A deque: a reference to a stage stays valid while
// later ones are added.
class GraphStages {
 public:
  struct Stage {
    std::string name;
    std::variant<ClusterGraph, LineGraph> made;
    // Either kind, read as vertices and edges.
    const ClusterGraph& graph() const {
      return std::visit([](const auto& g) -> const ClusterGraph& { return g; }, made);
    }
  };
  // Appends a stage; returns the graph as stored, of the type it was made as.
  template <class Graph>
  const Graph& add(std::string name, Graph graph) {
    return std::get<Graph>(list_.emplace_back(Stage{std::move(name), std::move(graph)}).made);
  }
  std::size_t size() const { return list_.size(); }
  bool empty() const { return list_.empty(); }
  const Stage& operator[](std::size_t i) const { return list_[i]; }
  const Stage& back() const { return list_.back(); }
  auto begin() const { return list_.begin(); }
  auto end() const { return list_.end(); }

 private:
  std::deque<Stage> list_;
};

struct PipelineResult {
  PointLabels labels;           // per input point
  GraphStages stages;           // G_all .. G_smooth (positions in working coordinates)
  Curves curves;                // final lines, in input coordinates
  Vec3 origin = Vec3::Zero();   // input position of working coordinate 0
};

// Steps 1-7. Fills report (input, parameters as resolved, segmentation, measure, stages,
// timings, lines). `progress` (optional): see progress.hpp.
// Throws InputError when params are invalid.
PipelineResult run_pipeline(const PointCloud& cloud, const Params& params, Report& report,
                            const Progress& progress = {});
// The same run of a cloud the caller no longer needs (std::move(cloud)): its points are freed
// once the pipeline has its own (float, Morton-ordered) copy, 24 bytes a point less at the
// run's peak; the cloud is left empty. Same result, bit for bit, as the call above.
PipelineResult run_pipeline(PointCloud&& cloud, const Params& params, Report& report,
                            const Progress& progress = {});

}  // namespace sharplines
