// Files other tools read: what sharplines writes must open whole in PCL, CloudCompare,
// MeshLab, VTK and meshio (issue 22). These check the files against those tools' rules.
#include "cli.hpp"

#include "sharplines/io.hpp"
#include "sharplines/synth.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using sharplines::test::CliResult;
using sharplines::test::run_cli;
using sharplines::test::slurp;
using sharplines::test::TempDir;

namespace {

std::string ply_header(const std::filesystem::path& p) {
  const std::string bytes = slurp(p);
  return bytes.substr(0, bytes.find("end_header\n"));
}

// PCL's loadPLYFile<PointXYZ> reads double x y z as zeros: lines and labels of a part near
// the origin are float; a part offset by 1e7 keeps double (float would move its points by up
// to 0.5); --precision overrides both ways.
TEST(Interop, LinesAndLabelsAreFloatUnlessFloatWouldLose) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt gt.ply --points 4000", dir).exit_code, 0);
  EXPECT_NE(ply_header(dir / "c.ply").find("property float x"), std::string::npos);
  EXPECT_NE(ply_header(dir / "gt.ply").find("property float x"), std::string::npos);
  ASSERT_EQ(run_cli("detect c.ply -o l.ply --labels lab.ply -q", dir).exit_code, 0);
  EXPECT_NE(ply_header(dir / "l.ply").find("property float x"), std::string::npos);
  EXPECT_NE(ply_header(dir / "lab.ply").find("property float x"), std::string::npos);
  ASSERT_EQ(run_cli("detect c.ply -o d.ply --labels dlab.ply --precision double -q", dir).exit_code, 0);
  EXPECT_NE(ply_header(dir / "d.ply").find("property double x"), std::string::npos);
  EXPECT_NE(ply_header(dir / "dlab.ply").find("property double x"), std::string::npos);

  sharplines::PointCloud offset = sharplines::read_points(dir / "c.ply");
  for (auto& p : offset.points) p += sharplines::Vec3(1e7, 1e7, -1e7);
  sharplines::write_points_ply(dir / "far.ply", offset, {}, {sharplines::Precision::float64});
  ASSERT_EQ(run_cli("detect far.ply -o far_l.ply -q", dir).exit_code, 0);
  EXPECT_NE(ply_header(dir / "far_l.ply").find("property double x"), std::string::npos);
  ASSERT_EQ(run_cli("detect far.ply -o far_f.ply -q --precision float", dir).exit_code, 0);
  EXPECT_NE(ply_header(dir / "far_f.ply").find("property float x"), std::string::npos);

  // The lines read back as they were computed, within the rule: the float lines of the cube
  // and the double ones (the same run) differ by at most 1e-6 of the extent.
  const sharplines::Curves f = sharplines::read_curves(dir / "l.ply"), d = sharplines::read_curves(dir / "d.ply");
  ASSERT_EQ(f.positions.size(), d.positions.size());
  ASSERT_GT(f.positions.size(), 0u);
  EXPECT_EQ(f.curves.size(), d.curves.size());
  sharplines::Vec3 lo = d.positions[0], hi = d.positions[0];
  for (const auto& p : d.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  for (std::size_t i = 0; i < f.positions.size(); ++i)
    EXPECT_LE((f.positions[i] - d.positions[i]).cwiseAbs().maxCoeff(), 1e-6 * (hi - lo).norm()) << i;
  EXPECT_EQ(run_cli("detect c.ply -o x.ply --precision half", dir).exit_code, 2);
}

// .vtp read back by VTK's own reader (Debian's python3-vtk9; skipped where it is missing):
// one polyline per curve, the same points, kinds and curve ids as the OBJ of the same run.
TEST(Interop, VtpOpensInVtkWithEveryCurveAndItsKind) {
  if (std::system("/usr/bin/python3 -c 'import vtk' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-vtk9 is not installed";
  TempDir dir;
  ASSERT_EQ(run_cli("generate brick -o b.ply --gt gt.obj --points 6000", dir).exit_code, 0);
  ASSERT_EQ(run_cli("detect b.ply -o l.obj -q", dir).exit_code, 0);
  ASSERT_EQ(run_cli("detect b.ply -o l.vtp -q", dir).exit_code, 0);
  std::ofstream(dir / "read.py") << R"(import sys, vtk
r = vtk.vtkXMLPolyDataReader()
r.SetFileName(sys.argv[1])
r.Update()
if r.GetErrorCode() != 0: sys.exit(3)
d = r.GetOutput()
kind = d.GetCellData().GetArray("kind")
curve = d.GetCellData().GetArray("curve")
print(d.GetNumberOfPoints(), d.GetNumberOfLines(), d.GetFieldData().GetArray("spacing") is not None)
for c in range(d.GetNumberOfCells()):
    ids = d.GetCell(c).GetPointIds()
    print(int(kind.GetValue(c)), int(curve.GetValue(c)), *[ids.GetId(i) for i in range(ids.GetNumberOfIds())])
)";
  const CliResult py = [&] {
    CliResult r;
    const std::string cmd = "cd '" + dir.path().string() + "' && /usr/bin/python3 read.py l.vtp > vtk.txt 2> vtk.err";
    r.exit_code = std::system(cmd.c_str());
    r.out = slurp(dir / "vtk.txt");
    r.err = slurp(dir / "vtk.err");
    return r;
  }();
  ASSERT_EQ(py.exit_code, 0) << py.err;
  const sharplines::Curves obj = sharplines::read_curves(dir / "l.obj");
  std::istringstream in(py.out);
  std::size_t points = 0, lines = 0;
  std::string has_spacing;
  in >> points >> lines >> has_spacing;
  EXPECT_EQ(points, obj.positions.size());
  ASSERT_EQ(lines, obj.curves.size());
  ASSERT_GT(lines, 0u);
  std::size_t borders = 0;
  std::string row;
  std::getline(in, row);
  // The OBJ lists curves by kind (sharp, then border); match each VTK cell to its curve.
  std::vector<bool> matched(obj.curves.size(), false);
  for (std::size_t c = 0; c < lines && std::getline(in, row); ++c) {
    std::istringstream w(row);
    int kind = -1, id = -1;
    w >> kind >> id;
    std::vector<std::uint32_t> ids;
    for (std::uint32_t v; w >> v;) ids.push_back(v);
    borders += kind == 1;
    bool found = false;
    for (std::size_t i = 0; i < obj.curves.size() && !found; ++i) {
      const sharplines::Curve& cv = obj.curves[i];
      std::vector<std::uint32_t> expect = cv.vertices;
      if (cv.closed && expect.size() > 2) expect.push_back(expect.front());
      if (!matched[i] && expect == ids && (kind == 1) == (cv.kind == sharplines::CurveKind::border))
        matched[i] = found = true;
    }
    EXPECT_TRUE(found) << "cell " << c << ": " << row;
  }
  EXPECT_GT(borders, 0u);  // the brick is an open scan: it has border loops
}

// Runs a shell command in `dir`; true when it exits with 0.
bool run_in(const TempDir& dir, const std::string& command) {
  return std::system(("cd '" + dir.path().string() + "' && { " + command + "; } > tool.out 2>&1").c_str()) == 0;
}

bool have_pcl_tools() { return std::system("command -v pcl_ply2pcd > /dev/null && command -v pcl_convert_pcd_ascii_binary > /dev/null") == 0; }

// PCL itself (Debian's pcl-tools, PCL 1.13; skipped where missing) reads our lines and labels
// PLY: pcl_ply2pcd keeps the PLY's types, and x y z come out as SIZE 4 TYPE F, the layout
// loadPLYFile<PointXYZ> maps (with double it maps nothing and returns zeros); the points
// PCL read are ours, exactly.
TEST(Interop, PclReadsOurLinesAndLabelsAsFloatXyz) {
  if (!have_pcl_tools()) GTEST_SKIP() << "pcl-tools is not installed";
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt gt.obj --points 4000", dir).exit_code, 0);
  ASSERT_EQ(run_cli("detect c.ply -o l.ply --labels lab.ply -q", dir).exit_code, 0);
  ASSERT_TRUE(run_in(dir, "pcl_ply2pcd l.ply l.pcd && pcl_ply2pcd lab.ply lab.pcd")) << slurp(dir / "tool.out");
  for (const char* pcd : {"l.pcd", "lab.pcd"}) {
    const std::string header = slurp(dir / pcd).substr(0, 400);
    EXPECT_NE(header.find("FIELDS x y z"), std::string::npos) << header;
    EXPECT_NE(header.find("SIZE 4 4 4"), std::string::npos) << header;
    EXPECT_NE(header.find("TYPE F F F"), std::string::npos) << header;
  }
  const sharplines::Curves lines = sharplines::read_curves(dir / "l.ply");
  EXPECT_EQ(sharplines::read_points(dir / "l.pcd").points, lines.positions);
  EXPECT_EQ(sharplines::read_points(dir / "lab.pcd").points, sharplines::read_points(dir / "lab.ply").points);
}

// PCD binary_compressed as PCL writes it (pcl_convert_pcd_ascii_binary ... 2, i.e.
// PCDWriter::writeBinaryCompressed): the same points as the PLY it came from, and the same lines.
TEST(Interop, PclBinaryCompressedPcdIsRead) {
  if (!have_pcl_tools()) GTEST_SKIP() << "pcl-tools is not installed";
  TempDir dir;
  ASSERT_EQ(run_cli("generate lblock -o c.ply --gt gt.obj --points 5000", dir).exit_code, 0);
  ASSERT_TRUE(run_in(dir, "pcl_ply2pcd c.ply c.pcd && pcl_convert_pcd_ascii_binary c.pcd cc.pcd 2")) << slurp(dir / "tool.out");
  ASSERT_NE(slurp(dir / "cc.pcd").find("DATA binary_compressed\n"), std::string::npos);
  EXPECT_EQ(sharplines::read_points(dir / "cc.pcd").points, sharplines::read_points(dir / "c.ply").points);
  ASSERT_EQ(run_cli("detect cc.pcd -o from_pcd.obj -q", dir).exit_code, 0);
  ASSERT_EQ(run_cli("detect c.ply -o from_ply.obj -q", dir).exit_code, 0);
  EXPECT_EQ(slurp(dir / "from_pcd.obj"), slurp(dir / "from_ply.obj"));
}

}  // namespace
