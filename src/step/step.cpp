// STEP output with OpenCASCADE (step.hpp): the plugin libsharplines_step.so, built only when
// CMake finds OpenCASCADE.
#include "sharplines/step.hpp"

#include "sharplines/error.hpp"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRep_Builder.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_Circle.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Ax2.hxx>
#include <gp_Circ.hxx>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include <unistd.h>

namespace sharplines {

namespace {

gp_Pnt pnt(const Vec3& p) { return gp_Pnt(p.x(), p.y(), p.z()); }

TopoDS_Edge make_edge(const Primitive& p, const std::vector<Vec3>& points, const std::vector<TopoDS_Vertex>& v,
                      const std::string& file) {
  const TopoDS_Vertex& a = v[p.start];
  const TopoDS_Vertex& b = v[p.end];
  if (p.kind == PrimitiveKind::line) {
    BRepBuilderAPI_MakeEdge e(a, b);
    if (e.IsDone()) return e.Edge();
  } else if (p.kind == PrimitiveKind::spline) {
    const int m = static_cast<int>(p.controls.size());
    TColgp_Array1OfPnt poles(1, m);
    for (int i = 0; i < m; ++i) poles.SetValue(i + 1, pnt(p.controls[static_cast<std::size_t>(i)]));
    std::vector<double> knots;
    std::vector<int> mults;
    for (double k : p.knots) {
      if (!knots.empty() && k == knots.back()) ++mults.back();
      else knots.push_back(k), mults.push_back(1);
    }
    TColStd_Array1OfReal k(1, static_cast<int>(knots.size()));
    TColStd_Array1OfInteger mu(1, static_cast<int>(knots.size()));
    for (std::size_t i = 0; i < knots.size(); ++i) {
      k.SetValue(static_cast<int>(i) + 1, knots[i]);
      mu.SetValue(static_cast<int>(i) + 1, mults[i]);
    }
    Handle(Geom_BSplineCurve) c = new Geom_BSplineCurve(poles, k, mu, p.degree);
    BRepBuilderAPI_MakeEdge e(c, a, b, c->FirstParameter(), c->LastParameter());
    if (e.IsDone()) return e.Edge();
  } else {
    Vec3 e1 = points[p.start] - p.centre;
    e1 -= e1.dot(p.normal) * p.normal;
    const gp_Ax2 axes(pnt(p.centre), gp_Dir(p.normal.x(), p.normal.y(), p.normal.z()), gp_Dir(e1.x(), e1.y(), e1.z()));
    Handle(Geom_Circle) c = new Geom_Circle(gp_Circ(axes, p.radius));
    BRepBuilderAPI_MakeEdge e(c, a, b, 0.0, p.sweep);
    if (e.IsDone()) return e.Edge();
  }
  static const char* const names[] = {"line", "arc", "circle", "spline"};
  throw InputError(file, std::string("STEP: OpenCASCADE could not make an edge of a ") +
                             names[static_cast<int>(p.kind)]);
}

}  // namespace

std::string step_text(const FitResult& r, const std::string& file) {
  try {
    BRep_Builder builder;
    std::vector<TopoDS_Vertex> vertices;
    vertices.reserve(r.points.size());
    for (const Vec3& p : r.points) vertices.push_back(BRepBuilderAPI_MakeVertex(pnt(p)).Vertex());
    TopoDS_Compound compound;
    builder.MakeCompound(compound);
    for (const FittedCurve& c : r.curves) {
      TopoDS_Wire wire;
      builder.MakeWire(wire);
      for (const Primitive& p : c.primitives) builder.Add(wire, make_edge(p, r.points, vertices, file));
      wire.Closed(c.closed);
      builder.Add(compound, wire);
    }
    // OpenCASCADE reports on its own messenger (stdout): keep the command's output its own.
    const Handle(Message_Messenger)& messenger = Message::DefaultMessenger();
    Message_SequenceOfPrinters printers = messenger->Printers();
    messenger->RemovePrinters(STANDARD_TYPE(Message_Printer));
    STEPControl_Writer writer;
    Interface_Static::SetCVal("write.step.schema", "AP214IS");
    Interface_Static::SetCVal("write.step.product.name", "sharplines feature lines");
    Interface_Static::SetIVal("write.step.assembly", 0);  // one product, not one per wire
    const IFSelect_ReturnStatus transferred = writer.Transfer(compound, STEPControl_AsIs);
    // OpenCASCADE 7.6 writes only to a named file: a private temporary one, read back.
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path tmp = std::filesystem::temp_directory_path() /
        ("sharplines-step-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".step");
    const IFSelect_ReturnStatus written =
        transferred == IFSelect_RetDone ? writer.Write(tmp.string().c_str()) : transferred;
    for (const Handle(Message_Printer)& p : printers) messenger->AddPrinter(p);
    std::ifstream in(tmp, std::ios::binary);
    std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    if (written != IFSelect_RetDone || text.empty())
      throw InputError(file, "STEP: OpenCASCADE could not write the curves");
    return text;
  } catch (const Standard_Failure& e) {
    throw InputError(file, std::string("STEP: OpenCASCADE failed: ") + e.GetMessageString());
  }
}

}  // namespace sharplines

extern "C" void sharplines_step_text(const sharplines::FitResult* result, const char* file, std::string* out) {
  *out = sharplines::step_text(*result, file);
}
