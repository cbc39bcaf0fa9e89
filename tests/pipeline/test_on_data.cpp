#include "sharplines/on_data.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <map>

using namespace sharplines;

namespace {

// A grid of points of step h on the plane z = 0, x in [0, 30h], y in [0, 20h], without a
// notch 10h wide and 15h deep cut from the top edge (10h < x < 20h, y > 5h). Adjacency:
// the 8 grid neighbours present. One cluster.
struct Notched {
  double h = 0.5;
  WorkingPoints points;
  Adjacency adjacency;
  Clustering clustering;
  std::map<std::pair<int, int>, std::uint32_t> index;

  static bool in_notch(int i, int j) { return i > 20 && i < 40 && j > 10; }  // half steps

  Notched() {
    for (int i = 0; i <= 60; ++i)
      for (int j = 0; j <= 40; ++j) {
        if (in_notch(i, j)) continue;
        index[{i, j}] = static_cast<std::uint32_t>(points.p.size());
        points.p.emplace_back(static_cast<float>(i * h / 2), static_cast<float>(j * h / 2), 0.0f);
      }
    adjacency.offsets.assign(1, 0);
    for (const auto& [ij, v] : index) {  // in index order: the map is ordered as inserted
      (void)v;
      for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj) {
          if (di == 0 && dj == 0) continue;
          const auto it = index.find({ij.first + di, ij.second + dj});
          if (it != index.end()) adjacency.indices.push_back(it->second);
        }
      adjacency.offsets.push_back(static_cast<std::uint32_t>(adjacency.indices.size()));
    }
    clustering.label.assign(points.size(), 0);
    clustering.size.assign(1, static_cast<std::uint32_t>(points.size()));
  }
  double spacing() const { return h / 2; }  // the grid's step
  Vec3 at(int i, int j) const { return points.p[index.at({i, j})].cast<double>(); }
};

// A line of vertices at `ps`, consecutive ones joined, of one kind.
LineGraph polyline(const std::vector<Vec3>& ps, CurveKind kind) {
  LineGraph g;
  for (const Vec3& p : ps) g.add_vertex(p, 0, false, 0, kind);
  for (std::uint32_t v = 0; v + 1 < ps.size(); ++v) g.add_edge(v, v + 1);
  return g;
}

// The largest distance from a sample of the edges (every h / 20) to the nearest point.
double worst_off(const LineGraph& g, const WorkingPoints& points) {
  double worst = 0.0;
  for (const auto& [a, b] : g.edges())
    for (int k = 0; k <= 20; ++k) {
      const Vec3 x = g.position[a] + (k / 20.0) * (g.position[b] - g.position[a]);
      double best = INFINITY;
      for (const auto& p : points.p) best = std::min(best, (p.cast<double>() - x).norm());
      worst = std::max(worst, best);
    }
  return worst;
}

}  // namespace

TEST(KeepLinesOnData, ALineOnThePointsIsLeftAlone) {
  const Notched s;
  std::vector<Vec3> ps;
  for (int i = 0; i <= 60; i += 2) ps.push_back(s.at(i, 4) + Vec3(0.1 * s.h, 0.05 * s.h, 0.1 * s.h));
  const LineGraph line = polyline(ps, CurveKind::sharp);
  OnDataStats st;
  const LineGraph out = keep_lines_on_data(line, s.points, s.adjacency, s.clustering, s.spacing(), 0.0, {}, &st);
  EXPECT_EQ(st.pulled, 0u);
  EXPECT_EQ(st.rerouted, 0u);
  EXPECT_EQ(st.unrouted, 0u);
  EXPECT_EQ(out.position, line.position);
  EXPECT_EQ(out.neighbours, line.neighbours);
}

TEST(KeepLinesOnData, AVertexOffTheDataMovesToItsNearestPoint) {
  const Notched s;
  std::vector<Vec3> ps;
  for (int i = 0; i <= 20; ++i) ps.push_back(s.at(i, 4));
  ps[10] += Vec3(0.1 * s.h, 0.0, 3.0 * s.h);  // three mean edges up: the smoothing's doing
  const LineGraph line = polyline(ps, CurveKind::sharp);
  std::vector<VertexSides> sides(line.vertex_count());
  sides[10].count = 2;
  OnDataStats st;
  const LineGraph out =
      keep_lines_on_data(line, s.points, s.adjacency, s.clustering, s.spacing(), 0.0, {}, &st, &sides);
  EXPECT_EQ(st.pulled, 1u);
  EXPECT_EQ(st.rerouted, 0u);
  EXPECT_TRUE(out.position[10].isApprox(s.at(10, 4), 1e-6)) << out.position[10].transpose();
  EXPECT_EQ(sides[10].count, 2u);  // the faces fitted where it was still describe it
  for (std::uint32_t v = 0; v < line.vertex_count(); ++v)
    if (v != 10) {
      EXPECT_EQ(out.position[v], line.position[v]);
    }
  // On a cloud of that noise it stays (the limit grows by twice the noise).
  OnDataStats noisy;
  keep_lines_on_data(line, s.points, s.adjacency, s.clustering, s.spacing(), 2.0 * s.h, {}, &noisy);
  EXPECT_EQ(noisy.pulled, 0u);
}

// Six vertices crowding three mean edges above one point (as a long edge cut into pieces
// over a hole leaves them): they share their 4 nearest candidates, and before 2026-12-25 the
// two that found them all taken stayed in the air; now each takes the nearest point no other
// took.
TEST(KeepLinesOnData, VerticesCrowdingOffTheDataEachTakeAPointOfTheirOwn) {
  const Notched s;
  std::vector<Vec3> ps{s.at(10, 4)};
  for (int k = 0; k < 6; ++k) ps.push_back(s.at(30, 4) + Vec3(0.01 * k * s.h, 0.0, 1.5 * s.h));
  ps.push_back(s.at(50, 4));
  const LineGraph line = polyline(ps, CurveKind::sharp);
  OnDataStats st;
  const LineGraph out = keep_lines_on_data(line, s.points, s.adjacency, s.clustering, s.spacing(), 0.0, {}, &st);
  EXPECT_EQ(st.pulled, 6u);
  for (std::uint32_t v = 1; v <= 6; ++v) {
    double nearest = INFINITY;
    for (const auto& p : s.points.p) nearest = std::min(nearest, (p.cast<double>() - out.position[v]).norm());
    EXPECT_LT(nearest, 1e-6) << v;
    for (std::uint32_t w = 1; w < v; ++w) EXPECT_NE(out.position[v], out.position[w]) << v << " " << w;
  }
  EXPECT_LT(worst_off(out, s.points), 1.0 * s.spacing());
}

TEST(KeepLinesOnData, ABorderAcrossANotchFollowsItsRim) {
  const Notched s;
  // The top border, x from 0 to 30h, one vertex every grid step but across the notch's
  // mouth, where one edge of 10h runs through the air.
  std::vector<Vec3> ps;
  for (int i = 0; i <= 20; ++i) ps.push_back(s.at(i, 40));
  for (int i = 40; i <= 60; ++i) ps.push_back(s.at(i, 40));
  const LineGraph line = polyline(ps, CurveKind::border);
  ASSERT_GT(worst_off(line, s.points), 4.0 * s.h);
  OnDataStats st;
  const LineGraph out = keep_lines_on_data(line, s.points, s.adjacency, s.clustering, s.spacing(), 0.0, {}, &st);
  EXPECT_EQ(st.pulled, 0u);
  EXPECT_EQ(st.rerouted, 1u);
  EXPECT_EQ(st.unrouted, 0u);
  // Down the notch's side, across its bottom and up again: 15h + 10h + 15h over the grid.
  EXPECT_LE(worst_off(out, s.points), 0.75 * s.spacing());  // a diagonal's middle: 0.71
  EXPECT_GE(out.vertex_count(), line.vertex_count() + 70);
  // Still one open chain from the first vertex to the last, of the border's kind.
  std::size_t ends = 0;
  for (std::uint32_t v = 0; v < out.vertex_count(); ++v) {
    ASSERT_TRUE(out.degree(v) == 1 || out.degree(v) == 2) << v;
    ends += out.degree(v) == 1;
    EXPECT_EQ(out.kind[v], CurveKind::border);
  }
  EXPECT_EQ(ends, 2u);
  EXPECT_EQ(out.degree(0), 1u);
  EXPECT_EQ(out.degree(static_cast<std::uint32_t>(ps.size() - 1)), 1u);
}

TEST(KeepLinesOnData, AnEdgeWhosePathOverThePointsIsFarLongerStays) {
  const Notched s;
  // The path round the notch is 4 times the edge across its mouth: more than a sharp line's
  // detour allows (2), within a border's (6) unless that is 2.
  const auto run = [&](CurveKind kind, const OnDataLimits& limits, OnDataStats& st) {
    const LineGraph line = polyline({s.at(20, 40), s.at(40, 40)}, kind);
    const LineGraph out = keep_lines_on_data(line, s.points, s.adjacency, s.clustering, s.spacing(), 0.0, limits, &st);
    return std::pair(line, out);
  };
  OnDataStats sharp, border, strict;
  const auto [line, out] = run(CurveKind::sharp, {}, sharp);
  EXPECT_EQ(sharp.rerouted, 0u);
  EXPECT_EQ(sharp.unrouted, 1u);
  EXPECT_EQ(out.position, line.position);
  EXPECT_TRUE(out.has_edge(0, 1));
  run(CurveKind::border, {}, border);
  EXPECT_EQ(border.rerouted, 1u);
  run(CurveKind::border, {.border_detour = 2.0}, strict);
  EXPECT_EQ(strict.rerouted, 0u);
  EXPECT_EQ(strict.unrouted, 1u);
}

TEST(KeepLinesOnData, TheSameWhateverTheThreadCount) {
  const Notched s;
  std::vector<Vec3> ps;
  for (int i = 0; i <= 20; ++i) ps.push_back(s.at(i, 40) + Vec3(0, 0, (i % 3) * s.h));
  for (int i = 40; i <= 60; ++i) ps.push_back(s.at(i, 40));
  const LineGraph line = polyline(ps, CurveKind::sharp);
  const LineGraph one = [&] {
    omp_set_num_threads(1);
    return keep_lines_on_data(line, s.points, s.adjacency, s.clustering, s.spacing(), 0.0);
  }();
  omp_set_num_threads(2);
  const LineGraph two = keep_lines_on_data(line, s.points, s.adjacency, s.clustering, s.spacing(), 0.0);
  EXPECT_EQ(one.position, two.position);
  EXPECT_EQ(one.neighbours, two.neighbours);
}
