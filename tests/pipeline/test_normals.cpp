#include "sharplines/normals.hpp"

#include "sharplines/neighbours.hpp"
#include "sharplines/ring.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <random>
#include <vector>

using namespace sharplines;
using V3 = Eigen::Vector3f;

TEST(Normals, AngleIsUnorientedAndInDegrees) {
  EXPECT_DOUBLE_EQ(normal_angle_deg(V3(0, 0, 1), V3(0, 0, -1)), 0.0);
  EXPECT_NEAR(normal_angle_deg(V3(1, 0, 0), V3(0, 1, 0)), 90.0, 1e-12);
  const V3 a = V3(1, 1, 0).normalized();
  EXPECT_NEAR(normal_angle_deg(a, V3(-1, 0, 0)), 45.0, 1e-5);
}

TEST(Normals, PlaneFitOfATiltedPlane) {
  const Eigen::Vector3d n = Eigen::Vector3d(1, -2, 3).normalized();
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  std::vector<V3> pts;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      if (i || j) pts.push_back((0.3 * i * u + 0.2 * j * v + Eigen::Vector3d(0.1, 0.2, 0.3)).cast<float>());
  const LocalPlane plane = fit_local_plane(Eigen::Vector3d(0.1, 0.2, 0.3).cast<float>(), pts);
  EXPECT_NEAR(std::abs(plane.normal.dot(n)), 1.0, 1e-10);
  EXPECT_NEAR(plane.normal.norm(), 1.0, 1e-12);
  EXPECT_NEAR(plane.variation(), 0.0, 1e-10);
  // (normal, u, v) orthonormal.
  EXPECT_NEAR(plane.normal.dot(plane.u), 0.0, 1e-12);
  EXPECT_NEAR(plane.normal.dot(plane.v), 0.0, 1e-12);
  EXPECT_NEAR(plane.u.dot(plane.v), 0.0, 1e-12);
}

TEST(Normals, SubsetAndTooFewPoints) {
  const std::vector<V3> pts{{1, 0, 0}, {0, 1, 0}, {0, 0, 5}};
  const std::vector<std::uint32_t> xy{0, 1};
  EXPECT_NEAR(std::abs(fit_local_plane(V3(0, 0, 0), pts, xy).normal.z()), 1.0, 1e-12);
  const std::vector<std::uint32_t> one{2};
  EXPECT_EQ(fit_local_plane(V3(0, 0, 0), pts, one).normal, Eigen::Vector3d::UnitZ());
  // Isotropic: a regular octahedron's vertices give variation 1/3.
  const std::vector<V3> oct{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  EXPECT_NEAR(fit_local_plane(V3(0, 0, 0), oct).variation(), 1.0 / 3.0, 1e-12);
}

TEST(Normals, RingNormalsAreUnitAndFollowASphere) {
  std::mt19937 rng(4);
  std::normal_distribution<float> g;
  std::vector<V3> p(4000);
  for (auto& x : p) x = V3(g(rng), g(rng), g(rng)).normalized();
  const Adjacency rings = delaunay_rings(p, k_nearest_neighbours(p, 20));
  std::vector<V3> normals;
  std::vector<float> variation;
  ring_normals(p, rings, normals, variation);
  ASSERT_EQ(normals.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(normals[i].norm(), 1.0f, 1e-6f);
    EXPECT_LT(normal_angle_deg(normals[i], p[i]), 8.0) << i;  // radial, up to the ring's curvature
    EXPECT_GE(variation[i], 0.0f);
    EXPECT_LE(variation[i], 1.0f / 3.0f + 1e-6f);
  }
}

TEST(Normals, PlaneNormalsAreThePlanesNormal) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, 0.5, -1).normalized();
  const Eigen::Vector3d a = n.unitOrthogonal(), b = n.cross(a);
  std::vector<V3> p(2000);
  for (auto& x : p) x = (u(rng) * a + u(rng) * b).cast<float>();
  const Adjacency rings = delaunay_rings(p, k_nearest_neighbours(p, 20));
  std::vector<V3> normals;
  std::vector<float> variation;
  ring_normals(p, rings, normals, variation);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_LT(normal_angle_deg(normals[i], n.cast<float>()), 0.01);
    EXPECT_LT(variation[i], 1e-6f);
  }
}
