#include "io/io_test_util.hpp"
#include "sharplines/io.hpp"

#include <cstring>

#include <liblzf/lzf.h>

using namespace sharplines;
using sharplines::test::TempDir;

namespace {
const std::vector<Vec3> kPoints = {{0.5, -1.25, 2.0}, {3.75, 0.0, -4.5}, {-6.125, 7.5, 8.25}};

template <class T>
void put(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  s.append(b, sizeof(T));
}

std::string header(const std::string& fields, const std::string& size, const std::string& type,
                   const std::string& count, std::size_t n, const std::string& data) {
  return "VERSION .7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type + "\nCOUNT " + count +
         "\nWIDTH " + std::to_string(n) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(n) +
         "\nDATA " + data + "\n";
}
}  // namespace

TEST(PcdRead, AsciiFixtureWithRgbAndIntensity) {
  const auto r = read_points_with_property(test::data_file("ascii.pcd"), "intensity");
  EXPECT_EQ(r.cloud.points, kPoints);
  EXPECT_EQ(r.property, (std::vector<double>{100, 101, 102}));
}

TEST(PcdRead, BinaryFixtureWithDoublesAndCountThreeField) {
  const auto r = read_points_with_property(test::data_file("binary.pcd"), "label");
  EXPECT_EQ(r.cloud.points, kPoints);
  EXPECT_EQ(r.property, (std::vector<double>{7, 8, 9}));
  EXPECT_TRUE(read_points_with_property(test::data_file("binary.pcd"), "curvature").property.empty());
}

TEST(PcdRead, BinaryFloatRoundTripWithSignedField) {
  TempDir dir;
  std::string s = header("x y z id", "4 4 4 2", "F F F I", "1 1 1 1", 3, "binary");
  for (std::size_t i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) put<float>(s, static_cast<float>(kPoints[i][k]));
    put<std::int16_t>(s, static_cast<std::int16_t>(-5 * static_cast<int>(i)));
  }
  test::write_file(dir / "f.PCD", s);
  const auto r = read_points_with_property(dir / "f.PCD", "id");
  EXPECT_EQ(r.cloud.points, kPoints);
  EXPECT_EQ(r.property, (std::vector<double>{0, -5, -10}));
}

TEST(PcdRead, TruncatedBinaryNamesBothCounts) {
  TempDir dir;
  std::string s = header("x y z", "4 4 4", "F F F", "1 1 1", 3, "binary");
  for (std::size_t i = 0; i < 2; ++i)
    for (int k = 0; k < 3; ++k) put<float>(s, static_cast<float>(kPoints[i][k]));
  test::write_file(dir / "t.pcd", s);
  test::expect_input_error([&] { read_points(dir / "t.pcd"); }, "truncated: header says 3 points, data holds 2");
  test::write_file(dir / "h.pcd", header("x y z", "4 4 4", "F F F", "1 1 1", 1'000'000'000'000ULL, "binary") + "abc");
  test::expect_input_error([&] { read_points(dir / "h.pcd"); }, "truncated: header says 1000000000000 points");
  test::write_file(dir / "a.pcd", header("x y z", "4 4 4", "F F F", "1 1 1", 3, "ascii") + "1.5 2.5 3.5\n4.5 5.5 6.5\n");
  test::expect_input_error([&] { read_points(dir / "a.pcd"); }, "truncated: header says 3 points, data holds 2");
}

TEST(PcdRead, BadFilesAreInputErrors) {
  TempDir dir;
  const auto expect = [&](const std::string& bytes, const std::string& needle) {
    test::write_file(dir / "x.pcd", bytes);
    test::expect_input_error([&] { read_points(dir / "x.pcd"); }, needle);
  };
  expect(header("x y z", "4 4 4", "F F F", "1 1 1", 3, "binary_compressed") + "zzzz",
         "truncated: binary_compressed PCD without its sizes");
  expect(header("x y", "4 4", "F F", "1 1", 1, "ascii") + "1 2\n", "no x, y or z");
  expect(header("x y z", "4 4", "F F F", "1 1 1", 1, "ascii") + "1 2 3\n", "disagree");
  expect(header("x y z", "4 4 4", "F F F", "1 1 1", 1, "ascii") + "1 b 3\n", "line 11");
  expect(header("x y z", "4 4 4", "F F F", "1 1 1", 0, "ascii"), "no points");
  expect("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n", "no DATA");
  expect(header("x y z", "4 4 3", "F F F", "1 1 1", 1, "binary") + std::string(12, '\0'), "unsupported field 'z'");
}

TEST(PcdRead, AsciiNanRowsDroppedAndCounted) {
  TempDir dir;
  test::write_file(dir / "n.pcd", header("x y z", "4 4 4", "F F F", "1 1 1", 4, "ascii") +
                                      "0.5 -1.25 2\nnan nan nan\n3.75 0 -4.5\n-6.125 7.5 8.25\n");
  ReadStats stats;
  EXPECT_EQ(read_points(dir / "n.pcd", {}, &stats).points, kPoints);
  EXPECT_EQ(stats.dropped_non_finite, 1u);
}

TEST(PcdRead, MaxPointsIsEnforced) {
  ReadOptions o;
  o.max_points = 2;
  test::expect_input_error([&] { read_points(test::data_file("binary.pcd"), o); }, "more than the limit of 2");
  test::expect_input_error([&] { read_points(test::data_file("ascii.pcd"), o); }, "more than the limit of 2");
}

// binary_compressed as PCL's PCDWriter::writeBinaryCompressed lays it out (pcd_io.cpp; no PCL
// in Debian's test setup here, so the fixture follows that code): the fields transposed into
// one block each (all x, then all y, ...; a padding field `_` included), LZF-compressed by
// liblzf's own compressor, after two uint32 sizes.
namespace {
std::string compressed_pcd(const std::vector<Vec3>& points, std::size_t* packed_size = nullptr) {
  std::string columns;
  for (int k = 0; k < 3; ++k)
    for (const Vec3& p : points) put<float>(columns, static_cast<float>(p[k]));
  for (std::size_t i = 0; i < points.size(); ++i) put<std::uint32_t>(columns, 0);  // `_` padding
  for (std::size_t i = 0; i < points.size(); ++i) put<std::uint16_t>(columns, static_cast<std::uint16_t>(i * 3));
  std::string packed(columns.size() + 64, '\0');
  const unsigned n = lzf_compress(columns.data(), static_cast<unsigned>(columns.size()), packed.data(),
                                  static_cast<unsigned>(packed.size()));
  EXPECT_GT(n, 0u);
  packed.resize(n);
  if (packed_size) *packed_size = n;
  std::string s = header("x y z _ label", "4 4 4 4 2", "F F F U U", "1 1 1 1 1", points.size(), "binary_compressed");
  put<std::uint32_t>(s, n);
  put<std::uint32_t>(s, static_cast<std::uint32_t>(columns.size()));
  return s + packed;
}
}  // namespace

TEST(PcdRead, BinaryCompressedAsPclWritesIt) {
  TempDir dir;
  std::vector<Vec3> points;
  for (int i = 0; i < 2000; ++i) points.emplace_back(0.25 * (i % 40), 0.5 * (i / 40), i % 7 == 0 ? -1.0 : 1.0);
  test::write_file(dir / "c.pcd", compressed_pcd(points));
  const auto r = read_points_with_property(dir / "c.pcd", "label");
  EXPECT_EQ(r.cloud.points, points);
  ASSERT_EQ(r.property.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_EQ(r.property[i], static_cast<double>(i * 3)) << i;
}

TEST(PcdRead, BinaryCompressedDamageIsAnInputError) {
  TempDir dir;
  std::vector<Vec3> points(500, Vec3(1, 2, 3));
  std::size_t packed = 0;
  const std::string good = compressed_pcd(points, &packed);
  const std::size_t sizes = good.size() - packed - 8;
  const auto expect = [&](std::string bytes, const std::string& needle) {
    test::write_file(dir / "x.pcd", bytes);
    test::expect_input_error([&] { read_points(dir / "x.pcd"); }, needle);
  };
  expect(good.substr(0, good.size() - 1), "truncated: compressed data");
  std::string wrong_size = good;
  wrong_size[sizes + 4] ^= 1;  // uncompressed size no longer POINTS x row bytes
  expect(wrong_size, "bytes uncompressed");
  std::string corrupt = good;
  corrupt[sizes + 8] = static_cast<char>(0xe0);  // a back reference before the start
  expect(corrupt, "corrupt LZF data");
  // A size the compressed bytes cannot hold: refused before allocating.
  std::string bomb = header("x y z", "4 4 4", "F F F", "1 1 1", 100'000'000, "binary_compressed");
  put<std::uint32_t>(bomb, 4);
  put<std::uint32_t>(bomb, 1'200'000'000);
  expect(bomb + "abcd", "cannot hold");
}

// The fuzz seed, its LZF stream written by hand (literal runs and one back reference, the
// LZF format as liblzf's lzf_d.c decodes it): independent of liblzf's own compressor.
TEST(PcdRead, BinaryCompressedHandWrittenStream) {
  const auto r = read_points_with_property(test::data_file("../fuzz_corpus/pcd/binary_compressed.pcd"), "cluster");
  std::vector<Vec3> expected = kPoints;
  expected.push_back(kPoints[0]);
  EXPECT_EQ(r.cloud.points, expected);
  EXPECT_EQ(r.property, (std::vector<double>{0, 1, 2, 3}));
}
