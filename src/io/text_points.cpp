// Text point clouds (.xyz .txt .csv .asc .pts .xyzn .xyzrgb) and the `v` lines of OBJ files.
#include "io/io_util.hpp"

#include <optional>

namespace sharplines::io_detail {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
bool is_sep(char c) { return c == ',' || c == ';'; }

// Splits one line into fields: whitespace runs separate, and so does one comma or
// semicolon (with optional whitespace around it), so "1, 2, 3" and "1 2 3" both give three.
// Stops after `max_fields` fields. Returns how many it found.
std::size_t split_fields(std::string_view line, std::string_view* fields, std::size_t max_fields) {
  std::size_t n = 0, i = 0;
  while (n < max_fields) {
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i == line.size()) break;
    std::size_t j = i;
    while (j < line.size() && !is_blank(line[j]) && !is_sep(line[j])) ++j;
    fields[n++] = line.substr(i, j - i);
    while (j < line.size() && is_blank(line[j])) ++j;
    if (j < line.size() && is_sep(line[j])) {
      ++j;
      // A separator at the very end leaves no field behind it.
    }
    i = j;
  }
  return n;
}

// A header name, lower case, without quotes or a leading "//" (CloudCompare writes "//X,Y,Z").
std::string lower_unquoted(std::string_view s) {
  while (!s.empty() && s.front() == '/') s.remove_prefix(1);
  std::string out;
  for (char c : s)
    if (c != '"' && c != '\'') out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Calls f(line, line_no) for every line that is neither blank nor a # comment.
template <class F>
void for_each_line(std::string_view data, F&& f) {
  // A UTF-8 byte-order mark would make a numeric first line look like a header.
  std::size_t pos = data.starts_with("\xEF\xBB\xBF") ? 3 : 0;
  std::uint64_t line_no = 0;
  while (pos < data.size()) {
    const void* nl = std::memchr(data.data() + pos, '\n', data.size() - pos);
    const std::size_t eol = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - data.data()) : data.size();
    std::string_view line = data.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    std::size_t i = 0;
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i == line.size() || line[i] == '#') continue;
    f(line, line_no);
  }
}

// Reserves for one point per line (bounded by the limit): growing a large vector by
// doubling costs more, in copies and page faults, than one pass of memchr over the data.
void reserve_lines(std::string_view data, const ReadOptions& options, RawPoints& raw) {
  std::uint64_t lines = 1;
  for (const char* p = data.data(); (p = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(data.data() + data.size() - p)))); ++p)
    ++lines;
  raw.points.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(lines, options.max_points)));
}

}  // namespace

RawPoints read_text_points(std::string_view data, const std::string& file,
                           const ReadOptions& options) {
  RawPoints raw;
  reserve_lines(data, options, raw);
  std::size_t col[3] = {0, 1, 2};
  std::size_t need = 3;
  bool first = true;
  std::string_view fields[64];
  // A count line, one whole number alone before the first point: what CloudCompare writes
  // with -ADD_PTS_COUNT (after its header line) and what starts a Leica .pts file. The file
  // must then hold exactly that many points.
  // Leica's multi-scan .pts repeats it: blocks, each a count line and then its points; every
  // block must hold what its count says.
  std::uint64_t lines_before_points = 0;
  std::optional<std::uint64_t> announced;
  std::uint64_t count_line = 0, block_start = 0, blocks = 0;
  const auto check_block = [&] {
    const std::uint64_t held = raw.points.size() - block_start;
    if (!announced || *announced == held) return;
    if (blocks == 1)
      throw InputError(file, "count line says " + std::to_string(*announced) + " points, the file holds " +
                                 std::to_string(held));
    throw InputError(file, "line " + std::to_string(count_line) + ": count line says " + std::to_string(*announced) +
                               " points, its block holds " + std::to_string(held));
  };
  for_each_line(data, [&](std::string_view line, std::uint64_t line_no) {
    const std::size_t n = split_fields(line, fields, need);
    if (raw.points.empty() && !announced && lines_before_points < 2 && n == 1) {
      std::uint64_t count = 0;
      const std::string_view f = fields[0];
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), count);
      if (ec == std::errc() && end == f.data() + f.size()) {
        announced = count;  // a header line may still follow
        count_line = line_no;
        blocks = 1;
        ++lines_before_points;
        return;
      }
    }
    if (announced && !raw.points.empty() && n == 1) {
      std::uint64_t count = 0;
      const std::string_view f = fields[0];
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), count);
      if (ec == std::errc() && end == f.data() + f.size()) {  // the next block's count line
        ++blocks;
        check_block();  // the block before it (named as the multi-block file it is)
        announced = count;
        count_line = line_no;
        block_start = raw.points.size();
        return;
      }
    }
    ++lines_before_points;
    Vec3 p;
    bool ok = n == need;
    for (int k = 0; k < 3 && ok; ++k) ok = parse_double(fields[col[k]], p[k]);
    if (!ok && first) {
      // A header line: if it names x, y and z, those are the columns to read.
      std::string_view names[64];
      const std::size_t m = split_fields(line, names, 64);
      std::size_t found[3] = {SIZE_MAX, SIZE_MAX, SIZE_MAX};
      for (std::size_t i = 0; i < m; ++i) {
        const std::string name = lower_unquoted(names[i]);
        for (int k = 0; k < 3; ++k)
          if (name == std::string(1, static_cast<char>('x' + k)) && found[k] == SIZE_MAX) found[k] = i;
      }
      if (found[0] != SIZE_MAX && found[1] != SIZE_MAX && found[2] != SIZE_MAX) {
        need = 0;
        for (int k = 0; k < 3; ++k) {
          col[k] = found[k];
          need = std::max(need, found[k] + 1);
        }
      }
      first = false;
      return;
    }
    first = false;
    if (!ok)
      throw InputError(file, "line " + std::to_string(line_no) + ": expected " +
                                 (need == 3 ? std::string("three numbers (x y z)")
                                            : "numbers in columns " + std::to_string(col[0] + 1) + ", " +
                                                  std::to_string(col[1] + 1) + ", " + std::to_string(col[2] + 1)) +
                                 ", got '" + std::string(line.substr(0, 60)) + "'");
    if (raw.points.size() >= options.max_points)
      throw InputError(file, "more than the limit of " + std::to_string(options.max_points) + " points");
    raw.points.push_back(p);
  });
  check_block();
  return raw;
}

RawPoints read_obj_points(std::string_view data, const std::string& file,
                          const ReadOptions& options) {
  RawPoints raw;
  reserve_lines(data, options, raw);
  std::string_view fields[4];
  for_each_line(data, [&](std::string_view line, std::uint64_t line_no) {
    std::size_t i = 0;
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i + 1 >= line.size() || line[i] != 'v' || !is_blank(line[i + 1])) return;  // vt, vn, f, l...
    const std::size_t n = split_fields(line.substr(i + 1), fields, 3);
    Vec3 p;
    bool ok = n == 3;
    for (int k = 0; k < 3 && ok; ++k) ok = parse_double(fields[k], p[k]);
    if (!ok)
      throw InputError(file, "line " + std::to_string(line_no) + ": expected 'v x y z', got '" +
                                 std::string(line.substr(0, 60)) + "'");
    if (raw.points.size() >= options.max_points)
      throw InputError(file, "more than the limit of " + std::to_string(options.max_points) + " points");
    raw.points.push_back(p);
  });
  return raw;
}

}  // namespace sharplines::io_detail
