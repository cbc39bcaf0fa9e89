// ASCII DXF R2000 of a fitted curve network (cad_io.hpp). The sections an R2000 reader
// expects (HEADER, TABLES with the ACAD application, the layers and the two block records,
// BLOCKS, ENTITIES, OBJECTS with the root dictionary), every object with a handle and its
// owner, so that AutoCAD-family readers take it as well as ezdxf (tests/e2e/test_cad_cli.cpp).
#include "sharplines/cad_io.hpp"

#include "io/io_util.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace sharplines {

namespace {

using namespace io_detail;

class Dxf {
 public:
  void code(int group, const std::string& value) {
    out_ += std::to_string(group);
    out_ += '\n';
    out_ += value;
    out_ += '\n';
  }
  void num(int group, double v) {
    out_ += std::to_string(group);
    out_ += '\n';
    append_double(out_, v);
    out_ += '\n';
  }
  void point(int group, const Vec3& p) {
    num(group, p.x());
    num(group + 10, p.y());
    num(group + 20, p.z());
  }
  std::string handle() {
    char buf[20];
    std::snprintf(buf, sizeof buf, "%X", next_++);
    return buf;
  }
  unsigned next() const { return next_; }
  std::string& text() { return out_; }

 private:
  std::string out_;
  unsigned next_ = 0x100;  // below: the fixed handles of the tables and blocks
};

// AutoCAD's arbitrary axis algorithm: the OCS x and y axes of an extrusion direction.
void ocs_axes(const Vec3& n, Vec3& ax, Vec3& ay) {
  if (std::abs(n.x()) < 1.0 / 64 && std::abs(n.y()) < 1.0 / 64) ax = Vec3::UnitY().cross(n);
  else ax = Vec3::UnitZ().cross(n);
  ax.normalize();
  ay = n.cross(ax).normalized();
}

const char* layer(CurveKind k) { return to_string(k); }

void table_head(Dxf& d, const char* name, const char* h, int entries) {
  d.code(0, "TABLE");
  d.code(2, name);
  d.code(5, h);
  d.code(330, "0");
  d.code(100, "AcDbSymbolTable");
  d.code(70, std::to_string(entries));
}

void record_head(Dxf& d, const char* type, const char* h, const char* owner, const char* subclass) {
  d.code(0, type);
  d.code(5, h);
  d.code(330, owner);
  d.code(100, "AcDbSymbolTableRecord");
  d.code(100, subclass);
}

void entity_head(Dxf& d, const char* type, CurveKind kind) {
  d.code(0, type);
  d.code(5, d.handle());
  d.code(330, "1F");  // *Model_Space's block record
  d.code(100, "AcDbEntity");
  d.code(8, layer(kind));
}

}  // namespace

std::string dxf_text(const FitResult& r) {
  Dxf d;
  // Handles are assigned to entities first (from 0x100) so that $HANDSEED is known; the file
  // is put together afterwards.
  Dxf ents;
  for (const FittedCurve& c : r.curves) {
    for (const Primitive& p : c.primitives) {
      const Vec3 a = r.points[p.start], b = r.points[p.end];
      if (p.kind == PrimitiveKind::line) {
        entity_head(ents, "LINE", c.kind);
        ents.code(100, "AcDbLine");
        ents.point(10, a);
        ents.point(11, b);
      } else if (p.kind == PrimitiveKind::spline) {
        entity_head(ents, "SPLINE", c.kind);
        ents.code(100, "AcDbSpline");
        ents.code(70, "0");
        ents.code(71, std::to_string(p.degree));
        ents.code(72, std::to_string(p.knots.size()));
        ents.code(73, std::to_string(p.controls.size()));
        ents.code(74, "0");
        ents.num(42, 1e-10);
        ents.num(43, 1e-10);
        for (double k : p.knots) ents.num(40, k);
        for (const Vec3& q : p.controls) ents.point(10, q);
      } else {
        Vec3 ax, ay;
        ocs_axes(p.normal, ax, ay);
        const Vec3 centre(p.centre.dot(ax), p.centre.dot(ay), p.centre.dot(p.normal));
        const bool full = p.kind == PrimitiveKind::circle;
        entity_head(ents, full ? "CIRCLE" : "ARC", c.kind);
        ents.code(100, "AcDbCircle");
        ents.point(10, centre);
        ents.num(40, p.radius);
        ents.point(210, p.normal);
        if (!full) {
          const Vec3 e = a - p.centre;
          double start = std::atan2(e.dot(ay), e.dot(ax)) * 180.0 / std::numbers::pi;
          if (start < 0) start += 360.0;
          double end = start + p.sweep * 180.0 / std::numbers::pi;
          if (end >= 360.0) end -= 360.0;
          ents.code(100, "AcDbArc");
          ents.num(50, start);
          ents.num(51, end);
        }
      }
    }
  }
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  if (!r.points.empty()) lo = hi = r.points[0];
  for (const Vec3& p : r.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);

  d.code(0, "SECTION");
  d.code(2, "HEADER");
  d.code(9, "$ACADVER");
  d.code(1, "AC1015");
  d.code(9, "$HANDSEED");
  {
    char buf[20];
    std::snprintf(buf, sizeof buf, "%X", ents.next());
    d.code(5, buf);
  }
  d.code(9, "$INSUNITS");
  d.code(70, "0");
  d.code(9, "$EXTMIN");
  d.point(10, lo);
  d.code(9, "$EXTMAX");
  d.point(10, hi);
  d.code(0, "ENDSEC");

  d.code(0, "SECTION");
  d.code(2, "TABLES");
  table_head(d, "VPORT", "8", 0);
  d.code(0, "ENDTAB");
  table_head(d, "LTYPE", "5", 3);
  for (auto [h, name] : {std::pair{"14", "ByBlock"}, {"15", "ByLayer"}, {"16", "Continuous"}}) {
    record_head(d, "LTYPE", h, "5", "AcDbLinetypeTableRecord");
    d.code(2, name);
    d.code(70, "0");
    d.code(3, name == std::string("Continuous") ? "Solid line" : "");
    d.code(72, "65");
    d.code(73, "0");
    d.num(40, 0.0);
  }
  d.code(0, "ENDTAB");
  table_head(d, "LAYER", "2", 4);
  for (auto [h, name, colour] : {std::tuple{"10", "0", "7"}, {"11", "sharp", "1"}, {"12", "border", "5"},
                                  {"13", "ambiguous", "8"}}) {
    record_head(d, "LAYER", h, "2", "AcDbLayerTableRecord");
    d.code(2, name);
    d.code(70, "0");
    d.code(62, colour);
    d.code(6, "Continuous");
    d.code(370, "-3");
  }
  d.code(0, "ENDTAB");
  table_head(d, "STYLE", "3", 1);
  record_head(d, "STYLE", "17", "3", "AcDbTextStyleTableRecord");
  d.code(2, "Standard");
  d.code(70, "0");
  d.num(40, 0.0);
  d.num(41, 1.0);
  d.num(50, 0.0);
  d.code(71, "0");
  d.num(42, 2.5);
  d.code(3, "txt");
  d.code(4, "");
  d.code(0, "ENDTAB");
  table_head(d, "VIEW", "6", 0);
  d.code(0, "ENDTAB");
  table_head(d, "UCS", "7", 0);
  d.code(0, "ENDTAB");
  table_head(d, "APPID", "9", 1);
  record_head(d, "APPID", "18", "9", "AcDbRegAppTableRecord");
  d.code(2, "ACAD");
  d.code(70, "0");
  d.code(0, "ENDTAB");
  table_head(d, "DIMSTYLE", "A", 0);
  d.code(100, "AcDbDimStyleTable");
  d.code(0, "ENDTAB");
  table_head(d, "BLOCK_RECORD", "1", 2);
  for (auto [h, name] : {std::pair{"1F", "*Model_Space"}, {"1B", "*Paper_Space"}}) {
    record_head(d, "BLOCK_RECORD", h, "1", "AcDbBlockTableRecord");
    d.code(2, name);
  }
  d.code(0, "ENDTAB");
  d.code(0, "ENDSEC");

  d.code(0, "SECTION");
  d.code(2, "BLOCKS");
  for (auto [hb, he, owner, name] : {std::tuple{"20", "21", "1F", "*Model_Space"}, {"1C", "1D", "1B", "*Paper_Space"}}) {
    d.code(0, "BLOCK");
    d.code(5, hb);
    d.code(330, owner);
    d.code(100, "AcDbEntity");
    d.code(8, "0");
    d.code(100, "AcDbBlockBegin");
    d.code(2, name);
    d.code(70, "0");
    d.point(10, Vec3::Zero());
    d.code(3, name);
    d.code(1, "");
    d.code(0, "ENDBLK");
    d.code(5, he);
    d.code(330, owner);
    d.code(100, "AcDbEntity");
    d.code(8, "0");
    d.code(100, "AcDbBlockEnd");
  }
  d.code(0, "ENDSEC");

  d.code(0, "SECTION");
  d.code(2, "ENTITIES");
  d.text() += ents.text();
  d.code(0, "ENDSEC");

  d.code(0, "SECTION");
  d.code(2, "OBJECTS");
  d.code(0, "DICTIONARY");
  d.code(5, "C");
  d.code(330, "0");
  d.code(100, "AcDbDictionary");
  d.code(281, "1");
  d.code(3, "ACAD_GROUP");
  d.code(350, "D");
  d.code(0, "DICTIONARY");
  d.code(5, "D");
  d.code(330, "C");
  d.code(100, "AcDbDictionary");
  d.code(281, "1");
  d.code(0, "ENDSEC");
  d.code(0, "EOF");
  return std::move(d.text());
}

void write_dxf(const std::filesystem::path& path, const FitResult& result, const WriteOptions& options) {
  write_output(path, dxf_text(result), options);
}

}  // namespace sharplines
