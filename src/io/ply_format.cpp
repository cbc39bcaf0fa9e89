#include "io/ply_format.hpp"

#include "io/io_util.hpp"
#include "sharplines/error.hpp"

#include <bit>

namespace sharplines::io_detail {

namespace {

bool parse_type(std::string_view s, PlyType& t) {
  struct Name { std::string_view name; PlyType type; };
  static constexpr Name names[] = {
      {"char", PlyType::i8},    {"int8", PlyType::i8},     {"uchar", PlyType::u8},
      {"uint8", PlyType::u8},   {"short", PlyType::i16},   {"int16", PlyType::i16},
      {"ushort", PlyType::u16}, {"uint16", PlyType::u16},  {"int", PlyType::i32},
      {"int32", PlyType::i32},  {"uint", PlyType::u32},    {"uint32", PlyType::u32},
      {"float", PlyType::f32},  {"float32", PlyType::f32}, {"double", PlyType::f64},
      {"float64", PlyType::f64}};
  for (const Name& n : names)
    if (n.name == s) {
      t = n.type;
      return true;
    }
  return false;
}

double load_binary(PlyType t, const char* p, bool swap) {
  switch (t) {
    case PlyType::i8: return static_cast<double>(static_cast<std::int8_t>(*p));
    case PlyType::u8: return static_cast<double>(static_cast<std::uint8_t>(*p));
    case PlyType::i16: return load<std::int16_t>(p, swap);
    case PlyType::u16: return load<std::uint16_t>(p, swap);
    case PlyType::i32: return load<std::int32_t>(p, swap);
    case PlyType::u32: return load<std::uint32_t>(p, swap);
    case PlyType::f32: return load<float>(p, swap);
    case PlyType::f64: return load<double>(p, swap);
  }
  return 0.0;
}

// Walks the data section of a PLY, element after element, in either encoding.
class Walker {
 public:
  Walker(const PlyHeader& h, std::string_view data, const std::string& file)
      : data_(data), pos_(h.data_offset), file_(file), ascii_(h.format == PlyFormat::ascii),
        swap_((h.format == PlyFormat::binary_be) != (std::endian::native == std::endian::big)) {}

  std::size_t remaining() const { return data_.size() - pos_; }
  bool ascii() const { return ascii_; }

  // Reads one value of type t; false at the end of the data. Throws on a bad ascii token.
  bool next(PlyType t, double& v) {
    if (!ascii_) {
      const std::size_t n = ply_type_size(t);
      if (remaining() < n) return false;
      v = load_binary(t, data_.data() + pos_, swap_);
      pos_ += n;
      return true;
    }
    while (pos_ < data_.size() && is_space(data_[pos_])) ++pos_;
    if (pos_ == data_.size()) return false;
    std::size_t end = pos_;
    while (end < data_.size() && !is_space(data_[end])) ++end;
    const std::string_view token = data_.substr(pos_, end - pos_);
    if (!parse_double(token, v))
      throw InputError(file_, "not a number in the ascii data: '" + std::string(token.substr(0, 40)) + "'");
    pos_ = end;
    return true;
  }

  // Skips `n` values of type t (binary only: in ascii they are read one by one).
  bool skip(PlyType t, std::uint64_t n) {
    if (!ascii_) {
      const std::size_t size = ply_type_size(t);
      if (n > remaining() / size) return false;
      pos_ += static_cast<std::size_t>(n) * size;
      return true;
    }
    double v;
    for (std::uint64_t i = 0; i < n; ++i)
      if (!next(t, v)) return false;
    return true;
  }

  const char* raw() const { return data_.data() + pos_; }
  void advance(std::size_t n) { pos_ += n; }
  bool swap() const { return swap_; }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  std::string_view data_;
  std::size_t pos_;
  const std::string& file_;
  bool ascii_;
  bool swap_;
};

// Reads one row of `e`; values of the kept scalar properties go to `out` (by position in
// `slot`, -1 for not kept). False when the data ends inside the row.
bool read_row(Walker& w, const PlyElement& e, const std::vector<int>& slot, double* out,
              const std::string& file) {
  for (std::size_t p = 0; p < e.properties.size(); ++p) {
    const PlyProperty& prop = e.properties[p];
    double v;
    if (prop.is_list) {
      if (!w.next(prop.count_type, v)) return false;
      // Range first: casting a double of 2^64 or more to an integer is undefined.
      if (!(v >= 0) || !(v < 18446744073709551616.0) ||
          v != static_cast<double>(static_cast<std::uint64_t>(v)))
        throw InputError(file, "bad list length in element '" + e.name + "'");
      if (!w.skip(prop.type, static_cast<std::uint64_t>(v))) return false;
    } else if (slot[p] >= 0 || w.ascii()) {
      if (!w.next(prop.type, v)) return false;
      if (slot[p] >= 0) out[slot[p]] = v;
    } else if (!w.skip(prop.type, 1)) {
      return false;
    }
  }
  return true;
}

// The fewest bytes one row can take: its scalars, list counts, and in ascii one character
// and one separator per value (the last separator may be missing).
std::uint64_t min_row_bytes(const PlyElement& e, bool ascii) {
  std::uint64_t n = 0;
  for (const PlyProperty& p : e.properties)
    n += ascii ? 2 : ply_type_size(p.is_list ? p.count_type : p.type);
  return n;
}

std::string truncated(const PlyElement& e, const std::string& noun, std::uint64_t held,
                      bool at_most) {
  return "truncated: header says " + std::to_string(e.count) + " " + noun + ", data holds " +
         (at_most ? "at most " : "") + std::to_string(held);
}

// Moves `w` past the elements stored before element `element`.
void skip_elements_before(Walker& w, const PlyHeader& header, std::size_t element, const std::string& file) {
  for (std::size_t i = 0; i < element; ++i) {
    const PlyElement& e = header.elements[i];
    if (e.properties.empty()) continue;  // rows without properties take no bytes
    const std::vector<int> none(e.properties.size(), -1);
    // In ascii the last value needs no separator after it, hence the + 1.
    const std::uint64_t min_bytes = min_row_bytes(e, w.ascii());
    const std::uint64_t room = w.remaining() + (w.ascii() ? 1 : 0);
    if (min_bytes > 0 && e.count > room / min_bytes)
      throw InputError(file, truncated(e, "'" + e.name + "' rows", room / min_bytes, true));
    bool fixed = !w.ascii();
    std::uint64_t stride = 0;
    for (const PlyProperty& p : e.properties) {
      fixed = fixed && !p.is_list;
      stride += ply_type_size(p.type);
    }
    if (fixed) {
      w.advance(static_cast<std::size_t>(e.count * stride));  // bounded by the check above
      continue;
    }
    for (std::uint64_t r = 0; r < e.count; ++r)
      if (!read_row(w, e, none, nullptr, file)) throw InputError(file, truncated(e, "'" + e.name + "' rows", r, false));
  }
}

// Refuses, before anything is allocated, a row count the remaining data cannot hold or
// above the limit (the checks read_ply_element makes, for an element with lists).
void check_row_count(const Walker& w, const PlyElement& e, std::uint64_t max_rows, const std::string& file,
                     const std::string& noun) {
  const std::uint64_t min_bytes = min_row_bytes(e, w.ascii());
  const std::uint64_t can_hold = min_bytes == 0 ? e.count : (w.remaining() + (w.ascii() ? 1 : 0)) / min_bytes;
  if (e.count > can_hold) throw InputError(file, truncated(e, noun, can_hold, true));
  if (e.count > max_rows)
    throw InputError(file, "header says " + std::to_string(e.count) + " " + noun +
                               ", more than the limit of " + std::to_string(max_rows));
}

}  // namespace

std::size_t ply_type_size(PlyType type) {
  switch (type) {
    case PlyType::i8:
    case PlyType::u8: return 1;
    case PlyType::i16:
    case PlyType::u16: return 2;
    case PlyType::i32:
    case PlyType::u32:
    case PlyType::f32: return 4;
    case PlyType::f64: return 8;
  }
  return 1;
}

int PlyElement::find_scalar(std::string_view property) const {
  for (std::size_t i = 0; i < properties.size(); ++i)
    if (!properties[i].is_list && properties[i].name == property) return static_cast<int>(i);
  return -1;
}

int PlyHeader::find_element(std::string_view name) const {
  for (std::size_t i = 0; i < elements.size(); ++i)
    if (elements[i].name == name) return static_cast<int>(i);
  return -1;
}

PlyHeader parse_ply_header(std::string_view data, const std::string& file) {
  PlyHeader h;
  std::size_t pos = 0;
  bool have_format = false, ended = false;
  int line_no = 0;
  while (pos < data.size() && !ended) {
    std::size_t eol = data.find('\n', pos);
    if (eol == std::string_view::npos) eol = data.size();
    std::string_view line = data.substr(pos, eol - pos);
    pos = eol < data.size() ? eol + 1 : eol;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++line_no;
    const std::vector<std::string_view> w = split_words(line);
    const std::string where = "PLY header line " + std::to_string(line_no) + ": ";
    if (line_no == 1) {
      if (w.size() != 1 || w[0] != "ply") throw InputError(file, "not a PLY file (no 'ply' magic line)");
      continue;
    }
    if (w.empty()) continue;
    if (w[0] == "comment" || w[0] == "obj_info") {
      const std::size_t at = line.find(w[0]) + w[0].size();
      std::string_view rest = line.substr(at);
      while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
      h.comments.emplace_back(rest);
    } else if (w[0] == "format") {
      if (w.size() < 2) throw InputError(file, where + "format without a name");
      if (w[1] == "ascii") h.format = PlyFormat::ascii;
      else if (w[1] == "binary_little_endian") h.format = PlyFormat::binary_le;
      else if (w[1] == "binary_big_endian") h.format = PlyFormat::binary_be;
      else throw InputError(file, where + "unknown format '" + std::string(w[1]) + "'");
      have_format = true;
    } else if (w[0] == "element") {
      PlyElement e;
      if (w.size() != 3) throw InputError(file, where + "expected 'element <name> <count>'");
      e.name = std::string(w[1]);
      auto [p, ec] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), e.count);
      if (ec != std::errc() || p != w[2].data() + w[2].size())
        throw InputError(file, where + "bad element count '" + std::string(w[2]) + "'");
      h.elements.push_back(std::move(e));
    } else if (w[0] == "property") {
      if (h.elements.empty()) throw InputError(file, where + "property before any element");
      PlyProperty p;
      bool ok;
      if (w.size() == 5 && w[1] == "list") {
        p.is_list = true;
        ok = parse_type(w[2], p.count_type) && parse_type(w[3], p.type);
        ok = ok && p.count_type != PlyType::f32 && p.count_type != PlyType::f64;
        p.name = std::string(w[4]);
      } else {
        ok = w.size() == 3 && parse_type(w[1], p.type);
        if (ok) p.name = std::string(w[2]);
      }
      if (!ok) throw InputError(file, where + "bad property '" + std::string(line) + "'");
      h.elements.back().properties.push_back(std::move(p));
    } else if (w[0] == "end_header") {
      ended = true;
    } else {
      throw InputError(file, where + "unexpected '" + std::string(w[0]) + "'");
    }
  }
  if (!ended) throw InputError(file, "PLY header has no end_header");
  if (!have_format) throw InputError(file, "PLY header has no format line");
  h.data_offset = pos;
  return h;
}

PlyTable read_ply_element(const PlyHeader& header, std::string_view data, std::size_t element,
                          const std::vector<int>& columns, std::uint64_t max_rows,
                          const std::string& file, const std::string& noun) {
  struct TableSink : PlyRowSink {
    PlyTable t;
    void begin(std::uint64_t rows) override {
      t.rows = rows;
      t.values.resize(static_cast<std::size_t>(rows) * t.width);
    }
    void row(std::uint64_t i, const double* v) override {
      std::copy(v, v + t.width, t.values.begin() + static_cast<std::ptrdiff_t>(i * t.width));
    }
  } sink;
  sink.t.width = columns.size();
  decode_ply_element(header, data, element, columns, max_rows, file, noun, sink);
  return std::move(sink.t);
}

void decode_ply_element(const PlyHeader& header, std::string_view data, std::size_t element,
                        const std::vector<int>& columns, std::uint64_t max_rows,
                        const std::string& file, const std::string& noun, PlyRowSink& sink) {
  Walker w(header, data, file);
  skip_elements_before(w, header, element, file);

  const PlyElement& e = header.elements[element];
  const std::size_t width = columns.size();
  std::vector<double> values(width);
  std::vector<int> slot(e.properties.size(), -1);
  for (std::size_t c = 0; c < columns.size(); ++c) slot[static_cast<std::size_t>(columns[c])] = static_cast<int>(c);

  bool fixed = !w.ascii();
  std::uint64_t stride = 0;
  for (const PlyProperty& p : e.properties) {
    fixed = fixed && !p.is_list;
    stride += ply_type_size(p.type);
  }
  if (fixed && stride > 0 && e.count > w.remaining() / stride)
    throw InputError(file, truncated(e, noun, w.remaining() / stride, false));
  check_row_count(w, e, max_rows, file, noun);

  sink.begin(e.count);
  if (fixed) {
    // Fast path: every row has the same layout; decode straight from the buffer.
    std::vector<std::size_t> offset(width);
    std::vector<PlyType> type(width);
    for (std::size_t c = 0; c < width; ++c) {
      std::size_t off = 0;
      for (int p = 0; p < columns[c]; ++p) off += ply_type_size(e.properties[static_cast<std::size_t>(p)].type);
      offset[c] = off;
      type[c] = e.properties[static_cast<std::size_t>(columns[c])].type;
    }
    const char* base = w.raw();
    const bool swap = w.swap();
    for (std::uint64_t r = 0; r < e.count; ++r, base += stride) {
      for (std::size_t c = 0; c < width; ++c) values[c] = load_binary(type[c], base + offset[c], swap);
      sink.row(r, values.data());
    }
    return;
  }
  for (std::uint64_t r = 0; r < e.count; ++r) {
    if (!read_row(w, e, slot, values.data(), file)) throw InputError(file, truncated(e, noun, r, false));
    sink.row(r, values.data());
  }
}

void decode_ply_list(const PlyHeader& header, std::string_view data, std::size_t element, int list,
                     std::uint64_t max_rows, const std::string& file, const std::string& noun,
                     PlyListSink& sink) {
  Walker w(header, data, file);
  skip_elements_before(w, header, element, file);
  const PlyElement& e = header.elements[element];
  check_row_count(w, e, max_rows, file, noun);
  sink.begin(e.count);
  std::vector<double> items;
  for (std::uint64_t r = 0; r < e.count; ++r) {
    for (std::size_t p = 0; p < e.properties.size(); ++p) {
      const PlyProperty& prop = e.properties[p];
      double v;
      bool ok = true;
      if (!prop.is_list) {
        ok = w.skip(prop.type, 1);
      } else {
        ok = w.next(prop.count_type, v);
        if (ok && (!(v >= 0) || !(v < 18446744073709551616.0) || v != static_cast<double>(static_cast<std::uint64_t>(v))))
          throw InputError(file, "bad list length in element '" + e.name + "'");
        const auto n = ok ? static_cast<std::uint64_t>(v) : 0;
        if (ok && static_cast<int>(p) != list) {
          ok = w.skip(prop.type, n);
        } else if (ok) {
          // Each item takes at least one byte (binary) or two (ascii): a length past the
          // data is a truncation, found before allocating for it.
          if (n > w.remaining() / (w.ascii() ? 1 : ply_type_size(prop.type)) + 1)
            throw InputError(file, truncated(e, noun, r, false));
          items.resize(static_cast<std::size_t>(n));
          for (std::size_t k = 0; k < items.size() && ok; ++k) ok = w.next(prop.type, items[k]);
        }
      }
      if (!ok) throw InputError(file, truncated(e, noun, r, false));
    }
    sink.row(r, items.data(), items.size());
  }
}

}  // namespace sharplines::io_detail
