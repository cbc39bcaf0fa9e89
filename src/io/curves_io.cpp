// Line files: OBJ (`v`, then `l` lines grouped under `g sharp` / `g border` /
// `g ambiguous`) and PLY (vertex
// element + edge element with a `kind` (0 sharp, 1 border, 2 ambiguous) and a `curve` index per edge).
#include "io/io_util.hpp"
#include "io/ply_format.hpp"

#include <stdexcept>

namespace sharplines {

namespace {

using namespace io_detail;

void check_indices(const Curves& curves) {
  for (const Curve& c : curves.curves)
    for (std::uint32_t v : c.vertices)
      if (v >= curves.positions.size())
        throw std::invalid_argument("write_curves: vertex index " + std::to_string(v) +
                                    " out of range (" + std::to_string(curves.positions.size()) +
                                    " positions)");
}

std::string curves_obj(const Curves& curves) {
  std::string out = "# sharplines feature lines\n";
  if (curves.spacing > 0) {
    out += "# spacing ";
    append_double(out, curves.spacing);
    out += '\n';
  }
  for (const Vec3& p : curves.positions) {
    out += "v ";
    append_double(out, p.x());
    out += ' ';
    append_double(out, p.y());
    out += ' ';
    append_double(out, p.z());
    out += '\n';
  }
  for (CurveKind kind : {CurveKind::sharp, CurveKind::border, CurveKind::ambiguous}) {
    bool any = false;
    for (const Curve& c : curves.curves) any = any || (c.kind == kind && !c.vertices.empty());
    if (!any) continue;
    out += "g ";
    out += to_string(kind);
    out += '\n';
    for (const Curve& c : curves.curves) {
      if (c.kind != kind || c.vertices.empty()) continue;
      out += 'l';
      for (std::uint32_t v : c.vertices) {
        out += ' ';
        append_uint(out, std::uint64_t{v} + 1);
      }
      if (c.closed && c.vertices.size() >= 2) {
        out += ' ';
        append_uint(out, std::uint64_t{c.vertices.front()} + 1);
      }
      out += '\n';
    }
  }
  return out;
}

std::string curves_ply(const Curves& curves, Precision precision) {
  struct Edge { std::uint32_t a, b; CurveKind kind; std::int32_t curve; };
  std::vector<Edge> edges;
  for (std::size_t i = 0; i < curves.curves.size(); ++i) {
    const Curve& c = curves.curves[i];
    const auto id = static_cast<std::int32_t>(i);
    for (std::size_t j = 1; j < c.vertices.size(); ++j) edges.push_back({c.vertices[j - 1], c.vertices[j], c.kind, id});
    if (c.closed && c.vertices.size() > 2) edges.push_back({c.vertices.back(), c.vertices.front(), c.kind, id});
  }
  precision = resolve_precision(precision, curves.positions);
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by sharplines\n";
  // Viewers that drop the edge element (CloudCompare, MeshLab, meshio) show the header.
  out += "comment edge kind: 0 sharp, 1 border; edge curve: the curve it belongs to, 0-based\n";
  if (curves.spacing > 0) {
    out += "comment spacing ";
    append_double(out, curves.spacing);
    out += '\n';
  }
  out += "element vertex " + std::to_string(curves.positions.size()) + "\n";
  out += ply_xyz_properties(precision);
  out += "element edge " + std::to_string(edges.size()) + "\n";
  out += "property int vertex1\nproperty int vertex2\nproperty uchar kind\nproperty int curve\nend_header\n";
  const std::size_t head = out.size();
  out.resize(head + curves.positions.size() * xyz_bytes(precision) + edges.size() * 13);
  char* p = out.data() + head;
  for (const Vec3& q : curves.positions) p = store_xyz_le(p, q, precision);
  for (const Edge& e : edges) {
    store_le<std::int32_t>(p, static_cast<std::int32_t>(e.a));
    store_le<std::int32_t>(p + 4, static_cast<std::int32_t>(e.b));
    p[8] = static_cast<char>(e.kind);
    store_le<std::int32_t>(p + 9, e.curve);
    p += 13;
  }
  return out;
}

// One `l` index: 1-based, or negative relative to the vertices read so far; "7/3" keeps 7.
std::uint32_t obj_index(std::string_view token, std::size_t vertices_so_far,
                        const std::string& file, int line_no) {
  token = token.substr(0, token.find('/'));
  long long i = 0;
  auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), i);
  const std::string where = "line " + std::to_string(line_no) + ": ";
  if (ec != std::errc() || ptr != token.data() + token.size() || i == 0)
    throw InputError(file, where + "bad vertex index '" + std::string(token) + "'");
  const long long n = static_cast<long long>(vertices_so_far);
  const long long zero_based = i > 0 ? i - 1 : n + i;
  if (zero_based < 0 || zero_based >= n)
    throw InputError(file, where + "vertex index " + std::string(token) + " out of range (" +
                               std::to_string(n) + " vertices so far)");
  return static_cast<std::uint32_t>(zero_based);
}

Curves read_curves_obj(std::string_view data, const std::string& file) {
  Curves out;
  CurveKind kind = CurveKind::sharp;
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < data.size()) {
    std::size_t eol = data.find('\n', pos);
    if (eol == std::string_view::npos) eol = data.size();
    std::string_view line = data.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::vector<std::string_view> w = split_words(line);
    if (w.empty()) continue;
    const std::string where = "line " + std::to_string(line_no) + ": ";
    if (w[0] == "#") {
      if (w.size() >= 3 && w[1] == "spacing" && !parse_double(w[2], out.spacing))
        throw InputError(file, where + "bad spacing '" + std::string(w[2]) + "'");
    } else if (w[0] == "v") {
      Vec3 p;
      if (w.size() < 4 || !parse_double(w[1], p.x()) || !parse_double(w[2], p.y()) ||
          !parse_double(w[3], p.z()))
        throw InputError(file, where + "expected 'v x y z'");
      out.positions.push_back(p);
    } else if (w[0] == "g") {
      kind = w.size() < 2         ? CurveKind::sharp
             : w[1] == "border"    ? CurveKind::border
             : w[1] == "ambiguous" ? CurveKind::ambiguous
                                   : CurveKind::sharp;
    } else if (w[0] == "l") {
      Curve c;
      c.kind = kind;
      for (std::size_t i = 1; i < w.size(); ++i)
        c.vertices.push_back(obj_index(w[i], out.positions.size(), file, line_no));
      if (c.vertices.size() < 2) throw InputError(file, where + "a line needs at least two vertices");
      if (c.vertices.size() >= 3 && c.vertices.front() == c.vertices.back()) {
        c.vertices.pop_back();
        c.closed = true;
      }
      out.curves.push_back(std::move(c));
    }
  }
  return out;
}

Curves read_curves_ply(std::string_view data, const std::string& file) {
  const PlyHeader h = parse_ply_header(data, file);
  Curves out;
  for (const std::string& c : h.comments) {
    const std::vector<std::string_view> w = split_words(c);
    if (w.size() >= 2 && w[0] == "spacing" && !parse_double(w[1], out.spacing))
      throw InputError(file, "bad spacing comment '" + c + "'");
  }
  const int v = h.find_element("vertex");
  if (v < 0) throw InputError(file, "PLY has no vertex element");
  const PlyElement& ve = h.elements[static_cast<std::size_t>(v)];
  const std::vector<int> xyz = {ve.find_scalar("x"), ve.find_scalar("y"), ve.find_scalar("z")};
  if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) throw InputError(file, "PLY vertex element lacks x, y or z");
  const PlyTable vt = read_ply_element(h, data, static_cast<std::size_t>(v), xyz,
                                       std::numeric_limits<std::uint32_t>::max(), file, "vertices");
  out.positions.resize(static_cast<std::size_t>(vt.rows));
  for (std::size_t i = 0; i < out.positions.size(); ++i)
    out.positions[i] = Vec3(vt.values[3 * i], vt.values[3 * i + 1], vt.values[3 * i + 2]);

  const int ei = h.find_element("edge");
  if (ei < 0) return out;  // points only: no lines
  const PlyElement& ee = h.elements[static_cast<std::size_t>(ei)];
  std::vector<int> cols = {ee.find_scalar("vertex1"), ee.find_scalar("vertex2")};
  if (cols[0] < 0 || cols[1] < 0) throw InputError(file, "PLY edge element lacks vertex1 or vertex2");
  const int kind_col = ee.find_scalar("kind");
  if (kind_col >= 0) cols.push_back(kind_col);
  const int curve_col = ee.find_scalar("curve");  // sharplines' curve id: runs split at a change
  if (curve_col >= 0) cols.push_back(curve_col);
  const PlyTable et = read_ply_element(h, data, static_cast<std::size_t>(ei), cols,
                                       std::numeric_limits<std::uint32_t>::max(), file, "edges");
  // Consecutive edges that continue each other (same kind, b of one is a of the next) are
  // one curve; a run that comes back to its start is a closed curve.
  const double n = static_cast<double>(out.positions.size());
  Curve* run = nullptr;
  double previous_curve = 0.0;
  for (std::uint64_t r = 0; r < et.rows; ++r) {
    const double* row = et.values.data() + r * et.width;
    for (int k = 0; k < 2; ++k)
      if (!(row[k] >= 0 && row[k] < n) || row[k] != static_cast<double>(static_cast<std::uint32_t>(row[k])))
        throw InputError(file, "edge " + std::to_string(r) + " has a vertex index out of range");
    const auto a = static_cast<std::uint32_t>(row[0]);
    const auto b = static_cast<std::uint32_t>(row[1]);
    const CurveKind kind = kind_col < 0   ? CurveKind::sharp
                           : row[2] == 1 ? CurveKind::border
                           : row[2] == 2 ? CurveKind::ambiguous
                                         : CurveKind::sharp;
    const double curve = curve_col >= 0 ? row[kind_col >= 0 ? 3 : 2] : 0.0;
    const bool same_curve = r == 0 || curve_col < 0 || curve == previous_curve;
    previous_curve = curve;
    if (run && same_curve && !run->closed && run->kind == kind && run->vertices.back() == a) {
      if (b == run->vertices.front() && run->vertices.size() >= 3) run->closed = true;
      else run->vertices.push_back(b);
    } else {
      out.curves.push_back(Curve{{a, b}, false, kind});
      run = &out.curves.back();
    }
  }
  return out;
}

}  // namespace

std::string obj_text(const Curves& curves) {
  check_indices(curves);
  return curves_obj(curves);
}

bool is_curve_file(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".obj" || ext == ".ply";
}

void write_curves(const std::filesystem::path& path, const Curves& curves, const WriteOptions& options) {
  const std::string ext = lower_extension(path);
  if (ext != ".obj" && ext != ".ply" && ext != ".vtp")
    throw InputError(path.string(), "unknown line format '" + ext + "' (expected .obj .ply .vtp)");
  check_indices(curves);
  write_output(path,
               ext == ".obj"   ? curves_obj(curves)
               : ext == ".ply" ? curves_ply(curves, options.precision)
                               : curves_vtp(curves, options.precision),
               options);
}

Curves read_curves(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(file, "is a folder, not a lines file");
  const std::string ext = lower_extension(path);
  if (ext != ".obj" && ext != ".ply")
    throw InputError(file, "unknown line format '" + ext + "' (expected .obj .ply)");
  const FileBuffer buf = read_whole_file(path);
  return ext == ".obj" ? read_curves_obj(buf.view(), file) : read_curves_ply(buf.view(), file);
}

}  // namespace sharplines
