// `sharplines view` and `detect --html` as a user runs them: one page from the files detect
// writes, or from the run itself; bad inputs and outputs exit 2 with one line and no page.
// (The page in a browser: tests/browser/.)
#include "e2e/cli.hpp"

#include "sharplines/html_view.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace sharplines {
namespace {

using test::run_cli;
using test::slurp;
using test::TempDir;

class ViewCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(std::filesystem::exists(SHARPLINES_CLI)) << "the tool is not built: " << SHARPLINES_CLI;
    ASSERT_EQ(run_cli("generate cube --points 3000 -o cube.ply", dir).exit_code, 0);
  }
  TempDir dir;
};

TEST_F(ViewCli, WithoutThreeBothRefuseWithOneLineAndWriteNothing) {
  if (html_view_available()) GTEST_SKIP() << "this build has three.js (the refusal is for builds without npm)";
  const auto r = run_cli("view cube.ply -o v.html", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("viewer is not available"), std::string::npos) << r.err;
  const auto d = run_cli("detect cube.ply -o l.obj --html v.html", dir);
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_EQ(test::count_lines(d.err), 1) << d.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "v.html"));
  EXPECT_FALSE(std::filesystem::exists(dir / "l.obj"));  // refused before the run
}

TEST_F(ViewCli, DetectHtmlAndViewOfDetectsFilesHoldTheSameCurvesAndStages) {
  if (!html_view_available()) GTEST_SKIP() << "this build has no three.js";
  ASSERT_EQ(run_cli("detect cube.ply -o l.obj --labels lab.ply --report r.json --stages st --html d.html -q", dir).exit_code, 0);
  const auto r = run_cli("view cube.ply --lines l.obj --labels lab.ply --report r.json --stages st -o v.html", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The stages as detect has them and as view rebuilds them from the files (G_all and
  // G_extended less the spokes to the large clusters): the same edges.
  auto stages = [&](const char* page) {
    const std::string html = slurp(dir / page), open = "<script id=\"sharplines-data\" type=\"application/json\">";
    const std::size_t a = html.find(open), b = html.find("</script>", a);
    const nlohmann::json data = nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
    std::vector<std::pair<std::string, std::size_t>> out;
    for (const auto& s : data["stages"]) out.push_back({s["name"], s["segments"].get<std::string>().size()});
    return out;
  };
  EXPECT_EQ(stages("d.html"), stages("v.html"));
  EXPECT_EQ(stages("v.html").at(0).first, "G_all (small-small)");
  for (const char* page : {"d.html", "v.html"}) {
    const std::string html = slurp(dir / page);
    EXPECT_NE(html.find("\"kind\":\"sharp\""), std::string::npos) << page;
    for (const char* stage : {"G_all", "G_extended", "G_pruned_mst", "G_pruned_branches", "G_closed", "G_smooth"})
      EXPECT_NE(html.find(std::string("\"name\":\"") + stage), std::string::npos) << page << " " << stage;
    EXPECT_NE(html.find("\"timings\""), std::string::npos) << page;  // the report
    EXPECT_EQ(html.find("{{"), std::string::npos) << page;           // every placeholder filled
  }
}

TEST_F(ViewCli, BadInputsAndOutputsExit2WithoutAPage) {
  if (!html_view_available()) GTEST_SKIP() << "this build has no three.js";
  ASSERT_EQ(run_cli("detect cube.ply -o l.obj --labels lab.ply -q", dir).exit_code, 0);
  ASSERT_EQ(run_cli("generate cube --points 2000 -o other.ply", dir).exit_code, 0);
  std::ofstream(dir / "bad.json") << "{ not json";
  const char* cases[] = {
      "view cube.ply -o v.png",                             // not .html
      "view missing.ply -o v.html",                         // no input
      "view cube.ply --labels other.ply -o v.html",         // no cluster property
      "view other.ply --labels lab.ply -o v.html",          // labels of another cloud
      "view cube.ply --report bad.json -o v.html",          // report not JSON
      "view cube.ply --stages cube.ply -o v.html",          // stages not a folder
      "view cube.ply --lines l.obj -o l.obj",               // output is an input
      "view cube.ply --max-shown 0 -o v.html",
      "detect cube.ply -o l2.obj --html v.txt",             // refused before the run
  };
  for (const char* args : cases) {
    const auto r = run_cli(args, dir);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(test::count_lines(r.err), 1) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "v.html")) << args;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "l2.obj"));
}

}  // namespace
}  // namespace sharplines
