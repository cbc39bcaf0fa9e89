// Line files: OBJ (`v`, then `l` lines grouped under `g sharp` / `g border` /
// `g ambiguous`) and PLY (vertex
// element + edge element with a `kind` (0 sharp, 1 border, 2 ambiguous) and a `curve` index per edge).
// The curves' geometry (types.hpp CurveGeometry, the side normals), when known, goes along
// where other programs ignore it: PLY properties (edges: face_a face_b dihedral convexity,
// each edge carrying its curve's; vertices: na_x .. nb_z), OBJ comment lines (`# faces A B
// dihedral D convex` after a curve's `l`, `# sides ax ay az bx by bz` after a vertex's `v`).
#include "io/io_util.hpp"
#include "io/ply_format.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace sharplines {

namespace {

using namespace io_detail;

void check_indices(const Curves& curves) {
  if (!curves.geometry.empty() && curves.geometry.size() != curves.curves.size())
    throw std::invalid_argument("write_curves: " + std::to_string(curves.geometry.size()) + " geometries for " +
                                std::to_string(curves.curves.size()) + " curves");
  if (curves.side_normal_a.size() != curves.side_normal_b.size() ||
      (!curves.side_normal_a.empty() && curves.side_normal_a.size() != curves.positions.size()))
    throw std::invalid_argument("write_curves: side normals do not match the positions");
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
  const bool normals = !curves.side_normal_a.empty();
  for (std::size_t i = 0; i < curves.positions.size(); ++i) {
    const Vec3& p = curves.positions[i];
    out += "v ";
    append_double(out, p.x());
    out += ' ';
    append_double(out, p.y());
    out += ' ';
    append_double(out, p.z());
    out += '\n';
    if (normals && !(curves.side_normal_a[i].isZero() && curves.side_normal_b[i].isZero())) {
      out += "# sides";
      for (const Vec3* n : {&curves.side_normal_a[i], &curves.side_normal_b[i]})
        for (int k = 0; k < 3; ++k) out += ' ', append_double(out, (*n)[k]);
      out += '\n';
    }
  }
  for (CurveKind kind : {CurveKind::sharp, CurveKind::border, CurveKind::ambiguous}) {
    bool any = false;
    for (const Curve& c : curves.curves) any = any || (c.kind == kind && !c.vertices.empty());
    if (!any) continue;
    out += "g ";
    out += to_string(kind);
    out += '\n';
    for (std::size_t ci = 0; ci < curves.curves.size(); ++ci) {
      const Curve& c = curves.curves[ci];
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
      if (!curves.geometry.empty()) {
        const CurveGeometry& geo = curves.geometry[ci];
        out += "# faces " + std::to_string(geo.face_a) + ' ' + std::to_string(geo.face_b) + " dihedral ";
        append_double(out, geo.dihedral_deg);
        out += ' ';
        out += to_string(geo.convexity);
        out += '\n';
      }
    }
  }
  return out;
}

std::string curves_ply(const Curves& curves, Precision precision) {
  const bool geometry = !curves.geometry.empty(), normals = !curves.side_normal_a.empty();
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
  if (geometry)
    out += "comment edge face_a face_b: the clusters (faces) its curve separates, -1 unknown; dihedral: "
           "their mean angle in degrees (90 at a cube edge); convexity: 0 unknown, 1 convex, 2 concave\n";
  if (normals) out += "comment vertex na_* nb_*: outward unit normals of faces a and b at it, 0 unknown\n";
  if (curves.spacing > 0) {
    out += "comment spacing ";
    append_double(out, curves.spacing);
    out += '\n';
  }
  out += "element vertex " + std::to_string(curves.positions.size()) + "\n";
  out += ply_xyz_properties(precision);
  if (normals)
    for (const char* name : {"na_x", "na_y", "na_z", "nb_x", "nb_y", "nb_z"}) out += "property float " + std::string(name) + "\n";
  out += "element edge " + std::to_string(edges.size()) + "\n";
  out += "property int vertex1\nproperty int vertex2\nproperty uchar kind\nproperty int curve\n";
  if (geometry) out += "property int face_a\nproperty int face_b\nproperty float dihedral\nproperty uchar convexity\n";
  out += "end_header\n";
  const std::size_t head = out.size();
  const std::size_t vertex_bytes = xyz_bytes(precision) + (normals ? 24 : 0), edge_bytes = geometry ? 26 : 13;
  out.resize(head + curves.positions.size() * vertex_bytes + edges.size() * edge_bytes);
  char* p = out.data() + head;
  for (std::size_t i = 0; i < curves.positions.size(); ++i) {
    p = store_xyz_le(p, curves.positions[i], precision);
    if (!normals) continue;
    for (const Vec3* n : {&curves.side_normal_a[i], &curves.side_normal_b[i]})
      for (int k = 0; k < 3; ++k, p += 4) store_le<float>(p, static_cast<float>((*n)[k]));
  }
  for (const Edge& e : edges) {
    store_le<std::int32_t>(p, static_cast<std::int32_t>(e.a));
    store_le<std::int32_t>(p + 4, static_cast<std::int32_t>(e.b));
    p[8] = static_cast<char>(e.kind);
    store_le<std::int32_t>(p + 9, e.curve);
    if (geometry) {
      const CurveGeometry& geo = curves.geometry[static_cast<std::size_t>(e.curve)];
      store_le<std::int32_t>(p + 13, geo.face_a);
      store_le<std::int32_t>(p + 17, geo.face_b);
      store_le<float>(p + 21, static_cast<float>(geo.dihedral_deg));
      p[25] = static_cast<char>(geo.convexity);
    }
    p += edge_bytes;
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

// A face id read from a file: a whole number from -1 up; InputError otherwise (the cast of
// a value out of range would be undefined).
std::int32_t face_id(double x, const std::string& file, const std::string& where) {
  if (!(x >= -1 && x <= std::numeric_limits<std::int32_t>::max()) || x != std::floor(x))
    throw InputError(file, where + "bad face id");
  return static_cast<std::int32_t>(x);
}

Convexity convexity_named(std::string_view word) {
  return word == "convex" ? Convexity::convex : word == "concave" ? Convexity::concave : Convexity::unknown;
}

Curves read_curves_obj(std::string_view data, const std::string& file) {
  Curves out;
  std::vector<std::pair<std::size_t, CurveGeometry>> geometry;      // (curve, its geometry)
  std::vector<std::tuple<std::size_t, Vec3, Vec3>> normals;         // (position, a, b)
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
      if (w.size() == 8 && w[1] == "sides" && !out.positions.empty()) {
        std::array<double, 6> n{};
        for (std::size_t k = 0; k < 6; ++k)
          if (!parse_double(w[2 + k], n[k])) throw InputError(file, where + "bad side normal '" + std::string(w[2 + k]) + "'");
        normals.emplace_back(out.positions.size() - 1, Vec3(n[0], n[1], n[2]), Vec3(n[3], n[4], n[5]));
      }
      if (w.size() == 7 && w[1] == "faces" && w[4] == "dihedral" && !out.curves.empty()) {
        CurveGeometry geo;
        double a = 0, b = 0;
        if (!parse_double(w[2], a) || !parse_double(w[3], b) || !parse_double(w[5], geo.dihedral_deg))
          throw InputError(file, where + "bad curve faces line");
        geo.face_a = face_id(a, file, where), geo.face_b = face_id(b, file, where);
        geo.convexity = convexity_named(w[6]);
        geometry.emplace_back(out.curves.size() - 1, geo);
      }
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
  if (!geometry.empty()) {
    out.geometry.assign(out.curves.size(), CurveGeometry{});
    for (const auto& [c, geo] : geometry) out.geometry[c] = geo;
  }
  if (!normals.empty()) {
    out.side_normal_a.assign(out.positions.size(), Vec3::Zero());
    out.side_normal_b.assign(out.positions.size(), Vec3::Zero());
    for (const auto& [i, a, b] : normals) out.side_normal_a[i] = a, out.side_normal_b[i] = b;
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
  std::vector<int> columns = {ve.find_scalar("x"), ve.find_scalar("y"), ve.find_scalar("z")};
  if (columns[0] < 0 || columns[1] < 0 || columns[2] < 0) throw InputError(file, "PLY vertex element lacks x, y or z");
  bool normals = true;  // the side normals, when all six are there
  for (const char* name : {"na_x", "na_y", "na_z", "nb_x", "nb_y", "nb_z"}) {
    columns.push_back(ve.find_scalar(name));
    normals = normals && columns.back() >= 0;
  }
  if (!normals) columns.resize(3);
  const PlyTable vt = read_ply_element(h, data, static_cast<std::size_t>(v), columns,
                                       std::numeric_limits<std::uint32_t>::max(), file, "vertices");
  out.positions.resize(static_cast<std::size_t>(vt.rows));
  if (normals) out.side_normal_a.resize(out.positions.size()), out.side_normal_b.resize(out.positions.size());
  for (std::size_t i = 0; i < out.positions.size(); ++i) {
    const double* row = vt.values.data() + i * vt.width;
    out.positions[i] = Vec3(row[0], row[1], row[2]);
    if (normals) out.side_normal_a[i] = Vec3(row[3], row[4], row[5]), out.side_normal_b[i] = Vec3(row[6], row[7], row[8]);
  }

  const int ei = h.find_element("edge");
  if (ei < 0) return out;  // points only: no lines
  const PlyElement& ee = h.elements[static_cast<std::size_t>(ei)];
  std::vector<int> cols = {ee.find_scalar("vertex1"), ee.find_scalar("vertex2")};
  if (cols[0] < 0 || cols[1] < 0) throw InputError(file, "PLY edge element lacks vertex1 or vertex2");
  const int kind_col = ee.find_scalar("kind");
  if (kind_col >= 0) cols.push_back(kind_col);
  const int curve_col = ee.find_scalar("curve");  // sharplines' curve id: runs split at a change
  if (curve_col >= 0) cols.push_back(curve_col);
  const std::size_t geometry_col = cols.size();  // face_a face_b dihedral convexity, when all there
  bool geometry = true;
  for (const char* name : {"face_a", "face_b", "dihedral", "convexity"}) {
    cols.push_back(ee.find_scalar(name));
    geometry = geometry && cols.back() >= 0;
  }
  if (!geometry) cols.resize(geometry_col);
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
      if (geometry) {
        CurveGeometry geo;
        const std::string where = "edge " + std::to_string(r) + ": ";
        geo.face_a = face_id(row[geometry_col], file, where);
        geo.face_b = face_id(row[geometry_col + 1], file, where);
        geo.dihedral_deg = row[geometry_col + 2];
        const double c = row[geometry_col + 3];
        geo.convexity = c == 1 ? Convexity::convex : c == 2 ? Convexity::concave : Convexity::unknown;
        out.geometry.push_back(geo);
      }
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
