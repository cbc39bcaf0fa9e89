// The renderer, checked on pixels: sizes, a cube seen from known views (edge pixels carry
// the line colour, face centres do not, hidden edges stay hidden), PNG round trip, text,
// sheets.
#include "sharplines/error.hpp"
#include "sharplines/render.hpp"
#include "sharplines/synth.hpp"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <filesystem>
#include <limits>
#include <utility>
#include <unistd.h>

namespace sharplines {
namespace {

const std::vector<Vec3>& cube_corners() {
  static const std::vector<Vec3> c = [] {
    std::vector<Vec3> v;
    for (int i = 0; i < 8; ++i) v.emplace_back(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
    return v;
  }();
  return c;
}

// The 12 edges of [-0.5,0.5]^3 as corner pairs differing in one bit.
std::vector<std::pair<int, int>> cube_edges() {
  std::vector<std::pair<int, int>> e;
  for (int a = 0; a < 8; ++a)
    for (int bit : {1, 2, 4})
      if (!(a & bit)) e.emplace_back(a, a | bit);
  return e;
}

Scene cube_scene(bool with_lines) {
  static const SynthShape cube = generate_shape("cube", {.points = 15206, .seed = 7});
  Scene s;
  s.points = cube.cloud.points;
  s.normals = cube.normals;
  if (with_lines)
    for (const auto& [a, b] : cube_edges()) s.segments.push_back({cube_corners()[a], cube_corners()[b], CurveKind::sharp});
  return s;
}

RenderOptions options(const std::string& view, int w = 400, int h = 300) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.view = parse_view(view);
  return o;
}

Rgb pixel_at(const Image& im, const Camera& cam, const Vec3& p) {
  const Vec3 s = cam.project(p);
  return im.at(static_cast<int>(s.x()), static_cast<int>(s.y()));
}

TEST(Render, ImageHasTheRequestedSize) {
  const Image im = render(cube_scene(true), options("iso", 321, 123));
  EXPECT_EQ(im.width, 321);
  EXPECT_EQ(im.height, 123);
  EXPECT_EQ(im.rgb.size(), 321u * 123u * 3u);
}

TEST(Render, FramingPutsTheCubeInsideTheMargin) {
  const RenderOptions o = options("front", 400, 300);
  const Camera cam = Camera::framed(cube_corners(), o);
  // Front view: the cube is a unit square; the height limits: 300 - 2 * 0.05 * 300 = 270 px.
  EXPECT_NEAR(cam.scale, 270.0, 1e-9);
  EXPECT_NEAR(cam.project(Vec3(-0.5, -0.5, 0.5)).x(), 200 - 135, 1e-9);
  EXPECT_NEAR(cam.project(Vec3(-0.5, -0.5, 0.5)).y(), 15, 1e-9);
  EXPECT_NEAR(cam.project(Vec3(0.5, -0.5, -0.5)).y(), 285, 1e-9);
}

// Iso view from (1,-1,1): faces x=+0.5, y=-0.5, z=+0.5 are seen; the three edges at the
// hidden corner (-0.5, 0.5, -0.5) are not, and they project right through the face centres.
TEST(Render, IsoCubeEdgesCarryTheLineColourAndFaceCentresDoNot) {
  const RenderOptions o = options("iso");
  const Camera cam = Camera::framed(cube_corners(), o);
  const Image im = render(cube_scene(true), o, cam);
  const Vec3 hidden(-0.5, 0.5, -0.5);
  int visible_edges = 0;
  for (const auto& [a, b] : cube_edges()) {
    const Vec3 pa = cube_corners()[a], pb = cube_corners()[b];
    if ((pa - hidden).norm() < 1e-9 || (pb - hidden).norm() < 1e-9) continue;
    ++visible_edges;
    for (double t = 0.1; t < 0.95; t += 0.1)
      EXPECT_EQ(pixel_at(im, cam, pa + t * (pb - pa)), o.sharp_colour) << "edge " << a << "-" << b << " t " << t;
  }
  EXPECT_EQ(visible_edges, 9);
  for (const Vec3& centre : {Vec3(0.5, 0, 0), Vec3(0, -0.5, 0), Vec3(0, 0, 0.5)}) {
    const Rgb c = pixel_at(im, cam, centre);
    EXPECT_NE(c, o.sharp_colour);
    EXPECT_NE(c, o.background);
    EXPECT_EQ(c[0], c[1]);  // grey points, shaded: no trace of red
    EXPECT_EQ(c[1], c[2]);
  }
}

TEST(Render, FrontCubeOutlineIsLinedAndItsCentreIsNot) {
  const RenderOptions o = options("front");
  const Camera cam = Camera::framed(cube_corners(), o);
  const Image im = render(cube_scene(true), o, cam);
  for (double t = 0.05; t < 1.0; t += 0.05) {
    EXPECT_EQ(pixel_at(im, cam, Vec3(-0.5 + t, -0.5, 0.5)), o.sharp_colour);   // top edge
    EXPECT_EQ(pixel_at(im, cam, Vec3(0.5, -0.5, -0.5 + t)), o.sharp_colour);   // right edge
  }
  const Rgb c = pixel_at(im, cam, Vec3(0, -0.5, 0));
  EXPECT_NE(c, o.sharp_colour);
  EXPECT_NE(c, o.background);
  // Outside the square: background.
  EXPECT_EQ(im.at(5, 5), o.background);
}

TEST(Render, BorderAndAmbiguousLinesHaveTheirOwnColours) {
  const RenderOptions o = options("front");
  const Camera cam = Camera::framed(cube_corners(), o);
  for (const auto& [kind, colour] : {std::pair{CurveKind::border, o.border_colour},
                                     std::pair{CurveKind::ambiguous, o.ambiguous_colour}}) {
    Scene s = cube_scene(false);
    s.segments.push_back({Vec3(-0.5, -0.5, 0.5), Vec3(0.5, -0.5, 0.5), kind});
    EXPECT_EQ(pixel_at(render(s, o, cam), cam, Vec3(0, -0.5, 0.5)), colour) << to_string(kind);
    EXPECT_NE(colour, o.sharp_colour);
  }
  EXPECT_NE(o.ambiguous_colour, o.border_colour);
}

TEST(Render, NoLinesRendersThePointsAlone) {
  const RenderOptions o = options("iso");
  const Camera cam = Camera::framed(cube_corners(), o);
  const Image lines = render(cube_scene(true), o, cam);
  const Image points = render(cube_scene(false), o, cam);
  std::size_t red = 0, differing = 0;
  for (int y = 0; y < points.height; ++y)
    for (int x = 0; x < points.width; ++x) {
      const Rgb c = points.at(x, y);
      red += c[0] != c[1] || c[1] != c[2];
      differing += c != lines.at(x, y);
    }
  EXPECT_EQ(red, 0u);        // every pixel grey or white: nothing but shaded points
  EXPECT_GT(differing, 0u);  // and the lines did change pixels in the other image
  // Lines drawn only where lines are: a pixel far from every edge is the same in both.
  const Vec3 s = cam.project(Vec3(0.5, 0.1, 0.1));
  EXPECT_EQ(points.at(int(s.x()), int(s.y())), lines.at(int(s.x()), int(s.y())));
}

TEST(Render, ColoursAreUsedWhenGiven) {
  Scene s = cube_scene(false);
  s.colours.assign(s.points.size(), Rgb{0, 200, 0});
  const RenderOptions o = options("front");
  const Camera cam = Camera::framed(cube_corners(), o);
  const Rgb c = pixel_at(render(s, o, cam), cam, Vec3(0, -0.5, 0));
  EXPECT_EQ(c[0], 0);
  EXPECT_GT(c[1], 0);
  EXPECT_EQ(c[2], 0);
}

// A segment running far off screen is drawn where it is on screen; NaN points and segments
// are skipped (under UBSan this also checks that no coordinate overflows an int).
TEST(Render, FarAndNonFiniteInputsAreClippedOrSkipped) {
  Scene s = cube_scene(false);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.points.push_back(Vec3(nan, 0, 0));
  s.normals.push_back(Vec3(0, 0, 1));
  s.segments.push_back({Vec3(-0.5, -0.5, 0.5), Vec3(1e15, -0.5, 0.5), CurveKind::sharp});
  s.segments.push_back({Vec3(nan, 0, 0), Vec3(0, 0, 0), CurveKind::border});
  const RenderOptions o = options("front");
  const Camera cam = Camera::framed(cube_corners(), o);
  const Image im = render(s, o, cam);
  EXPECT_EQ(pixel_at(im, cam, Vec3(0, -0.5, 0.5)), o.sharp_colour);
  EXPECT_EQ(pixel_at(im, cam, Vec3(0.6, -0.5, 0.5)), o.sharp_colour);  // beyond the cube, still on screen
  for (std::size_t i = 0; i < im.rgb.size(); i += 3)
    ASSERT_FALSE(Rgb({im.rgb[i], im.rgb[i + 1], im.rgb[i + 2]}) == o.border_colour);
}

TEST(Render, EmptySceneIsBackground) {
  const Image im = render(Scene{}, options("iso", 32, 16));
  for (std::uint8_t v : im.rgb) ASSERT_EQ(v, 255);
}

TEST(ParseView, NamedViewsAndAngles) {
  EXPECT_DOUBLE_EQ(parse_view("front").azimuth, 0);
  EXPECT_DOUBLE_EQ(parse_view("right").azimuth, 90);
  EXPECT_DOUBLE_EQ(parse_view("top").elevation, 90);
  EXPECT_DOUBLE_EQ(parse_view("bottom").elevation, -90);
  const View v = parse_view("30,-12.5");
  EXPECT_DOUBLE_EQ(v.azimuth, 30);
  EXPECT_DOUBLE_EQ(v.elevation, -12.5);
  for (const char* bad : {"", "sideways", "30", "30,", "30,91", "a,b", "1,2,3"})
    EXPECT_THROW(parse_view(bad), InputError) << bad;
}

TEST(ParseView, TopViewHasXRightAndYUp) {
  RenderOptions o = options("top", 100, 100);
  const Camera cam = Camera::framed(cube_corners(), o);
  EXPECT_GT(cam.project(Vec3(0.5, 0, 0)).x(), cam.project(Vec3(-0.5, 0, 0)).x());
  EXPECT_LT(cam.project(Vec3(0, 0.5, 0)).y(), cam.project(Vec3(0, -0.5, 0)).y());
  EXPECT_GT(cam.project(Vec3(0, 0, 0.5)).z(), cam.project(Vec3(0, 0, -0.5)).z());
}

TEST(ParseSize, WidthByHeight) {
  EXPECT_EQ(parse_size("640x480"), (std::array<int, 2>{640, 480}));
  for (const char* bad : {"640", "640x", "x480", "10x10", "640x480x2", "-640x480", "99999x10"})
    EXPECT_THROW(parse_size(bad), InputError) << bad;
}

TEST(Png, RoundTripGivesTheSamePixels) {
  const Image im = render(cube_scene(true), options("iso", 97, 61));
  const auto dir = std::filesystem::temp_directory_path() / ("sharplines_render_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "cube.png";
  write_png(file, im);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);  // no temporary left
  int w = 0, h = 0, comp = 0;
  unsigned char* data = stbi_load(file.c_str(), &w, &h, &comp, 3);
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(w, 97);
  EXPECT_EQ(h, 61);
  EXPECT_TRUE(std::equal(im.rgb.begin(), im.rgb.end(), data));
  stbi_image_free(data);
  std::filesystem::remove_all(dir);
  EXPECT_THROW(write_png(dir / "missing" / "x.png", im), InputError);
}

TEST(Text, DrawsInsideItsBoxInItsColour) {
  Image im(200, 40, {255, 255, 255});
  const int w = draw_text(im, 10, 5, "G_all 12", {0, 0, 255}, 2);
  EXPECT_EQ(w, text_width("G_all 12", 2));
  EXPECT_GT(w, 0);
  std::size_t inked = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (im.at(x, y) != Rgb{255, 255, 255}) {
        ++inked;
        EXPECT_EQ(im.at(x, y), (Rgb{0, 0, 255}));
        EXPECT_GE(x, 10);
        EXPECT_LT(x, 10 + w);
        EXPECT_GE(y, 5);
      }
  EXPECT_GT(inked, 50u);
  Image blank(20, 20, {1, 2, 3});
  EXPECT_EQ(draw_text(blank, 0, 0, "", {0, 0, 0}), 0);
  for (std::size_t i = 0; i < blank.rgb.size(); i += 3) ASSERT_EQ(blank.rgb[i], 1);
}

TEST(Tile, PlacesPanelsInRows) {
  std::vector<Image> panels;
  for (std::uint8_t i = 0; i < 5; ++i) panels.emplace_back(4, 3, Rgb{i, i, i});
  const Image sheet = tile(panels, 3, {9, 9, 9});
  EXPECT_EQ(sheet.width, 12);
  EXPECT_EQ(sheet.height, 6);
  EXPECT_EQ(sheet.at(0, 0), (Rgb{0, 0, 0}));
  EXPECT_EQ(sheet.at(11, 2), (Rgb{2, 2, 2}));
  EXPECT_EQ(sheet.at(4, 5), (Rgb{4, 4, 4}));
  EXPECT_EQ(sheet.at(11, 5), (Rgb{9, 9, 9}));  // the sixth slot is empty
}

// A square of four small clusters joined by edges, and one large cluster joined to them:
// G_all's and G_extended's panels must show the square but not the spokes to the large
// cluster; the later panels show both.
TEST(PipelineSheet, SixPanelsAndGAllGExtendedShowOnlySmallSmallEdges) {
  ClusterGraph g;
  for (const Vec3& p : {Vec3(-0.5, -0.5, 0.5), Vec3(0.5, -0.5, 0.5), Vec3(0.5, -0.5, -0.5), Vec3(-0.5, -0.5, -0.5)})
    g.add_vertex(p, 1);
  const std::uint32_t big = g.add_vertex(Vec3(0, -0.5, 0), 100, true);
  for (std::uint32_t i = 0; i < 4; ++i) g.add_edge(i, (i + 1) % 4), g.add_edge(i, big);
  const std::vector<std::string> names{"G_all", "G_extended", "G_pruned_mst", "G_pruned_branches", "G_closed", "G_smooth"};
  const std::vector<ClusterGraph> stages(6, g);
  Scene cube = cube_scene(false);
  const std::vector<Rgb> colours(cube.points.size(), Rgb{0, 200, 0});
  RenderOptions o = options("front", 900, 600);
  const Image sheet = pipeline_sheet(cube.points, cube.normals, colours, stages, names, Vec3::Zero(), o);
  EXPECT_EQ(sheet.width, 900);
  EXPECT_EQ(sheet.height, 600);
  auto count_red = [&](int panel) {
    std::size_t red = 0, green = 0;
    const int ox = panel % 3 * 300, oy = panel / 3 * 300;
    for (int y = oy; y < oy + 300; ++y)
      for (int x = ox; x < ox + 300; ++x) {
        const Rgb c = sheet.at(x, y);
        red += c[0] > c[1] + 30 && c[0] > c[2] + 30;  // antialiased lines: reddish
        green += c[0] == 0 && c[1] > 0 && c[2] == 0;
      }
    return std::pair{red, green};
  };
  EXPECT_EQ(count_red(0).first, 0u);  // segmentation: points in their colours, no lines
  EXPECT_GT(count_red(0).second, 1000u);
  // G_all and G_extended without the four spokes have fewer line pixels than G_pruned_mst
  // (the same graph here) with them.
  const auto all = count_red(1), mst = count_red(3);
  EXPECT_GT(all.first, 100u);
  EXPECT_EQ(count_red(2).first, all.first);
  EXPECT_GT(mst.first, all.first + 100);
  EXPECT_EQ(mst.second, 0u);  // graph panels draw the points grey
  EXPECT_EQ(count_red(5).first, mst.first);  // G_closed / G_smooth: same graph drawn
}

}  // namespace
}  // namespace sharplines
