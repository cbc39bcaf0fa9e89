// The viewer page's writer (html_view.hpp): the facts of each curve from the clusters around
// it, and the data the page embeds.
#include "sharplines/html_view.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <random>

using namespace sharplines;

namespace {

// Two half-planes of random points meeting along the y axis with the given opening angle:
// face 0 is z = 0, x > 0; face 1 leaves the axis at `opening` degrees from face 0.
struct Wedge {
  std::vector<Vec3> points;
  std::vector<std::int32_t> cluster;
};
Wedge wedge(double opening_deg, std::size_t n = 4000, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double a = opening_deg * M_PI / 180;
  Wedge w;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = u(rng), y = u(rng);
    const int side = static_cast<int>(i % 2);
    w.points.push_back(side == 0 ? Vec3(r, y, 0) : Vec3(r * std::cos(a), y, r * std::sin(a)));
    w.cluster.push_back(side);
  }
  return w;
}

Curves axis_curve(int vertices = 20) {
  Curves c;
  Curve curve;
  for (int i = 0; i < vertices; ++i) {
    c.positions.push_back(Vec3(0, 0.1 + 0.8 * i / (vertices - 1), 0));
    curve.vertices.push_back(static_cast<std::uint32_t>(i));
  }
  c.curves.push_back(curve);
  return c;
}

std::string base64_decode(const std::string& s) {
  std::string out;
  int bits = 0, value = 0;
  for (char ch : s) {
    const auto pos = std::string("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/").find(ch);
    if (pos == std::string::npos) break;
    value = (value << 6) | static_cast<int>(pos), bits += 6;
    if (bits >= 8) out += static_cast<char>((value >> (bits - 8)) & 0xff), bits -= 8;
  }
  return out;
}

// The JSON of the page's data block.
nlohmann::json page_data(const std::string& page) {
  const std::string open = "<script id=\"sharplines-data\" type=\"application/json\">";
  const std::size_t a = page.find(open), b = page.find("</script>", a);
  EXPECT_NE(a, std::string::npos);
  return nlohmann::json::parse(page.substr(a + open.size(), b - a - open.size()));
}

}  // namespace

TEST(CurveFacts, SeparatesTheTwoFacesOfAWedgeAndMeasuresItsBend) {
  for (double opening : {60.0, 90.0, 135.0}) {
    const Wedge w = wedge(opening);
    const std::vector<CurveFacts> f = curve_facts(w.points, w.cluster, {}, axis_curve(), 0);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(std::min(f[0].faces[0], f[0].faces[1]), 0);
    EXPECT_EQ(std::max(f[0].faces[0], f[0].faces[1]), 1);
    EXPECT_NEAR(f[0].bend_deg, 180 - opening, 5) << "opening " << opening;
    EXPECT_NEAR(f[0].length, 0.8, 1e-12);
    EXPECT_FALSE(f[0].closed);
    EXPECT_EQ(f[0].vertices, 20u);
  }
}

TEST(CurveFacts, ABorderHasOneFaceAndNoBend) {
  Wedge w = wedge(90);
  for (std::int32_t& c : w.cluster) c = 7;  // one face only
  const std::vector<CurveFacts> f = curve_facts(w.points, w.cluster, {}, axis_curve(), 0);
  EXPECT_EQ(f[0].faces[0], 7);
  EXPECT_EQ(f[0].faces[1], -1);
  EXPECT_TRUE(std::isnan(f[0].bend_deg));
}

TEST(CurveFacts, SmallClustersAreNoFaceAndWithoutClustersOnlyTheShapeIsKnown) {
  Wedge w = wedge(90);
  std::vector<std::uint8_t> small(w.points.size(), 0);
  for (std::size_t i = 0; i < w.points.size(); ++i)
    if (w.cluster[i] == 1) small[i] = 1;
  EXPECT_EQ(curve_facts(w.points, w.cluster, small, axis_curve(), 0)[0].faces[1], -1);

  Curves square;
  square.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  square.curves.push_back({{0, 1, 2, 3}, true, CurveKind::border});
  const CurveFacts f = curve_facts(w.points, {}, {}, square, 0)[0];
  EXPECT_DOUBLE_EQ(f.length, 4.0);  // the closing segment counts
  EXPECT_TRUE(f.closed);
  EXPECT_EQ(f.kind, CurveKind::border);
  EXPECT_EQ(f.faces[0], -1);
}

TEST(HtmlView, ThrowsWithoutThreeElseEmbedsPointsWithinAQuantisationStep) {
  std::string why;
  const Wedge w = wedge(90, 1000);
  const Curves lines = axis_curve();
  HtmlViewInput in;
  in.points = w.points;
  in.cluster = w.cluster;
  in.lines = &lines;
  in.title = "a </script> title";
  if (!html_view_available(&why)) {
    EXPECT_FALSE(why.empty());
    EXPECT_THROW(html_view(in), std::runtime_error);
    GTEST_SKIP() << "this build has no three.js: " << why;
  }
  const std::string page = html_view(in);
  EXPECT_EQ(page.find("a </script> title"), std::string::npos);  // neither in the title nor the data
  const nlohmann::json data = page_data(page);
  EXPECT_EQ(data["points"]["total"], 1000);
  EXPECT_EQ(data["points"]["shown"], 1000);
  EXPECT_EQ(data["points"]["cluster_bytes"], 1);
  const std::string q = base64_decode(data["points"]["q"]);
  ASSERT_EQ(q.size(), 6u * 1000);
  const auto lo = data["points"]["lo"], hi = data["points"]["hi"], origin = data["origin"];
  for (std::size_t i = 0; i < 1000; ++i)
    for (int d = 0; d < 3; ++d) {
      std::uint16_t v;
      std::memcpy(&v, q.data() + 2 * (3 * i + d), 2);
      const double side = double(hi[d]) - double(lo[d]);
      const double x = double(origin[d]) + double(lo[d]) + v / 65535.0 * side;
      EXPECT_NEAR(x, w.points[i][d], 0.5 * side / 65535 + 1e-12);
    }
  ASSERT_EQ(data["lines"]["curves"].size(), 1u);
  EXPECT_NEAR(double(data["lines"]["curves"][0]["bend_deg"]), 90, 5);
}

TEST(HtmlView, SubsamplesAboveMaxShownTheSameWayEachTime) {
  if (!html_view_available()) GTEST_SKIP() << "this build has no three.js";
  const Wedge w = wedge(90, 20000);
  HtmlViewInput in;
  in.points = w.points;
  in.max_shown = 5000;
  const nlohmann::json a = page_data(html_view(in)), b = page_data(html_view(in));
  EXPECT_EQ(a["points"]["total"], 20000);
  EXPECT_NEAR(double(a["points"]["shown"]), 5000, 50);
  EXPECT_EQ(a["points"]["q"], b["points"]["q"]);
  EXPECT_EQ(base64_decode(a["points"]["q"]).size(), 6 * std::size_t(a["points"]["shown"]));
}
