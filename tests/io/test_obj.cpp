#include "io/io_test_util.hpp"
#include "sharplines/io.hpp"

using namespace sharplines;
using sharplines::test::TempDir;

TEST(ObjRead, VertexLinesOnlyWithOptionalWAndColour) {
  TempDir dir;
  test::write_file(dir / "m.OBJ",
                   "# Blender\nmtllib m.mtl\no Cube\nv 0.5 -1.25 2\nvt 0.1 0.2\nvn 0 0 1\n"
                   "v 3.75 0 -4.5 1.0\r\nv -6.125 7.5 8.25 0.2 0.4 0.6\nf 1 2 3\nl 1 2\nvp 0.5\n");
  EXPECT_EQ(read_points(dir / "m.OBJ").points,
            (std::vector<Vec3>{{0.5, -1.25, 2.0}, {3.75, 0.0, -4.5}, {-6.125, 7.5, 8.25}}));
}

TEST(ObjRead, BadVertexLineNamesItsLine) {
  TempDir dir;
  test::write_file(dir / "b.obj", "v 1 2 3\nf 1 1 1\nv 1 2\n");
  test::expect_input_error([&] { read_points(dir / "b.obj"); }, "line 3");
}

TEST(ObjRead, NoVertexLinesMeansNoPoints) {
  TempDir dir;
  test::write_file(dir / "n.obj", "# only faces\nf 1 2 3\n");
  test::expect_input_error([&] { read_points(dir / "n.obj"); }, "no points");
}

TEST(ObjRead, CurvesFileReadsAsItsVertices) {
  TempDir dir;
  Curves c;
  c.positions = {{1, 2, 3}, {4, 5, 6}};
  c.curves.push_back(Curve{{0, 1}, false, CurveKind::sharp});
  write_curves(dir / "c.obj", c);
  EXPECT_EQ(read_points(dir / "c.obj").points, c.positions);
}
