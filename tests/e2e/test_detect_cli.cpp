// `sharplines detect` run as a user would: the report's keys, --stats, --stages, --snap, and a
// part without features (no lines is a normal result: exit 0, an empty but valid file).
#include "e2e/cli.hpp"

#include "sharplines/io.hpp"

#include "sharplines/param_table.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sharplines {
namespace {

using test::CliResult;
using test::run_cli;
using test::slurp;
using test::TempDir;

TEST(DetectCli, FeaturelessPartGivesAnEmptyValidLinesFileThatScores) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate sphere -o s.ply --gt s_gt.obj", dir).exit_code, 0);
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c_gt.obj", dir).exit_code, 0);
  for (const char* lines : {"s_lines.obj", "s_lines.ply"}) {
    SCOPED_TRACE(lines);
    const CliResult r = run_cli(std::string("detect s.ply -o ") + lines + " --report r.json", dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_EQ(read_curves(dir / lines).curves.size(), 0u);
    const nlohmann::json j = nlohmann::json::parse(slurp(dir / "r.json"));
    EXPECT_EQ(j["lines"]["curves"], 0);
    // Scored like any other prediction: nothing to find and nothing found is perfect;
    // against the cube's edges it finds none of them.
    const CliResult self = run_cli(std::string("eval ") + lines + " s_gt.obj --json", dir);
    ASSERT_EQ(self.exit_code, 0) << self.err;
    EXPECT_DOUBLE_EQ(nlohmann::json::parse(self.out)["f1"].get<double>(), 1.0);
    const CliResult cube = run_cli(std::string("eval ") + lines + " c_gt.obj --json", dir);
    ASSERT_EQ(cube.exit_code, 0) << cube.err;
    EXPECT_DOUBLE_EQ(nlohmann::json::parse(cube.out)["recall"].get<double>(), 0.0);
  }
}

TEST(DetectCli, ReportHasEveryKeyStatsPrintsTheStagesAndStagesWritesTheSixGraphs) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c_gt.obj", dir).exit_code, 0);
  std::filesystem::create_directory(dir / "st");
  const CliResult r = run_cli("detect c.ply -o lines.obj --report r.json --stats --stages st", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "r.json"));
  EXPECT_EQ(j["input"]["points"], 15206);
  // Every parameter of param_table.hpp, nested by stage, with the automatic ones named.
  std::size_t parameters = 0;
  const Params defaults;
  for_each_param(defaults, [&](const ParamSpec& spec, const auto&) {
    const std::string key(spec.key);
    const std::size_t dot = key.find('.');
    const nlohmann::json& group = dot == std::string::npos ? j["parameters"] : j["parameters"][key.substr(0, dot)];
    EXPECT_TRUE(group.contains(key.substr(dot == std::string::npos ? 0 : dot + 1))) << key;
    ++parameters;
  });
  EXPECT_GE(parameters, 30u);
  EXPECT_EQ(j["automatic"], nlohmann::json::parse(R"(["close.n", "close.d"])"));
  EXPECT_GT(j["parameters"]["close"]["n"].get<int>(), 0);  // as resolved
  for (const char* key : {"clusters_small", "clusters_large", "small_avg_size"})
    EXPECT_TRUE(j["segmentation"].contains(key)) << key;
  EXPECT_EQ(j["segmentation"]["clusters_large"], 6);
  for (const char* key : {"edge_spacing", "noise", "noise_ratio", "nn_spacing", "s", "noise_s", "wall_share",
                          "neighbour_angle_deg", "filtered", "support_rings", "shift_rings", "filter_passes", "fitted_angle_deg",
                          "filtered_angle_deg", "alpha_deg"})
    EXPECT_TRUE(j["measure"].contains(key)) << key;
  // The two lengths apart: s as measured within 2% of the generator's (the GT records it),
  // the pipeline's edge spacing about 2.2 s (2.18 measured on this cube).
  const double s = read_curves(dir / "c_gt.obj").spacing;
  EXPECT_NEAR(j["measure"]["s"].get<double>() / s, 1.0, 0.02);
  EXPECT_NEAR(j["measure"]["nn_spacing"].get<double>() / s, 1.0, 0.01);
  EXPECT_NEAR(j["measure"]["edge_spacing"].get<double>() / s, 2.2, 0.1);
  for (const char* key : {"read", "order", "neighbours", "rings", "normals", "region_growing", "border", "graph", "write", "total"})
    EXPECT_TRUE(j["timings"].contains(key)) << key;
  for (const char* key : {"curves", "closed_loops", "endpoints", "junctions", "cycles", "length", "dropped_not_sharp",
                          "dropped_not_sharp_length", "dropped_unmet", "dropped_unmet_length", "knife_edge_vertices",
                          "kind_cuts"})
    EXPECT_TRUE(j["lines"].contains(key)) << key;
  EXPECT_EQ(j["lines"]["cycles"], 5);
  for (const char* key : {"added", "moved", "junctions", "quadrics", "unfitted", "pulled", "rerouted", "unrouted", "seconds",
                          "fit_seconds", "on_data_seconds", "geometry_seconds"})
    EXPECT_TRUE(j["localise"].contains(key)) << key;
  EXPECT_GT(j["localise"]["moved"].get<int>(), 0);  // the line vertices placed on the edges
  EXPECT_GE(j["localise"]["junctions"].get<int>(), 6);  // of the cube's 8 corners (7 measured: one is left)
  const char* names[] = {"G_all", "G_extended", "G_pruned_mst", "G_pruned_branches", "G_closed", "G_smooth"};
  ASSERT_EQ(j["stages"].size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    const nlohmann::json& stage = j["stages"][i];
    EXPECT_EQ(stage["name"], names[i]);
    // --stats: one row per stage with the report's counts; --stages: the graph as a file.
    const std::string row = std::string(names[i]) + " ";
    const std::size_t at = r.err.find(row);
    ASSERT_NE(at, std::string::npos) << row << " not in\n" << r.err;
    std::istringstream words(r.err.substr(at + row.size()));
    std::size_t vertices = 0, edges = 0;
    words >> vertices >> edges;
    EXPECT_EQ(vertices, stage["vertices"].get<std::size_t>()) << names[i];
    EXPECT_EQ(edges, stage["edges"].get<std::size_t>()) << names[i];
    const auto file = dir / ("st/lines_" + std::to_string(i + 1) + "_" + names[i] + ".obj");
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    const Curves graph = read_curves(file);
    EXPECT_EQ(graph.segment_count(), stage["edges"].get<std::size_t>()) << names[i];
  }
}

TEST(DetectCli, SnapIsTheDefaultSmoothingAndHasItsOwnFlag) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate cube -o c.ply --gt c_gt.obj --points 6000", dir).exit_code, 0);
  ASSERT_EQ(run_cli("detect c.ply -o a.obj", dir).exit_code, 0);
  ASSERT_EQ(run_cli("detect c.ply -o b.obj --snap", dir).exit_code, 0);
  ASSERT_EQ(run_cli("detect c.ply -o t.obj --smooth taubin", dir).exit_code, 0);
  EXPECT_EQ(slurp(dir / "a.obj"), slurp(dir / "b.obj"));
  EXPECT_NE(slurp(dir / "a.obj"), slurp(dir / "t.obj"));
  EXPECT_EQ(run_cli("detect c.ply -o x.obj --snap --smooth taubin", dir).exit_code, 2);
}

// `script` (util-linux, Essential on Debian) gives the tool a terminal for stderr.
std::string run_on_a_terminal(const std::string& args, const TempDir& dir) {
  const std::string cmd = "cd '" + dir.path().string() + "' && SHARPLINES_PROGRESS_AFTER=0 script -qec \"'" SHARPLINES_CLI
                          "' " + args + "\" /dev/null > tty.txt 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return slurp(dir / "tty.txt");
}

TEST(DetectCli, ProgressLineOnlyOnATerminalAndNotWhenQuiet) {
  ASSERT_TRUE(std::filesystem::exists("/usr/bin/script"));
  TempDir dir;
  ASSERT_EQ(run_cli("generate opencube -o c.ply --points 6000", dir).exit_code, 0);
  const std::string tty = run_on_a_terminal("detect c.ply -o a.obj", dir);
  for (const char* stage : {"order", "step 1", "region growing", "outliers", "noise", "border", "graph"})
    EXPECT_NE(tty.find(std::string("sharplines: ") + stage), std::string::npos) << stage << " not in\n" << tty;
  EXPECT_NE(tty.find("6000 / 6000 points"), std::string::npos) << tty;
  EXPECT_NE(tty.find("\r\033[Kc.ply: 6000 points ->"), std::string::npos) << "the line is cleared before the summary";
  EXPECT_EQ(run_on_a_terminal("detect c.ply -o b.obj --quiet", dir).find("sharplines: "), std::string::npos);
  const CliResult piped = run_cli("detect c.ply -o d.obj", dir);  // stderr to a file
  ASSERT_EQ(piped.exit_code, 0);
  EXPECT_TRUE(piped.err.empty()) << piped.err;
  EXPECT_EQ(slurp(dir / "a.obj"), slurp(dir / "d.obj"));  // drawing it changes nothing
  EXPECT_NE(run_on_a_terminal("segment c.ply -o l.ply", dir).find("sharplines: step 1"), std::string::npos);
  const std::string quiet_segment = run_on_a_terminal("segment c.ply -o q.ply --quiet", dir);
  EXPECT_EQ(quiet_segment.find("sharplines: "), std::string::npos) << quiet_segment;
  EXPECT_EQ(quiet_segment.find("segment: "), std::string::npos) << "--quiet: no summary either";
  EXPECT_EQ(slurp(dir / "l.ply"), slurp(dir / "q.ply"));
}

// The tool restarts itself once with glibc's huge-page malloc (app/huge_pages.hpp) where the
// kernel offers huge pages on request; with the restart switched off, or already asked for,
// it runs as it is. Every way gives the same lines, report counts and exit code.
TEST(DetectCli, HugePageRestartChangesNothingButSpeed) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate opencube --points 4000 -o c.ply", dir).exit_code, 0);
  std::string lines0, report0;
  for (const char* env : {"", "SHARPLINES_HUGE_PAGES=0", "GLIBC_TUNABLES=glibc.malloc.hugetlb=0"}) {
    SCOPED_TRACE(env);
    const std::string prefix = std::string(*env ? "env " : "") + env + (*env ? " " : "");
    TempDir run;
    const std::string cloud = (dir / "c.ply").string();
    // run_cli prefixes the tool's path: go through `env` by hand for the variable.
    const std::string cmd = "cd '" + run.path().string() + "' && " + prefix + "'" SHARPLINES_CLI "' detect '" + cloud +
                            "' -o l.obj --report r.json > out.txt 2> err.txt";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(run / "err.txt");
    const nlohmann::json j = nlohmann::json::parse(slurp(run / "r.json"));
    const std::string counts = j["lines"].dump() + j["segmentation"].dump();
    if (lines0.empty()) {
      lines0 = slurp(run / "l.obj");
      report0 = counts;
      EXPECT_GT(j["lines"]["border_curves"].get<int>(), 0);
    } else {
      EXPECT_EQ(slurp(run / "l.obj"), lines0);
      EXPECT_EQ(counts, report0);
    }
  }
}


// --config: a report fed back repeats its run bit for bit (the automatic n and d as they were
// resolved); options on the command line win over the file; a bad file is one line, exit 2.
TEST(DetectCli, AReportFedBackAsConfigRepeatsTheRunAndOptionsWin) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate lblock -o c.ply --gt gt.obj", dir).exit_code, 0);
  ASSERT_EQ(run_cli("detect c.ply -o a.ply --report a.json --dmax 6 --smooth taubin -q", dir).exit_code, 0);
  const CliResult again = run_cli("detect c.ply -o b.ply --report b.json --config a.json -q", dir);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(slurp(dir / "a.ply"), slurp(dir / "b.ply"));
  const nlohmann::json a = nlohmann::json::parse(slurp(dir / "a.json")), b = nlohmann::json::parse(slurp(dir / "b.json"));
  EXPECT_EQ(a["parameters"], b["parameters"]);
  EXPECT_EQ(b["parameters"]["prune"]["d_max"], 6);
  EXPECT_EQ(b["automatic"], nlohmann::json::array());  // n and d came from the file

  ASSERT_EQ(run_cli("detect c.ply -o c.ply.obj --report c.json --config a.json --dmax 4 --smooth snap -q", dir).exit_code, 0);
  const nlohmann::json c = nlohmann::json::parse(slurp(dir / "c.json"));
  EXPECT_EQ(c["parameters"]["prune"]["d_max"], 4);
  EXPECT_EQ(c["parameters"]["smooth"]["method"], "snap");
  EXPECT_EQ(c["parameters"]["close"]["n"], a["parameters"]["close"]["n"]);

  std::ofstream(dir / "bad.json") << R"({"prune": {"dmax": 6}})";
  const CliResult bad = run_cli("detect c.ply -o d.obj --config bad.json", dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("bad.json: unknown parameter 'prune.dmax'"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "d.obj"));
  const CliResult missing = run_cli("segment c.ply -o e.ply --config nowhere.json", dir);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nowhere.json: cannot open the parameter file"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace sharplines
