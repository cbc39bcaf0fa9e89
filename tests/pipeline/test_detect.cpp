// detect(): the whole method in one call (detect.hpp), its checks, its progress and its
// cancellation.
#include "sharplines/detect.hpp"

#include "sharplines/error.hpp"
#include "sharplines/synth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace {

using sharplines::Detection;
using sharplines::InputError;
using sharplines::Params;
using sharplines::PointCloud;

PointCloud cube_cloud() { return sharplines::generate_shape("cube", {.points = 6000}).cloud; }

std::string input_error(const PointCloud& cloud, const Params& params = {}) {
  try {
    sharplines::detect(cloud, params, {}, "mine.xyz");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Detect, CubeGivesTwelveCurvesOnFiveCyclesWithLabelsPerPoint) {
  const PointCloud cloud = cube_cloud();
  const Detection d = sharplines::detect(cloud);
  EXPECT_EQ(d.curves.curves.size(), 12u);
  EXPECT_EQ(d.report.lines.cycles, 5u);
  EXPECT_EQ(d.report.lines.junctions, 8u);
  EXPECT_EQ(d.report.lines.endpoints, 0u);
  EXPECT_EQ(d.labels.normals.size(), cloud.size());
  EXPECT_EQ(d.labels.clustering.label.size(), cloud.size());
  EXPECT_EQ(d.report.input_points, cloud.size());
  EXPECT_EQ(d.report.input_file, "points");
  ASSERT_FALSE(d.stages.empty());
  EXPECT_EQ(d.stages.back().name, "G_smooth");
}

TEST(Detect, GivesWhatRunPipelineGives) {
  const PointCloud cloud = cube_cloud();
  sharplines::Report report;
  const sharplines::PipelineResult r = sharplines::run_pipeline(cloud, {}, report);
  const Detection d = sharplines::detect(cloud);
  ASSERT_EQ(d.curves.positions.size(), r.curves.positions.size());
  for (std::size_t i = 0; i < r.curves.positions.size(); ++i) EXPECT_EQ(d.curves.positions[i], r.curves.positions[i]);
  EXPECT_EQ(d.labels.clustering.label, r.labels.clustering.label);
}

// The lines, the per-point labels and the report's counts of two runs, bit for bit.
void expect_same_run(const sharplines::Curves& a_curves, const sharplines::PointLabels& a,
                     const sharplines::Report& a_report, const sharplines::Curves& b_curves,
                     const sharplines::PointLabels& b, const sharplines::Report& b_report) {
  EXPECT_EQ(a_curves.positions, b_curves.positions);
  ASSERT_EQ(a_curves.curves.size(), b_curves.curves.size());
  for (std::size_t i = 0; i < a_curves.curves.size(); ++i) {
    EXPECT_EQ(a_curves.curves[i].vertices, b_curves.curves[i].vertices);
    EXPECT_EQ(a_curves.curves[i].closed, b_curves.curves[i].closed);
  }
  EXPECT_EQ(a_curves.side_normal_a, b_curves.side_normal_a);
  EXPECT_EQ(a_curves.side_normal_b, b_curves.side_normal_b);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.variation, b.variation);
  EXPECT_EQ(a.clustering.label, b.clustering.label);
  EXPECT_EQ(a.clustering.size, b.clustering.size);
  EXPECT_EQ(a.border, b.border);
  EXPECT_EQ(a.first_copy, b.first_copy);
  EXPECT_EQ(a.outlier, b.outlier);
  EXPECT_EQ(a_report.input_points, b_report.input_points);
  EXPECT_EQ(a_report.duplicates, b_report.duplicates);
  EXPECT_EQ(a_report.outliers, b_report.outliers);
  EXPECT_EQ(a_report.measure.filtered, b_report.measure.filtered);
  EXPECT_EQ(a_report.lines.length, b_report.lines.length);
}

// Clean, with a repeated point and a stray one (the restricted path: subset.hpp), and noisy.
std::vector<PointCloud> clouds_of_every_path() {
  PointCloud repeated = cube_cloud();
  repeated.points.push_back(repeated.points[17]);
  repeated.points.push_back(sharplines::Vec3(3.0, 3.0, 3.0));
  return {cube_cloud(), repeated, sharplines::generate_shape("cube", {.points = 6000, .noise = 0.3}).cloud};
}

// The rvalue overloads free the cloud early (pipeline.hpp); nothing else may change.
TEST(Detect, MovedCloudGivesWhatTheCloudGivesAndIsLeftEmpty) {
  for (const PointCloud& cloud : clouds_of_every_path()) {
    sharplines::Report kept_report, moved_report;
    const sharplines::PipelineResult kept = sharplines::run_pipeline(cloud, {}, kept_report);
    PointCloud copy = cloud;
    const sharplines::PipelineResult moved = sharplines::run_pipeline(std::move(copy), {}, moved_report);
    EXPECT_TRUE(copy.empty());
    expect_same_run(kept.curves, kept.labels, kept_report, moved.curves, moved.labels, moved_report);
    EXPECT_EQ(moved_report.input_points, cloud.size());
    EXPECT_EQ(moved.labels.normals.size(), cloud.size());

    const Detection d = sharplines::detect(cloud);
    copy = cloud;
    const Detection m = sharplines::detect(std::move(copy));
    EXPECT_TRUE(copy.empty());
    expect_same_run(d.curves, d.labels, d.report, m.curves, m.labels, m.report);
  }
  EXPECT_EQ(sharplines::detect(PointCloud(clouds_of_every_path()[1])).report.outliers, 1u);  // the path is taken
}

TEST(Detect, RefusesTooFewPointsNonFiniteOnesAndBadParamsNamingTheInput) {
  PointCloud three;
  three.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_EQ(input_error(three), "mine.xyz: has 3 usable points; the method needs at least 4");
  PointCloud cloud = cube_cloud();
  cloud.points[17].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(input_error(cloud), "mine.xyz: point 17 has a non-finite coordinate (NaN or infinite)");
  Params p;
  p.prune.d_max = 0;
  EXPECT_EQ(input_error(cube_cloud(), p), "--dmax must be at least 1 (got 0)");
  p = {};
  p.step1.k = 2000;
  EXPECT_NE(input_error(cube_cloud(), p).find("--k must be at most 1000 (got 2000)"), std::string::npos);
}

TEST(Detect, ProgressHearsEveryStageOnTheCallingThread) {
  std::vector<std::string> stages;
  std::size_t calls = 0, elsewhere = 0;
  const std::thread::id caller = std::this_thread::get_id();
  sharplines::detect(cube_cloud(), {}, [&](std::string_view stage, std::size_t, std::size_t) {
    ++calls;
    if (std::this_thread::get_id() != caller) ++elsewhere;
    if (stages.empty() || stages.back() != stage) stages.emplace_back(stage);
    return true;
  });
  EXPECT_GT(calls, 10u);
  EXPECT_EQ(elsewhere, 0u);
  ASSERT_FALSE(stages.empty());
  EXPECT_EQ(stages.front(), "order");
  EXPECT_NE(std::find(stages.begin(), stages.end(), "step 1"), stages.end());
  EXPECT_EQ(stages.back(), "graph");
}

// A false from the callback stops the run where it is told: in step 1's parallel pass (from
// inside an OpenMP region) as well as between stages.
TEST(Detect, ProgressReturningFalseCancelsInTheStageItWasTold) {
  for (const std::string at : {"order", "step 1", "region growing", "graph"}) {
    std::size_t calls_after = 0;
    bool stopped = false;
    try {
      sharplines::detect(cube_cloud(), {}, [&](std::string_view stage, std::size_t done, std::size_t) {
        if (stopped) ++calls_after;
        if (stage == at && (at != "step 1" || done > 0)) stopped = true;
        return !stopped;
      });
      ADD_FAILURE() << "not cancelled at " << at;
    } catch (const sharplines::Cancelled& e) {
      EXPECT_EQ(e.stage(), at);
      EXPECT_EQ(std::string(e.what()), "cancelled during " + at);
    }
    EXPECT_EQ(calls_after, 0u) << at;
  }
}

}  // namespace
