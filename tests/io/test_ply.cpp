#include "io/io_test_util.hpp"
#include "sharplines/io.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <random>

using namespace sharplines;
using sharplines::test::TempDir;

namespace {

const std::vector<Vec3> kPoints = {{0.5, -1.25, 2.0}, {3.75, 0.0, -4.5}, {-6.125, 7.5, 8.25}};

template <class T>
void put(std::string& out, T v, bool big_endian) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big))
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(b, sizeof(T));
}

std::string header(const std::string& format, std::size_t n, const std::string& props) {
  return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(n) + "\n" + props + "end_header\n";
}

// A PLY of kPoints with `x y z` as floats, in the given format.
std::string float_ply(const std::string& format) {
  std::string s = header(format, 3, "property float x\nproperty float y\nproperty float z\n");
  for (const Vec3& p : kPoints)
    for (int k = 0; k < 3; ++k) {
      if (format == "ascii") s += std::to_string(p[k]) + (k == 2 ? "\n" : " ");
      else put<float>(s, static_cast<float>(p[k]), format == "binary_big_endian");
    }
  return s;
}

}  // namespace

TEST(PlyRead, BigEndianFloatAmongOddPropertiesAndListsFixture) {
  const auto r = read_points_with_property(test::data_file("be_float_odd.ply"), "quality");
  EXPECT_EQ(r.cloud.points, kPoints);
  EXPECT_EQ(r.property, (std::vector<double>{0.0, 0.25, 0.5}));
  EXPECT_EQ(read_points_with_property(test::data_file("be_float_odd.ply"), "tag").property,
            (std::vector<double>{0, -1, -2}));
  EXPECT_EQ(read_points_with_property(test::data_file("be_float_odd.ply"), "flags").property,
            (std::vector<double>{1000, 1001, 1002}));
  // A list property and a missing name give no property.
  EXPECT_TRUE(read_points_with_property(test::data_file("be_float_odd.ply"), "extra").property.empty());
  EXPECT_TRUE(read_points_with_property(test::data_file("be_float_odd.ply"), "nope").property.empty());
}

TEST(PlyRead, DoubleFixtureKeepsFullPrecision) {
  const PointCloud c = read_points(test::data_file("double_le.ply"));
  ASSERT_EQ(c.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(c.points[i], kPoints[i] + Vec3(1e6, 2e6, -3e6));
}

TEST(PlyRead, FaceAndEdgeElementsBeforeVerticesAreSkipped) {
  const auto r = read_points_with_property(test::data_file("face_before_le.ply"), "sharp");
  EXPECT_EQ(r.cloud.points, kPoints);
  EXPECT_EQ(r.property, (std::vector<double>{0, 1, 0}));
}

TEST(PlyRead, AsciiWithCrlfCommentsAndFaceAfter) {
  const auto r = read_points_with_property(test::data_file("ascii_face_after.ply"), "sharp");
  EXPECT_EQ(r.cloud.points, kPoints);
  EXPECT_EQ(r.property, (std::vector<double>{0, 1, 0}));
}

TEST(PlyRead, EveryScalarTypeAsSkippedAndAsReadProperty) {
  TempDir dir;
  const std::vector<std::string> types = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double",
                                          "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    for (std::size_t t = 0; t < types.size(); ++t) {
      const std::string& type = types[t];
      const bool big = format == "binary_big_endian";
      std::string s = header(format, 3, "property " + type + " v\nproperty double z\nproperty double x\nproperty double y\n");
      for (std::size_t i = 0; i < 3; ++i) {
        const int value = 7 * static_cast<int>(i) + 3;  // fits every type
        if (format == "ascii") {
          s += std::to_string(value) + " ";
          for (int k : {2, 0, 1}) s += std::to_string(kPoints[i][k]) + " ";
          s += "\n";
          continue;
        }
        const std::size_t family = t % 8;
        switch (family) {
          case 0: put<std::int8_t>(s, static_cast<std::int8_t>(value), big); break;
          case 1: put<std::uint8_t>(s, static_cast<std::uint8_t>(value), big); break;
          case 2: put<std::int16_t>(s, static_cast<std::int16_t>(value), big); break;
          case 3: put<std::uint16_t>(s, static_cast<std::uint16_t>(value), big); break;
          case 4: put<std::int32_t>(s, value, big); break;
          case 5: put<std::uint32_t>(s, static_cast<std::uint32_t>(value), big); break;
          case 6: put<float>(s, static_cast<float>(value), big); break;
          default: put<double>(s, value, big); break;
        }
        for (int k : {2, 0, 1}) put<double>(s, kPoints[i][k], big);
      }
      std::string name = "t";  // built in steps: GCC 12 warns (-Wrestrict) on "t" + to_string(t)
      name += std::to_string(t);
      name += ".ply";
      const auto path = dir / name;
      test::write_file(path, s);
      const auto r = read_points_with_property(path, "v");
      EXPECT_EQ(r.cloud.points, kPoints) << format << " " << type;
      EXPECT_EQ(r.property, (std::vector<double>{3, 10, 17})) << format << " " << type;
    }
  }
}

TEST(PlyRead, AllThreeEncodingsOfFloatsAgree) {
  TempDir dir;
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    test::write_file(dir / "f.ply", float_ply(format));
    EXPECT_EQ(read_points(dir / "f.ply").points, kPoints) << format;
  }
}

TEST(PlyWrite, RoundTripsCoordinatesAndEveryAttribute) {
  TempDir dir;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  PointCloud c;
  PointAttributes a;
  for (int i = 0; i < 500; ++i) {
    c.points.emplace_back(u(rng), u(rng), u(rng));
    a.normals.emplace_back(0.5, -0.25, static_cast<double>(i % 4));
    a.cluster.push_back(i - 250);
    a.small.push_back(static_cast<std::uint8_t>(i % 2));
    a.border.push_back(static_cast<std::uint8_t>(i % 3 == 0));
    a.sharp.push_back(static_cast<std::uint8_t>(i % 5 == 0));
    a.rgb.push_back({static_cast<std::uint8_t>(i % 256), 7, 255});
  }
  write_points_ply(dir / "out.ply", c, a, {Precision::float64});
  EXPECT_EQ(dir.file_count(), 1u);
  EXPECT_EQ(read_points(dir / "out.ply").points, c.points);
  const auto prop = [&](const std::string& name) { return read_points_with_property(dir / "out.ply", name).property; };
  const auto nz = prop("nz"), cl = prop("cluster"), sm = prop("small"), bo = prop("border"), sh = prop("sharp"),
             re = prop("red"), bl = prop("blue"), ny = prop("ny");
  ASSERT_EQ(cl.size(), 500u);
  for (std::size_t i = 0; i < 500; ++i) {
    EXPECT_EQ(ny[i], -0.25);
    EXPECT_EQ(nz[i], static_cast<double>(i % 4));
    EXPECT_EQ(cl[i], static_cast<double>(a.cluster[i]));
    EXPECT_EQ(sm[i], a.small[i]);
    EXPECT_EQ(bo[i], a.border[i]);
    EXPECT_EQ(sh[i], a.sharp[i]);
    EXPECT_EQ(re[i], a.rgb[i][0]);
    EXPECT_EQ(bl[i], 255);
  }
  const std::string bytes = test::read_file(dir / "out.ply");
  EXPECT_NE(bytes.find("property double x\nproperty double y\nproperty double z\nproperty float nx\n"
                       "property float ny\nproperty float nz\nproperty int cluster\nproperty uchar small\n"
                       "property uchar border\nproperty uchar sharp\nproperty uchar red\n"
                       "property uchar green\nproperty uchar blue\nend_header\n"),
            std::string::npos);
  EXPECT_EQ(bytes.size(), bytes.find("end_header\n") + 11 + 500 * (24 + 12 + 4 + 3 + 3));
}

TEST(PlyWrite, OnlyNonEmptyAttributesAreWritten) {
  TempDir dir;
  PointCloud c{kPoints};
  PointAttributes a;
  a.sharp = {1, 0, 1};
  write_points_ply(dir / "s.ply", c, a);  // kPoints are exact in float: float by default
  const std::string bytes = test::read_file(dir / "s.ply");
  EXPECT_NE(bytes.find("property float z\nproperty uchar sharp\nend_header\n"), std::string::npos);
  EXPECT_EQ(bytes.size(), bytes.find("end_header\n") + 11 + 3 * 13);
  EXPECT_EQ(read_points_with_property(dir / "s.ply", "sharp").property, (std::vector<double>{1, 0, 1}));
}

TEST(PlyWrite, MismatchedAttributeSizeThrowsAndWritesNothing) {
  TempDir dir;
  PointCloud c{kPoints};
  PointAttributes a;
  a.cluster = {1, 2};
  test::write_file(dir / "keep.ply", "old");
  EXPECT_THROW(write_points_ply(dir / "keep.ply", c, a), std::invalid_argument);
  EXPECT_EQ(test::read_file(dir / "keep.ply"), "old");
  EXPECT_THROW(write_points_ply(dir / "new.ply", c, a), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "new.ply"));
  EXPECT_EQ(dir.file_count(), 1u);
}

TEST(PlyWrite, MissingFolderIsInputError) {
  TempDir dir;
  test::expect_input_error([&] { write_points_ply(dir / "nope" / "a.ply", PointCloud{kPoints}); },
                           "output folder does not exist");
  EXPECT_EQ(dir.file_count(), 0u);
}

// Precision::automatic's rule, on exact cases: float when rounding moves no coordinate by
// more than 1e-6 of the bounding box diagonal.
TEST(PlyWrite, FloatIsEnoughFollowsTheRule) {
  EXPECT_TRUE(float_is_enough({}));
  EXPECT_TRUE(float_is_enough(kPoints));  // exact in float
  // A cube of side 2 at the origin: rounding error <= 2^-24 x 1 = 6e-8 < 1e-6 x 3.46.
  EXPECT_TRUE(float_is_enough({{-1, -1, -1}, {1, 1, 1}, {0.1, 0.7, 1.0 / 3.0}}));
  // The same at 1e7: float's step there is 1, so 0.1 moves by 0.1 > 3.46e-6.
  EXPECT_FALSE(float_is_enough({{1e7 - 1, -1, -1}, {1e7 + 1, 1, 1}, {1e7 + 0.1, 0, 0}}));
  // Just inside and just outside: one point at 1 + 2^-30 (float rounds it to 1, an error
  // of 2^-30 = 9.3e-10), the extent chosen so that the allowance 1e-6 x extent straddles it.
  const double e = std::ldexp(1.0, -30);
  EXPECT_TRUE(float_is_enough({{1 + e, 0, 0}, {1 + e, 0, 1e-3}}));   // allows 1e-9
  EXPECT_FALSE(float_is_enough({{1 + e, 0, 0}, {1 + e, 0, 9e-4}}));  // allows 9e-10
  EXPECT_FALSE(float_is_enough({{1e39, 0, 0}, {0, 0, 0}}));          // beyond float's range
  EXPECT_FALSE(float_is_enough({{0.1, 0.1, 0.1}}));                   // no extent, not exact
  EXPECT_EQ(resolve_precision(Precision::float64, kPoints), Precision::float64);
  EXPECT_EQ(resolve_precision(Precision::automatic, kPoints), Precision::float32);
}

// A cloud offset by 1e7 is written in double (float would move points by up to 0.5, a
// quarter of the part); the same cloud at the origin in float; both read back within the
// rule, and an explicit precision is obeyed.
TEST(PlyWrite, OffsetCloudGetsDoubleAndCubeGetsFloat) {
  TempDir dir;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  PointCloud cube, offset;
  for (int i = 0; i < 1000; ++i) {
    cube.points.emplace_back(u(rng), u(rng), u(rng));
    offset.points.push_back(cube.points.back() + Vec3(1e7, -1e7, 1e7));
  }
  write_points_ply(dir / "cube.ply", cube);
  write_points_ply(dir / "offset.ply", offset);
  write_points_ply(dir / "forced.ply", offset, {}, {Precision::float32});
  EXPECT_NE(test::read_file(dir / "cube.ply").find("property float x\n"), std::string::npos);
  EXPECT_NE(test::read_file(dir / "offset.ply").find("property double x\n"), std::string::npos);
  EXPECT_NE(test::read_file(dir / "forced.ply").find("property float x\n"), std::string::npos);
  const double extent = 2 * std::sqrt(3.0);
  const auto max_error = [](const PointCloud& a, const PointCloud& b) {
    double m = 0;
    for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, (a.points[i] - b.points[i]).cwiseAbs().maxCoeff());
    return m;
  };
  const double cube_error = max_error(read_points(dir / "cube.ply"), cube);
  EXPECT_GT(cube_error, 0.0);  // float did round
  EXPECT_LE(cube_error, 1e-6 * extent);
  EXPECT_EQ(read_points(dir / "offset.ply").points, offset.points);
  EXPECT_GT(max_error(read_points(dir / "forced.ply"), offset), 1e-6 * extent);  // what auto avoids
}

TEST(PlyRead, TruncatedBinaryNamesBothCounts) {
  TempDir dir;
  std::string s = float_ply("binary_little_endian");
  s.resize(s.size() - 5);  // the third vertex is cut
  test::write_file(dir / "t.ply", s);
  test::expect_input_error([&] { read_points(dir / "t.ply"); }, "truncated: header says 3 vertices, data holds 2");
}

TEST(PlyRead, HugeVertexCountIsRefusedBeforeAllocating) {
  TempDir dir;
  const std::string props = "property double x\nproperty double y\nproperty double z\n";
  test::write_file(dir / "b.ply", header("binary_little_endian", 1'000'000'000'000ULL, props) + std::string(48, '\0'));
  test::expect_input_error([&] { read_points(dir / "b.ply"); }, "header says 1000000000000 vertices, data holds 2");
  test::write_file(dir / "a.ply", header("ascii", 1'000'000'000'000ULL, props) + "1 2 3\n");
  test::expect_input_error([&] { read_points(dir / "a.ply"); }, "truncated: header says 1000000000000 vertices");
  // A huge face count before the vertices is refused the same way.
  test::write_file(dir / "f.ply", "ply\nformat binary_little_endian 1.0\nelement face 99999999999\n"
                                  "property list uchar int vertex_indices\nelement vertex 1\n" + props +
                                      "end_header\n" + std::string(40, '\0'));
  test::expect_input_error([&] { read_points(dir / "f.ply"); }, "truncated");
  ReadOptions small;
  small.max_points = 2;
  test::write_file(dir / "ok.ply", float_ply("binary_little_endian"));
  test::expect_input_error([&] { read_points(dir / "ok.ply", small); }, "more than the limit of 2");
}

TEST(PlyRead, AsciiVertexCountLargerThanData) {
  TempDir dir;
  test::write_file(dir / "a.ply", header("ascii", 4, "property float x\nproperty float y\nproperty float z\n") +
                                      "1.5 2.5 3.5\n4.5 5.5 6.5\n7.5 8.5 9.5\n");
  test::expect_input_error([&] { read_points(dir / "a.ply"); }, "truncated: header says 4 vertices, data holds 3");
}

TEST(PlyRead, BadHeadersAndDataAreInputErrors) {
  TempDir dir;
  const auto expect = [&](const std::string& bytes, const std::string& needle) {
    test::write_file(dir / "x.ply", bytes);
    test::expect_input_error([&] { read_points(dir / "x.ply"); }, needle);
  };
  expect("plx\n", "not a PLY file");
  expect(header("ascii", 1, "property float x\nproperty float y\n") + "1 2\n", "lacks x, y or z");
  expect("ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int v\nend_header\n3 0 1 2\n", "no vertex element");
  expect("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "no end_header");
  expect("ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n", "bad property");
  expect("ply\nformat xml 1.0\nend_header\n", "unknown format");
  expect(header("ascii", 1, "property float x\nproperty float y\nproperty float z\n") + "1 two 3\n", "not a number");
  expect(header("ascii", 0, "property float x\nproperty float y\nproperty float z\n"), "no points");
  expect("ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", "bad element count");
  test::write_file(dir / "empty.ply", "");
  test::expect_input_error([&] { read_points(dir / "empty.ply"); }, "empty file");
  test::expect_input_error([&] { read_points(dir / "missing.ply"); }, "does not exist");
  test::expect_input_error([&] { read_points(dir / "x.foo"); }, "unknown point format '.foo' (expected .ply .xyz .txt .csv .asc .pts .xyzn .xyzrgb .pcd .obj .las .off .stl;");
}

// Found by fuzz_ply: in ascii a list count is read as a number, and one of 2^64 or more
// (1e300, inf) was cast to an integer, which is undefined behaviour.
TEST(PlyRead, HugeOrNonIntegerListCountsAreRefused) {
  TempDir dir;
  const std::string props =
      "property float x\nproperty float y\nproperty float z\nproperty list uchar uchar l\n";
  for (const char* count : {"1e300", "18446744073709551616", "inf", "-1", "2.5", "nan"}) {
    test::write_file(dir / "a.ply", header("ascii", 1, props) + "1 2 3 " + count + " 7\n");
    test::expect_input_error([&] { read_points(dir / "a.ply"); }, "bad list length");
  }
}

TEST(PlyRead, NonFiniteRowsAreDroppedAndCountedOrRefusedWhenStrict) {
  TempDir dir;
  std::string s = header("binary_little_endian", 5, "property double x\nproperty double y\nproperty double z\nproperty uchar sharp\n");
  const double nan = std::nan(""), inf = INFINITY;
  const std::vector<Vec3> pts = {kPoints[0], {nan, 0, 0}, kPoints[1], {0, 0, -inf}, kPoints[2]};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (int k = 0; k < 3; ++k) put<double>(s, pts[i][k], false);
    put<std::uint8_t>(s, static_cast<std::uint8_t>(i), false);
  }
  test::write_file(dir / "n.PLY", s);
  ReadStats stats;
  const auto r = read_points_with_property(dir / "n.PLY", "sharp", {}, &stats);
  EXPECT_EQ(r.cloud.points, kPoints);
  EXPECT_EQ(r.property, (std::vector<double>{0, 2, 4}));
  EXPECT_EQ(stats.dropped_non_finite, 2u);
  ReadOptions strict;
  strict.strict = true;
  test::expect_input_error([&] { read_points(dir / "n.PLY", strict); }, "2 points with NaN or infinite");
}
