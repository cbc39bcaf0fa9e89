// Lines as VTK XML PolyData (.vtp), the file ParaView and VTK's readers open whole:
// CloudCompare, MeshLab, VTK and meshio drop a PLY's edge element, and VTK and Open3D lose
// OBJ groups. One polyline cell per curve (a closed curve repeats its first point at the end,
// as VTK has no closed polyline), with cell data `kind` (0 sharp, 1 border, 2 ambiguous) and `curve` (its
// index) and, when known, the curve's geometry (face_a, face_b, dihedral in degrees (-1
// unknown), convexity 0 unknown / 1 convex / 2 concave) and point data side_normal_a/b;
// the spacing, when known, as field data. Ascii, so that it diffs and greps; points
// Float32 or Float64 by the same rule as PLY (Precision).
#include "io/io_util.hpp"

#include <cmath>

namespace sharplines::io_detail {

namespace {

void append_float(std::string& out, double v, Precision precision) {
  char buf[32];
  auto [ptr, ec] = precision == Precision::float32 ? std::to_chars(buf, buf + sizeof buf, static_cast<float>(v))
                                                   : std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, ptr);
}

}  // namespace

std::string curves_vtp(const Curves& curves, Precision precision) {
  precision = resolve_precision(precision, curves.positions);
  std::string connectivity, offsets, kinds, ids, faces_a, faces_b, dihedral, convexity;
  const bool geometry = !curves.geometry.empty(), normals = !curves.side_normal_a.empty();
  bool ambiguous = false;
  std::uint64_t end = 0;
  std::size_t cells = 0;
  for (std::size_t i = 0; i < curves.curves.size(); ++i) {
    const Curve& c = curves.curves[i];
    if (c.vertices.empty()) continue;
    const bool close = c.closed && c.vertices.size() > 2;
    for (std::uint32_t v : c.vertices) {
      append_uint(connectivity, v);
      connectivity += ' ';
    }
    if (close) {
      append_uint(connectivity, c.vertices.front());
      connectivity += ' ';
    }
    end += c.vertices.size() + (close ? 1 : 0);
    append_uint(offsets, end);
    offsets += ' ';
    kinds += c.kind == CurveKind::border ? "1 " : c.kind == CurveKind::ambiguous ? "2 " : "0 ";
    ambiguous = ambiguous || c.kind == CurveKind::ambiguous;
    append_uint(ids, i);
    ids += ' ';
    if (geometry) {
      const CurveGeometry& g = curves.geometry[i];
      faces_a += std::to_string(g.face_a) + ' ';
      faces_b += std::to_string(g.face_b) + ' ';
      // VTK's ascii reader cannot read "nan": -1 says unknown.
      append_float(dihedral, std::isnan(g.dihedral_deg) ? -1.0 : g.dihedral_deg, Precision::float32);
      dihedral += ' ';
      convexity += std::to_string(static_cast<int>(g.convexity)) + ' ';
    }
    ++cells;
  }
  const char* real = precision == Precision::float32 ? "Float32" : "Float64";
  std::string out = "<?xml version=\"1.0\"?>\n";
  out += std::string("<!-- sharplines feature lines: one polyline per curve; cell data kind: 0 sharp, 1 border; ") +
         (ambiguous ? "2 ambiguous (a sampled mesh's ground truth); " : "") +
         "curve: the curve's index, 0-based -->\n";
  out += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<PolyData>\n";
  if (curves.spacing > 0) {
    out += "<FieldData>\n<DataArray type=\"Float64\" Name=\"spacing\" NumberOfTuples=\"1\" format=\"ascii\">";
    append_double(out, curves.spacing);
    out += "</DataArray>\n</FieldData>\n";
  }
  out += "<Piece NumberOfPoints=\"" + std::to_string(curves.positions.size()) + "\" NumberOfVerts=\"0\" NumberOfLines=\"" +
         std::to_string(cells) + "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  out += "<Points>\n<DataArray type=\"" + std::string(real) + "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& p : curves.positions) {
    for (int k = 0; k < 3; ++k) {
      append_float(out, p[k], precision);
      out += k < 2 ? ' ' : '\n';
    }
  }
  out += "</DataArray>\n</Points>\n";
  if (normals) {  // the outward normals of the two faces of each vertex's curve (types.hpp)
    out += "<PointData>\n";
    for (const auto* side : {&curves.side_normal_a, &curves.side_normal_b}) {
      out += std::string("<DataArray type=\"Float32\" Name=\"") + (side == &curves.side_normal_a ? "side_normal_a" : "side_normal_b") +
             "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (const Vec3& n : *side)
        for (int k = 0; k < 3; ++k) {
          append_float(out, n[k], Precision::float32);
          out += k < 2 ? ' ' : '\n';
        }
      out += "</DataArray>\n";
    }
    out += "</PointData>\n";
  }
  out += "<Lines>\n";
  out += "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n" + connectivity + "\n</DataArray>\n";
  out += "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n" + offsets + "\n</DataArray>\n</Lines>\n";
  out += "<CellData Scalars=\"kind\">\n";
  out += "<DataArray type=\"UInt8\" Name=\"kind\" format=\"ascii\">\n" + kinds + "\n</DataArray>\n";
  out += "<DataArray type=\"Int32\" Name=\"curve\" format=\"ascii\">\n" + ids + "\n</DataArray>\n";
  if (geometry) {
    out += "<DataArray type=\"Int32\" Name=\"face_a\" format=\"ascii\">\n" + faces_a + "\n</DataArray>\n";
    out += "<DataArray type=\"Int32\" Name=\"face_b\" format=\"ascii\">\n" + faces_b + "\n</DataArray>\n";
    out += "<DataArray type=\"Float32\" Name=\"dihedral\" format=\"ascii\">\n" + dihedral + "\n</DataArray>\n";
    out += "<DataArray type=\"UInt8\" Name=\"convexity\" format=\"ascii\">\n" + convexity + "\n</DataArray>\n";
  }
  out += "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  return out;
}

}  // namespace sharplines::io_detail
