// keep_own_sheet (step 1.2b): a thin wall's other side is left out of a point's neighbours;
// a surface that bends (crease, step) keeps them all.
#include "sharplines/sheets.hpp"

#include "sharplines/neighbours.hpp"
#include "sharplines/normals.hpp"
#include "sharplines/pipeline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

using namespace sharplines;
using V3 = Eigen::Vector3f;

namespace {

// Uniform random points on the square [0, side]^2 at height z, about `spacing` apart
// (mean nearest-neighbour distance of a uniform sample: 0.5 / sqrt(density)).
void add_sheet(std::vector<V3>& p, double side, double z, double spacing, std::mt19937& rng, double noise = 0.0) {
  std::uniform_real_distribution<double> u(0.0, side);
  std::normal_distribution<double> g(0.0, 1.0);
  const auto count = static_cast<std::size_t>(side * side / (4.0 * spacing * spacing));
  for (std::size_t i = 0; i < count; ++i) p.emplace_back(u(rng), u(rng), z + noise * g(rng));
}

// Each point's k = 20 nearest neighbours through the filter: how many were left out.
std::vector<std::size_t> left_out(const std::vector<V3>& p) {
  const Adjacency knn = k_nearest_neighbours(p, 20);
  SheetScratch scratch;
  std::vector<std::size_t> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::vector<V3> nb;
    std::vector<std::uint32_t> ids(knn[i].begin(), knn[i].end());
    for (std::uint32_t j : ids) nb.push_back(p[j]);
    const std::size_t kept = keep_own_sheet(p[i], nb, ids, scratch);
    out[i] = ids.size() - kept;
    for (std::size_t t = 0; t < kept; ++t) EXPECT_EQ(nb[t], p[ids[t]]);  // moved together
  }
  return out;
}

}  // namespace

TEST(Sheets, TheOtherSideOfAThinWallIsLeftOut) {
  // Two sheets 4 s apart (s = 0.1), as t13_data's walls: the 20 nearest reach about 0.5 and
  // take in the other side. Left out for all but the few points whose nearest three already
  // reach across (a random sample's sparse spots; 0.7% at 3.5 s).
  std::mt19937 rng(3);
  std::vector<V3> p;
  add_sheet(p, 6.0, 0.0, 0.1, rng);
  const std::size_t lower = p.size();
  add_sheet(p, 6.0, 0.4, 0.1, rng);
  const Adjacency knn = k_nearest_neighbours(p, 20);
  SheetScratch scratch;
  std::size_t reached_before = 0, reached_after = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::vector<V3> nb;
    std::vector<std::uint32_t> ids(knn[i].begin(), knn[i].end());
    for (std::uint32_t j : ids) nb.push_back(p[j]);
    const auto other = [&](std::uint32_t j) { return (j < lower) != (i < lower); };
    reached_before += std::any_of(ids.begin(), ids.end(), other);
    const std::size_t kept = keep_own_sheet(p[i], nb, ids, scratch);
    reached_after += std::any_of(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(kept), other);
    EXPECT_GE(kept, 6u);  // enough for a ring (fewest at the plate's rim)
    for (std::size_t t = 0; t < kept; ++t) EXPECT_EQ(nb[t], p[ids[t]]);  // moved together
    // The kept ones are still by increasing distance.
    for (std::size_t t = 1; t < kept; ++t) EXPECT_LE((nb[t - 1] - p[i]).norm(), (nb[t] - p[i]).norm());
  }
  EXPECT_GT(reached_before, p.size() / 2);  // the test is one: most points did reach across
  EXPECT_LE(reached_after, p.size() / 200);
}

TEST(Sheets, ACreaseAStepAndANoisyPlaneKeepTheirNeighbours) {
  std::mt19937 rng(5);
  // A 90 degree crease: the floor z = 0 and the wall x = 0, about 0.1 apart.
  std::vector<V3> crease;
  add_sheet(crease, 3.0, 0.0, 0.1, rng);
  {
    std::vector<V3> wall;
    add_sheet(wall, 3.0, 0.0, 0.1, rng);
    for (const V3& q : wall) crease.emplace_back(0.0f, q.y(), q.x());
  }
  // A step 0.4 high (4 s): the floor, the riser, the upper floor.
  std::vector<V3> step;
  {
    std::vector<V3> a, riser, b;
    add_sheet(a, 3.0, 0.0, 0.1, rng);
    add_sheet(riser, 3.0, 0.0, 0.1, rng);
    add_sheet(b, 3.0, 0.0, 0.1, rng);
    for (const V3& q : a)
      if (q.x() < 1.5f) step.push_back(q);
    for (const V3& q : riser)
      if (q.x() < 0.4f) step.emplace_back(1.5f, q.y(), q.x());
    for (const V3& q : b)
      if (q.x() >= 1.5f) step.emplace_back(q.x(), q.y(), 0.4f);
  }
  // A plane with noise of 0.3 s.
  std::vector<V3> noisy;
  add_sheet(noisy, 3.0, 0.0, 0.1, rng, 0.03);
  // Where the other face's points thin out, one past a jump cannot be told from a sheet's
  // first point and goes: a few in a thousand neighbours at a crease or a step, none on a plane.
  for (const auto* cloud : {&crease, &step}) {
    const std::vector<std::size_t> out = left_out(*cloud);
    EXPECT_LE(std::accumulate(out.begin(), out.end(), std::size_t{0}), cloud->size() * 20 / 200);
  }
  const std::vector<std::size_t> out = left_out(noisy);
  EXPECT_EQ(std::accumulate(out.begin(), out.end(), std::size_t{0}), 0u);
}

TEST(Sheets, ThinPlateNormalsAreThePlatesNormal) {
  // A plate 4 s thick seen by step 1: without the filter, half its points' normals were
  // tens of degrees off (t13_data of the corpus, the same geometry).
  std::mt19937 rng(7);
  WorkingPoints w;
  add_sheet(w.p, 6.0, 0.0, 0.1, rng);
  add_sheet(w.p, 6.0, 0.4, 0.1, rng);
  const Step1Result r = run_step1(w, Params{});
  std::size_t off = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const V3& q = w.p[i];
    if (std::min({q.x(), q.y(), 6.0f - q.x(), 6.0f - q.y()}) < 0.3f) continue;  // the plate's open rim
    off += normal_angle_deg(r.normals[i], V3::UnitZ()) > 2.0;
  }
  EXPECT_EQ(off, 0u);
  // Two faces, one cluster each.
  EXPECT_EQ(std::count_if(r.clustering.size.begin(), r.clustering.size.end(), [](auto n) { return n >= 100; }), 2);
}
