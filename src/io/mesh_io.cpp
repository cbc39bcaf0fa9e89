// read_mesh: OFF, STL (ascii and binary), OBJ and PLY triangle meshes.
#include "sharplines/mesh.hpp"

#include "io/io_util.hpp"
#include "io/ply_format.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sharplines {

namespace {

using namespace io_detail;

constexpr std::uint64_t kMaxVertices = std::numeric_limits<std::uint32_t>::max() - 1;

std::string at_line(std::uint64_t line_no) { return "line " + std::to_string(line_no) + ": "; }

// Calls f(line, line_no) for each line, '\r' and '#' comments removed (OBJ and OFF share
// the comment character).
template <class F>
void for_each_line(std::string_view data, F&& f) {
  std::size_t pos = 0;
  std::uint64_t line_no = 0;
  while (pos < data.size()) {
    std::size_t eol = data.find('\n', pos);
    if (eol == std::string_view::npos) eol = data.size();
    std::string_view line = data.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    f(line, line_no);
  }
}

// Appends the fan triangulation of one polygon.
void add_polygon(TriangleMesh& mesh, const std::vector<std::uint32_t>& corners) {
  for (std::size_t i = 2; i < corners.size(); ++i) mesh.triangles.push_back({corners[0], corners[i - 1], corners[i]});
}

bool parse_index(std::string_view token, long long& out) {
  auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), out);
  return ec == std::errc() && ptr == token.data() + token.size();
}

std::uint32_t checked_index(long long i, std::size_t vertices, const std::string& file, const std::string& where) {
  if (i < 0 || static_cast<unsigned long long>(i) >= vertices)
    throw InputError(file, where + "vertex index " + std::to_string(i) + " out of range (" + std::to_string(vertices) +
                               " vertices)");
  return static_cast<std::uint32_t>(i);
}

Vec3 parse_xyz(const std::vector<std::string_view>& w, std::size_t first, const std::string& file,
               const std::string& where, const char* expected) {
  Vec3 p;
  if (w.size() < first + 3 || !parse_double(w[first], p.x()) || !parse_double(w[first + 1], p.y()) ||
      !parse_double(w[first + 2], p.z()))
    throw InputError(file, where + "expected '" + expected + "'");
  return p;
}

TriangleMesh read_obj(std::string_view data, const std::string& file) {
  TriangleMesh mesh;
  std::vector<std::uint32_t> corners;
  for_each_line(data, [&](std::string_view line, std::uint64_t line_no) {
    const std::vector<std::string_view> w = split_words(line);
    if (w.empty()) return;
    if (w[0] == "v") {
      if (mesh.positions.size() >= kMaxVertices) throw InputError(file, "more than 2^32 - 2 vertices");
      mesh.positions.push_back(parse_xyz(w, 1, file, at_line(line_no), "v x y z"));
    } else if (w[0] == "f") {
      corners.clear();
      for (std::size_t i = 1; i < w.size(); ++i) {
        const std::string_view token = w[i].substr(0, w[i].find('/'));
        long long k = 0;
        if (!parse_index(token, k) || k == 0)
          throw InputError(file, at_line(line_no) + "bad vertex index '" + std::string(w[i]) + "'");
        const long long n = static_cast<long long>(mesh.positions.size());
        corners.push_back(checked_index(k > 0 ? k - 1 : n + k, mesh.positions.size(), file, at_line(line_no)));
      }
      if (corners.size() < 3) throw InputError(file, at_line(line_no) + "a face needs at least 3 vertices");
      add_polygon(mesh, corners);
    }
  });
  return mesh;
}

// OFF: "OFF" (or COFF, NOFF, STOFF...), the counts "V F E", V vertex lines, F face lines
// "n i1 .. in [colour]". Line-based, as the variants add columns after x y z.
TriangleMesh read_off(std::string_view data, const std::string& file) {
  TriangleMesh mesh;
  enum class Stage { magic, counts, vertices, faces, done } stage = Stage::magic;
  std::uint64_t counts[3] = {0, 0, 0};
  std::size_t have_counts = 0;
  std::uint64_t faces_read = 0;
  std::vector<std::uint32_t> corners;
  for_each_line(data, [&](std::string_view line, std::uint64_t line_no) {
    std::vector<std::string_view> w = split_words(line);
    if (w.empty() || stage == Stage::done) return;
    const std::string where = at_line(line_no);
    if (stage == Stage::magic) {
      const std::string_view magic = w[0];
      if (magic.size() < 3 || magic.substr(magic.size() - 3) != "OFF")
        throw InputError(file, "not an OFF file (no 'OFF' first line)");
      if (w.size() > 1 && w[1] == "BINARY") throw InputError(file, "binary OFF is not supported");
      w.erase(w.begin());
      stage = Stage::counts;
    }
    if (stage == Stage::counts) {
      for (std::string_view token : w) {
        if (have_counts == 3) break;
        long long v = 0;
        if (!parse_index(token, v) || v < 0) throw InputError(file, where + "bad count '" + std::string(token) + "'");
        counts[have_counts++] = static_cast<std::uint64_t>(v);
      }
      if (have_counts < 2) return;  // E may be missing; V F may follow on the next line
      if (counts[0] > kMaxVertices) throw InputError(file, "header says more than 2^32 - 2 vertices");
      // Each vertex and face takes a line of at least 6 characters: refuse absurd counts
      // before allocating for them.
      if (counts[0] > data.size() / 6 || counts[1] > data.size() / 6)
        throw InputError(file, "truncated: header says " + std::to_string(counts[0]) + " vertices and " +
                                   std::to_string(counts[1]) + " faces, more than the file can hold");
      mesh.positions.reserve(static_cast<std::size_t>(counts[0]));
      stage = counts[0] > 0 ? Stage::vertices : counts[1] > 0 ? Stage::faces : Stage::done;
      return;
    }
    if (stage == Stage::vertices) {
      mesh.positions.push_back(parse_xyz(w, 0, file, where, "x y z"));
      if (mesh.positions.size() == counts[0]) stage = counts[1] > 0 ? Stage::faces : Stage::done;
      return;
    }
    long long n = 0;
    if (!parse_index(w[0], n) || n < 3 || static_cast<std::size_t>(n) >= w.size())
      throw InputError(file, where + "expected 'n i1 .. in' with n >= 3 indices");
    corners.clear();
    for (long long i = 1; i <= n; ++i) {
      long long k = 0;
      if (!parse_index(w[static_cast<std::size_t>(i)], k))
        throw InputError(file, where + "bad vertex index '" + std::string(w[static_cast<std::size_t>(i)]) + "'");
      corners.push_back(checked_index(k, mesh.positions.size(), file, where));
    }
    add_polygon(mesh, corners);
    if (++faces_read == counts[1]) stage = Stage::done;
  });
  if (stage == Stage::magic) throw InputError(file, "not an OFF file (no 'OFF' first line)");
  if (stage == Stage::counts) throw InputError(file, "truncated: no vertex and face counts after 'OFF'");
  if (stage != Stage::done)
    throw InputError(file, "truncated: header says " + std::to_string(counts[0]) + " vertices and " +
                               std::to_string(counts[1]) + " faces, file holds " +
                               std::to_string(mesh.positions.size()) + " and " + std::to_string(faces_read));
  return mesh;
}

TriangleMesh read_stl_binary(std::string_view data, std::uint64_t n) {
  TriangleMesh mesh;
  mesh.positions.reserve(static_cast<std::size_t>(3 * n));
  mesh.triangles.reserve(static_cast<std::size_t>(n));
  const bool swap = std::endian::native == std::endian::big;
  for (std::uint64_t t = 0; t < n; ++t) {
    const char* p = data.data() + 84 + 50 * t + 12;  // after the facet normal (ignored)
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (int c = 0; c < 3; ++c)
      mesh.positions.emplace_back(load<float>(p + 12 * c, swap), load<float>(p + 12 * c + 4, swap),
                                  load<float>(p + 12 * c + 8, swap));
    mesh.triangles.push_back({first, first + 1, first + 2});
  }
  return mesh;
}

// "outer loop", "vertex x y z" lines, "endloop"; a loop of more than 3 vertices is a
// polygon (some exporters write quads).
TriangleMesh read_stl_ascii(std::string_view data, const std::string& file) {
  TriangleMesh mesh;
  std::vector<std::uint32_t> corners;
  bool solid = false, in_loop = false;
  for_each_line(data, [&](std::string_view line, std::uint64_t line_no) {
    const std::vector<std::string_view> w = split_words(line);
    if (w.empty()) return;
    const std::string where = at_line(line_no);
    if (!solid) {
      if (w[0] != "solid") throw InputError(file, "not an STL file (neither 'solid' first nor 84 + 50 n bytes)");
      solid = true;
    } else if (w[0] == "outer") {
      if (in_loop) throw InputError(file, where + "'outer loop' inside a loop");
      in_loop = true;
      corners.clear();
    } else if (w[0] == "vertex") {
      if (!in_loop) throw InputError(file, where + "'vertex' outside 'outer loop'");
      if (mesh.positions.size() >= kMaxVertices) throw InputError(file, "more than 2^32 - 2 vertices");
      corners.push_back(static_cast<std::uint32_t>(mesh.positions.size()));
      mesh.positions.push_back(parse_xyz(w, 1, file, where, "vertex x y z"));
    } else if (w[0] == "endloop") {
      if (!in_loop) throw InputError(file, where + "'endloop' without 'outer loop'");
      if (corners.size() < 3) throw InputError(file, where + "a facet needs at least 3 vertices");
      add_polygon(mesh, corners);
      in_loop = false;
    }
  });
  if (in_loop) throw InputError(file, "truncated: the last facet has no 'endloop'");
  return mesh;
}

// Binary exactly when the size is 84 + 50 n (the word "solid" decides nothing: many binary
// exporters begin their 80-byte header with it). Otherwise a file with bytes no text holds
// is a binary STL of the wrong size.
TriangleMesh read_stl(std::string_view data, const std::string& file) {
  if (data.size() >= 84) {
    const std::uint64_t n = load<std::uint32_t>(data.data() + 80, std::endian::native == std::endian::big);
    if (data.size() == 84 + 50 * n) return read_stl_binary(data, n);
    const bool binary = std::any_of(data.begin(), data.end(), [](char ch) {
      const auto c = static_cast<unsigned char>(ch);
      return c == 0 || (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v');
    });
    if (binary)
      throw InputError(file, "truncated binary STL: header says " + std::to_string(n) + " triangles (" +
                                 std::to_string(84 + 50 * n) + " bytes), file has " + std::to_string(data.size()) +
                                 " bytes");
  }
  return read_stl_ascii(data, file);
}

TriangleMesh read_ply_mesh(std::string_view data, const std::string& file) {
  const PlyHeader h = parse_ply_header(data, file);
  const int v = h.find_element("vertex");
  if (v < 0) throw InputError(file, "PLY has no vertex element");
  const PlyElement& ve = h.elements[static_cast<std::size_t>(v)];
  const std::vector<int> xyz = {ve.find_scalar("x"), ve.find_scalar("y"), ve.find_scalar("z")};
  if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) throw InputError(file, "PLY vertex element lacks x, y or z");
  const int f = h.find_element("face");
  if (f < 0) throw InputError(file, "PLY has no face element (a point cloud, not a mesh)");
  const PlyElement& fe = h.elements[static_cast<std::size_t>(f)];
  int list = -1;
  for (std::size_t i = 0; i < fe.properties.size(); ++i)
    if (fe.properties[i].is_list && (fe.properties[i].name == "vertex_indices" || fe.properties[i].name == "vertex_index"))
      list = static_cast<int>(i);
  if (list < 0) throw InputError(file, "PLY face element has no list vertex_indices or vertex_index");
  const PlyType item = fe.properties[static_cast<std::size_t>(list)].type;
  if (item == PlyType::f32 || item == PlyType::f64) throw InputError(file, "PLY face indices are not integers");

  TriangleMesh mesh;
  const PlyTable vt = read_ply_element(h, data, static_cast<std::size_t>(v), xyz, kMaxVertices, file, "vertices");
  mesh.positions.resize(static_cast<std::size_t>(vt.rows));
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    mesh.positions[i] = Vec3(vt.values[3 * i], vt.values[3 * i + 1], vt.values[3 * i + 2]);

  struct FaceSink : PlyListSink {
    TriangleMesh& mesh;
    const std::string& file;
    std::vector<std::uint32_t> corners;
    FaceSink(TriangleMesh& m, const std::string& f) : mesh(m), file(f) {}
    void begin(std::uint64_t rows) override { mesh.triangles.reserve(static_cast<std::size_t>(rows)); }
    void row(std::uint64_t i, const double* items, std::size_t n) override {
      const std::string where = "face " + std::to_string(i) + ": ";
      if (n < 3) throw InputError(file, where + "a face needs at least 3 vertices");
      corners.clear();
      for (std::size_t k = 0; k < n; ++k) {
        // Integers of up to 32 bits are exact in a double; the range check comes first.
        const double x = items[k];
        const long long index = x >= 0 && x < 4294967296.0 ? static_cast<long long>(x) : -1;
        corners.push_back(checked_index(index, mesh.positions.size(), file, where));
      }
      add_polygon(mesh, corners);
    }
  } sink(mesh, file);
  decode_ply_list(h, data, static_cast<std::size_t>(f), list, std::numeric_limits<std::uint32_t>::max(), file,
                  "faces", sink);
  return mesh;
}

}  // namespace

namespace io_detail {

TriangleMesh read_mesh_bytes(std::string_view data, const std::string& file, std::string_view ext) {
  TriangleMesh mesh = ext == ".off"   ? read_off(data, file)
                      : ext == ".stl" ? read_stl(data, file)
                      : ext == ".obj" ? read_obj(data, file)
                                      : read_ply_mesh(data, file);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    if (!mesh.positions[i].allFinite())
      throw InputError(file, "vertex " + std::to_string(i) + " has a non-finite coordinate");
  if (mesh.triangles.empty()) throw InputError(file, "no triangles");
  return mesh;
}

RawPoints read_mesh_points(std::string_view data, const std::string& file, std::string_view ext,
                           const ReadOptions& options) {
  // OFF: the vertex list as it is (a file of vertices and no faces is a point cloud too).
  // STL: the triangles' corners, each distinct position once, in the order first met.
  TriangleMesh mesh = ext == ".off" ? read_off(data, file) : read_stl(data, file);
  if (ext == ".stl") {
    std::vector<std::uint32_t> order(mesh.positions.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
    // A strict weak order even with NaN corners (dropped later): NaN after every number and
    // equal to NaN, so that equal positions sort side by side (a NaN between two copies of a
    // point left both, found by fuzz_mesh); -0 == 0.
    const auto less = [&](std::uint32_t a, std::uint32_t b) {
      const Vec3 &p = mesh.positions[a], &q = mesh.positions[b];
      for (int k = 0; k < 3; ++k) {
        const bool p_nan = std::isnan(p[k]), q_nan = std::isnan(q[k]);
        if (p_nan != q_nan) return q_nan;
        if (!p_nan && p[k] != q[k]) return p[k] < q[k];
      }
      return false;
    };
    std::stable_sort(order.begin(), order.end(), less);
    std::vector<std::uint8_t> keep(mesh.positions.size(), 0);
    for (std::size_t i = 0; i < order.size(); ++i)
      if (i == 0 || less(order[i - 1], order[i])) keep[order[i]] = 1;
    std::size_t n = 0;
    for (std::size_t i = 0; i < keep.size(); ++i)
      if (keep[i]) mesh.positions[n++] = mesh.positions[i];
    mesh.positions.resize(n);
  }
  if (mesh.positions.size() > options.max_points)
    throw InputError(file, "more than the limit of " + std::to_string(options.max_points) + " points");
  RawPoints raw;
  raw.points = std::move(mesh.positions);
  return raw;
}

}  // namespace io_detail

TriangleMesh read_mesh(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::string ext = lower_extension(path);
  if (ext != ".off" && ext != ".stl" && ext != ".obj" && ext != ".ply")
    throw InputError(file, "unknown mesh format '" + ext + "' (expected .off .stl .obj .ply)");
  const io_detail::FileBuffer buf = io_detail::read_whole_file(path);
  return io_detail::read_mesh_bytes(buf.view(), file, ext);
}

}  // namespace sharplines
