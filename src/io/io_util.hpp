// Internal helpers shared by the readers and writers of src/io/: whole-file reads,
// atomic writes, number parsing and formatting.
#pragma once

#include "sharplines/atomic_file.hpp"
#include "sharplines/error.hpp"
#include "sharplines/io.hpp"
#include "sharplines/mesh.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sharplines::io_detail {

// A file's whole content: mapped read-only with its pages populated up front (on this kind
// of machine per-page faults, not decoding, dominate reading a large file), or read into
// memory when mapping is not possible.
class FileBuffer {
 public:
  FileBuffer() = default;
  FileBuffer(FileBuffer&& o) noexcept { *this = std::move(o); }
  FileBuffer& operator=(FileBuffer&& o) noexcept;
  ~FileBuffer();
  std::string_view view() const { return {data_, size_}; }

 private:
  friend FileBuffer read_whole_file(const std::filesystem::path& path);
  friend FileBuffer read_stdin(const std::string& name);
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;
  std::unique_ptr<char[]> owned_;
};

// Throws InputError for a missing, unreadable or empty file.
FileBuffer read_whole_file(const std::filesystem::path& path);
// All of standard input, read to its end (input `-`); InputError(name) when it is empty or
// cannot be read.
FileBuffer read_stdin(const std::string& name);


// Lower-case extension with its dot (".ply"), or "" when there is none.
std::string lower_extension(const std::filesystem::path& path);

// The words of one line, split at spaces and tabs.
inline std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    if (j > i) words.push_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

// Parses a whole token as a double (accepts a leading '+', nan and inf). False on failure.
inline bool parse_double(std::string_view token, double& out) {
  const char* first = token.data();
  const char* last = first + token.size();
  if (first != last && *first == '+') ++first;
  if (first == last) return false;
  auto [ptr, ec] = std::from_chars(first, last, out);
  if (ec == std::errc::result_out_of_range) {
    // from_chars refuses values that overflow or underflow; keep their sign and magnitude.
    const bool negative = *first == '-';
    const char* e = std::find_if(first, last, [](char c) { return c == 'e' || c == 'E'; });
    const bool tiny = e != last && e + 1 != last && e[1] == '-';
    out = tiny ? (negative ? -0.0 : 0.0)
               : (negative ? -std::numeric_limits<double>::infinity()
                           : std::numeric_limits<double>::infinity());
    return ptr == last;
  }
  return ec == std::errc() && ptr == last;
}

// Appends the shortest text that reads back as exactly `v`.
inline void append_double(std::string& out, double v) {
  char buf[32];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, ptr);
}
inline void append_uint(std::string& out, std::uint64_t v) {
  char buf[24];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, ptr);
}

// Unaligned load of a T stored with the given byte order.
template <class T>
inline T load(const char* p, bool swap) {
  char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

// Appends T in little-endian byte order.
template <class T>
inline void store_le(char* p, T v) {
  std::memcpy(p, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(p[i], p[sizeof(T) - 1 - i]);
}

// Binary coordinates for a resolved precision (float32 or float64): the PLY header lines
// for x y z, and the 12 or 24 bytes of one point (returns the byte after them).
std::string ply_xyz_properties(Precision precision);
char* store_xyz_le(char* out, const Vec3& q, Precision precision);
inline std::size_t xyz_bytes(Precision precision) { return precision == Precision::float32 ? 12 : 24; }

// Writes a whole output file: staged in options.staged when set, else atomically now.
void write_output(const std::filesystem::path& path, std::string_view content, const WriteOptions& options);

// The text of a .vtp lines file (curves_vtp.cpp).
std::string curves_vtp(const Curves& curves, Precision precision);

// Points as decoded by one format reader, before non-finite rows are dropped.
struct RawPoints {
  std::vector<Vec3> points;
  std::vector<double> property;  // empty, or one value per point
};

// Drops rows with a non-finite coordinate (or refuses them with options.strict), counts
// them into stats, and refuses an empty result ("no points").
PointsWithProperty finish_points(RawPoints raw, const std::string& file,
                                 const ReadOptions& options, ReadStats* stats);

// The format readers. `property` may be empty (no property wanted).
RawPoints read_ply_points(std::string_view data, const std::string& file,
                          const std::string& property, const ReadOptions& options);
RawPoints read_pcd_points(std::string_view data, const std::string& file,
                          const std::string& property, const ReadOptions& options);
RawPoints read_text_points(std::string_view data, const std::string& file,
                           const ReadOptions& options);
RawPoints read_obj_points(std::string_view data, const std::string& file,
                          const ReadOptions& options);
RawPoints read_las_points(std::string_view data, const std::string& file, const ReadOptions& options);

// read_mesh on a file's bytes; `ext` (".off" ".stl" ".obj" ".ply") picks the format.
TriangleMesh read_mesh_bytes(std::string_view data, const std::string& file, std::string_view ext);
// The points of an OFF (its vertices) or STL (the distinct corners of its triangles) file,
// through read_mesh's decoders; `ext` is ".off" or ".stl".
RawPoints read_mesh_points(std::string_view data, const std::string& file, std::string_view ext,
                           const ReadOptions& options);

}  // namespace sharplines::io_detail
