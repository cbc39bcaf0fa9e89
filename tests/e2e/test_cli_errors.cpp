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

TEST_F(CliErrors, MistypedCommandNamesTheClosestOne) {
  const CliResult typo = run_cli("detetc c.ply -o lines.obj", dir);
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_EQ(typo.err, "sharplines: unknown command 'detetc'; did you mean 'detect'? (see --help)\n");
  EXPECT_NE(run_cli("evl a b", dir).err.find("did you mean 'eval'?"), std::string::npos);
  EXPECT_NE(run_cli("sampel m.stl -o c.ply", dir).err.find("did you mean 'sample'?"), std::string::npos);
  const CliResult far = run_cli("frobnicate", dir);
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_EQ(count_lines(far.err), 1) << far.err;
  EXPECT_NE(far.err.find("unknown command 'frobnicate'; the commands are generate, sample, eval"),
            std::string::npos)
      << far.err;
  expect_output_untouched();
}

TEST_F(CliErrors, FolderAsInputSaysItIsAFolder) {
  std::filesystem::create_directory(dir / "scans");
  const CliResult r = detect("scans");
  expect_refused(r, "scans");
  EXPECT_NE(r.err.find("is a folder"), std::string::npos) << r.err;
  const CliResult lines = run_cli("eval scans scans", dir);
  EXPECT_EQ(lines.exit_code, 2);
  EXPECT_NE(lines.err.find("scans: is a folder"), std::string::npos) << lines.err;
  expect_output_untouched();
}

// --stages into a folder that does not exist creates it (and its parents); a run that fails
// removes the folders it created.
TEST_F(CliErrors, StagesFolderIsCreatedAndRemovedAgainOnFailure) {
  ASSERT_EQ(run_cli("generate cube -o cube.ply --gt cube_gt.obj --points 2000", dir).exit_code, 0);
  const CliResult ok = run_cli("detect cube.ply -o l.obj --stages new/stages -q", dir);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "new" / "stages" / "l_1_G_all.obj"));
  EXPECT_TRUE(std::filesystem::exists(dir / "new" / "stages" / "l_6_G_smooth.obj"));
  expect_refused(run_cli("detect missing.ply -o l.obj --stages other/stages", dir), "missing.ply");
  EXPECT_FALSE(std::filesystem::exists(dir / "other"));
}

// --k far beyond what the method needs (README, "Limits"): the k in effect, min(k, points - 1),
// above 100 warns, above 1000 is refused before the work; a small cloud with a large --k is
// simply all other points.
TEST_F(CliErrors, KFarBeyondWhatTheMethodNeedsWarnsThenIsRefused) {
  ASSERT_EQ(run_cli("generate cube -o cube.ply --gt cube_gt.obj --points 1500", dir).exit_code, 0);
  const CliResult warned = run_cli("detect cube.ply -o l.obj -q --k 150", dir);
  EXPECT_EQ(warned.exit_code, 0) << warned.err;
  EXPECT_NE(warned.err.find("warning: --k 150 is far beyond what the method needs"), std::string::npos) << warned.err;
  const CliResult quiet = run_cli("detect cube.ply -o l.obj -q --k 100", dir);
  EXPECT_TRUE(quiet.err.empty()) << quiet.err;
  const CliResult refused = run_cli("detect cube.ply -o lines.obj --k 100000", dir);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_EQ(count_lines(refused.err), 1) << refused.err;
  EXPECT_NE(refused.err.find("--k must be at most 1000 (got 100000)"), std::string::npos) << refused.err;
  expect_output_untouched();
  write(dir / "few.xyz", "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n");
  EXPECT_TRUE(run_cli("detect few.xyz -o f.obj -q --k 100000", dir).err.empty());
}

// Bytes from a file quoted in a message are escaped: nothing reaches the terminal that could
// recolour it or move the cursor; valid UTF-8 stays as it is.
TEST_F(CliErrors, BinaryJunkInMessagesIsEscaped) {
  write(dir / "junk.ply", "ply\nformat ascii 1.0\n\x1b[31m\x01\xff\xc3\xa9\nend_header\n");
  const CliResult r = detect("junk.ply");
  expect_refused(r, "junk.ply");
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\x01'), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\\x1b[31m\\x01\\xff\xc3\xa9"), std::string::npos) << r.err;
  expect_output_untouched();
}

TEST(Cli, EvalOfACloudWithoutSharpLabelsWarns) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c.obj --points 3000", dir).exit_code, 0);
  const CliResult r = run_cli("eval c.ply c.obj", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: c.ply has no 'sharp' property"), std::string::npos) << r.err;
  const CliResult lines = run_cli("eval c.obj c.obj", dir);
  EXPECT_TRUE(lines.err.empty()) << lines.err;
}

TEST(Cli, EvalMissingFileInTheHouseStyle) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c.obj --points 3000", dir).exit_code, 0);
  EXPECT_EQ(run_cli("eval missing.obj c.obj", dir).err, "sharplines: error: missing.obj: file does not exist\n");
  EXPECT_EQ(run_cli("eval c.obj gone.obj", dir).err, "sharplines: error: gone.obj: file does not exist\n");
}

TEST(Cli, GeneratedGroundTruthScoredAgainstItselfIsPerfect) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c.obj", dir).exit_code, 0);
  const CliResult r = run_cli("eval c.obj c.obj", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("F1 = 1"), std::string::npos) << r.out;
}

// Batch mode (issue 22): `detect --out-dir DIR IN1 IN2 ...` writes each input's lines (and,
// with the flags --report and --labels, its report and labels) as DIR/<stem>_...; the files
// are those of the single-input runs; a failing input is named and the others still done, the
// exit is 2 at the end; two inputs of one stem are refused before any work.
TEST(Cli, DetectBatchWritesEachInputAndReportsTheFailingOne) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o cube.ply --gt g1.obj --points 3000", dir).exit_code, 0);
  ASSERT_EQ(run_cli("generate brick -o brick.ply --gt g2.obj --points 3000", dir).exit_code, 0);
  write(dir / "few.xyz", "0 0 0\n1 0 0\n");
  ASSERT_EQ(run_cli("detect cube.ply -o cube.obj -q", dir).exit_code, 0);
  ASSERT_EQ(run_cli("detect brick.ply -o brick.ply.obj --labels brick_lab.ply -q", dir).exit_code, 0);

  const CliResult r = run_cli("detect --out-dir out cube.ply few.xyz brick.ply --report --labels -q", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 2) << r.err;  // the failing input's line, then the summary
  EXPECT_NE(r.err.find("few.xyz: has 2 usable points"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 of 3 inputs failed (few.xyz)"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir / "out" / "cube_lines.obj"), slurp(dir / "cube.obj"));
  EXPECT_EQ(slurp(dir / "out" / "brick_lines.obj"), slurp(dir / "brick.ply.obj"));
  EXPECT_EQ(slurp(dir / "out" / "brick_labels.ply"), slurp(dir / "brick_lab.ply"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "cube_report.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "few_lines.obj"));

  // All good: exit 0, --lines-format picks the extension.
  const CliResult ok = run_cli("detect --out-dir ply cube.ply brick.ply --lines-format ply -q", dir);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "ply" / "cube_lines.ply"));
  EXPECT_TRUE(std::filesystem::exists(dir / "ply" / "brick_lines.ply"));

  // Refused before any work, the folder not created: one stem twice, a batch-only option
  // misused, several inputs without --out-dir.
  std::filesystem::create_directory(dir / "sub");
  std::filesystem::copy_file(dir / "cube.ply", dir / "sub" / "cube.ply");
  expect_refused(run_cli("detect --out-dir o2 cube.ply sub/cube.ply", dir), "sub/cube.ply");
  EXPECT_FALSE(std::filesystem::exists(dir / "o2"));
  expect_refused(run_cli("detect --out-dir o2 cube.ply -o x.obj", dir), "-o/--output");
  expect_refused(run_cli("detect --out-dir o2 --report cube.ply brick.ply", dir), "--report and --labels are flags");
  expect_refused(run_cli("detect --out-dir o2 cube.ply --lines-format xyz", dir), "--lines-format");
  expect_refused(run_cli("detect cube.ply brick.ply -o x.obj", dir), "--out-dir");
  expect_refused(run_cli("detect cube.ply -o x.obj --report", dir), "--report needs a file name");
  EXPECT_FALSE(std::filesystem::exists(dir / "o2"));
  EXPECT_FALSE(std::filesystem::exists(dir / "x.obj"));
}

// A Leica multi-scan .pts whose second block is short: one line naming the file and the
// count line, exit 2, no output.
TEST_F(CliErrors, PtsBlockCountMismatch) {
  write(dir / "m.pts", "2\n0 0 0\n1 0 0\n3\n0 1 0\n0 0 1\n");
  const CliResult r = detect("m.pts");
  expect_refused(r, "m.pts: line 4: count line says 3 points, its block holds 2");
  expect_output_untouched();
  EXPECT_FALSE(std::filesystem::exists(dir / "report.json"));
}

}  // namespace
