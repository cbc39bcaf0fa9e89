// CAD exchange (issue 24): detect and fit write DXF (read back with ezdxf, Debian's
// python3-ezdxf, an independent reader) and STEP (read back with OpenCASCADE in tests/step).
#include "cli.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>

using namespace sharplines::test;

namespace {

bool have_ezdxf() {
  static const bool ok = std::system("/usr/bin/python3 -c 'import ezdxf' > /dev/null 2>&1") == 0;
  return ok;
}

#define REQUIRE_EZDXF()                                                                  \
  if (!have_ezdxf()) GTEST_SKIP() << "python3-ezdxf is not installed (/usr/bin/python3 -c 'import ezdxf' fails)"

nlohmann::json read_dxf(const TempDir& dir, const std::string& file) {
  const std::string cmd = "/usr/bin/python3 '" SHARPLINES_TEST_DATA "/read_dxf.py' '" + (dir / file).string() +
                          "' > '" + (dir / "dxf.json").string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return nlohmann::json::parse(slurp(dir / "dxf.json"));
}

// The end points clustered within `eps`: how many ends each distinct point has.
std::vector<int> ends_per_point(const nlohmann::json& ends, double eps) {
  std::vector<std::array<double, 3>> pts;
  std::vector<int> count;
  for (const auto& e : ends) {
    const std::array<double, 3> p{e[0].get<double>(), e[1].get<double>(), e[2].get<double>()};
    std::size_t k = 0;
    while (k < pts.size() && std::hypot(p[0] - pts[k][0], p[1] - pts[k][1], p[2] - pts[k][2]) >= eps) ++k;
    if (k == pts.size()) pts.push_back(p), count.push_back(0);
    ++count[k];
  }
  return count;
}

int count(const nlohmann::json& j, const char* type) { return j["types"].value(type, 0); }

}  // namespace

TEST(CadCli, CubeDetectedToDxfIsTwelveLinesSharingEightCorners) {
  REQUIRE_EZDXF();
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube --points 20000 -o c.ply --gt gt.obj", dir).exit_code, 0);
  const auto d = run_cli("detect c.ply -o c.dxf --report r.json --fit-report f.json", dir);
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_NE(d.out.find("12 lines"), std::string::npos) << d.out;
  const nlohmann::json j = read_dxf(dir, "c.dxf");
  EXPECT_EQ(j["audit_errors"], 0);
  EXPECT_EQ(j["version"], "AC1015");
  EXPECT_EQ(count(j, "LINE"), 12);
  EXPECT_EQ(j["types"].size(), 1u);  // nothing but lines
  EXPECT_EQ(j["layers"].value("sharp", 0), 12);
  const std::vector<int> ends = ends_per_point(j["ends"], 1e-9 * 2.0);  // the cube's size: 2
  EXPECT_EQ(ends.size(), 8u);
  for (int e : ends) EXPECT_EQ(e, 3);
  // The fit in both reports, with the tolerance of the rule (3 s + 2 noise).
  const auto report = nlohmann::json::parse(slurp(dir / "r.json"));
  const auto fit = nlohmann::json::parse(slurp(dir / "f.json"));
  EXPECT_EQ(report["fit"]["counts"]["line"], 12);
  EXPECT_EQ(fit["counts"]["line"], 12);
  EXPECT_NEAR(fit["tolerance"].get<double>(),
              3 * report["measure"]["s"].get<double>() + 2 * report["measure"]["noise"].get<double>(), 1e-12);
  for (const auto& c : fit["curve_list"]) EXPECT_LE(c["max_deviation"].get<double>(), fit["tolerance"].get<double>());
  EXPECT_NEAR(fit["tolerance_s"].get<double>(), fit["tolerance"].get<double>() / report["measure"]["s"].get<double>(), 1e-12);
}

TEST(CadCli, CylindersCapsAreCirclesAndTheirIntersectionClosedSplines) {
  REQUIRE_EZDXF();
  TempDir dir;
  ASSERT_EQ(run_cli("generate cylinders --points 20000 -o c.ply --gt gt.obj", dir).exit_code, 0);
  const auto d = run_cli("detect c.ply -o c.dxf --quiet", dir);
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const nlohmann::json j = read_dxf(dir, "c.dxf");
  EXPECT_EQ(j["audit_errors"], 0);
  EXPECT_GE(count(j, "CIRCLE"), 2);
  EXPECT_GE(count(j, "SPLINE"), 1);
  EXPECT_EQ(count(j, "LINE"), 0);
  // The ground truth itself: 4 circles of radii 1 and 0.7 and the 2 closed intersection loops.
  ASSERT_EQ(run_cli("fit gt.obj -o gt.dxf --quiet", dir).exit_code, 0);
  const nlohmann::json g = read_dxf(dir, "gt.dxf");
  EXPECT_EQ(count(g, "CIRCLE"), 4);
  EXPECT_EQ(count(g, "SPLINE"), 2);
  EXPECT_EQ(g["closed_splines"], 2);
  int unit = 0, small = 0;
  for (const auto& r : g["radii"]) {
    unit += std::abs(r.get<double>() - 1.0) < 1e-3;
    small += std::abs(r.get<double>() - 0.7) < 1e-3;
  }
  EXPECT_EQ(unit, 2);
  EXPECT_EQ(small, 2);
}

TEST(CadCli, ArcOffTheXyPlaneKeepsItsEndPointsThroughItsExtrusion) {
  REQUIRE_EZDXF();
  TempDir dir;
  // Half a circle of radius 2 in the plane x = y (normal (1, -1, 0) / sqrt 2), centre (1, 1, 3).
  std::ofstream obj(dir / "arc.obj");
  obj.precision(17);
  const double r2 = std::sqrt(0.5);
  for (int k = 0; k <= 40; ++k) {
    const double a = std::numbers::pi * k / 40;
    obj << "v " << 1 + 2 * std::cos(a) * r2 << ' ' << 1 + 2 * std::cos(a) * r2 << ' ' << 3 + 2 * std::sin(a) << '\n';
  }
  obj << "l";
  for (int k = 1; k <= 41; ++k) obj << ' ' << k;
  obj << '\n';
  obj.close();
  const auto f = run_cli("fit arc.obj -o arc.dxf --fit-tolerance 1e-4", dir);
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const nlohmann::json j = read_dxf(dir, "arc.dxf");
  ASSERT_EQ(count(j, "ARC"), 1);
  EXPECT_EQ(j["types"].size(), 1u);
  const auto& e = j["extrusions"][0];
  EXPECT_NEAR(std::abs(e[0].get<double>() - e[1].get<double>()), std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(e[2].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(j["radii"][0].get<double>(), 2.0, 1e-9);
  // ezdxf's end points (from the OCS centre and angles) are the polyline's ends.
  const auto& ends = j["ends"];
  const double x0 = 1 + 2 * r2, x1 = 1 - 2 * r2;
  EXPECT_NEAR(ends[0][0].get<double>(), x0, 1e-9);
  EXPECT_NEAR(ends[0][1].get<double>(), x0, 1e-9);
  EXPECT_NEAR(ends[0][2].get<double>(), 3.0, 1e-9);
  EXPECT_NEAR(ends[1][0].get<double>(), x1, 1e-9);
  EXPECT_NEAR(ends[1][1].get<double>(), x1, 1e-9);
  EXPECT_NEAR(ends[1][2].get<double>(), 3.0, 1e-9);
}

TEST(CadCli, DetectToDxfWritesItsStagesAsLineFiles) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube --points 5000 -o c.ply --gt gt.obj", dir).exit_code, 0);
  const auto d = run_cli("detect c.ply -o c.dxf --stages st --quiet", dir);
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "c.dxf"));
  EXPECT_TRUE(std::filesystem::exists(dir / "st" / "c_1_G_all.obj"));
  EXPECT_TRUE(std::filesystem::exists(dir / "st" / "c_6_G_smooth.obj"));
}

TEST(CadCli, StepWithoutOpenCascadeIsAOneLineErrorAndNoOutput) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube --points 5000 -o c.ply --gt gt.obj", dir).exit_code, 0);
  const auto f = run_cli("fit gt.obj -o gt.step --fit-report f.json", dir);
#ifdef SHARPLINES_HAVE_STEP
  EXPECT_EQ(f.exit_code, 0) << f.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "gt.step"));
  EXPECT_TRUE(std::filesystem::exists(dir / "f.json"));
#else
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.err.find("gt.step: STEP output needs OpenCASCADE"), std::string::npos) << f.err;
  EXPECT_EQ(std::count(f.err.begin(), f.err.end(), '\n'), 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "gt.step"));
  EXPECT_FALSE(std::filesystem::exists(dir / "f.json"));
#endif
}

TEST(CadCli, FitRefusesBadInputWithExitTwoAndWritesNothing) {
  TempDir dir;
  std::ofstream(dir / "bad.obj") << "v 0 0 0\nl 1 5\n";
  const auto f = run_cli("fit bad.obj -o out.dxf --fit-report f.json", dir);
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.err.find("bad.obj"), std::string::npos) << f.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.dxf"));
  EXPECT_FALSE(std::filesystem::exists(dir / "f.json"));
  std::ofstream(dir / "ok.obj") << "v 0 0 0\nv 1 0 0\nl 1 2\n";
  EXPECT_EQ(run_cli("fit ok.obj -o out.dxf --fit-tolerance -1", dir).exit_code, 2);
  EXPECT_EQ(run_cli("fit ok.obj -o out.iges", dir).exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "out.dxf"));
  EXPECT_EQ(run_cli("fit ok.obj -o out.dxf --quiet", dir).exit_code, 0);
}

// A tool people use, headless: FreeCAD's freecadcmd (Debian's freecad-python3, a large install:
// scripts/install-deps.sh adds it with SHARPLINES_FREECAD=1) opens both files.
TEST(CadCli, FreeCadOpensTheDxfAndTheStep) {
  if (std::system("command -v freecadcmd > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "FreeCAD is not installed (freecadcmd; Debian's freecad-python3)";
  TempDir dir;
  for (const char* shape : {"cube", "cylinders"}) {
    const std::string s = shape;
    ASSERT_EQ(run_cli("generate " + s + " --points 20000 -o " + s + ".ply --gt gt.obj", dir).exit_code, 0);
    ASSERT_EQ(run_cli("detect " + s + ".ply -o " + s + ".dxf --quiet", dir).exit_code, 0);
    std::string step;
#ifdef SHARPLINES_HAVE_STEP
    ASSERT_EQ(run_cli("detect " + s + ".ply -o " + s + ".step --quiet", dir).exit_code, 0);
    step = (dir / (s + ".step")).string();
#endif
    const std::string cmd = "cd '" + dir.path().string() + "' && FC_STEP='" + step + "' FC_DXF='" +
                            (dir / (s + ".dxf")).string() + "' freecadcmd -c \"exec(open('" SHARPLINES_TEST_DATA
                            "/freecad_read.py').read())\" > fc.out 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(dir / "fc.out");
    const std::string out = slurp(dir / "fc.out");
    const auto at = out.find("RESULT ");
    ASSERT_NE(at, std::string::npos) << out;
    const auto j = nlohmann::json::parse(out.substr(at + 7, out.find('\n', at) - at - 7));
    const auto& dxf = j["dxf_edge_types"];
    if (s == "cube") {
      EXPECT_EQ(dxf.value("Line", 0), 12) << j.dump();
      EXPECT_EQ(dxf.size(), 1u) << j.dump();
    } else {
      EXPECT_GE(dxf.value("Circle", 0), 2) << j.dump();
      EXPECT_GE(dxf.value("BSplineCurve", 0), 1) << j.dump();
    }
#ifdef SHARPLINES_HAVE_STEP
    if (s == "cube") {
      EXPECT_EQ(j["step_edges"], 12) << j.dump();
    } else {
      EXPECT_EQ(j["step_edges"].get<int>(), dxf.value("Circle", 0) + dxf.value("BSplineCurve", 0)) << j.dump();
    }
#endif
  }
}
