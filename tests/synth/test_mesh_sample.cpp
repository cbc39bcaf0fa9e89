// repair_mesh, mesh_feature_curves and sample_mesh on meshes whose answer is known exactly:
// tessellated cubes, capped cylinders, an open box, a fin.
#include "sharplines/error.hpp"
#include "sharplines/mesh_sample.hpp"
#include "sharplines/spacing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace sharplines {
namespace {

using Tri = std::array<std::uint32_t, 3>;

// The unit cube [0,1]^3, each face a grid of g x g quads cut into two triangles, faces
// oriented outwards; `skip_top` leaves out z = 1. Vertices are shared (welded already).
TriangleMesh grid_cube(int g, bool skip_top = false) {
  TriangleMesh m;
  std::map<std::array<int, 3>, std::uint32_t> index;
  auto vertex = [&](std::array<int, 3> c) {
    auto [it, added] = index.try_emplace(c, static_cast<std::uint32_t>(m.positions.size()));
    if (added) m.positions.emplace_back(double(c[0]) / g, double(c[1]) / g, double(c[2]) / g);
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      if (skip_top && axis == 2 && side == 1) continue;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int i = 0; i < g; ++i)
        for (int j = 0; j < g; ++j) {
          auto corner = [&](int di, int dj) {
            std::array<int, 3> c{};
            c[axis] = side * g;
            c[u] = i + di;
            c[v] = j + dj;
            return vertex(c);
          };
          const std::uint32_t a = corner(0, 0), b = corner(1, 0), c = corner(1, 1), d = corner(0, 1);
          // (u, v, axis) is right-handed, so a b c d runs counter-clockwise seen from +axis.
          if (side == 1) {
            m.triangles.push_back({a, b, c});
            m.triangles.push_back({a, c, d});
          } else {
            m.triangles.push_back({a, c, b});
            m.triangles.push_back({a, d, c});
          }
        }
    }
  return m;
}

// A capped cylinder of `sides` facets, radius r, z in [0, h]; caps fanned from their centres.
TriangleMesh cylinder(int sides, double r = 1.0, double h = 2.0) {
  TriangleMesh m;
  for (int i = 0; i < sides; ++i) {
    const double t = 2 * std::numbers::pi * i / sides;
    m.positions.emplace_back(r * std::cos(t), r * std::sin(t), 0.0);
    m.positions.emplace_back(r * std::cos(t), r * std::sin(t), h);
  }
  const auto bottom = static_cast<std::uint32_t>(m.positions.size());
  m.positions.emplace_back(0, 0, 0);
  m.positions.emplace_back(0, 0, h);
  const std::uint32_t top = bottom + 1;
  for (std::uint32_t i = 0; i < std::uint32_t(sides); ++i) {
    const std::uint32_t j = (i + 1) % sides;
    m.triangles.push_back({2 * i, 2 * j, 2 * j + 1});
    m.triangles.push_back({2 * i, 2 * j + 1, 2 * i + 1});
    m.triangles.push_back({bottom, 2 * j, 2 * i});
    m.triangles.push_back({top, 2 * i + 1, 2 * j + 1});
  }
  return m;
}

std::size_t count(const Curves& c, CurveKind kind) {
  return static_cast<std::size_t>(
      std::count_if(c.curves.begin(), c.curves.end(), [&](const Curve& x) { return x.kind == kind; }));
}

// Vertices where curves of any kind meet or end: degree != 2 counting curve ends.
std::size_t curve_ends(const Curves& c) {
  std::map<std::uint32_t, int> ends;
  for (const Curve& x : c.curves)
    if (!x.closed) ++ends[x.vertices.front()], ++ends[x.vertices.back()];
  return ends.size();
}

TEST(MeshFeatureCurves, TessellatedCubeHasTwelveEdgesOverEightCorners) {
  for (int g : {1, 3}) {
    const MeshFeatures f = mesh_feature_curves(grid_cube(g));
    EXPECT_EQ(count(f.curves, CurveKind::sharp), 12u) << g;
    EXPECT_EQ(count(f.curves, CurveKind::border), 0u);
    EXPECT_EQ(count(f.curves, CurveKind::ambiguous), 0u);  // the face diagonals are flat
    EXPECT_NEAR(f.curves.length(CurveKind::sharp), 12.0, 1e-12);
    EXPECT_EQ(curve_ends(f.curves), 8u);
    // Each edge is one polyline of g segments; corners are shared: 8 + 12 (g - 1) positions.
    for (const Curve& c : f.curves.curves) EXPECT_EQ(c.vertices.size(), std::size_t(g) + 1);
    EXPECT_EQ(f.curves.positions.size(), 8u + 12u * std::size_t(g - 1));
    EXPECT_EQ(f.non_manifold_edges, 0u);
  }
}

TEST(MeshFeatureCurves, InconsistentOrientationGivesTheSameAngles) {
  TriangleMesh m = grid_cube(2);
  for (std::size_t t = 0; t < m.triangles.size(); t += 3) std::swap(m.triangles[t][1], m.triangles[t][2]);
  const MeshFeatures f = mesh_feature_curves(m);
  EXPECT_EQ(count(f.curves, CurveKind::sharp), 12u);
  EXPECT_NEAR(f.curves.length(CurveKind::sharp), 12.0, 1e-12);
  EXPECT_EQ(count(f.curves, CurveKind::ambiguous), 0u);
}

TEST(MeshFeatureCurves, FineCylinderHasTwoClosedCirclesAndNothingElse) {
  const int n = 64;  // facets meet at 360/64 = 5.6 deg, below the ambiguous angle of 10
  const MeshFeatures f = mesh_feature_curves(cylinder(n));
  ASSERT_EQ(f.curves.curves.size(), 2u);
  const double perimeter = 2 * n * std::sin(std::numbers::pi / n);  // of the 64-gon, ~2 pi
  for (const Curve& c : f.curves.curves) {
    EXPECT_EQ(c.kind, CurveKind::sharp);
    EXPECT_TRUE(c.closed);
    EXPECT_EQ(c.vertices.size(), std::size_t(n));
  }
  EXPECT_NEAR(f.curves.length(), 2 * perimeter, 1e-9);
  EXPECT_NEAR(perimeter, 2 * std::numbers::pi, 0.01);
}

TEST(MeshFeatureCurves, CoarseCylinderFacetEdgesAreAmbiguous) {
  const int n = 16;  // 22.5 deg: between the ambiguous (10) and sharp (30) angles
  const MeshFeatures f = mesh_feature_curves(cylinder(n, 1.0, 2.0));
  EXPECT_EQ(count(f.curves, CurveKind::sharp), 2u);
  EXPECT_EQ(count(f.curves, CurveKind::ambiguous), std::size_t(n));
  EXPECT_NEAR(f.curves.length(CurveKind::ambiguous), 2.0 * n, 1e-12);
  for (const Curve& c : f.curves.curves) EXPECT_EQ(c.closed, c.kind == CurveKind::sharp);
  // With the sharp angle below 22.5 deg they are sharp creases, split at the circles.
  const MeshFeatures g = mesh_feature_curves(cylinder(n), {20.0, 10.0});
  EXPECT_EQ(count(g.curves, CurveKind::ambiguous), 0u);
  EXPECT_EQ(count(g.curves, CurveKind::sharp), std::size_t(3 * n));  // 16 sides + 2 x 16 arcs
}

TEST(MeshFeatureCurves, OpenBoxHasItsBorderSplitAtTheJunctions) {
  const MeshFeatures f = mesh_feature_curves(grid_cube(2, true));
  EXPECT_EQ(count(f.curves, CurveKind::sharp), 8u);
  EXPECT_NEAR(f.curves.length(CurveKind::sharp), 8.0, 1e-12);
  // Top corners have degree 3 in the sharp + border graph (two border sides, one edge).
  EXPECT_EQ(count(f.curves, CurveKind::border), 4u);
  EXPECT_NEAR(f.curves.length(CurveKind::border), 4.0, 1e-12);
}

TEST(MeshFeatureCurves, FlatSquareBorderIsOneClosedLoop) {
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  const MeshFeatures f = mesh_feature_curves(m);
  ASSERT_EQ(f.curves.curves.size(), 1u);
  EXPECT_EQ(f.curves.curves[0].kind, CurveKind::border);
  EXPECT_TRUE(f.curves.curves[0].closed);
  EXPECT_EQ(f.curves.curves[0].vertices.size(), 4u);
  EXPECT_NEAR(f.curves.length(), 4.0, 1e-12);
}

TEST(MeshFeatureCurves, FinOnAPlaneIsANonManifoldSharpEdge) {
  TriangleMesh m;
  // Two flat triangles sharing the edge 0-1, and a fin standing on it.
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const MeshFeatures f = mesh_feature_curves(m);
  EXPECT_EQ(f.non_manifold_edges, 1u);
  EXPECT_EQ(count(f.curves, CurveKind::sharp), 1u);
  EXPECT_NEAR(f.curves.length(CurveKind::sharp), 1.0, 1e-12);
  // Flat without the fin: the shared edge is in no group.
  m.triangles.pop_back();
  EXPECT_EQ(count(mesh_feature_curves(m).curves, CurveKind::sharp), 0u);
}

TEST(MeshFeatureCurves, FacesTriangulatedApartShareTheirEdge) {
  // Two faces at 90 degrees along the x axis from 0 to 3, triangulated apart as CAD exports
  // do: one has a vertex at x = 1 on the common line, the other at x = 2. Each vertex is a
  // T-junction in the other face's edge; split there, the line is one sharp edge.
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {0, 1, 0}, {3, 1, 0},  // face z = 0
                 {2, 0, 0}, {0, 0, 1}, {3, 0, 1}};                         // face y = 0
  m.triangles = {{0, 1, 3}, {1, 2, 4}, {1, 4, 3}, {0, 6, 5}, {5, 6, 7}, {5, 7, 2}};
  const MeshFeatures f = mesh_feature_curves(m);
  EXPECT_EQ(f.t_junctions, 2u);
  EXPECT_NEAR(f.curves.length(CurveKind::sharp), 3.0, 1e-12);
  EXPECT_NEAR(f.curves.length(CurveKind::border), 10.0, 1e-12);

  // The x = 2 vertex 1e-3 off the line (in its own face's plane) makes no T-junction, and
  // x = 1 is as far from the other face's edges: both sides stay border, 16 in all.
  m.positions[5] = Vec3(2, 0, 1e-3);
  const MeshFeatures g = mesh_feature_curves(m);
  EXPECT_EQ(g.t_junctions, 0u);
  EXPECT_EQ(count(g.curves, CurveKind::sharp), 0u);
  EXPECT_NEAR(g.curves.length(CurveKind::border), 16.0, 1e-5);
}

TEST(MeshFeatureCurves, ASliversOwnCornerIsNoTJunction) {
  // Its third corner lies within the tolerance of its longest edge; splitting that edge there
  // made triangles of two equal corners, and pieces the fuzzer's input split again without end
  // (tests/fuzz_corpus/mesh/stl_sliver_t_junction_loop).
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1e-7, 0}};
  m.triangles = {{0, 1, 2}};
  const MeshFeatures f = mesh_feature_curves(m);
  EXPECT_EQ(f.t_junctions, 0u);
  EXPECT_NEAR(f.curves.length(CurveKind::border), 2.0, 1e-6);
}

TEST(MeshFeatureCurves, CubeWithItsTopTriangulatedApartIsClosed) {
  // The open box and a top face of its own, a 2 x 2 grid whose edge midpoints lie inside the
  // box's top edges: 4 T-junctions, and the cube's 12 sharp edges with no border.
  TriangleMesh m = grid_cube(1, true);
  auto vertex = [&](const Vec3& p) {
    for (std::uint32_t v = 0; v < m.positions.size(); ++v)
      if (m.positions[v] == p) return v;
    m.positions.push_back(p);
    return static_cast<std::uint32_t>(m.positions.size() - 1);
  };
  std::uint32_t top[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) top[i][j] = vertex(Vec3(0.5 * i, 0.5 * j, 1.0));
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      m.triangles.push_back({top[i][j], top[i + 1][j], top[i + 1][j + 1]});
      m.triangles.push_back({top[i][j], top[i + 1][j + 1], top[i][j + 1]});
    }
  const MeshFeatures before = mesh_feature_curves(grid_cube(1, true));
  ASSERT_NEAR(before.curves.length(CurveKind::border), 4.0, 1e-12);
  const MeshFeatures f = mesh_feature_curves(m);
  EXPECT_EQ(f.t_junctions, 4u);
  EXPECT_EQ(count(f.curves, CurveKind::sharp), 12u);
  EXPECT_NEAR(f.curves.length(CurveKind::sharp), 12.0, 1e-12);
  EXPECT_EQ(count(f.curves, CurveKind::border), 0u);
}

TEST(MeshFeatureCurves, RefusesAnglesOutOfRange) {
  const TriangleMesh m = grid_cube(1);
  EXPECT_THROW(mesh_feature_curves(m, {0.0, 0.0}), InputError);
  EXPECT_THROW(mesh_feature_curves(m, {30.0, 40.0}), InputError);
  EXPECT_THROW(mesh_feature_curves(m, {200.0, 10.0}), InputError);
}

TEST(RepairMesh, WeldsSplitVerticesAndDropsDegenerateAndDuplicateTriangles) {
  // The cube as STL stores it: every triangle with its own three corners.
  const TriangleMesh shared = grid_cube(1);
  TriangleMesh soup;
  for (const Tri& t : shared.triangles) {
    const auto first = static_cast<std::uint32_t>(soup.positions.size());
    for (std::uint32_t v : t) soup.positions.push_back(shared.positions[v]);
    soup.triangles.push_back({first, first + 1, first + 2});
  }
  soup.triangles.push_back(soup.triangles[3]);                        // duplicate
  soup.triangles.push_back({soup.triangles[5][2], soup.triangles[5][1], soup.triangles[5][0]});  // reversed
  soup.triangles.push_back({0, 0, 1});                                 // repeated corner
  soup.positions.push_back(Vec3(2, 2, 2));                             // collinear with two
  soup.positions.push_back(Vec3(3, 3, 3));                             // cube corners
  soup.positions.push_back(Vec3(9, 9, 9));                             // unused
  const auto n = static_cast<std::uint32_t>(soup.positions.size());
  const std::uint32_t origin = 0;  // grid_cube's vertex 0 is (0,0,0), the first corner above
  ASSERT_EQ(soup.positions[origin], Vec3(0, 0, 0));
  soup.triangles.push_back({origin, n - 3, n - 2});                    // zero area

  const RepairedMesh r = repair_mesh(soup);
  EXPECT_EQ(r.repair.welded_vertices, 36u - 8u);
  EXPECT_EQ(r.repair.duplicate_triangles, 2u);
  EXPECT_EQ(r.repair.degenerate_triangles, 2u);
  EXPECT_EQ(r.repair.unused_vertices, 3u);
  EXPECT_EQ(r.mesh.positions.size(), 8u);
  EXPECT_EQ(r.mesh.triangles.size(), 12u);
  const MeshFeatures f = mesh_feature_curves(r.mesh);
  EXPECT_EQ(count(f.curves, CurveKind::sharp), 12u);
  EXPECT_NEAR(f.curves.length(), 12.0, 1e-12);
}

TEST(SampleMesh, PointsLieOnTheSurfaceSpreadByArea) {
  MeshSampleOptions o;
  o.points = 60'000;
  const MeshSample s = sample_mesh(grid_cube(2), o);
  ASSERT_EQ(s.cloud.size(), o.points);
  EXPECT_NEAR(s.area, 6.0, 1e-12);
  std::array<int, 6> per_face{};
  for (const Vec3& p : s.cloud.points) {
    // On the surface: one coordinate is 0 or 1 (up to rounding), the others inside.
    int face = -1;
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p[k], -1e-12);
      EXPECT_LE(p[k], 1 + 1e-12);
      if (std::abs(p[k]) < 1e-12) face = 2 * k;
      else if (std::abs(p[k] - 1) < 1e-12) face = 2 * k + 1;
    }
    ASSERT_GE(face, 0) << p.transpose();
    ++per_face[face];
  }
  // 10,000 expected on each face, binomial sd ~91: 5 sd.
  for (int c : per_face) EXPECT_NEAR(c, 10'000, 460);
  EXPECT_DOUBLE_EQ(s.spacing, mean_nearest_neighbour_distance(s.cloud.points));
  EXPECT_DOUBLE_EQ(s.ground_truth.spacing, s.spacing);
  EXPECT_EQ(count(s.ground_truth, CurveKind::sharp), 12u);
}

TEST(SampleMesh, SameSeedSameCloudAndNoiseMovesTheCleanPointsBySigma) {
  MeshSampleOptions o;
  o.points = 20'000;
  o.seed = 7;
  const TriangleMesh m = cylinder(32);
  const MeshSample a = sample_mesh(m, o), b = sample_mesh(m, o);
  EXPECT_EQ(a.cloud.points, b.cloud.points);
  o.noise = 0.5;
  const MeshSample noisy = sample_mesh(m, o);
  EXPECT_DOUBLE_EQ(noisy.spacing, a.spacing);  // s is of the clean points
  double sum2 = 0;
  for (std::size_t i = 0; i < a.cloud.size(); ++i) sum2 += (noisy.cloud.points[i] - a.cloud.points[i]).squaredNorm();
  const double sigma = std::sqrt(sum2 / (3.0 * double(a.cloud.size())));
  EXPECT_NEAR(sigma / (0.5 * a.spacing), 1.0, 0.02);  // 60,000 draws: sd of the estimate ~0.3%
  o.seed = 8;
  o.noise = 0;
  EXPECT_NE(sample_mesh(m, o).cloud.points, a.cloud.points);
}

TEST(SampleMesh, ScannerStripesVaryTheDensityThreefold) {
  MeshSampleOptions o;
  o.points = 40'000;
  o.sampling = Sampling::scanner;
  TriangleMesh plane;  // a large square, so that many stripes cross it
  plane.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  plane.triangles = {{0, 1, 2}, {0, 2, 3}};
  const MeshSample s = sample_mesh(plane, o);
  ASSERT_EQ(s.cloud.size(), o.points);
  // Points kept where the acceptance is high against where it is low.
  const double stripe = std::sqrt(1.0 / double(o.points));
  std::size_t high = 0, low = 0;
  for (const Vec3& p : s.cloud.points) {
    const double a = scanner_acceptance(p, stripe);
    high += a > 0.95;
    low += a < 0.38;
  }
  // Both bands cover the same share of the square (about 0.14 each), so the counts' ratio
  // is the density ratio: between 0.95/0.38 and 1/(1/3), measured 2.9.
  EXPECT_GT(double(high) / double(low), 2.5);
  EXPECT_LT(double(high) / double(low), 3.1);
}

TEST(SampleMesh, RefusesBadOptionsAndMeshesWithNothingLeft) {
  MeshSampleOptions o;
  o.points = 5;
  EXPECT_THROW(sample_mesh(grid_cube(1), o), InputError);
  o.points = 100;
  o.noise = -1;
  EXPECT_THROW(sample_mesh(grid_cube(1), o), InputError);
  o.noise = 0;
  TriangleMesh flat;
  flat.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}, {0, 0, 1}};
  try {
    sample_mesh(flat, o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no triangle left"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sharplines
