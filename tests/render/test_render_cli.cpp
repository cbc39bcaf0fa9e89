// `sharplines render` as a user runs it: PNG of the requested size, an empty lines file
// gives the points alone, the cube's edges land on their projected pixels, bad options
// exit 2 without writing.
#include "e2e/cli.hpp"

#include "sharplines/render.hpp"
#include "sharplines/synth.hpp"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <fstream>

namespace sharplines {
namespace {

using test::run_cli;
using test::TempDir;

struct Png {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  Rgb at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

Png load(const std::filesystem::path& p) {
  Png png;
  int comp = 0;
  unsigned char* data = stbi_load(p.c_str(), &png.width, &png.height, &comp, 3);
  if (data) png.rgb.assign(data, data + static_cast<std::size_t>(png.width) * png.height * 3), stbi_image_free(data);
  return png;
}

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(std::filesystem::exists(SHARPLINES_CLI)) << "the tool is not built: " << SHARPLINES_CLI;
    const SynthShape cube = generate_shape("cube", {.seed = 3});
    std::ofstream xyz(dir / "cube.xyz");
    for (const Vec3& p : cube.cloud.points) xyz << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    std::ofstream edges(dir / "edges.obj");
    for (int i = 0; i < 8; ++i) {
      corners.emplace_back(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
      edges << "v " << corners.back().x() << ' ' << corners.back().y() << ' ' << corners.back().z() << '\n';
    }
    for (int a = 0; a < 8; ++a)
      for (int bit : {1, 2, 4})
        if (!(a & bit)) edges << "l " << a + 1 << ' ' << (a | bit) + 1 << '\n', pairs.emplace_back(a, a | bit);
    std::ofstream(dir / "empty.obj") << "# sharplines feature lines\n";
  }
  TempDir dir;
  std::vector<Vec3> corners;
  std::vector<std::pair<int, int>> pairs;
};

TEST_F(RenderCli, EmptyLinesFileRendersThePointsAlone) {
  ASSERT_EQ(run_cli("render cube.xyz --lines empty.obj --view front --size 400x300 -o a.png", dir).exit_code, 0);
  ASSERT_EQ(run_cli("render cube.xyz --view front --size 400x300 -o b.png", dir).exit_code, 0);
  const Png a = load(dir / "a.png"), b = load(dir / "b.png");
  EXPECT_EQ(a.width, 400);
  EXPECT_EQ(a.height, 300);
  EXPECT_EQ(a.rgb, b.rgb);
  for (std::size_t i = 0; i < a.rgb.size(); i += 3)
    ASSERT_TRUE(a.rgb[i] == a.rgb[i + 1] && a.rgb[i + 1] == a.rgb[i + 2]) << "a coloured pixel at " << i / 3;
}

TEST_F(RenderCli, CubeEdgesLandOnTheirProjectedPixels) {
  ASSERT_EQ(run_cli("render cube.xyz --lines edges.obj --size 400x300 -o c.png", dir).exit_code, 0);
  const Png c = load(dir / "c.png");
  ASSERT_EQ(c.width, 400);
  RenderOptions o;
  o.width = 400, o.height = 300;
  // The tool frames on points and line ends: the line ends are the corners, around all points.
  const Camera cam = Camera::framed(corners, o);
  const Vec3 hidden(-0.5, 0.5, -0.5);  // the iso view's far corner
  for (const auto& [a, b] : pairs) {
    if ((corners[a] - hidden).norm() < 1e-9 || (corners[b] - hidden).norm() < 1e-9) continue;
    const Vec3 s = cam.project(0.5 * (corners[a] + corners[b]));
    EXPECT_EQ(c.at(int(s.x()), int(s.y())), o.sharp_colour) << a << "-" << b;
  }
  const Vec3 s = cam.project(Vec3(0, 0, 0.5));  // top face centre: points, not a line
  const Rgb centre = c.at(int(s.x()), int(s.y()));
  EXPECT_TRUE(centre[0] == centre[1] && centre[1] == centre[2] && centre[0] < 255);
}

TEST_F(RenderCli, LabelsColourThePointsByCluster) {
  ASSERT_EQ(run_cli("detect cube.xyz -o l.obj --labels lab.ply -q", dir).exit_code, 0);
  ASSERT_EQ(run_cli("render cube.xyz --lines l.obj --labels lab.ply --view front --size 400x300 -o e.png", dir).exit_code, 0);
  const Png e = load(dir / "e.png");
  RenderOptions o;
  o.width = 400, o.height = 300;
  o.view = parse_view("front");
  const Vec3 s = Camera::framed(corners, o).project(Vec3(0, -0.5, 0));
  const Rgb centre = e.at(int(s.x()), int(s.y()));  // the front face: one large cluster's hue
  EXPECT_FALSE(centre[0] == centre[1] && centre[1] == centre[2]);
  // A labels file with another point count is refused.
  std::ofstream(dir / "few.xyz") << "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n";
  const auto r = run_cli("render few.xyz --labels lab.ply -o f.png", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lab.ply"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "f.png"));
}

TEST_F(RenderCli, GtDrawsASecondPanelWithTheSameViewBesideTheFound) {
  // Found: nothing; ground truth: the cube's edges. Left half grey only, right half lined.
  ASSERT_EQ(run_cli("render cube.xyz --lines empty.obj --gt edges.obj --size 400x300 -o g.png", dir).exit_code, 0);
  const Png g = load(dir / "g.png");
  ASSERT_EQ(g.width, 400);
  ASSERT_EQ(g.height, 300);
  RenderOptions o;
  o.width = 200, o.height = 300;
  // Both panels framed on the points alone (not on one panel's lines), so they match.
  const Camera cam = Camera::framed(generate_shape("cube", {.seed = 3}).cloud.points, o);
  const Vec3 hidden(-0.5, 0.5, -0.5);
  int lined = 0;
  for (const auto& [a, b] : pairs) {
    if ((corners[a] - hidden).norm() < 1e-9 || (corners[b] - hidden).norm() < 1e-9) continue;
    const Vec3 s = cam.project(0.5 * (corners[a] + corners[b]));
    EXPECT_EQ(g.at(200 + int(s.x()), int(s.y())), o.sharp_colour) << a << "-" << b;
    const Rgb left = g.at(int(s.x()), int(s.y()));
    EXPECT_TRUE(left[0] == left[1] && left[1] == left[2]) << "a line in the found panel at " << a << "-" << b;
    ++lined;
  }
  EXPECT_EQ(lined, 9);
  // A missing GT file: exit 2, its name on stderr, no picture.
  const auto r = run_cli("render cube.xyz --gt nothing.obj -o h.png", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nothing.obj"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "h.png"));
}

TEST_F(RenderCli, BadViewExitsTwoAndWritesNothing) {
  const auto r = run_cli("render cube.xyz --view sideways -o d.png", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::count_lines(r.err), 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "d.png"));
}

}  // namespace
}  // namespace sharplines
