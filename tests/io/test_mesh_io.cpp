// read_mesh on small hand-written files of every format.
#include "io/io_test_util.hpp"

#include "sharplines/mesh.hpp"

#include "io/io_util.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

namespace sharplines {
namespace {

using test::expect_input_error;
using test::TempDir;
using test::write_file;
using Tri = std::array<std::uint32_t, 3>;

// The unit square z = 0 as two triangles (0 1 2) (0 2 3), in each format.
const std::vector<Vec3> kSquare = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};

std::string binary_stl(const std::vector<std::array<Vec3, 3>>& triangles, std::size_t pad = 0) {
  std::string out(80, ' ');
  std::memcpy(out.data(), "solid but binary", 16);  // the word "solid" must not fool the reader
  const auto n = static_cast<std::uint32_t>(triangles.size());
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : triangles) {
    const float normal[3] = {0, 0, 1};
    out.append(reinterpret_cast<const char*>(normal), 12);
    for (const Vec3& p : t) {
      const float xyz[3] = {float(p.x()), float(p.y()), float(p.z())};
      out.append(reinterpret_cast<const char*>(xyz), 12);
    }
    out.append(2, '\0');
  }
  out.append(pad, '\0');
  return out;
}

TEST(ReadMesh, OffQuadsFanTriangulatedAndCommentsSkipped) {
  TempDir dir;
  write_file(dir / "m.off",
             "OFF\n# a comment\n4 1 0\n0 0 0\n1 0 0\n1 1 0  # trailing comment\n0 1 0\n4 0 1 2 3 255 0 0\n");
  const TriangleMesh m = read_mesh(dir / "m.off");
  EXPECT_EQ(m.positions, kSquare);
  EXPECT_EQ(m.triangles, (std::vector<Tri>{{0, 1, 2}, {0, 2, 3}}));
}

TEST(ReadMesh, OffCountsOnTheMagicLineAndColouredVertices) {
  TempDir dir;
  write_file(dir / "m.off", "COFF 3 1 0\n0 0 0 255 0 0 255\n1 0 0 255 0 0 255\n0 1 0 255 0 0 255\n3 0 1 2\n");
  const TriangleMesh m = read_mesh(dir / "m.off");
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[2], Vec3(0, 1, 0));
  EXPECT_EQ(m.triangles, (std::vector<Tri>{{0, 1, 2}}));
}

TEST(ReadMesh, AsciiAndBinaryStlGiveIdenticalMeshes) {
  TempDir dir;
  write_file(dir / "a.stl",
             "solid square\n"
             "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n      vertex 1 1 0\n"
             "    endloop\n  endfacet\n"
             "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 1 0\n      vertex 0 1 0\n"
             "    endloop\n  endfacet\n"
             "endsolid square\n");
  write_file(dir / "b.stl", binary_stl({{kSquare[0], kSquare[1], kSquare[2]}, {kSquare[0], kSquare[2], kSquare[3]}}));
  const TriangleMesh a = read_mesh(dir / "a.stl"), b = read_mesh(dir / "b.stl");
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.triangles, b.triangles);
  // STL stores each triangle on its own: 6 corners, welded later by repair_mesh.
  EXPECT_EQ(a.positions.size(), 6u);
  EXPECT_EQ(a.triangles, (std::vector<Tri>{{0, 1, 2}, {3, 4, 5}}));
}

TEST(ReadMesh, ObjQuadsNegativeIndicesAndTextureNormalSlots) {
  TempDir dir;
  write_file(dir / "m.obj",
             "# square\nmtllib x.mtl\no square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
             "usemtl a\ns off\nf -4/1/1 -3/1/1 -2/1/1 -1/1/1\nf 1//1 2//1 3//1\nf 1/1 3/1 4/1\n");
  const TriangleMesh m = read_mesh(dir / "m.obj");
  EXPECT_EQ(m.positions, kSquare);
  EXPECT_EQ(m.triangles, (std::vector<Tri>{{0, 1, 2}, {0, 2, 3}, {0, 1, 2}, {0, 2, 3}}));
}

TEST(ReadMesh, PlyAsciiFacesWithOtherProperties) {
  TempDir dir;
  write_file(dir / "m.ply",
             "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
             "property uchar red\nelement face 1\nproperty uchar flags\nproperty list uchar int vertex_indices\n"
             "property list uchar float texcoord\nend_header\n"
             "0 0 0 1\n1 0 0 2\n1 1 0 3\n0 1 0 4\n7 4 0 1 2 3 2 0.5 0.5\n");
  const TriangleMesh m = read_mesh(dir / "m.ply");
  EXPECT_EQ(m.positions, kSquare);
  EXPECT_EQ(m.triangles, (std::vector<Tri>{{0, 1, 2}, {0, 2, 3}}));
}

TEST(ReadMesh, PlyBinaryBigEndianVertexIndexUint) {
  TempDir dir;
  std::string s =
      "ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
      "property double z\nelement face 2\nproperty list uint8 uint32 vertex_index\nend_header\n";
  auto be = [&](const void* p, std::size_t n) {
    const char* c = static_cast<const char*>(p);
    for (std::size_t i = 0; i < n; ++i) s += c[n - 1 - i];
  };
  for (const Vec3& p : kSquare)
    for (int k = 0; k < 3; ++k) be(&p[k], 8);
  for (const Tri& t : std::vector<Tri>{{0, 1, 2}, {0, 2, 3}}) {
    s += char(3);
    for (std::uint32_t v : t) be(&v, 4);
  }
  write_file(dir / "m.ply", s);
  const TriangleMesh m = read_mesh(dir / "m.ply");
  EXPECT_EQ(m.positions, kSquare);
  EXPECT_EQ(m.triangles, (std::vector<Tri>{{0, 1, 2}, {0, 2, 3}}));
}

TEST(ReadMesh, BadFilesNameTheProblem) {
  TempDir dir;
  write_file(dir / "empty.obj", "");
  expect_input_error([&] { read_mesh(dir / "empty.obj"); }, "empty");
  write_file(dir / "nofaces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  expect_input_error([&] { read_mesh(dir / "nofaces.obj"); }, "no triangles");
  write_file(dir / "nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_input_error([&] { read_mesh(dir / "nan.obj"); }, "non-finite");
  write_file(dir / "range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  expect_input_error([&] { read_mesh(dir / "range.obj"); }, "out of range");
  write_file(dir / "range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  expect_input_error([&] { read_mesh(dir / "range.off"); }, "out of range");
  write_file(dir / "short.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_input_error([&] { read_mesh(dir / "short.off"); }, "truncated");
  write_file(dir / "inf.stl", binary_stl({{Vec3(0, 0, 0), Vec3(1e300, 0, 0), Vec3(0, 1, 0)}}));
  expect_input_error([&] { read_mesh(dir / "inf.stl"); }, "non-finite");
  std::string cut = binary_stl({{kSquare[0], kSquare[1], kSquare[2]}, {kSquare[0], kSquare[2], kSquare[3]}});
  cut.resize(cut.size() - 20);
  write_file(dir / "cut.stl", cut);
  expect_input_error([&] { read_mesh(dir / "cut.stl"); }, "truncated binary STL");
  write_file(dir / "loop.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n");
  expect_input_error([&] { read_mesh(dir / "loop.stl"); }, "truncated");
  write_file(dir / "cut.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_input_error([&] { read_mesh(dir / "cut.ply"); }, "truncated");
  write_file(dir / "points.ply",
             "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
             "end_header\n0 0 0\n");
  expect_input_error([&] { read_mesh(dir / "points.ply"); }, "no face element");
  write_file(dir / "m.xyz", "0 0 0\n");
  expect_input_error([&] { read_mesh(dir / "m.xyz"); }, "unknown mesh format");
  expect_input_error([&] { read_mesh(dir / "missing.off"); }, "missing.off");
}


// STL as point input: each distinct corner once, even with a NaN corner between two copies of
// a point (fuzz_mesh found a NaN breaking the sort's order, which left both copies).
TEST(ReadMesh, StlPointsAreEachDistinctCornerOnceWithNaNCornersAround) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), bad(nan, 0, 0), negative_zero(-0.0, 0, 0);
  const std::string stl = binary_stl({{a, bad, b}, {c, a, bad}, {b, negative_zero, c}});
  const auto raw = io_detail::read_mesh_points(stl, "t.stl", ".stl", {});
  std::size_t copies_of_a = 0, nans = 0;
  for (const Vec3& p : raw.points) {
    copies_of_a += p == a;  // -0 is 0: the same position
    nans += std::isnan(p.x());
  }
  EXPECT_EQ(copies_of_a, 1u);
  EXPECT_LE(nans, 1u);
  EXPECT_EQ(raw.points.size(), 3u + nans);
}

}  // namespace
}  // namespace sharplines
