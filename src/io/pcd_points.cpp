// PCD point clouds: ascii, binary and binary_compressed (what PCL's writeBinaryCompressed
// and Open3D's compressed=True write: LZF, decoded by Debian's liblzf).
#include "io/io_util.hpp"

#include <bit>

#include <liblzf/lzf.h>

namespace sharplines::io_detail {

namespace {

struct PcdField {
  std::string name;
  std::size_t size = 4;
  char type = 'F';  // F float, I signed, U unsigned
  std::size_t count = 1;
  std::size_t offset = 0;  // byte offset in a binary row
};

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> w;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    if (j > i) w.push_back(line.substr(i, j - i));
    i = j;
  }
  return w;
}

std::uint64_t to_count(std::string_view s, const std::string& file, const char* what) {
  std::uint64_t v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size())
    throw InputError(file, std::string("PCD header: bad ") + what + " '" + std::string(s) + "'");
  return v;
}

// PCD binary data is written in the writer's native order, which is little endian in practice.
double load_field(const PcdField& f, const char* p) {
  constexpr bool swap = std::endian::native == std::endian::big;
  switch (f.type) {
    case 'F': return f.size == 4 ? double{load<float>(p, swap)} : load<double>(p, swap);
    case 'I':
      switch (f.size) {
        case 1: return static_cast<double>(static_cast<std::int8_t>(*p));
        case 2: return load<std::int16_t>(p, swap);
        case 4: return load<std::int32_t>(p, swap);
        default: return static_cast<double>(load<std::int64_t>(p, swap));
      }
    default:
      switch (f.size) {
        case 1: return static_cast<double>(static_cast<std::uint8_t>(*p));
        case 2: return load<std::uint16_t>(p, swap);
        case 4: return load<std::uint32_t>(p, swap);
        default: return static_cast<double>(load<std::uint64_t>(p, swap));
      }
  }
}

}  // namespace

RawPoints read_pcd_points(std::string_view data, const std::string& file,
                          const std::string& property, const ReadOptions& options) {
  std::vector<PcdField> fields;
  std::vector<std::size_t> sizes, counts;
  std::string types;
  std::uint64_t width = 0, height = 1, points = 0;
  bool have_points = false, have_width = false;
  std::string encoding;
  std::size_t pos = 0;
  while (pos < data.size() && encoding.empty()) {
    std::size_t eol = data.find('\n', pos);
    if (eol == std::string_view::npos) eol = data.size();
    std::string_view line = data.substr(pos, eol - pos);
    pos = eol < data.size() ? eol + 1 : eol;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::vector<std::string_view> w = words(line);
    if (w.empty() || w[0].front() == '#') continue;
    const std::string_view key = w[0];
    if (key == "VERSION" || key == "VIEWPOINT") {
    } else if (key == "FIELDS") {
      for (std::size_t i = 1; i < w.size(); ++i) fields.push_back(PcdField{std::string(w[i])});
    } else if (key == "SIZE") {
      for (std::size_t i = 1; i < w.size(); ++i) sizes.push_back(static_cast<std::size_t>(to_count(w[i], file, "SIZE")));
    } else if (key == "TYPE") {
      for (std::size_t i = 1; i < w.size(); ++i) types += w[i].size() == 1 ? w[i][0] : '?';
    } else if (key == "COUNT") {
      for (std::size_t i = 1; i < w.size(); ++i) counts.push_back(static_cast<std::size_t>(to_count(w[i], file, "COUNT")));
    } else if (key == "WIDTH" && w.size() == 2) {
      width = to_count(w[1], file, "WIDTH");
      have_width = true;
    } else if (key == "HEIGHT" && w.size() == 2) {
      height = to_count(w[1], file, "HEIGHT");
    } else if (key == "POINTS" && w.size() == 2) {
      points = to_count(w[1], file, "POINTS");
      have_points = true;
    } else if (key == "DATA" && w.size() == 2) {
      encoding = std::string(w[1]);
    } else {
      throw InputError(file, "not a PCD header line: '" + std::string(line.substr(0, 60)) + "'");
    }
  }
  if (encoding.empty()) throw InputError(file, "PCD header has no DATA line");
  if (encoding != "ascii" && encoding != "binary" && encoding != "binary_compressed")
    throw InputError(file, "unknown PCD DATA '" + encoding + "'");
  if (fields.empty()) throw InputError(file, "PCD header has no FIELDS");
  if (counts.empty()) counts.assign(fields.size(), 1);
  if (sizes.size() != fields.size() || types.size() != fields.size() || counts.size() != fields.size())
    throw InputError(file, "PCD header: FIELDS, SIZE, TYPE and COUNT disagree in length");
  std::size_t row_bytes = 0;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    PcdField& f = fields[i];
    f.size = sizes[i];
    f.type = types[i];
    f.count = counts[i];
    const bool ok = (f.type == 'F' && (f.size == 4 || f.size == 8)) ||
                    ((f.type == 'I' || f.type == 'U') && (f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8));
    if (!ok || f.count == 0 || f.count > 1'000'000)
      throw InputError(file, "PCD header: unsupported field '" + f.name + "' (SIZE " + std::to_string(f.size) +
                                 " TYPE " + std::string(1, f.type) + " COUNT " + std::to_string(f.count) + ")");
    f.offset = row_bytes;
    row_bytes += f.size * f.count;
  }
  if (!have_points) {
    if (!have_width) throw InputError(file, "PCD header has neither POINTS nor WIDTH");
    if (height != 0 && width > std::numeric_limits<std::uint64_t>::max() / height)
      throw InputError(file, "PCD header: WIDTH x HEIGHT overflows");
    points = width * height;
  }
  auto find = [&](std::string_view name) -> int {
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (fields[i].name == name) return static_cast<int>(i);
    return -1;
  };
  const int fx = find("x"), fy = find("y"), fz = find("z");
  if (fx < 0 || fy < 0 || fz < 0) throw InputError(file, "PCD has no x, y or z field");
  const int fp = property.empty() ? -1 : find(property);
  if (points == 0) throw InputError(file, "no points");
  // The file-size checks below come first: a count the data cannot hold is a broken file.
  auto check_limit = [&] {
    if (points > options.max_points)
      throw InputError(file, "header says " + std::to_string(points) + " points, more than the limit of " +
                                 std::to_string(options.max_points));
  };

  const std::size_t remaining = data.size() - pos;
  RawPoints raw;
  if (encoding == "binary_compressed") {
    // PCL's layout (pcd_io.cpp): uint32 compressed size, uint32 uncompressed size, then the
    // LZF stream of the fields one after the other (all x, then all y, ...), each field's
    // block POINTS x SIZE x COUNT bytes.
    if (remaining < 8) throw InputError(file, "truncated: binary_compressed PCD without its sizes");
    constexpr bool swap = std::endian::native == std::endian::big;
    const std::uint64_t packed = load<std::uint32_t>(data.data() + pos, swap);
    const std::uint64_t unpacked = load<std::uint32_t>(data.data() + pos + 4, swap);
    if (packed > remaining - 8)
      throw InputError(file, "truncated: compressed data of " + std::to_string(packed) + " bytes, file holds " +
                                 std::to_string(remaining - 8));
    if (points > unpacked / row_bytes || points * row_bytes != unpacked)
      throw InputError(file, "binary_compressed PCD: " + std::to_string(unpacked) + " bytes uncompressed, " +
                                 std::to_string(points) + " points of " + std::to_string(row_bytes) + " bytes need " +
                                 (points > unpacked / row_bytes ? "more" : std::to_string(points * row_bytes)));
    // LZF expands at most ~88x (a 3-byte back reference copies 264 bytes): refuse, before
    // allocating, a size the compressed data cannot hold.
    if (unpacked > 100 * packed + 64)
      throw InputError(file, "binary_compressed PCD: " + std::to_string(packed) + " compressed bytes cannot hold " +
                                 std::to_string(unpacked));
    check_limit();
    std::vector<char> columns(static_cast<std::size_t>(unpacked));
    if (lzf_decompress(data.data() + pos + 8, static_cast<unsigned>(packed), columns.data(),
                       static_cast<unsigned>(unpacked)) != unpacked)
      throw InputError(file, "binary_compressed PCD: corrupt LZF data");
    raw.points.resize(static_cast<std::size_t>(points));
    if (fp >= 0) raw.property.resize(static_cast<std::size_t>(points));
    const std::size_t n = raw.points.size();
    auto value = [&](int f, std::size_t i) {
      const PcdField& field = fields[static_cast<std::size_t>(f)];
      return load_field(field, columns.data() + n * field.offset + i * field.size * field.count);
    };
    for (std::size_t i = 0; i < n; ++i) {
      raw.points[i] = Vec3(value(fx, i), value(fy, i), value(fz, i));
      if (fp >= 0) raw.property[i] = value(fp, i);
    }
    return raw;
  }
  if (encoding == "binary") {
    if (points > remaining / row_bytes)
      throw InputError(file, "truncated: header says " + std::to_string(points) + " points, data holds " +
                                 std::to_string(remaining / row_bytes));
    check_limit();
    raw.points.resize(static_cast<std::size_t>(points));
    if (fp >= 0) raw.property.resize(static_cast<std::size_t>(points));
    const PcdField &X = fields[static_cast<std::size_t>(fx)], &Y = fields[static_cast<std::size_t>(fy)],
                   &Z = fields[static_cast<std::size_t>(fz)];
    const char* row = data.data() + pos;
    for (std::size_t i = 0; i < raw.points.size(); ++i, row += row_bytes) {
      raw.points[i] = Vec3(load_field(X, row + X.offset), load_field(Y, row + Y.offset), load_field(Z, row + Z.offset));
      if (fp >= 0) raw.property[i] = load_field(fields[static_cast<std::size_t>(fp)], row + fields[static_cast<std::size_t>(fp)].offset);
    }
    return raw;
  }

  // ascii: one point per line, each field's COUNT values in order.
  std::size_t values_per_row = 0;
  std::vector<std::size_t> first_value(fields.size());
  for (std::size_t i = 0; i < fields.size(); ++i) {
    first_value[i] = values_per_row;
    values_per_row += fields[i].count;
  }
  const std::uint64_t can_hold = (remaining + 1) / (2 * values_per_row);
  if (points > can_hold)
    throw InputError(file, "truncated: header says " + std::to_string(points) + " points, data holds at most " +
                               std::to_string(can_hold));
  check_limit();
  raw.points.reserve(static_cast<std::size_t>(points));
  if (fp >= 0) raw.property.reserve(static_cast<std::size_t>(points));
  const std::size_t ix = first_value[static_cast<std::size_t>(fx)], iy = first_value[static_cast<std::size_t>(fy)],
                    iz = first_value[static_cast<std::size_t>(fz)];
  const std::size_t ip = fp >= 0 ? first_value[static_cast<std::size_t>(fp)] : 0;
  const std::size_t needed = std::max({ix, iy, iz, ip}) + 1;
  std::vector<double> v(needed);
  std::uint64_t line_no = static_cast<std::uint64_t>(std::count(data.begin(), data.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
  while (pos < data.size() && raw.points.size() < points) {
    std::size_t eol = data.find('\n', pos);
    if (eol == std::string_view::npos) eol = data.size();
    const std::string_view line = data.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    std::size_t k = 0, i = 0;
    while (k < needed) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      if (i == line.size()) break;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
      if (!parse_double(line.substr(i, j - i), v[k]))
        throw InputError(file, "line " + std::to_string(line_no) + ": not a number: '" +
                                   std::string(line.substr(i, std::min<std::size_t>(j - i, 40))) + "'");
      ++k;
      i = j;
    }
    if (k == 0) continue;  // blank line
    if (k < needed) throw InputError(file, "line " + std::to_string(line_no) + ": too few values");
    raw.points.emplace_back(v[ix], v[iy], v[iz]);
    if (fp >= 0) raw.property.push_back(v[ip]);
  }
  if (raw.points.size() < points)
    throw InputError(file, "truncated: header says " + std::to_string(points) + " points, data holds " +
                               std::to_string(raw.points.size()));
  return raw;
}

}  // namespace sharplines::io_detail
