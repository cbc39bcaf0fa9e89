// Files other tools read: what sharplines writes must open whole in PCL, CloudCompare,
// MeshLab, VTK and meshio (issue 22). These check the files against those tools' rules.
#include "cli.hpp"

#include "sharplines/io.hpp"
#include "sharplines/synth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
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
// one polyline per curve, the same points, kinds, curve ids and faces and convexity as the
// OBJ of the same run, and the side normals as point data.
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
fa, fb, conv = (d.GetCellData().GetArray(n) for n in ("face_a", "face_b", "convexity"))
na = d.GetPointData().GetArray("side_normal_a")
print(d.GetNumberOfPoints(), d.GetNumberOfLines(), d.GetFieldData().GetArray("spacing") is not None,
      na is not None and na.GetNumberOfTuples() == d.GetNumberOfPoints())
for c in range(d.GetNumberOfCells()):
    ids = d.GetCell(c).GetPointIds()
    print(int(kind.GetValue(c)), int(curve.GetValue(c)), int(fa.GetValue(c)), int(fb.GetValue(c)), int(conv.GetValue(c)),
          *[ids.GetId(i) for i in range(ids.GetNumberOfIds())])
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
  std::string has_spacing, has_normals;
  in >> points >> lines >> has_spacing >> has_normals;
  EXPECT_EQ(has_normals, "True");
  ASSERT_EQ(obj.geometry.size(), obj.curves.size());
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
    int kind = -1, id = -1, face_a = -2, face_b = -2, convexity = -1;
    w >> kind >> id >> face_a >> face_b >> convexity;
    std::vector<std::uint32_t> ids;
    for (std::uint32_t v; w >> v;) ids.push_back(v);
    borders += kind == 1;
    bool found = false;
    for (std::size_t i = 0; i < obj.curves.size() && !found; ++i) {
      const sharplines::Curve& cv = obj.curves[i];
      std::vector<std::uint32_t> expect = cv.vertices;
      if (cv.closed && expect.size() > 2) expect.push_back(expect.front());
      const sharplines::CurveGeometry& g = obj.geometry[i];
      if (!matched[i] && expect == ids && (kind == 1) == (cv.kind == sharplines::CurveKind::border) &&
          g.face_a == face_a && g.face_b == face_b && static_cast<int>(g.convexity) == convexity)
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

// Mesh files as point input (issue 22): an OFF's vertices, an STL's distinct corners, first
// met first. A cube: 8 vertices, 12 triangles (36 corners in the STL) read as 8 points.
const double kCube[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int kCubeFaces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                               {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};

std::string stl_ascii(const std::vector<std::array<sharplines::Vec3, 3>>& tris) {
  std::ostringstream s;
  s.precision(17);
  s << "solid t\n";
  for (const auto& t : tris) {
    s << " facet normal 0 0 0\n  outer loop\n";
    for (const auto& p : t) s << "   vertex " << p.x() << " " << p.y() << " " << p.z() << "\n";
    s << "  endloop\n endfacet\n";
  }
  s << "endsolid t\n";
  return s.str();
}

std::string stl_binary(const std::vector<std::array<sharplines::Vec3, 3>>& tris) {
  std::string b(80, ' ');
  const auto n = static_cast<std::uint32_t>(tris.size());
  b.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    const float normal[3] = {0, 0, 0};
    b.append(reinterpret_cast<const char*>(normal), 12);
    for (const auto& p : t)
      for (int k = 0; k < 3; ++k) {
        const float f = static_cast<float>(p[k]);
        b.append(reinterpret_cast<const char*>(&f), 4);
      }
    b.append(2, '\0');
  }
  return b;
}

std::vector<std::array<sharplines::Vec3, 3>> cube_triangles() {
  std::vector<std::array<sharplines::Vec3, 3>> tris;
  for (const auto& f : kCubeFaces) {
    std::array<sharplines::Vec3, 3> t;
    for (int c = 0; c < 3; ++c) t[c] = sharplines::Vec3(kCube[f[c]][0], kCube[f[c]][1], kCube[f[c]][2]);
    tris.push_back(t);
  }
  return tris;
}

TEST(Interop, OffAndStlVerticesAreThePoints) {
  TempDir dir;
  std::ofstream(dir / "c.stl") << stl_ascii(cube_triangles());
  std::ofstream(dir / "b.stl", std::ios::binary) << stl_binary(cube_triangles());
  {
    std::ofstream off(dir / "c.off");
    off << "OFF\n8 12 0\n";
    for (const auto& v : kCube) off << v[0] << " " << v[1] << " " << v[2] << "\n";
    for (const auto& f : kCubeFaces) off << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  }
  std::vector<sharplines::Vec3> stl_order;  // first met in the triangles
  for (const auto& t : cube_triangles())
    for (const auto& p : t)
      if (std::find(stl_order.begin(), stl_order.end(), p) == stl_order.end()) stl_order.push_back(p);
  ASSERT_EQ(stl_order.size(), 8u);
  EXPECT_EQ(sharplines::read_points(dir / "c.stl").points, stl_order);
  EXPECT_EQ(sharplines::read_points(dir / "b.stl").points, stl_order);
  const std::vector<sharplines::Vec3> off = sharplines::read_points(dir / "c.off").points;
  ASSERT_EQ(off.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(off[i], sharplines::Vec3(kCube[i][0], kCube[i][1], kCube[i][2])) << i;
  // --format reads another extension as OFF or STL.
  std::filesystem::copy_file(dir / "b.stl", dir / "b.dat");
  sharplines::ReadOptions o;
  o.format = "stl";
  EXPECT_EQ(sharplines::read_points(dir / "b.dat", o).points, stl_order);
}

// detect on a cloud given as an OFF of vertices only and as an STL of degenerate triangles
// (p, p, p): the same points in the same order, so the same lines as from the PLY.
TEST(Interop, DetectReadsOffAndStlClouds) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt gt.obj --points 3000", dir).exit_code, 0);
  const std::vector<sharplines::Vec3> pts = sharplines::read_points(dir / "c.ply").points;
  std::vector<std::array<sharplines::Vec3, 3>> tris;
  {
    std::ofstream off(dir / "c.off");
    off.precision(17);
    off << "OFF\n" << pts.size() << " 0 0\n";
    for (const auto& p : pts) off << p.x() << " " << p.y() << " " << p.z() << "\n", tris.push_back({p, p, p});
  }
  std::ofstream(dir / "c.stl", std::ios::binary) << stl_binary(tris);
  std::ofstream(dir / "t.stl") << stl_ascii(tris);
  ASSERT_EQ(run_cli("detect c.ply -o ply.obj -q", dir).exit_code, 0);
  for (const char* in : {"c.off", "c.stl", "t.stl", "--format stl c.stl"}) {
    const CliResult r = run_cli(std::string("detect ") + in + " -o x.obj -q", dir);
    ASSERT_EQ(r.exit_code, 0) << in << ": " << r.err;
    EXPECT_EQ(slurp(dir / "x.obj"), slurp(dir / "ply.obj")) << in;
  }
  ASSERT_EQ(run_cli("segment c.stl -o lab.ply -q", dir).exit_code, 0);
  EXPECT_EQ(sharplines::read_points(dir / "lab.ply").points, pts);

  // A binary STL cut short: one line naming the file, exit 2, no output.
  const std::string b = slurp(dir / "c.stl");
  std::ofstream(dir / "cut.stl", std::ios::binary) << b.substr(0, b.size() - 7);
  const CliResult r = run_cli("detect cut.stl -o cut.obj", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cut.stl"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("truncated binary STL"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "cut.obj"));
}

// `-` as input reads stdin (with --format), `-o -` writes the OBJ lines on stdout and
// nothing else (the summary goes to stderr); the same lines as the files of the same run.
TEST(Interop, StdinAndStdout) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt gt.obj --points 3000", dir).exit_code, 0);
  ASSERT_EQ(run_cli("detect c.ply -o file.obj -q", dir).exit_code, 0);
  const std::string expected = slurp(dir / "file.obj");
  ASSERT_FALSE(expected.empty());

  const CliResult in = run_cli("detect - --format ply -o in.obj -q", dir, "c.ply");
  ASSERT_EQ(in.exit_code, 0) << in.err;
  EXPECT_EQ(slurp(dir / "in.obj"), expected);

  const CliResult out = run_cli("detect c.ply -o - --report r.json", dir);
  ASSERT_EQ(out.exit_code, 0) << out.err;
  EXPECT_EQ(out.out, expected);  // the lines only
  EXPECT_NE(out.err.find("curves"), std::string::npos) << out.err;  // the summary, on stderr
  EXPECT_TRUE(std::filesystem::exists(dir / "r.json"));

  const CliResult both = run_cli("detect - --format ply -o - -q", dir, "c.ply");
  ASSERT_EQ(both.exit_code, 0) << both.err;
  EXPECT_EQ(both.out, expected);
  EXPECT_EQ(both.err, "");
  const CliResult seg = run_cli("segment - --format ply -o lab.ply -q", dir, "c.ply");
  ASSERT_EQ(seg.exit_code, 0) << seg.err;

  // --stages beside -o -: the stage files are named after "lines".
  ASSERT_EQ(run_cli("detect c.ply -o - -q --stages st", dir).exit_code, 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "st" / "lines_1_G_all.obj"));
}

TEST(Interop, StdinAndStdoutRefusals) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt gt.obj --points 3000", dir).exit_code, 0);
  struct Case {
    const char* args;
    const char* stdin_file;
    const char* message;
  };
  for (const Case& c : {Case{"detect - -o x.obj", "c.ply", "needs --format"},
                        Case{"detect - --format ply -o x.obj", "/dev/null", "<stdin>: empty input"},
                        Case{"detect - --format xyz -o x.obj", "c.ply", "<stdin>: line"},
                        Case{"detect c.ply -o x.obj --stages -", "/dev/null", "cannot be streamed"},
                        Case{"detect c.ply -o x.obj --report -", "/dev/null", "cannot be streamed"},
                        Case{"segment c.ply -o -", "/dev/null", "cannot be streamed"}}) {
    const CliResult r = run_cli(c.args, dir, c.stdin_file);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
    EXPECT_EQ(r.out, "") << c.args;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.obj")) << c.args;
  }
  // A run that fails after the work writes nothing to stdout either: a report path that is a folder
  // is refused before it; an input with too few points after reading.
  std::ofstream(dir / "few.xyz") << "0 0 0\n1 0 0\n";
  const CliResult r = run_cli("detect - --format xyz -o -", dir, "few.xyz");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
}

// The number in `Name="N"` of a .vtp's text, or -1.
long vtp_count(const std::string& text, const std::string& name) {
  const std::size_t at = text.find(name + "=\"");
  return at == std::string::npos ? -1 : std::stol(text.substr(at + name.size() + 2));
}

// generate --gt GT.vtp and sample --gt GT.vtp (issue 22): the ground truth as VTK polydata,
// one polyline per curve of the OBJ ground truth of the same run, the same points.
TEST(Interop, GroundTruthAsVtp) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate brick -o a.ply --gt gt.obj --points 3000 --seed 5", dir).exit_code, 0);
  const CliResult r = run_cli("generate brick -o b.ply --gt gt.vtp --points 3000 --seed 5", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const sharplines::Curves obj = sharplines::read_curves(dir / "gt.obj");
  const std::string vtp = slurp(dir / "gt.vtp");
  ASSERT_GT(obj.curves.size(), 0u);
  EXPECT_EQ(vtp_count(vtp, "NumberOfLines"), static_cast<long>(obj.curves.size()));
  EXPECT_EQ(vtp_count(vtp, "NumberOfPoints"), static_cast<long>(obj.positions.size()));
  EXPECT_EQ(slurp(dir / "a.ply"), slurp(dir / "b.ply"));

  {
    std::ofstream off(dir / "cube.off");
    off << "OFF\n8 12 0\n";
    for (const auto& v : kCube) off << v[0] << " " << v[1] << " " << v[2] << "\n";
    for (const auto& f : kCubeFaces) off << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  }
  ASSERT_EQ(run_cli("sample cube.off -o s.ply --gt s.obj --points 3000", dir).exit_code, 0);
  ASSERT_EQ(run_cli("sample cube.off -o t.ply --gt s.vtp --points 3000", dir).exit_code, 0);
  const sharplines::Curves s_obj = sharplines::read_curves(dir / "s.obj");
  ASSERT_GT(s_obj.curves.size(), 0u);
  EXPECT_EQ(vtp_count(slurp(dir / "s.vtp"), "NumberOfLines"), static_cast<long>(s_obj.curves.size()));
  EXPECT_EQ(run_cli("generate cube -o c.ply --gt gt.xyz", dir).exit_code, 2);
}

// Oriented normals in --labels (issue 22): on a closed cube every face point's normal points
// away from the centre (the edge and corner points, whose normals mix two or three faces, may
// not: at least 99.9% of all points do); segment writes the same; the file is the same
// whatever the thread count.
TEST(Interop, LabelsNormalsPointOutwardOnACube) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt gt.obj --points 20000", dir).exit_code, 0);
  ASSERT_EQ(run_cli("detect c.ply -o l.obj --labels lab.ply -q --threads 1", dir).exit_code, 0);
  ASSERT_EQ(run_cli("detect c.ply -o l4.obj --labels lab4.ply -q --threads 4", dir).exit_code, 0);
  EXPECT_EQ(slurp(dir / "lab.ply"), slurp(dir / "lab4.ply"));
  ASSERT_EQ(run_cli("segment c.ply -o seg.ply -q", dir).exit_code, 0);
  std::vector<std::vector<double>> v;
  for (const char* name : {"nx", "ny", "nz", "small"}) v.push_back(sharplines::read_points_with_property(dir / "lab.ply", name).property);
  const std::vector<sharplines::Vec3> p = sharplines::read_points(dir / "lab.ply").points;
  ASSERT_EQ(v[0].size(), p.size());
  sharplines::Vec3 c = sharplines::Vec3::Zero();
  for (const auto& q : p) c += q;
  c /= static_cast<double>(p.size());
  std::size_t inward = 0, face_inward = 0, face = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const sharplines::Vec3 n(v[0][i], v[1][i], v[2][i]);
    const bool in = n.dot(p[i] - c) <= 0;
    inward += in;
    if (v[3][i] == 0) face += 1, face_inward += in;
  }
  EXPECT_GT(face, p.size() / 2);
  EXPECT_EQ(face_inward, 0u);
  EXPECT_LE(inward, p.size() / 1000) << inward << " of " << p.size();
  for (const char* name : {"nx", "ny", "nz"})
    EXPECT_EQ(sharplines::read_points_with_property(dir / "seg.ply", name).property,
              sharplines::read_points_with_property(dir / "lab.ply", name).property) << name;
}

}  // namespace
