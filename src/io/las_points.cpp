// LAS 1.0 to 1.4, uncompressed (ASPRS LAS specification R15; the format of most scanner and
// lidar software). No Debian package reads LAS (liblas and laszip are not in Debian 12), so
// this small reader: the public header block, then POINTS records of the declared length,
// each starting with int32 X Y Z, coordinates = X x scale + offset. Variable-length records
// and every other point field are skipped. LAZ (compressed) is refused by name: its
// arithmetic coder is larger than this whole reader and no Debian library decodes it.
#include "io/io_util.hpp"

#include <bit>

namespace sharplines::io_detail {

namespace {

// Header fields by byte offset (LAS 1.4 R15, Table 3).
constexpr std::size_t version_minor_at = 25, header_size_at = 94, point_offset_at = 96, format_at = 104,
                      record_length_at = 105, legacy_count_at = 107, scale_at = 131, offset_at = 155,
                      count_14_at = 247;
constexpr std::size_t header_size_12 = 227, header_size_14 = 375;

// The fewest bytes a record of each point data format (0 to 10) takes.
constexpr std::uint16_t min_record_length[11] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};

}  // namespace

RawPoints read_las_points(std::string_view data, const std::string& file, const ReadOptions& options) {
  constexpr bool swap = std::endian::native == std::endian::big;  // LAS is little endian
  if (data.size() < 4 || data.substr(0, 4) != "LASF") throw InputError(file, "not a LAS file (no 'LASF' signature)");
  if (data.size() < header_size_12) throw InputError(file, "truncated: LAS header cut short");
  const auto u8 = [&](std::size_t at) { return static_cast<std::uint8_t>(data[at]); };
  const auto u16 = [&](std::size_t at) { return load<std::uint16_t>(data.data() + at, swap); };
  const auto u32 = [&](std::size_t at) { return load<std::uint32_t>(data.data() + at, swap); };
  const auto f64 = [&](std::size_t at) { return load<double>(data.data() + at, swap); };

  const unsigned minor = u8(version_minor_at);
  const std::size_t header_size = u16(header_size_at);
  const std::uint64_t first_point = u32(point_offset_at);
  const unsigned format_byte = u8(format_at);
  const std::size_t record_length = u16(record_length_at);
  if (u8(version_minor_at - 1) != 1 || minor > 4)
    throw InputError(file, "LAS version " + std::to_string(u8(version_minor_at - 1)) + "." + std::to_string(minor) +
                               " is not supported (1.0 to 1.4)");
  // LAZ marks compressed records by setting bit 7 (or 6) of the format byte.
  if (format_byte & 0xc0)
    throw InputError(file, "compressed LAS (LAZ) is not supported: no Debian library decodes it; decompress it "
                           "first (laszip -i IN.laz -o OUT.las, or pdal translate)");
  if (format_byte > 10) throw InputError(file, "unknown LAS point data format " + std::to_string(format_byte));
  if (header_size < header_size_12 || header_size > data.size())
    throw InputError(file, "bad LAS header size " + std::to_string(header_size));
  if (record_length < min_record_length[format_byte])
    throw InputError(file, "LAS point records of " + std::to_string(record_length) + " bytes, format " +
                               std::to_string(format_byte) + " needs at least " +
                               std::to_string(min_record_length[format_byte]));
  if (first_point < header_size || first_point > data.size())
    throw InputError(file, "bad LAS offset to the point data " + std::to_string(first_point));

  // 1.4 holds the count in 64 bits (the legacy 32-bit one is 0 beyond 2^32 points or for the
  // new formats 6 to 10).
  std::uint64_t count = u32(legacy_count_at);
  if (minor >= 4 && header_size >= header_size_14) {
    const std::uint64_t count_14 = load<std::uint64_t>(data.data() + count_14_at, swap);
    if (count == 0 || count_14 != 0) count = count_14;
  }
  const double scale[3] = {f64(scale_at), f64(scale_at + 8), f64(scale_at + 16)};
  const double offset[3] = {f64(offset_at), f64(offset_at + 8), f64(offset_at + 16)};

  if (count == 0) throw InputError(file, "no points");
  const std::uint64_t room = (data.size() - first_point) / record_length;
  if (count > room)
    throw InputError(file, "truncated: header says " + std::to_string(count) + " points, data holds " +
                               std::to_string(room));
  if (count > options.max_points)
    throw InputError(file, "header says " + std::to_string(count) + " points, more than the limit of " +
                               std::to_string(options.max_points));
  RawPoints raw;
  raw.points.resize(static_cast<std::size_t>(count));
  const char* record = data.data() + first_point;
  for (std::size_t i = 0; i < raw.points.size(); ++i, record += record_length)
    for (int k = 0; k < 3; ++k)
      raw.points[i][k] = static_cast<double>(load<std::int32_t>(record + 4 * k, swap)) * scale[k] + offset[k];
  return raw;
}

}  // namespace sharplines::io_detail
