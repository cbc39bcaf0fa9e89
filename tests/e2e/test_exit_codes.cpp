// Exit codes (README, "Exit codes"): 0 done, 2 bad input or usage, 1 internal failure,
// 130 interrupted. One test per path; the many kinds of bad input are in test_cli_errors.
#include "cli.hpp"


#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

using sharplines::test::CliResult;
using sharplines::test::count_lines;
using sharplines::test::run_cli;
using sharplines::test::slurp;
using sharplines::test::TempDir;

namespace {

// Runs a bash script in `dir` (written to a file, so that $ and quotes reach bash as written).
int run_script(const TempDir& dir, const std::string& script) {
  std::ofstream(dir / "run.sh") << "cd '" << dir.path().string() << "' || exit 99\n" << script << "\n";
  return std::system(("bash '" + (dir / "run.sh").string() + "'").c_str());
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAsan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAsan = true;
#else
constexpr bool kAsan = false;
#endif
#else
constexpr bool kAsan = false;
#endif

TEST(ExitCodes, DoneIsZero) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c.obj --points 3000", dir).exit_code, 0);
  const CliResult r = run_cli("detect c.ply -o lines.obj -q", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "lines.obj"));
}

TEST(ExitCodes, BadInputAndUsageAreTwo) {
  TempDir dir;
  const CliResult input = run_cli("detect missing.ply -o lines.obj", dir);
  EXPECT_EQ(input.exit_code, 2);
  EXPECT_NE(input.err.find("missing.ply"), std::string::npos) << input.err;
  const CliResult usage = run_cli("detect --no-such-flag", dir);
  EXPECT_EQ(usage.exit_code, 2);
  EXPECT_EQ(count_lines(usage.err), 1) << usage.err;
  // Above the configurable point limit (README, "Limits"): refused, output untouched.
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c.obj --points 3000", dir).exit_code, 0);
  const CliResult limit = run_cli("detect c.ply -o lines.obj --max-points 2999", dir);
  EXPECT_EQ(limit.exit_code, 2);
  EXPECT_EQ(count_lines(limit.err), 1) << limit.err;
  EXPECT_NE(limit.err.find("c.ply"), std::string::npos) << limit.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "lines.obj"));
  EXPECT_EQ(run_cli("detect c.ply -o lines.obj -q --max-points 3000", dir).exit_code, 0);
}

// A cloud the machine has not the memory for (SHARPLINES_MEM_AVAILABLE stands in for the
// kernel's MemAvailable): refused before the pipeline, with what would fit; --force runs it.
CliResult run_with_available(const char* bytes, const std::string& args, const TempDir& dir) {
  ::setenv("SHARPLINES_MEM_AVAILABLE", bytes, 1);
  CliResult r = run_cli(args, dir);
  ::unsetenv("SHARPLINES_MEM_AVAILABLE");
  return r;
}

TEST(ExitCodes, NotEnoughMemoryIsBadInputAndForceRunsAnyway) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c.obj --points 3000", dir).exit_code, 0);
  for (const char* command : {"detect c.ply -o out.obj --labels l.ply", "segment c.ply -o out.ply"}) {
    SCOPED_TRACE(command);
    const CliResult refused = run_with_available("1000", command, dir);
    EXPECT_EQ(refused.exit_code, 2) << refused.err;
    EXPECT_EQ(count_lines(refused.err), 1) << refused.err;
    EXPECT_EQ(refused.err.rfind("sharplines: error: c.ply: 3,000 points need about ", 0), 0u) << refused.err;
    EXPECT_NE(refused.err.find(" more than the "), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.obj") || std::filesystem::exists(dir / "out.ply"));
    const CliResult forced = run_with_available("1000", std::string(command) + " --force -q", dir);
    EXPECT_EQ(forced.exit_code, 0) << forced.err;
    EXPECT_EQ(forced.err.rfind("sharplines: warning: c.ply: 3,000 points need about ", 0), 0u) << forced.err;
    EXPECT_NE(forced.err.find("running anyway (--force)"), std::string::npos) << forced.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "out.obj") || std::filesystem::exists(dir / "out.ply"));
    std::filesystem::remove(dir / "out.obj");
    std::filesystem::remove(dir / "out.ply");
  }
  // Enough memory: no word of it.
  const CliResult fits = run_with_available("1000000000", "detect c.ply -o out.obj -q", dir);
  EXPECT_EQ(fits.exit_code, 0) << fits.err;
  EXPECT_EQ(fits.err, "");
  const CliResult bad = run_with_available("lots", "detect c.ply -o out2.obj -q", dir);
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("SHARPLINES_MEM_AVAILABLE"), std::string::npos) << bad.err;
}

// Exit 2 writes nothing, even when the failure comes after the work: here the last --stages
// file cannot be written (a folder has its name), after the first five stage files, and
// before the labels, the sheet, the lines and the report. Every output stays as it was.
TEST(ExitCodes, LateFailureLeavesEveryOutputAsItWas) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c.obj --points 3000", dir).exit_code, 0);
  std::filesystem::create_directories(dir / "stages" / "lines_6_G_smooth.obj");
  std::ofstream(dir / "lines.obj") << "keep me\n";
  const CliResult r = run_cli("detect c.ply -o lines.obj --report r.json --labels l.ply --render s.png --stages stages", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("lines_6_G_smooth.obj"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir / "lines.obj"), "keep me\n");
  for (const char* never : {"r.json", "l.ply", "s.png"}) EXPECT_FALSE(std::filesystem::exists(dir / never)) << never;
  std::size_t in_stages = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "stages")) {
    EXPECT_EQ(e.path().filename(), "lines_6_G_smooth.obj");
    ++in_stages;
  }
  EXPECT_EQ(in_stages, 1u);
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path()))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  // And the same run with a usable stages folder writes all of them.
  std::filesystem::remove(dir / "stages" / "lines_6_G_smooth.obj");
  const CliResult ok = run_cli("detect c.ply -o lines.obj --report r.json --labels l.ply --render s.png --stages stages -q", dir);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  for (const char* all : {"r.json", "l.ply", "s.png", "stages/lines_6_G_smooth.obj", "stages/lines_1_G_all.obj"})
    EXPECT_TRUE(std::filesystem::exists(dir / all)) << all;
  EXPECT_NE(slurp(dir / "lines.obj"), "keep me\n");
}

// Every output target is checked before the work: a report, labels, sheet or ground truth
// whose folder is missing, or whose name is a folder, fails at once and nothing is written.
TEST(ExitCodes, EveryOutputIsCheckedBeforeTheRun) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c.obj --points 3000", dir).exit_code, 0);
  std::filesystem::create_directory(dir / "afolder.json");
  for (const std::string extra : {"--report nowhere/r.json", "--report afolder.json", "--labels nowhere/l.ply",
                                  "--labels l.txt", "--render nowhere/s.png", "--stages c.obj"}) {
    SCOPED_TRACE(extra);
    const CliResult r = run_cli("detect c.ply -o lines.obj " + extra, dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "lines.obj"));
  }
  const CliResult seg = run_cli("segment c.ply -o labels.ply --report nowhere/r.json", dir);
  EXPECT_EQ(seg.exit_code, 2) << seg.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "labels.ply"));
  const CliResult gen = run_cli("generate cube -o g.ply --gt nowhere/g.obj", dir);
  EXPECT_EQ(gen.exit_code, 2) << gen.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "g.ply"));
}

// An output that is one of the inputs is refused, whatever its name: the same path, `./`,
// a hard link, a symbolic link; and one file given as two outputs. The input stays whole.
TEST(ExitCodes, OutputThatIsTheInputIsRefused) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c.obj --points 3000", dir).exit_code, 0);
  const std::string original = slurp(dir / "c.ply");
  std::filesystem::create_hard_link(dir / "c.ply", dir / "hard.ply");
  std::filesystem::create_symlink("c.ply", dir / "soft.ply");
  std::filesystem::create_symlink("c.ply", dir / "pic.png");
  std::filesystem::create_directory(dir / "sub");
  for (const std::string args :
       {"detect c.ply -o c.ply", "detect c.ply -o ./c.ply", "detect ./c.ply -o sub/../c.ply", "detect c.ply -o hard.ply",
        "detect c.ply -o soft.ply", "detect c.ply -o lines.ply --labels hard.ply", "segment c.ply -o hard.ply",
        "segment c.ply -o l.ply --report ./c.ply", "render c.ply -o pic.png"}) {
    SCOPED_TRACE(args);
    const CliResult r = run_cli(args, dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("is the input"), std::string::npos) << r.err;
  }
  const CliResult twice = run_cli("detect c.ply -o l.ply --labels ./l.ply", dir);
  EXPECT_EQ(twice.exit_code, 2) << twice.err;
  EXPECT_NE(twice.err.find("twice"), std::string::npos) << twice.err;
  EXPECT_EQ(slurp(dir / "c.ply"), original);
  EXPECT_FALSE(std::filesystem::exists(dir / "l.ply"));
}

// An internal failure is anything that is not the input's fault. Running out of memory under
// a per-process limit (ulimit -v), which the MemAvailable check cannot see, is one: the
// tool says so on one line and exits with 1, and leaves no output.
TEST(ExitCodes, InternalFailureIsOne) {
  if (kAsan) GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space; ulimit -v cannot apply";
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c.obj --points 100000", dir).exit_code, 0);
  const int status = run_script(dir, "ulimit -v 16000 && '" SHARPLINES_CLI
                                      "' detect c.ply -o lines.obj --threads 1 > out.txt 2> err.txt");
  ASSERT_TRUE(WIFEXITED(status));
  const std::string err = slurp(dir / "err.txt");
  EXPECT_EQ(WEXITSTATUS(status), 1) << err;
  EXPECT_EQ(err, "sharplines: internal error: out of memory\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "lines.obj"));
}

// A forced run that runs out of memory ends as any other: exit 1, one line, no output. Under
// a per-process limit (ulimit -v), and under the address-space cap --force itself sets at what
// the machine has (here, a faked 1 byte: the 1M-point run needs about 130 MB more).
TEST(ExitCodes, ForcedRunOutOfMemoryIsOneWithoutOutput) {
  if (kAsan) GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space; address-space limits cannot apply";
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c.obj --points 1000000", dir).exit_code, 0);
  for (const char* limit : {"ulimit -v 120000 && ", ""}) {
    SCOPED_TRACE(limit);
    const int status = run_script(dir, std::string(limit) + "SHARPLINES_MEM_AVAILABLE=1 '" SHARPLINES_CLI
                                           "' detect c.ply -o lines.obj --labels l.ply --report r.json --threads 1"
                                           " --force > out.txt 2> err.txt");
    ASSERT_TRUE(WIFEXITED(status));
    const std::string err = slurp(dir / "err.txt");
    EXPECT_EQ(WEXITSTATUS(status), 1) << err;
    EXPECT_EQ(count_lines(err), 2) << err;  // the warning, then
    EXPECT_NE(err.find("\nsharplines: internal error: out of memory\n"), std::string::npos) << err;
    for (const char* output : {"lines.obj", "l.ply", "r.json"}) EXPECT_FALSE(std::filesystem::exists(dir / output));
    for (const auto& e : std::filesystem::directory_iterator(dir.path()))
      EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

// Ctrl-C: exit 130, no temporary file left behind, and every output either as it was or
// complete. The signal comes at several moments of a run that writes every kind of output
// (lines, report, labels, --stages, --render), some of them while one is being written.
TEST(ExitCodes, InterruptedIsOneHundredThirtyAndLeavesNoPartialOutput) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c.obj --points 300000", dir).exit_code, 0);
  std::filesystem::create_directory(dir / "stages");
  int interrupted = 0;
  for (const char* delay : {"0.2", "0.5", "0.8", "1.1", "1.4", "1.7", "2.0", "2.5"}) {
    SCOPED_TRACE(delay);
    std::ofstream(dir / "lines.obj") << "keep me\n";
    ASSERT_EQ(run_script(dir, std::string("set -m  # job control: the background job gets SIGINT like a foreground one\n'") +
                                  SHARPLINES_CLI + "' detect c.ply -o lines.obj --report r.json --labels l.ply --stages stages"
                                  " --render sheet.png > out.txt 2> err.txt &\npid=$!; sleep " + delay +
                                  "; kill -INT $pid; wait $pid; echo $? > code.txt"),
              0);
    const std::string code = slurp(dir / "code.txt");
    ASSERT_TRUE(code == "130\n" || code == "0\n") << code << slurp(dir / "err.txt");
    if (code == "130\n") {
      ++interrupted;
      const std::string lines = slurp(dir / "lines.obj");
      EXPECT_TRUE(lines == "keep me\n" || lines.rfind("# sharplines", 0) == 0) << lines.substr(0, 40);
    }
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path()))
      EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  }
  EXPECT_GT(interrupted, 0);
}

}  // namespace
