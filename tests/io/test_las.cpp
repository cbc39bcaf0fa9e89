// LAS 1.2 to 1.4 (uncompressed). No Debian package writes LAS (no PDAL, laspy or LAStools in
// Debian 12), so the fixtures follow the ASPRS LAS 1.4 R15 specification: the public header
// block (227 bytes in 1.2, 375 in 1.4), a variable-length record, then the point records.
#include "io/io_test_util.hpp"
#include "sharplines/io.hpp"

#include <cstring>

using namespace sharplines;
using sharplines::test::TempDir;

namespace {

template <class T>
void put_at(std::string& s, std::size_t at, T v) {
  std::memcpy(s.data() + at, &v, sizeof(T));
}

// A LAS file of `points` (integer coordinates X = round((p - offset) / scale)).
std::string las_file(int minor, int format, std::uint16_t record_length, const std::vector<Vec3>& points,
                     Vec3 scale, Vec3 offset, bool legacy_count = true) {
  const std::size_t header = minor >= 4 ? 375 : 227;
  const std::string vlr(54 + 10, 'v');  // a VLR header (54 bytes) and 10 bytes of payload, skipped
  std::string s(header, '\0');
  std::memcpy(s.data(), "LASF", 4);
  s[24] = 1;
  s[25] = static_cast<char>(minor);
  std::memcpy(s.data() + 26, "sharplines test", 15);
  put_at<std::uint16_t>(s, 94, static_cast<std::uint16_t>(header));
  put_at<std::uint32_t>(s, 96, static_cast<std::uint32_t>(header + vlr.size()));
  put_at<std::uint32_t>(s, 100, 1);
  s[104] = static_cast<char>(format);
  put_at<std::uint16_t>(s, 105, record_length);
  put_at<std::uint32_t>(s, 107, legacy_count ? static_cast<std::uint32_t>(points.size()) : 0);
  for (int k = 0; k < 3; ++k) {
    put_at<double>(s, 131 + 8 * k, scale[k]);
    put_at<double>(s, 155 + 8 * k, offset[k]);
  }
  if (minor >= 4) put_at<std::uint64_t>(s, 247, points.size());
  s += vlr;
  for (const Vec3& p : points) {
    std::string record(record_length, '\x7f');  // intensity, returns, class, GPS time...: ignored
    for (int k = 0; k < 3; ++k)
      put_at<std::int32_t>(record, 4 * static_cast<std::size_t>(k),
                           static_cast<std::int32_t>(std::llround((p[k] - offset[k]) / scale[k])));
    s += record;
  }
  return s;
}

const std::vector<Vec3> kPoints = {{0.5, -1.25, 2.0}, {3.75, 0.0, -4.5}, {-6.125, 7.5, 8.25}};

}  // namespace

TEST(LasRead, Versions12To14WithScaleAndOffset) {
  TempDir dir;
  // A georeferenced scan: millimetre scale, offsets of a UTM zone.
  const Vec3 scale(0.001, 0.001, 0.001), offset(500000, 5400000, 300);
  std::vector<Vec3> points;
  for (const Vec3& p : kPoints) points.push_back(p + offset);
  struct Case { int minor, format; std::uint16_t length; bool legacy; };
  for (const Case c : {Case{2, 0, 20, true}, Case{2, 3, 34, true}, Case{3, 1, 28, true}, Case{4, 6, 30, false},
                       Case{4, 7, 36, true}, Case{4, 1, 40, true}}) {
    SCOPED_TRACE(std::to_string(c.minor) + " format " + std::to_string(c.format));
    test::write_file(dir / "s.las", las_file(c.minor, c.format, c.length, points, scale, offset, c.legacy));
    const PointCloud cloud = read_points(dir / "s.las");
    ASSERT_EQ(cloud.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_LE((cloud.points[i] - points[i]).norm(), 1e-9) << i;
  }
  // Upper-case extension, and --format for another one.
  test::write_file(dir / "S.LAS", las_file(2, 0, 20, kPoints, Vec3(0.125, 0.25, 0.125), Vec3::Zero()));
  EXPECT_EQ(read_points(dir / "S.LAS").points, kPoints);
  std::filesystem::copy_file(dir / "S.LAS", dir / "scan.bin");
  ReadOptions las;
  las.format = "las";
  EXPECT_EQ(read_points(dir / "scan.bin", las).points, kPoints);
}

TEST(LasRead, BadFilesAreInputErrors) {
  TempDir dir;
  const std::string good = las_file(2, 1, 28, kPoints, Vec3(0.001, 0.001, 0.001), Vec3::Zero());
  const auto expect = [&](const std::string& bytes, const std::string& needle) {
    test::write_file(dir / "x.las", bytes);
    test::expect_input_error([&] { read_points(dir / "x.las"); }, needle);
  };
  expect("LASX" + good.substr(4), "not a LAS file");
  expect(good.substr(0, 100), "LAS header cut short");
  expect(good.substr(0, good.size() - 1), "truncated: header says 3 points, data holds 2");
  std::string laz = good;
  laz[104] = static_cast<char>(0x81);  // what LAZ writes: format 1 with the compression bit
  expect(laz, "compressed LAS (LAZ) is not supported");
  std::string short_records = good;
  put_at<std::uint16_t>(short_records, 105, 20);
  expect(short_records, "format 1 needs at least 28");
  std::string version = good;
  version[25] = 5;
  expect(version, "LAS version 1.5 is not supported");
  std::string offset = good;
  put_at<std::uint32_t>(offset, 96, 100);
  expect(offset, "bad LAS offset");
  std::string huge = good;
  put_at<std::uint32_t>(huge, 107, 4'000'000'000u);
  expect(huge, "truncated: header says 4000000000 points");
  std::string none = good;
  put_at<std::uint32_t>(none, 107, 0);
  expect(none, "no points");
  test::write_file(dir / "x.laz", good);
  test::expect_input_error([&] { read_points(dir / "x.laz"); }, "LAZ) is not supported");
  test::write_file(dir / "x.e57", good);
  test::expect_input_error([&] { read_points(dir / "x.e57"); }, "E57 is not supported");
}
