// STEP written with OpenCASCADE, read back with OpenCASCADE's own reader (STEPControl_Reader):
// built only with the optional component sharplines_step.
#include "sharplines/fit.hpp"
#include "sharplines/step.hpp"

#include "e2e/cli.hpp"

#include <gtest/gtest.h>

#include <BRep_Tool.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <STEPControl_Reader.hxx>
#include <ShapeAnalysis_FreeBounds.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_HSequenceOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>

#include <cmath>
#include <fstream>
#include <numbers>

using namespace sharplines;
using sharplines::test::TempDir;

namespace {

struct Read {
  int edges = 0;
  int distinct_points = 0;  // vertex positions, those within 1e-9 of the size counted once
  int wires = 0, closed_wires = 0;  // the edges chained into wires by their end points
  std::vector<int> ends;            // per distinct point: the edge ends there
};

Read read_step(const std::filesystem::path& file) {
  STEPControl_Reader reader;
  EXPECT_EQ(reader.ReadFile(file.string().c_str()), IFSelect_RetDone);
  reader.TransferRoots();
  const TopoDS_Shape shape = reader.OneShape();
  Read r;
  Handle(TopTools_HSequenceOfShape) edges = new TopTools_HSequenceOfShape;
  for (TopExp_Explorer e(shape, TopAbs_EDGE); e.More(); e.Next()) {
    ++r.edges;
    edges->Append(e.Current());
  }
  std::vector<gp_Pnt> points;
  for (int i = 1; i <= edges->Length(); ++i) {
    TopoDS_Vertex a, b;
    TopExp::Vertices(TopoDS::Edge(edges->Value(i)), a, b);
    for (const TopoDS_Vertex& v : {a, b}) {
      const gp_Pnt p = BRep_Tool::Pnt(v);
      std::size_t k = 0;
      while (k < points.size() && p.Distance(points[k]) >= 1e-9 * 10) ++k;  // 1e-9 of a size of 10
      if (k == points.size()) points.push_back(p), r.ends.push_back(0);
      ++r.ends[k];
    }
  }
  r.distinct_points = static_cast<int>(points.size());
  Handle(TopTools_HSequenceOfShape) wires;
  ShapeAnalysis_FreeBounds::ConnectEdgesToWires(edges, 1e-7, Standard_False, wires);
  for (int i = 1; i <= wires->Length(); ++i) {
    ++r.wires;
    if (BRep_Tool::IsClosed(wires->Value(i))) ++r.closed_wires;
  }
  return r;
}

Curves cube_wireframe() {
  Curves c;
  for (int i = 0; i < 8; ++i) c.positions.push_back(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit)) {
        Curve cv;
        cv.vertices.push_back(static_cast<std::uint32_t>(i));
        for (int k = 1; k < 20; ++k) {
          c.positions.push_back(c.positions[static_cast<std::size_t>(i)] +
                                (c.positions[static_cast<std::size_t>(i | bit)] - c.positions[static_cast<std::size_t>(i)]) * k / 20.0);
          cv.vertices.push_back(static_cast<std::uint32_t>(c.positions.size() - 1));
        }
        cv.vertices.push_back(static_cast<std::uint32_t>(i | bit));
        c.curves.push_back(cv);
      }
  return c;
}

}  // namespace

TEST(Step, CubeWireframeReadsBackAsTwelveEdgesOnEightPoints) {
  FitParams p;
  p.tolerance = 0.01;
  const FitResult fit = fit_curves(cube_wireframe(), p);
  TempDir dir;
  std::ofstream(dir / "cube.step") << step_text(fit, "cube.step");
  const Read r = read_step(dir / "cube.step");
  EXPECT_EQ(r.edges, 12);
  EXPECT_EQ(r.distinct_points, 8);
  for (int e : r.ends) EXPECT_EQ(e, 3);  // three edges meet at every corner
}

TEST(Step, ClosedLoopsReadBackAsClosedWires) {
  Curves c;
  // a square loop and a circle apart from it
  const Vec3 corner[4] = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  Curve sq;
  sq.closed = true;
  for (int s = 0; s < 4; ++s)
    for (int k = 0; k < 10; ++k) {
      c.positions.push_back(corner[s] + (corner[(s + 1) % 4] - corner[s]) * k / 10.0);
      sq.vertices.push_back(static_cast<std::uint32_t>(c.positions.size() - 1));
    }
  c.curves.push_back(sq);
  Curve ci;
  ci.closed = true;
  for (int k = 0; k < 60; ++k) {
    const double a = 2 * std::numbers::pi * k / 60;
    c.positions.push_back(Vec3(5 + std::cos(a), 0, 1 + std::sin(a)));  // off the XY plane
    ci.vertices.push_back(static_cast<std::uint32_t>(c.positions.size() - 1));
  }
  c.curves.push_back(ci);
  FitParams p;
  p.tolerance = 1e-3;
  const FitResult fit = fit_curves(c, p);
  ASSERT_EQ(fit.primitive_count(), 5u);
  TempDir dir;
  std::ofstream(dir / "loops.step") << step_text(fit, "loops.step");
  const Read r = read_step(dir / "loops.step");
  EXPECT_EQ(r.edges, 5);
  EXPECT_EQ(r.distinct_points, 5);
  EXPECT_EQ(r.wires, 2);
  EXPECT_EQ(r.closed_wires, 2);
}

TEST(Step, DetectWritesTheCubeAsTwelveEdges) {
  TempDir dir;
  auto g = sharplines::test::run_cli("generate cube --points 20000 -o c.ply --gt gt.obj", dir);
  ASSERT_EQ(g.exit_code, 0) << g.err;
  auto d = sharplines::test::run_cli("detect c.ply -o c.step --quiet", dir);
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const Read r = read_step(dir / "c.step");
  EXPECT_EQ(r.edges, 12);
  EXPECT_EQ(r.distinct_points, 8);
  for (int e : r.ends) EXPECT_EQ(e, 3);
  auto f = sharplines::test::run_cli("fit gt.obj -o gt.stp --quiet", dir);
  ASSERT_EQ(f.exit_code, 0) << f.err;
  EXPECT_EQ(read_step(dir / "gt.stp").edges, 12);
}
