// `sharplines sample` run as a user would: sample -> detect -> eval on a tessellated cube,
// the repair summary, the non-manifold warning, and bad meshes (exit 2, nothing written).
#include "e2e/cli.hpp"

#include "sharplines/io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>

namespace sharplines {
namespace {

using test::CliResult;
using test::count_lines;
using test::run_cli;
using test::TempDir;

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
}

// The unit cube as an OBJ of quads, each face a g x g grid, faces oriented outwards.
std::string cube_obj(int g) {
  std::string out;
  auto id = [&](int x, int y, int z) { return 1 + (x * (g + 1) + y) * (g + 1) + z; };
  for (int x = 0; x <= g; ++x)
    for (int y = 0; y <= g; ++y)
      for (int z = 0; z <= g; ++z)
        out += "v " + std::to_string(double(x) / g) + " " + std::to_string(double(y) / g) + " " +
               std::to_string(double(z) / g) + "\n";
  auto quad = [&](int a, int b, int c, int d) {
    out += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
  };
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) {
      quad(id(0, i, j), id(0, i, j + 1), id(0, i + 1, j + 1), id(0, i + 1, j));  // x = 0, normal -x
      quad(id(g, i, j), id(g, i + 1, j), id(g, i + 1, j + 1), id(g, i, j + 1));  // x = 1
      quad(id(i, 0, j), id(i + 1, 0, j), id(i + 1, 0, j + 1), id(i, 0, j + 1));  // y = 0
      quad(id(i, g, j), id(i, g, j + 1), id(i + 1, g, j + 1), id(i + 1, g, j));  // y = 1
      quad(id(i, j, 0), id(i, j + 1, 0), id(i + 1, j + 1, 0), id(i + 1, j, 0));  // z = 0
      quad(id(i, j, g), id(i + 1, j, g), id(i + 1, j + 1, g), id(i, j + 1, g));  // z = 1
    }
  return out;
}

TEST(SampleCli, CubeMeshSampledDetectedAndScored) {
  TempDir dir;
  write(dir / "cube.obj", cube_obj(4));
  const CliResult s = run_cli("sample cube.obj -o c.ply --gt gt.obj --points 20000 --seed 3", dir);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  // 96 quads, 5^3 grid vertices of which the 27 inside the cube are unused.
  EXPECT_NE(s.out.find("192 triangles, 125 vertices read"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("27 unused vertices; 192 triangles, 98 vertices, area 6\n"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("ground truth sharp 12.0000 (12 curves), border 0.0000 (0 curves), ambiguous 0.0000 (0 curves)"),
            std::string::npos)
      << s.out;
  EXPECT_TRUE(s.err.empty()) << s.err;
  EXPECT_EQ(read_points(dir / "c.ply").size(), 20000u);
  const Curves gt = read_curves(dir / "gt.obj");
  EXPECT_GT(gt.spacing, 0.0);

  ASSERT_EQ(run_cli("detect c.ply -o lines.obj --quiet", dir).exit_code, 0);
  const CliResult e = run_cli("eval lines.obj gt.obj --json", dir);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const nlohmann::json j = nlohmann::json::parse(e.out);
  EXPECT_GE(j["f1"].get<double>(), 0.95) << e.out;
  EXPECT_DOUBLE_EQ(j["ambiguous_length"].get<double>(), 0.0);
}

TEST(SampleCli, StlSoupIsWeldedAndTheRepairSaid) {
  TempDir dir;
  // Two triangles of the unit square, stored apart as STL does, plus a duplicate: the
  // square's border is one closed loop once welded.
  std::string stl = "solid s\n";
  auto facet = [&](const char* a, const char* b, const char* c) {
    stl += std::string("facet normal 0 0 1\nouter loop\nvertex ") + a + "\nvertex " + b + "\nvertex " + c +
           "\nendloop\nendfacet\n";
  };
  facet("0 0 0", "1 0 0", "1 1 0");
  facet("0 0 0", "1 1 0", "0 1 0");
  facet("1 1 0", "0 0 0", "1 0 0");
  stl += "endsolid s\n";
  write(dir / "sq.stl", stl);
  const CliResult s = run_cli("sample sq.stl -o c.ply --gt gt.ply --points 100", dir);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.out.find("welded 5 coincident vertices, dropped 0 degenerate and 1 duplicate triangles"),
            std::string::npos)
      << s.out;
  const Curves gt = read_curves(dir / "gt.ply");
  ASSERT_EQ(gt.curves.size(), 1u);
  EXPECT_EQ(gt.curves[0].kind, CurveKind::border);
  EXPECT_TRUE(gt.curves[0].closed);
}

TEST(SampleCli, NonManifoldEdgeIsAWarningNotAnError) {
  TempDir dir;
  write(dir / "fin.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n0.5 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  const CliResult s = run_cli("sample fin.off -o c.ply --gt gt.obj --points 100", dir);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(count_lines(s.err), 1) << s.err;
  EXPECT_NE(s.err.find("warning: fin.off: 1 non-manifold edges"), std::string::npos) << s.err;
}

TEST(SampleCli, BadMeshesExitTwoWithOneLineAndNoOutput) {
  TempDir dir;
  std::string cut(84 + 50 * 2 - 7, '\0');
  const std::uint32_t two = 2;
  std::memcpy(cut.data() + 80, &two, 4);
  struct Case {
    const char* name;
    std::string text;
    const char* needle;
  };
  const Case cases[] = {
      {"empty.off", "", "empty"},
      {"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "non-finite"},
      {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "out of range"},
      {"cut.stl", cut, "truncated binary STL"},
      {"flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "no triangle left"},
  };
  for (const Case& c : cases) {
    write(dir / c.name, c.text);
    const CliResult r = run_cli(std::string("sample ") + c.name + " -o out.ply --gt out.obj", dir);
    EXPECT_EQ(r.exit_code, 2) << c.name;
    EXPECT_EQ(count_lines(r.err), 1) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.name), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.ply")) << c.name;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.obj")) << c.name;
  }
}

TEST(SampleCli, BadOptionsExitTwo) {
  TempDir dir;
  write(dir / "cube.obj", cube_obj(1));
  for (const char* args : {"--points 5", "--noise -1", "--sampling laser", "--sharp-angle 0", "--ambiguous-angle 40"}) {
    const CliResult r = run_cli(std::string("sample cube.obj -o out.ply ") + args, dir);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.ply")) << args;
  }
}

// --scan: a cube seen from three positions above, scanned, detected and scored with its border:
// the bottom face unseen, its square is border in the ground truth and in the lines.
TEST(SampleCli, CubeScannedFromAboveHasItsBottomSquareAsBorder) {
  TempDir dir;
  write(dir / "cube.obj", cube_obj(2));
  write(dir / "eyes.xyz", "3 0.5 3\n-1 3.1 3\n-1 -2.1 3\n");
  const CliResult s = run_cli("sample cube.obj -o c.ply --gt gt.obj --points 30000 --scan-positions eyes.xyz", dir);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.out.find("scan: 3 views"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("ground truth sharp 8.0000"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("border 4.0000"), std::string::npos) << s.out;
  ASSERT_EQ(run_cli("detect c.ply -o lines.obj --quiet", dir).exit_code, 0);
  const CliResult e = run_cli("eval lines.obj gt.obj --json", dir);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const nlohmann::json j = nlohmann::json::parse(e.out);
  EXPECT_GE(j["f1"].get<double>(), 0.9) << e.out;  // sharp and border together
}

TEST(SampleCli, BadScanOptionsExitTwoWithOneLine) {
  TempDir dir;
  write(dir / "cube.obj", cube_obj(1));
  write(dir / "two.xyz", "3 3 3\n-3 -3 3\n");
  for (const char* args : {"--scan 0", "--scan 100", "--scan 3 --noise 0.1", "--scan 3 --sampling scanner",
                           "--scan 3 --mixed-pixels 0.5", "--scan 3 --range-noise -1", "--scan 3 --max-incidence 95",
                           "--scan 3 --scan-distance 0.5", "--scan 3 --scan-positions two.xyz",
                           "--scan-positions missing.xyz"}) {
    std::filesystem::remove(dir / "out.ply");
    const CliResult r = run_cli(std::string("sample cube.obj -o out.ply ") + args, dir);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.ply")) << args;
  }
}

// The outputs are checked as detect's are (app::OutputSet): never the mesh itself, nothing
// written when one of them cannot be.
TEST(SampleCli, OutputThatIsTheMeshOrAFolderIsRefusedAndNothingWritten) {
  TempDir dir;
  const std::string mesh = cube_obj(1);
  write(dir / "cube.obj", mesh);
  std::filesystem::create_directory(dir / "gt.obj");
  for (const char* args : {"-o c.ply --gt ./cube.obj", "-o c.ply --gt gt.obj"}) {
    const CliResult r = run_cli(std::string("sample cube.obj ") + args, dir);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "c.ply")) << args;
    std::ifstream f(dir / "cube.obj", std::ios::binary);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(f), {}), mesh) << args;
  }
}

}  // namespace
}  // namespace sharplines
