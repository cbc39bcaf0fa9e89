// `sharplines eval` run as a user would: output, JSON, point mode, errors and exit codes.
#include "e2e/cli.hpp"

#include "sharplines/io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace sharplines {
namespace {

using test::CliResult;
using test::count_lines;
using test::run_cli;
using test::TempDir;

class EvalCli : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(run_cli("generate cube -o c.ply --gt c.obj", dir).exit_code, 0); }
  TempDir dir;
};

TEST_F(EvalCli, TablePrintsEveryScore) {
  const CliResult r = run_cli("eval c.obj c.obj", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* line : {"precision = 1.0000\n", "recall = 1.0000\n", "F1 = 1.0000\n", "endpoints = 0\n",
                           "junctions = 8\n", "components = 1\n", "cycles = 5\n", "GT length = 12\n"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << " missing from\n" << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(EvalCli, JsonHasTheScoresAndTheGraph) {
  const CliResult r = run_cli("eval c.obj c.obj --json --tol 0.05", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mode"], "curves");
  EXPECT_DOUBLE_EQ(j["tolerance"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(j["f1"].get<double>(), 1.0);
  EXPECT_EQ(j["predicted"]["junctions"], 8);
  EXPECT_EQ(j["predicted"]["cycles"], 5);
}

TEST_F(EvalCli, DistancesAreAlsoGivenInTheSpacingTheGroundTruthRecords) {
  // The cube's points against its edges: the mean point is far from every edge.
  const CliResult r = run_cli("eval c.ply c.obj --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const double s = j["spacing"].get<double>();
  EXPECT_EQ(s, read_curves(dir / "c.obj").spacing);
  EXPECT_DOUBLE_EQ(j["tolerance"].get<double>(), 2 * s);
  EXPECT_GT(j["chamfer"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["chamfer_s"].get<double>(), j["chamfer"].get<double>() / s);
  EXPECT_DOUBLE_EQ(j["hausdorff_s"].get<double>(), j["hausdorff"].get<double>() / s);
  const CliResult table = run_cli("eval c.ply c.obj", dir);
  EXPECT_NE(table.out.find("tolerance / s = 2\n"), std::string::npos) << table.out;
}

TEST_F(EvalCli, PointCloudIsScoredInPointMode) {
  // Every cube point is a prediction: all edges are covered, most points are on faces.
  // At T = 4 s: at the default 2 s about 5% of the edges' length has no point within T
  // (recall 0.952 measured; the expected number of points within 2 s of an edge is pi).
  const std::string tol = std::to_string(4 * read_curves(dir / "c.obj").spacing);
  const CliResult r = run_cli("eval c.ply c.obj --json --tol " + tol, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mode"], "points");
  EXPECT_EQ(j["predicted_points"], 15206);
  EXPECT_DOUBLE_EQ(j["recall"].get<double>(), 1.0);
  EXPECT_LT(j["precision"].get<double>(), 0.3);
}

TEST_F(EvalCli, WhichBorderOfACubeHasNothingToFind) {
  const CliResult r = run_cli("eval c.obj c.obj --which border --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  // Nothing of kind border on either side: nothing to find, nothing wrongly found.
  EXPECT_DOUBLE_EQ(j["gt_length"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["predicted_length"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["precision"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["recall"].get<double>(), 1.0);
}

TEST_F(EvalCli, GroundTruthWithoutSpacingNeedsATolerance) {
  Curves lines = read_curves(dir / "c.obj");
  lines.spacing = 0;
  write_curves(dir / "bare.obj", lines);
  const CliResult r = run_cli("eval c.obj bare.obj", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("bare.obj"), std::string::npos) << r.err;
  EXPECT_EQ(run_cli("eval c.obj bare.obj --tol 0.04", dir).exit_code, 0);
}

TEST_F(EvalCli, BadArgumentsExitWithTwo) {
  for (const char* args : {"eval c.obj", "eval missing.obj c.obj", "eval c.obj c.obj --tol -1",
                           "eval c.obj c.obj --tol abc", "eval c.obj c.obj --which edges"}) {
    const CliResult r = run_cli(args, dir);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
}

}  // namespace
}  // namespace sharplines
