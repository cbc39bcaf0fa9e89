// The evaluator on files (line or point predictions) and on synthetic ground truth.
#include "sharplines/eval.hpp"

#include "eval/eval_fixtures.hpp"
#include "sharplines/error.hpp"
#include "sharplines/io.hpp"
#include "sharplines/synth.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace sharplines {
namespace {

namespace fs = std::filesystem;
using test::cube_edges;

class EvalFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sharplines_test_eval_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path file(const std::string& name, const std::string& text = {}) const {
    const fs::path p = dir_ / name;
    if (!text.empty()) std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  fs::path dir_;
};

TEST(SynthGroundTruth, CubeGroundTruthAgainstItselfIsPerfect) {
  const SynthShape cube = generate_shape("cube");
  const EvalResult r = evaluate_curves(cube.ground_truth, cube.ground_truth);
  EXPECT_DOUBLE_EQ(r.tolerance, 2 * cube.spacing);
  EXPECT_DOUBLE_EQ(r.f1, 1.0);
  EXPECT_NEAR(r.gt_length, 12.0, 1e-9);  // the unit cube's 12 edges
}

TEST_F(EvalFiles, LineFilesAreToldFromPointFiles) {
  EXPECT_TRUE(is_line_file(file("a.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n")));
  EXPECT_FALSE(is_line_file(file("b.obj", "v 0 0 0\nv 1 0 0\n# l 1 2\n")));
  EXPECT_TRUE(is_line_file(file("c.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                                         "property float y\nproperty float z\nelement edge 1\n"
                                         "property int vertex1\nproperty int vertex2\nend_header\n"
                                         "0 0 0\n1 0 0\n0 1\n")));
  EXPECT_FALSE(is_line_file(file("d.PLY", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                          "property float y\nproperty float z\nend_header\n0 0 0\n")));
  EXPECT_FALSE(is_line_file(file("e.xyz", "0 0 0\n")));
  EXPECT_THROW(is_line_file(dir_ / "missing.obj"), InputError);
}

TEST_F(EvalFiles, ObjLinesAgainstThemselvesScoreOne) {
  const fs::path gt = file("gt.obj");
  write_curves(gt, cube_edges(4));
  const EvalResult r = evaluate_files(gt, gt);
  EXPECT_FALSE(r.point_mode);
  EXPECT_DOUBLE_EQ(r.tolerance, 0.02);  // the spacing survives the file
  EXPECT_DOUBLE_EQ(r.f1, 1.0);
  EXPECT_EQ(r.predicted.junctions, 8u);
  EXPECT_EQ(r.predicted.cycles, 5u);
}

TEST_F(EvalFiles, PlyPointsWithSharpLabelUseOnlyTheSharpOnes) {
  const fs::path gt = file("gt.ply");
  write_curves(gt, cube_edges(2));
  PointCloud cloud;
  PointAttributes attributes;
  for (int i = 0; i <= 100; ++i) {  // on the edge y = z = 0, labelled sharp
    cloud.points.emplace_back(i * 0.01, 0, 0);
    attributes.sharp.push_back(1);
  }
  for (int i = 0; i < 50; ++i) {  // inside the cube, not labelled
    cloud.points.emplace_back(0.5, 0.5, 0.01 * i + 0.2);
    attributes.sharp.push_back(0);
  }
  const fs::path labelled = file("points.ply");
  write_points_ply(labelled, cloud, attributes);
  EXPECT_FALSE(is_line_file(labelled));
  const EvalResult r = evaluate_files(labelled, gt);
  EXPECT_TRUE(r.point_mode);
  EXPECT_EQ(r.predicted_points, 101u);
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  // One of 12 edges, plus T along each of the 4 edges that meet it at its ends.
  EXPECT_NEAR(r.recall, (1 + 4 * r.tolerance) / 12, r.tolerance / 4);

  const fs::path unlabelled = file("points_all.ply");
  write_points_ply(unlabelled, cloud);
  const EvalResult all = evaluate_files(unlabelled, gt);
  EXPECT_EQ(all.predicted_points, 151u);
  EXPECT_DOUBLE_EQ(all.precision, 101.0 / 151.0);
}

TEST_F(EvalFiles, WhichSelectsAGroupOfTheFile) {
  Curves gt = cube_edges(2);
  for (std::size_t i = 6; i < gt.curves.size(); ++i) gt.curves[i].kind = CurveKind::border;
  const fs::path path = file("gt.obj");
  write_curves(path, gt);
  EvalOptions options;
  options.which = CurveKind::border;
  const EvalResult r = evaluate_files(path, path, options);
  EXPECT_NEAR(r.gt_length, 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  EXPECT_NEAR(r.predicted_length, 6.0, 1e-12);  // the prediction's border curves only
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
}

TEST_F(EvalFiles, GroundTruthWithoutSpacingNeedsATolerance) {
  Curves gt = cube_edges(2, 0.0);
  const fs::path path = file("nospacing.obj");
  write_curves(path, gt);
  try {
    evaluate_files(path, path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
  }
  EXPECT_DOUBLE_EQ(evaluate_files(path, path, EvalOptions{0.05, {}}).f1, 1.0);
}

}  // namespace
}  // namespace sharplines
