#include "sharplines/pipeline.hpp"

#include "sharplines/error.hpp"
#include "sharplines/neighbours.hpp"
#include "sharplines/normals.hpp"
#include "sharplines/ring.hpp"
#include "sharplines/segmentation.hpp"
#include "sharplines/synth.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstring>
#include <map>
#include <random>
#include <set>
#include <vector>

using namespace sharplines;
using V3 = Eigen::Vector3f;

namespace {

WorkingPoints working(std::vector<V3> p) {
  WorkingPoints w;
  w.p = std::move(p);
  return w;
}

Step1Result step1(const WorkingPoints& w, int threads = 0) {
  Params params;
  params.threads = threads;
  return run_step1(w, params);
}

// A grid of nx x ny points, spacing h, rotated into a general plane through `at`.
std::vector<V3> grid(int nx, int ny, double h, const Eigen::Matrix3d& rot, const Eigen::Vector3d& at) {
  std::vector<V3> p;
  for (int x = 0; x < nx; ++x)
    for (int y = 0; y < ny; ++y) p.push_back((rot * Eigen::Vector3d(h * x, h * y, 0.0) + at).cast<float>());
  return p;
}

Eigen::Matrix3d some_rotation() {
  return Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
}

using Key = std::tuple<float, float, float>;
Key key(const V3& x) { return {x.x(), x.y(), x.z()}; }

// Each point's ring as a set of positions, keyed by the point's position.
std::map<Key, std::set<Key>> rings_by_position(const WorkingPoints& w, const Adjacency& rings) {
  std::map<Key, std::set<Key>> out;
  for (std::size_t i = 0; i < w.size(); ++i)
    for (std::uint32_t j : rings[i]) out[key(w.p[i])].insert(key(w.p[j]));
  return out;
}

std::size_t large_clusters(const Clustering& c) {
  const double mean = static_cast<double>(c.label.size()) / static_cast<double>(c.count());
  return static_cast<std::size_t>(std::count_if(c.size.begin(), c.size.end(), [&](std::uint32_t s) { return s >= mean; }));
}

WorkingPoints shape(const std::string& name, bool equal_radii = false) {
  SynthOptions o;
  o.equal_radii = equal_radii;
  return WorkingPoints::from(generate_shape(name, o).cloud);
}

}  // namespace

TEST(Step1, InteriorGridPointsHaveTheirEightGridNeighbours) {
  for (const bool rotated : {false, true}) {
    const Eigen::Matrix3d rot = rotated ? some_rotation() : Eigen::Matrix3d::Identity();
    const int n = 24;
    const auto w = working(grid(n, n, 0.1, rot, Eigen::Vector3d(0.3, -0.2, 0.1)));
    const Step1Result r = step1(w);
    for (int x = 2; x < n - 2; ++x)
      for (int y = 2; y < n - 2; ++y) {
        const std::size_t i = static_cast<std::size_t>(x * n + y);
        std::vector<std::uint32_t> want;
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            if (dx || dy) want.push_back(static_cast<std::uint32_t>((x + dx) * n + y + dy));
        std::sort(want.begin(), want.end());
        EXPECT_EQ(std::vector<std::uint32_t>(r.rings[i].begin(), r.rings[i].end()), want)
            << "rotated " << rotated << " point " << x << "," << y;
      }
    EXPECT_EQ(r.clustering.count(), 1u);
  }
}

TEST(Step1, ShufflingTheGridChangesNoRing) {
  auto p = grid(20, 17, 0.05, some_rotation(), Eigen::Vector3d(1, 2, 3));
  const auto a = working(p);
  std::mt19937 rng(11);
  std::shuffle(p.begin(), p.end(), rng);
  const auto b = working(p);
  EXPECT_EQ(rings_by_position(a, step1(a).rings), rings_by_position(b, step1(b).rings));
}

TEST(Step1, DuplicatedPointsChangeNothing) {
  auto p = grid(15, 15, 0.1, some_rotation(), Eigen::Vector3d::Zero());
  const auto single = working(p);
  auto doubled_pts = p;
  doubled_pts.insert(doubled_pts.end(), p.begin(), p.end());
  std::mt19937 rng(13);
  std::shuffle(doubled_pts.begin(), doubled_pts.end(), rng);
  const auto doubled = working(doubled_pts);
  const Step1Result a = step1(single), b = step1(doubled);

  std::map<Key, std::size_t> index_of;
  for (std::size_t i = 0; i < single.size(); ++i) index_of[key(single.p[i])] = i;
  EXPECT_EQ(rings_by_position(single, a.rings), rings_by_position(doubled, b.rings));
  for (std::size_t i = 0; i < doubled.size(); ++i) {
    const std::size_t j = index_of.at(key(doubled.p[i]));
    EXPECT_EQ(b.clustering.label[i], a.clustering.label[j]);
    EXPECT_EQ(b.normals[i], a.normals[j]);
    EXPECT_EQ(b.variation[i], a.variation[j]);
  }
  // Sizes follow the labels, duplicates counted.
  std::vector<std::uint32_t> twice(a.clustering.size);
  for (auto& s : twice) s *= 2;
  EXPECT_EQ(b.clustering.size, twice);
}

TEST(Step1, FusedPassEqualsTheStagesOneByOne) {
  const auto w = shape("cube");
  const Step1Result r = step1(w);
  const Adjacency rings = delaunay_rings(w.p, k_nearest_neighbours(w.p, 20));
  ASSERT_EQ(rings.offsets, r.rings.offsets);
  EXPECT_EQ(rings.indices, r.rings.indices);
  std::vector<V3> normals;
  std::vector<float> variation;
  ring_normals(w.p, r.rings, normals, variation);
  for (std::size_t i = 0; i < w.size(); ++i) {
    EXPECT_LT(normal_angle_deg(normals[i], r.normals[i]), 1e-3);  // same fit, other summation order
    EXPECT_NEAR(normals[i].norm(), 1.0f, 1e-6f);
  }
}

TEST(Step1, AdjacencyIsTheSymmetrisedRings) {
  const auto w = shape("lblock");
  const Step1Result r = step1(w);
  for (std::size_t i = 0; i < w.size(); ++i) {
    const auto adj = r.adjacency[i];
    EXPECT_TRUE(std::is_sorted(adj.begin(), adj.end()));
    for (std::uint32_t j : adj) {
      const auto back = r.adjacency[j];
      ASSERT_TRUE(std::binary_search(back.begin(), back.end(), static_cast<std::uint32_t>(i)));
      const auto ri = r.rings[i], rj = r.rings[j];
      EXPECT_TRUE(std::binary_search(ri.begin(), ri.end(), j) ||
                  std::binary_search(rj.begin(), rj.end(), static_cast<std::uint32_t>(i)));
    }
  }
}

TEST(Step1, OneAndTwoThreadsGiveTheSameBits) {
  const auto w = shape("cylinders");
  const Step1Result a = step1(w, 1), b = step1(w, 2);
  EXPECT_EQ(a.rings.indices, b.rings.indices);
  EXPECT_EQ(a.adjacency.indices, b.adjacency.indices);
  EXPECT_EQ(a.clustering.label, b.clustering.label);
  ASSERT_EQ(a.normals.size(), b.normals.size());
  EXPECT_EQ(std::memcmp(a.normals.data(), b.normals.data(), a.normals.size() * sizeof(V3)), 0);
  EXPECT_EQ(std::memcmp(a.variation.data(), b.variation.data(), a.variation.size() * sizeof(float)), 0);
}

TEST(Step1, PlaneAndSphereAreOneCluster) {
  for (const char* name : {"plane", "sphere"}) {
    const Step1Result r = step1(shape(name));
    EXPECT_EQ(r.clustering.count(), 1u) << name;
  }
}

TEST(Step1, TwoPlanesAtRightAnglesGiveTwoLargeClusters) {
  auto p = grid(30, 30, 0.05, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  const auto q = grid(30, 30, 0.05, Eigen::AngleAxisd(-1.5707963267948966, Eigen::Vector3d::UnitY()).toRotationMatrix(),
                      Eigen::Vector3d(0, 0, 0.05));
  p.insert(p.end(), q.begin(), q.end());
  const Step1Result r = step1(working(p));
  EXPECT_EQ(large_clusters(r.clustering), 2u);
}

TEST(Step1, CubeGivesSixFacesAndTinyEdgeClusters) {
  const Step1Result r = step1(shape("cube"));
  Report report;
  report.segmentation = segmentation_stats(r.clustering, r.rings);
  EXPECT_EQ(r.clustering.label.size(), 15206u);
  EXPECT_EQ(report.segmentation.clusters_large, 6u);
  EXPECT_LT(report.segmentation.small_avg_size, 1.5);
  EXPECT_GT(report.segmentation.small_avg_size, 1.0);
  EXPECT_NEAR(report.segmentation.ring_avg_size, 6.0, 0.1);  // Euler: 6 on average on a closed surface
  EXPECT_EQ(report.segmentation.clusters_large + report.segmentation.clusters_small, r.clustering.count());
  std::printf("cube: %zu large, %zu small of %.3f points, rings of %.3f\n", report.segmentation.clusters_large,
              report.segmentation.clusters_small, report.segmentation.small_avg_size,
              report.segmentation.ring_avg_size);
}

TEST(Step1, CylindersAndLBlockGiveOneLargeClusterPerFace) {
  EXPECT_EQ(large_clusters(step1(shape("cylinders")).clustering), 7u);
  EXPECT_EQ(large_clusters(step1(shape("lblock")).clustering), 8u);
  // Equal radii: the crease fades where the cylinders meet; reported, not asserted.
  const Step1Result eq = step1(shape("cylinders", true));
  std::printf("equal-radii cylinders: %zu large clusters of %zu\n", large_clusters(eq.clustering), eq.clustering.count());
}

TEST(Step1, ReportsTimingsAndRejectsBadParameters) {
  const Step1Result timed = step1(shape("sphere"));
  EXPECT_GT(timed.timings.neighbours, 0.0);
  EXPECT_GT(timed.timings.rings, 0.0);
  EXPECT_GT(timed.timings.normals, 0.0);
  EXPECT_GT(timed.timings.region_growing, 0.0);
  Params bad;
  bad.step1.k = 2;
  EXPECT_THROW(run_step1(working({V3(0, 0, 0)}), bad), InputError);
  EXPECT_TRUE(step1(working({})).clustering.label.empty());
  const Step1Result two = step1(working({V3(0, 0, 0), V3(1, 0, 0)}));
  EXPECT_EQ(two.rings[0].size(), 1u);
  EXPECT_EQ(two.clustering.count(), 1u);
}

// `segment`'s path (Morton order, then back) gives step 1's per-point results in input
// order, duplicates and all; on a clean cloud the noise stage changes nothing.
TEST(Step1, SegmentationInMortonOrderEqualsStep1InInputOrder) {
  PointCloud cloud = generate_shape("lblock", {}).cloud;
  std::mt19937 rng(17);
  std::shuffle(cloud.points.begin(), cloud.points.end(), rng);
  for (std::size_t i = 0; i < 50; ++i) cloud.points.push_back(cloud.points[i * 7]);  // copies, after their firsts
  const WorkingPoints w = WorkingPoints::from(cloud);
  Report segmentation_report;
  const Step1Result a = run_step1(w, Params{});
  const PointLabels b = run_segmentation(cloud, Params{}, segmentation_report);
  EXPECT_EQ(b.clustering.label, a.clustering.label);
  EXPECT_EQ(b.clustering.size, a.clustering.size);
  EXPECT_EQ(b.first_copy, a.first_copy);
  ASSERT_EQ(b.normals.size(), a.normals.size());
  EXPECT_EQ(std::memcmp(a.normals.data(), b.normals.data(), a.normals.size() * sizeof(V3)), 0);
  EXPECT_EQ(std::memcmp(a.variation.data(), b.variation.data(), a.variation.size() * sizeof(float)), 0);
  const Report::Segmentation direct = segmentation_stats(a.clustering, a.rings);
  EXPECT_EQ(segmentation_report.segmentation.clusters_large, direct.clusters_large);
  EXPECT_EQ(segmentation_report.segmentation.clusters_small, direct.clusters_small);
  EXPECT_EQ(segmentation_report.segmentation.ring_avg_size, direct.ring_avg_size);
  EXPECT_GT(segmentation_report.timings.order, 0.0);
}
