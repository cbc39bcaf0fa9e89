// Internal: the PLY header and a decoder for one element's scalar properties, shared by the
// point reader and the line reader. Handles ascii and both binary byte orders, list
// properties, and elements of any kind before the one wanted.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sharplines::io_detail {

enum class PlyType : std::uint8_t { i8, u8, i16, u16, i32, u32, f32, f64 };
std::size_t ply_type_size(PlyType type);

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::f32;  // the item type for a list
  bool is_list = false;
  PlyType count_type = PlyType::u8;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;

  // Index of the scalar (non-list) property of that name, or -1.
  int find_scalar(std::string_view property) const;
};

enum class PlyFormat : std::uint8_t { ascii, binary_le, binary_be };

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  std::vector<std::string> comments;
  std::size_t data_offset = 0;  // first byte after end_header's line

  int find_element(std::string_view name) const;
};

// Throws InputError(file, ...) for anything that is not a well-formed PLY header.
PlyHeader parse_ply_header(std::string_view data, const std::string& file);

// Scalar properties of one element, decoded to double, row-major (rows x width).
struct PlyTable {
  std::uint64_t rows = 0;
  std::size_t width = 0;
  std::vector<double> values;
};

// Receives the decoded rows of one element: begin(rows) once (rows already checked against
// the file size and the limit), then row(i, values) for each row, values in column order.
class PlyRowSink {
 public:
  virtual ~PlyRowSink() = default;
  virtual void begin(std::uint64_t rows) = 0;
  virtual void row(std::uint64_t i, const double* values) = 0;
};

// As read_ply_element, but hands each row to `sink` instead of keeping a table.
void decode_ply_element(const PlyHeader& header, std::string_view data, std::size_t element,
                        const std::vector<int>& columns, std::uint64_t max_rows,
                        const std::string& file, const std::string& noun, PlyRowSink& sink);

// Receives the rows of one list property (a face's vertex_indices): begin(rows) once, then
// row(i, items, n) for each row, the n items decoded to double.
class PlyListSink {
 public:
  virtual ~PlyListSink() = default;
  virtual void begin(std::uint64_t rows) = 0;
  virtual void row(std::uint64_t i, const double* items, std::size_t n) = 0;
};

// Decodes list property `list` of element `element` (skipping the elements before it and
// the element's other properties), with the same checks as read_ply_element.
void decode_ply_list(const PlyHeader& header, std::string_view data, std::size_t element, int list,
                     std::uint64_t max_rows, const std::string& file, const std::string& noun,
                     PlyListSink& sink);

// Decodes element `element` (skipping the elements stored before it), keeping the scalar
// properties whose indices are in `columns`, in that order. Refuses, before allocating, a
// count above max_rows or larger than the data could hold; a short file is "truncated:
// header says N <noun>, data holds M".
PlyTable read_ply_element(const PlyHeader& header, std::string_view data, std::size_t element,
                          const std::vector<int>& columns, std::uint64_t max_rows,
                          const std::string& file, const std::string& noun);

}  // namespace sharplines::io_detail
