// Bad input through the command line: one line on stderr naming the file and the problem,
// exit code 2, and no output file created or overwritten.
#include "cli.hpp"

#include "sharplines/io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using sharplines::test::CliResult;
using sharplines::test::count_lines;
using sharplines::test::run_cli;
using sharplines::test::slurp;
using sharplines::test::TempDir;

namespace {

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// Expects a clean refusal: exit 2, a single stderr line that names `file`.
void expect_refused(const CliResult& r, const std::string& file) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << "stderr does not name " << file << ": " << r.err;
}

class CliErrors : public ::testing::Test {
 protected:
  TempDir dir;
  // A previous result that a failed run must leave untouched.
  void SetUp() override { write(dir / "lines.obj", "keep me\n"); }
  void expect_output_untouched() { EXPECT_EQ(slurp(dir / "lines.obj"), "keep me\n"); }
  CliResult detect(const std::string& input, const std::string& extra = "") {
    return run_cli("detect '" + input + "' -o lines.obj --report report.json " + extra, dir);
  }
};

TEST_F(CliErrors, MissingFile) {
  expect_refused(detect("missing.ply"), "missing.ply");
  expect_output_untouched();
  EXPECT_FALSE(std::filesystem::exists(dir / "report.json"));
}

TEST_F(CliErrors, EmptyFile) {
  write(dir / "empty.ply", "");
  expect_refused(detect("empty.ply"), "empty.ply");
  write(dir / "empty.xyz", "");
  expect_refused(detect("empty.xyz"), "empty.xyz");
  expect_output_untouched();
}

TEST_F(CliErrors, TruncatedBinaryPly) {
  ASSERT_EQ(run_cli("generate cube -o cube.ply --gt cube_gt.obj --points 2000", dir).exit_code, 0);
  const std::string full = slurp(dir / "cube.ply");
  write(dir / "cut.ply", full.substr(0, full.size() / 2));
  const CliResult r = detect("cut.ply");
  expect_refused(r, "cut.ply");
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
  expect_output_untouched();
}

TEST_F(CliErrors, VertexCountLargerThanData) {
  write(dir / "short.ply",
        "ply\nformat ascii 1.0\nelement vertex 10\nproperty float x\nproperty float y\n"
        "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n");
  expect_refused(detect("short.ply"), "short.ply");
  expect_output_untouched();
}

TEST_F(CliErrors, HugeVertexCountRefusedBeforeAllocating) {
  write(dir / "huge.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty double x\n"
        "property double y\nproperty double z\nend_header\n" + std::string(48, '\0'));
  const CliResult r = detect("huge.ply");
  expect_refused(r, "huge.ply");
  expect_output_untouched();
}

TEST_F(CliErrors, NonNumericText) {
  write(dir / "bad.xyz", "0 0 0\n1 0 0\n0 1 x\n1 1 0\n");
  expect_refused(detect("bad.xyz"), "bad.xyz");
  expect_output_untouched();
}

TEST_F(CliErrors, UnknownExtension) {
  write(dir / "points.foo", "0 0 0\n");
  expect_refused(detect("points.foo"), "points.foo");
  expect_output_untouched();
}

TEST_F(CliErrors, OutputFolderDoesNotExist) {
  ASSERT_EQ(run_cli("generate cube -o cube.ply --gt cube_gt.obj --points 2000", dir).exit_code, 0);
  expect_refused(run_cli("detect cube.ply -o nowhere/lines.obj", dir), "nowhere/lines.obj");
  expect_refused(run_cli("generate cube -o nowhere/c.ply --gt c.obj", dir), "nowhere/c.ply");
  EXPECT_FALSE(std::filesystem::exists(dir / "c.obj"));
  expect_output_untouched();
}

TEST_F(CliErrors, TooFewPoints) {
  write(dir / "two.xyz", "0 0 0\n1 0 0\n");
  const CliResult r = detect("two.xyz");
  expect_refused(r, "two.xyz");
  EXPECT_NE(r.err.find("at least"), std::string::npos) << r.err;
  expect_output_untouched();
}

TEST_F(CliErrors, NonFiniteCoordinatesDroppedWithWarningOrRefusedWhenStrict) {
  ASSERT_EQ(run_cli("generate cube -o cube.ply --gt cube_gt.obj --points 3000", dir).exit_code, 0);
  const sharplines::PointCloud cloud = sharplines::read_points(dir / "cube.ply");
  std::ofstream out(dir / "nan.xyz");
  out.precision(17);
  for (const auto& p : cloud.points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  out << "nan 0 0\n0 inf 0\n0 0 -inf\n";
  out.close();

  const CliResult strict = detect("nan.xyz", "--strict");
  expect_refused(strict, "nan.xyz");
  expect_output_untouched();

  const CliResult lenient = detect("nan.xyz");
  EXPECT_EQ(lenient.exit_code, 0) << lenient.err;
  EXPECT_NE(lenient.err.find("dropped 3"), std::string::npos) << lenient.err;
  EXPECT_NE(slurp(dir / "lines.obj"), "keep me\n");
}

TEST_F(CliErrors, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run_cli("detect", dir).exit_code, 2);
  EXPECT_EQ(run_cli("detect a.ply -o lines.obj --no-such-flag", dir).exit_code, 2);
  EXPECT_EQ(run_cli("frobnicate", dir).exit_code, 2);
  EXPECT_EQ(run_cli("detect a.ply -o lines.obj --k 2", dir).exit_code, 2);
  EXPECT_EQ(run_cli("detect a.ply -o lines.obj --alpha 95", dir).exit_code, 2);
  EXPECT_EQ(run_cli("generate teapot -o t.ply --gt t.obj", dir).exit_code, 2);
  expect_output_untouched();
}

TEST(Cli, GeneratedGroundTruthScoredAgainstItselfIsPerfect) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c.obj", dir).exit_code, 0);
  const CliResult r = run_cli("eval c.obj c.obj", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("F1 = 1"), std::string::npos) << r.out;
}

}  // namespace
