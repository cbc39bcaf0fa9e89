#include "io/io_test_util.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include "sharplines/error.hpp"
#include "sharplines/io.hpp"

using namespace sharplines;
using sharplines::test::TempDir;

namespace {

// A closed square (sharp), an open polyline (border), an open sharp line sharing a vertex,
// and an ambiguous crease.
Curves sample_curves() {
  Curves c;
  c.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.1, 0.2, 0.3}, {5e10, -1e-7, 1.0 / 3.0}};
  c.curves.push_back(Curve{{0, 1, 2, 3}, true, CurveKind::sharp});
  c.curves.push_back(Curve{{3, 4, 5}, false, CurveKind::border});
  c.curves.push_back(Curve{{5, 0}, false, CurveKind::sharp});
  c.curves.push_back(Curve{{4, 2, 1}, false, CurveKind::ambiguous});
  c.spacing = 0.1 + 0.2;  // not exactly 0.3: must survive printing
  return c;
}

void expect_same(const Curves& a, const Curves& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) EXPECT_EQ(a.positions[i], b.positions[i]) << i;
  ASSERT_EQ(a.curves.size(), b.curves.size());
  // Both formats may regroup curves by kind; compare as multisets keyed by content.
  auto key = [](const Curve& c) { return std::make_tuple(c.kind, c.closed, c.vertices); };
  std::vector<decltype(key(a.curves[0]))> ka, kb;
  for (const Curve& c : a.curves) ka.push_back(key(c));
  for (const Curve& c : b.curves) kb.push_back(key(c));
  std::sort(ka.begin(), ka.end());
  std::sort(kb.begin(), kb.end());
  EXPECT_EQ(ka, kb);
  EXPECT_EQ(a.spacing, b.spacing);
}

}  // namespace

TEST(CurvesIo, ObjRoundTripIsExact) {
  TempDir dir;
  const Curves c = sample_curves();
  write_curves(dir / "lines.obj", c);
  expect_same(c, read_curves(dir / "lines.obj"));
  EXPECT_EQ(dir.file_count(), 1u);  // no temporary file left behind
}

TEST(CurvesIo, PlyRoundTripIsExactInDouble) {
  TempDir dir;
  const Curves c = sample_curves();
  write_curves(dir / "lines.PLY", c, {Precision::float64});
  expect_same(c, read_curves(dir / "lines.PLY"));
}

// The default (Precision::automatic): float when it moves no coordinate by more than 1e-6
// of the extent. The sample spans 5e10, so float is enough; read back, every position is
// within the rule, and the curves are the same.
TEST(CurvesIo, PlyDefaultIsFloatWhenItLosesNothingAndReadsBackWithinTheRule) {
  TempDir dir;
  const Curves c = sample_curves();
  write_curves(dir / "l.ply", c);
  const std::string bytes = test::read_file(dir / "l.ply");
  EXPECT_NE(bytes.find("property float x\nproperty float y\nproperty float z\n"), std::string::npos);
  const Curves back = read_curves(dir / "l.ply");
  ASSERT_EQ(back.positions.size(), c.positions.size());
  const double extent = 5e10 * std::sqrt(1.0 + 1e-20);  // the bounding box diagonal, near enough
  for (std::size_t i = 0; i < c.positions.size(); ++i)
    EXPECT_LE((back.positions[i] - c.positions[i]).cwiseAbs().maxCoeff(), 1e-6 * extent) << i;
  Curves exact = back;
  exact.positions = c.positions;
  expect_same(c, exact);
}

// Two curves of the same kind, the second starting where the first ends, stay two curves in
// PLY: each edge carries its curve index.
TEST(CurvesIo, PlyKeepsEachCurveIdentityThroughItsCurveIndex) {
  TempDir dir;
  Curves c;
  c.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  c.curves.push_back(Curve{{0, 1}, false, CurveKind::sharp});
  c.curves.push_back(Curve{{1, 2, 3}, false, CurveKind::sharp});
  write_curves(dir / "l.ply", c);
  const std::string bytes = test::read_file(dir / "l.ply");
  EXPECT_NE(bytes.find("property uchar kind\nproperty int curve\n"), std::string::npos);
  EXPECT_NE(bytes.find("comment edge kind: 0 sharp, 1 border"), std::string::npos);
  const Curves back = read_curves(dir / "l.ply");
  ASSERT_EQ(back.curves.size(), 2u);
  EXPECT_EQ(back.curves[0].vertices, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(back.curves[1].vertices, (std::vector<std::uint32_t>{1, 2, 3}));
}

TEST(CurvesIo, ObjLayoutHasGroupsClosingIndexAndSpacing) {
  TempDir dir;
  write_curves(dir / "l.obj", sample_curves());
  const std::string text = test::read_file(dir / "l.obj");
  EXPECT_NE(text.find("# spacing 0.30000000000000004\n"), std::string::npos) << text;
  const auto sharp = text.find("g sharp\nl 1 2 3 4 1\nl 6 1\n");
  const auto border = text.find("g border\nl 4 5 6\n");
  const auto ambiguous = text.find("g ambiguous\nl 5 3 2\n");
  EXPECT_NE(sharp, std::string::npos) << text;
  EXPECT_NE(border, std::string::npos) << text;
  EXPECT_NE(ambiguous, std::string::npos) << text;
  EXPECT_LT(sharp, border);
  EXPECT_LT(border, ambiguous);
  EXPECT_LT(text.find("v 0 0 0\n"), sharp);
}

TEST(CurvesIo, PlyHeaderDeclaresEdgesWithKindAndSpacing) {
  TempDir dir;
  write_curves(dir / "l.ply", sample_curves(), {Precision::float64});
  const std::string bytes = test::read_file(dir / "l.ply");
  const std::string header = bytes.substr(0, bytes.find("end_header\n") + 11);
  EXPECT_NE(header.find("format binary_little_endian 1.0\n"), std::string::npos);
  EXPECT_NE(header.find("comment spacing 0.30000000000000004\n"), std::string::npos);
  EXPECT_NE(header.find("element vertex 6\nproperty double x\nproperty double y\nproperty double z\n"), std::string::npos);
  // 4 edges of the square (closing one included) + 2 + 1 + 2; each edge 4 + 4 + 1 + 4 bytes.
  EXPECT_NE(header.find("element edge 9\nproperty int vertex1\nproperty int vertex2\nproperty uchar kind\n"
                        "property int curve\n"),
            std::string::npos);
  ASSERT_EQ(bytes.size(), header.size() + 6 * 24 + 9 * 13);
  // The ambiguous crease's two edges come last, kind 2 (the byte before each curve index).
  EXPECT_EQ(bytes[bytes.size() - 5], 2);
  EXPECT_EQ(bytes[bytes.size() - 18], 2);
}

TEST(CurvesIo, ObjReaderHandlesNegativeIndicesGroupsAndForeignGroupNames) {
  TempDir dir;
  test::write_file(dir / "f.obj",
                   "# made by hand\r\nv 0 0 0\r\nv 1 0 0\nv 2 0 0\nvn 0 0 1\n"
                   "o thing\ng border\nl -3 -2 -1\ng mesh_edges\nl 1/1 3\n"
                   "v 0 5 0\ng sharp\nl 4 1 2 4\n");
  const Curves c = read_curves(dir / "f.obj");
  ASSERT_EQ(c.positions.size(), 4u);
  EXPECT_EQ(c.spacing, 0.0);
  ASSERT_EQ(c.curves.size(), 3u);
  EXPECT_EQ(c.curves[0].vertices, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(c.curves[0].kind, CurveKind::border);
  EXPECT_FALSE(c.curves[0].closed);
  EXPECT_EQ(c.curves[1].vertices, (std::vector<std::uint32_t>{0, 2}));
  EXPECT_EQ(c.curves[1].kind, CurveKind::sharp);
  EXPECT_EQ(c.curves[2].vertices, (std::vector<std::uint32_t>{3, 0, 1}));
  EXPECT_TRUE(c.curves[2].closed);
}

TEST(CurvesIo, ObjBadIndexIsInputErrorWithLine) {
  TempDir dir;
  test::write_file(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nl 1 3\n");
  test::expect_input_error([&] { read_curves(dir / "bad.obj"); }, "line 3");
  test::write_file(dir / "bad2.obj", "v 0 0 0\nv 1 0 0\nl 1 x\n");
  test::expect_input_error([&] { read_curves(dir / "bad2.obj"); }, "bad vertex index");
}

TEST(CurvesIo, AsciiPlyEdgesWithoutKindBecomeSharpChains) {
  TempDir dir;
  // Edges 0-1, 1-2 continue each other; 3-0 does not continue 1-2; 2-3 after it starts anew.
  test::write_file(dir / "e.ply",
                   "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 4\n"
                   "property float x\nproperty float y\nproperty float z\n"
                   "element edge 4\nproperty int vertex1\nproperty int vertex2\nend_header\n"
                   "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 1\n1 2\n3 0\n2 3\n");
  const Curves c = read_curves(dir / "e.ply");
  ASSERT_EQ(c.positions.size(), 4u);
  EXPECT_EQ(c.positions[2], Vec3(1, 1, 0));
  ASSERT_EQ(c.curves.size(), 3u);
  EXPECT_EQ(c.curves[0].vertices, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(c.curves[1].vertices, (std::vector<std::uint32_t>{3, 0}));
  EXPECT_EQ(c.curves[2].vertices, (std::vector<std::uint32_t>{2, 3}));
  for (const Curve& k : c.curves) {
    EXPECT_EQ(k.kind, CurveKind::sharp);
    EXPECT_FALSE(k.closed);
  }
}

TEST(CurvesIo, PlyEdgeIndexOutOfRangeIsInputError) {
  TempDir dir;
  test::write_file(dir / "e.ply",
                   "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                   "property float z\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n"
                   "end_header\n0 0 0\n1 0 0\n0 2\n");
  test::expect_input_error([&] { read_curves(dir / "e.ply"); }, "out of range");
}

TEST(CurvesIo, WriteIntoMissingFolderIsInputErrorAndCreatesNothing) {
  TempDir dir;
  const auto target = dir / "no_such_folder" / "l.obj";
  test::expect_input_error([&] { write_curves(target, sample_curves()); }, "output folder does not exist");
  EXPECT_FALSE(std::filesystem::exists(dir / "no_such_folder"));
}

TEST(CurvesIo, FailedWriteLeavesExistingTargetUntouched) {
  TempDir dir;
  test::write_file(dir / "l.obj", "old content\n");
  Curves bad = sample_curves();
  bad.curves[0].vertices.push_back(99);  // index out of range: refused before writing
  EXPECT_THROW(write_curves(dir / "l.obj", bad), std::invalid_argument);
  EXPECT_EQ(test::read_file(dir / "l.obj"), "old content\n");
  EXPECT_EQ(dir.file_count(), 1u);
  // A target that is a folder: the rename fails, the temporary file is removed.
  std::filesystem::create_directory(dir / "d.obj");
  EXPECT_THROW(write_curves(dir / "d.obj", sample_curves()), InputError);
  EXPECT_EQ(dir.file_count(), 2u);
}

TEST(CurvesIo, ExtensionsAreCheckedCaseInsensitively) {
  EXPECT_TRUE(is_curve_file("a/b.OBJ"));
  EXPECT_TRUE(is_curve_file("b.ply"));
  EXPECT_FALSE(is_curve_file("b.xyz"));
  EXPECT_FALSE(is_curve_file("obj"));
  TempDir dir;
  test::expect_input_error([&] { write_curves(dir / "l.svg", sample_curves()); }, "unknown line format '.svg'");
  test::expect_input_error([&] { read_curves(dir / "missing.obj"); }, "does not exist");
}

// The curves' geometry (faces, dihedral angle, convexity; side normals per position) goes
// along in both formats, each curve keeping its own; the values are exact in float.
TEST(CurvesIo, GeometryAndSideNormalsSurviveObjAndPly) {
  TempDir dir;
  Curves c = sample_curves();
  c.geometry = {{3, 7, 90.5, Convexity::convex},
                {4, -1, std::numeric_limits<double>::quiet_NaN(), Convexity::unknown},
                {2, 5, 45.25, Convexity::concave},
                {-1, -1, 120.0, Convexity::unknown}};
  c.side_normal_a.assign(c.positions.size(), Vec3::Zero());
  c.side_normal_b.assign(c.positions.size(), Vec3::Zero());
  c.side_normal_a[1] = {0, 0, 1}, c.side_normal_b[1] = {0.5, -0.75, 0.25};
  c.side_normal_a[4] = {-1, 0, 0};
  const auto by_content = [](const Curves& x) {
    std::vector<std::tuple<std::vector<std::uint32_t>, int, int, std::string, int>> out;
    for (std::size_t i = 0; i < x.curves.size(); ++i) {
      const CurveGeometry& g = x.geometry.at(i);
      out.emplace_back(x.curves[i].vertices, g.face_a, g.face_b, std::to_string(g.dihedral_deg), static_cast<int>(g.convexity));
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  for (const char* name : {"g.obj", "g.ply"}) {
    write_curves(dir / name, c);
    const Curves back = read_curves(dir / name);
    ASSERT_EQ(back.geometry.size(), c.curves.size()) << name;
    EXPECT_EQ(by_content(back), by_content(c)) << name;
    EXPECT_EQ(back.side_normal_a, c.side_normal_a) << name;
    EXPECT_EQ(back.side_normal_b, c.side_normal_b) << name;
  }
  // Without geometry, none is written or read back.
  write_curves(dir / "plain.ply", sample_curves());
  EXPECT_TRUE(read_curves(dir / "plain.ply").geometry.empty());
  EXPECT_EQ(test::read_file(dir / "plain.ply").find("face_a"), std::string::npos);
  // A geometry list of the wrong length is refused before anything is written.
  c.geometry.pop_back();
  EXPECT_THROW(write_curves(dir / "bad.ply", c), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.ply"));
}

TEST(CurvesIo, BadFaceIdInObjCommentIsAnInputErrorNamingTheLine) {
  TempDir dir;
  test::write_file(dir / "f.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n# faces 1e40 2 dihedral 90 convex\n");
  try {
    read_curves(dir / "f.obj");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("face id"), std::string::npos) << e.what();
  }
}
