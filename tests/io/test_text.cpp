#include "io/io_test_util.hpp"
#include "sharplines/io.hpp"

using namespace sharplines;
using sharplines::test::TempDir;

namespace {
const std::vector<Vec3> kPoints = {{0.5, -1.25, 2.0}, {3.75, 0.0, -4.5}, {-6.125, 7.5, 8.25}};
}

TEST(TextRead, CsvHeaderNamesTheColumns) {
  // Columns: id, Z, "x", y, label: the header maps them, the label column is ignored.
  EXPECT_EQ(read_points(test::data_file("header.csv")).points, kPoints);
}

TEST(TextRead, SeparatorsCommentsBlankLinesAndExtraColumns) {
  TempDir dir;
  const std::string body =
      "# a comment\n\n0.5 -1.25 2 9 9\n  3.75,0.0 , -4.5\r\n\t# indented comment\n-6.125;7.5;+8.25;x\n\n";
  for (const std::string ext : {".xyz", ".txt", ".CSV"}) {
    test::write_file(dir / ("p" + ext), body);
    EXPECT_EQ(read_points(dir / ("p" + ext)).points, kPoints) << ext;
  }
}

TEST(TextRead, ByteOrderMarkDoesNotHideTheFirstPoint) {
  TempDir dir;
  test::write_file(dir / "bom.xyz", "\xEF\xBB\xBF" "0.5 -1.25 2\n3.75 0 -4.5\n-6.125 7.5 8.25\n");
  EXPECT_EQ(read_points(dir / "bom.xyz").points, kPoints);
  test::write_file(dir / "bomh.csv", "\xEF\xBB\xBF" "z,y,x\n2,-1.25,0.5\n-4.5,0,3.75\n8.25,7.5,-6.125\n");
  EXPECT_EQ(read_points(dir / "bomh.csv").points, kPoints);
}

TEST(TextRead, CloudCompareHeaderWithSlashes) {
  TempDir dir;
  test::write_file(dir / "cc.txt", "//Y,X,Z,R,G,B\n-1.25,0.5,2,1,2,3\n0,3.75,-4.5,1,2,3\n7.5,-6.125,8.25,1,2,3\n");
  EXPECT_EQ(read_points(dir / "cc.txt").points, kPoints);
}

TEST(TextRead, HeaderWithoutXyzNamesKeepsTheFirstThreeColumns) {
  TempDir dir;
  test::write_file(dir / "h.txt", "east north height intensity\n0.5 -1.25 2 1\n3.75 0 -4.5 1\n-6.125 7.5 8.25 1\n");
  EXPECT_EQ(read_points(dir / "h.txt").points, kPoints);
}

TEST(TextRead, NonNumericLineAfterTheFirstNamesItsLine) {
  TempDir dir;
  test::write_file(dir / "b.xyz", "x y z\n1 2 3\n\n4 five 6\n");
  test::expect_input_error([&] { read_points(dir / "b.xyz"); }, "line 4");
  test::write_file(dir / "c.xyz", "1 2 3\n4 5\n");
  test::expect_input_error([&] { read_points(dir / "c.xyz"); }, "line 2");
  test::write_file(dir / "d.xyz", "1 2 3\nx y z\n");
  test::expect_input_error([&] { read_points(dir / "d.xyz"); }, "line 2");
}

TEST(TextRead, EmptyHeaderOnlyAndCommentOnlyFilesHaveNoPoints) {
  TempDir dir;
  test::write_file(dir / "e.xyz", "");
  test::expect_input_error([&] { read_points(dir / "e.xyz"); }, "empty file");
  test::write_file(dir / "h.csv", "x,y,z\n");
  test::expect_input_error([&] { read_points(dir / "h.csv"); }, "no points");
  test::write_file(dir / "c.txt", "# nothing\n\n");
  test::expect_input_error([&] { read_points(dir / "c.txt"); }, "no points");
}

TEST(TextRead, NonFiniteRowsAreDroppedAndCountedOrRefusedWhenStrict) {
  TempDir dir;
  test::write_file(dir / "n.xyz", "0.5 -1.25 2\nnan 0 0\n3.75 0 -4.5\n1 inf 1\n1 1 -Infinity\n-6.125 7.5 8.25\n");
  ReadStats stats;
  EXPECT_EQ(read_points(dir / "n.xyz", {}, &stats).points, kPoints);
  EXPECT_EQ(stats.dropped_non_finite, 3u);
  ReadOptions strict;
  strict.strict = true;
  test::expect_input_error([&] { read_points(dir / "n.xyz", strict); }, "3 points with NaN or infinite");
  test::write_file(dir / "all.xyz", "nan nan nan\n");
  test::expect_input_error([&] { read_points(dir / "all.xyz"); }, "no points");
}

TEST(TextRead, MaxPointsIsEnforced) {
  TempDir dir;
  test::write_file(dir / "m.xyz", "1 2 3\n4 5 6\n7 8 9\n");
  ReadOptions o;
  o.max_points = 2;
  test::expect_input_error([&] { read_points(dir / "m.xyz", o); }, "limit of 2");
  o.max_points = 3;
  EXPECT_EQ(read_points(dir / "m.xyz", o).size(), 3u);
}

TEST(TextRead, ExactDecimalRoundTripOfShortestDigits) {
  TempDir dir;
  // 0.1 and 1e-300 are not exact binary values; from_chars must give the nearest double.
  test::write_file(dir / "d.xyz", "0.1 1e-300 123456789.123456789\n");
  const PointCloud c = read_points(dir / "d.xyz");
  EXPECT_EQ(c.points[0], Vec3(0.1, 1e-300, 123456789.123456789));
}

TEST(TextRead, PropertyIsEmptyForText) {
  TempDir dir;
  test::write_file(dir / "p.xyz", "1 2 3\n");
  const auto r = read_points_with_property(dir / "p.xyz", "sharp");
  EXPECT_EQ(r.cloud.size(), 1u);
  EXPECT_TRUE(r.property.empty());
}

// CloudCompare's ASCII export with -ADD_HEADER -ADD_PTS_COUNT (AsciiFilter: a "//X,Y,Z,..."
// header line, then the point count alone on a line, then the rows), as .asc and .txt; no
// CloudCompare in Debian's test setup, so the fixture follows its writer.
TEST(TextRead, CloudCompareHeaderAndCountLines) {
  TempDir dir;
  const std::string rows = "0.5,-1.25,2,255,0,0\n3.75,0,-4.5,0,255,0\n-6.125,7.5,8.25,0,0,255\n";
  for (const std::string ext : {".asc", ".txt", ".xyzrgb"}) {
    test::write_file(dir / ("cc" + ext), "//X,Y,Z,R,G,B\n3\n" + rows);
    EXPECT_EQ(read_points(dir / ("cc" + ext)).points, kPoints) << ext;
  }
  test::write_file(dir / "count_first.asc", "3\n//X,Y,Z,R,G,B\n" + rows);
  EXPECT_EQ(read_points(dir / "count_first.asc").points, kPoints);
  // A count that does not match: a truncated export.
  test::write_file(dir / "short.asc", "//X,Y,Z,R,G,B\n4\n" + rows);
  test::expect_input_error([&] { read_points(dir / "short.asc"); }, "count line says 4 points, the file holds 3");
  // A lone number after the first point is no count line.
  test::write_file(dir / "late.asc", "0.5 -1.25 2\n3\n");
  test::expect_input_error([&] { read_points(dir / "late.asc"); }, "line 2");
}

// Leica .pts: the count, then x y z intensity r g b; .xyzn: x y z nx ny nz.
TEST(TextRead, PtsAndXyznTakeTheFirstThreeColumns) {
  TempDir dir;
  test::write_file(dir / "s.pts", "3\n0.5 -1.25 2 -1200 10 20 30\n3.75 0 -4.5 15 1 2 3\n-6.125 7.5 8.25 0 0 0 0\n");
  EXPECT_EQ(read_points(dir / "s.pts").points, kPoints);
  test::write_file(dir / "s.xyzn", "0.5 -1.25 2 0 0 1\n3.75 0 -4.5 0 1 0\n-6.125 7.5 8.25 1 0 0\n");
  EXPECT_EQ(read_points(dir / "s.xyzn").points, kPoints);
}

// Leica multi-scan .pts (issue 22): blocks, each a count line then its points; all blocks
// are read, in order; a count that does not match its block names its line.
TEST(TextRead, PtsMultiScanBlocks) {
  TempDir dir;
  test::write_file(dir / "m.pts", "2\n0.5 -1.25 2 -1200 10 20 30\n3.75 0 -4.5 15 1 2 3\n1\n-6.125 7.5 8.25 0 0 0 0\n");
  EXPECT_EQ(read_points(dir / "m.pts").points, kPoints);
  test::write_file(dir / "three.pts", "1\n0.5 -1.25 2\n0\n1\n3.75 0 -4.5\n1\n-6.125 7.5 8.25\n");
  EXPECT_EQ(read_points(dir / "three.pts").points, kPoints);
  // The first block is short: its count line (line 1) is named.
  test::write_file(dir / "bad1.pts", "3\n0.5 -1.25 2\n3.75 0 -4.5\n1\n-6.125 7.5 8.25\n");
  test::expect_input_error([&] { read_points(dir / "bad1.pts"); }, "bad1.pts: line 1: count line says 3 points, its block holds 2");
  // The last block is long: line 4.
  test::write_file(dir / "bad2.pts", "2\n0.5 -1.25 2\n3.75 0 -4.5\n0\n-6.125 7.5 8.25\n");
  test::expect_input_error([&] { read_points(dir / "bad2.pts"); }, "bad2.pts: line 4: count line says 0 points, its block holds 1");
}

// ReadOptions::format overrides the extension.
TEST(TextRead, FormatOptionOverridesTheExtension) {
  TempDir dir;
  test::write_file(dir / "scan.dat", "0.5 -1.25 2\n3.75 0 -4.5\n-6.125 7.5 8.25\n");
  test::expect_input_error([&] { read_points(dir / "scan.dat"); }, "unknown point format '.dat'");
  ReadOptions options;
  options.format = "XYZ";  // case-insensitive, as extensions are
  EXPECT_EQ(read_points(dir / "scan.dat", options).points, kPoints);
  options.format = "ply";
  test::expect_input_error([&] { read_points(dir / "scan.dat", options); }, "not a PLY file");
  options.format = "las2";
  test::expect_input_error([&] { read_points(dir / "scan.dat", options); }, "unknown --format 'las2'");
}
